#include "hexapod/guideway.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "constraint_checks.hpp"
#include "hexapod/errors.hpp"
#include "paired_layout.hpp"
#include "safe_norm.hpp"
#include "number_text.hpp"

namespace hexapod {

GuidewayHexapod::GuidewayHexapod(const GuidewayGeometry& g) : geometry_(g) {
  detail::validate_anchors(g.platform_anchors, "platform_anchors");
  validate_joint_limits(g.joint_limits);
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.guide_start.col(i).allFinite() || !g.guide_end.col(i).allFinite())
      throw InvalidGeometry("guideway " + std::to_string(i) + " has a non-finite end point");
    if (g.guide_start.col(i).cwiseAbs().maxCoeff() > kMaxCoordinate || g.guide_end.col(i).cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw InvalidGeometry("guideway " + std::to_string(i) + " has an end point beyond the largest accepted coordinate 1e100");
    guide_lengths_[i] = detail::safe_norm(Vector3d(g.guide_end.col(i) - g.guide_start.col(i)));
    if (!std::isfinite(guide_lengths_[i]))
      throw InvalidGeometry("guideway " + std::to_string(i) + " is too long to represent (length overflows)");
    const double scale = std::max(1.0, g.guide_start.col(i).cwiseAbs().maxCoeff());
    if (!(guide_lengths_[i] > 1e-9 * scale))
      throw InvalidGeometry("guideway " + std::to_string(i) + " has zero length (guide_start == guide_end)");
    directions_.col(i) = (g.guide_end.col(i) - g.guide_start.col(i)) / guide_lengths_[i];
  }
  if (!(g.strut_length > 0.0) || !(g.strut_length <= kMaxCoordinate))
    throw InvalidGeometry("strut_length must be finite, > 0 and <= 1e100 (got " + detail::number(g.strut_length) + ")");
  if (!g.tool_offset.allFinite()) throw InvalidGeometry("tool_offset is not finite");
  if (g.tool_offset.cwiseAbs().maxCoeff() > kMaxCoordinate)
    throw InvalidGeometry("tool_offset exceeds the largest accepted coordinate 1e100");
  detail::validate_length_offsets(g.length_offsets);
  if (g.branch != SliderBranch::NearStart && g.branch != SliderBranch::NearEnd)
    throw InvalidGeometry("branch must be NearStart or NearEnd");
  platform_anchors_ = g.platform_anchors.colwise() - g.tool_offset;
  characteristic_length_ = detail::mean_radius(g.platform_anchors);
}

GuidewayHexapod GuidewayHexapod::from_parameters(const GuidewayParameters& p) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InvalidGeometry(std::string(name) + " must be finite and > 0 (got " + detail::number(v) + ")");
  };
  positive(p.strut_length, "strut_length (l)");
  positive(p.outer_radius, "outer_radius (r11)");
  positive(p.inner_radius, "inner_radius (r12)");
  positive(p.platform_radius, "platform_radius (r_b2)");
  if (!(p.rail_distance >= 0.0) || !(0.5 * p.rail_distance < std::min(p.outer_radius, p.inner_radius)))
    throw InvalidGeometry("rail_distance (d) must lie in [0, 2 min(r11, r12)) (got " + detail::number(p.rail_distance) + ")");
  if (!std::isfinite(p.height)) throw InvalidGeometry("height (h) is not finite");
  if (!std::isfinite(p.tool_length)) throw InvalidGeometry("tool_length is not finite");
  detail::check_pair_angle(p.beta, "beta");
  const detail::PairedLayout layout = detail::paired_layout(0.0, p.beta);
  const double half_d = 0.5 * p.rail_distance;
  const double outer_along = std::sqrt(p.outer_radius * p.outer_radius - half_d * half_d);
  const double inner_along = std::sqrt(p.inner_radius * p.inner_radius - half_d * half_d);
  GuidewayGeometry g;
  for (int i = 0; i < kNumLegs; ++i) {
    const double c = layout.pair_centre[i];
    const Vector3d radial(std::cos(c), std::sin(c), 0.0), normal(-std::sin(c), std::cos(c), 0.0);
    const Vector3d offset = layout.pair_side[i] * half_d * normal;
    g.guide_start.col(i) = outer_along * radial + offset;
    g.guide_end.col(i) = inner_along * radial + offset + Vector3d(0.0, 0.0, p.height);
    g.platform_anchors.col(i) = detail::on_circle(p.platform_radius, layout.platform[i]);
  }
  g.strut_length = p.strut_length;
  g.tool_offset = Vector3d(0.0, 0.0, p.tool_length);
  g.joint_limits = detail::uniform_joint_limits(p.joint_half_angle, p.strut_diameter);
  return GuidewayHexapod(g);
}

GuidewayHexapod GuidewayHexapod::paper_type2() { return from_parameters(GuidewayParameters{}); }

GuidewayHexapod GuidewayHexapod::with_length_offsets(const LegVector& offsets) const {
  GuidewayGeometry g = geometry_;
  g.length_offsets = offsets;
  return GuidewayHexapod(g);
}

