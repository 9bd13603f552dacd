"""FK solve_batch in SIMD lanes (lanes=True, the default) against the scalar loop (lanes=False): the
same arrays, bit for bit, with one guess or one per row, across chunk boundaries, for rows that
converge, fail, are NaN or unreachable; warm_start and other options take the scalar loop."""

import numpy as np
import pytest

import hexapod as hx

FIELDS = ("poses", "status", "iterations", "evaluations", "residual_norm", "sigma_min")


@pytest.fixture
def rows():
    model = hx.preset("paper-type1")
    rng = np.random.default_rng(15)
    home = model.home_pose()
    n = 600  # more than two chunks of 256 rows
    X = np.column_stack([rng.uniform(-10, 10, (n, 2)), home[2, 3] + rng.uniform(-8, 8, n),
                         rng.uniform(-0.4, 0.4, (n, 3))])
    T = np.array([hx.pose_from_xyz_rpy(x) for x in X])
    q = model.inverse_kinematics(T)
    q[5::50, 2] = np.nan                     # NaN rows
    q[7::50] *= 1.7                          # unreachable rows
    q[9::50] = rng.uniform(np.nanmin(q), np.nanmax(q), (len(q[9::50]), 6))  # random lengths
    return model, q, T


def assert_same(a, b):
    for f in FIELDS:
        np.testing.assert_array_equal(a[f], b[f], err_msg=f)  # NaN == NaN here, every bit else


@pytest.mark.parametrize("options", [None, hx.FkOptions(compute_sigma_min=False), hx.FkOptions(max_iterations=3),
                                     hx.FkOptions(check_stroke=False, near_singular_sigma=0.5)])
def test_lanes_match_the_scalar_loop(rows, options):
    model, q, T = rows
    fk = hx.ForwardKinematics(model)
    for guesses in (model.home_pose(), np.roll(T, 1, axis=0)):
        lanes = fk.solve_batch(q, guesses, options)
        assert_same(lanes, fk.solve_batch(q, guesses, options, lanes=False))
        assert (lanes["time_ns"] > 0).all()
    if options is None:  # the rows reach answers, NaN rows and unreachable rows
        assert {int(s) for s in lanes["status"]} >= {0, -1, -2}


def test_other_options_and_warm_start_take_the_scalar_loop(rows):
    model, q, T = rows
    fk = hx.ForwardKinematics(model)
    rpy = hx.FkOptions(formulation=hx.Formulation.SQUARED_RPY)
    assert_same(fk.solve_batch(q[:40], T[0], rpy), fk.solve_batch(q[:40], T[0], rpy, lanes=False))
    assert_same(fk.solve_batch(q[:40], T[0], warm_start=True), fk.solve_batch(q[:40], T[0], warm_start=True, lanes=False))


def test_lanes_errors_as_the_scalar_loop(rows):
    model, q, T = rows
    fk = hx.ForwardKinematics(model)
    bad = T[:300].copy()
    bad[270, 0, 0] = np.nan  # in the second chunk
    with pytest.raises(hx.HexapodError, match=r"initial_guesses\[270\]"):
        fk.solve_batch(q[:300], bad)
    with pytest.raises(hx.HexapodError, match="initial_guesses: expected one pose or 3 poses; got 2"):
        fk.solve_batch(q[:3], T[:2])
    empty = fk.solve_batch(np.zeros((0, 6)), model.home_pose())
    assert empty["poses"].shape == (0, 4, 4)
