#include "hexapod/axis_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace hexapod {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Largest d >= 0 such that min_length <= |a + d e| <= max_length holds on [0, d] for every leg
/// (|e| = 1, the pose feasible): the first positive root of the quadratics q_i(d)^2 = l^2.
struct Reach {
  double travel = std::numeric_limits<double>::infinity();
  MoveLimit reason = MoveLimit::None;
  int leg = -1;
};

Reach stroke_reach(const StewartPlatform& model, const Pose& T, const Vector3d& pivot_travel_unit) {
  const Anchors struts = (T.rotation * model.platform_anchors()).colwise() + T.translation - model.base_anchors();
  const double qmin = model.min_length(), qmax = model.max_length();
  Reach reach;
  auto keep = [&](double d, MoveLimit why, int leg) {
    if (d < reach.travel) reach = {d, why, leg};
  };
  for (int i = 0; i < kNumLegs; ++i) {
    const double q = struts.col(i).norm(), b = struts.col(i).dot(pivot_travel_unit);
    // q(d)^2 = d^2 + 2 b d + q^2. Max stroke: d^2 + 2 b d - r = 0, r = qmax^2 - q^2 >= 0.
    const double r = std::max(0.0, (qmax - q) * (qmax + q));
    const double root_max = b > 0.0 ? r / (b + std::sqrt(b * b + r)) : -b + std::sqrt(b * b + r);
    keep(root_max, MoveLimit::MaxStroke, i);
    // Min stroke: d^2 + 2 b d + c = 0, c = q^2 - qmin^2 >= 0; positive roots only when b < 0.
    const double c = std::max(0.0, (q - qmin) * (q + qmin));
    if (b < 0.0 && b * b >= c) keep(c / (-b + std::sqrt(b * b - c)), MoveLimit::MinStroke, i);
  }
  return reach;
}

/// Beyond this travel some strut sphere cannot reach its guideway segment.
double guideway_reach(const GuidewayHexapod& model, const Pose& T) {
  const auto& g = model.geometry();
  const Anchors upper = (T.rotation * model.platform_anchors()).colwise() + T.translation;
  double reach = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLegs; ++i)
    reach = std::min(reach, (upper.col(i) - g.guide_start.col(i)).norm() + g.strut_length + model.guide_lengths()[i]);
  return reach * (1.0 + 1e-9);
}

template <class Model>
AxisLimits limits_of(const Model& model, const Pose& T, const MoveOptions& options) noexcept {
  AxisLimits out;
  out.limits.setConstant(kNaN);
  for (auto& r : out.reason) r = {MoveLimit::None, MoveLimit::None};
  for (auto& l : out.leg) l = {-1, -1};
  for (auto& l : out.other_leg) l = {-1, -1};
  for (auto& e : out.evaluations) e = {0, 0};
  if (!T.is_finite() || rotation_defect(T.rotation) > 1e-6 || !std::isfinite(options.tolerance) || !(options.tolerance > 0.0)) {
    out.reason[0][0] = MoveLimit::InvalidPose;
    return out;
  }
  // The pose itself first (a zero move).
  const MoveValidation here = validate_move(model, T, T, options);
  if (here.status == Status::InvalidInput) return out;
  if (!here.feasible) {
    out.status = Status::Unreachable;
    out.reason[0][0] = here.reason;
    out.leg[0][0] = here.leg;
    return out;
  }
  out.status = Status::Ok;
  const Vector3d pivot_base = T.transform(options.pivot);
  for (int axis = 0; axis < 6; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      const Vector3d e = sign * Vector3d::Unit(axis % 3);
      StraightMove move;
      move.pivot = options.pivot;
      move.pivot_start = pivot_base;
      move.start_rotation = T.rotation;
      double range = M_PI;
      bool exact_stroke = false;
      Reach reach;
      if (axis < 3) {
        if constexpr (std::is_same_v<Model, StewartPlatform>) {
          reach = stroke_reach(model, T, e);
          range = reach.travel;
          exact_stroke = true;
        } else {
          range = guideway_reach(model, T);
        }
        move.pivot_travel = range * e;
      } else {
        // Rotation about the base axis e through the pivot: R(s) = exp(s range e) R0 = R0 exp(s range R0^T e).
        move.rotation_vector = range * (T.rotation.transpose() * e);
      }
      MoveOptions ray = options;
      ray.tolerance = range > 0.0 ? std::max(1e-15, options.tolerance / range) : 1.0;
      const MoveValidation r = validate_move(model, move, ray);
      out.evaluations[axis][side] = r.evaluations;
      double travel = range;
      if (r.status == Status::MaxIterations) {
        out.status = Status::MaxIterations;
        travel = r.clean_until * range;
        out.reason[axis][side] = MoveLimit::Undecided;
      } else if (!r.feasible) {
        const bool stroke = r.reason == MoveLimit::MinStroke || r.reason == MoveLimit::MaxStroke;
        // The closed-form root is the exact end when the stroke is what the search met at the end.
        travel = exact_stroke && stroke && (1.0 - r.clean_until) * range <= 2.0 * options.tolerance ? range
                                                                                                   : r.clean_until * range;
        out.reason[axis][side] = r.reason;
        out.leg[axis][side] = r.leg;
        out.other_leg[axis][side] = r.other_leg;
      }
      if (exact_stroke && travel == range) {
        out.reason[axis][side] = reach.reason;
        out.leg[axis][side] = reach.leg;
      }
      out.limits(axis, side) = sign * travel;
    }
  }
  return out;
}

}  // namespace

AxisLimits axis_limits(const StewartPlatform& model, const Pose& T, const MoveOptions& options) noexcept {
  return limits_of(model, T, options);
}
AxisLimits axis_limits(const GuidewayHexapod& model, const Pose& T, const MoveOptions& options) noexcept {
  return limits_of(model, T, options);
}

}  // namespace hexapod
