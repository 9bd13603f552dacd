// Fuzz target: move validation and axis limits (both hexapod types), the frame conversions and the
// velocity/force maps, and a short validate_trajectory, on fuzzed geometries, poses (near the home
// pose, far, non-rigid, non-finite) and MoveOptions (pivot, min_sigma, workspace box, tolerance,
// max_evaluations, also out of range). Evaluation caps are small (<= 300 per search) so an input is
// cheap.
// Contract: set-up throws only InvalidGeometry (InvalidOptions from validate_trajectory);
// validate_move: InvalidInput <=> bad options or a non-finite/non-rigid pose (or one beyond 1e12
// sizes, whose travel may overflow), then reason
// InvalidPose and no work; feasible <=> reason None <=> (status Ok and clean_until == 1 and
// first_violation NaN); MaxIterations <=> Undecided; a violation has first_violation in [0, 1],
// clean_until <= first_violation, a margin that is not >= 0, leg and other_leg in [-1, 5] (an axis
// for Workspace, two distinct struts for Collision); 2 <= evaluations <= max_evaluations; the zero
// move T -> T is feasible exactly when every constraint_margins() entry is >= 0; a feasible move
// ends at a feasible pose. axis_limits: InvalidInput exactly as above, Unreachable exactly when the
// pose is infeasible; otherwise every interval ordered around 0 (min <= 0 <= max), rotations within
// +-pi, evaluations within the cap, the interval's midpoints feasible; NaN limits otherwise.
// Frames: round trips and pivot positions exact to rounding; twists and wrenches keep the power
// v.f + w.m. Velocity maps: non-finite input => InvalidInput; an inverse answer solves J y = b.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "contracts.hpp"
#include "hexapod/axis_limits.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/trajectory_validation.hpp"
#include "hexapod/velocity_statics.hpp"
#include "make_geometry.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

constexpr int kMaxEvaluations = 300;  // per search: keeps an input (13 searches) cheap

bool is_defined(MoveLimit r) { return static_cast<int>(r) >= 0 && static_cast<int>(r) <= 14; }

// The documented rules for MoveOptions (move_validation.hpp), written independently of the code.
bool options_valid(const MoveOptions& o) {
  return o.pivot.allFinite() && o.pivot.cwiseAbs().maxCoeff() <= kMaxCoordinate && std::isfinite(o.min_sigma) && o.min_sigma >= 0.0 && std::isfinite(o.tolerance) &&
         o.tolerance > 0.0 && o.max_evaluations >= 2 && !std::isnan(o.characteristic_length) &&
         !o.workspace_min.array().isNaN().any() && !o.workspace_max.array().isNaN().any() &&
         (o.workspace_min.array() <= o.workspace_max.array()).all();
}

bool pose_valid(const Pose& T) { return T.is_finite() && rotation_defect(T.rotation) <= 1e-6; }

MoveOptions make_move_options(FuzzInput& in, double scale, const Pose& home) {
  MoveOptions o;
  o.max_evaluations = static_cast<int>(in.u16() % (kMaxEvaluations + 4)) - 3;
  const uint8_t flags = in.byte();
  if (flags & 1) o.pivot = scale * Vector3d(in.number(-1, 1), in.number(-1, 1), in.number(-1, 1));
  if (flags & 2) o.min_sigma = in.log_number(1e-6, 1.0) * (in.byte() & 1 ? 1.0 : -1.0);
  if (flags & 4) o.characteristic_length = scale * in.number(-0.5, 2.0);
  if (flags & 8) {
    for (int k = 0; k < 3; ++k) {
      o.workspace_min[k] = home.translation[k] - scale * in.number(-0.05, 0.5);
      o.workspace_max[k] = home.translation[k] + scale * in.number(-0.05, 0.5);
    }
  }
  o.tolerance = flags & 16 ? in.log_number(1e-12, 1e-1) : 1e-6;
  return o;
}

/// A pose near `home` (three times in four) or anywhere / hostile.
Pose make_pose(FuzzInput& in, double scale, const Pose& home) {
  if (in.byte() % 4 == 0) return in.pose(3.0 * scale, -3.0 * scale, 3.0 * scale);
  Pose T = in.pose(0.2 * scale, -0.2 * scale, 0.2 * scale);
  T.translation += home.translation;
  return T;
}

