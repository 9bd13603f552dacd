#pragma once
// The SO(3) maps of one tracker cycle, whose rotations are small (1e-4 rad per millisecond at the
// bench's speeds): so3_exp by the FK's series of its coefficients below 0.1 rad (fk/so3_retract.hpp)
// and so3_log by its own below 0.01 rad, without sincos and atan2 (private header). The tracker's own arithmetic: the FK keeps pose.cpp's maps, whose operations
// the lane kernels of solve_batch repeat bit for bit (docs/fk_lanes.md). Real-time safe.

#include <cmath>

#include "fk/so3_retract.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::detail {

/// so3_exp(w): R = I + a [w]x + b [w]x^2 with [w]x^2 = w w^T - |w|^2 I, a and b from
/// so3_exp_coefficients' series below |w| = 0.1, else so3_exp.
inline Matrix3d small_so3_exp(const Vector3d& w) noexcept {
  const double theta2 = w.squaredNorm();
  double a, b;
  if (!(theta2 < kSo3SeriesLimit)) return so3_exp(w);
  so3_exp_coefficients(theta2, a, b);
  Matrix3d R;
  for (int i = 0; i < 3; ++i) R(i, i) = 1.0 + b * (w[i] * w[i] - theta2);
  const double bxy = b * w[0] * w[1], bxz = b * w[0] * w[2], byz = b * w[1] * w[2];
  R(0, 1) = bxy - a * w[2];
  R(1, 0) = bxy + a * w[2];
  R(0, 2) = bxz + a * w[1];
  R(2, 0) = bxz - a * w[1];
  R(1, 2) = byz - a * w[0];
  R(2, 1) = byz + a * w[0];
  return R;
}

/// retract(pose, twist) with small_so3_exp.
inline Pose small_retract(const Pose& pose, const Vector6d& twist) noexcept {
  Pose out;
  out.translation = pose.translation + twist.head<3>();
  out.rotation.noalias() = small_so3_exp(twist.tail<3>()) * pose.rotation;
  return out;
}

/// so3_log(R): through the quaternion (w, v) as pose.cpp, the angle factor 2 atan2(|v|, w) / |v| by
/// the series of atan(t) / t, t = |v| / w, below t = 1e-3 (first omitted term t^8 / 9 < 2e-25).
inline Vector3d small_so3_log(const Matrix3d& rotation) noexcept {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vector3d v = q.vec();
  const double s = v.norm(), w = q.w();
  if (!(s < 1e-3 * w)) return so3_log(rotation);
  const double t2 = (s / w) * (s / w);
  return (2.0 / w * (1.0 - t2 / 3.0 * (1.0 - 0.6 * t2 * (1.0 - t2 / 1.4)))) * v;
}

/// pose_error(a, b) with small_so3_log.
inline Vector6d small_pose_error(const Pose& a, const Pose& b) noexcept {
  Vector6d out;
  out << a.translation - b.translation, small_so3_log(a.rotation * b.rotation.transpose());
  return out;
}

}  // namespace hexapod::detail
