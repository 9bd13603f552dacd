"""
hexapod C++ core: kinematics of Stewart-platform manipulators
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Algorithm', 'AllSolutionsReport', 'AllSolutionsResult', 'AssemblyMode', 'Constraint', 'FkOptions', 'FkResult', 'Formulation', 'ForwardKinematics', 'GuidewayForwardKinematics', 'GuidewayHexapod', 'GuidewayTracker', 'HexapodError', 'JointLimits', 'KinematicMetrics', 'MetricSummary', 'NearbyAssemblyMode', 'NloptAlgorithm', 'PaperTrajectory', 'PointLimit', 'Predictor', 'SliderBranch', 'Status', 'StewartPlatform', 'StewartTracker', 'TrackResult', 'TrackStatus', 'TrackerOptions', 'WorkspaceOptions', 'WorkspaceResult', 'default_bounds', 'dietmaier_lengths', 'dietmaier_platform', 'division_point_hexapod', 'evaluate_workspace', 'industrial_hexapod', 'kinematic_metrics', 'nearby_assembly_modes', 'orientation_samples', 'paper_trajectory', 'paper_trajectory_xyz_rpy_deg', 'path_tracker_kernels', 'pose_error', 'pose_from_quaternion', 'pose_from_rotation_vector', 'pose_from_rpy', 'pose_from_xyz_rpy', 'quaternion_from_pose', 'quaternion_from_rotation', 'retract', 'rotation_from_quaternion', 'rotation_from_rpy', 'rotation_vector_from_pose', 'rpy_from_pose', 'rpy_from_rotation', 'sample_paper_trajectory', 'simulate_tracking', 'so3_exp', 'so3_log', 'solve_all', 'solve_all_batch', 'solve_nlopt_batch', 'xyz_rpy_from_pose']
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
    Singular-value measures of a Jacobian (paper eqs. 9-11).
    """
    def __copy__(self) -> KinematicMetrics:
        ...
    def __deepcopy__(self, memo: dict) -> KinematicMetrics:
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
    def manipulability(self) -> float:
        ...
    @property
    def sigma_max(self) -> float:
        ...
    @property
    def sigma_min(self) -> float:
        ...
    @property
    def singular_values(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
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
    def inverse_kinematics(self, poses: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Strut lengths (6,) at one pose, (N,6) for N poses. Poses are 4x4 matrices ((N,4,4)) or
        (x, y, z, roll, pitch, yaw) rows ((N,6)). Out-of-stroke lengths are returned as computed; reachable() tells.
        """
    def jacobian(self, poses: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jacobian (6,6) at one pose, (N,6,6) for N poses (NaN where singular). Twist (v, w) in the base frame.
        """
    def metrics(self, poses: numpy.typing.ArrayLike, characteristic_length: float | None = None) -> typing.Any:
        """
        KinematicMetrics of the Jacobian at one pose, or a dict of arrays for N poses. The rotational
        columns are divided by characteristic_length (default: the platform's characteristic_length).
        """
    def reachable(self, poses: numpy.typing.ArrayLike) -> typing.Any:
        """
        True where every constraint holds (stroke or slider range, joint cones, collisions).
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
    def inverse_kinematics(self, poses: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Slider parameters s (6,) in [0,1] at one pose, (N,6) for N poses, on the configured branch. Values
        outside [0,1] (off the guideway) or NaN (strut cannot reach the guideway line) mean unreachable.
        """
    def jacobian(self, poses: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jacobian (6,6) at one pose, (N,6,6) for N poses (NaN where singular). Twist (v, w) in the base frame.
        """
    def metrics(self, poses: numpy.typing.ArrayLike, characteristic_length: float | None = None) -> typing.Any:
        """
        KinematicMetrics of the Jacobian at one pose, or a dict of arrays for N poses. The rotational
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
    Grid, orientation sampling, spin rule and Jacobian normalisation of the kinematic evaluation (angles in radians). See docs/evaluation/README.md.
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
    def __init__(self, *, auto_bounds: bool = True, lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = [0.0, 0.0, 0.0], upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = [0.0, 0.0, 0.0], step: typing.SupportsFloat | typing.SupportsIndex = 1.0, cone_half_angle: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, tilt_levels: typing.SupportsInt | typing.SupportsIndex = 3, azimuths: typing.SupportsInt | typing.SupportsIndex = 16, spin_search: bool = True, spin_range: typing.SupportsFloat | typing.SupportsIndex = 1.0471975511965976, spin_step: typing.SupportsFloat | typing.SupportsIndex = 0.08726646259971647, characteristic_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_condition_number: typing.SupportsFloat | typing.SupportsIndex = 1000.0, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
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
    def solve(self, lengths: numpy.typing.ArrayLike, initial_guess: numpy.typing.ArrayLike, options: FkOptions | None = None) -> FkResult:
        """
        One solve; non-convergence is result.status, not an exception.
        """
    def solve_batch(self, lengths: numpy.typing.ArrayLike, initial_guesses: numpy.typing.ArrayLike, options: FkOptions | None = None, warm_start: bool = False) -> dict:
        """
        Batch solve: lengths (N,6); initial_guesses one pose or N poses; warm_start seeds each row with the
        previous answer. Returns a dict of arrays: poses (N,4,4), status (int, see Status), iterations,
        evaluations, residual_norm, sigma_min, time_ns (each solve timed in C++).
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
    def solve(self, sliders: numpy.typing.ArrayLike, initial_guess: numpy.typing.ArrayLike, options: FkOptions | None = None) -> FkResult:
        ...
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
    def __init__(self, model: StewartPlatform, initial_pose: numpy.typing.ArrayLike, options: TrackerOptions = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self, pose: numpy.typing.ArrayLike) -> None:
        ...
    def update(self, measurement: numpy.typing.ArrayLike) -> TrackResult:
        """
        One control cycle; returns a TrackResult.
        """
    @property
    def options(self) -> TrackerOptions:
        ...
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
    def __init__(self, model: GuidewayHexapod, initial_pose: numpy.typing.ArrayLike, options: TrackerOptions = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self, pose: numpy.typing.ArrayLike) -> None:
        ...
    def update(self, measurement: numpy.typing.ArrayLike) -> TrackResult:
        """
        One control cycle; returns a TrackResult.
        """
    @property
    def options(self) -> TrackerOptions:
        ...
    @property
    def pose(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
@typing.overload
def default_bounds(hexapod: StewartPlatform) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]], "FixedSize(2)"]:
    ...
@typing.overload
def default_bounds(hexapod: GuidewayHexapod) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]], "FixedSize(2)"]:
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
def kinematic_metrics(jacobian: numpy.typing.ArrayLike, characteristic_length: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> typing.Any:
    """
    Metrics of a (6,6) Jacobian, or a dict of arrays for (N,6,6). The rotational columns are divided by
    characteristic_length first (1.0 = raw Jacobian); non-finite rows of a batch give NaN.
    """
def nearby_assembly_modes(platform: StewartPlatform, lengths: numpy.typing.ArrayLike, current: numpy.typing.ArrayLike, max_distance: typing.SupportsFloat | typing.SupportsIndex = ...) -> list[NearbyAssemblyMode]:
    """
    The assembly modes for lengths sorted by distance from the current pose (the first is normally
    the current branch): for a tracker that flags an ambiguous branch.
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
def simulate_tracking(platform: StewartPlatform, poses: numpy.typing.ArrayLike, period: typing.SupportsFloat | typing.SupportsIndex = 0.001, options: TrackerOptions = ..., wrong_branch_error: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> dict:
    """
    True poses (N,4,4) -> IK lengths -> tracker; per-cycle arrays (cycles 1..N-1) and counts.
    """
def so3_exp(rotation_vector: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def so3_log(rotation: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
def solve_all(platform: StewartPlatform, lengths: numpy.typing.ArrayLike, max_attempts: typing.SupportsInt | typing.SupportsIndex = 3, num_threads: typing.SupportsInt | typing.SupportsIndex = 1) -> AllSolutionsResult:
    """
    Every real forward-kinematics solution (assembly mode) for strut lengths (6,), with a
    completeness report. Parameter homotopy in Study parameters from a stored generic start system.
    Lengths with no real solution give an empty list; NaN/Inf/non-positive lengths give
    status INVALID_INPUT. num_threads threads share the 40 paths (same result).
    """
def solve_all_batch(platform: StewartPlatform, lengths: numpy.typing.ArrayLike, num_threads: typing.SupportsInt | typing.SupportsIndex = 0, max_attempts: typing.SupportsInt | typing.SupportsIndex = 3) -> list[AllSolutionsResult]:
    """
    solve_all for each row of lengths (N, 6), spread over num_threads threads (0 = all cores).
    """
def solve_nlopt_batch(fk: ForwardKinematics, lengths: numpy.typing.ArrayLike, initial_guesses: numpy.typing.ArrayLike, algorithm: NloptAlgorithm, options: FkOptions = ..., seed: typing.SupportsInt | typing.SupportsIndex = 20260101) -> dict:
    """
    NLopt comparators (NOT real-time) on the same formulations; same result arrays as solve_batch.
    """
def xyz_rpy_from_pose(pose: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    ...
__version__: str = '0.1.0'
