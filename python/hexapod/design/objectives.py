"""Objectives and constraints of a design search, on the measures of one design's evaluation.

Measures (all from ``hexapod.evaluation.evaluate`` with the run's ``EvaluationSettings``):

========================  ======  ==========================================================
``volume``                max     working-area volume (``summary()["volume"]``)
``kappa``                 min     mean condition number over the working area (``summary()["kappa"]["mean"]``)
``gci``                   max     global conditioning index: mean of 1/κ over the working-area points
                                  (κ of a point = its average over the tool axes); 0 for an empty area
``sigma_min_worst``       max     the smallest per-point σ_min over the working area
                                  (``summary()["sigma_min"]["min"]``); 0 for an empty area
``task_coverage``         max     fraction of the required task space (a box or cylinder of
                                  positions x a cone of tool axes, ``TaskSpace``) inside the working
                                  area; 1 = fully inside
========================  ======  ==========================================================

Unit invariance: κ, GCI and σ_min use the Jacobian with its rotational columns divided by
``EvaluationSettings.characteristic_length``; the default 0 takes each design's own characteristic
length (its mean platform-joint radius), which makes the Jacobian dimensionless and these measures
invariant to the length unit and to scaling the whole design; ``characteristic_length=1`` gives the
raw Jacobian (κ then changes with the unit). A user measure is any picklable callable
``f(model, evaluation, parameters) -> float`` (``parameters``: the design's values by name) passed in ``custom_measures``; a callable with the attribute
``needs_evaluation = False`` gets ``evaluation=None`` unless a built-in measure needed one anyway.

Any measure can be the objective (``Objective``) or a constraint (``Constraint``, e.g.
``kappa <= start``: no worse than the start design). κ of an empty working area is undefined (NaN):
such a design is infeasible.
"""
from __future__ import annotations

import dataclasses
import math
import re
from typing import Optional, Sequence, Tuple, Union

import numpy as np

from .._core import HexapodError
from .checks import real

__all__ = ["MEASURES", "Objective", "Constraint", "TaskSpace", "parse_constraint", "parse_task_space"]

_MAX_COORDINATE = 1e100  # kMaxCoordinate of the C++ set-up checks

#: Built-in measures and the sense that is better.
MEASURES = {"volume": "max", "kappa": "min", "gci": "max", "sigma_min_worst": "max", "task_coverage": "max"}


@dataclasses.dataclass(frozen=True)
class Objective:
    """A measure to minimise or maximise (``sense`` None = the measure's natural sense)."""

    measure: str
    sense: Optional[str] = None

    def __post_init__(self):
        if self.sense is None:
            if self.measure not in MEASURES:
                raise HexapodError(f"unknown measure {self.measure!r} (built-in: {', '.join(MEASURES)}; a custom "
                                   f"measure needs Objective(name, sense='min' or 'max'))")
            object.__setattr__(self, "sense", MEASURES[self.measure])
        if self.sense not in ("min", "max"):
            raise HexapodError(f"objective {self.measure!r}: sense must be 'min' or 'max' (got {self.sense!r})")

    def score(self, value: float) -> float:
        """The value as a quantity to minimise (NaN stays NaN)."""
        return float(value) if self.sense == "min" else -float(value)

    def better(self, a: float, b: float) -> bool:
        return self.score(a) < self.score(b)


