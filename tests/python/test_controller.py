"""Controller features from Python (docs/controller.md): result shapes and fields, errors, the CLI.
The certification itself is tested in C++ (tests/cpp/test_move_validation.cpp)."""

import json
import math

import numpy as np
import pytest

import hexapod as hx
from hexapod.cli import main


@pytest.fixture(scope="module")
def stewart():
    return hx.preset("paper-type1")


def moved(T, dx=0.0, dy=0.0, dz=0.0):
    out = np.array(T, dtype=float)
    out[:3, 3] += (dx, dy, dz)
    return out


def test_validate_move_fields(stewart):
    home = stewart.home_pose()
    ok = hx.validate_move(stewart, home, moved(home, dx=5.0))
    assert ok.feasible and bool(ok)
    assert math.isnan(ok.first_violation) and ok.leg == -1 and ok.reason == hx.MoveLimit.NONE
    bad = hx.validate_move(stewart, home, moved(home, dx=40.0))
    assert not bad.feasible
    assert 0.0 < bad.first_violation < 1.0
    assert 0 <= bad.leg < 6
    assert bad.reason == hx.MoveLimit.MAX_STROKE and bad.reason.label == "max_stroke"
    assert "max_stroke of leg" in bad.message
    # The pose at the violation is outside the stroke, just before it inside (independent check).
    s = bad.first_violation
    assert not stewart.reachable(moved(home, dx=40.0 * s))
    assert stewart.reachable(moved(home, dx=40.0 * (s - 1e-7)))


def test_validate_move_pivot_and_options(stewart):
    home = stewart.home_pose()
    turned = home.copy()
    turned[:3, :3] = hx.pose_from_xyz_rpy([0, 0, 0, 0, 0, 0.2])[:3, :3]
    assert hx.validate_move(stewart, home, turned, pivot=[5.0, 0.0, 0.0]).status == hx.Status.OK
    box = hx.validate_move(stewart, home, moved(home, dz=10.0), workspace_max=[1e9, 1e9, home[2, 3] + 1.0])
    assert box.reason == hx.MoveLimit.WORKSPACE and box.leg == 2
    sigma = hx.validate_move(stewart, home, home, min_sigma=10.0)
    assert sigma.reason == hx.MoveLimit.SIGMA_MIN and sigma.first_violation == 0.0
    capped = hx.validate_move(hx.preset("paper-type2"), hx.preset("paper-type2").home_pose(),
                              moved(hx.preset("paper-type2").home_pose(), dx=60.0), max_evaluations=2)
    assert capped.status == hx.Status.MAX_ITERATIONS and capped.reason == hx.MoveLimit.UNDECIDED and not capped.feasible


@pytest.mark.parametrize("kwargs, message", [
    ({"pivot": [0, 0]}, "pivot"),
    ({"pivot": [0, 0, np.nan]}, "pivot"),
    ({"pivot": [0, 8.5e297, 0]}, "pivot"),
    ({"min_sigma": -1.0}, "min_sigma"),
    ({"tolerance": 0.0}, "tolerance"),
    ({"max_evaluations": 1}, "max_evaluations"),
    ({"workspace_min": [1, 1, 1], "workspace_max": [0, 0, 0]}, "workspace_min"),
])
def test_validate_move_bad_options(stewart, kwargs, message):
    home = stewart.home_pose()
    with pytest.raises(hx.HexapodError, match=message):
        hx.validate_move(stewart, home, home, **kwargs)


def test_validate_move_bad_arguments(stewart):
    home = stewart.home_pose()
    with pytest.raises(TypeError):
        hx.validate_move("not a model", home, home)
    with pytest.raises(hx.HexapodError, match="T_to"):
        hx.validate_move(stewart, home, np.full((4, 4), np.nan))


