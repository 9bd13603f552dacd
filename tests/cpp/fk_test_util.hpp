#pragma once
// Shared by the forward-kinematics tests: the semi-regular industrial hexapod, seeded random poses,
// and the sample-count knob.
#include <cmath>
#include <cstdlib>
#include <random>

#include <hexapod/hexapod.hpp>

namespace fk_test {

inline int samples(int default_count) {
  const char* env = std::getenv("HEXAPOD_TEST_SAMPLES");
  return env ? std::max(1, std::atoi(env)) : default_count;
}

inline double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

/// Base joints at radius 0.5 at -15, 15, 105, 135, 225, 255 deg; platform joints at radius 0.3 at
/// -45, 45, 75, 165, 195, 285 deg; planar; home z = 0.5. Stroke [0.3, 0.9].
inline hexapod::StewartPlatform industrial_hexapod() {
  hexapod::StewartGeometry g;
  const double base[6] = {-15, 15, 105, 135, 225, 255}, plat[6] = {-45, 45, 75, 165, 195, 285};
  for (int i = 0; i < 6; ++i) {
    g.base_anchors.col(i) << 0.5 * std::cos(deg(base[i])), 0.5 * std::sin(deg(base[i])), 0.0;
    g.platform_anchors.col(i) << 0.3 * std::cos(deg(plat[i])), 0.3 * std::sin(deg(plat[i])), 0.0;
  }
  g.min_length = 0.3;
  g.max_length = 0.9;
  return hexapod::StewartPlatform(g);
}

inline hexapod::Pose industrial_home() {
  hexapod::Pose T;
  T.translation.z() = 0.5;
  return T;
}

/// A pose around `centre`: each translation within +-dt, each roll/pitch/yaw within +-da.
inline hexapod::Pose random_pose(std::mt19937_64& rng, const hexapod::Pose& centre, double dt, double da) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  hexapod::Vector6d x = hexapod::xyz_rpy_from_pose(centre);
  for (int k = 0; k < 3; ++k) x[k] += dt * u(rng);
  for (int k = 3; k < 6; ++k) x[k] += da * u(rng);
  return hexapod::pose_from_xyz_rpy(x);
}

}  // namespace fk_test
