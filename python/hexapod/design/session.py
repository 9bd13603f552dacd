"""One run of a design search: the problem, the Dask runner, the record log and the progress bar.
Search algorithms ask it for evaluations (``evaluate_batch`` for a population, ``evaluate`` from
one thread per parallel start); it answers finished designs from the log, sends the others to the
workers, and writes each record as it arrives.
"""
from __future__ import annotations

import math
import threading
import time
from typing import List, Optional, Sequence

from .._core import HexapodError
from .problem import Assessment, Problem
from .records import RecordLog
from .runner import DaskRunner
from .task import DesignJob, design_key, run_job

__all__ = ["Session"]


class Session:
    def __init__(self, problem: Problem, runner: DaskRunner, log: RecordLog, total: int, progress: bool = True,
                 label: str = "design"):
        self.problem = problem
        self.runner = runner
        self.log = log
        self.history: List[dict] = []  # the records in the order they were answered
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self.started = time.perf_counter()
        self.threads = 1  # one evaluation thread per task: a worker with N threads runs N tasks at once
        self.scheduler = runner.scheduler_address
        self.bar = None
        if progress:
            from ..progress import ProgressBar

            self.bar = ProgressBar(total, label)
            self.bar.update(0)
        self.penalty = 10.0
        self.undefined = math.nan

    # -- evaluations -----------------------------------------------------------------------------
    def _job(self, x) -> DesignJob:
        return DesignJob(self.problem.family, tuple(map(float, x)), self.problem.settings, self.problem.measures,
                         self.problem.task_space, self.problem.custom_measures, self.threads)

    def _failed(self, job: DesignJob, error: str) -> dict:
        return {"x": list(job.x), "key": design_key(job.x), "parameters": job.family.values(job.x),
                "values": {m: None for m in job.measures}, "status": "failed", "error": error, "worker": None}

    def evaluate_batch(self, xs: Sequence[Sequence[float]], role: str = "search") -> List[dict]:
        """Records of the designs ``xs`` (in that order), evaluated in parallel."""
        if self._stop.is_set():
            raise HexapodError("the run was stopped")
        xs = [self.problem.family.check(x) for x in xs]
        out: List[Optional[dict]] = [None] * len(xs)
        todo = {}
        for i, x in enumerate(xs):
            cached = self.log.get(design_key(x))
            if cached is not None:
                out[i] = self._accept(dict(cached, resumed=True), role, write=False)
            else:
                todo.setdefault(design_key(x), []).append(i)
        jobs = [self._job(xs[idx[0]]) for idx in todo.values()]
        try:
            for job, record in self.runner.run(run_job, jobs, self._failed):
                record = self._accept(record, role, write=True)
                for i in todo[record["key"]]:
                    out[i] = record
        except BaseException:
            self._stop.set()  # the other starts stop at their next evaluation
            raise
        return out  # type: ignore[return-value]

    def evaluate(self, x: Sequence[float], role: str = "search") -> dict:
        return self.evaluate_batch([x], role)[0]

    def _accept(self, record: dict, role: str, write: bool) -> dict:
        record.setdefault("scheduler", self.scheduler)
        record["role"] = role
        a = self.problem.assess(record)
        record["scores"] = [s if math.isfinite(s) else None for s in a.scores]
        record["violation"], record["feasible"] = a.violation, a.feasible
        with self._lock:
            record["index"] = len(self.history)
            self.history.append(record)
            if self.bar is not None:
                self.bar.advance()
        if write:
            self.log.append(record)
        return record

    # -- scores for the algorithms ---------------------------------------------------------------
    def set_start(self, start: dict) -> None:
        """Scales the penalty on the start design's first score: infeasible designs pay
        ``penalty * violation`` on top, undefined ones are worse than the start by a wide margin."""
        s = self.problem.assess(start).scores[0]
        scale = abs(s) if math.isfinite(s) and s != 0 else 1.0
        self.penalty = 10.0 * scale
        self.undefined = (s if math.isfinite(s) else 0.0) + self.penalty * 2

    def penalised(self, record: dict, objective: int = 0) -> float:
        """One number to minimise for an algorithm without constraint handling."""
        a: Assessment = self.problem.assess(record)
        s = a.scores[objective]
        if not math.isfinite(s):
            return self.undefined + self.penalty * a.violation
        return s + self.penalty * a.violation

    def stop(self) -> None:
        """Makes every further evaluation request fail (the parallel starts end)."""
        self._stop.set()

    def close(self, finished: bool = True) -> None:
        if self.bar is not None:
            if finished:
                self.bar.close()
            else:  # leave the bar where the run stopped
                self.bar.__exit__(RuntimeError, None, None)

    @property
    def elapsed(self) -> float:
        return time.perf_counter() - self.started

