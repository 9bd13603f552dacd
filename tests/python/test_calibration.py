"""What the Python layer adds to calibration: the result object, options by keyword, measurement
CSV files, the calibrated TOML, the two CLI commands and the plot. The numerics are tested in C++
(tests/cpp/test_calibration.cpp); here one synthetic machine checks the plumbing end to end."""
import numpy as np
import tomllib
import pytest

import hexapod as hx
from hexapod import geometry_io
from hexapod.calibration import (MeasurementFileError, calibrated_geometry, plot_residuals, read_measurements,
                                 write_measurements)
from hexapod.cli import main

NOISE = 0.005


@pytest.fixture(scope="module")
def machine():
    """The paper's type 1 with every joint and sensor moved by N(0, 0.3^2), and 60 noisy measurements."""
    rng = np.random.default_rng(7)
    nominal = hx.StewartPlatform.paper_type1()
    true_model = hx.StewartPlatform(nominal.base_anchors + rng.normal(0, 0.3, (6, 3)),
                                    nominal.platform_anchors + rng.normal(0, 0.3, (6, 3)),
                                    min_length=nominal.min_length, max_length=nominal.max_length)
    true_model = true_model.with_length_offsets(rng.normal(0, 0.3, 6))
    poses = hx.calibration_candidates(nominal, count=60, seed=11)
    lengths = true_model.inverse_kinematics(poses) + rng.normal(0, NOISE, (60, 6))
    return nominal, true_model, poses, lengths


def test_calibrate_returns_the_documented_result(machine):
    nominal, truth, poses, lengths = machine
    r = hx.calibrate(nominal, poses, lengths)
    assert isinstance(r, hx.CalibrationResult) and r.solved and r.status == hx.CalibrationStatus.OK
    assert isinstance(r.model, hx.StewartPlatform)
    assert r.parameters.shape == r.std.shape == (42,) and len(r.parameter_names) == 42
    assert r.singular_values.shape == (42,) and np.all(np.diff(r.singular_values) <= 0)
    assert r.rms_before > 10 * NOISE and r.rms_after == pytest.approx(NOISE, rel=0.2)
    assert r.residuals_after.shape == (60, 6) and len(r.worst_poses) == 5
    fresh = hx.calibration_candidates(nominal, count=50, seed=99)
    error = r.model.inverse_kinematics(fresh) - truth.inverse_kinematics(fresh)
    assert np.sqrt(np.mean(error ** 2)) < NOISE
    assert "RMS residual" in r.table() and "length_offsets[5]" in r.parameter_table()


def test_guideway_calibration_returns_a_guideway_model():
    nominal = hx.GuidewayHexapod.paper_type2()
    true_model = nominal.with_length_offsets([0.3, -0.2, 0.1, 0.0, 0.25, -0.1])
    poses = hx.calibration_candidates(nominal, count=40, seed=3)
    r = hx.calibrate(nominal, poses, true_model.inverse_kinematics(poses),
                     free_parameters=["length_offsets", "platform_anchors"])
    assert r.solved and isinstance(r.model, hx.GuidewayHexapod)
    assert np.allclose(r.model.length_offsets, true_model.length_offsets, atol=1e-9)


def test_options_by_keyword_and_their_errors(machine):
    nominal, _, poses, lengths = machine
    r = hx.calibrate(nominal, poses, lengths, free_parameters="length_offsets", loss="huber")
    assert r.parameter_names == [f"length_offsets[{i}]" for i in range(6)]
    with pytest.raises(hx.HexapodError, match="residual must be one of"):
        hx.calibrate(nominal, poses, lengths, residual="legs")
    with pytest.raises(hx.HexapodError, match="position_noise"):
        hx.calibrate(nominal, poses, lengths, residual="poses")
    with pytest.raises(hx.HexapodError, match="lengths: expected shape"):
        hx.calibrate(nominal, poses, lengths[:, :5])
    with pytest.raises(hx.HexapodError, match="differ in number"):
        hx.calibrate(nominal, poses, lengths[:-1])
    bad = poses.copy()
    bad[3, 0, 0] = 2.0
    with pytest.raises(hx.HexapodError, match=r"poses\[3\]"):
        hx.calibrate(nominal, bad, lengths)


