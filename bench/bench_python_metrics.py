"""Batch metrics from Python against numpy's batched SVD of the same Jacobians, in the same run.

Usage: python bench/bench_python_metrics.py [N=20000] [ROUNDS=5] [--json OUT]
The Jacobians are those of paper type 1 at N seeded random poses, rotational columns divided by the
characteristic length (what the metrics use). Both sides get the same (N, 6, 6) array; the figures
are per pose, the minimum over ROUNDS alternating runs (the figure other load disturbs least on a
shared machine). Also checks that both give the same singular values (max relative difference).
"""

import sys
import time

import numpy as np

import hexapod as hx


def per_pose(fn, n, rounds):
    best = np.inf
    for _ in range(rounds):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best * 1e9 / n


def measure(n=20000, rounds=5):
    rng = np.random.default_rng(42)
    model = hx.StewartPlatform.paper_type1()
    home = model.home_pose()
    twists = np.column_stack([rng.uniform(-5, 5, (n, 3)), rng.uniform(-0.2, 0.2, (n, 3))])
    poses = np.stack([hx.retract(home, tw) for tw in twists])
    length = model.characteristic_length
    J = np.array(model.jacobian(poses))
    J[:, :, 3:] /= length
    ours = hx.kinematic_metrics(J)["singular_values"]
    theirs = np.linalg.svd(J, compute_uv=False)
    agreement = float(np.max(np.abs(ours - theirs) / theirs))
    numpy_ns = ours_ns = np.inf
    for _ in range(rounds):  # alternate the two sides
        numpy_ns = min(numpy_ns, per_pose(lambda: np.linalg.svd(J, compute_uv=False), n, 1))
        ours_ns = min(ours_ns, per_pose(lambda: hx.kinematic_metrics(J), n, 1))
    return {"n": n, "numpy_svd_ns": numpy_ns, "kinematic_metrics_ns": ours_ns, "speedup": numpy_ns / ours_ns,
            "max_relative_difference": agreement}


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    n = int(args[0]) if args else 20000
    rounds = int(args[1]) if len(args) > 1 else 5
    r = measure(n, rounds)
    print(f"N = {r['n']}, {rounds} alternating rounds, minimum per pose")
    print(f"numpy.linalg.svd(J, compute_uv=False)  {r['numpy_svd_ns']:8.1f} ns/pose   (baseline)")
    print(f"hx.kinematic_metrics(J) (N,6,6)        {r['kinematic_metrics_ns']:8.1f} ns/pose   "
          f"{r['speedup']:.2f}x faster")
    print(f"singular values agree to {r['max_relative_difference']:.1e} (max relative difference)")


if __name__ == "__main__":
    main()
