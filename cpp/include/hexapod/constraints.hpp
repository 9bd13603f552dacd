#pragma once
// Mechanical constraints shared by both hexapod types: joint cones and strut collisions.

#include <cmath>

#include "hexapod/types.hpp"

namespace hexapod {

/// Which constraint a pose violates first (None when it is feasible).
enum class Constraint : int {
  None = 0,
  Stroke = 1,         ///< strut length outside [min_length, max_length] (extensible struts)
  Slider = 2,         ///< slider outside its guideway (no root in [0, 1])
  BaseJoint = 3,      ///< strut outside the base joint's cone
  PlatformJoint = 4,  ///< strut outside the platform joint's cone
  Collision = 5,      ///< two struts closer than the strut diameter
  InvalidPose = 6,    ///< NaN/Inf pose
};
const char* to_string(Constraint constraint) noexcept;

/// A joint half-angle of pi (or more) switches the cone check off.
inline constexpr double kNoJointLimit = M_PI;

/// Joint cones and strut thickness. Axes are unit vectors, column i for joint i: base axes in the
/// base frame, platform axes in the platform frame. Defaults: base axes +z, platform axes -z
/// (the platform's underside faces the base), no cone limits, zero diameter (no collision check).
struct JointLimits {
  double base_half_angle = kNoJointLimit;
  double platform_half_angle = kNoJointLimit;
  Anchors base_axes = (Anchors() << Eigen::Matrix<double, 2, kNumLegs>::Zero(),
                       Eigen::Matrix<double, 1, kNumLegs>::Ones()).finished();
  Anchors platform_axes = (Anchors() << Eigen::Matrix<double, 2, kNumLegs>::Zero(),
                           -Eigen::Matrix<double, 1, kNumLegs>::Ones()).finished();
  double strut_diameter = 0.0;
};

/// Set-up path: validates limits (finite, unit axes, non-negative angles and diameter);
/// throws InvalidGeometry naming the field.
void validate_joint_limits(const JointLimits& limits);

}  // namespace hexapod
