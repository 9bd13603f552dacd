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

}  // namespace hexapod
