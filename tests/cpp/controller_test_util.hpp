#pragma once
// Random geometries and a brute-force reference for the controller tests (move validation, axis limits).

#include <random>

#include "hexapod/guideway.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/stewart.hpp"
#include "test_support.hpp"

namespace hexapod::test {

/// A random paper-parametrised Stewart platform with joint cones and struts of some thickness,
/// whose stroke is centred on its home pose.
inline StewartPlatform random_stewart(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  StewartParameters p;
  p.base_radius = 30.0 + 50.0 * u(rng);
  p.platform_radius = 15.0 + 25.0 * u(rng);
  p.alpha = 0.5 * u(rng);
  p.beta = 0.5 * u(rng);
  p.min_length = 40.0;
  p.max_length = 90.0;
  const StewartPlatform probe = StewartPlatform::from_parameters(p);
  LegVector q;
  probe.inverse_kinematics(probe.home_pose(), q);
  p.min_length = q.mean() * (0.8 + 0.15 * u(rng));
  p.max_length = q.mean() * (1.05 + 0.2 * u(rng));
  p.joint_half_angle = 0.8 + 0.4 * u(rng);
  p.strut_diameter = 14.0 * u(rng);  // thick enough that struts collide in some moves
  return StewartPlatform::from_parameters(p);
}

inline GuidewayHexapod random_guideway(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GuidewayParameters p;
  p.strut_length = 60.0 + 20.0 * u(rng);
  p.outer_radius = 65.0 + 20.0 * u(rng);
  p.inner_radius = 5.0 + 10.0 * u(rng);
  p.height = 10.0 + 20.0 * u(rng);
  p.platform_radius = 20.0 + 15.0 * u(rng);
  p.joint_half_angle = 1.0 + 0.4 * u(rng);
  p.strut_diameter = 8.0 * u(rng);
  return GuidewayHexapod::from_parameters(p);
}

/// The reference: check_constraints() (the model's own check, independent of the margins of
/// validate_move) on `samples` equally spaced poses, the first violation refined by bisection.
/// Returns NaN when every sample is feasible.
template <class Model>
double sampled_first_violation(const Model& model, const StraightMove& move, int samples) {
  auto bad = [&](double s) { return model.check_constraints(move.at(s)) != Constraint::None; };
  if (bad(0.0)) return 0.0;
  for (int k = 1; k <= samples; ++k) {
    double lo = double(k - 1) / samples, hi = double(k) / samples;
    if (!bad(hi)) continue;
    while (hi - lo > 1e-13) {
      const double mid = 0.5 * (lo + hi);
      (bad(mid) ? hi : lo) = mid;
    }
    return hi;
  }
  return std::nan("");
}

/// The Constraint that check_constraints() reports for a MoveLimit.
inline Constraint constraint_of(MoveLimit limit) {
  switch (limit) {
    case MoveLimit::MinStroke:
    case MoveLimit::MaxStroke: return Constraint::Stroke;
    case MoveLimit::MinSlider:
    case MoveLimit::MaxSlider:
    case MoveLimit::SliderBranch: return Constraint::Slider;
    case MoveLimit::BaseJoint: return Constraint::BaseJoint;
    case MoveLimit::PlatformJoint: return Constraint::PlatformJoint;
    case MoveLimit::Collision: return Constraint::Collision;
    default: return Constraint::InvalidPose;
  }
}

}  // namespace hexapod::test
