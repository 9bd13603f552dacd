"""The outcome of a design run and its files: ``result.json`` (the summary and every evaluation
record), ``best.toml`` (the best design as a geometry file every command loads) and, from
``hexapod.design.plots``, the figures.
"""
from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import List, Optional

import numpy as np

from ..geometry_io import GeometryFile, save_geometry
from .problem import Problem

__all__ = ["DesignResult", "best_record", "pareto_indices"]


def best_record(problem: Problem, records: List[dict], objective: int = 0) -> Optional[dict]:
    """The feasible record with the best score on one objective; without a feasible one, the
    least violating record with a defined score (None when there is none)."""
    def key(r):
        a = problem.assess(r)
        s = a.scores[objective]
        return (not a.feasible, a.violation if not a.feasible else 0.0, s if math.isfinite(s) else math.inf)

    ok = [r for r in records if r.get("status") == "ok"]  # the start included: never worse than it
    return min(ok, key=key) if ok else None


def pareto_indices(problem: Problem, records: List[dict]) -> List[int]:
    """Indices (into ``records``) of the feasible, non-dominated designs, by the first objective."""
    pts = []
    for i, r in enumerate(records):
        a = problem.assess(r)
        if a.feasible and r.get("status") == "ok":
            pts.append((i, np.array(a.scores)))
    front = []
    for i, s in pts:
        if not any(np.all(t <= s) and np.any(t < s) for _, t in pts):
            front.append((s[0], i))
    seen, out = set(), []
    for _, i in sorted(front):
        key = tuple(records[i]["scores"])
        if key not in seen:
            seen.add(key)
            out.append(i)
    return out


@dataclasses.dataclass
class DesignResult:
    kind: str                   #: "optimize" or "sweep"
    algorithm: str
    problem: Problem
    records: List[dict]         #: every answered evaluation, the start first
    start: dict
    best: Optional[dict]
    scheduler: str
    workers: List[str]
    budget: int
    seconds: float
    pareto: List[int] = dataclasses.field(default_factory=list)
    out: Optional[Path] = None  #: the directory written

    @property
    def objective(self):
        names = [o.measure for o in self.problem.objectives]
        return names[0] if len(names) == 1 else names

    def _value(self, record: Optional[dict]):
        if record is None:
            return None
        values = [record["values"].get(o.measure) for o in self.problem.objectives]
        return values[0] if len(values) == 1 else values

    @property
    def start_value(self):
        return self._value(self.start)

    @property
    def best_value(self):
        return self._value(self.best)

    @property
    def best_x(self) -> Optional[np.ndarray]:
        return None if self.best is None else np.array(self.best["x"])

    @property
    def best_geometry(self) -> Optional[GeometryFile]:
        return None if self.best is None else self.problem.family.geometry(self.best["x"])

    def to_json(self) -> dict:
        ran_on = sorted({r["worker"] for r in self.records if r.get("worker")})
        return {
            "kind": self.kind, "algorithm": self.algorithm,
            "objective": self.objective, "start_value": self.start_value, "best_value": self.best_value,
            "evaluations": len(self.records), "budget": self.budget,
            "scheduler": self.scheduler, "workers": sorted(set(self.workers) | set(ran_on)),
            "settings": dataclasses.asdict(self.problem.settings),
            "constraints": [c.text() for c in self.problem.constraints],
            "family": self.problem.family.describe(),
            "task_space": dataclasses.asdict(self.problem.task_space) if self.problem.task_space else None,
            "start": _brief(self.start), "best": _brief(self.best),
            "best_feasible": bool(self.best and self.best["feasible"]),
            "pareto_front": [_brief(self.records[i]) for i in self.pareto],
            "resumed": sum(1 for r in self.records if r.get("resumed")),
            "failed": sum(1 for r in self.records if r.get("status") == "failed"),
            "seconds": self.seconds,
            "records": self.records,
        }

    def write(self, out) -> dict:
        """Writes ``result.json`` and ``best.toml`` into ``out``; returns the paths written."""
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        self.out = out
        paths = {"result": out / "result.json"}
        if self.best is not None:
            paths["best"] = out / "best.toml"
            geometry = self.best_geometry
            save_geometry(dataclasses.replace(geometry, name=f"{geometry.name or 'design'}-best"), paths["best"])
        paths["result"].write_text(json.dumps(self.to_json(), indent=1, allow_nan=False, default=_default),
                                   encoding="utf-8")
        return paths


def _brief(record: Optional[dict]) -> Optional[dict]:
    if record is None:
        return None
    return {k: record.get(k) for k in ("index", "key", "x", "parameters", "values", "feasible", "violation", "worker")}


def _default(value):
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, tuple):
        return list(value)
    raise TypeError(f"not JSON serialisable: {value!r}")
