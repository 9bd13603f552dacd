"""Kinematic calibration (docs/calibration.md): identify a real machine's joint positions and sensor
offsets from measured poses and the leg readings at them.

The algorithm is C++ (``hexapod._core.calibrate``: Levenberg-Marquardt, analytic Jacobians, rank
test); this module adds the Python shape: keyword options, the :class:`CalibrationResult`, the
measurement CSV files, the calibrated geometry file and a residual plot (matplotlib, lazily).
"""
from __future__ import annotations

import csv
import dataclasses
import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from . import _core
from ._core import HexapodError

__all__ = ["CalibrationResult", "calibrate", "select_calibration_poses", "calibration_candidates",
           "calibration_design", "read_measurements", "write_measurements", "calibrated_geometry",
           "plot_residuals", "MeasurementFileError"]


class MeasurementFileError(HexapodError):
    """A measurement CSV file is malformed; the message names the file, the line and the column."""


@dataclasses.dataclass(frozen=True)
class CalibrationResult:
    """What :func:`calibrate` found. Vectors over parameters follow ``parameter_names`` (the free ones).

    Residuals are in reading units (strut lengths; slider parameters for the guideway hexapod) for
    ``residual="lengths"``, and in units of the measurement noise for ``residual="poses"``.
    """

    model: Any                       # the calibrated StewartPlatform / GuidewayHexapod (nominal if not solved)
    rms_before: float
    rms_after: float
    parameters: np.ndarray           # identified values of the free parameters
    std: np.ndarray                  # their standard deviations (residual covariance); NaN if not solved
    singular_values: np.ndarray      # of the identification Jacobian, descending
    parameter_names: list[str]
    nominal_parameters: np.ndarray
    covariance: np.ndarray
    status: Any                      # hexapod.CalibrationStatus
    message: str                     # why not solved (rank-deficient: the unidentifiable combinations)
    unidentifiable: list[str]        # one line per unidentifiable combination
    null_space: np.ndarray           # their basis (n, k)
    max_before: float
    max_after: float
    noise_estimate: float            # sqrt(SSR / (m - n)) at the solution
    residuals_before: np.ndarray     # (N, 6)
    residuals_after: np.ndarray      # (N, 6)
    weights: np.ndarray              # (N,) robust weights
    worst_poses: list[int]           # poses with the largest residuals after, largest first
    iterations: int

    def __repr__(self) -> str:
        return (f"CalibrationResult(status={self.status.name}, parameters={len(self.parameter_names)}, "
                f"rms_before={self.rms_before:.6g}, rms_after={self.rms_after:.6g}, iterations={self.iterations})")

    @property
    def solved(self) -> bool:
        """False when the problem was rank-deficient or FK failed (the model is then the nominal one)."""
        return int(self.status) >= 0

    def table(self) -> str:
        """The before/after summary and the worst poses, as printed by ``hexapod calibrate``."""
        lines = [f"{'':<22}{'before':>14}{'after':>14}",
                 f"{'RMS residual':<22}{self.rms_before:>14.6g}{self.rms_after:>14.6g}",
                 f"{'max |residual|':<22}{self.max_before:>14.6g}{self.max_after:>14.6g}"]
        if self.solved:
            lines.append(f"{'noise estimate':<22}{'':>14}{self.noise_estimate:>14.6g}")
            sv = self.singular_values
            lines.append(f"singular values: max {sv[0]:.4g}, min {sv[-1]:.4g} (condition {sv[0] / sv[-1]:.3g})")
        per_pose = np.sqrt(np.mean(self.residuals_after ** 2, axis=1))
        worst = ", ".join(f"{k} ({per_pose[k]:.3g})" for k in self.worst_poses)
        lines.append(f"largest residuals after (pose: RMS): {worst}")
        return "\n".join(lines)

    def parameter_table(self) -> str:
        """Nominal, identified, change and standard deviation of every free parameter."""
        lines = [f"{'parameter':<24}{'nominal':>14}{'identified':>14}{'change':>12}{'std':>12}"]
        for name, a, b, s in zip(self.parameter_names, self.nominal_parameters, self.parameters, self.std):
            lines.append(f"{name:<24}{a:>14.6f}{b:>14.6f}{b - a:>12.4g}{s:>12.3g}")
        return "\n".join(lines)


