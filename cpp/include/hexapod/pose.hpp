#pragma once
// Rigid poses and rotation conventions.
//
// A Pose is T_base_platform: the platform (tool) frame expressed in the base frame,
// x_base = rotation * x_platform + translation. Angles are radians everywhere.
// Roll-pitch-yaw follows the paper: consecutive rotations about the fixed x, y, z axes,
// R = Rz(yaw) * Ry(pitch) * Rx(roll). Quaternions are (w, x, y, z), scalar first.
// Small motions are twists (v, w): translation velocity of the frame origin and angular
// velocity, both in the base frame; retract() applies one as t + v, exp([w]x) * R.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hexapod/types.hpp"

namespace hexapod {

struct Pose {
  Vector3d translation = Vector3d::Zero();
  Matrix3d rotation = Matrix3d::Identity();

  /// Real-time safe: no allocation, no exceptions.
  static Pose identity() noexcept { return Pose{}; }
  /// Maps a point from the platform frame to the base frame. Real-time safe: no allocation, no exceptions.
  Vector3d transform(const Vector3d& point) const noexcept { return rotation * point + translation; }
  /// Real-time safe: no allocation, no exceptions.
  Pose inverse() const noexcept;
  /// Composition: (a * b).transform(x) == a.transform(b.transform(x)). Real-time safe: no allocation, no exceptions.
  Pose operator*(const Pose& other) const noexcept;
  /// The 4x4 homogeneous matrix. Real-time safe: no allocation, no exceptions.
  Eigen::Matrix4d matrix() const noexcept;
  /// True when every entry is finite. Real-time safe: no allocation, no exceptions.
  bool is_finite() const noexcept { return translation.allFinite() && rotation.allFinite(); }
};

/// Reads a 4x4 homogeneous matrix (no validation; see is_rigid_matrix()). Real-time safe: no allocation, no exceptions.
Pose pose_from_matrix(const Eigen::Matrix4d& matrix) noexcept;
/// True when the matrix is finite, its last row is (0,0,0,1) and its rotation block is
/// orthonormal with determinant +1, all within `tolerance`. Real-time safe: no allocation, no exceptions.
bool is_rigid_matrix(const Eigen::Matrix4d& matrix, double tolerance = 1e-6) noexcept;
/// Largest entry of |R^T R - I| plus |det R - 1|: how far a matrix is from a rotation (+inf, never
/// NaN, for a non-finite matrix or one whose products overflow).
/// Real-time safe: no allocation, no exceptions.
double rotation_defect(const Matrix3d& rotation) noexcept;
/// The nearest rotation (SVD projection) of a nearly orthonormal matrix. Real-time safe: no allocation, no exceptions.
Matrix3d nearest_rotation(const Matrix3d& matrix) noexcept;

// --- roll-pitch-yaw (the paper's angles) ---
/// Real-time safe: no allocation, no exceptions.
Matrix3d rotation_from_rpy(const Vector3d& roll_pitch_yaw) noexcept;
/// Inverse of rotation_from_rpy with pitch in [-pi/2, pi/2] and roll, yaw in (-pi, pi].
/// Reproduces the rotation to rounding everywhere; at gimbal lock (|pitch| = pi/2) yaw = 0 and roll
/// carries the rotation about the vertical. Real-time safe: no allocation, no exceptions.
Vector3d rpy_from_rotation(const Matrix3d& rotation) noexcept;
/// Pose from (x, y, z, roll, pitch, yaw), the paper's X1 vector. Real-time safe: no allocation, no exceptions.
Pose pose_from_xyz_rpy(const Vector6d& xyz_rpy) noexcept;
/// The inverse of pose_from_xyz_rpy (angles as rpy_from_rotation). Real-time safe: no allocation, no exceptions.
Vector6d xyz_rpy_from_pose(const Pose& pose) noexcept;

// --- quaternions (w, x, y, z) ---
/// Normalises the input; a zero quaternion gives the identity. Real-time safe: no allocation, no exceptions.
Matrix3d rotation_from_quaternion(const Eigen::Vector4d& wxyz) noexcept;
/// Unit quaternion with w >= 0. Real-time safe: no allocation, no exceptions.
Eigen::Vector4d quaternion_from_rotation(const Matrix3d& rotation) noexcept;

// --- rotation vectors (axis * angle) and the SO(3) exponential map ---
/// Real-time safe: no allocation, no exceptions.
Matrix3d so3_exp(const Vector3d& rotation_vector) noexcept;
/// Rotation vector with angle in [0, pi]; accurate near 0 and near pi. Real-time safe: no allocation, no exceptions.
Vector3d so3_log(const Matrix3d& rotation) noexcept;
/// The skew-symmetric matrix [v]x with [v]x * u = v.cross(u). Real-time safe: no allocation, no exceptions.
Matrix3d skew(const Vector3d& v) noexcept;

// --- twists ---
/// Applies a base-frame twist: translation + v, so3_exp(w) * rotation. Real-time safe: no allocation, no exceptions.
Pose retract(const Pose& pose, const Vector6d& twist) noexcept;
/// The twist from b to a, so that retract(b, pose_error(a, b)) == a:
/// (a.t - b.t, so3_log(a.R * b.R^T)). Its norm is the pose error used in the tests.
/// Real-time safe: no allocation, no exceptions.
Vector6d pose_error(const Pose& a, const Pose& b) noexcept;

}  // namespace hexapod
