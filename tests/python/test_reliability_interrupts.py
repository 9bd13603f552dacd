"""Issue 20, item 3: long calls stop promptly on Ctrl-C (SIGINT) with KeyboardInterrupt and return
nothing half-written; the CLI exits with 130 and no traceback.

Each test runs the call in a child process, sends SIGINT once the child says the call has started,
and asserts the outcome. The only time check is a generous ratio against the same child's own rate
measured just before (the interrupted call must end well before the full call could have)."""

import os
import signal
import subprocess
import sys
import time

import pytest

ENV = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))

CHILD = r"""
import sys, time
import numpy as np
import hexapod as hx
p = hx.StewartPlatform.paper_type1()
q = p.inverse_kinematics(p.home_pose())
rows = np.random.default_rng(1).uniform(-1, 1, (ROWS, 6)) + q
call = CALL
t = time.perf_counter(); call(rows[:SAMPLE]); per_row = (time.perf_counter() - t) / SAMPLE
print("started", flush=True)
t = time.perf_counter()
try:
    result = call(rows)
    print("finished", len(result["status"]) if isinstance(result, dict) else len(result), flush=True)
except KeyboardInterrupt:
    print("interrupted", (time.perf_counter() - t) / (per_row * len(rows)), flush=True)
"""


def _default_sigint() -> None:
    """In the child: Ctrl-C as a user's shell delivers it. A background job of a non-interactive
    shell (scripts/sanitize.sh starts the sanitized pytest with `&`) inherits SIGINT ignored, and a
    Python started with SIGINT ignored never raises KeyboardInterrupt."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _interrupt(code: str, timeout: float = 120.0):
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=ENV, preexec_fn=_default_sigint)
    try:
        assert child.stdout.readline().strip() == "started"
        time.sleep(0.2)  # inside the long call by now
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=timeout)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    return child.returncode, out, err


@pytest.mark.parametrize("call, rows, sample", [
    ("lambda L: hx.solve_all_batch(p, L, num_threads=2)", 4000, 8),
    # Hooke-Jeeves from the home pose: about a millisecond per row
    ("lambda L: hx.ForwardKinematics(p, hx.FkOptions(algorithm=hx.Algorithm.HOOKE_JEEVES))"
     ".solve_batch(L, p.home_pose())", 40000, 20),
], ids=["solve_all_batch", "fk_solve_batch"])
def test_sigint_stops_a_long_batch_with_keyboard_interrupt(call, rows, sample):
    code = CHILD.replace("ROWS", str(rows)).replace("SAMPLE", str(sample)).replace("CALL", call)
    returncode, out, err = _interrupt(code)
    assert returncode == 0, err
    verdict, ratio = out.split()
    assert verdict == "interrupted"          # not "finished": no list of partial results either
    assert float(ratio) < 0.5                # stopped well before the whole batch could have run


def test_cli_exits_130_without_a_traceback():
    code = ("import sys\nfrom hexapod.cli import main\n"
            "sys.exit(main(['evaluate', 'paper-type1', '--step', '0.5', '--threads', '1']))")
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=ENV, preexec_fn=_default_sigint)
    try:
        assert "working area" in child.stderr.readline()  # the progress bar's first line: it runs
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 130
    assert "Traceback" not in err and "hexapod: error: interrupted" in err
