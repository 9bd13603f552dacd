"""Kinematic evaluation (paper section III): working area over an orientation cone, averaged metrics,
cross-section maps.

The computation is C++ (``hexapod.evaluate_workspace``); this module chooses settings, slices
planes and summarises. The command is ``hexapod evaluate``; the paper's reproduction and sensitivity
study (TABLE I / TABLE II, Fig. 5) is ``hexapod evaluate --sensitivity`` (``hexapod.studies.evaluation_study``).
Angles are degrees here (settings named ``*_deg``), radians in the C++ options.
"""
from __future__ import annotations

import dataclasses
import math
import re
from typing import Any, Callable, Optional, Sequence

import numpy as np

from . import _core
from .files import atomic_path

__all__ = ["EvaluationSettings", "Evaluation", "Section", "evaluate", "cross_section", "parse_map",
           "parse_orientations", "PAPER_TABLE", "LIMIT_NAMES"]

LIMIT_NAMES = {int(v): k.lower() for k, v in _core.PointLimit.__members__.items()}

# TABLE I (working-area volume) and TABLE II (averages over the working area) of the paper.
PAPER_TABLE = {
    "paper-type1": {"volume": 16919.0, "kappa": 1.835, "sigma_min": 1.022, "det_j": 5.842},
    "paper-type2": {"volume": 16677.0, "kappa": 2.655, "sigma_min": 1.225, "det_j": 51.177},
}

Progress = Callable[[int, int], None]


@dataclasses.dataclass
class EvaluationSettings:
    """Every open point of the paper as a parameter; the defaults are the project's choices."""

    step: float = 1.0                 #: grid step (length units); volume = points * step^3
    cone_deg: float = 45.0            #: phi_max, half-angle of the cone of tool axes
    tilt_levels: int = 3              #: rings of tool axes at phi_max * k / tilt_levels, k = 1..
    azimuths: int = 16                #: axes per ring (plus the vertical axis): 1 + 3*16 = 49
    spin_search: bool = True          #: the 6th-DOF rule: spin 0 first, then +-spin_step ... +-spin_range
    spin_range_deg: float = 60.0
    spin_step_deg: float = 5.0
    characteristic_length: float = 0.0  #: divides the rotational Jacobian columns; 0 = the hexapod's own
    max_condition_number: float = 1000.0  #: poses above this count as singular (not feasible)
    #: strut diameter of the collision check for a model that has none (joint_limits.strut_diameter
    #: 0, as the paper presets: TABLE I gives none); 0 = no collision check for such a model. A model
    #: with its own strut diameter keeps it. The default 1 stays below the type-2 rail distance 3.5.
    assumed_strut_diameter: float = 1.0
    bounds: Optional[Sequence[Sequence[float]]] = None  #: ((x0, y0, z0), (x1, y1, z1)); None = automatic
    threads: int = 0                  #: 0 = all cores

    @property
    def orientations(self) -> int:
        return 1 + self.tilt_levels * self.azimuths

    def options(self) -> "_core.WorkspaceOptions":
        d = self.assumed_strut_diameter
        if isinstance(d, bool) or not isinstance(d, (int, float)) or not (math.isfinite(d) and d >= 0):
            raise _core.HexapodError(f"assumed_strut_diameter must be finite and >= 0 (got {d!r})")
        o = _core.WorkspaceOptions()
        o.step = float(self.step)
        o.cone_half_angle = math.radians(self.cone_deg)
        o.tilt_levels, o.azimuths = int(self.tilt_levels), int(self.azimuths)
        o.spin_search = bool(self.spin_search)
        o.spin_range = math.radians(self.spin_range_deg)
        o.spin_step = math.radians(self.spin_step_deg)
        o.characteristic_length = float(self.characteristic_length)
        o.max_condition_number = float(self.max_condition_number)
        o.threads = int(self.threads)
        if self.bounds is not None:
            lower, upper = (np.asarray(b, dtype=float) for b in self.bounds)
            if lower.shape != (3,) or upper.shape != (3,):
                raise _core.HexapodError(f"bounds must be ((x0, y0, z0), (x1, y1, z1)) (got {self.bounds!r})")
            o.auto_bounds, o.lower, o.upper = False, lower, upper
        o.validate()
        return o

    def replace(self, **changes: Any) -> "EvaluationSettings":
        return dataclasses.replace(self, **changes)

    def model_for(self, model):
        """The model the evaluation runs on: ``model`` itself, or, when it has no strut diameter,
        the same model with ``assumed_strut_diameter``."""
        if self.assumed_strut_diameter == 0 or model.joint_limits.strut_diameter > 0:
            return model
        return _with_strut_diameter(model, float(self.assumed_strut_diameter))


