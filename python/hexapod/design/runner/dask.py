"""Runs design evaluations as Dask tasks: on a ``LocalCluster`` started here (worker processes, one
thread each, loopback only, no dashboard) or on an existing cluster given by its scheduler address
(``tcp://HOST:PORT``: a ``dask scheduler`` + ``dask worker`` pair, dask-jobqueue on SLURM/PBS,
dask-kubernetes, ...).

Failure handling: a task whose worker dies is rescheduled by Dask on another worker (up to the
scheduler's ``distributed.scheduler.allowed-failures``, then ``KilledWorker``); a task that raises
is retried ``retries`` times. Both end up as a "failed" record, never as a hang: when no evaluation
finishes for ``timeout`` seconds (e.g. every worker is gone), the run stops with ``RunTimeout``
and its records so far stay on disk for a resumed run.
"""
from __future__ import annotations

import logging
import os
import queue
from typing import Callable, Iterable, Iterator, List, Optional, Tuple

from ..._core import HexapodError

__all__ = ["DaskRunner", "RunTimeout", "DEFAULT_WORKERS"]

#: Worker processes of the default local cluster: one per core.
DEFAULT_WORKERS = max(1, os.cpu_count() or 1)


class RunTimeout(HexapodError):
    """No evaluation finished within the run's timeout (a dead cluster, or evaluations too long for it)."""


class DaskRunner:
    """A connection to a Dask cluster for one run; use as a context manager.

    ``scheduler``: None = start a LocalCluster of ``n_workers`` processes; an address = connect.
    ``timeout``: seconds without any finished evaluation before the run gives up.
    """

    def __init__(self, scheduler: Optional[str] = None, n_workers: int = DEFAULT_WORKERS, threads_per_worker: int = 1,
                 retries: int = 2, timeout: float = 300.0, connect_timeout: float = 30.0):
        if n_workers < 1 or threads_per_worker < 1:
            raise HexapodError(f"a local cluster needs n_workers >= 1 and threads_per_worker >= 1 "
                               f"(got {n_workers}, {threads_per_worker})")
        if not timeout > 0 or retries < 0:
            raise HexapodError(f"timeout must be > 0 and retries >= 0 (got {timeout!r}, {retries!r})")
        self.scheduler, self.n_workers, self.threads_per_worker = scheduler, n_workers, threads_per_worker
        self.retries, self.timeout, self.connect_timeout = retries, float(timeout), float(connect_timeout)
        self.cluster = None
        self.client = None

    # -- lifetime --------------------------------------------------------------------------------
    def start(self) -> "DaskRunner":
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise HexapodError("design runs need Dask: pip install 'hexapod[design]' (dask[distributed])") from None
        if self.scheduler:
            try:
                self.client = Client(self.scheduler, timeout=self.connect_timeout, set_as_default=False)
            except (OSError, TimeoutError) as error:
                raise HexapodError(f"cannot connect to the Dask scheduler at {self.scheduler}: {error}") from None
        else:
            self.cluster = LocalCluster(n_workers=self.n_workers, threads_per_worker=self.threads_per_worker,
                                        processes=True, host="127.0.0.1", dashboard_address=None,
                                        silence_logs=logging.ERROR)
            self.client = Client(self.cluster, set_as_default=False)
        try:
            self.client.wait_for_workers(1, timeout=self.connect_timeout)
        except (TimeoutError, OSError):
            self.close()
            raise RunTimeout(f"the Dask cluster at {self.scheduler} has no worker "
                             f"(waited {self.connect_timeout:g} s)") from None
        return self

    def close(self) -> None:
        if self.client is not None:
            self.client.close()
            self.client = None
        if self.cluster is not None:
            self.cluster.close()
            self.cluster = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.close()
        return False

    # -- facts for the records -------------------------------------------------------------------
    @property
    def scheduler_address(self) -> str:
        return self.client.scheduler.address

    def worker_addresses(self) -> List[str]:
        return sorted(self.client.scheduler_info().get("workers", {}))

    # -- running ---------------------------------------------------------------------------------
    def run(self, function: Callable, jobs: Iterable, on_failure: Callable) -> Iterator[Tuple[object, dict]]:
        """Submits ``function(job)`` for every job and yields ``(job, record)`` as they finish; a task
        that failed for good yields ``on_failure(job, error)``. Raises RunTimeout when nothing
        finishes for ``timeout`` seconds (the pending tasks are cancelled)."""
        finished: "queue.Queue" = queue.Queue()
        futures = {}
        for job in jobs:
            future = self.client.submit(function, job, retries=self.retries, pure=False)
            futures[future] = job
            future.add_done_callback(finished.put)  # called from the client's thread
        pending = set(futures)
        try:
            while pending:
                try:
                    future = finished.get(timeout=self.timeout)
                except queue.Empty:
                    raise self._timeout_error(len(pending)) from None
                pending.discard(future)
                yield futures[future], self._record(future, futures[future], on_failure)
        finally:
            if pending and self.client is not None:
                self.client.cancel(list(pending))

    def _record(self, future, job, on_failure) -> dict:
        try:
            return future.result()
        except Exception as error:  # noqa: BLE001 - KilledWorker, retries exhausted, cancelled
            return on_failure(job, f"{type(error).__name__}: {error}")

    def _timeout_error(self, pending: int) -> RunTimeout:
        try:
            workers = ", ".join(self.worker_addresses()) or "none"
        except Exception:  # noqa: BLE001 - the scheduler itself may be gone
            workers = "unknown (scheduler unreachable)"
        return RunTimeout(f"no evaluation finished within {self.timeout:g} s ({pending} pending; workers: "
                          f"{workers}); the finished ones are recorded: run again with --resume")

