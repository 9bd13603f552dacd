"""Performance record of single calls from Python (issue #15 item 5): `pytest -m perf`, as
test_perf.py. Runs bench/bench_python_calls.py at a short size and writes each call's thread CPU
time with the same call in C++ as its baseline to build/perf/bench_python_calls.json. No timing
assertion: only that the record is complete."""

import json
import os
from pathlib import Path

import pytest

from test_perf import ROOT, _commit, _load, _machine


@pytest.mark.perf
def test_perf_python_calls_record():
    table, builds = _load("bench_python_calls").measure_table(rounds=3, n=200)
    record = {
        "benchmark": "bench_python_calls",
        "machine": _machine(),
        "commit": _commit(),
        "records": [{"figure": label, "value_ns": float(py.min()), "baseline": "the same call in C++ (thread CPU)",
                     "baseline_ns": float(cpp.min()), "ratio": float(py.min() / cpp.min())}
                    for label, py, cpp in table],
    }
    out_dir = Path(os.environ.get("HEXAPOD_PERF_DIR", ROOT / "build" / "perf"))
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "bench_python_calls.json"
    path.write_text(json.dumps(record, indent=2) + "\n")
    written = json.loads(path.read_text())
    assert len(written["records"]) == 5 and all(r["ratio"] > 0.0 for r in written["records"])
    assert builds.min() > 0
