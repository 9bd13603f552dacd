#pragma once
// The checks behind check_constraints() of both hexapods and the validation of their geometry
// (private header; defined in constraints.cpp).

#include "hexapod/constraints.hpp"
#include "hexapod/types.hpp"

namespace hexapod::detail {

/// Checks joint cones and collisions of the struts from `lower` (base side) to `upper`
/// (platform side, base frame); `platform_rotation` turns the platform axes into the base frame.
/// Real-time safe: no allocation, no exceptions.
Constraint check_joints_and_collisions(const JointLimits& limits, const Anchors& lower, const Anchors& upper,
                                       const Matrix3d& platform_rotation) noexcept;

/// Smallest distance between segments [p0, p1] and [q0, q1].
double segment_distance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0, const Vector3d& q1) noexcept;

/// Set-up path: validates six anchors of one platform: finite, not all on one line, no point shared
/// by more than two legs. `name` is used in the messages ("base_anchors").
void validate_anchors(const Anchors& anchors, const char* name);

/// Throws InvalidGeometry("length_offsets[i] ...") unless every offset is finite and <= 1e100 in magnitude.
void validate_length_offsets(const LegVector& offsets);

}  // namespace hexapod::detail
