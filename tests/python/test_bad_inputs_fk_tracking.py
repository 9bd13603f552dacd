"""Bad-input catalogue (docs/bad_inputs.md, "Forward kinematics and trackers (Python)"): what the
Python wrappers of both FK solvers and both trackers answer. Non-convergence and rejected
measurements are statuses; malformed arguments are HexapodError with a message naming them."""

import numpy as np
import pytest

import hexapod as hx

S = hx.StewartPlatform.paper_type1()
G = hx.GuidewayHexapod.paper_type2()
S_HOME, G_HOME = S.home_pose(), G.home_pose()
Q, SL = S.inverse_kinematics(S_HOME), G.inverse_kinematics(G_HOME)
BEYOND_Q, BEYOND_SL = Q * 10, SL + 2  # beyond the stroke / off the guideway ([0, 1])
SOLVERS = [(hx.ForwardKinematics(S), S_HOME, Q, BEYOND_Q, "lengths"),
           (hx.GuidewayForwardKinematics(G), G_HOME, SL, BEYOND_SL, "sliders")]
IDS = ["stewart", "guideway"]
NOT_A_POSE = r"not a valid pose \(non-finite entries, or a 4x4 matrix that is not rigid"


def with_nan(values):
    values = np.array(values, dtype=float)
    values[5] = np.nan
    return values


@pytest.mark.parametrize("fk,home,legs,beyond,name", SOLVERS, ids=IDS)
def test_fk_statuses_for_bad_values(fk, home, legs, beyond, name):
    assert fk.solve(with_nan(legs), home).status == hx.Status.INVALID_INPUT
    assert fk.solve(beyond, home).status == hx.Status.UNREACHABLE
    bad = hx.FkOptions()
    bad.max_iterations = 0
    assert fk.solve(legs, home, bad).status == hx.Status.INVALID_INPUT
    batch = fk.solve_batch(np.stack([legs, with_nan(legs)]), home)
    assert list(batch["status"]) == [int(hx.Status.OK), int(hx.Status.INVALID_INPUT)]


@pytest.mark.parametrize("fk,home,legs,beyond,name", SOLVERS, ids=IDS)
def test_fk_malformed_arguments_raise(fk, home, legs, beyond, name):
    with pytest.raises(hx.HexapodError, match=rf"^{name}: expected shape \(6,\), one value per leg; got \(5,\)"):
        fk.solve(legs[:5], home)
    with pytest.raises(hx.HexapodError, match=r"^initial_guess: expected shape \(4, 4\)"):
        fk.solve(legs, np.eye(3))
    with pytest.raises(hx.HexapodError, match=r"^initial_guess: " + NOT_A_POSE):
        fk.solve(legs, np.diag([1.0, 1.0, -1.0, 1.0]))
    with pytest.raises(hx.HexapodError, match=rf"^{name}: expected shape \(N, 6\); got \(3, 5\)"):
        fk.solve_batch(np.zeros((3, 5)), home)
    with pytest.raises(hx.HexapodError, match=r"^initial_guesses: expected one pose or 3 poses; got 2"):
        fk.solve_batch(np.stack([legs] * 3), np.stack([home, home]))


def test_fk_constructor_refuses_bad_options():
    bad = hx.FkOptions()
    bad.max_iterations = 0
    for make in (lambda: hx.ForwardKinematics(S, bad), lambda: hx.GuidewayForwardKinematics(G, bad)):
        with pytest.raises(hx.HexapodError, match=r"^FkOptions out of range \(.*max_iterations 0"):
            make()


TRACKERS = [(hx.StewartTracker, S, S_HOME, Q, BEYOND_Q), (hx.GuidewayTracker, G, G_HOME, SL, BEYOND_SL)]


@pytest.mark.parametrize("make,model,home,legs,beyond", TRACKERS, ids=IDS)
def test_tracker_rejects_bad_measurements_and_holds_its_pose(make, model, home, legs, beyond):
    tracker = make(model, home)
    assert tracker.update(with_nan(legs)).status == hx.TrackStatus.INVALID_INPUT
    assert tracker.update(beyond).status == hx.TrackStatus.OUT_OF_STROKE
    np.testing.assert_allclose(tracker.pose, home, atol=1e-12)  # rejected cycles hold the pose
    with pytest.raises(hx.HexapodError, match=r"^measurement: expected shape \(6,\), one value per leg; got \(3,\)"):
        tracker.update(legs[:3])


@pytest.mark.parametrize("make,model,home,legs,beyond", TRACKERS, ids=IDS)
def test_tracker_set_up_errors(make, model, home, legs, beyond):
    with pytest.raises(hx.HexapodError, match=r"^initial_pose: " + NOT_A_POSE):
        make(model, np.diag([1.0, 1.0, -1.0, 1.0]))
    tracker = make(model, home)
    with pytest.raises(hx.HexapodError, match=r"^pose: " + NOT_A_POSE):
        tracker.reset(np.full((4, 4), np.nan))
    options = hx.TrackerOptions()
    options.max_solves = 0
    with pytest.raises(hx.HexapodError, match=r"^TrackerOptions\.max_solves must be in \[1, 8\] \(got 0\)$"):
        make(model, home, options)
