"""A work (user) frame, a tool on the plate and a pivot point (the Python twin of 02_frames_and_pivot.cpp):
command the tool in the user frame, turn it about the pivot in tool axes, and turn a tool twist and a payload
wrench into leg rates and leg forces."""

import numpy as np

import hexapod as hx

platform = hx.preset("paper-type1")
frames = hx.Frames(T_base_user=hx.pose_from_xyz_rpy([2.0, -1.0, 60.0, 0.0, 0.0, 0.3]),
                   T_platform_tool=hx.pose_from_xyz_rpy([0.0, 0.0, 8.0, 0.0, 0.0, 0.0]),  # a probe 8 above the plate
                   pivot=[0.0, 0.0, 2.0])                                                     # 2 further along it

T = frames.platform_from_user_tool(np.eye(4))  # the tool at the user origin
q = platform.inverse_kinematics(T)
print(f"tool at the user origin: platform z = {T[2, 3]:.3f}, q = [{q.min():.3f} .. {q.max():.3f}]")

tilted = frames.displace(T, hx.pose_from_xyz_rpy([0, 0, 0, np.radians(5.0), 0, 0]), frame="tool")
shift = np.linalg.norm(frames.pivot_in_base(tilted) - frames.pivot_in_base(T))
print(f"tilted 5 deg about the pivot: pivot moved {shift:.1e}, tool in user frame xyz = "
      f"{np.round(frames.user_tool_from_platform(tilted)[:3, 3], 4)}")
assert shift < 1e-12

twist = frames.platform_twist(tilted, [0.5, 0, 0.2, 0, 0, 0.1], frame="tool")  # pivot velocity and spin, tool axes
wrench = frames.platform_wrench(tilted, [0, 0, 20.0, 0, 0, 0], frame="base")  # carry a weight of 20 at the pivot
rates = hx.leg_rates_from_twist(platform, tilted, twist)
forces = hx.leg_forces_from_wrench(platform, tilted, wrench)
print("leg rates ", np.round(rates, 4))
print("leg forces", np.round(forces, 3))
assert abs(forces @ rates - wrench @ twist) < 1e-9  # power is the same on both sides
