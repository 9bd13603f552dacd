#pragma once
// Fixed-size Eigen aliases used throughout the real-time API. No Dynamic sizes here.

#include <Eigen/Core>

namespace hexapod {

inline constexpr int kNumLegs = 6;

/// Largest magnitude of a geometry coordinate or length the set-up path accepts (InvalidGeometry
/// beyond): squares and products of such numbers cannot overflow, so the real-time path stays finite.
inline constexpr double kMaxCoordinate = 1e100;
/// Smallest spread of a set of anchors (largest distance from their centroid) the set-up path
/// accepts (InvalidGeometry "out of range" below; 0, all anchors in one point, is "coincident").
/// Down to it, the checks are relative to the size and IK/Jacobians use underflow-safe norms.
inline constexpr double kMinGeometrySize = 1e-180;

using Vector3d = Eigen::Vector3d;
using Matrix3d = Eigen::Matrix3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// One value per leg (strut lengths, slider parameters, ...).
using LegVector = Eigen::Matrix<double, kNumLegs, 1>;
/// Six 3-D points, column i belongs to leg i.
using Anchors = Eigen::Matrix<double, 3, kNumLegs>;

}  // namespace hexapod