@dataclasses.dataclass(frozen=True)
class Constraint:
    """``measure <= limit`` or ``measure >= limit``; ``limit`` "start" = the start design's value."""

    measure: str
    op: str
    limit: Union[float, str]

    def __post_init__(self):
        if self.op not in ("<=", ">="):
            raise HexapodError(f"constraint on {self.measure!r}: operator must be <= or >= (got {self.op!r})")
        if isinstance(self.limit, str):
            if self.limit != "start":
                raise HexapodError(f"constraint on {self.measure!r}: limit must be a number or 'start' "
                                   f"(got {self.limit!r})")
        else:
            limit = real(self.limit, f"constraint on {self.measure!r}: limit")
            if not math.isfinite(limit):
                raise HexapodError(f"constraint on {self.measure!r}: limit must be finite (got {limit!r})")
            object.__setattr__(self, "limit", limit)

    def resolved(self, start_values: dict) -> "Constraint":
        if self.limit != "start":
            return self
        value = start_values.get(self.measure)
        if value is None or not math.isfinite(value):
            raise HexapodError(f"constraint {self.measure} {self.op} start: the start design's {self.measure} "
                               f"is undefined (got {value!r})")
        return Constraint(self.measure, self.op, float(value))

    def violation(self, value: Optional[float]) -> float:
        """How far the value is on the wrong side, relative to |limit| (0 = satisfied; 1 when the
        value is undefined)."""
        if value is None or not math.isfinite(value):
            return 1.0
        scale = max(abs(float(self.limit)), 1e-12)
        excess = (value - self.limit) if self.op == "<=" else (self.limit - value)
        return max(0.0, excess / scale)

    def signed(self, value: Optional[float]) -> float:
        """The ``fc(x) <= 0`` form (NLopt, pymoo), relative to |limit|; 1 when undefined."""
        if value is None or not math.isfinite(value):
            return 1.0
        scale = max(abs(float(self.limit)), 1e-12)
        return ((value - self.limit) if self.op == "<=" else (self.limit - value)) / scale

    def text(self) -> str:
        limit = self.limit if isinstance(self.limit, str) else f"{self.limit:.10g}"
        return f"{self.measure}{self.op}{limit}"


def parse_constraint(text: str) -> Constraint:
    """``"kappa<=start"``, ``"volume>=12000"``, ``"task_coverage>=1"``."""
    if not isinstance(text, str):
        raise TypeError(f"a constraint must be a Constraint or text like 'kappa<=start' (got {type(text).__name__})")
    match = re.fullmatch(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=)\s*(\S+)\s*", text or "")
    if not match:
        raise HexapodError(f"--constraint must look like MEASURE<=VALUE or MEASURE>=VALUE, VALUE a number "
                           f"or 'start' (got {text!r})")
    name, op, limit = match.groups()
    if name not in MEASURES:
        raise HexapodError(f"--constraint: unknown measure {name!r} (known: {', '.join(MEASURES)})")
    if limit != "start":
        try:
            limit = float(limit)
        except ValueError:
            raise HexapodError(f"--constraint {text!r}: limit must be a number or 'start'") from None
    return Constraint(name, op, limit)


@dataclasses.dataclass(frozen=True)
class TaskSpace:
    """Positions that must all be inside the working area, for every tool axis in a cone of
    half-angle ``cone_deg``: a box ``lower``..``upper`` or an upright cylinder (``shape="cylinder"``:
    centre ``(lower.x, lower.y)``, radius ``radius``, heights ``lower.z``..``upper.z``). Sampled on
    the run's grid step from ``lower`` (a box's lower corner and a cylinder's axis are grid points)."""

    shape: str
    lower: Tuple[float, float, float]
    upper: Tuple[float, float, float]
    cone_deg: float = 0.0
    radius: float = 0.0

    def __post_init__(self):
        if self.shape not in ("box", "cylinder"):
            raise HexapodError(f"task space shape must be 'box' or 'cylinder' (got {self.shape!r})")
        corners = []
        for what in ("lower", "upper"):
            corner = getattr(self, what)
            if isinstance(corner, (str, bytes, dict)) or not hasattr(corner, "__len__") or len(corner) != 3:
                raise HexapodError(f"task space: {what} must be 3 finite numbers (got {corner!r})")
            corners.append(tuple(real(v, f"task space: {what}[{i}]") for i, v in enumerate(corner)))
        cone, radius = real(self.cone_deg, "task space: cone_deg"), real(self.radius, "task space: radius")
        if not all(math.isfinite(v) for v in (*corners[0], *corners[1], cone, radius)):
            raise HexapodError(f"task space: corners must be 3 finite numbers each (got {self.lower!r}, {self.upper!r})")
        if not all(abs(v) <= _MAX_COORDINATE for v in (*corners[0], *corners[1], radius)):
            raise HexapodError(f"task space: coordinates and radius must lie within +-1e100 (the largest accepted "
                               f"coordinate; got {self.lower!r}, {self.upper!r}, radius {radius!r})")
        for name, value in zip(("lower", "upper", "cone_deg", "radius"), (*corners, cone, radius)):
            object.__setattr__(self, name, value)
        if any(u < lo for lo, u in zip(self.lower, self.upper)):
            raise HexapodError(f"task space: upper {self.upper!r} must not be below lower {self.lower!r}")
        if not 0 <= self.cone_deg < 90:
            raise HexapodError(f"task space: cone_deg must lie in [0, 90) (got {self.cone_deg!r})")
        if self.shape == "cylinder" and not self.radius > 0:
            raise HexapodError(f"task space: a cylinder needs radius > 0 (got {self.radius!r})")

    def bounds(self, step: float):
        """The grid box: a box's own corners; a cylinder's axis on grid points (so that a radius
        below the step still samples the axis)."""
        if self.shape == "box":
            return np.array(self.lower, float), np.array(self.upper, float)
        cx, cy, z0 = self.lower
        half = step * math.floor(self.radius / step + 1e-9)
        return np.array([cx - half, cy - half, z0]), np.array([cx + half, cy + half, self.upper[2]])

    def mask(self, points: np.ndarray, step: float) -> np.ndarray:
        """Which grid points (N, 3) belong to the task space."""
        if self.shape == "box":
            return np.ones(len(points), dtype=bool)
        d2 = (points[:, 0] - self.lower[0]) ** 2 + (points[:, 1] - self.lower[1]) ** 2
        return d2 <= self.radius ** 2 + 1e-9 * step


