"""A work (user) frame, a tool on the plate and a pivot point (the Python twin of 02_frames_and_pivot.cpp):
command the tool in the user frame (IK, FK, a tracker and validate_move take frames= and then give and take tool
poses in the user frame), turn it about the pivot in tool axes, and turn a tool twist and a payload wrench into
leg rates and leg forces."""

import numpy as np

import hexapod as hx

platform = hx.StewartPlatform.paper_type1()
frames = hx.Frames(T_base_user=hx.pose_from_xyz_rpy([2.0, -1.0, 60.0, 0.0, 0.0, 0.3]),
                   T_platform_tool=hx.pose_from_xyz_rpy([0.0, 0.0, 8.0, 0.0, 0.0, 0.0]),  # a probe 8 above the plate
                   pivot=[0.0, 0.0, 2.0])                                                     # 2 further along it

at_origin = np.eye(4)                                  # the tool at the user origin, axes aligned
q = platform.inverse_kinematics(at_origin, frames=frames)
T = frames.platform_from_user_tool(at_origin)         # the platform pose that is (base frame)
print(f"tool at the user origin: platform z = {T[2, 3]:.3f}, q = [{q.min():.3f} .. {q.max():.3f}]")
guess = hx.pose_from_xyz_rpy([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
found = hx.forward_kinematics(platform, q, guess, frames=frames)  # FK answers in the user frame too
print(f"FK in the user frame: tool at {found.pose[:3, 3]} after {found.iterations} iterations")
assert np.linalg.norm(found.pose[:3, 3]) < 1e-9

tilted = frames.displace(T, hx.pose_from_xyz_rpy([0, 0, 0, np.radians(5.0), 0, 0]), frame="tool")
shift = np.linalg.norm(frames.pivot_in_base(tilted) - frames.pivot_in_base(T))
print(f"tilted 5 deg about the pivot: pivot moved {shift:.1e}, tool in user frame xyz = "
      f"{np.round(frames.user_tool_from_platform(tilted)[:3, 3], 4)}")
assert shift < 1e-12
# The same tilt as a certified straight move between tool poses in the user frame, about the frames' pivot,
# and one tracker cycle reading the tilted pose's lengths back as a tool pose in the user frame.
tilted_tool = frames.user_tool_from_platform(tilted)
check = hx.validate_move(platform, at_origin, tilted_tool, frames=frames)
tracker = hx.StewartTracker(platform, at_origin, frames=frames)
cycle = tracker.update(platform.inverse_kinematics(tilted_tool, frames=frames), frames=frames)
tracked = np.linalg.norm(cycle.pose[:3, 3] - tilted_tool[:3, 3])
print(f"the tilt as a move: {check.message} ({check.evaluations} poses checked); tracked tool pose off by {tracked:.1e}")
assert check.feasible and tracked < 1e-9

twist = frames.platform_twist(tilted, [0.5, 0, 0.2, 0, 0, 0.1], frame="tool")  # pivot velocity and spin, tool axes
wrench = frames.platform_wrench(tilted, [0, 0, 20.0, 0, 0, 0], frame="base")  # carry a weight of 20 at the pivot
rates = hx.leg_rates_from_twist(platform, tilted, twist)
forces = hx.leg_forces_from_wrench(platform, tilted, wrench)
print("leg rates ", np.round(rates, 4))
print("leg forces", np.round(forces, 3))
assert abs(forces @ rates - wrench @ twist) < 1e-9  # power is the same on both sides
