#pragma once
// The forward-kinematics formulations as square residual systems r(x) = 0 (private header).
//
// Each problem P gives: N (unknowns = residuals), State, residual(x, r), jacobian(x, r, J) with the
// analytic J = dr/dx, plus(x, dx) (how a step is applied), error(r) (largest residual converted to
// length units, for the convergence test), typical_step() (pattern-search step sizes), and the
// conversions to and from Pose. Every method is noexcept and allocation-free.

#include <cmath>

#include "hexapod/fk/model.hpp"
#include "fk/so3_retract.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::detail {

/// A strut shorter than this at an iterate counts as non-finite: with every length above it (and the
/// residuals finite), the unit vectors s_i / |s_i| and so the whole Jacobian are finite, which spares
/// testing J's 36 entries. (|s_i|^2 > 1e-300 cannot have underflowed.) The lane kernels test the same.
inline constexpr double kShortestStrut = 1e-150;

/// Length residuals on SO(3): x = Pose, step = base-frame twist (v, w) applied by so3_retract()
/// (fk/so3_retract.hpp: retract() with so3_exp's coefficients by their series below 0.1 rad).
/// The six legs are computed at once, coordinate by coordinate (columns of 6-vectors, SIMD-friendly),
/// with each leg's operations in the order of the per-leg Eigen expressions
///   rotated = R p_i, strut = (rotated + t) - b_i, |strut|, w = strut / |strut|, rotated x w
/// (R p: rows 0 and 1 as (t0 + t1) + t2, row 2 as t0 + (t1 + t2), as Eigen's Matrix3d * Vector3d sums
/// them; |s|^2 as (s0^2 + s1^2) + s2^2), so that fk/newton_lane_kernels.inc reproduces it bit for bit.
struct LengthSO3Problem {
  static constexpr int N = 6;
  using Vec = Vector6d;
  using Mat = Matrix6d;
  using State = Pose;
  using Columns = Eigen::Array<double, kNumLegs, 3>;

  const FkModel& m;
  const LegVector& q;

  /// R p_i (rotated) and the struts (R p_i + t - b_i) of the six legs; returns their lengths.
  Eigen::Array<double, kNumLegs, 1> struts(const State& x, Columns& rotated, Columns& strut) const noexcept {
    const auto p = m.platform_rows.array();
    const Matrix3d& R = x.rotation;
    for (int k = 0; k < 2; ++k) rotated.col(k) = (R(k, 0) * p.col(0) + R(k, 1) * p.col(1)) + R(k, 2) * p.col(2);
    rotated.col(2) = R(2, 0) * p.col(0) + (R(2, 1) * p.col(1) + R(2, 2) * p.col(2));
    for (int k = 0; k < 3; ++k) strut.col(k) = (rotated.col(k) + x.translation[k]) - m.base_rows.array().col(k);
    return ((strut.col(0).square() + strut.col(1).square()) + strut.col(2).square()).sqrt();
  }
  bool residual(const State& x, Vec& r) const noexcept {
    Columns rotated, strut;
    r = struts(x, rotated, strut).matrix() - q;
    return r.allFinite();
  }
  bool jacobian(const State& x, Vec& r, Mat& J) const noexcept {
    Columns rotated, strut;
    const Eigen::Array<double, kNumLegs, 1> length = struts(x, rotated, strut);
    r = length.matrix() - q;
    auto w = J.leftCols<3>().array();
    for (int k = 0; k < 3; ++k) w.col(k) = strut.col(k) / length;
    J.col(3).array() = rotated.col(1) * w.col(2) - rotated.col(2) * w.col(1);
    J.col(4).array() = rotated.col(2) * w.col(0) - rotated.col(0) * w.col(2);
    J.col(5).array() = rotated.col(0) * w.col(1) - rotated.col(1) * w.col(0);
    // (A NaN length, which minCoeff may skip, makes r NaN: the result is that of (length > ...).all().)
    return length.minCoeff() > kShortestStrut && r.allFinite();
  }
  void plus(const State& x, const Vec& dx, State& out) const noexcept { out = so3_retract(x, dx); }
  double error(const Vec& r) const noexcept { return r.cwiseAbs().maxCoeff(); }
  Vec typical_step() const noexcept {
    Vec h;
    h << Vector3d::Constant(0.02 * m.characteristic_length), Vector3d::Constant(0.02);
    return h;
  }
  static Pose pose(const State& x) noexcept { return x; }
  static State state(const Pose& pose) noexcept { return pose; }
};

/// Shared by the two squared-length formulations: converts r_i = |s_i|^2 - q_i^2 to length units.
inline double squared_error(const LegVector& q, const double* r) noexcept {
  double e = 0.0;
  for (int i = 0; i < kNumLegs; ++i) e = std::max(e, std::abs(r[i]) / (2.0 * q[i]));
  return e;
}

/// The paper's F1: x = (t, roll, pitch, yaw), r_i = |t + R p_i - b_i|^2 - q_i^2.
struct SquaredRpyProblem {
  static constexpr int N = 6;
  using Vec = Vector6d;
  using Mat = Matrix6d;
  using State = Vector6d;

  const FkModel& m;
  const LegVector& q;

