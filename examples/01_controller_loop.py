"""A 1 kHz controller loop: measured strut lengths in, pose out, every cycle judged (the Python twin
of 01_controller_loop.cpp; each update() is one real-time C++ cycle)."""

import numpy as np

import hexapod as hx

platform = hx.industrial_hexapod()  # the "industrial" preset
home = np.eye(4)
home[2, 3] = 0.5
tracker = hx.StewartTracker(platform, home, hx.TrackerOptions())  # quadratic prediction, guard on

ok = flagged = 0
worst = 0.0
for k in range(1, 2001):  # 2 s at 1 kHz
    t = 1e-3 * k
    twist = [0.02 * np.sin(2 * t), 0.01 * np.cos(1.5 * t) - 0.01, 0.01 * np.sin(3 * t), 0.05 * np.sin(t), 0.0,
             0.03 * np.sin(2.5 * t)]
    truth = hx.retract(home, twist)
    lengths = platform.inverse_kinematics(truth)  # stand-in for the sensors
    if k == 1000:
        lengths[3] = np.nan  # a sensor glitch
    result = tracker.update(lengths)
    if result.status != hx.TrackStatus.OK:  # near_singular / branch_jump / stalled / rejected
        flagged += 1
        continue
    ok += 1
    worst = max(worst, float(np.linalg.norm(hx.pose_error(result.pose, truth))))

print(f"ok cycles {ok}, flagged {flagged}, worst pose error {worst:.2e}")
assert ok == 1999 and flagged == 1 and worst < 1e-9
