"""Certified move validation and axis limits (the Python twin of 03_validate_move.cpp): "can I make this
move?" with the reason when not, and "how far can I go along each axis from here?"."""

import numpy as np

import hexapod as hx

platform = hx.StewartPlatform.from_parameters(joint_half_angle=np.radians(50.0), strut_diameter=2.0)
home = platform.home_pose()
pivot = [0.0, 0.0, 10.0]  # rotate about a point 10 above the tool tip

limits = hx.axis_limits(platform, home, pivot=pivot)
print("axis limits from home (rotations in deg):")
for name, (lo, hi), rotation in zip(["x", "y", "z", "rx", "ry", "rz"], limits, [False] * 3 + [True] * 3):
    unit = np.degrees(1.0) if rotation else 1.0
    print(f"  {name:2} [{unit * lo:9.4f}, {unit * hi:9.4f}]")

tilt = home.copy()
tilt[:3, :3] = hx.pose_from_xyz_rpy([0, 0, 0, 0.1, 0, 0])[:3, :3]
tilt[:3, 3] += home[:3, :3] @ pivot - tilt[:3, :3] @ pivot  # keep the pivot in place
slide = home.copy()
slide[0, 3] += 1.5 * limits[0, 1]
for target in (tilt, slide):
    result = hx.validate_move(platform, home, target, pivot=pivot)
    print(f"move: {result.message} ({result.evaluations} poses evaluated)")
result = hx.validate_move(platform, home, slide, pivot=pivot)
assert not result.feasible and abs(result.first_violation - 1 / 1.5) < 1e-6
