"""Python overhead of forward kinematics: one fk.solve() call from Python vs the same solve timed
inside C++ (solve_batch's per-solve steady-clock times), and the batch throughput.
Industrial hexapod, 1000 seeded poses, cold start from home. Usage: python bench/bench_fk.py [repeats]"""

import sys
import time

import numpy as np

import hexapod as hx


def main(repeats: int = 5) -> None:
    model = hx.preset("industrial")
    rng = np.random.default_rng(2026)
    n = 1000
    X = np.column_stack([rng.uniform(-0.1, 0.1, (n, 2)), 0.5 + rng.uniform(-0.1, 0.1, n),
                         np.radians(rng.uniform(-15, 15, (n, 3)))])
    q = model.inverse_kinematics(np.array([hx.pose_from_xyz_rpy(x) for x in X]))
    home = model.home_pose()
    for sigma in (False, True):
        options = hx.FkOptions(compute_sigma_min=sigma)
        fk = hx.ForwardKinematics(model, options)
        python_calls, inside, batch_total = [], [], []
        for _ in range(repeats):
            for k in range(n):
                t0 = time.perf_counter_ns()
                fk.solve(q[k], home)
                python_calls.append(time.perf_counter_ns() - t0)
            t0 = time.perf_counter_ns()
            out = fk.solve_batch(q, home, lanes=False)  # per-solve C++ times (the lanes share them)
            batch_total.append((time.perf_counter_ns() - t0) / n)
            inside.extend(out["time_ns"])
        py_med, cpp_med = np.median(python_calls) / 1e3, np.median(inside) / 1e3
        print(f"compute_sigma_min={sigma}: Python fk.solve median {py_med:.3f} us, C++ solve median {cpp_med:.3f} us, "
              f"overhead {py_med - cpp_med:.3f} us; batch {np.median(batch_total) / 1e3:.3f} us per solve "
              f"(incl. timing); p99 Python {np.quantile(python_calls, 0.99) / 1e3:.3f} us")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
