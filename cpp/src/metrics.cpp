#include "hexapod/metrics.hpp"

#include <cmath>
#include <limits>

#include "singular_values.hpp"

namespace hexapod {

KinematicMetrics kinematic_metrics(const Matrix6d& J, double characteristic_length) noexcept {
  KinematicMetrics m;
  Matrix6d scaled = J;
  scaled.rightCols<3>() /= characteristic_length;
  // A tiny length can overflow finite columns: answer NaN rather than a meaningless "singular".
  if (!J.allFinite() || !(characteristic_length > 0.0) || !std::isfinite(characteristic_length) ||
      !scaled.allFinite()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.singular_values.setConstant(nan);
    m.condition_number = m.sigma_min = m.sigma_max = m.manipulability = nan;
    return m;
  }
  // An SVD (one-sided Jacobi on J itself), not eig(J^T J): squaring would lose half the digits of
  // a small sigma_min.
  m.singular_values = detail::singular_values(scaled);
  m.sigma_max = m.singular_values[0];
  m.sigma_min = m.singular_values[kNumLegs - 1];
  m.manipulability = m.singular_values.prod();
  // Spurious overflow/underflow of the running product (inf * 0 = NaN): sum logarithms instead.
  if (m.sigma_min == 0.0) {
    m.manipulability = 0.0;
  } else if (!(m.manipulability > 1e-290 && m.manipulability < 1e290)) {
    m.manipulability = std::exp(m.singular_values.array().log().sum());
  }
  m.condition_number = m.sigma_min > 0.0 ? m.sigma_max / m.sigma_min : std::numeric_limits<double>::infinity();
  return m;
}

}  // namespace hexapod
