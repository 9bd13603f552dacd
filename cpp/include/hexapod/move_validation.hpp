#pragma once
// Certified validation of straight moves: is every pose between T_from and T_to feasible?
//
// A straight move about a pivot point c (in the platform frame): the pivot's base-frame position
// moves linearly, c(s) = c0 + s (c1 - c0), and the orientation follows the geodesic
// R(s) = R0 exp(s log(R0^T R1)), s in [0, 1]; T(s) = (R(s), c(s) - R(s) c). With c = 0 (the default)
// the tool origin moves on a line.
//
// Certification (docs/controller.md derives every bound): each constraint j has a margin m_j(s)
// (>= 0 when met), a bound L_j on |dm_j/ds| and a bound K_j on d2m_j/ds2 valid over the interval
// being examined. An interval [a, b] is clean when, for every j, (m_j(a) + m_j(b) - L_j h) / 2 > 0 or
// min(m_j(a), m_j(b)) - K_j h^2 / 8 > 0 (h = b - a); otherwise it is halved. The search runs left to
// right, so the first violation found is the first one of the move; it is bracketed to `tolerance`
// in s. A violation between samples cannot be missed, except one shallower than the margins'
// rounding floor (1e-12 of the geometry's size), which intervals narrower than `tolerance` accept
// as a touch. sigma_min is certified like the others (Weyl's inequality for the first order, sigma_min
// as a minimum of |J x| over unit x for the second). Bounded work: at most `max_evaluations`
// poses; when the cap is hit the result is undecided (feasible = false, status MaxIterations,
// clean_until = how far the move is proved clean).

#include <limits>

#include "hexapod/guideway.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

/// Why a move (or trajectory) is not feasible.
enum class MoveLimit : int {
  None = 0,
  MinStroke = 1,        ///< strut shorter than min_length
  MaxStroke = 2,        ///< strut longer than max_length
  MinSlider = 3,        ///< slider before its guideway's start (s < 0)
  MaxSlider = 4,        ///< slider beyond its guideway's end (s > 1)
  SliderBranch = 5,     ///< strut sphere misses its guideway line: the two slider roots met (branch ambiguity)
  BaseJoint = 6,        ///< strut outside its base joint's cone
  PlatformJoint = 7,    ///< strut outside its platform joint's cone
  Collision = 8,        ///< two struts closer than the strut diameter (leg and other_leg)
  Workspace = 9,        ///< the pivot point outside the user's workspace box (leg = axis 0..2)
  SigmaMin = 10,        ///< sigma_min of the Jacobian below the margin (near a singularity, where branches meet)
  LegSpeed = 11,        ///< trajectories: leg speed above the limit
  LegAcceleration = 12, ///< trajectories: leg acceleration above the limit
  InvalidPose = 13,     ///< non-finite input pose
  Undecided = 14,       ///< the evaluation cap was hit before the move was decided
};
/// A short stable name ("max_stroke", "collision", ...). Real-time safe.
const char* to_string(MoveLimit limit) noexcept;

struct MoveOptions {
  /// Centre of rotation in the platform (pose) frame; Frames::pivot_in_platform() converts from the tool frame.
  /// Finite, each coordinate at most kMaxCoordinate (1e100) in magnitude, else InvalidInput.
  Vector3d pivot = Vector3d::Zero();
  /// Least admissible sigma_min of the Jacobian (rotational columns divided by characteristic_length,
  /// as kinematic_metrics()); 0 switches the check off.
  double min_sigma = 0.0;
  /// Length normalising the rotational columns for min_sigma; <= 0 means the model's characteristic_length().
  double characteristic_length = 0.0;
  /// User workspace: a box on the pivot point's base-frame position (infinite = no limit).
  Vector3d workspace_min = Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Vector3d workspace_max = Vector3d::Constant(std::numeric_limits<double>::infinity());
  /// Width in s to which a violation is bracketed.
  double tolerance = 1e-9;
  /// Hard cap on pose evaluations (bounded work).
  int max_evaluations = 200000;
};

struct MoveValidation {
  bool feasible = false;
  /// Ok when decided; MaxIterations when the cap was hit; InvalidInput for bad poses or options.
  Status status = Status::InvalidInput;
  /// s of the first infeasible pose found (the violation starts within `tolerance` before it); NaN when feasible.
  double first_violation = std::numeric_limits<double>::quiet_NaN();
  /// [0, clean_until] is proved feasible (1 when feasible).
  double clean_until = 0.0;
  int leg = -1;        ///< the leg of the violation (-1 when none; the axis for Workspace)
  int other_leg = -1;  ///< the second strut of a Collision
  MoveLimit reason = MoveLimit::None;
  double margin = 0.0;  ///< the violated margin at first_violation (negative; length units, radians for cones)
  int evaluations = 0;  ///< poses evaluated
};

/// A straight move (see the top of this file). Real-time safe.
struct StraightMove {
  Vector3d pivot_start = Vector3d::Zero();  ///< c0, base frame
  Vector3d pivot_travel = Vector3d::Zero(); ///< c1 - c0, base frame
  Matrix3d start_rotation = Matrix3d::Identity();
  Vector3d rotation_vector = Vector3d::Zero();  ///< log(R0^T R1), in the platform frame
  Vector3d pivot = Vector3d::Zero();            ///< c, platform frame

  static StraightMove between(const Pose& T_from, const Pose& T_to, const Vector3d& pivot) noexcept;
  Pose at(double s) const noexcept;
  /// Bound on the speed |dx/ds| of a platform-frame point p: |c1 - c0| + |w x (p - c)|, w = the rotation vector.
  double point_speed_bound(const Vector3d& p) const noexcept;
};

/// Certified validation of the straight move T_from -> T_to (stroke, joint cones, strut collisions,
/// workspace box, sigma_min). Uses about 35 KB of stack (the halving stack of 64 samples).
/// Real-time safe: no allocation, no exceptions; bounded work (options.max_evaluations).
MoveValidation validate_move(const StewartPlatform& model, const Pose& T_from, const Pose& T_to,
                             const MoveOptions& options = {}) noexcept;
/// The guideway type: slider range, branch (sphere meets its line), joint cones, collisions, ...
MoveValidation validate_move(const GuidewayHexapod& model, const Pose& T_from, const Pose& T_to,
                             const MoveOptions& options = {}) noexcept;

/// The same search on a prepared move (axis_limits() uses it).
MoveValidation validate_move(const StewartPlatform& model, const StraightMove& move, const MoveOptions& options) noexcept;
MoveValidation validate_move(const GuidewayHexapod& model, const StraightMove& move, const MoveOptions& options) noexcept;

/// The smallest margin of each kind at one pose (for plots and diagnostics): negative = violated.
struct ConstraintMargins {
  double stroke = 0.0;     ///< stroke (Stewart) or slider travel (guideway), length units; for the
                           ///< guideway also the branch margin l - distance(sphere centre, line)
  double joint = 0.0;      ///< joint cones, radians (+inf when no cone limit)
  double collision = 0.0;  ///< strut distance minus diameter (+inf when no diameter)
  double sigma = 0.0;      ///< sigma_min minus min_sigma (+inf when min_sigma = 0)
  double workspace = 0.0;  ///< distance of the pivot inside the workspace box (+inf when unbounded)
};
/// Real-time safe: no allocation, no exceptions.
ConstraintMargins constraint_margins(const StewartPlatform& model, const Pose& T, const MoveOptions& options = {}) noexcept;
ConstraintMargins constraint_margins(const GuidewayHexapod& model, const Pose& T, const MoveOptions& options = {}) noexcept;

}  // namespace hexapod
