"""Design families, measures and constraints, records, sweeps' samples: in-process (no Dask)."""
import json

import numpy as np
import pytest

import hexapod as hx
from hexapod.design import Objective, Problem, TaskSpace, family_from_geometry, parse_constraint
from hexapod.design.objectives import from_summary, gci, task_coverage
from hexapod.design.records import RecordLog, read_records
from hexapod.design.sweep import sample_unit
from hexapod.design.task import DesignJob, design_key, run_job
from hexapod.evaluation import EvaluationSettings, evaluate
from hexapod.geometry_io import load_geometry, preset, save_geometry


def test_parameter_family_builds_what_its_geometry_file_builds(tmp_path):
    family = family_from_geometry(preset("paper-type1"), {"platform_radius": (15, 35), "min_length": (35, 55)},
                                  stroke_ratio=2.0)
    x = [20.0, 40.0]
    spec = family.geometry(x)
    assert spec.values["platform_radius"] == 20.0 and spec.values["max_length"] == 80.0
    save_geometry(spec, tmp_path / "d.toml")
    again = load_geometry(tmp_path / "d.toml").build()
    np.testing.assert_array_equal(again.platform_anchors, family.build(x).platform_anchors)
    assert again.max_length == 80.0
    np.testing.assert_array_equal(family.start, [25.0, 45.0])


def test_fixed_values_change_the_start_geometry():
    family = family_from_geometry(preset("paper-type1"), {"platform_radius": (15, 35)},
                                  fixed={"tool_length": 10.0, "platform_radius": 30.0})
    assert family.geometry([20.0]).values["tool_length"] == 10.0 and family.start.tolist() == [30.0]


def test_default_family_type2_and_max_base_radius():
    family = family_from_geometry(preset("paper-type2"))
    assert family.names == ["platform_radius", "beta_deg", "strut_length", "height"]
    family.build(family.start)
    capped = family_from_geometry(preset("paper-type1"), {"base_radius": (40, 70)}, max_base_radius=70)
    assert capped.upper[0] == 70


@pytest.mark.parametrize("kwargs, message", [
    ({"vary": {"nope": (0, 1)}}, "unknown design parameter 'nope'"),
    ({"vary": {"platform_radius": (30, 20)}}, "lower < upper"),
    ({"vary": {"platform_radius": (30, 40)}}, "outside the design bounds: platform_radius = 25"),
    ({"vary": {"max_length": (80, 90)}, "stroke_ratio": 2.0}, "max_length cannot vary"),
    ({"vary": {"min_length": (40, 50)}, "stroke_ratio": 0.5}, "stroke_ratio must be > 1"),
    ({"vary": {"base_radius": (40, 60)}, "max_base_radius": 55}, "above max_base_radius 55"),
])
def test_family_errors_name_the_field(kwargs, message):
    with pytest.raises(hx.HexapodError, match=message):
        family_from_geometry(preset("paper-type1"), **kwargs)


def test_constraints_parse_and_measure_violation():
    c = parse_constraint("kappa<=start")
    assert (c.measure, c.op, c.limit) == ("kappa", "<=", "start")
    r = c.resolved({"kappa": 2.0})
    assert r.violation(2.0) == 0 and r.violation(2.5) == pytest.approx(0.25) and r.violation(None) == 1.0
    assert parse_constraint("volume>=100").violation(50) == pytest.approx(0.5)
    for bad in ("kappa<start", "foo<=1", "kappa<=abc"):
        with pytest.raises(hx.HexapodError, match="constraint"):
            parse_constraint(bad)
    with pytest.raises(hx.HexapodError, match="unknown measure 'mine'"):
        Objective("mine")


def test_measures_match_the_evaluation_summary():
    ev = evaluate(hx.StewartPlatform.paper_type1(), EvaluationSettings(step=6))
    s = ev.summary()
    assert from_summary("volume", s, ev) == s["volume"]
    assert from_summary("kappa", s, ev) == s["kappa"]["mean"]
    assert from_summary("sigma_min_worst", s, ev) == s["sigma_min"]["min"]
    kappa = np.asarray(ev.result.condition_number)
    assert gci(ev) == pytest.approx(np.nanmean(1 / kappa))
    assert 1 / s["kappa"]["max"] <= gci(ev) <= 1 / s["kappa"]["min"]


def test_unit_invariant_metrics_with_the_designs_own_length():
    """Scaling a design and the grid by 2 keeps kappa, GCI and sigma_min with the default
    (dimensionless) Jacobian; the raw Jacobian's kappa changes."""
    spec = preset("paper-type1")
    big = spec.with_values(**{k: 2 * spec.values[k] for k in ("base_radius", "platform_radius", "min_length",
                                                              "max_length", "strut_diameter")})
    small_ev = evaluate(spec.build(), EvaluationSettings(step=6))
    big_ev = evaluate(big.build(), EvaluationSettings(step=12))
    a, b = small_ev.summary(), big_ev.summary()
    assert b["volume"] == pytest.approx(8 * a["volume"])
    for name in ("kappa", "sigma_min_worst", "gci"):
        assert from_summary(name, b, big_ev) == pytest.approx(from_summary(name, a, small_ev), rel=1e-9)
    raw = [evaluate(m, EvaluationSettings(step=st, characteristic_length=1)).summary()["kappa"]["mean"]
           for m, st in ((spec.build(), 6), (big.build(), 12))]
    assert raw[1] != pytest.approx(raw[0], rel=1e-3)


