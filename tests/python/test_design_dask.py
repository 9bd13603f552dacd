"""Design runs on a Dask LocalCluster with two worker processes (one cluster for the module):
the known optimum of a synthetic family, NSGA-II, the CLI's best_value against hexapod evaluate,
resume after an interruption, and a worker killed mid-run."""
import json
import os
import threading

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("nlopt")

from hexapod.cli import main  # noqa: E402
from hexapod.design import (Constraint, DaskRunner, FunctionFamily, Objective, Parameter,  # noqa: E402
                            family_from_geometry, optimize, read_records, sweep)
from hexapod.design.synthetic import SquaredDistance  # noqa: E402
from hexapod.evaluation import EvaluationSettings  # noqa: E402
from hexapod.geometry_io import preset  # noqa: E402
from design_cluster_support import kill_after_records  # noqa: E402

# The sanitizer step runs pytest with an ASan-preloaded interpreter: worker processes would start
# under it too (tens of seconds each); the in-process design tests (test_design_families.py) run there.
pytestmark = pytest.mark.skipif(os.environ.get("HEXAPOD_SANITIZED") == "1",
                                reason="Dask worker processes under ASan are too slow for the sanitizer step")

TARGET = {"platform_radius": 22.0, "alpha_deg": 17.0}


@pytest.fixture(scope="module")
def runner():
    with DaskRunner(n_workers=2, timeout=60) as r:
        yield r


@pytest.fixture
def family():
    return family_from_geometry(preset("paper-type1"), {"platform_radius": (15, 35), "alpha_deg": (0, 60)})


def distance(sleep=0.0):
    return {"distance": SquaredDistance(TARGET, {"alpha_deg": 3.0}, sleep=sleep)}


def test_search_finds_the_known_optimum(runner, family, tmp_path):
    evaluations = 100  # DIRECT-L, two parallel starts on the two halves of the box
    result = optimize(family, Objective("distance", "min"), evaluations=evaluations, algorithm="direct-l",
                      starts=2, custom_measures=distance(), out=tmp_path, runner=runner, progress=False)
    assert result.best_value < 0.05
    np.testing.assert_allclose(result.best_x, [22.0, 17.0], atol=1.0)
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["evaluations"] == len(data["records"]) == evaluations + 1
    assert data["scheduler"] == runner.scheduler_address and data["scheduler"].startswith("tcp://127.0.0.1:")
    ran_on = {r["worker"] for r in data["records"]}
    assert ran_on <= set(data["workers"]) and len(ran_on) == 2  # both workers took part
    assert data["settings"] == {**EvaluationSettings().__dict__, "bounds": None}
    # the seeded parallel starts retrace the same designs: a resumed run finds them all in the log
    lines = (tmp_path / "records.jsonl").read_text()
    again = optimize(family, Objective("distance", "min"), evaluations=evaluations, algorithm="direct-l",
                     starts=2, custom_measures=distance(), out=tmp_path, runner=runner, progress=False, resume=True)
    assert again.to_json()["resumed"] == evaluations + 1 and again.best_value == result.best_value
    assert (tmp_path / "records.jsonl").read_text() == lines
    with pytest.raises(Exception, match="differing: custom_measures"):
        optimize(family, Objective("distance", "min"), evaluations=evaluations, algorithm="direct-l", starts=2,
                 custom_measures={"distance": SquaredDistance({"alpha_deg": 1.0})}, out=tmp_path, runner=runner,
                 progress=False, resume=True)


@pytest.mark.parametrize("algorithm", ["crs2", "isres", "mlsl", "direct"])
def test_every_nlopt_algorithm_improves_under_a_constraint(runner, family, tmp_path, algorithm):
    """ISRES gets the constraint natively, the others as a penalty; each must end feasible and no
    worse than the start, within its budget."""
    measures = {"distance": SquaredDistance(TARGET, {"alpha_deg": 3.0}),
                "radius_gap": SquaredDistance({"platform_radius": 25.0})}
    result = optimize(family, Objective("distance", "min"), [Constraint("radius_gap", "<=", 4.0)], evaluations=30,
                      algorithm=algorithm, starts=1, custom_measures=measures, out=tmp_path, runner=runner,
                      progress=False, seed=1)
    assert 2 <= len(result.records) <= 31 and result.best["feasible"]  # the budget holds
    assert result.best_value < result.start_value
    assert abs(result.best["parameters"]["platform_radius"] - 25.0) <= 2.0 + 1e-9


