"""Kinematic evaluation from Python: shapes, settings, errors, sections, the CLI and the study."""
import json
import math

import numpy as np
import pytest

import hexapod as hx
from hexapod.cli import main
from hexapod.evaluation import (EvaluationSettings, cross_section, evaluate, parse_map, parse_orientations,
                                plot_section)

from conftest import work_size

COARSE = EvaluationSettings(step=4.0, tilt_levels=2, azimuths=8)


def test_result_arrays_and_summary():
    calls = []
    ev = evaluate(hx.StewartPlatform.paper_type1(), COARSE, progress=lambda done, total: calls.append((done, total)))
    r = ev.result
    assert r.limit.shape == r.condition_number.shape == r.sigma_min.shape == r.manipulability.shape == r.shape
    assert r.limit.dtype == np.uint8 and not r.limit.flags.writeable
    inside = r.limit == 0
    assert inside.sum() == r.inside_count > 0
    assert r.volume == pytest.approx(r.inside_count * 4.0 ** 3)
    assert np.isnan(r.condition_number[~inside]).all() and (r.condition_number[inside] >= 1).all()
    s = ev.summary()
    assert s["orientations"] == COARSE.orientations == 17
    assert s["kappa"]["min"] <= s["kappa"]["mean"] <= s["kappa"]["max"]
    assert s["kappa"]["mean"] == pytest.approx(np.mean(r.condition_number[inside]))
    assert s["characteristic_length"] == pytest.approx(25.0)
    assert calls and calls[-1][0] == calls[-1][1]


def test_thread_count_does_not_change_results():
    settings = COARSE.replace(step=work_size(4.0, 6.0))
    one = evaluate(hx.GuidewayHexapod.paper_type2(), settings.replace(threads=1)).result
    two = evaluate(hx.GuidewayHexapod.paper_type2(), settings.replace(threads=2)).result
    np.testing.assert_array_equal(one.limit, two.limit)
    np.testing.assert_array_equal(one.sigma_min, two.sigma_min)


@pytest.mark.parametrize("change, message", [
    ({"step": -1.0}, "step must be finite and > 0 (got -1)"),
    ({"step": 0.0}, "step must be finite and > 0"),
    ({"cone_deg": 0.0}, "cone_half_angle must lie in (0, pi/2)"),
    ({"cone_deg": 90.0}, "cone_half_angle must lie in (0, pi/2)"),
    ({"bounds": ((0, 0, 10), (5, 5, 0))}, "empty grid: upper.z = 0 is below lower.z = 10"),
    ({"bounds": ((0, 0), (5, 5))}, "bounds must be"),
    ({"azimuths": 0}, "azimuths"),
    ({"spin_step_deg": 0.0}, "spin_step"),
])
def test_bad_settings_raise_hexapod_error(change, message):
    with pytest.raises(hx.HexapodError) as error:
        evaluate(hx.StewartPlatform.paper_type1(), COARSE.replace(**change))
    assert message in str(error.value)


def test_parsers():
    assert parse_map("z=48") == ("z", 48.0)
    assert parse_map(" x = -2.5 ") == ("x", -2.5)
    with pytest.raises(hx.HexapodError, match="--map must look like"):
        parse_map("w=3")
    assert parse_orientations("3x16") == (3, 16)
    assert parse_orientations("48") == (3, 16)
    assert parse_orientations("1") == (0, 1)
    assert parse_orientations("9") == (2, 4)
    assert parse_orientations("10") == (3, 3)
    with pytest.raises(hx.HexapodError, match="--orientations"):
        parse_orientations("0")


def test_cross_section_equals_the_slice_of_the_box(tmp_path):
    model = hx.StewartPlatform.paper_type1()
    ev = evaluate(model, COARSE)
    z = ev.centroid_z()
    section = cross_section(model, COARSE, "z", z)
    k = int(round((z - ev.result.origin[2]) / COARSE.step))
    np.testing.assert_array_equal(section.limit, ev.result.limit[:, :, k])
    np.testing.assert_allclose(section.kappa, ev.result.condition_number[:, :, k])
    assert section.u.shape == (section.kappa.shape[0],) and section.v.shape == (section.kappa.shape[1],)
    assert section.area == pytest.approx(section.inside.sum() * 16.0)
    vertical = cross_section(model, COARSE, "x", 0.0)
    assert (vertical.u_name, vertical.v_name) == ("y", "z") and vertical.inside.any()
    path = tmp_path / "map.png"
    plot_section(section, path)
    assert path.stat().st_size > 1000


def test_cli_evaluate_json_and_plot(tmp_path, capsys):
    out, png = tmp_path / "out.json", tmp_path / "map.png"
    code = main(["evaluate", "paper-type2", "--step", "4", "--orientations", "2x8", "--map", "z=70",
                 "--json", str(out), "--plot", str(png), "--quiet"])
    assert code == 0
    text = capsys.readouterr().out
    assert "working-area volume" in text and "map z = 70" in text
    data = json.loads(out.read_text())
    assert data["summary"]["orientations"] == 17
    assert data["summary"]["volume"] == data["summary"]["points"] * 64.0
    assert data["map"]["axis"] == "z" and len(data["map"]["kappa"]) == len(data["map"]["u"])
    assert png.stat().st_size > 1000


def test_cli_evaluate_geometry_file_and_overrides(tmp_path, capsys):
    from hexapod.geometry_io import preset, save_geometry

    path = tmp_path / "g.toml"
    save_geometry(preset("paper-type1"), path)
    assert main(["evaluate", str(path), "--step", "5", "--orientations", "9", "--no-spin",
                 "--strut-diameter", "0", "--quiet"]) == 0
    assert "9 tool axes per point" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["--step", "-1"], "step must be finite and > 0"),
    (["--cone-deg", "95"], "cone_half_angle"),
    (["--map", "q=1"], "argument --map: must look like"),
])
def test_cli_errors_are_clear(capsys, argv, message):
    assert main(["evaluate", "paper-type1", "--quiet", "--step", "6"] + argv) == 2
    assert message in capsys.readouterr().err


def test_cli_unknown_geometry(capsys):
    assert main(["evaluate", "no-such-thing", "--quiet"]) == 2
    assert "neither a preset" in capsys.readouterr().err


def test_study_renders_the_tables(tmp_path):
    from hexapod.studies.evaluation_study import render_markdown, run_study

    step = work_size(8.0, 16.0)
    results = run_study(step=step, map_step=step, out=tmp_path, log=open("/dev/null", "w"))
    text = render_markdown(results)
    assert "| volume | 16919 |" in text and "| κ | 1.835 |" in text
    assert "no spin search" in text and "raw Jacobian" in text
    assert (tmp_path / "fig5_paper-type1.png").exists()
    assert math.isfinite(results["presets"]["paper-type2"]["default"]["volume"])


def test_cli_progress_goes_to_stderr(capsys):
    assert main(["evaluate", "paper-type1", "--step", "6", "--orientations", "5"]) == 0
    err = capsys.readouterr().err
    assert "working area" in err and "100%" in err