def test_task_coverage_inside_and_outside():
    model = hx.StewartPlatform.paper_type1()
    settings = EvaluationSettings(step=4)
    inside = TaskSpace("cylinder", (0, 0, 50), (0, 0, 58), cone_deg=10, radius=6)
    assert task_coverage(model, inside, settings) == 1.0
    outside = TaskSpace("box", (200, 200, 50), (210, 210, 60))
    assert task_coverage(model, outside, settings) == 0.0
    tall = TaskSpace("box", (0, 0, 40), (0, 0, 120))
    assert 0 < task_coverage(model, tall, settings) < 1
    with pytest.raises(hx.HexapodError, match="radius > 0"):
        TaskSpace("cylinder", (0, 0, 0), (0, 0, 1))


def test_task_space_adds_its_constraint():
    family = family_from_geometry(preset("paper-type1"), {"platform_radius": (15, 35)})
    p = Problem.make(family, "volume", task_space=TaskSpace("box", (0, 0, 50), (4, 4, 54)))
    assert [c.text() for c in p.constraints] == ["task_coverage>=1"]
    with pytest.raises(hx.HexapodError, match="needs a task space"):
        Problem.make(family, "task_coverage")


def test_run_job_in_process_records_invalid_designs_as_data():
    family = family_from_geometry(preset("paper-type1"), {"min_length": (40, 100)})
    settings = EvaluationSettings(step=8)
    ok = run_job(DesignJob(family, (45.0,), settings, ("volume", "kappa")))
    assert ok["status"] == "ok" and ok["values"]["volume"] > 0 and ok["worker"] == "local"
    bad = run_job(DesignJob(family, (90.0,), settings, ("volume",)))  # min_length > max_length
    assert bad["status"] == "invalid" and "max_length" in bad["error"]
    assert ok["key"] == design_key([45.0]) != design_key([45.0 + 1e-12])


def test_record_log_survives_a_cut_line_and_checks_the_header(tmp_path):
    header = {"family": "f", "settings": {"step": 8.0}}
    with RecordLog(tmp_path, header) as log:
        for i in range(3):
            log.append({"key": str(i), "status": "ok", "x": [float(i)], "values": {"volume": float(i)}})
    with open(tmp_path / "records.jsonl", "a") as f:
        f.write('{"key": "3", "sta')  # a write cut short by a kill
    assert len(read_records(tmp_path / "records.jsonl")) == 3
    with RecordLog(tmp_path, header, resume=True) as log:
        assert log.resumed == 3 and log.get("1")["values"]["volume"] == 1.0
        log.append({"key": "4", "status": "ok", "x": [4.0], "values": {}})
    assert [r["key"] for r in read_records(tmp_path / "records.jsonl")] == ["0", "1", "2", "4"]
    with pytest.raises(hx.HexapodError, match="other settings .differing: settings"):
        RecordLog(tmp_path, {"family": "f", "settings": {"step": 4.0}}, resume=True)
    with pytest.raises(hx.HexapodError, match="give --resume"):
        RecordLog(tmp_path, header)
    json.loads((tmp_path / "run.json").read_text())


def test_sweep_samples():
    grid = sample_unit("grid", 2, 30)
    assert grid.shape == (25, 2) and set(np.round(grid[:, 0], 6)) == {0, 0.25, 0.5, 0.75, 1}
    lhs = sample_unit("lhs", 3, 10, seed=1)
    assert lhs.shape == (10, 3) and np.array_equal(np.sort(np.floor(lhs * 10), axis=0), np.tile(np.arange(10), (3, 1)).T)
    sob = sample_unit("sobol", 2, 12, seed=1)
    assert sob.shape == (12, 2) and np.array_equal(sob, sample_unit("sobol", 2, 12, seed=1))
    with pytest.raises(hx.HexapodError, match="unknown sweep method"):
        sample_unit("random", 2, 4)


@pytest.mark.parametrize("argv, message", [
    (["optimize", "paper-type1", "--vary", "foo=1:2"], "unknown design parameter 'foo'"),
    (["optimize", "paper-type1", "--vary", "platform_radius=a:2"], "--vary must look like NAME=LO:HI"),
    (["optimize", "paper-type1", "--objective", "nope"], "unknown measure 'nope'"),
    (["optimize", "paper-type1", "--constraint", "kappa<3"], "--constraint must look like"),
    (["optimize", "paper-type1", "--stroke-ratio", "x"], "--stroke-ratio must be a number or 'start'"),
    (["optimize", "paper-type1", "--objective", "volume", "--objective", "kappa", "--algorithm", "isres"],
     "several objectives need algorithm nsga2"),
    (["optimize", "paper-type1", "--objective", "task_coverage"], "needs a task space"),
    (["sweep", "industrial"], "needs a geometry in parameter form"),
    (["sweep", "paper-type1", "--fix", "tool_length"], "--fix must look like NAME=VALUE"),
    (["sweep", "paper-type1", "--fix", "tool_lenght=3"], "unknown field 'tool_lenght'"),
    (["sweep", "paper-type1", "--task-box", "0", "0", "0", "1", "1", "1", "--task-cylinder", "0", "0", "1", "0", "1"],
     "either --task-box or --task-cylinder"),
])
def test_cli_errors_are_one_line_and_exit_2(argv, message, capsys, tmp_path):
    from hexapod.cli import main

    assert main(argv + ["--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("hexapod: error: ") and message in err and "\n" not in err


def test_cli_resume_without_a_run_is_an_error(capsys, tmp_path):
    from hexapod.cli import main

    assert main(["optimize", "paper-type1", "--resume", "--out", str(tmp_path), "--quiet"]) == 2
    assert "holds no run to resume" in capsys.readouterr().err
