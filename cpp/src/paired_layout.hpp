#pragma once
// Internal helpers for the paper's paired joint layouts.

#include <string>

#include "hexapod/constraints.hpp"
#include "hexapod/types.hpp"

namespace hexapod::detail {

/// Joint angles (radians) of the paired layout of the paper: base pair k centred at 120k deg,
/// platform pair k at 120k + 60 deg; leg 2k: base 120k - a/2 -> platform 120k - 60 + b/2,
/// leg 2k+1: base 120k + a/2 -> platform 120k + 60 - b/2.
struct PairedLayout {
  LegVector base;
  LegVector platform;
  LegVector pair_centre;  ///< centre angle of the base pair each leg belongs to
  LegVector pair_side;    ///< -1 for leg 2k, +1 for leg 2k+1
};
PairedLayout paired_layout(double alpha, double beta) noexcept;

/// The point at `angle` on the horizontal circle of `radius` about the origin.
Vector3d on_circle(double radius, double angle) noexcept;

/// The same cone half-angle for every joint (default axes) and the strut diameter.
JointLimits uniform_joint_limits(double half_angle, double strut_diameter) noexcept;

/// Throws InvalidGeometry unless 0 <= angle < 120 deg.
void check_pair_angle(double angle, const char* name);

/// Mean distance of the anchors from their centroid.
double mean_radius(const Anchors& anchors) noexcept;

}  // namespace hexapod::detail
