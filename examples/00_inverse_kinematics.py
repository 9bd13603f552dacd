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
metrics = platform.metrics(rows)             # KinematicMetricsBatch: one array per field
for row, q, kappa, smin, ok in zip(rows, lengths, metrics.condition_number, metrics.sigma_min,
                                   platform.reachable(rows)):
    print(f"x={row[0]:5.1f} yaw={row[5]:4.2f}  q={np.array2string(q, precision=2)}  "
          f"{'ok' if ok else 'unreachable'}  kappa={kappa:.3f} sigma_min={smin:.3f}")
