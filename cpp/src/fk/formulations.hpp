#pragma once
// The forward-kinematics formulations as square residual systems r(x) = 0 (private header).
//
// Each problem P gives: N (unknowns = residuals), State, residual(x, r), jacobian(x, r, J) with the
// analytic J = dr/dx, plus(x, dx) (how a step is applied), error(r) (largest residual converted to
// length units, for the convergence test), typical_step() (pattern-search step sizes), and the
// conversions to and from Pose. Every method is noexcept and allocation-free.

#include <cmath>

#include "hexapod/fk/model.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::detail {

/// Length residuals on SO(3): x = Pose, step = base-frame twist (v, w) applied by retract().
struct LengthSO3Problem {
  static constexpr int N = 6;
  using Vec = Vector6d;
  using Mat = Matrix6d;
  using State = Pose;

  const FkModel& m;
  const LegVector& q;

  bool residual(const State& x, Vec& r) const noexcept {
    for (int i = 0; i < kNumLegs; ++i)
      r[i] = (x.rotation * m.platform.col(i) + x.translation - m.base.col(i)).norm() - q[i];
    return r.allFinite();
  }
  bool jacobian(const State& x, Vec& r, Mat& J) const noexcept {
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d rotated = x.rotation * m.platform.col(i);
      const Vector3d strut = rotated + x.translation - m.base.col(i);
      const double length = strut.norm();
      r[i] = length - q[i];
      const Vector3d w = strut / length;
      J.row(i).head<3>() = w.transpose();
      J.row(i).tail<3>() = rotated.cross(w).transpose();
    }
    return r.allFinite() && J.allFinite();
  }
  void plus(const State& x, const Vec& dx, State& out) const noexcept { out = retract(x, dx); }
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
