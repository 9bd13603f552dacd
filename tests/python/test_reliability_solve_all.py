"""Issue 20, items 7 and 9: solve_all says why an answer is incomplete, and its work is bounded by
a budget of path-tracker steps (status MAX_ITERATIONS and report.budget_exhausted when it ends the
tracking)."""

import numpy as np
import pytest

import hexapod as hx


@pytest.fixture(scope="module")
def p():
    return hx.StewartPlatform.paper_type1()


def test_lengths_far_beyond_the_geometry_say_why_nothing_was_found(p):
    q = p.inverse_kinematics(p.home_pose())
    r = hx.solve_all(p, q * 1e6)
    assert not r.report.complete and len(r.solutions) == 0
    assert "the lengths are 1300000 times the anchors' size" in r.report.reason
    assert "real modes may be missing" in r.report.reason


def test_a_non_generic_geometry_says_so(p):
    r = hx.solve_all(p, p.inverse_kinematics(p.home_pose()))   # the 3-3 octahedral: 16 finite solutions
    assert r.status == hx.Status.OK and not r.report.complete and not r.report.budget_exhausted
    assert r.report.reason.startswith("found 16 of the 40 generic finite solutions")
    assert "non-generic geometry" in r.report.reason
    assert 0 < r.report.path_steps < 40000


def test_a_generic_complete_answer_has_no_reason():
    rng = np.random.default_rng(7)
    g = hx.StewartPlatform(rng.normal(size=(6, 3)) * 50, rng.normal(size=(6, 3)) * 25, 1.0, 1000.0)
    r = hx.solve_all(g, rng.uniform(50, 150, 6))
    assert r.report.complete and r.report.reason == "" and r.status == hx.Status.OK
    assert r.report.path_steps <= 40000


def test_the_work_budget_bounds_the_steps_and_is_reported(p):
    q = p.inverse_kinematics(p.home_pose())
    r = hx.solve_all(p, q, max_path_steps=500)
    assert r.report.path_steps <= 500
    assert r.report.budget_exhausted and r.status == hx.Status.MAX_ITERATIONS
    assert r.report.reason.startswith("the work budget ran out (max_path_steps = 500")
    [b] = hx.solve_all_batch(p, q[None], max_path_steps=500)
    assert b.report.budget_exhausted and b.report.path_steps == r.report.path_steps
    with pytest.raises(hx.HexapodError, match=r"max_path_steps must be >= 1 \(got 0\)"):
        hx.solve_all(p, q, max_path_steps=0)


def test_invalid_lengths_give_a_reason_too(p):
    r = hx.solve_all(p, [np.nan] * 6)
    assert r.status == hx.Status.INVALID_INPUT and r.report.reason == "the lengths must be finite and > 0"


def test_the_cli_prints_why_and_does_not_call_a_budget_stop_invalid_lengths(capsys):
    from hexapod.cli import main
    assert main(["solutions", "paper-type1", "--lengths", *["65e6"] * 6]) == 0
    out = capsys.readouterr().out
    assert "why: " in out and "times the anchors' size" in out