def parse_task_space(box: Optional[Sequence[float]] = None, cylinder: Optional[Sequence[float]] = None,
                     cone_deg: float = 0.0) -> Optional[TaskSpace]:
    """From the CLI: ``--task-box X0 Y0 Z0 X1 Y1 Z1`` or ``--task-cylinder CX CY R Z0 Z1``."""
    if box is not None and cylinder is not None:
        raise HexapodError("give either --task-box or --task-cylinder, not both")
    if box is not None:
        return TaskSpace("box", tuple(box[:3]), tuple(box[3:]), cone_deg)
    if cylinder is not None:
        cx, cy, r, z0, z1 = cylinder
        return TaskSpace("cylinder", (cx, cy, z0), (cx, cy, z1), cone_deg, r)
    return None


def gci(evaluation) -> float:
    """Mean of 1/κ over the working-area points (0 when the area is empty)."""
    kappa = np.asarray(evaluation.result.condition_number)
    inside = np.asarray(evaluation.result.limit) == 0
    return float(np.mean(1.0 / kappa[inside])) if inside.any() else 0.0


def from_summary(name: str, summary: dict, evaluation) -> float:
    """A built-in measure (not task_coverage) of one evaluation."""
    if name == "volume":
        return float(summary["volume"])
    if name == "kappa":
        return float(summary["kappa"]["mean"]) if summary["points"] else math.nan
    if name == "sigma_min_worst":
        return float(summary["sigma_min"]["min"]) if summary["points"] else 0.0
    if name == "gci":
        return gci(evaluation)
    raise HexapodError(f"unknown measure {name!r}")


def task_coverage(model, task: TaskSpace, settings) -> float:
    """Fraction of the task space's grid points inside the working area of ``task.cone_deg``."""
    from ..evaluation import evaluate

    lower, upper = task.bounds(settings.step)
    if task.cone_deg > 0:
        task_settings = settings.replace(bounds=(lower, upper), cone_deg=task.cone_deg)
    else:  # the vertical tool axis only
        task_settings = settings.replace(bounds=(lower, upper), tilt_levels=0)
    ev = evaluate(model, task_settings)
    r = ev.result
    shape = tuple(r.shape)
    idx = np.stack(np.meshgrid(*[np.arange(n) for n in shape], indexing="ij"), axis=-1).reshape(-1, 3)
    points = np.asarray(r.origin) + r.step * idx
    wanted = task.mask(points, r.step)
    if not wanted.any():
        raise HexapodError(f"the task space holds no grid point at step {settings.step:g}: use a smaller --step")
    inside = np.asarray(r.limit).reshape(-1) == 0
    return float(inside[wanted].mean())
