"""
hexapod C++ core: kinematics of Stewart-platform manipulators
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Algorithm', 'AllSolutionsReport', 'AllSolutionsResult', 'AssemblyMode', 'AxisLimits', 'CalibrationDesign', 'CalibrationLoss', 'CalibrationOptions', 'CalibrationResidual', 'CalibrationStatus', 'CandidateOptions', 'Constraint', 'ConstraintMargins', 'CoreCalibrationResult', 'FkOptions', 'FkResult', 'Formulation', 'ForwardKinematics', 'Frame', 'Frames', 'GuidewayForwardKinematics', 'GuidewayHexapod', 'GuidewayTracker', 'HexapodError', 'JointLimits', 'KinematicMetrics', 'MetricSummary', 'MoveLimit', 'MoveValidation', 'NearbyAssemblyMode', 'NloptAlgorithm', 'PaperTrajectory', 'PointLimit', 'Predictor', 'SliderBranch', 'Status', 'StewartPlatform', 'StewartTracker', 'TrackResult', 'TrackStatus', 'TrackerOptions', 'TrajectoryPeaks', 'WorkspaceOptions', 'WorkspaceResult', 'axis_limits', 'axis_limits_result', 'calibrate', 'calibration_candidates', 'calibration_design', 'calibration_parameter_names', 'default_bounds', 'dietmaier_lengths', 'dietmaier_platform', 'division_point_hexapod', 'evaluate_workspace', 'industrial_hexapod', 'kinematic_metrics', 'leg_forces_from_wrench', 'leg_rates_from_twist', 'move_margins', 'nearby_assembly_modes', 'nearest_rotation', 'orientation_samples', 'paper_trajectory', 'paper_trajectory_xyz_rpy_deg', 'path_tracker_kernels', 'pose_error', 'pose_from_quaternion', 'pose_from_rotation_vector', 'pose_from_rpy', 'pose_from_xyz_rpy', 'quaternion_from_pose', 'quaternion_from_rotation', 'retract', 'rotation_defect', 'rotation_from_quaternion', 'rotation_from_rpy', 'rotation_vector_from_pose', 'rpy_from_pose', 'rpy_from_rotation', 'sample_paper_trajectory', 'select_calibration_poses', 'simulate_tracking', 'so3_exp', 'so3_log', 'solve_all', 'solve_all_batch', 'solve_nlopt_batch', 'trajectory_peaks', 'twist_from_leg_rates', 'validate_move', 'validate_trajectory', 'wrench_from_leg_forces', 'xyz_rpy_from_pose']
class HexapodError(ValueError):
    """Bad input to a set-up call (geometry, options, array shapes)."""
class Status(enum.IntEnum):
    """
    Outcome of a real-time call; negative values carry no answer.
    """
    BRANCH_JUMP = 3
    INVALID_INPUT = -1
    MAX_ITERATIONS = 1
    NEAR_SINGULAR = 2
    OK = 0
    SINGULAR_JACOBIAN = -3
    UNREACHABLE = -2
    UNSUPPORTED = -4
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
    @property
    def has_answer(self) -> bool:
        """
        True when an answer was produced (value >= 0).
        """
class Constraint(enum.IntEnum):
    """
    The first mechanical constraint a pose violates.
    """
    BASE_JOINT = 3
    COLLISION = 5
    INVALID_POSE = 6
    NONE = 0
    PLATFORM_JOINT = 4
    SLIDER = 2
    STROKE = 1
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class KinematicMetrics:
    """
    Singular-value measures of a Jacobian (paper eqs. 9-11), of one pose or of N poses: for one pose the
    fields are floats and singular_values (6,); for N poses each field has N rows ((N,), (N, 6)). shape is
    () or (N,); a batch indexes like an array (m[k]: pose k, m[mask] / m[a:b]: a batch) and len() counts its
    poses; m["sigma_min"] reads a field, iteration and keys() give the field names (dict(m) works).
    NaN where a pose has no answer.
    """
    def __copy__(self) -> KinematicMetrics:
        ...
    def __deepcopy__(self, memo: dict) -> KinematicMetrics:
        ...
    def __getitem__(self, key: str | int | slice | numpy.typing.ArrayLike) -> typing.Any:
        """
        m["sigma_min"]: a field; m[k], m[mask], m[a:b]: pose k's metrics or a batch
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, singular_values: numpy.typing.ArrayLike, condition_number: numpy.typing.ArrayLike, sigma_min: numpy.typing.ArrayLike, sigma_max: numpy.typing.ArrayLike, manipulability: numpy.typing.ArrayLike) -> None:
        """
        The fields of one pose (numbers, singular_values (6,)) or of N poses (arrays (N,), (N, 6)).
        """
    def __iter__(self) -> collections.abc.Iterator[str]:
        """
        The field names, as the former dict result (pandas-like: len() counts poses, m[k] is pose k)
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def keys(self) -> list[str]:
        """
        The field names (dict(m) and **m work, as for the former dict result)
        """
    @property
    def condition_number(self) -> typing.Any:
        """
        sigma_max / sigma_min
        """
    @property
    def manipulability(self) -> typing.Any:
        """
        |det J|
        """
    @property
    def shape(self) -> tuple[int, ...]:
        """
        () for one pose, (N,) for N poses
        """
    @property
    def sigma_max(self) -> typing.Any:
        ...
    @property
    def sigma_min(self) -> typing.Any:
        ...
    @property
    def singular_values(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        descending: (6,) for one pose, (N, 6) for N
        """