bool feasible_here(const ConstraintMargins& m) {
  return m.stroke >= 0.0 && m.joint >= 0.0 && m.collision >= 0.0 && m.sigma >= 0.0 && m.workspace >= 0.0;
}

void check_move(const MoveOptions& o, bool valid, const MoveValidation& r, bool trajectory = false) {
  HEXAPOD_FUZZ_CHECK(is_defined(r.reason));
  HEXAPOD_FUZZ_CHECK(r.status == Status::Ok || r.status == Status::MaxIterations || r.status == Status::InvalidInput);
  HEXAPOD_FUZZ_CHECK(r.feasible == (r.reason == MoveLimit::None));
  HEXAPOD_FUZZ_CHECK(r.leg >= -1 && r.leg < kNumLegs && r.other_leg >= -1 && r.other_leg < kNumLegs);
  // A trajectory stops at its first violation in time: a bad later sample may go unreported.
  if (trajectory && !valid && r.status != Status::InvalidInput) return;
  HEXAPOD_FUZZ_CHECK((r.status == Status::InvalidInput) == !valid);
  if (!valid) {
    HEXAPOD_FUZZ_CHECK(r.reason == MoveLimit::InvalidPose && !r.feasible);
    if (!trajectory) HEXAPOD_FUZZ_CHECK(r.evaluations == 0);
    return;
  }
  if (!trajectory) HEXAPOD_FUZZ_CHECK(r.evaluations >= 2 && r.evaluations <= o.max_evaluations);
  HEXAPOD_FUZZ_CHECK((r.status == Status::MaxIterations) == (r.reason == MoveLimit::Undecided));
  if (r.feasible) {
    HEXAPOD_FUZZ_CHECK(r.status == Status::Ok && std::isnan(r.first_violation) && r.leg == -1 && r.other_leg == -1);
    if (!trajectory) HEXAPOD_FUZZ_CHECK(r.clean_until == 1.0);
    return;
  }
  if (r.status == Status::MaxIterations) {
    HEXAPOD_FUZZ_CHECK(std::isnan(r.first_violation));
    if (!trajectory) HEXAPOD_FUZZ_CHECK(r.clean_until >= 0.0 && r.clean_until < 1.0);
    return;
  }
  // A violation.
  HEXAPOD_FUZZ_CHECK(r.reason != MoveLimit::InvalidPose);
  if (!trajectory) {
    HEXAPOD_FUZZ_CHECK(r.reason != MoveLimit::LegSpeed && r.reason != MoveLimit::LegAcceleration);
    HEXAPOD_FUZZ_CHECK(r.first_violation >= 0.0 && r.first_violation <= 1.0);
  }
  HEXAPOD_FUZZ_CHECK(r.clean_until <= r.first_violation);
  if (r.reason != MoveLimit::LegSpeed && r.reason != MoveLimit::LegAcceleration) HEXAPOD_FUZZ_CHECK(!(r.margin >= 0.0));
  if (r.reason == MoveLimit::Workspace) HEXAPOD_FUZZ_CHECK(r.leg >= 0 && r.leg < 3);
  if (r.reason == MoveLimit::Collision) HEXAPOD_FUZZ_CHECK(r.leg >= 0 && r.other_leg >= 0 && r.leg != r.other_leg);
}

template <class Hexapod>
bool zero_move_feasible(const Hexapod& hexa, const Pose& T, const MoveOptions& o) {
  MoveOptions cheap = o;
  cheap.max_evaluations = std::max(cheap.max_evaluations, 2);
  return validate_move(hexa, T, T, cheap).feasible;
}

