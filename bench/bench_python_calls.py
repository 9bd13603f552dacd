"""Cost of one call from Python against the same call timed in C++, in the same run (issue #15 item 5).

Usage: python bench/bench_python_calls.py [ROUNDS=7] [N=1000]

Industrial hexapod, N seeded poses (|x|, |y| <= 0.1, |z - 0.5| <= 0.1, each angle +-15 deg), FK cold
from home. Each row alternates a Python loop over the N inputs with the C++ loop over the same inputs
and objects (hexapod._core._time_fk_solves / _time_tracker_updates: a loop in the extension, no
Python in it), ROUNDS times. Both sides read the thread CPU clock (time.thread_time_ns,
CLOCK_THREAD_CPUTIME_ID): on a shared machine wall time counts the preemptions (2-4x here under
load), CPU time what a call costs. Per-call figures are loop time / N, compared by their minima,
medians printed too.
"""

import copy
import sys
import time

import numpy as np

import hexapod as hx
from hexapod import _core


def python_ns_per_call(call, rows) -> float:
    start = time.thread_time_ns()
    for row in rows:
        call(row)
    return (time.thread_time_ns() - start) / len(rows)


def measure(rounds, python_side, cpp_side):
    py, cpp = [], []
    python_side(), cpp_side()  # warm-up
    for _ in range(rounds):
        py.append(python_side())
        cpp.append(cpp_side())
    return np.array(py), np.array(cpp)


def measure_table(rounds: int = 7, n: int = 1000):
    """[(label, python ns per call of each round, C++ ns per call of each round)], and the thread
    CPU ns of each first forward_kinematics call of a new model."""
    model = hx.preset("industrial")
    rng = np.random.default_rng(2026)
    X = np.column_stack([rng.uniform(-0.1, 0.1, (n, 2)), 0.5 + rng.uniform(-0.1, 0.1, n),
                         np.radians(rng.uniform(-15, 15, (n, 3)))])
    q = model.inverse_kinematics(np.array([hx.pose_from_xyz_rpy(x) for x in X]))
    rows = list(q)  # (6,) float64 views, as a control loop hands them over
    home = model.home_pose()

    # a smooth motion for the tracker (1 kHz, a few mm and degrees)
    t = np.arange(n) * 1e-3
    twists = np.column_stack([0.02 * np.sin(2.1 * t), 0.02 * np.cos(1.7 * t), 0.015 * np.sin(3.1 * t),
                              0.05 * np.sin(1.3 * t), 0.04 * np.cos(2.3 * t), 0.06 * np.sin(0.9 * t)])
    track_q = model.inverse_kinematics(np.stack([hx.retract(home, tw) for tw in twists]))
    track_rows = list(track_q)
    start_pose = hx.retract(home, twists[0])

    table = []
    for label, options in (("defaults (sigma_min)", hx.FkOptions()),
                           ("compute_sigma_min=False", hx.FkOptions(compute_sigma_min=False))):
        fk = hx.ForwardKinematics(model, options)
        table.append((f"fk.solve(q, T0), {label}",) + measure(
            rounds, lambda: python_ns_per_call(lambda r: fk.solve(r, home), rows),
            lambda: _core._time_fk_solves(fk, q, home)))
    fk = hx.ForwardKinematics(model)

    def solve_and_read(lengths):  # what a caller does with the answer
        result = fk.solve(lengths, home)
        return result.status, result.pose

    table.append(("fk.solve + r.status + r.pose",) + measure(
        rounds, lambda: python_ns_per_call(solve_and_read, rows), lambda: _core._time_fk_solves(fk, q, home)))
    hx.forward_kinematics(model, rows[0], initial_guess=home)  # the per-model solver exists from here on
    table.append(("hx.forward_kinematics(model, q, initial_guess=T0)",) + measure(
        rounds, lambda: python_ns_per_call(lambda r: hx.forward_kinematics(model, r, initial_guess=home), rows),
        lambda: _core._time_fk_solves(fk, q, home)))

    tracker = hx.StewartTracker(model, start_pose)

    def python_tracking():
        own = copy.copy(tracker)  # the same state as the C++ side's copy
        return python_ns_per_call(own.update, track_rows)

    table.append(("tracker.update(q)",) + measure(rounds, python_tracking,
                                                 lambda: _core._time_tracker_updates(tracker, track_q)))

    builds = []
    for _ in range(rounds):
        fresh = hx.preset("industrial")
        start = time.thread_time_ns()
        hx.forward_kinematics(fresh, rows[0], initial_guess=home)
        builds.append(time.thread_time_ns() - start)
    return table, np.array(builds)


def main(rounds: int = 7, n: int = 1000) -> None:
    table, builds = measure_table(rounds, n)
    print(f"N = {n}, {rounds} alternating rounds; per call, ns (ratio and difference of the minima)")
    for label, py, cpp in table:
        print(f"{label:52s} python min {py.min():8.1f} median {np.median(py):8.1f}   "
              f"C++ min {cpp.min():8.1f} median {np.median(cpp):8.1f}   "
              f"ratio {py.min() / cpp.min():5.2f}x  +{py.min() - cpp.min():7.1f} ns")
    print(f"first hx.forward_kinematics call of a new model (builds its solver): "
          f"min {min(builds) / 1e3:.1f} us, median {np.median(builds) / 1e3:.1f} us")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