def _with_strut_diameter(model, diameter: float):
    """The same model with another strut diameter (every other field passed through unchanged, in
    radians; the constructors take the platform anchors in the plate frame)."""
    l = model.joint_limits
    limits = _core.JointLimits(base_half_angle=l.base_half_angle, platform_half_angle=l.platform_half_angle,
                               base_axes=l.base_axes, platform_axes=l.platform_axes, strut_diameter=diameter)
    plate = np.asarray(model.platform_anchors)
    if isinstance(model, _core.StewartPlatform):
        return _core.StewartPlatform(model.base_anchors, plate, min_length=model.min_length,
                                     max_length=model.max_length, tool_offset=model.tool_offset, joint_limits=limits)
    return _core.GuidewayHexapod(model.guide_start, model.guide_end, plate, strut_length=model.strut_length,
                                 tool_offset=model.tool_offset, branch=model.branch, joint_limits=limits)


@dataclasses.dataclass
class Evaluation:
    """One evaluated grid: the C++ result plus the settings that produced it."""

    result: Any  # hexapod.WorkspaceResult
    settings: EvaluationSettings

    def summary(self) -> dict:
        r = self.result
        limits = np.bincount(np.asarray(r.limit).ravel(), minlength=len(LIMIT_NAMES))
        pairs = r.inside_count * r.orientations
        return {
            "volume": r.volume,
            "points": int(r.inside_count),
            "grid_points": int(np.prod(r.shape)),
            "grid_shape": list(r.shape),
            "step": r.step,
            "orientations": r.orientations,
            "characteristic_length": r.characteristic_length,
            "kappa": _summary(r.condition_number_summary),
            "sigma_min": _summary(r.sigma_min_summary),
            "det_j": _summary(r.manipulability_summary),
            "spun_fraction": (r.spun_orientations / pairs) if pairs else 0.0,
            "outside_by_limit": {LIMIT_NAMES[i]: int(n) for i, n in enumerate(limits) if i and n},
        }

    def centroid_z(self) -> float:
        """Height of the working area's centroid, on the grid (NaN when the area is empty)."""
        inside = np.asarray(self.result.limit) == 0
        if not inside.any():
            return math.nan
        k = int(round(np.nonzero(inside)[2].mean()))
        return float(self.result.origin[2] + self.result.step * k)


def _summary(s) -> dict:
    return {"mean": s.mean, "min": s.min, "max": s.max}


def evaluate(model, settings: EvaluationSettings = EvaluationSettings(), progress: Optional[Progress] = None) -> Evaluation:
    """Working area and averaged metrics of a StewartPlatform or GuidewayHexapod (with
    ``settings.assumed_strut_diameter`` when the model has no strut diameter)."""
    options = settings.options()
    return Evaluation(_core.evaluate_workspace(settings.model_for(model), options, progress), settings)


@dataclasses.dataclass
class Section:
    """Per-point averages over a plane ``axis = value``; arrays indexed [iu, iv] over (u, v)."""

    axis: str
    value: float
    u_name: str
    v_name: str
    u: np.ndarray
    v: np.ndarray
    kappa: np.ndarray
    sigma_min: np.ndarray
    det_j: np.ndarray
    limit: np.ndarray
    step: float

    @property
    def inside(self) -> np.ndarray:
        return self.limit == 0

    @property
    def area(self) -> float:
        return float(self.inside.sum()) * self.step ** 2

    def to_json(self) -> dict:
        nan_to_none = lambda a: [[None if not np.isfinite(x) else float(x) for x in row] for row in a]  # noqa: E731
        return {"axis": self.axis, "value": self.value, "u_name": self.u_name, "v_name": self.v_name,
                "u": self.u.tolist(), "v": self.v.tolist(), "step": self.step, "area": self.area,
                "kappa": nan_to_none(self.kappa), "sigma_min": nan_to_none(self.sigma_min),
                "limit": self.limit.tolist()}


_AXES = {"x": 0, "y": 1, "z": 2}


def parse_map(text: str) -> tuple[str, float]:
    """``"z=48"`` -> ("z", 48.0)."""
    match = re.fullmatch(r"\s*([xyz])\s*=\s*([-+0-9.eE]+)\s*", text or "")
    if not match:
        raise _core.HexapodError(f"--map must look like z=VALUE, x=VALUE or y=VALUE (got {text!r})")
    try:
        return match.group(1), float(match.group(2))
    except ValueError:
        raise _core.HexapodError(f"--map value is not a number (got {text!r})") from None


MAX_TILT_LEVELS = 1000   # WorkspaceOptions limits (validate() in workspace.cpp)
MAX_AZIMUTHS = 10000


def _capped(text: str, limit: int = 40) -> str:
    """repr of a user string, cut to `limit` characters: an error message never repeats a huge value."""
    return repr(text if len(text) <= limit else text[:limit] + "...")


