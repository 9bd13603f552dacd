#pragma once
// The geometry of the tracking study (the latency benchmark uses industrial_hexapod(), presets.hpp).

#include "hexapod/pose.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod {

/// Set-up path: the planar 6-6 on which the paper's movements are run (the paper's own geometry is
/// not given). In the frames of eq. 18: base joint 1 and platform joint 1 at the origins, joint 2
/// on each x axis. Chosen by docs/tracking/find_division_geometry.cpp so that movement A stays away
/// from every singularity while movement B crosses the singular surface twice: two division points
/// where the true FK branch and its mirror merge. Stroke [4, 15] covers both movements.
/// See docs/tracking/README.md for the coordinates and the search.
StewartPlatform division_point_hexapod();

}  // namespace hexapod