Anchors GuidewayHexapod::slider_points(const LegVector& s) const noexcept {
  Anchors points;
  for (int i = 0; i < kNumLegs; ++i) {
    const double geometric = s[i] - geometry_.length_offsets[i] / guide_lengths_[i];
    points.col(i) = geometry_.guide_start.col(i) + geometric * (geometry_.guide_end.col(i) - geometry_.guide_start.col(i));
  }
  return points;
}

Status GuidewayHexapod::inverse_kinematics(const Pose& T, LegVector& s) const noexcept {
  if (!T.is_finite()) return Status::InvalidInput;
  const double l2 = geometry_.strut_length * geometry_.strut_length;
  bool reachable = true;
  for (int i = 0; i < kNumLegs; ++i) {
    // |u - g s|^2 = l^2 with u = A_i - B_p,i and g = B_k,i - B_p,i, in the travel x = s |g| along the
    // unit direction d: x^2 - 2 (u.d) x + |u|^2 - l^2 = 0.
    const Vector3d u = T.rotation * platform_anchors_.col(i) + T.translation - geometry_.guide_start.col(i);
    const double b = u.dot(directions_.col(i));
    const double perpendicular2 = (u - b * directions_.col(i)).squaredNorm();  // stable |u|^2 - b^2
    const double disc = l2 - perpendicular2;
    if (disc < 0.0) {
      s[i] = std::numeric_limits<double>::quiet_NaN();
      reachable = false;
      continue;
    }
    const double root = std::sqrt(disc);
    const double travel = geometry_.branch == SliderBranch::NearStart ? b - root : b + root;
    s[i] = (travel + geometry_.length_offsets[i]) / guide_lengths_[i];
    reachable = reachable && s[i] >= 0.0 && s[i] <= 1.0;
  }
  return reachable ? Status::Ok : Status::Unreachable;
}

Status GuidewayHexapod::jacobian(const Pose& T, Matrix6d& J_u_x) const noexcept {
  LegVector s;
  const Status status = inverse_kinematics(T, s);
  if (status == Status::InvalidInput) return status;
  if (!s.allFinite()) return Status::Unreachable;  // a sphere misses its guideway line: no joint position
  const Anchors joints = slider_points(s);
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d rotated = T.rotation * platform_anchors_.col(i);
    const Vector3d w = (rotated + T.translation - joints.col(i)) / geometry_.strut_length;
    // |w| = 1 by construction; far from the guideways the slider root cancels catastrophically
    // (s ~ 1e20 with a strut of length 1): the pose is then out of the double-precision domain.
    if (!(std::abs(w.squaredNorm() - 1.0) < 1e-6)) return Status::InvalidInput;
    const double along = w.dot(directions_.col(i));
    if (std::abs(along) < 1e-9) return Status::SingularJacobian;
    J_u_x.row(i).head<3>() = w.transpose() / along;
    J_u_x.row(i).tail<3>() = rotated.cross(w).transpose() / along;
  }
  if (!J_u_x.allFinite()) return Status::InvalidInput;  // overflow (a non-rigid, huge rotation)
  return Status::Ok;  // sliders off their guideways still have a Jacobian; check_constraints() tells
}

Constraint GuidewayHexapod::check_constraints(const Pose& T) const noexcept {
  LegVector s;
  const Status status = inverse_kinematics(T, s);
  if (status == Status::InvalidInput) return Constraint::InvalidPose;
  if (status == Status::Unreachable) return Constraint::Slider;
  const Anchors upper = (T.rotation * platform_anchors_).colwise() + T.translation;
  return detail::check_joints_and_collisions(geometry_.joint_limits, slider_points(s), upper, T.rotation);
}

StewartPlatform GuidewayHexapod::equivalent_stewart(const LegVector& s) const {
  if (!s.allFinite()) throw InvalidGeometry("slider parameters must be finite");
  StewartGeometry g;
  g.base_anchors = slider_points(s);
  g.platform_anchors = geometry_.platform_anchors;
  g.tool_offset = geometry_.tool_offset;
  g.min_length = geometry_.strut_length * (1.0 - 1e-9);
  g.max_length = geometry_.strut_length * (1.0 + 1e-9);
  g.joint_limits = geometry_.joint_limits;
  return StewartPlatform(g);
}

Pose GuidewayHexapod::home_pose() const {
  Pose home;
  const Anchors mid = 0.5 * (geometry_.guide_start + geometry_.guide_end);
  home.translation.head<2>() = mid.rowwise().mean().head<2>();
  // Scan upwards for the height whose mean slider parameter is closest to 0.5.
  const double top = std::max(geometry_.guide_start.row(2).maxCoeff(), geometry_.guide_end.row(2).maxCoeff());
  double best_z = top + geometry_.strut_length, best_gap = std::numeric_limits<double>::infinity();
  const int steps = 4000;
  for (int k = 0; k <= steps; ++k) {
    home.translation.z() = top - platform_anchors_.row(2).minCoeff() + geometry_.strut_length * k / steps;
    LegVector s;
    if (inverse_kinematics(home, s) != Status::Ok) continue;
    const double gap = std::abs(s.mean() - 0.5);
    if (gap < best_gap) best_gap = gap, best_z = home.translation.z();
  }
  home.translation.z() = best_z;
  return home;
}

}  // namespace hexapod
