"""What a worker runs for one design: build the model from (family, parameter vector), evaluate it
with the run's settings, and return its measures as a JSON-ready record.

Everything in a ``DesignJob`` pickles without the C++ model classes (the model is built on the
worker), so any Dask worker with this package installed can run it.
"""
from __future__ import annotations

import dataclasses
import math
import os
import socket
import time
from typing import Any, Callable, Mapping, Optional, Tuple

import numpy as np

from .families import Family
from .objectives import MEASURES, TaskSpace, from_summary, task_coverage

__all__ = ["DesignJob", "run_job", "design_key"]


def design_key(x) -> str:
    """The record key of a parameter vector: a hash of its exact float64 values."""
    import hashlib

    return hashlib.sha256(np.ascontiguousarray(np.asarray(x, dtype=np.float64)).tobytes()).hexdigest()[:24]


@dataclasses.dataclass(frozen=True)
class DesignJob:
    family: Family
    x: Tuple[float, ...]
    settings: Any  # hexapod.evaluation.EvaluationSettings
    measures: Tuple[str, ...]
    task_space: Optional[TaskSpace] = None
    custom_measures: Mapping[str, Callable] = dataclasses.field(default_factory=dict)
    threads: int = 1  #: evaluation threads on the worker (one per worker thread slot)


def _worker_address() -> str:
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return "local"


def _finite_or_none(v: float):
    return float(v) if v is not None and math.isfinite(v) else None


def run_job(job: DesignJob) -> dict:
    """Evaluates one design. An invalid geometry (the C++ set-up checks reject it) is data: status
    "invalid" with the message; any other exception propagates (Dask retries the task)."""
    from .._core import HexapodError
    from ..evaluation import evaluate

    started = time.perf_counter()
    record: dict = {"x": list(map(float, job.x)), "key": design_key(job.x),
                    "parameters": job.family.values(job.x), "worker": _worker_address(),
                    "host": socket.gethostname(), "pid": os.getpid()}
    settings = job.settings.replace(threads=job.threads)
    try:
        model = job.family.build(job.x)
        values: dict = {}
        builtin = [m for m in job.measures if m in MEASURES and m != "task_coverage"]
        custom = [m for m in job.measures if m in job.custom_measures
                  and getattr(job.custom_measures[m], "needs_evaluation", True)]
        evaluation = evaluate(model, settings) if builtin or custom else None
        if evaluation is not None:
            summary = evaluation.summary()
            record["summary"] = _json_summary(summary)
            for m in builtin:
                values[m] = from_summary(m, summary, evaluation)
        if "task_coverage" in job.measures:
            if job.task_space is None:
                raise HexapodError("the measure task_coverage needs a task space")
            values["task_coverage"] = task_coverage(model, job.task_space, settings)
        for m in job.measures:
            if m in job.custom_measures:
                values[m] = float(job.custom_measures[m](model, evaluation, record["parameters"]))
            elif m not in values:
                raise HexapodError(f"unknown measure {m!r} (built-in: {', '.join(MEASURES)})")
        record["values"] = {k: _finite_or_none(v) for k, v in values.items()}
        record["status"] = "ok"
    except HexapodError as error:  # an invalid design, not a failed task
        record["values"] = {m: None for m in job.measures}
        record["status"], record["error"] = "invalid", str(error)
    record["seconds"] = time.perf_counter() - started
    return record


def _json_summary(summary: dict) -> dict:
    def clean(v):
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items()}
        if isinstance(v, float):
            return v if math.isfinite(v) else None
        return v

    return clean(summary)
