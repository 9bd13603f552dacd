"""Performance records: `pytest -m perf` (left out of the default run by pyproject's addopts).

Runs the Python benchmarks of bench/ at a short size and writes their figures, each with the
baseline measured in the same run, as JSON under build/perf/ (HEXAPOD_PERF_DIR overrides);
bench/compare.py prints the change between two records. Asserts no timing, only that the record is
complete and that the benchmark's two sides agree.
"""

import importlib.util
import json
import os
import platform
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "bench" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _machine() -> str:
    """CPU model and vector extensions, as bench/perf_record.hpp writes them."""
    model, flags = platform.processor() or platform.machine(), []
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
        model = next(l.split(":", 1)[1].strip() for l in lines if l.startswith("model name"))
        present = next(l for l in lines if l.startswith("flags")).split()
        flags = [f for f in ("avx512f", "avx2", "fma") if f in present]
    except (OSError, StopIteration):
        pass
    return f"{model} ({' '.join(flags)})"


def _commit() -> str:
    try:
        return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


@pytest.mark.perf
def test_perf_python_metrics_record():
    r = _load("bench_python_metrics").measure(n=2000, rounds=3)
    assert r["max_relative_difference"] < 1e-12  # the same singular values as numpy's SVD
    record = {
        "benchmark": "bench_python_metrics",
        "machine": _machine(),
        "commit": _commit(),
        "records": [{"figure": "hx.kinematic_metrics (N,6,6)", "value_ns": r["kinematic_metrics_ns"],
                     "baseline": "numpy.linalg.svd(J, compute_uv=False)", "baseline_ns": r["numpy_svd_ns"],
                     "ratio": r["kinematic_metrics_ns"] / r["numpy_svd_ns"]}],
    }
    out_dir = Path(os.environ.get("HEXAPOD_PERF_DIR", ROOT / "build" / "perf"))
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "bench_python_metrics.json"
    path.write_text(json.dumps(record, indent=2) + "\n")
    written = json.loads(path.read_text())
    assert written["records"][0]["ratio"] > 0.0 and written["machine"] and written["commit"]
