#include "hexapod/stewart.hpp"

#include <cmath>
#include <string>

#include "constraint_checks.hpp"
#include "hexapod/errors.hpp"
#include "paired_layout.hpp"
#include "safe_norm.hpp"
#include "number_text.hpp"

namespace hexapod {


StewartPlatform::StewartPlatform(const StewartGeometry& geometry) : geometry_(geometry) {
  detail::validate_anchors(geometry.base_anchors, "base_anchors");
  detail::validate_anchors(geometry.platform_anchors, "platform_anchors");
  validate_joint_limits(geometry.joint_limits);
  if (!std::isfinite(geometry.min_length) || !std::isfinite(geometry.max_length))
    throw InvalidGeometry("min_length and max_length must be finite (got " + detail::number(geometry.min_length) + ", " +
                          detail::number(geometry.max_length) + ")");
  if (geometry.max_length > kMaxCoordinate)
    throw InvalidGeometry("max_length exceeds the largest accepted length 1e100 (got " + detail::number(geometry.max_length) + ")");
  if (!(geometry.min_length >= 0.0))
    throw InvalidGeometry("min_length must be >= 0 (got " + detail::number(geometry.min_length) + ")");
  if (!(geometry.max_length > geometry.min_length))
    throw InvalidGeometry("max_length must be greater than min_length (got min_length = " +
                          detail::number(geometry.min_length) + ", max_length = " + detail::number(geometry.max_length) + ")");
  if (!geometry.tool_offset.allFinite()) throw InvalidGeometry("tool_offset is not finite");
  detail::validate_length_offsets(geometry.length_offsets);
  if (geometry.tool_offset.cwiseAbs().maxCoeff() > kMaxCoordinate)
    throw InvalidGeometry("tool_offset exceeds the largest accepted coordinate 1e100");
  // Each side gets a tolerance relative to its own size: a 1e6 base with a 1e-3 platform, or a
  // 1e-160 platform, is not "duplicated".
  // Compared in units of each side's size, so that squares cannot underflow (down to kMinGeometrySize).
  const auto relative = [](const Anchors& a) -> Anchors {
    const Anchors offsets = a.colwise() - a.rowwise().mean();
    return offsets / std::max(offsets.cwiseAbs().maxCoeff(), 1e-300);
  };
  const Anchors base = relative(geometry.base_anchors), platform = relative(geometry.platform_anchors);
  for (int i = 0; i < kNumLegs; ++i) {
    for (int j = i + 1; j < kNumLegs; ++j) {
      if ((base.col(i) - base.col(j)).norm() <= 1e-9 && (platform.col(i) - platform.col(j)).norm() <= 1e-9)
        throw InvalidGeometry("legs " + std::to_string(i) + " and " + std::to_string(j) +
                              " join the same two anchors (duplicated leg)");
    }
  }
  platform_anchors_ = geometry.platform_anchors.colwise() - geometry.tool_offset;
  characteristic_length_ = detail::mean_radius(geometry.platform_anchors);
  degenerate_length_ = 1e-9 * std::max(geometry_.base_anchors.cwiseAbs().maxCoeff(), platform_anchors_.cwiseAbs().maxCoeff());
}

StewartPlatform StewartPlatform::from_parameters(const StewartParameters& p) {
  if (!(p.base_radius > 0.0) || !std::isfinite(p.base_radius))
    throw InvalidGeometry("base_radius (r1) must be finite and > 0 (got " + detail::number(p.base_radius) + ")");
  if (!(p.platform_radius > 0.0) || !std::isfinite(p.platform_radius))
    throw InvalidGeometry("platform_radius (r2) must be finite and > 0 (got " + detail::number(p.platform_radius) + ")");
  detail::check_pair_angle(p.alpha, "alpha");
  detail::check_pair_angle(p.beta, "beta");
  if (!std::isfinite(p.tool_length)) throw InvalidGeometry("tool_length is not finite");
  StewartGeometry g;
  const detail::PairedLayout layout = detail::paired_layout(p.alpha, p.beta);
  for (int i = 0; i < kNumLegs; ++i) {
    g.base_anchors.col(i) = detail::on_circle(p.base_radius, layout.base[i]);
    g.platform_anchors.col(i) = detail::on_circle(p.platform_radius, layout.platform[i]);
  }
  g.min_length = p.min_length;
  g.max_length = p.max_length;
  g.tool_offset = Vector3d(0.0, 0.0, p.tool_length);
  g.joint_limits = detail::uniform_joint_limits(p.joint_half_angle, p.strut_diameter);
  return StewartPlatform(g);
}

StewartPlatform StewartPlatform::paper_type1() { return from_parameters(StewartParameters{}); }

StewartPlatform StewartPlatform::with_length_offsets(const LegVector& offsets) const {
  StewartGeometry g = geometry_;
  g.length_offsets = offsets;
  return StewartPlatform(g);
}

Status StewartPlatform::inverse_kinematics(const Pose& T, LegVector& lengths) const noexcept {
  if (!T.is_finite()) return Status::InvalidInput;
  const Anchors struts = (T.rotation * platform_anchors_).colwise() + (T.translation) - geometry_.base_anchors;
  for (int i = 0; i < kNumLegs; ++i) lengths[i] = detail::safe_norm(struts.col(i)) + geometry_.length_offsets[i];
  const bool in_stroke = (lengths.array() >= geometry_.min_length).all() && (lengths.array() <= geometry_.max_length).all();
  return in_stroke ? Status::Ok : Status::Unreachable;
}

Status StewartPlatform::inverse_kinematics(const Pose& T, LegVector& lengths, Anchors& directions) const noexcept {
  const Status status = inverse_kinematics(T, lengths);
  if (status == Status::InvalidInput) return status;
  const Anchors struts = (T.rotation * platform_anchors_).colwise() + (T.translation) - geometry_.base_anchors;
  for (int i = 0; i < kNumLegs; ++i) {
    const double geometric = detail::safe_norm(struts.col(i));
    directions.col(i) = geometric > 0.0 ? Vector3d(struts.col(i) / geometric) : Vector3d::Zero();
  }
  return status;
}

Status StewartPlatform::jacobian(const Pose& T, Matrix6d& J_q_x) const noexcept {
  if (!T.is_finite()) return Status::InvalidInput;
  const Anchors rotated = T.rotation * platform_anchors_;
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d strut = rotated.col(i) + T.translation - geometry_.base_anchors.col(i);
    const double length = detail::safe_norm(strut);
    if (!std::isfinite(length)) return Status::InvalidInput;  // a finite pose too far away to represent
    if (!(length > degenerate_length_)) return Status::SingularJacobian;
    const Vector3d w = strut / length;
    J_q_x.row(i).head<3>() = w.transpose();
    J_q_x.row(i).tail<3>() = rotated.col(i).cross(w).transpose();
  }
  return J_q_x.allFinite() ? Status::Ok : Status::InvalidInput;  // overflow (a non-rigid, huge rotation)
}