def test_axis_limits_shape_and_meaning(stewart):
    home = stewart.home_pose()
    limits = hx.axis_limits(stewart, home)
    assert limits.shape == (6, 2)
    assert np.all(limits[:, 0] < 0) and np.all(limits[:, 1] > 0)
    # x end: the stroke is met exactly there.
    q = stewart.inverse_kinematics(moved(home, dx=limits[0, 1]))
    assert min(abs(q.max() - stewart.max_length), abs(q.min() - stewart.min_length)) < 1e-9
    detail = hx.axis_limits_result(stewart, home, pivot=[0, 0, 10])
    assert detail.limits.shape == (6, 2) and len(detail.reason) == 6 and len(detail.leg) == 6
    low = moved(home, dz=-home[2, 3] + 1.0)
    with pytest.raises(hx.HexapodError, match="violates min_stroke"):
        hx.axis_limits(stewart, low)
    assert hx.axis_limits_result(stewart, low).status == hx.Status.UNREACHABLE
    guideway = hx.preset("paper-type2")
    assert hx.axis_limits(guideway, guideway.home_pose()).shape == (6, 2)


def test_frames_round_trip_and_displace(stewart):
    user = hx.pose_from_xyz_rpy([1.0, 2.0, 3.0, 0.0, 0.0, np.pi / 2])
    tool = hx.pose_from_xyz_rpy([0.0, 0.0, 5.0, 0.0, 0.0, 0.0])
    frames = hx.Frames(T_base_user=user, T_platform_tool=tool, pivot=[1.0, 0.0, 0.0])
    platform = frames.platform_from_user_tool(np.eye(4))
    np.testing.assert_allclose(platform[:3, 3], [1.0, 2.0, -2.0], atol=1e-14)
    np.testing.assert_allclose(frames.user_tool_from_platform(platform), np.eye(4), atol=1e-14)
    np.testing.assert_allclose(frames.pivot_in_base(platform), [1.0, 3.0, 3.0], atol=1e-14)
    turned = frames.displace(platform, hx.pose_from_xyz_rpy([0, 0, 0, 0.3, 0, 0]), frame="tool")
    np.testing.assert_allclose(frames.pivot_in_base(turned), frames.pivot_in_base(platform), atol=1e-14)
    frames.pivot = [0.0, 0.0, 0.0]  # the pivot can change at run time
    np.testing.assert_allclose(frames.pivot_in_platform(), [0.0, 0.0, 5.0])
    with pytest.raises(hx.HexapodError, match="frame"):
        frames.displace(platform, np.eye(4), frame="world")
    twist = frames.platform_twist(platform, [0, 0, 0, 0, 0, 1.0], frame="user")
    assert twist.shape == (6,)
    assert frames.platform_wrench(platform, [1.0, 0, 0, 0, 0, 0], frame="base").shape == (6,)


def test_velocities_and_forces(stewart):
    home = stewart.home_pose()
    twist = np.array([0.1, 0.0, 0.2, 0.0, 0.01, 0.0])
    rates = hx.leg_rates_from_twist(stewart, home, twist)
    np.testing.assert_allclose(hx.twist_from_leg_rates(stewart, home, rates), twist, atol=1e-12)
    wrench = np.array([0.0, 0.0, 100.0, 0.0, 0.0, 0.0])
    forces = hx.leg_forces_from_wrench(stewart, home, wrench)
    np.testing.assert_allclose(hx.wrench_from_leg_forces(stewart, home, forces), wrench, atol=1e-9)
    np.testing.assert_allclose(forces, forces[0])  # symmetric design, symmetric load
    with pytest.raises(hx.HexapodError, match="twist"):
        hx.leg_rates_from_twist(stewart, home, [0, 0, 0])
    poses = np.array([moved(home, dz=0.1 * k) for k in range(11)])
    peaks = hx.trajectory_peaks(stewart, poses, 0.01 * np.arange(11), wrench=wrench)
    assert peaks.speed_leg >= 0 and 0 < peaks.peak_speed <= 10.0 + 1e-9
    assert peaks.peak_force > 0
    result = hx.validate_trajectory(stewart, poses, 0.01 * np.arange(11), max_leg_speed=1.0)
    assert result.reason == hx.MoveLimit.LEG_SPEED and result.first_violation == 0.0
    with pytest.raises(hx.HexapodError, match="times"):
        hx.validate_trajectory(stewart, poses, np.zeros(11))
    with pytest.raises(hx.HexapodError, match="times"):
        hx.trajectory_peaks(stewart, poses, np.arange(3.0))