class JointLimits:
    """
    Joint cones (half-angles in radians, axes (6,3)) and strut diameter.
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    def __copy__(self) -> JointLimits:
        ...
    def __deepcopy__(self, memo: dict) -> JointLimits:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, base_half_angle: typing.SupportsFloat | typing.SupportsIndex = 3.141592653589793, platform_half_angle: typing.SupportsFloat | typing.SupportsIndex = 3.141592653589793, base_axes: numpy.typing.ArrayLike | None = None, platform_axes: numpy.typing.ArrayLike | None = None, strut_diameter: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Axes default to +z (base) and -z (platform) for every joint; a half-angle of pi switches a cone off.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def base_axes(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def base_half_angle(self) -> float:
        ...
    @property
    def platform_axes(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def platform_half_angle(self) -> float:
        ...
    @property
    def strut_diameter(self) -> float:
        ...
class StewartPlatform:
    """
    Standard Stewart platform with extensible struts (general 6-6 geometry).
    """
    @staticmethod
    def from_parameters(base_radius: typing.SupportsFloat | typing.SupportsIndex = 50.0, platform_radius: typing.SupportsFloat | typing.SupportsIndex = 25.0, alpha: typing.SupportsFloat | typing.SupportsIndex = 0.0, beta: typing.SupportsFloat | typing.SupportsIndex = 0.0, min_length: typing.SupportsFloat | typing.SupportsIndex = 45.0, max_length: typing.SupportsFloat | typing.SupportsIndex = 85.0, joint_half_angle: typing.SupportsFloat | typing.SupportsIndex = 3.141592653589793, tool_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, strut_diameter: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> StewartPlatform:
        """
        The paper's parametrisation (r1, r2, alpha, beta, l_min, l_max, gamma, L_tool); angles in radians.
        """
    @staticmethod
    def paper_type1() -> StewartPlatform:
        """
        TABLE I, type 1.
        """
    def __copy__(self) -> StewartPlatform:
        ...
    def __deepcopy__(self, memo: dict) -> StewartPlatform:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, base_anchors: numpy.typing.ArrayLike, platform_anchors: numpy.typing.ArrayLike, min_length: typing.SupportsFloat | typing.SupportsIndex, max_length: typing.SupportsFloat | typing.SupportsIndex, tool_offset: numpy.typing.ArrayLike = (0.0, 0.0, 0.0), joint_limits: JointLimits | None = None) -> None:
        """
        Anchors are (6,3): row i is leg i. Base anchors in the base frame, platform anchors in the plate
        frame; poses describe the tool frame (plate frame moved to tool_offset). The properties of the
        same names return these values: StewartPlatform(m.base_anchors, m.platform_anchors, ...) is m.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def check_constraints(self, poses: numpy.typing.ArrayLike) -> typing.Any:
        """
        First violated Constraint at one pose, or an int array of Constraint codes for N poses.
        """
    def home_pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def inverse_kinematics(self, poses: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Strut lengths (6,) at one pose, (N,6) for N poses. Poses are 4x4 matrices ((N,4,4)) or
        (x, y, z, roll, pitch, yaw) rows ((N,6)). Out-of-stroke lengths are returned as computed; reachable() tells.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def jacobian(self, poses: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jacobian (6,6) at one pose, (N,6,6) for N poses (NaN where singular). Twist (v, w) in the base frame.
        """
    def metrics(self, poses: numpy.typing.ArrayLike, characteristic_length: float | None = None) -> KinematicMetrics:
        """
        KinematicMetrics of the Jacobian at one pose (fields: floats), or at N poses (fields: arrays with N rows). The rotational
        columns are divided by characteristic_length (default: the platform's characteristic_length).
        """
    def reachable(self, poses: numpy.typing.ArrayLike) -> typing.Any:
        """
        True where every constraint holds (stroke or slider range, joint cones, collisions).
        """
    def with_length_offsets(self, length_offsets: numpy.typing.ArrayLike) -> StewartPlatform:
        """
        The same model with these sensor offsets (6,).
        """
    @property
    def base_anchors(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def characteristic_length(self) -> float:
        ...
    @property
    def joint_limits(self) -> JointLimits:
        ...
    @property
    def length_offsets(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Sensor offsets (6,): reading = geometric length + offset (guideway: travel + offset).
        """
    @property
    def max_length(self) -> float:
        ...
    @property
    def min_length(self) -> float:
        ...
    @property
    def platform_anchors(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Platform joints (6,3) in the plate frame, as the constructor takes them.
        """
    @property
    def platform_anchors_in_tool_frame(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Platform joints (6,3) in the tool (pose) frame: platform_anchors - tool_offset (C++:
        platform_anchors()). The points that inverse_kinematics moves with the pose.
        """
    @property
    def tool_offset(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tool tip (3,) in the plate frame.
        """
class SliderBranch(enum.Enum):
    """
    Which root of the slider quadratic is the joint (kept for every pose).
    """
    NEAR_END = 1
    NEAR_START = 0
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class GuidewayHexapod:
    """
    Hexapod with fixed-length struts whose base joints slide on guideways.
    """
    @staticmethod
    def from_parameters(strut_length: typing.SupportsFloat | typing.SupportsIndex = 70.0, outer_radius: typing.SupportsFloat | typing.SupportsIndex = 75.0, inner_radius: typing.SupportsFloat | typing.SupportsIndex = 10.0, height: typing.SupportsFloat | typing.SupportsIndex = 20.0, rail_distance: typing.SupportsFloat | typing.SupportsIndex = 3.5, platform_radius: typing.SupportsFloat | typing.SupportsIndex = 30.0, beta: typing.SupportsFloat | typing.SupportsIndex = 0.0, tool_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, joint_half_angle: typing.SupportsFloat | typing.SupportsIndex = 3.141592653589793, strut_diameter: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> GuidewayHexapod:
        """
        The paper's parametrisation (l, r11, r12, h, d, r_b2, beta, L_tool); angles in radians.
        """
    @staticmethod
    def paper_type2() -> GuidewayHexapod:
        """
        TABLE I, type 2.
        """
    def __copy__(self) -> GuidewayHexapod:
        ...
    def __deepcopy__(self, memo: dict) -> GuidewayHexapod:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, guide_start: numpy.typing.ArrayLike, guide_end: numpy.typing.ArrayLike, platform_anchors: numpy.typing.ArrayLike, strut_length: typing.SupportsFloat | typing.SupportsIndex, tool_offset: numpy.typing.ArrayLike = (0.0, 0.0, 0.0), branch: SliderBranch = ..., joint_limits: JointLimits | None = None) -> None:
        """
        Guideway i runs from guide_start[i] (s = 0) to guide_end[i] (s = 1); all arrays (6,3). The
        properties of the same names return these values: GuidewayHexapod(m.guide_start, ...) is m.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def check_constraints(self, poses: numpy.typing.ArrayLike) -> typing.Any:
        """
        First violated Constraint at one pose, or an int array of Constraint codes for N poses.
        """
    def equivalent_stewart(self, sliders: numpy.typing.ArrayLike) -> StewartPlatform:
        """
        The 6-6 Stewart platform with base anchors at the sliders and every strut of length l.
        """
    def home_pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def inverse_kinematics(self, poses: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Slider parameters s (6,) in [0,1] at one pose, (N,6) for N poses, on the configured branch. Values
        outside [0,1] (off the guideway) or NaN (strut cannot reach the guideway line) mean unreachable.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def jacobian(self, poses: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jacobian (6,6) at one pose, (N,6,6) for N poses (NaN where singular). Twist (v, w) in the base frame.
        """
    def metrics(self, poses: numpy.typing.ArrayLike, characteristic_length: float | None = None) -> KinematicMetrics:
        """
        KinematicMetrics of the Jacobian at one pose (fields: floats), or at N poses (fields: arrays with N rows). The rotational
        columns are divided by characteristic_length (default: the platform's characteristic_length).
        """
    def reachable(self, poses: numpy.typing.ArrayLike) -> typing.Any:
        """
        True where every constraint holds (stroke or slider range, joint cones, collisions).
        """
    def slider_points(self, sliders: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Base joint positions (6,3) for slider parameters s.
        """
    def with_length_offsets(self, length_offsets: numpy.typing.ArrayLike) -> GuidewayHexapod:
        """
        The same model with these sensor offsets (6,).
        """
    @property
    def branch(self) -> SliderBranch:
        ...
    @property
    def characteristic_length(self) -> float:
        ...
    @property
    def guide_end(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def guide_lengths(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def guide_start(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def joint_limits(self) -> JointLimits:
        ...
    @property
    def length_offsets(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Sensor offsets (6,): reading = geometric length + offset (guideway: travel + offset).
        """
    @property
    def platform_anchors(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Platform joints (6,3) in the plate frame, as the constructor takes them.
        """
    @property
    def platform_anchors_in_tool_frame(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Platform joints (6,3) in the tool (pose) frame: platform_anchors - tool_offset (C++:
        platform_anchors()). The points that inverse_kinematics moves with the pose.
        """
    @property
    def strut_length(self) -> float:
        ...
    @property
    def tool_offset(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tool tip (3,) in the plate frame.
        """
class PointLimit(enum.IntEnum):
    """
    Why a grid point is outside the working area.
    """
    BASE_JOINT = 3
    COLLISION = 5
    INSIDE = 0
    INVALID_POSE = 6
    PLATFORM_JOINT = 4
    SINGULAR = 7
    SLIDER = 2
    STROKE = 1
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class WorkspaceOptions:
    """
    Grid, orientation sampling, spin rule and Jacobian normalisation of the kinematic evaluation (angles in radians). See docs/results/evaluation/README.md.
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    spin_search: bool
    def __copy__(self) -> WorkspaceOptions:
        ...
    def __deepcopy__(self, memo: dict) -> WorkspaceOptions:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, auto_bounds: bool = True, lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = [0.0, 0.0, 0.0], upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = [0.0, 0.0, 0.0], step: typing.SupportsFloat | typing.SupportsIndex = 1.0, cone_half_angle: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, tilt_levels: typing.SupportsInt | typing.SupportsIndex = 3, azimuths: typing.SupportsInt | typing.SupportsIndex = 16, spin_search: bool = True, spin_range: typing.SupportsFloat | typing.SupportsIndex = 1.0471975511965976, spin_step: typing.SupportsFloat | typing.SupportsIndex = 0.08726646259971647, characteristic_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_condition_number: typing.SupportsFloat | typing.SupportsIndex = 1000.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, prune_outside: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Raises HexapodError naming a bad field.
        """
    @property
    def auto_bounds(self) -> bool:
        """
        grid bounds from default_bounds() (else lower/upper)
        """
    @auto_bounds.setter
    def auto_bounds(self, arg0: bool) -> None:
        ...
    @property
    def azimuths(self) -> int:
        ...
    @azimuths.setter
    def azimuths(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def characteristic_length(self) -> float:
        """
        0: the platform's own
        """
    @characteristic_length.setter
    def characteristic_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cone_half_angle(self) -> float:
        ...
    @cone_half_angle.setter
    def cone_half_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @lower.setter
    def lower(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def max_condition_number(self) -> float:
        ...
    @max_condition_number.setter
    def max_condition_number(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def prune_outside(self) -> bool:
        """
        skip points a reach bound proves outside (same results; False visits every point)
        """
    @prune_outside.setter
    def prune_outside(self, arg0: bool) -> None:
        ...
    @property
    def spin_range(self) -> float:
        ...
    @spin_range.setter
    def spin_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def spin_step(self) -> float:
        ...
    @spin_step.setter
    def spin_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def step(self) -> float:
        ...
    @step.setter
    def step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        0: every core
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tilt_levels(self) -> int:
        ...
    @tilt_levels.setter
    def tilt_levels(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @upper.setter
    def upper(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class MetricSummary:
    """
    Mean, min and max of a metric over the working area.
    """
    def __copy__(self) -> MetricSummary:
        ...
    def __deepcopy__(self, memo: dict) -> MetricSummary:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, mean: typing.SupportsFloat | typing.SupportsIndex = 0.0, min: typing.SupportsFloat | typing.SupportsIndex = 0.0, max: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def max(self) -> float:
        ...
    @property
    def mean(self) -> float:
        ...
    @property
    def min(self) -> float:
        ...
class WorkspaceResult:
    """
    Per-point arrays have shape (nx, ny, nz); point (i, j, k) is origin + step*(i, j, k).
    """
    def __copy__(self) -> WorkspaceResult:
        ...
    def __deepcopy__(self, memo: dict) -> WorkspaceResult:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def cancelled(self) -> bool:
        ...
    @property
    def characteristic_length(self) -> float:
        ...
    @property
    def condition_number(self) -> numpy.ndarray:
        ...
    @property
    def condition_number_summary(self) -> MetricSummary:
        ...
    @property
    def inside_count(self) -> int:
        ...
    @property
    def limit(self) -> numpy.ndarray:
        ...
    @property
    def manipulability(self) -> numpy.ndarray:
        ...
    @property
    def manipulability_summary(self) -> MetricSummary:
        ...
    @property
    def orientations(self) -> int:
        ...
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def shape(self) -> tuple[int, int, int]:
        ...
    @property
    def sigma_min(self) -> numpy.ndarray:
        ...
    @property
    def sigma_min_summary(self) -> MetricSummary:
        ...
    @property
    def spun_orientations(self) -> int:
        ...
    @property
    def step(self) -> float:
        ...
    @property
    def volume(self) -> float:
        ...
class Formulation(enum.Enum):
    """
    Forward-kinematics formulation (unknowns and residuals); str() is the short name.
    """
    CANONICAL = 2
    LENGTH_SO3 = 0
    SQUARED_QUATERNION = 3
    SQUARED_RPY = 1
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class Algorithm(enum.Enum):
    """
    Hand-written, real-time-safe forward-kinematics algorithm; str() is the short name.
    """
    FLETCHER_POWELL = 4
    HOOKE_JEEVES = 2
    LEVENBERG_MARQUARDT = 5
    NEWTON_CONSTANT_JACOBIAN = 1
    NEWTON_RAPHSON = 0
    STEEPEST_DESCENT = 3
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class FkOptions:
    """
    Options of a forward-kinematics solve (see fk/options.hpp).
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    algorithm: Algorithm
    check_stroke: bool
    compute_sigma_min: bool
    formulation: Formulation
    def __copy__(self) -> FkOptions:
        ...
    def __deepcopy__(self, memo: dict) -> FkOptions:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, formulation: Formulation = ..., algorithm: Algorithm = ..., max_iterations: typing.SupportsInt | typing.SupportsIndex = 50, max_evaluations: typing.SupportsInt | typing.SupportsIndex = 20000, residual_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-14, step_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-15, accept_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, check_stroke: bool = True, compute_sigma_min: bool = True, near_singular_sigma: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def accept_tolerance(self) -> float:
        ...
    @accept_tolerance.setter
    def accept_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        bound on residual evaluations (every algorithm)
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        """
        bound on Newton-type iterations
        """
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def near_singular_sigma(self) -> float:
        ...
    @near_singular_sigma.setter
    def near_singular_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_tolerance(self) -> float:
        ...
    @residual_tolerance.setter
    def residual_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def step_tolerance(self) -> float:
        ...
    @step_tolerance.setter
    def step_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FkResult:
    """
    Answer of a forward-kinematics solve; check status before using pose.
    """
    def __copy__(self) -> FkResult:
        ...
    def __deepcopy__(self, memo: dict) -> FkResult:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def residual_norm(self) -> float:
        ...
    @property
    def sigma_min(self) -> float:
        ...
    @property
    def status(self) -> Status:
        ...
class ForwardKinematics:
    """
    Forward kinematics of a StewartPlatform (lengths -> pose).
    """
    def __copy__(self) -> ForwardKinematics:
        ...
    def __deepcopy__(self, memo: dict) -> ForwardKinematics:
        ...
    def __init__(self, platform: StewartPlatform, options: FkOptions = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def solve(self, lengths: numpy.typing.ArrayLike, initial_guess: numpy.typing.ArrayLike, options: FkOptions | None = None, *, frames: Frames | None = None) -> FkResult:
        """
        One solve; non-convergence is result.status, not an exception.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def solve_batch(self, lengths: numpy.typing.ArrayLike, initial_guesses: numpy.typing.ArrayLike, options: FkOptions | None = None, warm_start: bool = False, lanes: bool = True) -> dict:
        """
        Batch solve: lengths (N,6); initial_guesses one pose or N poses; warm_start seeds each row with the
        previous answer. Returns a dict of arrays: poses (N,4,4), status (int, see Status), iterations,
        evaluations, residual_norm, sigma_min, time_ns. lanes=True (default): with length_so3 + newton_raphson
        and no warm_start, ForwardKinematics::solve_batch solves eight rows at a time in SIMD lanes (the same
        results, bit for bit) and time_ns is the batch's time shared evenly; otherwise (or lanes=False) one
        solve after another, each timed in C++.
        """
    def supports(self, formulation: Formulation) -> bool:
        ...
    @property
    def options(self) -> FkOptions:
        ...
class GuidewayForwardKinematics:
    """
    Forward kinematics of a GuidewayHexapod (slider parameters -> pose).
    """
    def __copy__(self) -> GuidewayForwardKinematics:
        ...
    def __deepcopy__(self, memo: dict) -> GuidewayForwardKinematics:
        ...
    def __init__(self, hexapod: GuidewayHexapod, options: FkOptions = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def solve(self, sliders: numpy.typing.ArrayLike, initial_guess: numpy.typing.ArrayLike, options: FkOptions | None = None, *, frames: Frames | None = None) -> FkResult:
        """
        One solve, as ForwardKinematics.solve.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def solve_batch(self, sliders: numpy.typing.ArrayLike, initial_guesses: numpy.typing.ArrayLike, options: FkOptions | None = None, warm_start: bool = False) -> dict:
        """
        Batch solve: lengths (N,6); initial_guesses one pose or N poses; warm_start seeds each row with the
        previous answer. Returns a dict of arrays: poses (N,4,4), status (int, see Status), iterations,
        evaluations, residual_norm, sigma_min, time_ns (each solve timed in C++).
        """
    @property
    def options(self) -> FkOptions:
        ...
class NloptAlgorithm(enum.Enum):
    """
    NLopt comparator (not real-time); str() is the short name.
    """
    BOBYQA = 1
    LBFGS = 3
    NELDER_MEAD = 2
    PRAXIS = 0
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class AssemblyMode:
    """
    One real forward-kinematics solution.
    """
    def __copy__(self) -> AssemblyMode:
        ...
    def __deepcopy__(self, memo: dict) -> AssemblyMode:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def feasible(self) -> bool:
        """
        check_constraints(pose) == NONE
        """
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        T_base_tool, 4x4
        """
    @property
    def residual_norm(self) -> float:
        """
        max_i |q_i(T) - L_i|
        """
    @property
    def sigma_min(self) -> float:
        """
        smallest singular value of J_q_x (rotation / characteristic length); 0 = singular
        """
class AllSolutionsReport:
    """
    How complete a solve_all answer is.
    """
    def __copy__(self) -> AllSolutionsReport:
        ...
    def __deepcopy__(self, memo: dict) -> AllSolutionsReport:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def attempts(self) -> int:
        ...
    @property
    def budget_exhausted(self) -> bool:
        """
        max_path_steps stopped the tracking early (status MAX_ITERATIONS; modes may be missing)
        """
    @property
    def complete(self) -> bool:
        """
        40 distinct nonsingular finite solutions found
        """
    @property
    def num_at_infinity(self) -> int:
        ...
    @property
    def num_failed(self) -> int:
        ...
    @property
    def num_finite(self) -> int:
        """
        distinct finite nonsingular complex solutions
        """
    @property
    def num_paths(self) -> int:
        ...
    @property
    def num_real(self) -> int:
        ...
    @property
    def num_singular(self) -> int:
        ...
    @property
    def path_steps(self) -> int:
        """
        path-tracker steps taken (the work done)
        """
    @property
    def reason(self) -> str:
        """
        why complete is False, in words ('' when complete)
        """
class AllSolutionsResult:
    """
    Every real assembly mode of one length set.
    """
    def __copy__(self) -> AllSolutionsResult:
        ...
    def __deepcopy__(self, memo: dict) -> AllSolutionsResult:
        ...
    def __getstate__(self) -> dict:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def poses(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N,4,4) poses of the real solutions
        """
    @property
    def report(self) -> AllSolutionsReport:
        ...
    @property
    def solutions(self) -> list[AssemblyMode]:
        """
        real solutions, by descending z
        """
    @property
    def status(self) -> Status:
        ...
class NearbyAssemblyMode:
    """
    An assembly mode and its distance from the current pose.
    """
    def __copy__(self) -> NearbyAssemblyMode:
        ...
    def __deepcopy__(self, memo: dict) -> NearbyAssemblyMode:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def distance(self) -> float:
        """
        sqrt(|dt|^2 + (characteristic_length |dtheta|)^2)
        """
    @property
    def error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        pose_error(mode, current): (dt, rotation vector)
        """
    @property
    def mode(self) -> AssemblyMode:
        ...
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class Predictor(enum.Enum):
    """
    Initial-guess predictor (eqs. 22-24 and quadratic); str() is the short name.
    """
    LINEAR = 1
    MIDPOINT = 3
    PREVIOUS = 0
    QUADRATIC = 4
    SKIP = 2
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class TrackStatus(enum.IntEnum):
    """
    Per-cycle verdict of a tracker; negative: measurement rejected.
    """
    BRANCH_JUMP = 2
    FAILED = -4
    INVALID_INPUT = -1
    LENGTH_JUMP = -3
    NEAR_SINGULAR = 1
    OK = 0
    OUT_OF_STROKE = -2
    STALLED = 3
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class PaperTrajectory(enum.Enum):
    """
    The paper's test movements (eqs. 20, 21).
    """
    A = 0
    B = 1
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class TrackerOptions:
    """
    Options of StewartTracker / GuidewayTracker (see tracker.hpp).
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    def __copy__(self) -> TrackerOptions:
        ...
    def __deepcopy__(self, memo: dict) -> TrackerOptions:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, predictor: Predictor = ..., monitor_predictor: Predictor = ..., guard_branch: bool = True, latch_branch_jump: bool = True, max_iterations: typing.SupportsInt | typing.SupportsIndex = 6, max_solves: typing.SupportsInt | typing.SupportsIndex = 4, residual_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-14, accept_residual: typing.SupportsFloat | typing.SupportsIndex = 1e-09, near_singular_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.002, agreement_ratio: typing.SupportsFloat | typing.SupportsIndex = 0.25, agreement_floor: typing.SupportsFloat | typing.SupportsIndex = 1e-05, max_measurement_step: typing.SupportsFloat | typing.SupportsIndex = ..., max_gap: typing.SupportsInt | typing.SupportsIndex = 10, sigma_iterations: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def accept_residual(self) -> float:
        ...
    @accept_residual.setter
    def accept_residual(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def agreement_floor(self) -> float:
        ...
    @agreement_floor.setter
    def agreement_floor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def agreement_ratio(self) -> float:
        ...
    @agreement_ratio.setter
    def agreement_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guard_branch(self) -> bool:
        """
        re-solve from alternative seeds when the monitor warns
        """
    @guard_branch.setter
    def guard_branch(self, arg0: bool) -> None:
        ...
    @property
    def latch_branch_jump(self) -> bool:
        """
        stay BRANCH_JUMP until reset()
        """
    @latch_branch_jump.setter
    def latch_branch_jump(self, arg0: bool) -> None:
        ...
    @property
    def max_gap(self) -> int:
        ...
    @max_gap.setter
    def max_gap(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        """
        Newton iterations per solve
        """
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_measurement_step(self) -> float:
        """
        NaN: derived from the geometry
        """
    @max_measurement_step.setter
    def max_measurement_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_solves(self) -> int:
        """
        solves per cycle (1 + alternatives)
        """
    @max_solves.setter
    def max_solves(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def monitor_predictor(self) -> Predictor:
        """
        the motion the answer is checked against
        """
    @monitor_predictor.setter
    def monitor_predictor(self, arg0: Predictor) -> None:
        ...
    @property
    def near_singular_sigma(self) -> float:
        ...
    @near_singular_sigma.setter
    def near_singular_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def predictor(self) -> Predictor:
        """
        the seed of the first solve
        """
    @predictor.setter
    def predictor(self, arg0: Predictor) -> None:
        ...
    @property
    def residual_tolerance(self) -> float:
        ...
    @residual_tolerance.setter
    def residual_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_iterations(self) -> int:
        ...
    @sigma_iterations.setter
    def sigma_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class TrackResult:
    """
    Answer of one tracker cycle; check status before using pose.
    """
    def __copy__(self) -> TrackResult:
        ...
    def __deepcopy__(self, memo: dict) -> TrackResult:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def T_base_platform(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def allowed_disagreement(self) -> float:
        ...
    @property
    def candidates(self) -> int:
        ...
    @property
    def disagreement(self) -> float:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def prediction(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def residual_norm(self) -> float:
        ...
    @property
    def sigma_min(self) -> float:
        ...
    @property
    def solves(self) -> int:
        ...
    @property
    def status(self) -> TrackStatus:
        ...
class StewartTracker:
    """
    Real-time tracker: strut lengths -> pose.
    """
    def __copy__(self) -> StewartTracker:
        ...
    def __deepcopy__(self, memo: dict) -> StewartTracker:
        ...
    def __init__(self, model: StewartPlatform, initial_pose: numpy.typing.ArrayLike, options: TrackerOptions = ..., *, frames: Frames | None = None) -> None:
        """
        Starts at initial_pose. The pose property is always the platform pose in the base frame.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def __repr__(self) -> str:
        ...
    def reset(self, pose: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> None:
        """
        Restarts from a known pose.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def set_options(self, options: TrackerOptions) -> None:
        """
        Validates (HexapodError naming the field; the tracker is unchanged then) and replaces the options.
        """
    def update(self, measurement: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> TrackResult:
        """
        One control cycle; returns a TrackResult.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    @property
    def options(self) -> TrackerOptions:
        """
        A copy of the options; change them with set_options (validated).
        """
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class GuidewayTracker:
    """
    Real-time tracker: slider parameters -> pose.
    """
    def __copy__(self) -> GuidewayTracker:
        ...
    def __deepcopy__(self, memo: dict) -> GuidewayTracker:
        ...
    def __init__(self, model: GuidewayHexapod, initial_pose: numpy.typing.ArrayLike, options: TrackerOptions = ..., *, frames: Frames | None = None) -> None:
        """
        Starts at initial_pose. The pose property is always the platform pose in the base frame.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def __repr__(self) -> str:
        ...
    def reset(self, pose: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> None:
        """
        Restarts from a known pose.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    def set_options(self, options: TrackerOptions) -> None:
        """
        Validates (HexapodError naming the field; the tracker is unchanged then) and replaces the options.
        """
    def update(self, measurement: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> TrackResult:
        """
        One control cycle; returns a TrackResult.
        With frames (a Frames), pose arguments and answers are the tool's pose in the user frame
        (T_user_tool; frames.platform_from_user_tool converts), see docs/controller.md.
        """
    @property
    def options(self) -> TrackerOptions:
        """
        A copy of the options; change them with set_options (validated).
        """
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class CalibrationResidual(enum.Enum):
    """
    What calibrate() minimises.
    """
    LENGTHS = 0
    POSES = 1
    @classmethod
    def __new__(cls, value):
        ...
class CalibrationLoss(enum.Enum):
    """
    Loss on each pose's residual (IRLS).
    """
    CAUCHY = 2
    HUBER = 1
    LINEAR = 0
    @classmethod
    def __new__(cls, value):
        ...
class CalibrationStatus(enum.IntEnum):
    """
    Outcome of calibrate(); negative: not solved.
    """
    FK_FAILED = -2
    MAX_ITERATIONS = 1
    OK = 0
    RANK_DEFICIENT = -1
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class CalibrationOptions:
    """
    Options of calibrate() (see calibrate.hpp).
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    loss: CalibrationLoss
    residual: CalibrationResidual
    def __copy__(self) -> CalibrationOptions:
        ...
    def __deepcopy__(self, memo: dict) -> CalibrationOptions:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, free_parameters: collections.abc.Sequence[str] = [], residual: CalibrationResidual = ..., position_noise: typing.SupportsFloat | typing.SupportsIndex = ..., rotation_noise: typing.SupportsFloat | typing.SupportsIndex = ..., loss: CalibrationLoss = ..., loss_scale: typing.SupportsFloat | typing.SupportsIndex = ..., max_iterations: typing.SupportsInt | typing.SupportsIndex = 100, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-12, rank_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06, num_worst: typing.SupportsInt | typing.SupportsIndex = 5) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def free_parameters(self) -> list[str]:
        """
        names, points, groups, 'all', '-name'; [] = default set
        """
    @free_parameters.setter
    def free_parameters(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def loss_scale(self) -> float:
        """
        NaN: 2.5 times a robust noise estimate
        """
    @loss_scale.setter
    def loss_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def num_worst(self) -> int:
        ...
    @num_worst.setter
    def num_worst(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def position_noise(self) -> float:
        """
        Poses residual: position noise (length)
        """
    @position_noise.setter
    def position_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rank_tolerance(self) -> float:
        ...
    @rank_tolerance.setter
    def rank_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rotation_noise(self) -> float:
        """
        Poses residual: rotation noise (radians)
        """
    @rotation_noise.setter
    def rotation_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        ...
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CoreCalibrationResult:
    """
    calibrate()'s answer (wrapped by hexapod.CalibrationResult).
    """
    def __copy__(self) -> CoreCalibrationResult:
        ...
    def __deepcopy__(self, memo: dict) -> CoreCalibrationResult:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def max_after(self) -> float:
        ...
    @property
    def max_before(self) -> float:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def model(self) -> StewartPlatform | GuidewayHexapod:
        ...
    @property
    def noise_estimate(self) -> float:
        ...
    @property
    def nominal_parameters(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def null_space(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def parameter_names(self) -> list[str]:
        ...
    @property
    def parameters(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def residuals_after(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def residuals_before(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def rms_after(self) -> float:
        ...
    @property
    def rms_before(self) -> float:
        ...
    @property
    def singular_values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def status(self) -> CalibrationStatus:
        ...
    @property
    def std(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def unidentifiable(self) -> list[str]:
        ...
    @property
    def weights(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def worst_poses(self) -> list[int]:
        ...
class CandidateOptions:
    """
    Working-area candidates for pose selection.
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    def __copy__(self) -> CandidateOptions:
        ...
    def __deepcopy__(self, memo: dict) -> CandidateOptions:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, count: typing.SupportsInt | typing.SupportsIndex = 500, max_angle: typing.SupportsFloat | typing.SupportsIndex = 0.2617993877991494, radius: typing.SupportsFloat | typing.SupportsIndex = ..., seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def count(self) -> int:
        ...
    @count.setter
    def count(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_angle(self) -> float:
        """
        radians
        """
    @max_angle.setter
    def max_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        NaN: 0.3 of the stroke / of the mean guideway length
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class CalibrationDesign:
    """
    How well a set of poses identifies the parameters.
    """
    def __copy__(self) -> CalibrationDesign:
        ...
    def __deepcopy__(self, memo: dict) -> CalibrationDesign:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def condition_number(self) -> float:
        ...
    @property
    def identifiable(self) -> bool:
        ...
    @property
    def indices(self) -> list[int]:
        ...
    @property
    def log_det(self) -> float:
        ...
    @property
    def observability_index(self) -> float:
        ...
    @property
    def sigma_min(self) -> float:
        ...
    @property
    def singular_values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class MoveLimit(enum.IntEnum):
    """
    Why a move or trajectory is not feasible (see move_validation.hpp).
    """
    BASE_JOINT = 6
    COLLISION = 8
    INVALID_POSE = 13
    LEG_ACCELERATION = 12
    LEG_SPEED = 11
    MAX_SLIDER = 4
    MAX_STROKE = 2
    MIN_SLIDER = 3
    MIN_STROKE = 1
    NONE = 0
    PLATFORM_JOINT = 7
    SIGMA_MIN = 10
    SLIDER_BRANCH = 5
    UNDECIDED = 14
    WORKSPACE = 9
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
    @property
    def label(self) -> str:
        """
        Short name, e.g. 'max_stroke'.
        """
class MoveValidation:
    """
    Result of validate_move / validate_trajectory.
    """
    def __bool__(self) -> bool:
        ...
    def __copy__(self) -> MoveValidation:
        ...
    def __deepcopy__(self, memo: dict) -> MoveValidation:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def clean_until(self) -> float:
        """
        [0, clean_until] is proved feasible.
        """
    @property
    def evaluations(self) -> int:
        ...
    @property
    def feasible(self) -> bool:
        ...
    @property
    def first_violation(self) -> float:
        """
        s of the first infeasible pose (a time for trajectories); NaN when feasible.
        """
    @property
    def leg(self) -> int:
        """
        Leg of the violation, -1 when none (the axis 0-2 for WORKSPACE).
        """
    @property
    def margin(self) -> float:
        ...
    @property
    def message(self) -> str:
        """
        One line for people.
        """
    @property
    def other_leg(self) -> int:
        """
        The second strut of a COLLISION, else -1.
        """
    @property
    def reason(self) -> MoveLimit:
        """
        A MoveLimit (NONE when feasible).
        """
    @property
    def status(self) -> Status:
        ...
class ConstraintMargins:
    """
    Smallest margin of each kind at one pose (negative = violated).
    """
    def __copy__(self) -> ConstraintMargins:
        ...
    def __deepcopy__(self, memo: dict) -> ConstraintMargins:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def collision(self) -> float:
        ...
    @property
    def joint(self) -> float:
        ...
    @property
    def sigma(self) -> float:
        ...
    @property
    def stroke(self) -> float:
        ...
    @property
    def workspace(self) -> float:
        ...
class AxisLimits:
    """
    Result of axis_limits_result: limits (6, 2) and what stops each end.
    """
    def __copy__(self) -> AxisLimits:
        ...
    def __deepcopy__(self, memo: dict) -> AxisLimits:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def evaluations(self) -> list:
        """
        Poses evaluated by each end's search.
        """
    @property
    def leg(self) -> list:
        ...
    @property
    def limits(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def other_leg(self) -> list:
        """
        The second strut of COLLISION ends (else -1).
        """
    @property
    def reason(self) -> list:
        """
        Six (min-end, max-end) pairs of MoveLimit.
        """
    @property
    def status(self) -> Status:
        ...
class Frame(enum.Enum):
    """
    Axes a relative move, twist or wrench is expressed in; str() is the short name.
    """
    BASE = 0
    TOOL = 2
    USER = 1
    @classmethod
    def __new__(cls, value):
        ...
    def __str__(self) -> str:
        ...
class Frames:
    """
    Base, user (work) and tool frames and the pivot point (see frames.hpp). Poses are 4x4 arrays;
    'platform' poses are the model's poses (T_base_platform).
    """
    def __copy__(self) -> Frames:
        ...
    def __deepcopy__(self, memo: dict) -> Frames:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, T_base_user: numpy.typing.ArrayLike | None = None, T_platform_tool: numpy.typing.ArrayLike | None = None, pivot: numpy.typing.ArrayLike | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def base_tool_from_platform(self, T_base_platform: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def displace(self, T_base_platform: numpy.typing.ArrayLike, delta: numpy.typing.ArrayLike, frame: Frame | str = ...) -> numpy.typing.NDArray[numpy.float64]:
        """
        Applies a relative move (translation of the pivot, rotation about it) given in the axes of frame (a Frame or 'base', 'user', 'tool').
        """
    def pivot_in_base(self, T_base_platform: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def pivot_in_platform(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def platform_from_base_tool(self, T_base_tool: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def platform_from_user_tool(self, T_user_tool: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        The model pose for a tool pose in the user frame; (4,4) or a batch (N,4,4): feed it to inverse_kinematics,
        the FK solvers' initial guesses or the trackers, and convert their poses back with user_tool_from_platform.
        """
    def platform_twist(self, T_base_platform: numpy.typing.ArrayLike, twist: numpy.typing.ArrayLike, frame: Frame | str = ...) -> numpy.typing.NDArray[numpy.float64]:
        """
        Twist (v, w) of the pivot in the frame's axes -> the model's twist (base axes, platform origin).
        """
    def platform_wrench(self, T_base_platform: numpy.typing.ArrayLike, wrench: numpy.typing.ArrayLike, frame: Frame | str = ...) -> numpy.typing.NDArray[numpy.float64]:
        """
        Wrench (f, moment about the pivot) in the frame's axes -> the model's wrench (base axes, about the platform origin).
        """
    def user_tool_from_platform(self, T_base_platform: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def T_base_user(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @T_base_user.setter
    def T_base_user(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def T_platform_tool(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @T_platform_tool.setter
    def T_platform_tool(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def pivot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Pivot point in the tool frame.
        """
    @pivot.setter
    def pivot(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class TrajectoryPeaks:
    """
    Peak leg speed, acceleration and force along a trajectory, with where.
    """
    def __copy__(self) -> TrajectoryPeaks:
        ...
    def __deepcopy__(self, memo: dict) -> TrajectoryPeaks:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def acceleration_leg(self) -> int:
        ...
    @property
    def acceleration_time(self) -> float:
        ...
    @property
    def bad_sample(self) -> int:
        ...
    @property
    def force_leg(self) -> int:
        ...
    @property
    def force_time(self) -> float:
        ...
    @property
    def peak_acceleration(self) -> float:
        ...
    @property
    def peak_force(self) -> float:
        ...
    @property
    def peak_speed(self) -> float:
        ...
    @property
    def speed_leg(self) -> int:
        ...
    @property
    def speed_time(self) -> float:
        ...
    @property
    def status(self) -> Status:
        ...
def _time_fk_solves(fk: ForwardKinematics, lengths: numpy.typing.ArrayLike, initial_guess: numpy.typing.ArrayLike) -> float:
    """
    Benchmark helper: thread CPU ns per ForwardKinematics::solve over the rows of lengths (N, 6), in C++.
    """
def _time_tracker_updates(tracker: StewartTracker, lengths: numpy.typing.ArrayLike) -> float:
    """
    Benchmark helper: thread CPU ns per StewartTracker::update over the rows of lengths (N, 6), on a copy of tracker.
    """
def axis_limits(model: StewartPlatform | GuidewayHexapod, T: numpy.typing.ArrayLike, pivot: numpy.typing.ArrayLike | None = None, *, min_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, characteristic_length: float | None = None, workspace_min: numpy.typing.ArrayLike | None = None, workspace_max: numpy.typing.ArrayLike | None = None, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, max_evaluations: typing.SupportsInt | typing.SupportsIndex = 200000) -> numpy.typing.NDArray[numpy.float64]:
    """
    (6, 2) array of [min, max] displacement (0 inside) along x, y, z of the base (the pivot translated) and
    about the base x, y, z axes through the pivot (radians, searched up to +-pi) keeping every constraint,
    the other five coordinates held. Raises HexapodError when the pose itself is infeasible.
    """
def axis_limits_result(model: StewartPlatform | GuidewayHexapod, T: numpy.typing.ArrayLike, pivot: numpy.typing.ArrayLike | None = None, *, min_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, characteristic_length: float | None = None, workspace_min: numpy.typing.ArrayLike | None = None, workspace_max: numpy.typing.ArrayLike | None = None, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, max_evaluations: typing.SupportsInt | typing.SupportsIndex = 200000) -> AxisLimits:
    """
    axis_limits with the reasons and legs of each end and the status (UNREACHABLE at an infeasible pose).
    """
def calibrate(nominal: StewartPlatform | GuidewayHexapod, poses: numpy.typing.ArrayLike, lengths: numpy.typing.ArrayLike, options: CalibrationOptions = ...) -> CoreCalibrationResult:
    """
    Identifies the model from measured poses ((N,4,4) or (N,6) xyz-rpy) and leg readings (N,6).
    """
def calibration_candidates(model: StewartPlatform | GuidewayHexapod, options: CandidateOptions = ...) -> numpy.typing.NDArray[numpy.float64]:
    """
    Random feasible poses around the home pose (N,4,4): the working-area candidates for pose selection.
    """
def calibration_design(model: StewartPlatform | GuidewayHexapod, poses: numpy.typing.ArrayLike, free_parameters: collections.abc.Sequence[str] = [], rank_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> CalibrationDesign:
    """
    Identifiability of the calibration parameters from these poses.
    """
def calibration_parameter_names(model: StewartPlatform | GuidewayHexapod) -> list[str]:
    """
    Every calibration parameter name of this hexapod type (42 or 61).
    """
@typing.overload
def default_bounds(hexapod: StewartPlatform, step: typing.Any = None) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]], "FixedSize(2)"]:
    """
    The automatic evaluation box (lower, upper); with step, snapped outwards as auto_bounds does.
    """
@typing.overload
def default_bounds(hexapod: GuidewayHexapod, step: typing.Any = None) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]], "FixedSize(2)"]:
    ...
def dietmaier_lengths() -> numpy.typing.NDArray[numpy.float64]:
    """
    The lengths that give 40 real modes.
    """
def dietmaier_platform() -> StewartPlatform:
    """
    Dietmaier's 1998 platform: 40 real assembly modes.
    """
def division_point_hexapod() -> StewartPlatform:
    """
    The planar 6-6 of movements A and B (docs/tracking).
    """
@typing.overload
def evaluate_workspace(hexapod: StewartPlatform, options: WorkspaceOptions, progress: collections.abc.Callable[[int, int], typing.Any] | None = None) -> WorkspaceResult:
    """
    Working area and averaged metrics. progress(done, total) is called about every 50 ms from the calling thread (GIL held); Ctrl-C stops the workers.
    """
@typing.overload
def evaluate_workspace(hexapod: GuidewayHexapod, options: WorkspaceOptions, progress: collections.abc.Callable[[int, int], typing.Any] | None = None) -> WorkspaceResult:
    ...
def industrial_hexapod() -> StewartPlatform:
    """
    The semi-regular planar industrial hexapod (home z = 0.5).
    """
def kinematic_metrics(jacobian: numpy.typing.ArrayLike, characteristic_length: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> KinematicMetrics:
    """
    KinematicMetrics of a (6,6) Jacobian (fields: floats), or of (N,6,6) Jacobians (fields: arrays with N rows). The rotational columns are divided by
    characteristic_length first (1.0 = raw Jacobian); non-finite rows of a batch give NaN.
    """
def leg_forces_from_wrench(model: StewartPlatform | GuidewayHexapod, T: numpy.typing.ArrayLike, wrench: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    f with J^T f = w: the leg forces that exert the wrench w on the platform (f > 0 pushes it from the base).
    """
def leg_rates_from_twist(model: StewartPlatform | GuidewayHexapod, T: numpy.typing.ArrayLike, twist: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    J x: strut length rates (slider travel rates) for a twist (v, w).
    """
def move_margins(model: StewartPlatform | GuidewayHexapod, T_from: numpy.typing.ArrayLike, T_to: numpy.typing.ArrayLike, s: numpy.typing.ArrayLike, pivot: numpy.typing.ArrayLike | None = None, *, min_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, characteristic_length: float | None = None, workspace_min: numpy.typing.ArrayLike | None = None, workspace_max: numpy.typing.ArrayLike | None = None) -> dict:
    """
    Smallest margin of each kind along the move at the parameters s (N,): a dict of (N,) arrays 'stroke'
    (length; slider travel for the guideway), 'joint' (strut . axis - cos(cone) |strut|, length), 'collision'
    (distance - diameter), 'sigma' (sigma_min - min_sigma), 'workspace'. +inf where a check is off.
    """
def nearby_assembly_modes(platform: StewartPlatform, lengths: numpy.typing.ArrayLike, current: numpy.typing.ArrayLike, max_distance: typing.SupportsFloat | typing.SupportsIndex = ...) -> list[NearbyAssemblyMode]:
    """
    The assembly modes for lengths sorted by distance from the current pose (the first is normally
    the current branch): for a tracker that flags an ambiguous branch.
    """
def nearest_rotation(matrix: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    The rotation nearest to a 3x3 matrix (Frobenius norm; SVD projection onto SO(3)), or to each of
    an (N,3,3) batch. For rotations read from files with few decimals; check rotation_defect first
    when the input may be far from a rotation.
    """
def orientation_samples(arg0: WorkspaceOptions) -> list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]]:
    """
    Tool-axis rotations R_tilt (vertical first, then ring by ring), a list of 3x3 arrays.
    """
def paper_trajectory(which: PaperTrajectory | str, t: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    Pose (4x4) of movement 'A' (eq. 20) or 'B' (eq. 21) at time t [s].
    """
def paper_trajectory_xyz_rpy_deg(which: PaperTrajectory | str, t: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    (x, y, z, alpha, beta, gamma) with the angles in degrees, as the paper.
    """
def path_tracker_kernels() -> str:
    """
    The instruction set of solve_all's eight-lane path-tracker kernels on this CPU: 'avx512', 'avx2'
    or 'sse2' (the environment variable HEXAPOD_LANE_KERNELS=baseline|avx2|avx512, read once, can
    choose another).
    """
def pose_error(a: numpy.typing.ArrayLike, b: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Twist (ta - tb, log(Ra Rb^T)) from b to a, base frame.
    """
def pose_from_quaternion(translation: numpy.typing.ArrayLike, quaternion: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    4x4 pose from a translation and a quaternion (w, x, y, z).
    """
def pose_from_rotation_vector(translation: numpy.typing.ArrayLike, rotation_vector: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    4x4 pose from a translation and a rotation vector (axis * angle).
    """
def pose_from_rpy(translation: numpy.typing.ArrayLike, rpy: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    4x4 pose from a translation and roll-pitch-yaw angles (radians): R = Rz(yaw) Ry(pitch) Rx(roll).
    """
def pose_from_xyz_rpy(xyz_rpy: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    4x4 pose from (x, y, z, roll, pitch, yaw), the paper's X1 vector.
    """
def quaternion_from_pose(pose: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Unit quaternion (w, x, y, z), w >= 0, of a pose's rotation.
    """
def quaternion_from_rotation(rotation: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def retract(pose: numpy.typing.ArrayLike, twist: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Applies a base-frame twist (v, w): (t + v, exp(w) R).
    """
def rotation_defect(matrix: typing.Any) -> typing.Any:
    """
    max |R^T R - I| + |det R - 1| of a 3x3 matrix (a float), or of each of an (N,3,3) batch (an array).
    Pose arguments must have a defect of at most 1e-6.
    """
def rotation_from_quaternion(quaternion: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def rotation_from_rpy(rpy: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def rotation_vector_from_pose(pose: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Rotation vector (axis * angle, angle in [0, pi]) of a pose's rotation.
    """
def rpy_from_pose(pose: numpy.typing.ArrayLike) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    (translation, rpy) of a 4x4 pose; pitch in [-pi/2, pi/2], roll = 0 at gimbal lock.
    """
def rpy_from_rotation(rotation: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def sample_paper_trajectory(which: PaperTrajectory | str, period: typing.SupportsFloat | typing.SupportsIndex = 0.001, duration: typing.SupportsFloat | typing.SupportsIndex = 4.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    (N, 4, 4) samples.
    """
def select_calibration_poses(model: StewartPlatform | GuidewayHexapod, candidates: numpy.typing.ArrayLike, k: typing.SupportsInt | typing.SupportsIndex, free_parameters: collections.abc.Sequence[str] = []) -> CalibrationDesign:
    """
    K candidates chosen D-optimally (greedy, then exchanges); indices into candidates.
    """
def simulate_tracking(platform: StewartPlatform | GuidewayHexapod, poses: numpy.typing.ArrayLike, period: typing.SupportsFloat | typing.SupportsIndex = 0.001, options: TrackerOptions = ..., wrong_branch_error: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> dict:
    """
    True poses (N,4,4) -> IK lengths (slider parameters for a GuidewayHexapod) -> StewartTracker (GuidewayTracker);
    per-cycle arrays (cycles 1..N-1) and counts.
    """
def so3_exp(rotation_vector: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def so3_log(rotation: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def solve_all(platform: StewartPlatform, lengths: numpy.typing.ArrayLike, max_attempts: typing.SupportsInt | typing.SupportsIndex = 3, num_threads: typing.SupportsInt | typing.SupportsIndex = 1, max_path_steps: typing.SupportsInt | typing.SupportsIndex = 80000) -> AllSolutionsResult:
    """
    Every real forward-kinematics solution (assembly mode) for strut lengths (6,), with a
    completeness report. Parameter homotopy in Study parameters from a stored generic start system.
    Lengths with no real solution give an empty list; NaN/Inf/non-positive lengths give
    status INVALID_INPUT. num_threads threads share the 40 paths (same result). max_path_steps bounds
    the work (path-tracker steps); when it runs out, status is MAX_ITERATIONS and
    report.budget_exhausted is set. report.reason says why an answer is not complete.
    """
def solve_all_batch(platform: StewartPlatform, lengths: numpy.typing.ArrayLike, num_threads: typing.SupportsInt | typing.SupportsIndex = 0, max_attempts: typing.SupportsInt | typing.SupportsIndex = 3, max_path_steps: typing.SupportsInt | typing.SupportsIndex = 80000) -> list[AllSolutionsResult]:
    """
    solve_all for each row of lengths (N, 6), spread over num_threads threads (0 = all cores, at
    most 64). Ctrl-C stops it within about one solve per thread (KeyboardInterrupt).
    """
def solve_nlopt_batch(fk: ForwardKinematics, lengths: numpy.typing.ArrayLike, initial_guesses: numpy.typing.ArrayLike, algorithm: NloptAlgorithm, options: FkOptions = ..., seed: typing.SupportsInt | typing.SupportsIndex = 20260101) -> dict:
    """
    NLopt comparators (NOT real-time) on the same formulations; same result arrays as solve_batch.
    """
def trajectory_peaks(model: StewartPlatform | GuidewayHexapod, poses: numpy.typing.ArrayLike, times: numpy.typing.ArrayLike, wrench: numpy.typing.ArrayLike | None = None) -> TrajectoryPeaks:
    """
    Peaks along poses (N,4,4) at times (N,): speeds from divided differences, forces J^-T w for the constant wrench.
    """
def twist_from_leg_rates(model: StewartPlatform | GuidewayHexapod, T: numpy.typing.ArrayLike, leg_rates: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    J^-1 qdot; raises at a singular pose.
    """
def validate_move(model: StewartPlatform | GuidewayHexapod, T_from: numpy.typing.ArrayLike, T_to: numpy.typing.ArrayLike, pivot: numpy.typing.ArrayLike | None = None, *, min_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, characteristic_length: float | None = None, workspace_min: numpy.typing.ArrayLike | None = None, workspace_max: numpy.typing.ArrayLike | None = None, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, max_evaluations: typing.SupportsInt | typing.SupportsIndex = 200000, frames: Frames | None = None) -> MoveValidation:
    """
    Certified check of the straight move T_from -> T_to (translation of the pivot linear in s, rotation on the
    geodesic about the pivot; pivot in the platform frame, default its origin). Every constraint of the model
    (stroke or slider range, joint cones, strut collisions) plus optional min_sigma and a workspace box on the
    pivot's base-frame position. No violation between samples is missed (docs/controller.md). With frames (a
    Frames), T_from and T_to are tool poses in the user frame and the pivot is frames.pivot (pivot must be None);
    the move is the same motion in every frame.
    """
def validate_trajectory(model: StewartPlatform | GuidewayHexapod, poses: numpy.typing.ArrayLike, times: numpy.typing.ArrayLike, pivot: numpy.typing.ArrayLike | None = None, *, min_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, characteristic_length: float | None = None, workspace_min: numpy.typing.ArrayLike | None = None, workspace_max: numpy.typing.ArrayLike | None = None, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, max_evaluations: typing.SupportsInt | typing.SupportsIndex = 200000, max_leg_speed: typing.SupportsFloat | typing.SupportsIndex = ..., max_leg_acceleration: typing.SupportsFloat | typing.SupportsIndex = ..., frames: Frames | None = None) -> MoveValidation:
    """
    Validates poses (N,4,4) at increasing times (N,): each segment a certified straight move, plus leg speed and
    acceleration limits on divided differences. first_violation is a time. With frames (a Frames), the poses
    are tool poses in the user frame and the pivot is frames.pivot (pivot must be None).
    """
def wrench_from_leg_forces(model: StewartPlatform | GuidewayHexapod, T: numpy.typing.ArrayLike, leg_forces: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    J^T f.
    """
def xyz_rpy_from_pose(pose: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
__version__: str = '0.1.0'
