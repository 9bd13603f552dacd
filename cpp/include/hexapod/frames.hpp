#pragma once
// Named frames and the pivot point (the controller's coordinate systems).
//
// Four frames, as industrial hexapod controllers name them:
//   base      fixed to the base plate; every model pose T_base_platform is expressed in it;
//   platform  the model's pose frame (the geometry's tool_offset already applied, see stewart.hpp);
//   user      a work frame fixed in the world, given as T_base_user;
//   tool      fixed to the platform, given as T_platform_tool (e.g. a probe tip on the plate).
// The pivot point (centre of rotation of commanded rotations) is given in the tool frame; it can be
// changed at any time (it is plain data). Conversions go both ways and are exact compositions.
// Real-time safe: every function here is noexcept and allocation-free.

#include "hexapod/pose.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

/// The frame whose axes a relative move is expressed in.
enum class Frame : int { Base = 0, User = 1, Tool = 2 };
const char* to_string(Frame frame) noexcept;

struct Frames {
  Pose T_base_user = Pose::identity();      ///< user (work) frame in the base frame
  Pose T_platform_tool = Pose::identity();  ///< tool frame in the platform frame
  Vector3d p_tool_pivot = Vector3d::Zero(); ///< pivot point in the tool frame (default: tool origin)

  /// Platform pose in the base frame for a tool pose given in the user frame:
  /// T_base_platform = T_base_user * T_user_tool * T_platform_tool^-1.
  Pose platform_from_user_tool(const Pose& T_user_tool) const noexcept;
  /// The inverse: T_user_tool = T_base_user^-1 * T_base_platform * T_platform_tool.
  Pose user_tool_from_platform(const Pose& T_base_platform) const noexcept;
  /// Tool pose in the base frame: T_base_platform * T_platform_tool.
  Pose base_tool_from_platform(const Pose& T_base_platform) const noexcept;
  /// Platform pose for a tool pose given in the base frame.
  Pose platform_from_base_tool(const Pose& T_base_tool) const noexcept;
  /// The pivot point in the platform frame (what validate_move() and axis_limits() take).
  Vector3d pivot_in_platform() const noexcept { return T_platform_tool.transform(p_tool_pivot); }
  /// The pivot point in the base frame for a platform pose.
  Vector3d pivot_in_base(const Pose& T_base_platform) const noexcept {
    return T_base_platform.transform(pivot_in_platform());
  }

  /// A relative move (translation `delta.translation` of the pivot, rotation `delta.rotation` about
  /// the pivot), both expressed in the axes of `frame`, applied to a platform pose. The pivot moves by
  /// A d and the platform turns by A Q A^T about it, A the frame's orientation in the base frame
  /// (identity for Base, T_base_user.R for User, the current tool orientation for Tool).
  Pose displace(const Pose& T_base_platform, const Pose& delta, Frame frame) const noexcept;

  /// A twist (v, w) of the pivot point, both in the axes of `frame`, as the model's twist: base
  /// axes, velocity of the platform-frame origin (the convention of the Jacobians).
  Vector6d platform_twist(const Pose& T_base_platform, const Vector6d& pivot_twist, Frame frame) const noexcept;
  /// A wrench (force f, moment about the pivot), both in the axes of `frame`, as the model's wrench:
  /// base axes, moment about the platform-frame origin (the wrench J^T f delivers).
  Vector6d platform_wrench(const Pose& T_base_platform, const Vector6d& pivot_wrench, Frame frame) const noexcept;
};

/// Rotates a pose by `rotation` (base axes) about the base-frame point `centre`:
/// R' = Q R, t' = centre + Q (t - centre).
Pose rotate_about(const Pose& pose, const Matrix3d& rotation, const Vector3d& centre) noexcept;

}  // namespace hexapod
