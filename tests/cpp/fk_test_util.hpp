#pragma once

// Shared by the forward-kinematics tests: the semi-regular industrial hexapod, seeded random poses,
// and the sample-count knob.
#include <cmath>
#include <cstdlib>
#include <random>

#include <hexapod/hexapod.hpp>
#include <hexapod/presets.hpp>

namespace fk_test {

inline int samples(int default_count) {
  const char* env = std::getenv("HEXAPOD_TEST_SAMPLES");
  return env ? std::max(1, std::atoi(env)) : default_count;
}

inline double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

using hexapod::industrial_hexapod;
using hexapod::industrial_home;

/// A pose around `centre`: each translation within +-dt, each roll/pitch/yaw within +-da.
inline hexapod::Pose random_pose(std::mt19937_64& rng, const hexapod::Pose& centre, double dt, double da) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  hexapod::Vector6d x = hexapod::xyz_rpy_from_pose(centre);
  for (int k = 0; k < 3; ++k) x[k] += dt * u(rng);
  for (int k = 3; k < 6; ++k) x[k] += da * u(rng);
  return hexapod::pose_from_xyz_rpy(x);
}

}  // namespace fk_test
