"""The fast paths of single calls from Python (issue #15 item 5) keep the answers and errors: arrays
taken as they are, enum members from a lookup table, the per-model FK solver cache under threads,
and the C++ timing loops of bench/bench_python_calls.py."""

import threading

import numpy as np
import pytest

import hexapod as hx
from hexapod import _core


@pytest.fixture(scope="module")
def model():
    return hx.preset("industrial")


@pytest.fixture(scope="module")
def case(model):
    home = model.home_pose()
    T = hx.retract(home, np.array([0.02, -0.01, 0.03, 0.05, -0.02, 0.03]))
    return home, T, model.inverse_kinematics(T)


class SubArray(np.ndarray):
    """An ndarray subclass: converted to a base-class array, not taken as it is."""


def same_result(a, b):
    np.testing.assert_array_equal(a.pose, b.pose)
    assert (a.status, a.iterations, a.residual_norm, a.sigma_min) == (b.status, b.iterations, b.residual_norm,
                                                                        b.sigma_min)


def test_every_array_layout_gives_the_contiguous_answer(model, case):
    """float64 C-contiguous arrays skip the conversion; every other layout still converts."""
    home, _, q = case
    fk = hx.ForwardKinematics(model)
    reference = fk.solve(q, home)
    wide_q = np.repeat(q, 2)[::2]            # strided view
    fortran = np.asfortranarray(home)        # F-order 4x4
    swapped = home.astype(">f8")             # big-endian
    readonly = q.copy()
    readonly.flags.writeable = False
    unaligned = np.zeros(49, np.uint8)[1:].view(np.float64)  # 6 doubles at an odd address
    unaligned[:] = q
    assert not unaligned.flags.aligned
    for lengths, guess in [(wide_q, home), (q, fortran), (q, swapped), (readonly, home), (unaligned, home),
                           (q.tolist(), home.tolist()), (q, home.view(SubArray))]:
        same_result(fk.solve(lengths, guess), reference)
    assert fk.solve(q.astype(np.float32), home).status == hx.Status.OK  # rounded lengths: converged, not bitwise
    with pytest.raises(hx.HexapodError, match=r"^lengths: expected real numbers, got a complex array"):
        fk.solve(q.astype(complex), home)
    with pytest.raises(hx.HexapodError, match=r"^lengths: expected shape \(6,\), one value per leg; got \(5,\)"):
        fk.solve(q[:5], home)


def test_result_statuses_are_the_enum_members(model, case):
    home, T, q = case
    r = hx.ForwardKinematics(model).solve(q, home)
    assert r.status is hx.Status.OK and type(r.status) is hx.Status
    bad = hx.ForwardKinematics(model).solve(np.full(6, np.nan), home)
    assert bad.status is hx.Status.INVALID_INPUT
    tracker = hx.StewartTracker(model, T)
    assert tracker.update(q).status is hx.TrackStatus.OK
    assert tracker.update(np.full(6, np.nan)).status is hx.TrackStatus.INVALID_INPUT


def test_threads_racing_on_a_new_model_share_one_solver(case):
    home, _, q = case
    model = hx.preset("industrial")
    start = threading.Barrier(4)
    results, errors = [], []

    def run():
        try:
            start.wait()
            results.extend(hx.forward_kinematics(model, q, initial_guess=home) for _ in range(20))
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=run) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and len(results) == 80
    reference = hx.ForwardKinematics(model).solve(q, home)
    for r in results:
        same_result(r, reference)
    assert isinstance(hx._fk_solvers[model], hx.ForwardKinematics)


def test_uncacheable_arguments_keep_their_errors(case):
    home, _, q = case
    with pytest.raises(TypeError):
        hx.forward_kinematics("not a model", q, initial_guess=home)


def test_timing_loops_time_without_moving_the_tracker(model, case):
    home, T, q = case
    fk = hx.ForwardKinematics(model)
    assert _core._time_fk_solves(fk, np.tile(q, (3, 1)), home) > 0.0
    tracker = hx.StewartTracker(model, T)
    before = tracker.pose
    assert _core._time_tracker_updates(tracker, np.tile(q, (3, 1))) > 0.0
    np.testing.assert_array_equal(tracker.pose, before)  # it ran on a copy
    with pytest.raises(hx.HexapodError, match=r"lengths: expected shape \(N, 6\)"):
        _core._time_fk_solves(fk, q, home)