_RESIDUALS = {"lengths": _core.CalibrationResidual.LENGTHS, "poses": _core.CalibrationResidual.POSES}
_LOSSES = {"linear": _core.CalibrationLoss.LINEAR, "huber": _core.CalibrationLoss.HUBER,
           "cauchy": _core.CalibrationLoss.CAUCHY}


def _choice(value: Any, table: dict[str, Any], name: str) -> Any:
    if isinstance(value, str):
        if value.lower() not in table:
            raise HexapodError(f"{name} must be one of {', '.join(table)} (got {value!r})")
        return table[value.lower()]
    if value not in table.values():
        raise TypeError(f"{name} must be a string or a hexapod enum (got {value!r})")
    return value


def calibrate(nominal, poses, lengths, *, free_parameters: Sequence[str] | None = None, residual: str = "lengths",
              position_noise: float | None = None, rotation_noise: float | None = None, loss: str = "linear",
              loss_scale: float | None = None, max_iterations: int = 100, tolerance: float = 1e-12,
              rank_tolerance: float = 1e-6, num_worst: int = 5) -> CalibrationResult:
    """Identifies ``nominal``'s parameters from measured poses (N,4,4) (or (N,6) x y z roll pitch yaw)
    and the leg readings (N,6) at them.

    ``free_parameters``: names (``"base_anchors[0].x"``), points (``"platform_anchors[3]"``), groups
    (``"base_anchors"``, ``"platform_anchors"``, ``"length_offsets"``; guideway ``"guide_start"``,
    ``"guide_end"``, ``"strut_length"``) or ``"all"``; ``"-name"`` removes. Default: all 42
    (Stewart), everything but the offsets (guideway); removals alone apply to the default. ``residual="poses"`` minimises FK pose errors
    weighted by ``position_noise`` (length) and ``rotation_noise`` (radians). ``loss``: ``"linear"``,
    ``"huber"`` or ``"cauchy"`` (robust, per pose; ``loss_scale`` in residual units, default 2.5 times
    a robust noise estimate). A rank-deficient design is not solved: ``result.solved`` is False and
    ``result.message`` names the combinations that cannot be identified.
    """
    options = _core.CalibrationOptions()
    if free_parameters is not None:
        if isinstance(free_parameters, str):
            free_parameters = [free_parameters]
        options.free_parameters = list(free_parameters)
    options.residual = _choice(residual, _RESIDUALS, "residual")
    if position_noise is not None:
        options.position_noise = float(position_noise)
    if rotation_noise is not None:
        options.rotation_noise = float(rotation_noise)
    options.loss = _choice(loss, _LOSSES, "loss")
    if loss_scale is not None:
        options.loss_scale = float(loss_scale)
    options.max_iterations = int(max_iterations)
    options.tolerance = float(tolerance)
    options.rank_tolerance = float(rank_tolerance)
    options.num_worst = int(num_worst)
    r = _core.calibrate(nominal, poses, lengths, options)
    return CalibrationResult(
        model=r.model, rms_before=r.rms_before, rms_after=r.rms_after, parameters=np.asarray(r.parameters),
        std=np.asarray(r.std), singular_values=np.asarray(r.singular_values), parameter_names=list(r.parameter_names),
        nominal_parameters=np.asarray(r.nominal_parameters), covariance=np.asarray(r.covariance), status=r.status,
        message=r.message, unidentifiable=list(r.unidentifiable), null_space=np.asarray(r.null_space),
        max_before=r.max_before, max_after=r.max_after, noise_estimate=r.noise_estimate,
        residuals_before=np.asarray(r.residuals_before), residuals_after=np.asarray(r.residuals_after),
        weights=np.asarray(r.weights), worst_poses=list(r.worst_poses), iterations=r.iterations)


def calibration_candidates(model, count: int = 500, max_angle: float = math.radians(15.0),
                           radius: float | None = None, seed: int = 1) -> np.ndarray:
    """Random feasible poses (N,4,4) around the home pose: positions in a box of half-width
    ``radius`` (default 0.3 of the stroke / of the mean guideway length), roll, pitch and yaw
    within ``max_angle`` radians."""
    options = _core.CandidateOptions()
    options.count, options.max_angle, options.seed = int(count), float(max_angle), int(seed)
    if radius is not None:
        options.radius = float(radius)
    return _core.calibration_candidates(model, options)


