#include "hexapod/move_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "hexapod/metrics.hpp"
#include "move_margins.hpp"

namespace hexapod {

const char* to_string(MoveLimit limit) noexcept {
  switch (limit) {
    case MoveLimit::None: return "none";
    case MoveLimit::MinStroke: return "min_stroke";
    case MoveLimit::MaxStroke: return "max_stroke";
    case MoveLimit::MinSlider: return "min_slider";
    case MoveLimit::MaxSlider: return "max_slider";
    case MoveLimit::SliderBranch: return "slider_branch";
    case MoveLimit::BaseJoint: return "base_joint";
    case MoveLimit::PlatformJoint: return "platform_joint";
    case MoveLimit::Collision: return "collision";
    case MoveLimit::Workspace: return "workspace";
    case MoveLimit::SigmaMin: return "sigma_min";
    case MoveLimit::LegSpeed: return "leg_speed";
    case MoveLimit::LegAcceleration: return "leg_acceleration";
    case MoveLimit::InvalidPose: return "invalid_pose";
    case MoveLimit::Undecided: return "undecided";
  }
  return "unknown";
}

StraightMove StraightMove::between(const Pose& T_from, const Pose& T_to, const Vector3d& pivot) noexcept {
  StraightMove move;
  move.pivot = pivot;
  move.pivot_start = T_from.transform(pivot);
  move.pivot_travel = T_to.transform(pivot) - move.pivot_start;
  move.start_rotation = T_from.rotation;
  move.rotation_vector = so3_log(T_from.rotation.transpose() * T_to.rotation);
  return move;
}

Pose StraightMove::at(double s) const noexcept {
  Pose T;
  T.rotation = start_rotation * so3_exp(s * rotation_vector);
  T.translation = pivot_start + s * pivot_travel - T.rotation * pivot;
  return T;
}

double StraightMove::point_speed_bound(const Vector3d& p) const noexcept {
  // dx/ds = (c1 - c0) + R(s) (w x (p - c)) with w x (p - c) constant in the platform frame: its norm
  // is at most |c1 - c0| + |w x (p - c)| for every s.
  return pivot_travel.norm() + rotation_vector.cross(p - pivot).norm();
}

namespace {

constexpr int kMaxDepth = 64;  // halving depth: widths down to 2^-63 (below the 1e-15 floor)

using detail::Engine;
using detail::Sample;
using detail::Slot;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool options_valid(const MoveOptions& o) noexcept {
  // The pivot within the accepted coordinate range (1e100): beyond it, the pivot's path overflows.
  return o.pivot.allFinite() && o.pivot.cwiseAbs().maxCoeff() <= kMaxCoordinate && std::isfinite(o.min_sigma) && o.min_sigma >= 0.0 && std::isfinite(o.tolerance) &&
         o.tolerance > 0.0 && o.max_evaluations >= 2 && !std::isnan(o.characteristic_length) &&
         !(o.workspace_min.array().isNaN().any()) && !(o.workspace_max.array().isNaN().any()) &&
         (o.workspace_min.array() <= o.workspace_max.array()).all();
}

bool move_valid(const StraightMove& m) noexcept {
  return m.pivot_start.allFinite() && m.pivot_travel.allFinite() && m.start_rotation.allFinite() &&
         m.rotation_vector.allFinite() && m.pivot.allFinite() && rotation_defect(m.start_rotation) < 1e-6;
}

template <class Model>
void report(const Engine<Model>& engine, const Sample& at, int j, MoveValidation& out) noexcept {
  const Slot& slot = engine.slot(j);
  out.feasible = false;
  out.first_violation = at.s;
  out.reason = slot.reason;
  out.leg = slot.leg;
  out.other_leg = slot.other;
  out.margin = at.m[j];
}

template <class Model>
MoveValidation search(const Model& model, const StraightMove& move, const MoveOptions& options) noexcept {
  MoveValidation out;
  if (!options_valid(options) || !move_valid(move)) {
    out.status = Status::InvalidInput;
    out.reason = MoveLimit::InvalidPose;
    return out;
  }
  const Engine<Model> engine(model, move, options);
  out.status = Status::Ok;
  Sample left;
  std::array<Sample, kMaxDepth> stack;  // pending right ends, nearest on top
  engine.evaluate(0.0, left);
  engine.evaluate(1.0, stack[0]);
  out.evaluations = 2;
  int depth = 1;
  if (const int j = engine.violated(left); j >= 0) {
    report(engine, left, j, out);
    return out;
  }
  const double min_width = std::min(1e-15, 0.25 * options.tolerance);
  while (depth > 0) {
    const Sample& right = stack[depth - 1];
    const int j = engine.violated(right);
    const double h = right.s - left.s;
    // Below the tolerance, margins within their rounding floor count as met (a touch).
    if (j < 0 && engine.clean(left, right, h <= options.tolerance)) {
      left = right;
      --depth;
      continue;
    }
    if (j >= 0 && h <= options.tolerance) {
      out.clean_until = left.s;
      report(engine, right, j, out);
      return out;
    }
    if (depth == kMaxDepth || h <= min_width) {
      // Not provable at the resolution of doubles: both ends are feasible and the margin is within
      // L * 1e-15 of zero in between (a touch). Accepted; docs/controller.md says so.
      if (j < 0) {
        left = right;
        --depth;
        continue;
      }
      out.clean_until = left.s;
      report(engine, right, j, out);
      return out;
    }
    if (out.evaluations >= options.max_evaluations) {
      out.status = Status::MaxIterations;
      out.reason = MoveLimit::Undecided;
      out.clean_until = left.s;
      return out;
    }
    engine.evaluate(0.5 * (left.s + right.s), stack[depth]);
    ++depth;
    ++out.evaluations;
  }
  out.feasible = true;
  out.clean_until = 1.0;
  return out;
}

template <class Model>
MoveValidation validate_poses(const Model& model, const Pose& T_from, const Pose& T_to, const MoveOptions& options) noexcept {
  if (!T_from.is_finite() || !T_to.is_finite() || rotation_defect(T_from.rotation) > 1e-6 ||
      rotation_defect(T_to.rotation) > 1e-6) {
    MoveValidation out;
    out.reason = MoveLimit::InvalidPose;
    return out;
  }
  return search(model, StraightMove::between(T_from, T_to, options.pivot), options);
}

template <class Model>
ConstraintMargins margins_at(const Model& model, const Pose& T, const MoveOptions& options) noexcept {
  ConstraintMargins out;
  const StraightMove move = StraightMove::between(T, T, options.pivot);
  const Engine<Model> engine(model, move, options);
  Sample x;
  engine.evaluate(0.0, x);
  out.stroke = out.joint = out.collision = out.sigma = out.workspace = kInf;
  for (int j = 0; j < Engine<Model>::kCount; ++j) {
    const Slot& slot = engine.slot(j);
    if (!slot.active) continue;
    double* target = &out.stroke;
    switch (slot.reason) {
      case MoveLimit::BaseJoint:
      case MoveLimit::PlatformJoint: target = &out.joint; break;
      case MoveLimit::Collision: target = &out.collision; break;
      case MoveLimit::SigmaMin: target = &out.sigma; break;
      case MoveLimit::Workspace: target = &out.workspace; break;
      default: break;
    }
    double value = std::isnan(x.m[j]) ? -kInf : x.m[j];
    if constexpr (Engine<Model>::kGuideway) {
      if (slot.reason == MoveLimit::SliderBranch) value /= model.geometry().strut_length + x.aux[slot.leg];  // l - perp
    }
    *target = std::min(*target, value);
  }
  return out;
}

}  // namespace

MoveValidation validate_move(const StewartPlatform& model, const Pose& T_from, const Pose& T_to, const MoveOptions& options) noexcept {
  return validate_poses(model, T_from, T_to, options);
}
MoveValidation validate_move(const GuidewayHexapod& model, const Pose& T_from, const Pose& T_to, const MoveOptions& options) noexcept {
  return validate_poses(model, T_from, T_to, options);
}
MoveValidation validate_move(const StewartPlatform& model, const StraightMove& move, const MoveOptions& options) noexcept {
  return search(model, move, options);
}
MoveValidation validate_move(const GuidewayHexapod& model, const StraightMove& move, const MoveOptions& options) noexcept {
  return search(model, move, options);
}
ConstraintMargins constraint_margins(const StewartPlatform& model, const Pose& T, const MoveOptions& options) noexcept {
  return margins_at(model, T, options);
}
ConstraintMargins constraint_margins(const GuidewayHexapod& model, const Pose& T, const MoveOptions& options) noexcept {
  return margins_at(model, T, options);
}

}  // namespace hexapod
