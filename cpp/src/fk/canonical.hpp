#pragma once
// Formulation F2, the canonical formulation (PAPER.md 3.2, eqs. 17-19). Private header.
//
// In the canonical frames of eq. 18 (origins at joint 1, x axes towards joint 2, both platforms in
// z = 0) the unknowns are t, n, o with R = [n o n x o]. Legs 4-6 are linear in (t_x, t_y, n_x, n_y,
// o_x, o_y) and give (t_x, t_y, n_y) = lin0 + G (n_x, o_x, o_y); the solver sees the six unknowns
// X3 = (n_x, n_z, o_x, o_y, o_z, t_z) and the six quadratic residuals
//   n.n - 1, o.o - 1, n.o, t.t - q1^2, t.n - (A1 t_x + A2 n_x + A),
//   t.o - (B1 t_x + B2 n_x + B3 o_x + B4 t_y + B5 n_y + B6 o_y + B).
// Every solution has a mirror image (z components negated); pose() returns the one with t_z >= 0.

#include <cmath>

#include "hexapod/fk/model.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::detail {

class CanonicalProblem {
 public:
  static constexpr int N = 6;
  using Vec = Vector6d;
  using Mat = Matrix6d;
  using State = Vector6d;

  CanonicalProblem(const FkModel& m, const LegVector& q) noexcept : m_(m), c_(m.canonical) {
    double K[kNumLegs];
    for (int k = 0; k < kNumLegs; ++k) qc_[k] = q[c_.order[k]];
    for (int k = 0; k < kNumLegs; ++k)
      K[k] = 0.5 * (qc_[k] * qc_[k] - qc_[0] * qc_[0] - c_.p.col(k).squaredNorm() - c_.b.col(k).squaredNorm());
    A_ = K[1] / c_.p(0, 1);
    B_ = (K[2] - c_.p(0, 2) * A_) / c_.p(1, 2);
    Vector3d rhs;
    for (int k = 3; k < kNumLegs; ++k) rhs[k - 3] = K[k] - c_.p(0, k) * A_ - c_.p(1, k) * B_;
    lin0_ = c_.M_inverse * rhs;
    G_ = -c_.M_inverse * c_.N;
    D_.setZero();  // d(t, n, o)/dX3
    for (int row : {0, 1, 4}) {
      const int g = row == 0 ? 0 : row == 1 ? 1 : 2;
      D_(row, 0) = G_(g, 0);
      D_(row, 2) = G_(g, 1);
      D_(row, 3) = G_(g, 2);
    }
    D_(2, 5) = 1.0;
    D_(3, 0) = 1.0;
    D_(5, 1) = 1.0;
    D_(6, 2) = 1.0;
    D_(7, 3) = 1.0;
    D_(8, 4) = 1.0;
  }

  bool residual(const State& x, Vec& r) const noexcept {
    Vector3d t, n, o;
    unpack(x, t, n, o);
    r << n.squaredNorm() - 1.0, o.squaredNorm() - 1.0, n.dot(o), t.squaredNorm() - qc_[0] * qc_[0],
        t.dot(n) - (c_.A1 * t.x() + c_.A2 * n.x() + A_),
        t.dot(o) - (c_.B1 * t.x() + c_.B2 * n.x() + c_.B3 * o.x() + c_.B4 * t.y() + c_.B5 * n.y() + c_.B6 * o.y() + B_);
    return r.allFinite();
  }
  bool jacobian(const State& x, Vec& r, Mat& J) const noexcept {
    if (!residual(x, r)) return false;
    Vector3d t, n, o;
    unpack(x, t, n, o);
    Eigen::Matrix<double, 6, 9> E = Eigen::Matrix<double, 6, 9>::Zero();  // dr/d(t, n, o)
    E.block<1, 3>(0, 3) = 2.0 * n.transpose();
    E.block<1, 3>(1, 6) = 2.0 * o.transpose();
    E.block<1, 3>(2, 3) = o.transpose();
    E.block<1, 3>(2, 6) = n.transpose();
    E.block<1, 3>(3, 0) = 2.0 * t.transpose();
    E.block<1, 3>(4, 0) = n.transpose();
    E.block<1, 3>(4, 3) = t.transpose();
    E(4, 0) -= c_.A1;
    E(4, 3) -= c_.A2;
    E.block<1, 3>(5, 0) = o.transpose();
    E.block<1, 3>(5, 6) = t.transpose();
    E(5, 0) -= c_.B1;
    E(5, 1) -= c_.B4;
    E(5, 3) -= c_.B2;
    E(5, 4) -= c_.B5;
    E(5, 6) -= c_.B3;
    E(5, 7) -= c_.B6;
    J.noalias() = E * D_;
    return J.allFinite();
  }
  void plus(const State& x, const Vec& dx, State& out) const noexcept { out = x + dx; }
  double error(const Vec& r) const noexcept {
    const double L = m_.characteristic_length;
    return std::max({0.5 * L * std::abs(r[0]), 0.5 * L * std::abs(r[1]), L * std::abs(r[2]),
                     std::abs(r[3]) / (2.0 * qc_[0]), std::abs(r[4]), std::abs(r[5])});
  }
  Vec typical_step() const noexcept {
    Vec h = Vec::Constant(0.02);
    h[5] = 0.02 * m_.characteristic_length;
    return h;
  }
  State state(const Pose& T_base_tool) const noexcept {
    const Pose T = c_.T_base_canonical.inverse() * T_base_tool * c_.T_tool_canonical;
    State x;
    x << T.rotation(0, 0), T.rotation(2, 0), T.rotation(0, 1), T.rotation(1, 1), T.rotation(2, 1), T.translation.z();
    return x;
  }
  /// The pose of X3, mirrored to t_z >= 0 and with R re-orthonormalised (Gram-Schmidt).
  Pose pose(const State& x) const noexcept {
    Vector3d t, n, o;
    unpack(x, t, n, o);
    if (t.z() < 0.0) {
      t.z() = -t.z();
      n.z() = -n.z();
      o.z() = -o.z();
    }
    Pose T;
    T.translation = t;
    const Vector3d n_unit = n.normalized();
    const Vector3d o_unit = (o - o.dot(n_unit) * n_unit).normalized();
    T.rotation << n_unit, o_unit, n_unit.cross(o_unit);
    return c_.T_base_canonical * T * c_.T_tool_canonical.inverse();
  }

 private:
  void unpack(const State& x, Vector3d& t, Vector3d& n, Vector3d& o) const noexcept {
    const Vector3d lin = lin0_ + G_ * Vector3d(x[0], x[2], x[3]);  // (t_x, t_y, n_y)
    t << lin[0], lin[1], x[5];
    n << x[0], lin[2], x[1];
    o << x[2], x[3], x[4];
  }

  const FkModel& m_;
  const CanonicalModel& c_;
  double qc_[kNumLegs];
  double A_ = 0.0, B_ = 0.0;
  Vector3d lin0_;
  Matrix3d G_;
  Eigen::Matrix<double, 9, 6> D_;
};

}  // namespace hexapod::detail
