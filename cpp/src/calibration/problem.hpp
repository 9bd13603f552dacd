#pragma once
// Internal: the calibration least-squares problem (residuals and their analytic Jacobian in scaled
// parameters) for both residual kinds; a header so that the tests can check it against finite
// differences. Set-up path.

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "calibration/parametrisation.hpp"
#include "hexapod/calibration/calibrate.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/fk/guideway_fk.hpp"

namespace hexapod::detail {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <class Model> struct FkOf;
template <> struct FkOf<StewartPlatform> { using Type = ForwardKinematics; };
template <> struct FkOf<GuidewayHexapod> { using Type = GuidewayForwardKinematics; };

/// The inverse left Jacobian of SO(3): d log(exp(dw) X) = J_l^-1(log X) dw.
inline Matrix3d so3_left_jacobian_inverse(const Vector3d& phi) {
  const double theta = phi.norm();
  const Matrix3d K = skew(phi);
  const double c = theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                                : 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Matrix3d::Identity() - 0.5 * K + c * K * K;
}


/// The least-squares problem in scaled coordinates z: parameters = nominal + scale * z on the free ones.
template <class P>
struct Problem {
  using Model = typename P::Model;
  const Model& nominal;
  const std::vector<Pose>& poses;
  const std::vector<LegVector>& readings;
  const CalibrationOptions& options;
  std::vector<int> free;
  VectorXd theta0;
  double scale = 1.0;

  int rows() const { return 6 * static_cast<int>(poses.size()); }
  int cols() const { return static_cast<int>(free.size()); }
  VectorXd full(const VectorXd& z) const {
    VectorXd theta = theta0;
    for (int j = 0; j < cols(); ++j) theta[free[j]] += scale * z[j];
    return theta;
  }

  /// Residuals and (when J) their Jacobian d r / d z; an empty string on success, else why not.
  std::string evaluate(const VectorXd& z, VectorXd& r, MatrixXd* J) const {
    r.resize(rows());
    if (J) J->resize(rows(), cols());
    try {
      const Model model = P::build(nominal, full(z));
      if (options.residual == CalibrationResidual::Lengths) return lengths(model, r, J);
      return pose_residuals(model, r, J);
    } catch (const InvalidGeometry& e) {
      return std::string("the parameters give no valid geometry: ") + e.what();
    }
  }

  std::string lengths(const Model& model, VectorXd& r, MatrixXd* J) const {
    detail::ReadingJacobian Jq;
    LegVector q;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (!P::readings(model, poses[k], q, Jq))
        return "measured_poses[" + std::to_string(k) + "] gives no leg readings on this model";
      r.segment<6>(6 * k) = q - readings[k];
      if (J)
        for (int j = 0; j < cols(); ++j) J->block<6, 1>(6 * k, j) = scale * Jq.col(free[j]);
    }
    return {};
  }

  std::string pose_residuals(const Model& model, VectorXd& r, MatrixXd* J) const {
    FkOptions fk_options;
    fk_options.check_stroke = false;  // a calibration may move readings across the nominal limits
    const typename FkOf<Model>::Type fk(model, fk_options);
    Vector6d weight;
    weight << Vector3d::Constant(1.0 / options.position_noise), Vector3d::Constant(1.0 / options.rotation_noise);
    detail::ReadingJacobian Jq;
    LegVector q;
    Matrix6d J_q_x;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      FkResult fk_result;
      const Status status = fk.solve(readings[k], poses[k], fk_result);
      if (status != Status::Ok && status != Status::NearSingular)
        return "forward kinematics failed at measured_lengths[" + std::to_string(k) + "] (status " +
               to_string(status) + ")";
      const Pose& T = fk_result.T_base_platform;
      const Vector6d e = pose_error(T, poses[k]);
      r.segment<6>(6 * k) = weight.cwiseProduct(e);
      if (!J) continue;
      if (!P::readings(model, T, q, Jq) || !P::pose_jacobian(model, T, J_q_x))
        return "measured_lengths[" + std::to_string(k) + "]: singular pose";
      // Readings fixed: J_q_x dx + dq/dtheta dtheta = 0, and e moves with dx (J_l^-1 on the rotation).
      const Eigen::PartialPivLU<Matrix6d> lu(J_q_x);
      Matrix6d to_error = Matrix6d::Identity();
      to_error.bottomRightCorner<3, 3>() = so3_left_jacobian_inverse(e.tail<3>());
      const Matrix6d map = weight.asDiagonal() * to_error * lu.inverse();
      for (int j = 0; j < cols(); ++j) J->block<6, 1>(6 * k, j) = -scale * map * Jq.col(free[j]);
    }
    return {};
  }
};

}  // namespace hexapod::detail
