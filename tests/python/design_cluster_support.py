"""Helpers of the Dask design tests: a scheduler and workers as subprocesses on loopback, and a
worker killer that strikes mid-run."""
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

PYTHON_DIR = str(Path(__file__).resolve().parents[2] / "python")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    def __init__(self):
        self.port = _free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.env = dict(os.environ, PYTHONPATH=os.pathsep.join([PYTHON_DIR, os.environ.get("PYTHONPATH", "")]))
        self.procs = []
        self.scheduler = self._spawn(["distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port",
                                      str(self.port), "--no-dashboard"])

    def _spawn(self, args):
        proc = subprocess.Popen([sys.executable, "-m", *args], env=self.env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        self.procs.append(proc)
        return proc

    def start_worker(self):
        # --no-nanny: killing the process kills the worker for good (no restart)
        return self._spawn(["distributed.cli.dask_worker", self.address, "--nworkers", "1", "--nthreads", "1",
                            "--no-nanny", "--no-dashboard", "--host", "127.0.0.1"])

    def stop(self):
        """SIGTERM to every process (workers first), SIGKILL to any still alive after 2 s."""
        for proc in reversed(self.procs):
            if proc.poll() is None:
                proc.terminate()
        deadline = time.monotonic() + 2.0
        for proc in self.procs:
            try:
                proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()

def kill_after_records(pid, path: Path, n: int, limit: float = 60.0) -> None:
    """SIGKILL a worker once ``path`` holds ``n`` records (mid-run, after the start design).
    ``pid``: a process id, or a function of the JSON lines so far that picks one."""
    deadline = time.monotonic() + limit
    lines = []
    while time.monotonic() < deadline:
        if path.exists():
            lines = [line for line in path.read_text().splitlines() if line.endswith("}")]
            if len(lines) >= n:
                break
        time.sleep(0.02)
    os.kill(pid(lines) if callable(pid) else pid, signal.SIGKILL)
