"""FK solve_batch from Python: rows in SIMD lanes (lanes=True, the default) against the scalar loop
(lanes=False) in the same run, per length set, in thread CPU time (the machine is shared). Industrial hexapod, 1000 seeded poses (as bench_fk.py),
cold from home, with and without sigma_min. Usage: python bench/bench_fk_lanes.py [repeats]"""

import sys
import time

import numpy as np

import hexapod as hx


def main(repeats=30):
    model = hx.preset("industrial")
    rng = np.random.default_rng(2026)
    n = 1000
    X = np.column_stack([rng.uniform(-0.1, 0.1, (n, 2)), 0.5 + rng.uniform(-0.1, 0.1, n),
                         np.radians(rng.uniform(-15, 15, (n, 3)))])
    q = model.inverse_kinematics(X)
    home = model.home_pose()
    for sigma in (False, True):
        fk = hx.ForwardKinematics(model, hx.FkOptions(compute_sigma_min=sigma))
        times = {True: [], False: []}
        for _ in range(repeats):
            for lanes in (False, True):
                t0 = time.thread_time_ns()
                fk.solve_batch(q, home, lanes=lanes)
                times[lanes].append((time.thread_time_ns() - t0) / n)
        scalar, lanes = np.median(times[False]), np.median(times[True])
        print(f"compute_sigma_min={sigma}: solve_batch per set: scalar loop {scalar:.0f} ns, lanes {lanes:.0f} ns "
              f"({lanes / scalar:.2f}x)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 30)