def parse_orientations(text: str) -> tuple[int, int]:
    """``"3x16"`` -> (3, 16) rings x azimuths; ``"N"`` -> at least N axes: 3 rings (2 when that gives
    exactly N) with enough azimuths; ``"1"`` -> the vertical axis only."""
    text = str(text).strip().lower()
    if len(text) > 40:  # also keeps int() below the interpreter's 4300-digit limit
        raise _core.HexapodError(f"--orientations must be a count >= 1 or RINGSxAZIMUTHS like 3x16 (got {_capped(text)})")
    match = re.fullmatch(r"(\d+)\s*x\s*(\d+)", text)
    if match:
        rings, azimuths = int(match.group(1)), int(match.group(2))
        if rings > MAX_TILT_LEVELS or not 1 <= azimuths <= MAX_AZIMUTHS:
            raise _core.HexapodError(f"--orientations RINGSxAZIMUTHS: RINGS must lie in [0, {MAX_TILT_LEVELS}] and "
                                     f"AZIMUTHS in [1, {MAX_AZIMUTHS}] (got {_capped(text)})")
        return rings, azimuths
    if not text.isdigit() or int(text) < 1:
        raise _core.HexapodError(f"--orientations must be a count >= 1 or RINGSxAZIMUTHS like 3x16 (got {_capped(text)})")
    n = int(text)
    if n > 1 + 3 * MAX_AZIMUTHS:
        raise _core.HexapodError(f"--orientations: a count must lie in [1, {1 + 3 * MAX_AZIMUTHS}] "
                                 f"(3 rings of at most {MAX_AZIMUTHS} azimuths; got {_capped(text)})")
    if n == 1:
        return 0, 1
    rings = 2 if (n - 1) % 3 and (n - 1) % 2 == 0 else min(3, n - 1)
    return rings, math.ceil((n - 1) / rings)


def cross_section(model, settings: EvaluationSettings, axis: str = "z", value: float = 0.0,
                  progress: Optional[Progress] = None) -> Section:
    """κ, σ_min and |det J| over the plane ``axis = value`` (the other two axes span the default
    bounds of the hexapod, or ``settings.bounds``)."""
    if axis not in _AXES:
        raise _core.HexapodError(f"section axis must be x, y or z (got {axis!r})")
    if not math.isfinite(value):
        raise _core.HexapodError(f"section value must be finite (got {value!r})")
    if settings.bounds is not None:
        lower, upper = (np.array(b, dtype=float) for b in settings.bounds)
    else:
        # the automatic box of a 3-D run at this step (C++ snaps it), so the plane is a slice of that grid
        lower, upper = (np.array(b, dtype=float) for b in _core.default_bounds(model, step=settings.step))
    k = _AXES[axis]
    lower[k] = upper[k] = value
    evaluation = evaluate(model, settings.replace(bounds=(lower, upper)), progress)
    r = evaluation.result
    others = [i for i in range(3) if i != k]
    squeeze = lambda a: np.squeeze(np.asarray(a), axis=k).copy()  # noqa: E731
    coords = [r.origin[i] + r.step * np.arange(r.shape[i]) for i in others]
    names = "xyz"
    return Section(axis=axis, value=value, u_name=names[others[0]], v_name=names[others[1]], u=coords[0],
                   v=coords[1], kappa=squeeze(r.condition_number), sigma_min=squeeze(r.sigma_min),
                   det_j=squeeze(r.manipulability), limit=squeeze(r.limit), step=r.step)


def plot_section(section: Section, path, title: str = "") -> None:
    """Fig. 5-style figure: κ and σ_min maps side by side, working-area boundary in black."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), constrained_layout=True)
    inside = section.inside.T.astype(float)
    extent_u = (section.u[0] - section.step / 2, section.u[-1] + section.step / 2)
    extent_v = (section.v[0] - section.step / 2, section.v[-1] + section.step / 2)
    cols = np.nonzero(section.inside.any(axis=1))[0]
    rows = np.nonzero(section.inside.any(axis=0))[0]
    for ax, data, label, cmap in ((axes[0], section.kappa, "condition number κ (lower is better)", "viridis_r"),
                                  (axes[1], section.sigma_min, "σ_min (higher is better)", "viridis")):
        mesh = ax.imshow(data.T, origin="lower", extent=(*extent_u, *extent_v), cmap=cmap, interpolation="nearest")
        if inside.any() and inside.min() < 1 and min(inside.shape) > 1:
            ax.contour(section.u, section.v, inside, levels=[0.5], colors="black", linewidths=1.0)
        fig.colorbar(mesh, ax=ax, shrink=0.9, label=label)
        ax.set_xlabel(f"{section.u_name} [length units]")
        ax.set_ylabel(f"{section.v_name} [length units]")
        ax.set_aspect("equal")
        if cols.size:  # zoom on the working area with a margin of a few steps
            margin = 4 * section.step
            ax.set_xlim(section.u[cols[0]] - margin, section.u[cols[-1]] + margin)
            ax.set_ylim(section.v[rows[0]] - margin, section.v[rows[-1]] + margin)
    fig.suptitle(title or f"cross-section {section.axis} = {section.value:g} (area {section.area:g})")
    with atomic_path(path) as tmp:  # no half-written PNG on Ctrl-C
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
