// A work (user) frame, a tool on the plate and a pivot point: command the tool in the user frame
// (IK, FK, a tracker cycle and a certified move all take and give tool poses in the user frame,
// framed.hpp), turn it about the pivot in tool axes, convert a tool twist and a payload wrench into
// leg rates and leg forces. Every call after the set-up is real-time safe (noexcept, no allocation).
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

  const ForwardKinematics fk(platform);  // set-up
  // The tool at the user origin, axes aligned: IK straight from the tool pose in the user frame.
  const Pose at_origin = Pose::identity();
  LegVector q;
  if (inverse_kinematics(platform, frames, at_origin, q) != Status::Ok) return 1;
  const Pose T = frames.platform_from_user_tool(at_origin);  // the platform pose that is (base frame)
  std::printf("tool at the user origin: platform z = %.3f, q = [%.3f .. %.3f]\n", T.translation.z(), q.minCoeff(), q.maxCoeff());
  // FK answers in the user frame too: from a guess 1 off, the tool is found back at the user origin.
  Pose guess = at_origin;
  guess.translation.x() += 1.0;
  FramedFkResult found;
  if (!has_answer(solve(fk, frames, q, guess, found))) return 1;
  std::printf("FK in the user frame: tool at (%.1e %.1e %.1e) after %d iterations\n", found.T_user_tool.translation.x(),
              found.T_user_tool.translation.y(), found.T_user_tool.translation.z(), found.fk.iterations);
  if (found.T_user_tool.translation.norm() > 1e-9) return 1;

  // Tilt by 5 deg about the tool's x axis, about the pivot: the pivot does not move.
  Pose tilt;
  tilt.rotation = so3_exp(Vector3d(5.0 * M_PI / 180.0, 0.0, 0.0));
  const Pose tilted = frames.displace(T, tilt, Frame::Tool);
  const double pivot_shift = (frames.pivot_in_base(tilted) - frames.pivot_in_base(T)).norm();
  const Vector6d xyz_rpy = xyz_rpy_from_pose(frames.user_tool_from_platform(tilted));
  std::printf("tilted 5 deg about the pivot: pivot moved %.1e, tool in user frame xyz = (%.4f %.4f %.4f)\n", pivot_shift,
              xyz_rpy[0], xyz_rpy[1], xyz_rpy[2]);
  if (pivot_shift > 1e-12) return 1;
  // The same tilt as a certified straight move between tool poses in the user frame, about the
  // frames' pivot, and one tracker cycle reading the tilted pose's lengths back as a tool pose.
  const Pose tilted_tool = frames.user_tool_from_platform(tilted);
  const MoveValidation check = validate_move(platform, frames, at_origin, tilted_tool);
  StewartTracker tracker(platform, T);  // set-up (starts at the platform pose T)
  LegVector q_tilted;
  FramedTrackResult cycle;
  if (inverse_kinematics(platform, frames, tilted_tool, q_tilted) != Status::Ok) return 1;
  if (!has_answer(update(tracker, frames, q_tilted, cycle))) return 1;
  const double tracked = (cycle.T_user_tool.translation - tilted_tool.translation).norm();
  std::printf("the tilt as a move: %s (%d poses checked); tracked tool pose off by %.1e\n", check.feasible ? "feasible" : "infeasible",
              check.evaluations, tracked);
  if (!check.feasible || tracked > 1e-9) return 1;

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
