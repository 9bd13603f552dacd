#pragma once
// Reference geometries used by the tests, the benchmarks, the examples and the Python presets.
// (The paper's TABLE I presets are StewartPlatform::paper_type1() and GuidewayHexapod::paper_type2();
// the trajectory A/B platform is tracking::division_point_hexapod().)

#include "hexapod/stewart.hpp"

namespace hexapod {

/// Semi-regular planar industrial hexapod: base joints at radius 0.5 at -15, 15, 105, 135, 225, 255 deg,
/// platform joints at radius 0.3 at -45, 45, 75, 165, 195, 285 deg; leg i joins base i to platform i.
/// The stroke [0.3, 0.9] is our choice (the source gives none). Home pose: industrial_home().
StewartPlatform industrial_hexapod();
/// Identity rotation at z = 0.5.
Pose industrial_home() noexcept;

/// Dietmaier (1998): a general (non-planar) 6-6 platform with 40 real assembly modes for
/// dietmaier_lengths(). The stroke [0, 10] limits nothing.
StewartPlatform dietmaier_platform();
LegVector dietmaier_lengths() noexcept;

}  // namespace hexapod
