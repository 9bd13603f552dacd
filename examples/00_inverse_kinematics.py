"""Inverse kinematics, Jacobian and metrics of the paper's type-1 platform along a short motion
(the Python twin of 00_inverse_kinematics.cpp; the loop over poses runs in C++)."""

import numpy as np

import hexapod as hx

platform = hx.StewartPlatform.paper_type1()
home = hx.xyz_rpy_from_pose(platform.home_pose())
steps = np.arange(5)
rows = np.tile(home, (5, 1))
rows[:, 0] += 2.0 * steps
rows[:, 5] += 0.05 * steps
lengths = platform.inverse_kinematics(rows)  # (5, 6)
metrics = platform.metrics(rows)             # KinematicMetrics of 5 poses: one array per field
for k, (row, q, ok) in enumerate(zip(rows, lengths, platform.reachable(rows))):
    m = metrics[k]                           # pose k's KinematicMetrics (floats)
    print(f"x={row[0]:5.1f} yaw={row[5]:4.2f}  q={np.array2string(q, precision=2)}  "
          f"{'ok' if ok else 'unreachable'}  kappa={m.condition_number:.3f} sigma_min={m.sigma_min:.3f}")
