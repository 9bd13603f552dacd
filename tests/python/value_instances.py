"""One small instance of every value class of hexapod._core (models, options, results), shared by
test_pickle.py and test_enums_repr.py. Each is built with non-default values where it has any, so a
round trip that dropped a field would show."""
from __future__ import annotations

import enum
import functools

import numpy as np

import hexapod as hx


def stewart_with_tool() -> hx.StewartPlatform:
    """A platform whose tool offset and joint limits are not the defaults."""
    return hx.StewartPlatform.from_parameters(alpha=0.3, beta=0.2, tool_length=7.5, joint_half_angle=0.9,
                                              strut_diameter=1.5)


def guideway_with_tool() -> hx.GuidewayHexapod:
    g = hx.GuidewayHexapod.from_parameters(tool_length=4.0, joint_half_angle=1.2, strut_diameter=1.0)
    return hx.GuidewayHexapod(g.guide_start, g.guide_end, g.platform_anchors, g.strut_length,
                              tool_offset=[0.5, -0.25, 4.0], branch=hx.SliderBranch.NEAR_START,
                              joint_limits=g.joint_limits)


@functools.lru_cache(maxsize=None)
def instances() -> dict[str, object]:
    """name -> instance, for every class bound in _core except the solvers' own solver classes."""
    stewart = stewart_with_tool()
    home = stewart.home_pose()
    lengths = stewart.inverse_kinematics(home)
    fk = hx.ForwardKinematics(stewart, hx.FkOptions(max_iterations=20))
    guess = home.copy()
    guess[:3, 3] += [0.3, -0.2, 0.4]
    tracker = hx.StewartTracker(stewart, home, hx.TrackerOptions(predictor=hx.Predictor.LINEAR))
    tracker.update(lengths)
    dietmaier = hx.dietmaier_platform()
    modes = hx.solve_all(dietmaier, hx.dietmaier_lengths())
    nearby = hx.nearby_assembly_modes(dietmaier, hx.dietmaier_lengths(), modes.poses[0])
    workspace = hx.evaluate_workspace(hx.StewartPlatform.paper_type1(), hx.WorkspaceOptions(
        step=12.0, tilt_levels=1, azimuths=4, spin_search=False, threads=1))
    return {
        "StewartPlatform": stewart,
        "GuidewayHexapod": guideway_with_tool(),
        "JointLimits": hx.JointLimits(base_half_angle=0.7, platform_half_angle=0.8, strut_diameter=2.0,
                                      base_axes=np.tile([0.0, 0.6, 0.8], (6, 1))),
        "KinematicMetrics": stewart.metrics(home),
        "FkOptions": hx.FkOptions(formulation=hx.Formulation.SQUARED_QUATERNION,
                                  algorithm=hx.Algorithm.LEVENBERG_MARQUARDT, max_iterations=77,
                                  residual_tolerance=3e-13, check_stroke=False),
        "FkResult": fk.solve(lengths, guess),
        "ForwardKinematics": fk,
        "GuidewayForwardKinematics": hx.GuidewayForwardKinematics(hx.GuidewayHexapod.paper_type2()),
        "TrackerOptions": hx.TrackerOptions(predictor=hx.Predictor.SKIP, max_solves=3, max_measurement_step=0.25,
                                            guard_branch=False),
        "TrackResult": tracker.update(lengths),
        "StewartTracker": tracker,
        "GuidewayTracker": hx.GuidewayTracker(hx.GuidewayHexapod.paper_type2(),
                                              hx.GuidewayHexapod.paper_type2().home_pose()),
        "WorkspaceOptions": hx.WorkspaceOptions(auto_bounds=False, lower=[-10.0, -10.0, 40.0],
                                                upper=[10.0, 10.0, 60.0], step=2.5, azimuths=7, threads=2),
        "WorkspaceResult": workspace,
        "MetricSummary": workspace.condition_number_summary,
        "AllSolutionsResult": modes,
        "AllSolutionsReport": modes.report,
        "AssemblyMode": modes.solutions[0],
        "NearbyAssemblyMode": nearby[0],
        **calibration_instances(),
        **controller_instances(stewart),
    }