def select_calibration_poses(model, candidates=None, k: int = 30, free_parameters: Sequence[str] | None = None):
    """D-optimal choice of ``k`` poses (``hexapod.CalibrationDesign``: ``.indices`` into the
    candidates, ``.log_det``, ``.observability_index``, ``.sigma_min``, ``.condition_number``).
    ``candidates`` default: :func:`calibration_candidates` of the model."""
    if candidates is None:
        candidates = calibration_candidates(model)
    return _core.select_calibration_poses(model, candidates, int(k), list(free_parameters or []))


def calibration_design(model, poses, free_parameters: Sequence[str] | None = None, rank_tolerance: float = 1e-6):
    """The identifiability (``hexapod.CalibrationDesign``) of a given set of poses."""
    return _core.calibration_design(model, poses, list(free_parameters or []), float(rank_tolerance))


# --- measurement files ---------------------------------------------------------------------------

_READINGS = [f"q{i}" for i in range(1, 7)]
_XYZ_RPY = ["x", "y", "z", "roll", "pitch", "yaw"]
_XYZ_RPY_DEG = ["x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"]
_MATRIX = [f"t{i}{j}" for i in range(3) for j in range(4)]  # the rows of the 4x4 above (0 0 0 1)


def read_measurements(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Reads a measurement CSV file: poses (N,4,4) and readings (N,6).

    The first non-comment line names the columns (comma, semicolon, tab or space separated; ``#``
    starts a comment line). Readings: ``q1 .. q6``. Poses: ``x y z roll pitch yaw`` (radians;
    R = Rz(yaw) Ry(pitch) Rx(roll)), or ``roll_deg pitch_deg yaw_deg`` for degrees, or the 4x4 row
    form ``t00 t01 t02 t03 t10 .. t23`` (the top three rows of T_base_tool). Extra columns are ignored.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise MeasurementFileError(f"{path}: cannot read: {error}") from None
    lines = [(n, line) for n, line in enumerate(text.splitlines(), 1) if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise MeasurementFileError(f"{path}: no header line (columns x y z roll pitch yaw q1..q6)")
    header_line = lines[0][1]
    delimiter = next((d for d in (",", ";", "\t") if d in header_line), " ")

    def split(line: str) -> list[str]:
        if delimiter == " ":
            return line.split()
        return [c.strip() for c in next(csv.reader([line], delimiter=delimiter))]

    header = split(header_line)
    column = {name: i for i, name in enumerate(header)}
    for form in (_XYZ_RPY, _XYZ_RPY_DEG, _MATRIX):
        if all(c in column for c in form):
            break
    else:
        raise MeasurementFileError(f"{path}: the header needs x y z roll pitch yaw (or roll_deg pitch_deg yaw_deg, "
                                   f"or t00 .. t23) and q1 .. q6; got {' '.join(header)}")
    missing = [c for c in _READINGS if c not in column]
    if missing:
        raise MeasurementFileError(f"{path}: the header lacks {', '.join(missing)}")
    pose_values, readings = [], []
    for number, line in lines[1:]:
        cells = split(line)
        try:
            row = [float(cells[column[c]]) for c in form + _READINGS]
        except IndexError:
            raise MeasurementFileError(f"{path}:{number}: expected {len(header)} columns, got {len(cells)}") from None
        except ValueError as error:
            raise MeasurementFileError(f"{path}:{number}: not a number ({error})") from None
        if not all(math.isfinite(v) for v in row):
            raise MeasurementFileError(f"{path}:{number}: non-finite value")
        pose_values.append(row[: len(form)])
        readings.append(row[len(form):])
    if not readings:
        raise MeasurementFileError(f"{path}: no measurement rows after the header")
    values = np.array(pose_values)
    if form is _MATRIX:
        poses = np.tile(np.eye(4), (len(values), 1, 1))
        poses[:, :3, :] = values.reshape(-1, 3, 4)
    else:
        if form is _XYZ_RPY_DEG:
            values[:, 3:] = np.radians(values[:, 3:])
        poses = np.array([_core.pose_from_xyz_rpy(v) for v in values])
    return poses, np.array(readings)


def write_measurements(path: str | Path, poses, lengths, form: str = "xyz_rpy") -> None:
    """Writes poses (N,4,4) and readings (N,6) in the format :func:`read_measurements` reads;
    ``form`` is ``"xyz_rpy"`` (radians) or ``"matrix"``."""
    poses = np.asarray(poses, dtype=float)
    lengths = np.asarray(lengths, dtype=float)
    if form == "xyz_rpy":
        header, rows = _XYZ_RPY, [_core.xyz_rpy_from_pose(T) for T in poses]
    elif form == "matrix":
        header, rows = _MATRIX, [T[:3, :].reshape(-1) for T in poses]
    else:
        raise HexapodError(f"form must be 'xyz_rpy' or 'matrix' (got {form!r})")
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write("# hexapod calibration measurements (docs/calibration.md)\n")
        f.write(",".join(header + _READINGS) + "\n")
        for pose_row, q in zip(rows, lengths):
            f.write(",".join(repr(float(v)) for v in list(pose_row) + list(q)) + "\n")


def calibrated_geometry(nominal_spec, model, name: str | None = None):
    """The geometry file (general form, with ``[sensors]``) of a calibrated model, keeping the
    nominal file's stroke, tool offset and joint limits."""
    from .geometry_io import parse_geometry

    rows = lambda a: [[float(x) for x in row] for row in np.asarray(a)]  # noqa: E731
    tool = np.asarray(model.tool_offset, dtype=float)
    plate = np.asarray(model.platform_anchors)  # plate frame, as the file holds them
    if nominal_spec.type == "stewart":
        values = {"base_anchors": rows(model.base_anchors), "platform_anchors": rows(plate),
                  "min_length": float(model.min_length), "max_length": float(model.max_length),
                  "tool_offset": [float(x) for x in tool]}
    else:
        values = {"guide_start": rows(model.guide_start), "guide_end": rows(model.guide_end),
                  "platform_anchors": rows(plate), "strut_length": float(model.strut_length),
                  "tool_offset": [float(x) for x in tool],
                  "branch": "near_start" if model.branch == _core.SliderBranch.NEAR_START else "near_end"}
    if nominal_spec.form == "geometry":
        limits = {k: v for k, v in nominal_spec.joint_limits.items() if v is not None}
    else:
        v = nominal_spec.values
        limits = {"base_half_angle_deg": v["joint_half_angle_deg"], "platform_half_angle_deg": v["joint_half_angle_deg"],
                  "strut_diameter": v["strut_diameter"]}
    raw = {"type": nominal_spec.type, "geometry": values, "joint_limits": limits,
           "sensors": {"length_offsets": [float(x) for x in model.length_offsets]}}
    label = name if name is not None else (f"{nominal_spec.name} (calibrated)" if nominal_spec.name else "calibrated")
    raw["name"] = label
    return parse_geometry(raw, source="calibrated model")


def plot_residuals(result: CalibrationResult, path: str | Path | None = None):
    """Per-pose RMS residual before and after calibration, and the distribution of the residual
    entries after. Returns the matplotlib figure (saved to ``path`` when given)."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    before = np.sqrt(np.mean(result.residuals_before ** 2, axis=1))
    after = np.sqrt(np.mean(result.residuals_after ** 2, axis=1))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    index = np.arange(len(before))
    ax1.semilogy(index, before, "o", ms=3, label=f"before (RMS {result.rms_before:.3g})")
    ax1.semilogy(index, np.maximum(after, 1e-300), "o", ms=3, label=f"after (RMS {result.rms_after:.3g})")
    for k in result.worst_poses:
        ax1.annotate(str(k), (k, after[k]), fontsize=7)
    ax1.set_xlabel("pose")
    ax1.set_ylabel("RMS residual of the pose")
    ax1.legend()
    ax2.hist(result.residuals_after.reshape(-1), bins=40)
    ax2.set_xlabel("residual after calibration")
    ax2.set_ylabel("count")
    fig.suptitle("calibration residuals" + ("" if result.solved else " (not solved: " + str(result.status) + ")"))
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig
