"""A design problem: a family, its objective(s), constraints, the evaluation settings and an
optional required task space; and how a record of one evaluation is judged (scores, feasibility).
"""
from __future__ import annotations

import dataclasses
import math
from typing import Callable, Mapping, Optional, Sequence, Tuple, Union

from .._core import HexapodError
from ..evaluation import EvaluationSettings
from .families import Family
from .objectives import MEASURES, Constraint, Objective, TaskSpace, parse_constraint

__all__ = ["Problem", "Assessment"]


@dataclasses.dataclass(frozen=True)
class Assessment:
    scores: Tuple[float, ...]  #: the objectives as quantities to minimise (NaN = undefined)
    violation: float           #: sum of the constraints' relative violations (0 = feasible)

    @property
    def feasible(self) -> bool:
        return self.violation == 0 and all(math.isfinite(s) for s in self.scores)


@dataclasses.dataclass(frozen=True)
class Problem:
    """``objectives``: measure names or ``Objective``; ``constraints``: ``Constraint`` or text like
    ``"kappa<=start"``. A task space adds ``task_coverage>=1`` unless task_coverage is already an
    objective or a constraint."""

    family: Family
    objectives: Tuple[Objective, ...]
    constraints: Tuple[Constraint, ...] = ()
    settings: EvaluationSettings = dataclasses.field(default_factory=EvaluationSettings)
    task_space: Optional[TaskSpace] = None
    custom_measures: Mapping[str, Callable] = dataclasses.field(default_factory=dict)

    @classmethod
    def make(cls, family: Family, objectives: Union[str, Objective, Sequence[Union[str, Objective]]],
             constraints: Sequence[Union[str, Constraint]] = (), settings: Optional[EvaluationSettings] = None,
             task_space: Optional[TaskSpace] = None, custom_measures: Optional[Mapping[str, Callable]] = None) -> "Problem":
        if isinstance(objectives, (str, Objective)):
            objectives = [objectives]
        custom = dict(custom_measures or {})
        objs = tuple(o if isinstance(o, Objective) else Objective(o) for o in objectives)
        cons = tuple(c if isinstance(c, Constraint) else parse_constraint(c) for c in constraints)
        if not objs:
            raise HexapodError("a design problem needs at least one objective")
        for name in [o.measure for o in objs] + [c.measure for c in cons]:
            if name not in MEASURES and name not in custom:
                raise HexapodError(f"unknown measure {name!r} (built-in: {', '.join(MEASURES)}; "
                                   f"custom: {', '.join(custom) or 'none'})")
        used = {o.measure for o in objs} | {c.measure for c in cons}
        if task_space is not None and "task_coverage" not in used:
            cons += (Constraint("task_coverage", ">=", 1.0),)
        if task_space is None and "task_coverage" in used:
            raise HexapodError("the measure task_coverage needs a task space (--task-box or --task-cylinder)")
        settings = settings or EvaluationSettings()
        settings.options()  # validates the settings here, not on every worker
        return cls(family, objs, cons, settings, task_space, custom)

    @property
    def measures(self) -> Tuple[str, ...]:
        names = [o.measure for o in self.objectives] + [c.measure for c in self.constraints]
        return tuple(dict.fromkeys(names))

    @property
    def needs_start(self) -> bool:
        return any(c.limit == "start" for c in self.constraints)

    def resolved(self, start_values: Mapping[str, Optional[float]]) -> "Problem":
        """The constraints with ``start`` limits replaced by the start design's values."""
        values = {k: (math.nan if v is None else v) for k, v in start_values.items()}
        return dataclasses.replace(self, constraints=tuple(c.resolved(values) for c in self.constraints))

    def assess(self, record: dict) -> Assessment:
        values = record.get("values") or {}
        scores = tuple(_nan(values.get(o.measure)) if o.sense == "min" else -_nan(values.get(o.measure))
                       for o in self.objectives)
        if record.get("status") != "ok":
            return Assessment(tuple(math.nan for _ in scores), 1.0)
        violation = sum(c.violation(values.get(c.measure)) for c in self.constraints if c.limit != "start")
        return Assessment(scores, float(violation))

    def header(self) -> dict:
        """What a resumed run must share with the original one (JSON)."""
        return {"family": self.family.describe(), "objectives": [dataclasses.asdict(o) for o in self.objectives],
                "constraints": [c.text() for c in self.constraints], "settings": dataclasses.asdict(self.settings),
                "task_space": dataclasses.asdict(self.task_space) if self.task_space else None,
                "custom_measures": {k: _describe(v) for k, v in self.custom_measures.items()}}


def _nan(value) -> float:
    return math.nan if value is None else float(value)


def _describe(function) -> str:
    """A callable's import path, and its fields when it is a dataclass (so a resumed run notices a
    changed target)."""
    name = f"{getattr(function, '__module__', '?')}.{getattr(function, '__qualname__', type(function).__qualname__)}"
    return f"{name} {function!r}" if dataclasses.is_dataclass(function) else name