def test_rank_deficient_is_reported(machine):
    nominal, _, poses, lengths = machine
    flat = poses.copy()
    flat[:, :3, :3] = np.eye(3)  # translations only
    r = hx.calibrate(nominal, flat, lengths)
    assert not r.solved and r.status == hx.CalibrationStatus.RANK_DEFICIENT
    assert "not solved" in r.message and len(r.unidentifiable) == 18
    assert np.array_equal(r.parameters, r.nominal_parameters)


@pytest.mark.parametrize("form", ["xyz_rpy", "matrix"])
def test_measurement_files_round_trip(tmp_path, machine, form):
    _, _, poses, lengths = machine
    path = tmp_path / "m.csv"
    write_measurements(path, poses, lengths, form=form)
    P, q = read_measurements(path)
    assert np.allclose(P, poses, atol=1e-12) and np.array_equal(q, lengths)


def test_measurement_file_in_degrees_with_spaces(tmp_path):
    path = tmp_path / "m.csv"
    path.write_text("# a comment\nx y z roll_deg pitch_deg yaw_deg q1 q2 q3 q4 q5 q6\n"
                    "0 0 60 0 0 90 60 61 62 63 64 65\n")
    P, q = read_measurements(path)
    assert np.allclose(P[0], hx.pose_from_xyz_rpy([0, 0, 60, 0, 0, np.pi / 2]))
    assert q.tolist() == [[60, 61, 62, 63, 64, 65]]


@pytest.mark.parametrize("text, message", [
    ("", "no header"),
    ("x,y,z,q1,q2,q3,q4,q5,q6\n", "the header needs"),
    ("x,y,z,roll,pitch,yaw,q1,q2,q3,q4,q5\n", "lacks q6"),
    ("x,y,z,roll,pitch,yaw,q1,q2,q3,q4,q5,q6\n", "no measurement rows"),
    ("x,y,z,roll,pitch,yaw,q1,q2,q3,q4,q5,q6\n1,2,3,0,0,0,1,1,1,1,1\n", ":2: expected 12 columns"),
    ("x,y,z,roll,pitch,yaw,q1,q2,q3,q4,q5,q6\n1,2,3,0,0,0,1,1,1,1,1,abc\n", ":2: not a number"),
    ("x,y,z,roll,pitch,yaw,q1,q2,q3,q4,q5,q6\n1,2,3,0,0,0,1,1,1,1,1,nan\n", ":2: non-finite"),
])
def test_bad_measurement_files_name_the_line(tmp_path, text, message):
    path = tmp_path / "m.csv"
    path.write_text(text)
    with pytest.raises(MeasurementFileError, match=message):
        read_measurements(path)


def test_sensor_offsets_round_trip_through_toml(tmp_path, machine):
    nominal, truth, _, _ = machine
    spec = calibrated_geometry(geometry_io.preset("paper-type1"), truth)
    path = tmp_path / "cal.toml"
    geometry_io.save_geometry(spec, path)
    assert "[sensors]" in path.read_text()
    model = geometry_io.load_geometry(path).build()
    assert np.array_equal(model.length_offsets, truth.length_offsets)
    T = nominal.home_pose()
    assert np.array_equal(model.inverse_kinematics(T), truth.inverse_kinematics(T))
    bad = tmp_path / "bad.toml"
    bad.write_text(path.read_text().replace("[sensors]", "[sensors]\nzero = 1"))
    with pytest.raises(geometry_io.GeometryFileError, match="sensors: unknown field 'zero'"):
        geometry_io.load_geometry(bad)


def test_cli_calibrate_writes_the_model_and_the_plot(tmp_path, machine, capsys):
    _, truth, poses, lengths = machine
    write_measurements(tmp_path / "m.csv", poses, lengths)
    out, plot = tmp_path / "cal.toml", tmp_path / "res.png"
    assert main(["calibrate", "paper-type1", str(tmp_path / "m.csv"), "--out", str(out), "--plot", str(plot)]) == 0
    text = capsys.readouterr().out
    assert "before" in text and "after" in text and "RMS residual" in text
    assert plot.stat().st_size > 1000
    assert main(["calibrate", "paper-type1", str(tmp_path / "m.csv"), "--fix", "platform_anchors[0]"]) == 0
    assert "39 free parameters" in capsys.readouterr().out
    model = geometry_io.load_geometry(out).build()
    assert np.max(np.abs(model.length_offsets - truth.length_offsets)) < 0.3
    # Translations only: reported, exit code 3, nothing written.
    flat = poses.copy()
    flat[:, :3, :3] = np.eye(3)
    write_measurements(tmp_path / "flat.csv", flat, lengths)
    out.unlink()
    assert main(["calibrate", "paper-type1", str(tmp_path / "flat.csv"), "--out", str(out)]) == 3
    assert "not solved" in capsys.readouterr().err and not out.exists()


