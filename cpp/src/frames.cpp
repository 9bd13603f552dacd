#include "hexapod/frames.hpp"

namespace hexapod {

const char* to_string(Frame frame) noexcept {
  switch (frame) {
    case Frame::Base: return "base";
    case Frame::User: return "user";
    case Frame::Tool: return "tool";
  }
  return "unknown";
}

Pose Frames::platform_from_user_tool(const Pose& T_user_tool) const noexcept {
  return T_base_user * T_user_tool * T_platform_tool.inverse();
}

Pose Frames::user_tool_from_platform(const Pose& T_base_platform) const noexcept {
  return T_base_user.inverse() * T_base_platform * T_platform_tool;
}

Pose Frames::base_tool_from_platform(const Pose& T_base_platform) const noexcept { return T_base_platform * T_platform_tool; }

Pose Frames::platform_from_base_tool(const Pose& T_base_tool) const noexcept { return T_base_tool * T_platform_tool.inverse(); }

namespace {

Matrix3d frame_axes(const Frames& frames, const Pose& T_base_platform, Frame frame) noexcept {
  switch (frame) {
    case Frame::User: return frames.T_base_user.rotation;
    case Frame::Tool: return T_base_platform.rotation * frames.T_platform_tool.rotation;
    case Frame::Base: break;
  }
  return Matrix3d::Identity();
}

}  // namespace

Pose rotate_about(const Pose& pose, const Matrix3d& rotation, const Vector3d& centre) noexcept {
  Pose out;
  out.rotation = rotation * pose.rotation;
  out.translation = centre + rotation * (pose.translation - centre);
  return out;
}

Pose Frames::displace(const Pose& T_base_platform, const Pose& delta, Frame frame) const noexcept {
  const Matrix3d A = frame_axes(*this, T_base_platform, frame);
  const Vector3d pivot = pivot_in_base(T_base_platform);
  Pose turned = rotate_about(T_base_platform, A * delta.rotation * A.transpose(), pivot);
  turned.translation += A * delta.translation;
  return turned;
}

Vector6d Frames::platform_twist(const Pose& T_base_platform, const Vector6d& pivot_twist, Frame frame) const noexcept {
  const Matrix3d A = frame_axes(*this, T_base_platform, frame);
  const Vector3d v_pivot = A * pivot_twist.head<3>(), w = A * pivot_twist.tail<3>();
  // Rigid body: v_origin = v_pivot + w x (origin - pivot).
  const Vector3d origin_from_pivot = T_base_platform.translation - pivot_in_base(T_base_platform);
  Vector6d out;
  out << v_pivot + w.cross(origin_from_pivot), w;
  return out;
}

Vector6d Frames::platform_wrench(const Pose& T_base_platform, const Vector6d& pivot_wrench, Frame frame) const noexcept {
  const Matrix3d A = frame_axes(*this, T_base_platform, frame);
  const Vector3d f = A * pivot_wrench.head<3>(), m_pivot = A * pivot_wrench.tail<3>();
  // Moment about the origin: m_origin = m_pivot + (pivot - origin) x f.
  const Vector3d pivot_from_origin = pivot_in_base(T_base_platform) - T_base_platform.translation;
  Vector6d out;
  out << f, m_pivot + pivot_from_origin.cross(f);
  return out;
}

}  // namespace hexapod
