#include "hexapod/constraints.hpp"

#include <algorithm>
#include <sstream>

#include "constraint_checks.hpp"
#include "number_text.hpp"
#include "singular_values.hpp"
#include "hexapod/errors.hpp"

namespace hexapod {

const char* to_string(Constraint constraint) noexcept {
  switch (constraint) {
    case Constraint::None: return "none";
    case Constraint::Stroke: return "stroke";
    case Constraint::Slider: return "slider";
    case Constraint::BaseJoint: return "base_joint";
    case Constraint::PlatformJoint: return "platform_joint";
    case Constraint::Collision: return "collision";
    case Constraint::InvalidPose: return "invalid_pose";
  }
  return "unknown";
}

namespace detail {

double segment_distance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0, const Vector3d& q1) noexcept {
  // Closest points p0 + s d1, q0 + t d2 with s, t clamped to [0, 1].
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-300 && e <= 1e-300) return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).norm();
}

Constraint check_joints_and_collisions(const JointLimits& limits, const Anchors& lower, const Anchors& upper,
                                       const Matrix3d& platform_rotation) noexcept {
  const bool base_cone = limits.base_half_angle < kNoJointLimit;
  const bool platform_cone = limits.platform_half_angle < kNoJointLimit;
  if (base_cone || platform_cone) {
    const double cos_base = std::cos(limits.base_half_angle);
    const double cos_platform = std::cos(limits.platform_half_angle);
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d strut = upper.col(i) - lower.col(i);
      const double length = strut.norm();
      if (base_cone && strut.dot(limits.base_axes.col(i)) < cos_base * length) return Constraint::BaseJoint;
      if (platform_cone && -strut.dot(platform_rotation * limits.platform_axes.col(i)) < cos_platform * length)
        return Constraint::PlatformJoint;
    }
  }
  if (limits.strut_diameter > 0.0) {
    const double shared = 1e-9 * std::max(1.0, upper.cwiseAbs().maxCoeff());
    // Bounding boxes of the struts: two boxes further apart than the diameter (plus a margin far
    // above the rounding of segment_distance, ~1e-15 of the coordinates) hold struts that do not
    // collide, and segment_distance() would say so too; the decision is the same, cheaper.
    const Anchors box_lo = lower.cwiseMin(upper), box_hi = lower.cwiseMax(upper);
    const double clear = limits.strut_diameter + 1e-9 * std::max({1.0, upper.cwiseAbs().maxCoeff(), lower.cwiseAbs().maxCoeff()});
    for (int i = 0; i < kNumLegs; ++i) {
      for (int j = i + 1; j < kNumLegs; ++j) {
        // Struts that meet in a common joint (3-3 layouts) touch there by design.
        if ((lower.col(i) - lower.col(j)).norm() < shared || (upper.col(i) - upper.col(j)).norm() < shared) continue;
        const double gap = (box_lo.col(j) - box_hi.col(i)).cwiseMax(box_lo.col(i) - box_hi.col(j)).maxCoeff();
        if (gap > clear) continue;
        if (segment_distance(lower.col(i), upper.col(i), lower.col(j), upper.col(j)) < limits.strut_diameter)
          return Constraint::Collision;
      }
    }
  }
  return Constraint::None;
}

}  // namespace detail

void validate_joint_limits(const JointLimits& limits) {
  auto fail = [](const std::string& what) { throw InvalidGeometry(what); };
  if (!(limits.base_half_angle > 0.0)) fail("joint_limits.base_half_angle must be > 0 (got " + std::to_string(limits.base_half_angle) + ")");
  if (!(limits.platform_half_angle > 0.0))
    fail("joint_limits.platform_half_angle must be > 0 (got " + std::to_string(limits.platform_half_angle) + ")");
  if (!(limits.strut_diameter >= 0.0) || !std::isfinite(limits.strut_diameter))
    fail("joint_limits.strut_diameter must be finite and >= 0 (got " + std::to_string(limits.strut_diameter) + ")");
  for (int i = 0; i < kNumLegs; ++i) {
    if (!limits.base_axes.col(i).allFinite() || std::abs(limits.base_axes.col(i).norm() - 1.0) > 1e-9)
      fail("joint_limits.base_axes[" + std::to_string(i) + "] must be a finite unit vector");
    if (!limits.platform_axes.col(i).allFinite() || std::abs(limits.platform_axes.col(i).norm() - 1.0) > 1e-9)
      fail("joint_limits.platform_axes[" + std::to_string(i) + "] must be a finite unit vector");
  }
}

namespace detail {

void validate_anchors(const Anchors& anchors, const char* name) {
  for (int i = 0; i < kNumLegs; ++i) {
    if (!anchors.col(i).allFinite()) {
      std::ostringstream msg;
      msg << name << "[" << i << "] is not finite: (" << anchors.col(i).transpose() << ")";
      throw InvalidGeometry(msg.str());
    }
    if (anchors.col(i).cwiseAbs().maxCoeff() > kMaxCoordinate) {
      std::ostringstream msg;
      msg << name << "[" << i << "] exceeds the largest accepted coordinate 1e100: (" << anchors.col(i).transpose() << ")";
      throw InvalidGeometry(msg.str());
    }
  }
  // Relative to the spread: a 1e-170 geometry must not look coincident because squares underflow.
  const Eigen::Matrix<double, 3, kNumLegs> offsets = anchors.colwise() - anchors.rowwise().mean();
  const double scale = offsets.cwiseAbs().maxCoeff();
  if (scale > 0.0 && scale < kMinGeometrySize) {
    std::ostringstream msg;
    msg << name << ": the anchors lie within " << scale << " of their centroid, below the smallest accepted "
        << "geometry size 1e-180 (out of range: products of such numbers underflow); use a smaller length unit";
    throw InvalidGeometry(msg.str());
  }
  const Eigen::Matrix<double, 3, kNumLegs> relative = offsets / std::max(scale, 1e-300);
  for (int i = 0; i < kNumLegs; ++i) {
    int shared = 0;
    for (int j = 0; j < kNumLegs; ++j) shared += (relative.col(i) - relative.col(j)).norm() <= 1e-9;
    if (shared > 2) {
      std::ostringstream msg;
      msg << name << ": " << shared << " legs share the anchor (" << anchors.col(i).transpose()
          << "); at most two legs may meet in one joint (coincident anchors)";
      throw InvalidGeometry(msg.str());
    }
  }
  // The spread's singular values: those of the 6x3 relative^T, padded with zero columns to the 6x6
  // the project's SVD takes (an Eigen JacobiSVD of a fixed 3x6 took g++ minutes to compile).
  Matrix6d padded = Matrix6d::Zero();
  padded.leftCols<3>() = relative.transpose();
  const Vector6d sv = detail::singular_values(padded);
  if (!(sv[1] > 1e-9 * sv[0])) {
    throw InvalidGeometry(std::string(name) + ": the anchors are collinear or coincident (they must span a plane)");
  }
}

void validate_length_offsets(const LegVector& offsets) {
  for (int i = 0; i < kNumLegs; ++i)
    if (!std::isfinite(offsets[i]) || std::abs(offsets[i]) > kMaxCoordinate)
      throw InvalidGeometry("length_offsets[" + std::to_string(i) + "] must be finite and at most 1e100 in magnitude (got " +
                            number(offsets[i]) + ")");
}

}  // namespace detail
}  // namespace hexapod
