#include "hexapod/tracking/presets.hpp"

#include <cmath>

namespace hexapod {

StewartPlatform division_point_hexapod() {
  StewartGeometry g;
  // clang-format off
  g.base_anchors <<     0.0, 4.0, 5.0,  -1.0,  -0.5,  3.5,
                        0.0, 0.0, 2.5,   4.0,  -3.5,  3.0,
                        0.0, 0.0, 0.0,   0.0,   0.0,  0.0;
  g.platform_anchors << 0.0, 1.0, 0.75,  2.25,  2.25,  0.0,
                        0.0, 0.0, 1.125, 0.75, -1.125, -1.5,
                        0.0, 0.0, 0.0,   0.0,   0.0,   0.0;
  // clang-format on
  g.min_length = 4.0;
  g.max_length = 15.0;
  return StewartPlatform(g);
}

StewartPlatform semi_regular_hexapod() {
  const double base_deg[6] = {-15, 15, 105, 135, 225, 255};
  const double platform_deg[6] = {-45, 45, 75, 165, 195, 285};
  StewartGeometry g;
  for (int i = 0; i < kNumLegs; ++i) {
    const double b = base_deg[i] * M_PI / 180.0, p = platform_deg[i] * M_PI / 180.0;
    g.base_anchors.col(i) = Vector3d(0.5 * std::cos(b), 0.5 * std::sin(b), 0.0);
    g.platform_anchors.col(i) = Vector3d(0.3 * std::cos(p), 0.3 * std::sin(p), 0.0);
  }
  g.min_length = 0.3;
  g.max_length = 0.9;
  return StewartPlatform(g);
}

Pose semi_regular_home() {
  Pose home;
  home.translation = Vector3d(0.0, 0.0, 0.5);
  return home;
}

}  // namespace hexapod