def test_nsga2_front_between_two_targets(runner, family, tmp_path):
    pytest.importorskip("pymoo")
    measures = {"a": SquaredDistance({"platform_radius": 18.0, "alpha_deg": 10.0}, {"alpha_deg": 3.0}),
                "b": SquaredDistance({"platform_radius": 30.0, "alpha_deg": 40.0}, {"alpha_deg": 3.0})}
    result = optimize(family, [Objective("a", "min"), Objective("b", "min")], evaluations=200, population=20,
                      custom_measures=measures, out=tmp_path, runner=runner, progress=False, seed=3)
    assert result.algorithm == "nsga2" and len(result.records) == 201
    front = [result.records[i] for i in result.pareto]
    assert len(front) >= 5
    scores = np.array([r["scores"] for r in front])
    for s in scores:  # mutually non-dominated
        assert not np.any(np.all(scores <= s, axis=1) & np.any(scores < s, axis=1))
    # the Pareto set of two scaled squared distances is the segment between the targets
    x = np.array([[r["parameters"]["platform_radius"], r["parameters"]["alpha_deg"] / 3.0] for r in front])
    a, b = np.array([18.0, 10.0 / 3.0]), np.array([30.0, 40.0 / 3.0])
    t = np.clip((x - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
    off = np.linalg.norm(x - (a + t[:, None] * (b - a)), axis=1)
    assert np.median(off) < 1.0 and t.max() - t.min() > 0.5


def test_cli_best_value_is_what_evaluate_reports(runner, tmp_path, capsys):
    out = tmp_path / "run"
    args = ["optimize", "paper-type1", "--objective", "volume", "--constraint", "kappa<=start", "--evaluations", "12",
            "--step", "8", "--orientations", "2x8", "--stroke-ratio", "start", "--vary", "platform_radius=15:35",
            "--vary", "min_length=35:55", "--out", str(out), "--scheduler", runner.scheduler_address, "--quiet",
            "--no-plots"]
    assert main(args) == 0
    data = json.loads((out / "result.json").read_text())
    for key in ("objective", "start_value", "best_value", "evaluations", "scheduler", "workers", "settings", "records"):
        assert key in data
    assert data["objective"] == "volume" and data["best_value"] >= data["start_value"]
    assert data["settings"]["step"] == 8 and data["settings"]["azimuths"] == 8
    capsys.readouterr()
    assert main(["evaluate", str(out / "best.toml"), "--step", "8", "--orientations", "2x8", "--quiet",
                 "--json", str(tmp_path / "ev.json")]) == 0
    summary = json.loads((tmp_path / "ev.json").read_text())["summary"]
    assert summary["volume"] == data["best_value"]
    assert summary["kappa"]["mean"] == data["best"]["values"]["kappa"]
    assert summary["kappa"]["mean"] <= data["start"]["values"]["kappa"]
    # a second run into the same directory without --resume is refused in one line, exit 2
    assert main(args) == 2
    assert "give --resume" in capsys.readouterr().err


def test_cli_sweep_with_two_objectives_and_a_task_space(runner, tmp_path, capsys):
    out = tmp_path / "sweep"
    assert main(["sweep", "paper-type1", "--method", "grid", "--evaluations", "5", "--vary", "platform_radius=20:30",
                 "--objective", "volume", "--objective", "gci", "--task-cylinder", "0", "0", "4", "50", "54",
                 "--step", "8", "--orientations", "1", "--out", str(out), "--scheduler", runner.scheduler_address,
                 "--quiet"]) == 0
    data = json.loads((out / "result.json").read_text())
    assert data["kind"] == "sweep" and data["algorithm"] == "grid" and data["evaluations"] == 6
    assert data["objective"] == ["volume", "gci"] and data["constraints"] == ["task_coverage>=1"]
    assert sorted(r["parameters"]["platform_radius"] for r in data["records"][1:]) == [20, 22.5, 25, 27.5, 30]
    assert all(0 < r["values"]["gci"] <= 1 and r["values"]["task_coverage"] == 1 for r in data["records"])
    assert data["pareto_front"]
    assert (out / "history.png").exists() and (out / "designs.png").exists() and (out / "pareto.png").exists()
    capsys.readouterr()
    assert main(["evaluate", str(out / "best.toml"), "--step", "8", "--orientations", "1", "--quiet",
                 "--json", str(tmp_path / "ev.json")]) == 0
    assert json.loads((tmp_path / "ev.json").read_text())["summary"]["volume"] == data["best_value"][0]


def scaled_type1(scale: float):
    """A user-defined family: the paper's type 1 scaled as a whole (module level: the workers import it)."""
    spec = preset("paper-type1")
    return spec.with_values(**{k: scale * spec.values[k] for k in ("base_radius", "platform_radius", "min_length",
                                                                   "max_length")})


def test_a_user_defined_family(runner, tmp_path, capsys):
    family = FunctionFamily(scaled_type1, (Parameter("scale", 0.5, 1.5),), (1.0,), name="scaled")
    result = sweep(family, "volume", evaluations=3, method="grid", settings=EvaluationSettings(step=8, tilt_levels=0),
                   out=tmp_path, runner=runner, progress=False)
    volumes = {r["parameters"]["scale"]: r["values"]["volume"] for r in result.records}
    assert sorted(volumes) == [0.5, 1.0, 1.5] and volumes[0.5] < volumes[1.0] < volumes[1.5]
    assert result.best["parameters"]["scale"] == 1.5
    capsys.readouterr()
    assert main(["evaluate", str(tmp_path / "best.toml"), "--step", "8", "--orientations", "1", "--quiet",
                 "--json", str(tmp_path / "ev.json")]) == 0
    assert json.loads((tmp_path / "ev.json").read_text())["summary"]["volume"] == result.best_value


def test_resume_after_an_interrupted_sweep(runner, family, tmp_path):
    kwargs = dict(objectives=Objective("distance", "min"), evaluations=16, method="sobol",
                  custom_measures=distance(), out=tmp_path, runner=runner, progress=False)
    first = sweep(family, **kwargs)
    lines = (tmp_path / "records.jsonl").read_text().splitlines()
    assert len(lines) == 17
    # as if the run had been killed after 7 records, one of them half written
    (tmp_path / "records.jsonl").write_text("\n".join(lines[:7]) + "\n" + lines[7][:25])
    second = sweep(family, resume=True, **kwargs)
    assert sum(1 for r in second.records if r.get("resumed")) == 7
    assert len(read_records(tmp_path / "records.jsonl")) == 17  # 7 kept + 10 redone, none twice
    assert second.best_value == first.best_value and second.best["key"] == first.best["key"]
    with pytest.raises(Exception, match="other settings .differing: seed"):
        sweep(family, seed=1, **dict(kwargs, resume=True))
    # a larger budget reuses the records (the Sobol points are a prefix of a longer sequence)
    more = sweep(family, **dict(kwargs, evaluations=24, resume=True))
    assert len(more.records) == 25 and sum(1 for r in more.records if r.get("resumed")) == 17


def test_a_worker_killed_mid_run(runner, family, tmp_path):
    pids = runner.client.run(os.getpid)
    victim = []

    def pick(lines):  # a worker that has already finished evaluations of this run
        worker = next(json.loads(line)["worker"] for line in reversed(lines) if json.loads(line).get("worker"))
        victim.append(worker)
        return pids[worker]

    killer = threading.Thread(target=kill_after_records, args=(pick, tmp_path / "records.jsonl", 5))
    killer.start()
    result = sweep(family, Objective("distance", "min"), evaluations=24, method="lhs", custom_measures=distance(0.15),
                   out=tmp_path, runner=runner, progress=False)
    killer.join()
    assert len(result.records) == 25 and all(r["status"] == "ok" for r in result.records)
    assert victim and victim[0] in {r["worker"] for r in result.records}  # it ran some before it died
    runner.client.wait_for_workers(2, timeout=30)  # the nanny restarts it for the tests after
