// A work (user) frame, a tool on the plate and a pivot point: command the tool in the user frame,
// turn it about the pivot in tool axes, convert a tool twist and a payload wrench into leg rates
// and leg forces. Every call in the loop is real-time safe (noexcept, no allocation).
#include <hexapod/hexapod.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace hexapod;
  const StewartPlatform platform = StewartPlatform::paper_type1();
  Frames frames;
  frames.T_base_user.translation = Vector3d(2.0, -1.0, 60.0);    // the work frame, 60 above the base
  frames.T_base_user.rotation = so3_exp(Vector3d(0.0, 0.0, 0.3));
  frames.T_platform_tool.translation = Vector3d(0.0, 0.0, 8.0);   // a probe 8 above the plate
  frames.p_tool_pivot = Vector3d(0.0, 0.0, 2.0);                   // pivot 2 further along the probe

  // The tool at the user origin, axes aligned: which platform pose is that?
  const Pose T = frames.platform_from_user_tool(Pose::identity());
  LegVector q;
  if (platform.inverse_kinematics(T, q) != Status::Ok) return 1;
  std::printf("tool at the user origin: platform z = %.3f, q = [%.3f .. %.3f]\n", T.translation.z(), q.minCoeff(), q.maxCoeff());

  // Tilt by 5 deg about the tool's x axis, about the pivot: the pivot does not move.
  Pose tilt;
  tilt.rotation = so3_exp(Vector3d(5.0 * M_PI / 180.0, 0.0, 0.0));
  const Pose tilted = frames.displace(T, tilt, Frame::Tool);
  const double pivot_shift = (frames.pivot_in_base(tilted) - frames.pivot_in_base(T)).norm();
  const Vector6d xyz_rpy = xyz_rpy_from_pose(frames.user_tool_from_platform(tilted));
  std::printf("tilted 5 deg about the pivot: pivot moved %.1e, tool in user frame xyz = (%.4f %.4f %.4f)\n", pivot_shift,
              xyz_rpy[0], xyz_rpy[1], xyz_rpy[2]);
  if (pivot_shift > 1e-12) return 1;

  // The pivot moving along the tool x and z axes while spinning about z, and a payload weight of 20 at the pivot.
  Vector6d pivot_twist, pivot_wrench;
  pivot_twist << 0.5, 0.0, 0.2, 0.0, 0.0, 0.1;  // tool axes: along x and z, spinning about z
  pivot_wrench << 0.0, 0.0, 20.0, 0.0, 0.0, 0.0;  // the legs must push up by the weight
  LegVector rates, forces;
  if (leg_rates_from_twist(platform, tilted, frames.platform_twist(tilted, pivot_twist, Frame::Tool), rates) != Status::Ok) return 1;
  if (leg_forces_from_wrench(platform, tilted, frames.platform_wrench(tilted, pivot_wrench, Frame::Base), forces) != Status::Ok)
    return 1;
  std::printf("leg rates  [%7.4f %7.4f %7.4f %7.4f %7.4f %7.4f]\n", rates[0], rates[1], rates[2], rates[3], rates[4], rates[5]);
  std::printf("leg forces [%7.3f %7.3f %7.3f %7.3f %7.3f %7.3f]\n", forces[0], forces[1], forces[2], forces[3], forces[4], forces[5]);
  // Power check: leg forces times leg rates equals wrench times twist (same reference point).
  const double power_legs = forces.dot(rates);
  const double power_tool = frames.platform_wrench(tilted, pivot_wrench, Frame::Base).dot(frames.platform_twist(tilted, pivot_twist, Frame::Tool));
  std::printf("power: legs %.6f, tool %.6f\n", power_legs, power_tool);
  return std::abs(power_legs - power_tool) < 1e-9 ? 0 : 1;
}
