"""hexapod: kinematics of Stewart-platform (hexapod) manipulators.

The algorithms live in the C++ core (``hexapod._core``); this package re-exports them and adds
ergonomics: pose helpers (4x4 numpy matrices, scipy rotations), presets, file I/O, the CLI and the
experiment runners. Poses are 4x4 homogeneous matrices T_base_tool; angles are radians.
"""

import threading
import weakref

# poses and rotations (pose.hpp)
from ._core import (  # noqa: F401
    pose_error,
    pose_from_quaternion,
    pose_from_rotation_vector,
    pose_from_rpy,
    pose_from_xyz_rpy,
    quaternion_from_pose,
    quaternion_from_rotation,
    retract,
    rotation_from_quaternion,
    rotation_from_rpy,
    rotation_vector_from_pose,
    rpy_from_pose,
    rpy_from_rotation,
    so3_exp,
    so3_log,
    xyz_rpy_from_pose,
)
# the two hexapod types, constraints, metrics, reference geometries
from ._core import (  # noqa: F401
    Constraint,
    GuidewayHexapod,
    HexapodError,
    JointLimits,
    KinematicMetrics,
    SliderBranch,
    Status,
    StewartPlatform,
    dietmaier_lengths,
    dietmaier_platform,
    industrial_hexapod,
    kinematic_metrics,
)
# forward kinematics (docs/fk.md)
from ._core import Algorithm, FkOptions, FkResult, Formulation, ForwardKinematics, GuidewayForwardKinematics  # noqa: F401
# all assembly modes (docs/all_solutions.md)
from ._core import (  # noqa: F401
    AllSolutionsReport,
    AllSolutionsResult,
    AssemblyMode,
    NearbyAssemblyMode,
    nearby_assembly_modes,
    path_tracker_kernels,
    solve_all,
    solve_all_batch,
)
# kinematic evaluation (docs/results/evaluation)
from ._core import (  # noqa: F401
    MetricSummary,
    PointLimit,
    WorkspaceOptions,
    WorkspaceResult,
    default_bounds,
    evaluate_workspace,
    orientation_samples,
)
from ._core import (  # noqa: F401  (real-time tracking, docs/tracking)
    GuidewayTracker,
    PaperTrajectory,
    Predictor,
    StewartTracker,
    TrackerOptions,
    TrackResult,
    TrackStatus,
    division_point_hexapod,
    paper_trajectory,
    paper_trajectory_xyz_rpy_deg,
    sample_paper_trajectory,
    simulate_tracking,
)
try:  # the NLopt comparators are optional (built with HEXAPOD_BUILD_NLOPT)
    from ._core import NloptAlgorithm, solve_nlopt_batch  # noqa: F401
except ImportError:  # pragma: no cover
    pass
# pose helpers for one pose or a batch (N, ...), scipy interchange, poses from files (hexapod.poses)
from .poses import (  # noqa: F401
    load_poses,
    nearest_rotation,
    orthonormalize_poses,
    pose_from_rpy,
    pose_from_scipy,
    pose_from_xyz_rpy,
    rotation_defect,
    rpy_from_pose,
    scipy_rotation,
)
from .metrics_batch import KinematicMetricsBatch  # noqa: F401  (deprecated alias of KinematicMetrics)

from ._core import (  # noqa: F401  (controller features, docs/controller.md)
    AxisLimits,
    ConstraintMargins,
    Frame,
    Frames,
    MoveLimit,
    MoveValidation,
    TrajectoryPeaks,
    axis_limits,
    axis_limits_result,
    leg_forces_from_wrench,
    leg_rates_from_twist,
    move_margins,
    trajectory_peaks,
    twist_from_leg_rates,
    validate_move,
    validate_trajectory,
    wrench_from_leg_forces,
)
from .presets import PRESETS, preset  # noqa: F401


# model -> its FK solver: building one costs ~100 us, a solve a few us. Models are immutable (no
# setter; __init__ / __setstate__ on a built model do not change it) and the solver keeps no reference
# to its model, so an entry is valid exactly as long as its model lives, and dies with it. Lookups are
# one dict read under the GIL; the lock makes a miss build and store one solver per model even when
# threads race (and keeps the dict consistent without a GIL).
_fk_solvers = weakref.WeakKeyDictionary()
_fk_solvers_lock = threading.RLock()  # re-entrant: a finalizer run by the GC during a build may call in


def _fk_solver(model):
    try:
        solver = _fk_solvers.get(model)
    except TypeError:  # not weak-referenceable or not hashable: no cache
        return GuidewayForwardKinematics(model) if isinstance(model, GuidewayHexapod) else ForwardKinematics(model)
    if solver is None:
        with _fk_solvers_lock:
            solver = _fk_solvers.get(model)
            if solver is None:
                solver = (GuidewayForwardKinematics(model) if isinstance(model, GuidewayHexapod)
                          else ForwardKinematics(model))
                _fk_solvers[model] = solver
    return solver


