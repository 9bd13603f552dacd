"""What the Python layer adds for forward kinematics: types, shapes, errors, batch, CLI."""

import numpy as np
import pytest

import hexapod as hx


@pytest.fixture
def industrial():
    return hx.preset("industrial")


def test_solve_round_trip(industrial):
    T = hx.pose_from_xyz_rpy([0.05, -0.03, 0.55, 0.1, -0.05, 0.2])
    q = industrial.inverse_kinematics(T)
    fk = hx.ForwardKinematics(industrial)
    r = fk.solve(q, industrial.home_pose())
    assert r.status == hx.Status.OK
    assert r.pose.shape == (4, 4)
    assert np.abs(r.pose - T).max() < 1e-12
    assert r.iterations >= 1 and r.evaluations >= r.iterations
    assert r.sigma_min > 0
    same = hx.forward_kinematics(industrial, q, industrial.home_pose())
    assert np.abs(same.pose - T).max() < 1e-12


def test_every_formulation_and_algorithm_is_reachable(industrial):
    fk = hx.ForwardKinematics(industrial)
    T = hx.pose_from_xyz_rpy([0.01, 0.0, 0.5, 0.0, 0.01, 0.0])
    q = industrial.inverse_kinematics(T)
    for f in hx.Formulation.__members__.values():
        for a in hx.Algorithm.__members__.values():
            o = hx.FkOptions(formulation=f, algorithm=a, max_iterations=2000, residual_tolerance=1e-10)
            r = fk.solve(q, industrial.home_pose(), o)
            assert r.status == hx.Status.OK, (str(f), str(a))


def test_batch_shapes_and_warm_start(industrial):
    fk = hx.ForwardKinematics(industrial)
    rng = np.random.default_rng(0)
    X = np.column_stack([rng.uniform(-0.05, 0.05, (50, 2)), 0.5 + rng.uniform(-0.05, 0.05, 50),
                         rng.uniform(-0.1, 0.1, (50, 3))])
    T = np.array([hx.pose_from_xyz_rpy(x) for x in X])
    q = industrial.inverse_kinematics(T)
    out = fk.solve_batch(q, industrial.home_pose())
    assert out["poses"].shape == (50, 4, 4)
    assert out["status"].shape == (50,) and (out["status"] == 0).all()
    assert np.abs(out["poses"] - T).max() < 1e-11
    assert (out["time_ns"] > 0).all()
    warm = fk.solve_batch(q, industrial.home_pose(), warm_start=True)
    assert (warm["status"] == 0).all()
    per_row = fk.solve_batch(q, T)  # one guess per row
    assert (per_row["iterations"] <= 1).all()


def test_bad_input(industrial):
    fk = hx.ForwardKinematics(industrial)
    home = industrial.home_pose()
    q = industrial.inverse_kinematics(home)
    bad = q.copy()
    bad[0] = np.nan
    assert fk.solve(bad, home).status == hx.Status.INVALID_INPUT
    bad[0] = 2.0
    assert fk.solve(bad, home).status == hx.Status.UNREACHABLE
    with pytest.raises(hx.HexapodError, match="lengths"):
        fk.solve(q[:5], home)
    with pytest.raises(hx.HexapodError, match="initial_guesses"):
        fk.solve_batch(np.tile(q, (3, 1)), np.stack([home, home]))
    with pytest.raises(hx.HexapodError, match="max_iterations"):
        hx.FkOptions(max_iterations=0)


def test_guideway_fk():
    g = hx.preset("paper-type2")
    fk = hx.GuidewayForwardKinematics(g)
    T = hx.pose_from_xyz_rpy(hx.xyz_rpy_from_pose(g.home_pose()) + np.array([1.0, -2.0, 1.5, 0.05, 0.02, -0.1]))
    s = g.inverse_kinematics(T)
    r = fk.solve(s, g.home_pose())
    assert r.status == hx.Status.OK
    assert np.abs(r.pose - T).max() < 1e-10


@pytest.mark.skipif(not hasattr(hx, "NloptAlgorithm"), reason="built without NLopt")
def test_nlopt_batch(industrial):
    fk = hx.ForwardKinematics(industrial)
    q = industrial.inverse_kinematics(hx.pose_from_xyz_rpy([0.01, 0, 0.5, 0, 0, 0.01]))
    out = hx.solve_nlopt_batch(fk, q[None, :], industrial.home_pose(), hx.NloptAlgorithm.BOBYQA,
                               hx.FkOptions(residual_tolerance=1e-10))
    assert out["status"][0] == 0


def test_fk_study_cli(tmp_path):
    from hexapod.cli import main

    assert main(["fk-study", "--poses", "3", "--no-nlopt", "--no-plot", "--max-evaluations", "2000",
                 "--out", str(tmp_path)]) == 0
    text = (tmp_path / "fk_study.md").read_text()
    assert "length_so3" in text and "newton_raphson" in text
    assert (tmp_path / "fk_study.csv").read_text().count("\n") == 1 + 4 * 6 * 4