template <class Hexapod>
void check_axis_limits(const Hexapod& hexa, const Pose& T, const MoveOptions& o) {
  const AxisLimits a = axis_limits(hexa, T, o);
  const bool valid = options_valid(o) && pose_valid(T);
  HEXAPOD_FUZZ_CHECK(a.status == Status::Ok || a.status == Status::MaxIterations || a.status == Status::Unreachable ||
                     a.status == Status::InvalidInput);
  HEXAPOD_FUZZ_CHECK((a.status == Status::InvalidInput) == !valid);
  if (!valid) {
    HEXAPOD_FUZZ_CHECK(a.limits.array().isNaN().all());
    return;
  }
  const bool here = zero_move_feasible(hexa, T, o);
  HEXAPOD_FUZZ_CHECK((a.status == Status::Unreachable) == !here);
  if (!here) {
    HEXAPOD_FUZZ_CHECK(a.limits.array().isNaN().all() && a.reason[0][0] != MoveLimit::None);
    return;
  }
  bool undecided = false;
  for (int axis = 0; axis < 6; ++axis) {
    const double lo = a.limits(axis, 0), hi = a.limits(axis, 1);
    HEXAPOD_FUZZ_CHECK(!std::isnan(lo) && !std::isnan(hi) && lo <= 0.0 && hi >= 0.0);
    if (axis >= 3) HEXAPOD_FUZZ_CHECK(lo >= -M_PI && hi <= M_PI);
    for (int side = 0; side < 2; ++side) {
      HEXAPOD_FUZZ_CHECK(is_defined(a.reason[axis][side]) && a.reason[axis][side] != MoveLimit::InvalidPose);
      HEXAPOD_FUZZ_CHECK(a.leg[axis][side] >= -1 && a.leg[axis][side] < kNumLegs);
      HEXAPOD_FUZZ_CHECK(a.evaluations[axis][side] >= 0 && a.evaluations[axis][side] <= o.max_evaluations);
      undecided |= a.reason[axis][side] == MoveLimit::Undecided;
      // [min, max] is proved feasible: the midpoint of each side is a feasible pose.
      const double travel = 0.5 * a.limits(axis, side);
      if (!std::isfinite(travel) || travel == 0.0) continue;
      Pose mid = T;
      if (axis < 3) {
        mid.translation[axis] += travel;
      } else {
        mid = rotate_about(T, so3_exp(travel * Vector3d::Unit(axis - 3)), T.transform(o.pivot));
      }
      HEXAPOD_FUZZ_CHECK(zero_move_feasible(hexa, mid, o));
    }
  }
  HEXAPOD_FUZZ_CHECK((a.status == Status::MaxIterations) == undecided);
}

