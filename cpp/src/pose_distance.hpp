#pragma once
// The one distance between two poses, wherever poses are compared: the tracker's monitor and
// candidates, the merging and the nearby search of all assembly modes. Private header.

#include <cmath>

#include "hexapod/pose.hpp"

namespace hexapod::detail {

/// Norm of a twist e = (dt, dtheta) with the rotation scaled by the characteristic length L:
/// sqrt(|dt|^2 + (L |dtheta|)^2), a rotation counts as the motion of a joint at radius L.
/// Real-time safe: no allocation, no exceptions.
inline double twist_norm(const Vector6d& e, double L) noexcept {
  return std::sqrt(e.head<3>().squaredNorm() + L * L * e.tail<3>().squaredNorm());
}

/// twist_norm(pose_error(a, b), L). Real-time safe: no allocation, no exceptions.
inline double pose_distance(const Pose& a, const Pose& b, double L) noexcept { return twist_norm(pose_error(a, b), L); }

}  // namespace hexapod::detail
