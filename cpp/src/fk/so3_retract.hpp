#pragma once
// The FK's retraction on SO(3) (private header): pose.cpp's retract with so3_exp's coefficients
// a = sin(theta) / theta and b = (1 - cos(theta)) / theta^2 taken from their Taylor series below
// theta = 0.1 rad — no sincos in the Newton steps that finish a solve. One definition for the scalar
// Newton (LengthSO3Problem::plus) and the lane kernels' coefficients (fk/solve_batch.cpp), which
// must agree bit for bit (docs/fk_lanes.md).

#include <cmath>

#include "hexapod/pose.hpp"

namespace hexapod::detail {

/// theta^2 below which so3_exp_coefficients takes the series (theta < 0.1 rad).
inline constexpr double kSo3SeriesLimit = 1e-2;

/// R = I + a [w]x + b [w]x^2 for theta2 = |w|^2. Below kSo3SeriesLimit: the series to theta^8
/// (first omitted terms theta^10 / 11! and theta^10 / 12!: below 3e-18); up to 1e16 as pose.cpp's
/// so3_exp; false beyond (its huge-angle branch, which reduces the angle modulo 2 pi).
inline bool so3_exp_coefficients(double theta2, double& a, double& b) noexcept {
  if (theta2 < kSo3SeriesLimit) {
    a = 1.0 - theta2 / 6.0 * (1.0 - theta2 / 20.0 * (1.0 - theta2 / 42.0 * (1.0 - theta2 / 72.0)));
    b = 0.5 * (1.0 - theta2 / 12.0 * (1.0 - theta2 / 30.0 * (1.0 - theta2 / 56.0 * (1.0 - theta2 / 90.0))));
    return true;
  }
  if (!(theta2 < 1e16)) return false;
  const double theta = std::sqrt(theta2);
  a = std::sin(theta) / theta;
  b = (1.0 - std::cos(theta)) / theta2;
  return true;
}

/// retract(pose, twist) = (t + v, exp([w]x) R), exp as so3_exp evaluates it, I + a K + b (K K).
inline Pose so3_retract(const Pose& pose, const Vector6d& twist) noexcept {
  const Vector3d w = twist.tail<3>();
  double a, b;
  if (!so3_exp_coefficients(w.squaredNorm(), a, b)) return retract(pose, twist);
  Matrix3d k;  // skew(w), as pose.cpp writes it (+0 zeros)
  k << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  const Matrix3d E = Matrix3d::Identity() + a * k + b * (k * k);
  Pose out;
  out.translation = pose.translation + twist.head<3>();
  out.rotation = E * pose.rotation;
  return out;
}

}  // namespace hexapod::detail