  bool residual(const State& x, Vec& r) const noexcept {
    const Matrix3d R = rotation_from_rpy(x.tail<3>());
    for (int i = 0; i < kNumLegs; ++i)
      r[i] = (R * m.platform.col(i) + x.head<3>() - m.base.col(i)).squaredNorm() - q[i] * q[i];
    return r.allFinite();
  }
  bool jacobian(const State& x, Vec& r, Mat& J) const noexcept {
    const double ca = std::cos(x[3]), sa = std::sin(x[3]), cb = std::cos(x[4]), sb = std::sin(x[4]);
    const double cg = std::cos(x[5]), sg = std::sin(x[5]);
    Matrix3d Rx, Ry, Rz, dRx, dRy, dRz;
    Rx << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
    Ry << cb, 0, sb, 0, 1, 0, -sb, 0, cb;
    Rz << cg, -sg, 0, sg, cg, 0, 0, 0, 1;
    dRx << 0, 0, 0, 0, -sa, -ca, 0, ca, -sa;
    dRy << -sb, 0, cb, 0, 0, 0, -cb, 0, -sb;
    dRz << -sg, -cg, 0, cg, -sg, 0, 0, 0, 0;
    const Matrix3d RzRy = Rz * Ry;
    const Matrix3d R = RzRy * Rx, R_roll = RzRy * dRx, R_pitch = Rz * dRy * Rx, R_yaw = dRz * Ry * Rx;
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d& p = m.platform.col(i);
      const Vector3d s = R * p + x.head<3>() - m.base.col(i);
      r[i] = s.squaredNorm() - q[i] * q[i];
      J.row(i).head<3>() = 2.0 * s.transpose();
      J(i, 3) = 2.0 * s.dot(R_roll * p);
      J(i, 4) = 2.0 * s.dot(R_pitch * p);
      J(i, 5) = 2.0 * s.dot(R_yaw * p);
    }
    return r.allFinite() && J.allFinite();
  }
  void plus(const State& x, const Vec& dx, State& out) const noexcept { out = x + dx; }
  double error(const Vec& r) const noexcept { return squared_error(q, r.data()); }
  Vec typical_step() const noexcept {
    Vec h;
    h << Vector3d::Constant(0.02 * m.characteristic_length), Vector3d::Constant(0.02);
    return h;
  }
  static Pose pose(const State& x) noexcept { return pose_from_xyz_rpy(x); }
  static State state(const Pose& pose) noexcept { return xyz_rpy_from_pose(pose); }
};

/// Unit quaternion + translation: x = (t, w, vx, vy, vz); r_i = |s_i|^2 - q_i^2, r_7 = |quat|^2 - 1.
/// R(quat) p = p + 2 w (v x p) + 2 v x (v x p), the unit-quaternion rotation.
struct SquaredQuaternionProblem {
  static constexpr int N = 7;
  using Vec = Eigen::Matrix<double, 7, 1>;
  using Mat = Eigen::Matrix<double, 7, 7>;
  using State = Vec;

  const FkModel& m;
  const LegVector& q;

  static Vector3d rotate(const State& x, const Vector3d& p) noexcept {
    const Vector3d v = x.segment<3>(4);
    const Vector3d vp = v.cross(p);
    return p + 2.0 * x[3] * vp + 2.0 * v.cross(vp);
  }
  bool residual(const State& x, Vec& r) const noexcept {
    for (int i = 0; i < kNumLegs; ++i)
      r[i] = (rotate(x, m.platform.col(i)) + x.head<3>() - m.base.col(i)).squaredNorm() - q[i] * q[i];
    r[6] = x.tail<4>().squaredNorm() - 1.0;
    return r.allFinite();
  }
  bool jacobian(const State& x, Vec& r, Mat& J) const noexcept {
    const double w = x[3];
    const Vector3d v = x.segment<3>(4);
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d& p = m.platform.col(i);
      const Vector3d s = rotate(x, p) + x.head<3>() - m.base.col(i);
      r[i] = s.squaredNorm() - q[i] * q[i];
      J.row(i).head<3>() = 2.0 * s.transpose();
      J(i, 3) = 2.0 * s.dot(2.0 * v.cross(p));
      // d(R p)/dv = -2 w [p]x + 2 ((v.p) I + v p^T - 2 p v^T)
      const Matrix3d d_v = -2.0 * w * skew(p) + 2.0 * (v.dot(p) * Matrix3d::Identity() + v * p.transpose() -
                                                       2.0 * p * v.transpose());
      J.row(i).tail<3>() = 2.0 * s.transpose() * d_v;
    }
    r[6] = x.tail<4>().squaredNorm() - 1.0;
    J.row(6).head<3>().setZero();
    J.row(6).tail<4>() = 2.0 * x.tail<4>().transpose();
    return r.allFinite() && J.allFinite();
  }
  void plus(const State& x, const Vec& dx, State& out) const noexcept { out = x + dx; }
  double error(const Vec& r) const noexcept {
    return std::max(squared_error(q, r.data()), std::abs(r[6]) * 0.5 * m.characteristic_length);
  }
  Vec typical_step() const noexcept {
    Vec h;
    h << Vector3d::Constant(0.02 * m.characteristic_length), Eigen::Vector4d::Constant(0.01);
    return h;
  }
  static Pose pose(const State& x) noexcept {
    Pose T;
    T.translation = x.head<3>();
    T.rotation = rotation_from_quaternion(x.tail<4>());
    return T;
  }
  static State state(const Pose& pose) noexcept {
    State x;
    x << pose.translation, quaternion_from_rotation(pose.rotation);
    return x;
  }
};

}  // namespace hexapod::detail
