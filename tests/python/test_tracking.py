"""What the Python layer adds to tracking: the bindings' shapes and errors, the study runner, the CLI."""

import numpy as np
import pytest

import hexapod as hx
from hexapod import _core
from hexapod.cli import main
from hexapod.studies.tracking import Variant, run_study, trajectory_poses, window_max


def test_trajectory_shapes_and_degrees():
    poses = _core.sample_paper_trajectory("B", 1e-3, 0.1)
    assert poses.shape == (101, 4, 4)
    x = _core.paper_trajectory_xyz_rpy_deg("B", 1.0)
    assert x[3] == pytest.approx(55 * np.sin(1.8))
    assert np.allclose(hx.xyz_rpy_from_pose(_core.paper_trajectory("B", 1.0))[3], np.radians(x[3]))
    with pytest.raises(hx.HexapodError, match="'A' or 'B'"):
        _core.paper_trajectory("C", 0.0)


def test_tracker_update_and_bad_input():
    s = _core.division_point_hexapod()
    poses = _core.sample_paper_trajectory("A", 1e-3, 0.05)
    tracker = _core.StewartTracker(s, poses[0])
    for T in poses[1:]:
        r = tracker.update(s.inverse_kinematics(T))
        assert r.status == _core.TrackStatus.OK
        assert r.pose.shape == (4, 4)
    assert np.allclose(tracker.pose, poses[-1], atol=1e-12)
    assert tracker.update([np.nan] * 6).status == _core.TrackStatus.INVALID_INPUT
    with pytest.raises(hx.HexapodError):
        tracker.update([1.0, 2.0])
    o = _core.TrackerOptions()
    o.max_solves = 0
    with pytest.raises(hx.HexapodError, match="max_solves"):
        _core.StewartTracker(s, poses[0], o)


def test_study_on_user_trajectory_and_window_max():
    s = _core.division_point_hexapod()
    start = _core.paper_trajectory("A", 0.0)

    def circle(t):
        return hx.retract(start, [0.1 * np.sin(t), 0.1 * np.cos(t) - 0.1, 0, 0, 0, 0.05 * t])

    results = run_study(circle, s, [Variant("q", _core.Predictor.QUADRATIC, True)], duration=0.5)
    assert results[0]["window_max"].shape == (5, 6)
    assert results[0]["stayed_on_branch"] and results[0]["max_error"] < 1e-11
    assert trajectory_poses(np.stack([start, start])).shape == (2, 4, 4)
    assert window_max(np.ones((250, 6))).shape == (2, 6)


def test_cli_track_tables(tmp_path, capsys):
    assert main(["track", "A", "--duration", "0.3", "--no-plots", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "Movement A" in out and "quadratic (ours), guarded" in out
    assert (tmp_path / "results.md").exists()
    assert main(["track", "C", "--no-plots", "--out", str(tmp_path)]) == 2


def test_cli_track_user_poses(tmp_path, capsys):
    poses = _core.sample_paper_trajectory("A", 1e-3, 0.2)
    np.save(tmp_path / "p.npy", poses)
    assert main(["track", "--poses", str(tmp_path / "p.npy"), "--no-plots", "--out", str(tmp_path)]) == 0
    assert "User trajectory" in capsys.readouterr().out
