"""Issue 20, item 2: thread pools never abort the process. num_threads is checked; when threads
cannot be started (here: a lowered address-space limit, in a child process so that this process is
safe) the threads that did start do the work and the answer is the same."""

import os
import subprocess
import sys

import numpy as np
import pytest

import hexapod as hx

ENV = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))

CHILD = r"""
import resource
import numpy as np
import hexapod as hx
p = hx.StewartPlatform.paper_type1()
q = p.inverse_kinematics(p.home_pose())
rows = q + np.random.default_rng(3).uniform(-1, 1, (6, 6))
o = hx.WorkspaceOptions(); o.step = 8.0; o.tilt_levels = 1; o.azimuths = 4; o.threads = 1024
with open("/proc/self/status") as f:
    size = next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmSize"))
# room for the data, not for 1024 (or 64) thread stacks of 8 MiB each
resource.setrlimit(resource.RLIMIT_AS, (size + 160 * 2**20, resource.RLIM_INFINITY))
w = hx.evaluate_workspace(p, o)
b = hx.solve_all_batch(p, rows, num_threads=64)
print(w.inside_count, w.volume, *[len(r.solutions) for r in b])
"""


@pytest.mark.skipif(os.environ.get("HEXAPOD_SANITIZED") == "1",
                    reason="AddressSanitizer reserves terabytes of shadow memory: no address-space limit")
def test_thread_start_failure_falls_back_to_fewer_threads_with_the_same_answer():
    done = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, env=ENV, timeout=120)
    assert done.returncode == 0, done.stderr  # was: "terminate called without an active exception"
    assert "terminate" not in done.stderr
    p = hx.StewartPlatform.paper_type1()
    q = p.inverse_kinematics(p.home_pose())
    rows = q + np.random.default_rng(3).uniform(-1, 1, (6, 6))
    o = hx.WorkspaceOptions()
    o.step, o.tilt_levels, o.azimuths, o.threads = 8.0, 1, 4, 1
    w = hx.evaluate_workspace(p, o)
    b = hx.solve_all_batch(p, rows, num_threads=1)
    assert done.stdout.split() == [str(w.inside_count), str(w.volume)] + [str(len(r.solutions)) for r in b]


@pytest.mark.parametrize("threads", [-1, 65, 1000])
def test_solve_all_batch_checks_num_threads_like_solve_all(threads):
    p = hx.StewartPlatform.paper_type1()
    q = p.inverse_kinematics(p.home_pose())
    with pytest.raises(hx.HexapodError, match=rf"num_threads must be in \[0, 64\] \(0 = all cores; got {threads}\)"):
        hx.solve_all_batch(p, q[None, :], num_threads=threads)
    with pytest.raises(hx.HexapodError, match=r"num_threads must be in \[1, 64\]"):
        hx.solve_all(p, q, num_threads=threads)


def test_solve_all_batch_results_do_not_depend_on_the_thread_count():
    p = hx.StewartPlatform.paper_type1()
    q = p.inverse_kinematics(p.home_pose())
    rows = q + np.random.default_rng(4).uniform(-1, 1, (5, 6))
    one, many = hx.solve_all_batch(p, rows, num_threads=1), hx.solve_all_batch(p, rows, num_threads=4)
    assert [r.report.num_finite for r in one] == [r.report.num_finite for r in many]
    assert all(np.array_equal(a.poses, b.poses) for a, b in zip(one, many))
    assert hx.solve_all_batch(p, np.empty((0, 6))) == []