Constraint StewartPlatform::check_constraints(const Pose& T) const noexcept {
  // inverse_kinematics() inlined, so that the platform joints are computed once (the working-area
  // evaluation calls this ~10 million times); the same arithmetic, so the same decisions.
  if (!T.is_finite()) return Constraint::InvalidPose;
  const Anchors upper = (T.rotation * platform_anchors_).colwise() + T.translation;
  for (int i = 0; i < kNumLegs; ++i) {
    const double reading =
        detail::safe_norm(Vector3d(upper.col(i) - geometry_.base_anchors.col(i))) + geometry_.length_offsets[i];
    if (!(reading >= geometry_.min_length && reading <= geometry_.max_length)) return Constraint::Stroke;
  }
  return detail::check_joints_and_collisions(geometry_.joint_limits, geometry_.base_anchors, upper, T.rotation);
}

Pose StewartPlatform::home_pose() const {
  // Mid-stroke of the readings: the geometric mean length is that minus the mean sensor offset.
  const double target = 0.5 * (geometry_.min_length + geometry_.max_length) - geometry_.length_offsets.mean();
  Pose home;
  home.translation.head<2>() = geometry_.base_anchors.rowwise().mean().head<2>();
  // Mean length grows monotonically with height above the base for z >= the base's top: bisection.
  auto mean_length = [&](double z) {
    home.translation.z() = z;
    const Anchors struts = platform_anchors_.colwise() + home.translation - geometry_.base_anchors;
    return struts.colwise().norm().mean();
  };
  double lo = geometry_.base_anchors.row(2).maxCoeff() - platform_anchors_.row(2).minCoeff();
  double hi = lo + 2.0 * geometry_.max_length + 1.0;
  if (mean_length(lo) > target) return home;  // already past mid-stroke at the lowest height
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++k) {
    const double mid = 0.5 * (lo + hi);
    (mean_length(mid) < target ? lo : hi) = mid;
  }
  home.translation.z() = 0.5 * (lo + hi);
  return home;
}

}  // namespace hexapod