def forward_kinematics(model, lengths, initial_guess, options=None, *, frames=None):
    """Forward kinematics of one length set (slider parameters for a GuidewayHexapod). The solver of
    each model is built on the first call and kept while the model lives (thread-safe), so a repeated
    call costs about one ForwardKinematics.solve. With frames (a Frames), initial_guess and the
    result's pose are the tool's pose in the user frame."""
    try:
        solver = _fk_solvers.get(model)
    except TypeError:  # not weak-referenceable or not hashable: _fk_solver builds one, uncached
        solver = None
    if solver is None:
        solver = _fk_solver(model)
    return solver.solve(lengths, initial_guess, options, frames=frames)


# kinematic calibration (docs/calibration.md)
from ._core import (  # noqa: E402,F401
    CalibrationDesign,
    CalibrationLoss,
    CalibrationResidual,
    CalibrationStatus,
    calibration_parameter_names,
)
from ._core import CalibrationOptions, CandidateOptions, CoreCalibrationResult  # noqa: E402,F401  (calibrate's C++ face)
from .calibration import (  # noqa: E402,F401
    CalibrationResult,
    calibrate,
    calibration_candidates,
    calibration_design,
    select_calibration_poses,
)

from ._core import __version__  # noqa: E402  (project(hexapod VERSION ...) in CMakeLists.txt, as HEXAPOD_VERSION)

# The public API (for `from hexapod import *`, type checkers and docs). New public names go here too.
__all__ = [
    "__version__",
    "HexapodError",
    # poses and rotations
    "pose_error", "pose_from_quaternion", "pose_from_rotation_vector", "pose_from_rpy", "pose_from_xyz_rpy",
    "quaternion_from_pose", "quaternion_from_rotation", "retract", "rotation_from_quaternion", "rotation_from_rpy",
    "rotation_vector_from_pose", "rpy_from_pose", "rpy_from_rotation", "so3_exp", "so3_log", "xyz_rpy_from_pose",
    "pose_from_scipy", "scipy_rotation",
    # the two hexapod types, constraints, metrics, reference geometries, presets
    "Constraint", "GuidewayHexapod", "JointLimits", "KinematicMetrics", "SliderBranch", "Status", "StewartPlatform",
    "dietmaier_lengths", "dietmaier_platform", "industrial_hexapod", "kinematic_metrics", "PRESETS", "preset",
    # forward kinematics
    "Algorithm", "FkOptions", "FkResult", "Formulation", "ForwardKinematics", "GuidewayForwardKinematics",
    "forward_kinematics",
    # all assembly modes
    "AllSolutionsReport", "AllSolutionsResult", "AssemblyMode", "NearbyAssemblyMode", "nearby_assembly_modes",
    "path_tracker_kernels", "solve_all", "solve_all_batch",
    # kinematic evaluation
    "MetricSummary", "PointLimit", "WorkspaceOptions", "WorkspaceResult", "default_bounds", "evaluate_workspace",
    "orientation_samples",
    # real-time tracking
    "GuidewayTracker", "PaperTrajectory", "Predictor", "StewartTracker", "TrackerOptions", "TrackResult",
    "TrackStatus", "division_point_hexapod", "paper_trajectory", "paper_trajectory_xyz_rpy_deg",
    "sample_paper_trajectory", "simulate_tracking",
]
__all__ += [
    # controller features (docs/controller.md)
    "AxisLimits", "ConstraintMargins", "Frame", "Frames", "MoveLimit", "MoveValidation", "TrajectoryPeaks",
    "axis_limits", "axis_limits_result", "leg_forces_from_wrench", "leg_rates_from_twist", "move_margins",
    "trajectory_peaks", "twist_from_leg_rates", "validate_move", "validate_trajectory", "wrench_from_leg_forces",
    # kinematic calibration (docs/calibration.md)
    "CalibrationDesign", "CalibrationLoss", "CalibrationOptions", "CalibrationResidual", "CalibrationResult",
    "CalibrationStatus", "CandidateOptions", "CoreCalibrationResult", "calibrate", "calibration_candidates",
    "calibration_design", "calibration_parameter_names", "select_calibration_poses",
    # rotation clean-up (hexapod.poses)
    "nearest_rotation", "orthonormalize_poses", "rotation_defect", "load_poses",
]
if "NloptAlgorithm" in globals():  # built with HEXAPOD_BUILD_NLOPT
    __all__ += ["NloptAlgorithm", "solve_nlopt_batch"]
