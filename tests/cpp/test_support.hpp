#pragma once
// Shared helpers for the C++ tests: seeded random poses and the sample-count knob.

#include <cstdlib>
#include <random>

#include "hexapod/pose.hpp"

namespace hexapod::test {

/// True in sanitizer builds (HEXAPOD_SANITIZED, set by tests/CMakeLists.txt), which run 20-40x
/// slower than the dev build.
#ifdef HEXAPOD_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// Number of random samples: `ci_default`, or HEXAPOD_TEST_SAMPLES when set (for long runs).
inline int sample_count(int ci_default) {
  if (const char* env = std::getenv("HEXAPOD_TEST_SAMPLES")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return ci_default;
}

/// The same with a smaller default in sanitizer builds: the same code paths and assertions on less
/// work (only for the few tests that dominate the sanitizer run's time).
inline int sample_count(int ci_default, int sanitized_default) {
  return sample_count(kSanitized ? sanitized_default : ci_default);
}

/// A pose near `centre`: translation within +-position per axis, rotation vector within +-angle per axis.
inline Pose random_pose_near(std::mt19937_64& rng, const Pose& centre, double position, double angle) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Vector6d twist;
  for (int i = 0; i < 3; ++i) twist[i] = position * unit(rng);
  for (int i = 3; i < 6; ++i) twist[i] = angle * unit(rng);
  return retract(centre, twist);
}

/// A uniformly random rotation (Shoemake's method through a random unit quaternion).
inline Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const Eigen::Vector4d q(normal(rng), normal(rng), normal(rng), normal(rng));
  return rotation_from_quaternion(q);
}

/// Central differences of `f(pose) -> LegVector` along each base-frame twist direction, with one
/// Richardson step (error O(h^4)) so that poses near a singularity are judged fairly.
template <class F>
Matrix6d numeric_jacobian(F f, const Pose& T, double h = 1e-5) {
  auto central = [&](double step) {
    Matrix6d J;
    for (int j = 0; j < 6; ++j) {
      Vector6d dx = Vector6d::Zero();
      dx[j] = step;
      J.col(j) = (f(retract(T, dx)) - f(retract(T, -dx))) / (2.0 * step);
    }
    return J;
  };
  return (4.0 * central(0.5 * h) - central(h)) / 3.0;
}

}  // namespace hexapod::test