// Frames: exact compositions (to rounding) and power-preserving twist/wrench maps.
void check_frames(FuzzInput& in, double scale, const Pose& T) {
  Frames f;
  f.T_base_user = in.pose(scale, -scale, scale);
  f.T_platform_tool = in.pose(0.5 * scale, -0.5 * scale, 0.5 * scale);
  f.p_tool_pivot = scale * Vector3d(in.number(-1, 1), in.number(-1, 1), in.number(-1, 1));
  const Frame frame = static_cast<Frame>(in.byte() % 3);
  Pose delta = in.pose(0.1 * scale, -0.1 * scale, 0.1 * scale);
  Vector6d x, y;
  for (int i = 0; i < 6; ++i) x[i] = in.number(-1, 1), y[i] = in.number(-1, 1);
  // Every call on anything: noexcept, no crash.
  const Pose user_tool = f.user_tool_from_platform(T);
  const Pose back = f.platform_from_user_tool(user_tool);
  const Pose base_tool = f.base_tool_from_platform(T);
  const Pose back2 = f.platform_from_base_tool(base_tool);
  const Pose moved = f.displace(T, delta, frame);
  const Vector6d twist = f.platform_twist(T, x, frame);
  const Vector6d wrench = f.platform_wrench(T, y, frame);
  const bool sane = pose_valid(T) && pose_valid(f.T_base_user) && pose_valid(f.T_platform_tool) && pose_valid(delta) &&
                    f.p_tool_pivot.allFinite() && x.allFinite() && y.allFinite() &&
                    rotation_defect(T.rotation) < 1e-12 && rotation_defect(f.T_base_user.rotation) < 1e-12 &&
                    rotation_defect(f.T_platform_tool.rotation) < 1e-12 && rotation_defect(delta.rotation) < 1e-12;
  if (!sane) return;
  const double size = 1.0 + T.translation.norm() + f.T_base_user.translation.norm() +
                      f.T_platform_tool.translation.norm() + f.p_tool_pivot.norm() + delta.translation.norm();
  if (!std::isfinite(size) || size > 1e12 || !(x.norm() < 1e100) || !(y.norm() < 1e100)) return;  // no overflow
  const double tol = 1e-9 * size;
  HEXAPOD_FUZZ_CHECK((back.translation - T.translation).norm() <= tol && (back.rotation - T.rotation).norm() <= 1e-9);
  HEXAPOD_FUZZ_CHECK((back2.translation - T.translation).norm() <= tol && (back2.rotation - T.rotation).norm() <= 1e-9);
  HEXAPOD_FUZZ_CHECK(moved.is_finite() && rotation_defect(moved.rotation) < 1e-9);
  // A pure rotation about the pivot leaves the pivot in place.
  Pose turn = delta;
  turn.translation.setZero();
  const Pose turned = f.displace(T, turn, frame);
  HEXAPOD_FUZZ_CHECK((f.pivot_in_base(turned) - f.pivot_in_base(T)).norm() <= tol);
  // A pure translation moves the pivot by the translation's length.
  Pose shift;
  shift.translation = delta.translation;
  const double moved_by = (f.pivot_in_base(f.displace(T, shift, frame)) - f.pivot_in_base(T)).norm();
  HEXAPOD_FUZZ_CHECK(std::abs(moved_by - delta.translation.norm()) <= tol);
  // Power: the same motion and load in any frame and about any point.
  const double power = x.dot(y), mapped = twist.dot(wrench);
  const double r = (f.pivot_in_base(T) - T.translation).norm();
  HEXAPOD_FUZZ_CHECK(std::abs(power - mapped) <= 1e-9 * (1.0 + x.norm() * y.norm() * (1.0 + r)));
  HEXAPOD_FUZZ_CHECK(std::abs(twist.tail<3>().norm() - x.tail<3>().norm()) <= 1e-9 * (1.0 + x.norm()));
  HEXAPOD_FUZZ_CHECK(std::abs(wrench.head<3>().norm() - y.head<3>().norm()) <= 1e-9 * (1.0 + y.norm()));
}

// Velocity and force maps: defined statuses, InvalidInput for non-finite input, inverse answers
// that solve the linear system, the duality f.(J x) = (J^T f).x.
template <class Hexapod>
void check_velocity(FuzzInput& in, const Hexapod& hexa, const Pose& T) {
  Vector6d x;
  LegVector b;
  for (int i = 0; i < 6; ++i) x[i] = in.number(-1, 1), b[i] = in.number(-1, 1);
  LegVector rates = LegVector::Constant(7.0), forces = LegVector::Constant(7.0);
  Vector6d twist = Vector6d::Constant(7.0), wrench = Vector6d::Constant(7.0);
  const Status s1 = leg_rates_from_twist(hexa, T, x, rates);
  const Status s2 = twist_from_leg_rates(hexa, T, b, twist);
  const Status s3 = leg_forces_from_wrench(hexa, T, x, forces);
  const Status s4 = wrench_from_leg_forces(hexa, T, b, wrench);
  for (Status s : {s1, s2, s3, s4}) HEXAPOD_FUZZ_CHECK(hexapod::fuzz::is_defined(s));
  if (!x.allFinite()) HEXAPOD_FUZZ_CHECK(s1 == Status::InvalidInput && s3 == Status::InvalidInput);
  if (!b.allFinite()) HEXAPOD_FUZZ_CHECK(s2 == Status::InvalidInput && s4 == Status::InvalidInput);
  Matrix6d J;
  if (hexa.jacobian(T, J) != Status::Ok || !J.allFinite()) return;
  const double jn = J.norm();
  // Away from overflow (a hostile 1e300 entry): the products are finite and the checks meaningful.
  if (!(jn * (1.0 + x.norm() + b.norm()) < 1e150)) return;
  if (s1 == Status::Ok) HEXAPOD_FUZZ_CHECK((rates - J * x).norm() <= 1e-12 * (1.0 + jn * x.norm()));
  if (s4 == Status::Ok) HEXAPOD_FUZZ_CHECK((wrench - J.transpose() * b).norm() <= 1e-12 * (1.0 + jn * b.norm()));
  if (s2 == Status::Ok || s2 == Status::NearSingular) {
    HEXAPOD_FUZZ_CHECK(twist.allFinite());
    HEXAPOD_FUZZ_CHECK((J * twist - b).norm() <= 1e-6 * (b.norm() + jn * twist.norm()) + 1e-300);
  }
  if (s3 == Status::Ok || s3 == Status::NearSingular) {
    HEXAPOD_FUZZ_CHECK(forces.allFinite());
    HEXAPOD_FUZZ_CHECK((J.transpose() * forces - x).norm() <= 1e-6 * (x.norm() + jn * forces.norm()) + 1e-300);
  }
  if (s1 == Status::Ok && s4 == Status::Ok)  // the duality behind J^T: b.(J x) = (J^T b).x
    HEXAPOD_FUZZ_CHECK(std::abs(b.dot(rates) - wrench.dot(x)) <= 1e-9 * (1.0 + jn * x.norm() * b.norm()));
}

