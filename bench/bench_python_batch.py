"""Python batch API against the C++ loop, in the same run.

Usage: python bench/bench_python_batch.py [BUILD_DIR] [ROUNDS]   (BUILD_DIR holds bench/bench_geometry)
Prints per-pose times of the batch calls for N = 100,000 and their ratio to the C++ loop over the
same N (both stream the poses from memory). The two sides are measured alternately, ROUNDS times
(default 3), and compared by their minima: on a shared machine the minimum is the figure that
other load disturbs least; medians are printed too.
"""

import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import hexapod as hx

N = 100_000


def python_times(fn, poses, repeats=15):
    fn(poses)  # warm-up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn(poses)
        times.append(time.perf_counter() - start)
    return np.array(times) * 1e9 / len(poses)


def cpp_times(build_dir: Path) -> dict:
    out = subprocess.run([str(build_dir / "bench" / "bench_geometry"), str(N), "30"], check=True,
                         capture_output=True, text=True).stdout
    times = {}
    for line in out.splitlines():
        m = re.match(r"(.+?)\s+min\s+(\S+)\s+median\s+(\S+)", line)
        if m:
            times[m.group(1).strip()] = (float(m.group(2)), float(m.group(3)))
    return times


def main():
    build_dir = Path(sys.argv[1] if len(sys.argv) > 1 else "build/dev")
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    rng = np.random.default_rng(42)
    model = hx.StewartPlatform.paper_type1()
    home = model.home_pose()
    twists = np.column_stack([rng.uniform(-5, 5, (N, 3)), rng.uniform(-0.2, 0.2, (N, 3))])
    poses = np.stack([hx.retract(home, tw) for tw in twists])
    rows = [
        ("inverse_kinematics (N,4,4)", model.inverse_kinematics, "StewartPlatform::inverse_kinematics"),
        ("jacobian (N,4,4)", model.jacobian, "StewartPlatform::jacobian"),
        ("metrics (N,4,4)", model.metrics, "Stewart jacobian + kinematic_metrics (SVD)"),
    ]
    py_all = {name: [] for name, _, _ in rows}
    cpp_min = {key: np.inf for _, _, key in rows}
    cpp_median = {key: [] for _, _, key in rows}
    for _ in range(rounds):
        cpp = cpp_times(build_dir)
        for name, fn, key in rows:
            cpp_min[key] = min(cpp_min[key], cpp[key][0])
            cpp_median[key].append(cpp[key][1])
            py_all[name].extend(python_times(fn, poses, repeats=5 if "metrics" in name else 15))
    print(f"N = {N}, {rounds} alternating rounds")
    for name, _, key in rows:
        py = np.array(py_all[name])
        print(f"python {name:28s} min {py.min():7.1f} median {np.median(py):7.1f} ns/pose   "
              f"C++ loop min {cpp_min[key]:7.1f} median {np.median(cpp_median[key]):7.1f}   "
              f"ratio of minima {py.min() / cpp_min[key]:.2f}x")


if __name__ == "__main__":
    main()
