#pragma once
// Geometries used by the tracking study and the latency benchmark.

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

/// Set-up path: the semi-regular industrial hexapod of the latency benchmark. Base joints at radius
/// 0.5 at -15, 15, 105, 135, 225, 255 deg; platform joints at radius 0.3 at -45, 45, 75, 165, 195,
/// 285 deg; both planar; leg i joins base joint i to platform joint i; stroke [0.3, 0.9]
/// (as the Python preset "industrial").
StewartPlatform semi_regular_hexapod();
/// Its home pose: identity rotation, z = 0.5.
Pose semi_regular_home();

}  // namespace hexapod