def test_move_margins(stewart):
    home = stewart.home_pose()
    margins = hx.move_margins(stewart, home, moved(home, dx=40.0), np.linspace(0, 1, 11))
    assert set(margins) == {"stroke", "joint", "collision", "sigma", "workspace"}
    assert margins["stroke"].shape == (11,)
    assert margins["stroke"][0] > 0 > margins["stroke"][-1]
    assert np.all(np.isinf(margins["joint"]))  # the paper's platform has no cone limits


def test_cli_check_move(capsys):
    assert main(["check-move", "paper-type1", "--from", "0", "0", "60", "0", "0", "0", "--to", "4", "0", "60", "0", "0", "10"]) == 0
    assert "feasible" in capsys.readouterr().out
    assert main(["check-move", "paper-type1", "--from", "0", "0", "60", "0", "0", "0", "--to", "40", "0", "60", "0", "0", "0",
                 "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["feasible"] is False and out["reason"] == "max_stroke" and 0 <= out["leg"] < 6
    assert main(["check-move", "paper-type2", "--from", "0", "0", "60", "0", "0", "0", "--to", "0", "0", "60", "0", "0", "5",
                 "--pivot", "0", "0", "10"]) in (0, 1)


def test_cli_limits(capsys):
    assert main(["limits", "paper-type1", "--pose", "0", "0", "60", "0", "0", "0", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["limits"]
    assert [r["axis"] for r in rows] == ["x", "y", "z", "rx", "ry", "rz"]
    assert all(r["min"] < 0 < r["max"] for r in rows)
    assert main(["limits", "paper-type2", "--pose", "0", "0", "60", "0", "0", "0"]) == 0
    assert "stopped by" in capsys.readouterr().out


@pytest.mark.parametrize("argv", [
    ["check-move", "paper-type1", "--from", "0", "0"],
    ["check-move", "paper-type1", "--from", "0", "0", "nan", "0", "0", "0", "--to", "0", "0", "60", "0", "0", "0"],
    ["check-move", "no-such-geometry", "--from", "0", "0", "60", "0", "0", "0", "--to", "0", "0", "60", "0", "0", "0"],
    ["limits", "paper-type1", "--pose", "0", "0", "1", "0", "0", "0"],
    ["limits", "paper-type1"],
])
def test_cli_errors_are_one_line(argv, capsys):
    with pytest.raises(SystemExit) as exit_info:
        code = main(argv)
        raise SystemExit(code)
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "error" in err and "Traceback" not in err


def test_docs_figure(tmp_path):
    pytest.importorskip("matplotlib")
    from hexapod.controller_plot import controller_figure

    path = controller_figure(tmp_path / "controller.png")
    assert path.stat().st_size > 10_000


def test_frames_batches_feed_ik_and_fk(stewart):
    frames = hx.Frames(T_base_user=hx.pose_from_xyz_rpy([0.0, 0.0, 60.0, 0.0, 0.0, 0.2]),
                       T_platform_tool=hx.pose_from_xyz_rpy([0.0, 0.0, 4.0, 0.0, 0.0, 0.0]))
    targets = np.array([hx.pose_from_xyz_rpy([0.5 * k, 0.0, 0.0, 0.0, 0.01 * k, 0.0]) for k in range(5)])
    platform = frames.platform_from_user_tool(targets)          # (5, 4, 4)
    assert platform.shape == (5, 4, 4)
    lengths = stewart.inverse_kinematics(platform)              # IK of tool poses given in the user frame
    back = frames.user_tool_from_platform(platform)
    np.testing.assert_allclose(back, targets, atol=1e-12)
    fk = hx.forward_kinematics(stewart, lengths[3], platform[2])
    np.testing.assert_allclose(frames.user_tool_from_platform(fk.pose), targets[3], atol=1e-9)


def test_inverse_maps_raise_at_a_singular_pose(stewart):
    T = stewart.home_pose()
    T[:3, :3] = hx.pose_from_xyz_rpy([0, 0, 0, 0, 0, np.pi / 2])[:3, :3]  # the 3-3 platform's classic singularity
    with pytest.raises(hx.HexapodError, match="twist_from_leg_rates: singular_jacobian at this pose"):
        hx.twist_from_leg_rates(stewart, T, np.ones(6))
    with pytest.raises(hx.HexapodError, match="leg_forces_from_wrench: singular_jacobian"):
        hx.leg_forces_from_wrench(stewart, T, np.ones(6))
