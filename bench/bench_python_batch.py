"""Python batch API against the C++ loop, in the same run.

Usage: python bench/bench_python_batch.py [BUILD_DIR]   (BUILD_DIR holds bench/bench_geometry)
Prints per-pose times of the batch calls for N = 100,000 and their ratio to the C++ loop over the
same N (both stream the poses from memory).
"""

import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import hexapod as hx


def per_pose_ns(fn, poses, repeats=15):
    fn(poses)  # warm-up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn(poses)
        times.append(time.perf_counter() - start)
    times = np.array(times) * 1e9 / len(poses)
    return times.min(), np.median(times)


def cpp_medians(build_dir: Path) -> dict:
    out = subprocess.run([str(build_dir / "bench" / "bench_geometry"), "100000", "30"], check=True,
                         capture_output=True, text=True).stdout
    medians = {}
    for line in out.splitlines():
        m = re.match(r"(.+?)\s+min\s+\S+\s+median\s+(\S+)", line)
        if m:
            medians[m.group(1).strip()] = float(m.group(2))
    return medians


def main():
    build_dir = Path(sys.argv[1] if len(sys.argv) > 1 else "build/dev")
    n = 100_000
    rng = np.random.default_rng(42)
    model = hx.StewartPlatform.paper_type1()
    home = model.home_pose()
    twists = np.column_stack([rng.uniform(-5, 5, (n, 3)), rng.uniform(-0.2, 0.2, (n, 3))])
    poses = np.stack([hx.retract(home, tw) for tw in twists])
    cpp = cpp_medians(build_dir)
    rows = [
        ("inverse_kinematics (N,4,4)", model.inverse_kinematics, "StewartPlatform::inverse_kinematics"),
        ("jacobian (N,4,4)", model.jacobian, "StewartPlatform::jacobian"),
        ("metrics (N,4,4)", model.metrics, "Stewart jacobian + kinematic_metrics (SVD)"),
    ]
    print(f"N = {n}")
    for name, fn, key in rows:
        best, median = per_pose_ns(fn, poses)
        ratio = median / cpp[key]
        print(f"python {name:30s} min {best:7.1f}  median {median:7.1f} ns/pose   C++ loop {cpp[key]:7.1f}   ratio {ratio:.2f}x")


if __name__ == "__main__":
    main()