def calibration_instances() -> dict[str, object]:
    """The calibration classes: a small offsets-only calibration of the paper's type 1."""
    from hexapod import _core

    nominal = hx.StewartPlatform.paper_type1()
    candidate_options = _core.CandidateOptions(count=12, max_angle=0.1, radius=2.5, seed=5)
    poses = _core.calibration_candidates(nominal, candidate_options)
    readings = nominal.with_length_offsets([0.1, -0.2, 0.05, 0.0, 0.15, -0.1]).inverse_kinematics(poses)
    options = _core.CalibrationOptions(free_parameters=["length_offsets"], loss=hx.CalibrationLoss.HUBER,
                                       loss_scale=0.5, max_iterations=40, num_worst=3)
    return {
        "CandidateOptions": candidate_options,
        "CalibrationOptions": options,
        "CoreCalibrationResult": _core.calibrate(nominal, poses, readings, options),
        "CalibrationDesign": hx.calibration_design(nominal, poses, ["length_offsets"]),
    }


def controller_instances(stewart: hx.StewartPlatform) -> dict[str, object]:
    """The controller classes, each at a non-trivial answer (a violation, a tool frame)."""
    home = stewart.home_pose()
    far = hx.retract(home, [0.0, 0.0, 40.0, 0.0, 0.0, 0.0])
    times = np.array([0.0, 0.5, 1.0])
    poses = np.array([home, hx.retract(home, [1.0, 0.0, 0.5, 0.0, 0.01, 0.0]), hx.retract(home, [2.0, 0.0, 0.0, 0.0, 0.0, 0.0])])
    return {
        "MoveValidation": hx.validate_move(stewart, home, far, min_sigma=0.01),
        "ConstraintMargins": _constraint_margins(stewart, home),
        "AxisLimits": hx.axis_limits_result(stewart, home, [0.0, 0.0, 1.0]),
        "Frames": hx.Frames(T_base_user=hx.pose_from_xyz_rpy([2.0, -1.0, 60.0, 0.0, 0.0, 0.3]),
                            T_platform_tool=hx.pose_from_xyz_rpy([0.0, 0.0, 5.0, 0.1, 0.0, 0.0]), pivot=[0.5, 0.0, 1.0]),
        "TrajectoryPeaks": hx.trajectory_peaks(stewart, poses, times, [0.0, 0.0, 10.0, 0.0, 0.0, 0.0]),
    }


def _constraint_margins(stewart, pose):
    """A ConstraintMargins: the binding's own constructor is the C++ one (no Python constructor), so
    one comes back from a pickle state."""
    from hexapod import _core

    margins = _core.ConstraintMargins.__new__(_core.ConstraintMargins)
    values = hx.move_margins(stewart, pose, pose, [0.0], min_sigma=0.01)
    margins.__setstate__({k: float(v[0]) for k, v in values.items()})
    return margins


#: Classes that pickle (the solvers and trackers copy, but are not pickled: see docs/python_api.md).
PICKLED = [
    "StewartPlatform", "GuidewayHexapod", "JointLimits", "KinematicMetrics", "FkOptions", "FkResult",
    "TrackerOptions", "TrackResult", "WorkspaceOptions", "WorkspaceResult", "MetricSummary",
    "AllSolutionsResult", "AllSolutionsReport", "AssemblyMode", "NearbyAssemblyMode",
    "CandidateOptions", "CalibrationOptions", "CoreCalibrationResult", "CalibrationDesign",
    "MoveValidation", "ConstraintMargins", "AxisLimits", "Frames", "TrajectoryPeaks"]


def same_state(a, b) -> bool:
    """Exact equality of two __getstate__() values: arrays and floats bit for bit (NaN equals NaN)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(same_state(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(same_state(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape and \
            a.tobytes() == b.tobytes()
    if isinstance(a, float):
        return isinstance(b, float) and np.float64(a).tobytes() == np.float64(b).tobytes()
    if isinstance(a, enum.Enum):
        return a is b
    if type(a).__module__ == "hexapod._core":
        return type(a) is type(b) and same_state(a.__getstate__(), b.__getstate__())
    return type(a) is type(b) and a == b
