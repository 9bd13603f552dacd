"""A design run on a separately started cluster: ``dask scheduler`` and ``dask worker`` as
subprocesses on 127.0.0.1 (free ports), connected by address; the only worker killed mid-run
ends the run with RunTimeout (no hang), and a new worker resumes it. Every process is stopped in
the fixture's teardown."""
import os
import threading
import time

import pytest

pytest.importorskip("distributed")
pytest.importorskip("nlopt")

from hexapod.design import DaskRunner, Objective, RunTimeout, family_from_geometry, optimize, sweep  # noqa: E402
from hexapod.design.synthetic import SquaredDistance  # noqa: E402
from hexapod.geometry_io import preset  # noqa: E402
from design_cluster_support import Cluster, kill_after_records  # noqa: E402

pytestmark = pytest.mark.skipif(os.environ.get("HEXAPOD_SANITIZED") == "1",
                                reason="Dask worker processes under ASan are too slow for the sanitizer step")

@pytest.fixture(scope="module")
def cluster():
    c = Cluster()
    try:
        c.start_worker()
        yield c
    finally:
        c.stop()


@pytest.fixture
def family():
    return family_from_geometry(preset("paper-type1"), {"platform_radius": (15, 35), "alpha_deg": (0, 60)})


def test_run_on_a_cluster_by_address(cluster, family, tmp_path):
    measures = {"distance": SquaredDistance({"platform_radius": 22.0, "alpha_deg": 17.0}, {"alpha_deg": 3.0})}
    with DaskRunner(cluster.address, connect_timeout=60) as runner:
        workers = runner.worker_addresses()
        result = optimize(family, Objective("distance", "min"), evaluations=30, custom_measures=measures,
                          out=tmp_path, runner=runner, progress=False)
    assert result.scheduler == cluster.address
    assert len(workers) == 1 and {r["worker"] for r in result.records} == set(workers)
    assert result.to_json()["workers"] == workers


def test_the_only_worker_killed_then_resume(cluster, family, tmp_path):
    measures = {"distance": SquaredDistance({"platform_radius": 22.0}, sleep=0.1)}
    kwargs = dict(objectives=Objective("distance", "min"), evaluations=30, method="sobol", custom_measures=measures,
                  out=tmp_path, progress=False)
    with DaskRunner(cluster.address, timeout=3, connect_timeout=60) as runner:
        pid = list(runner.client.run(os.getpid).values())[0]
        killer = threading.Thread(target=kill_after_records, args=(pid, tmp_path / "records.jsonl", 4))
        killer.start()
        started = time.monotonic()
        with pytest.raises(RunTimeout, match="no evaluation finished within 3 s .* --resume"):
            sweep(family, runner=runner, **kwargs)
        killer.join()
        assert time.monotonic() - started < 60
    done = (tmp_path / "records.jsonl").read_text().splitlines()
    assert 1 < len(done) < 31
    cluster.start_worker()
    with DaskRunner(cluster.address, timeout=60, connect_timeout=60) as runner:
        result = sweep(family, runner=runner, resume=True, **kwargs)
    assert len(result.records) == 31 and all(r["status"] == "ok" for r in result.records)
    assert sum(1 for r in result.records if r.get("resumed")) == len(done)


def test_no_scheduler_at_the_address_is_a_clear_error():
    from design_cluster_support import _free_port

    address = f"tcp://127.0.0.1:{_free_port()}"
    with pytest.raises(Exception, match=f"cannot connect to the Dask scheduler at {address}"):
        DaskRunner(address, connect_timeout=2).start()
