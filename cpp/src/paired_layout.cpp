#include "paired_layout.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "hexapod/errors.hpp"
#include "number_text.hpp"
#include "safe_norm.hpp"

namespace hexapod::detail {

PairedLayout paired_layout(double alpha, double beta) noexcept {
  constexpr double third = 2.0 * M_PI / 3.0, sixth = M_PI / 3.0;
  PairedLayout out;
  for (int k = 0; k < 3; ++k) {
    const double centre = k * third;
    out.base[2 * k] = centre - 0.5 * alpha;
    out.base[2 * k + 1] = centre + 0.5 * alpha;
    out.platform[2 * k] = centre - sixth + 0.5 * beta;
    out.platform[2 * k + 1] = centre + sixth - 0.5 * beta;
    out.pair_centre[2 * k] = out.pair_centre[2 * k + 1] = centre;
    out.pair_side[2 * k] = -1.0;
    out.pair_side[2 * k + 1] = 1.0;
  }
  return out;
}

Vector3d on_circle(double radius, double angle) noexcept {
  return Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.0);
}

JointLimits uniform_joint_limits(double half_angle, double strut_diameter) noexcept {
  JointLimits limits;
  limits.base_half_angle = limits.platform_half_angle = half_angle;
  limits.strut_diameter = strut_diameter;
  return limits;
}

void check_pair_angle(double angle, const char* name) {
  if (!(angle >= 0.0) || !(angle < 2.0 * M_PI / 3.0))
    throw InvalidGeometry(std::string(name) + " must lie in [0, 120) degrees (got " + number(angle) + " rad)");
}

double mean_radius(const Anchors& anchors) noexcept {
  const Anchors centred = anchors.colwise() - anchors.rowwise().mean();
  double sum = 0.0;
  for (int i = 0; i < kNumLegs; ++i) sum += safe_norm(centred.col(i));  // tiny geometries: no underflow
  return sum / kNumLegs;
}

}  // namespace hexapod::detail
