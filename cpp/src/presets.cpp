#include "hexapod/presets.hpp"

#include <cmath>

#include "paired_layout.hpp"

namespace hexapod {

StewartPlatform industrial_hexapod() {
  const double base_deg[kNumLegs] = {-15, 15, 105, 135, 225, 255};
  const double platform_deg[kNumLegs] = {-45, 45, 75, 165, 195, 285};
  StewartGeometry g;
  for (int i = 0; i < kNumLegs; ++i) {
    g.base_anchors.col(i) = detail::on_circle(0.5, base_deg[i] * M_PI / 180.0);
    g.platform_anchors.col(i) = detail::on_circle(0.3, platform_deg[i] * M_PI / 180.0);
  }
  g.min_length = 0.3;
  g.max_length = 0.9;
  return StewartPlatform(g);
}

Pose industrial_home() noexcept {
  Pose home;
  home.translation.z() = 0.5;
  return home;
}

StewartPlatform dietmaier_platform() {
  StewartGeometry g;
  g.base_anchors << 0, 1.107915, 0.549094, 0.735077, 0.514188, 0.590473,  //
      0, 0, 0.756063, -0.223935, -0.526063, 0.094733,                     //
      0, 0, 0, 0.525991, -0.368418, -0.205018;
  g.platform_anchors << 0, 0.542805, 0.956919, 0.665885, 0.478359, -0.137087,  //
      0, 0, -0.528915, -0.353482, 1.158742, -0.235121,                         //
      0, 0, 0, 1.402538, 0.107672, 0.353913;
  g.min_length = 0.0;
  g.max_length = 10.0;
  return StewartPlatform(g);
}

LegVector dietmaier_lengths() noexcept {
  LegVector lengths;
  lengths << 1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071;
  return lengths;
}

}  // namespace hexapod