def test_cli_calibration_poses(tmp_path, capsys):
    out = tmp_path / "poses.csv"
    assert main(["calibration-poses", "paper-type1", "-k", "12", "--candidates", "150", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "observability index" in text and "identifiable: yes" in text
    P, q = read_measurements(out)
    assert P.shape == (12, 4, 4) and q.shape == (12, 6)
    assert main(["calibration-poses", "paper-type2", "-k", "8", "--candidates", "100"]) == 0


def test_cli_calibration_poses_writes_its_file_before_the_table(tmp_path, capsys, monkeypatch):
    """`hexapod calibration-poses ... --out F | head -1`: the pipe closes while the table prints; the
    file is written before the first line, so it is there and whole (exit 141, as for SIGPIPE)."""
    from hexapod.cli import _common

    def closed_pipe(text, data_on_stdout=False):
        raise BrokenPipeError

    monkeypatch.setattr(_common, "result", closed_pipe)
    out = tmp_path / "poses.csv"
    assert main(["calibration-poses", "paper-type1", "-k", "8", "--candidates", "100", "--out", str(out)]) == 141
    P, q = read_measurements(out)
    assert P.shape == (8, 4, 4) and q.shape == (8, 6)


def test_plot_returns_a_figure(machine):
    nominal, _, poses, lengths = machine
    fig = plot_residuals(hx.calibrate(nominal, poses, lengths, free_parameters=["length_offsets"]))
    assert len(fig.axes) == 2


def test_cli_calibration_commands_follow_the_cli_conventions(tmp_path, machine, capsys):
    """'-' is stdout (the data alone on stdout, the table on stderr); outputs and inputs are checked
    before any work; --quiet keeps only the results."""
    _, truth, poses, lengths = machine
    write_measurements(tmp_path / "m.csv", poses, lengths)
    assert main(["calibrate", "paper-type1", str(tmp_path / "m.csv"), "--out", "-", "-q"]) == 0
    captured = capsys.readouterr()
    model = geometry_io.parse_geometry(tomllib.loads(captured.out)).build()
    assert np.max(np.abs(model.length_offsets - truth.length_offsets)) < 0.3
    assert "RMS residual" in captured.err
    assert main(["calibrate", "paper-type1", str(tmp_path / "missing.csv")]) == 1
    assert "no such file" in capsys.readouterr().err
    assert main(["calibrate", "paper-type1", str(tmp_path / "m.csv"), "--out", str(tmp_path / "no" / "x.toml")]) == 1
    assert "does not exist" in capsys.readouterr().err
    assert main(["calibration-poses", "paper-type1", "-k", "8", "--candidates", "100", "--out", "-"]) == 0
    captured = capsys.readouterr()
    assert captured.out.startswith("# hexapod calibration measurements") and "observability index" in captured.err
    assert main(["calibration-poses", "paper-type1", "-k", "0"]) == 2


def test_calibration_result_pickles_and_copies(machine):
    """hexapod.CalibrationResult (a frozen dataclass of the model, arrays and the native enum) and
    its C++ face round-trip through pickle with every field, arrays bit for bit."""
    import copy
    import dataclasses
    import pickle

    nominal, _, poses, lengths = machine
    r = hx.calibrate(nominal, poses[:20], lengths[:20], free_parameters="length_offsets", loss="cauchy")
    for clone in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        assert type(clone) is hx.CalibrationResult and clone.status is r.status
        for f in dataclasses.fields(r):
            a, b = getattr(r, f.name), getattr(clone, f.name)
            if isinstance(a, np.ndarray):
                assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes(), f.name
            elif f.name == "model":
                assert np.array_equal(a.inverse_kinematics(poses), b.inverse_kinematics(poses))
                assert np.array_equal(a.length_offsets, b.length_offsets)
            else:
                assert a == b, f.name
        assert repr(clone) == repr(r)
