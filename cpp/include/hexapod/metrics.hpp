#pragma once
// Kinematic quality measures of a Jacobian (paper eqs. 9-11).

#include "hexapod/types.hpp"

namespace hexapod {

struct KinematicMetrics {
  Vector6d singular_values = Vector6d::Zero();  ///< descending
  double condition_number = 0.0;                ///< sigma_max / sigma_min (infinity when singular)
  double sigma_min = 0.0;
  double sigma_max = 0.0;
  double manipulability = 0.0;                  ///< |det J| = product of the singular values
};

/// Metrics of J = J_q_x (or J_u_x). The rotational columns (3..5) carry length units; they are
/// divided by `characteristic_length` first, so that the measures compare a translation by one unit
/// with a rotation that moves a point at that distance by one unit. 1.0 = the raw Jacobian
/// (angular velocity in rad per time unit). The platforms' characteristic_length() (mean platform
/// joint radius) is the default of the evaluation layer. Non-finite J gives NaN everywhere.
/// Real-time safe: no allocation, no exceptions.
KinematicMetrics kinematic_metrics(const Matrix6d& J, double characteristic_length = 1.0) noexcept;

}  // namespace hexapod