template <class Hexapod>
void fuzz_one(FuzzInput& in, const Hexapod& hexa, double scale, const Pose& home) {
  const MoveOptions o = make_move_options(in, scale, home);
  const Pose from = make_pose(in, scale, home);
  const Pose to = in.byte() % 8 == 0 ? from : make_pose(in, scale, home);
  bool valid = options_valid(o) && pose_valid(from) && pose_valid(to);
  const MoveValidation r = validate_move(hexa, from, to, o);
  // A pose beyond 1e12 sizes (e.g. DBL_MAX) may be refused: the move's travel overflows.
  const bool huge = hexapod::fuzz::is_huge(from, scale) || hexapod::fuzz::is_huge(to, scale);
  if (huge && r.status == Status::InvalidInput) valid = false;
  check_move(o, valid, r);
  if (valid) {
    const bool here = feasible_here(constraint_margins(hexa, from, o));
    HEXAPOD_FUZZ_CHECK(zero_move_feasible(hexa, from, o) == here);
    if (r.feasible) HEXAPOD_FUZZ_CHECK(feasible_here(constraint_margins(hexa, to, o)));
    if (!here) HEXAPOD_FUZZ_CHECK(!r.feasible && r.first_violation == 0.0);
  }
  const uint8_t extra = in.byte();
  if (extra & 1) check_axis_limits(hexa, from, o);
  if (extra & 2) check_frames(in, scale, from);
  if (extra & 4) check_velocity(in, hexa, from);
  if (extra & 8) {  // a three-sample trajectory through `to`
    TrajectoryLimits limits;
    limits.move = o;
    limits.max_leg_speed = in.byte() & 1 ? in.log_number(1e-3, 1e3) * scale : limits.max_leg_speed;
    limits.max_leg_acceleration = in.byte() & 1 ? in.log_number(1e-3, 1e3) * scale : limits.max_leg_acceleration;
    const std::vector<Pose> poses{from, to, make_pose(in, scale, home)};
    const std::vector<double> times{0.0, in.number(0.0, 1.0), in.number(0.5, 2.0)};
    try {
      const MoveValidation t = validate_trajectory(hexa, poses, times, limits);
      bool all_valid = options_valid(o) && pose_valid(poses[0]) && pose_valid(poses[1]) && pose_valid(poses[2]);
      bool any_huge = false;
      for (const Pose& T : poses) any_huge |= hexapod::fuzz::is_huge(T, scale);
      if (any_huge && t.status == Status::InvalidInput) all_valid = false;  // travel overflow, as above
      check_move(o, all_valid, t, true);
      if (t.status == Status::Ok && !t.feasible)
        HEXAPOD_FUZZ_CHECK(t.first_violation >= times.front() && t.first_violation <= times.back());
    } catch (const InvalidOptions&) {  // the set-up path: sizes, times, limits
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  hexapod::fuzz::with_fuzzed_hexapod(in, [&](const auto& hexa, double scale) { fuzz_one(in, hexa, scale, hexapod::fuzz::start_pose(hexa)); });
  return 0;
}
