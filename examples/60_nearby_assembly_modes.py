"""When a tracker flags an ambiguous branch, ask for the nearby assembly modes (all real FK solutions
for the measured lengths, sorted by distance from the current estimate)."""

import numpy as np

import hexapod as hx

platform = hx.StewartPlatform.paper_type1()
current = hx.pose_from_rpy(platform.home_pose()[:3, 3] + [3.0, -2.0, 0.0], [0.05, -0.1, 0.2])
lengths = platform.inverse_kinematics(current)

modes = hx.nearby_assembly_modes(platform, lengths, current)
print(f"{len(modes)} assembly modes for these lengths")
for m in modes:
    print(f"  distance {m.distance:9.4f}  t = {np.array2string(m.pose[:3, 3], precision=3)}  sigma_min {m.mode.sigma_min:.4f}")
assert modes[0].distance < 1e-6  # the current branch comes first
print(f"nearest other branch: {modes[1].distance:.4f} length units away")
