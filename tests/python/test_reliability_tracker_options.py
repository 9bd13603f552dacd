"""Issue 20, item 1: a live tracker's options cannot be changed around the validation, and one
update() does bounded work whatever the options (the C++ loops are capped as well)."""

import numpy as np
import pytest

import hexapod as hx
from hexapod import _core


def _started(tracker_type, model, poses, measure):
    tracker = tracker_type(model, poses[0])
    for T in poses[1:5]:
        assert tracker.update(measure(T)).status == _core.TrackStatus.OK
    return tracker


def _stewart():
    s = _core.division_point_hexapod()
    poses = _core.sample_paper_trajectory("A", 1e-3, 0.006)
    return _started(_core.StewartTracker, s, poses, s.inverse_kinematics), s, poses


def _guideway():
    g = hx.GuidewayHexapod.paper_type2()
    home = g.home_pose()
    poses = np.stack([hx.retract(home, [1e-3 * k, 0, 0, 0, 0, 0]) for k in range(7)])
    return _started(_core.GuidewayTracker, g, poses, g.inverse_kinematics), g, poses


@pytest.mark.parametrize("make", [_stewart, _guideway], ids=["stewart", "guideway"])
def test_options_property_is_a_copy_so_mutating_it_cannot_hang_update(make):
    tracker, model, poses = make()
    o = tracker.options
    o.max_iterations = -1                       # the hostile edit of the issue
    o.residual_tolerance = float("nan")
    o.sigma_iterations = 2**31 - 1
    tracker.options.max_iterations = -1         # on a temporary: no effect on the tracker
    assert tracker.options.max_iterations == 6 and tracker.options.sigma_iterations == 1
    r = tracker.update(model.inverse_kinematics(poses[5]))
    assert r.status == _core.TrackStatus.OK and r.iterations <= 4 * 6


@pytest.mark.parametrize("make", [_stewart, _guideway], ids=["stewart", "guideway"])
@pytest.mark.parametrize("field, value, message", [
    ("max_iterations", -1, r"TrackerOptions.max_iterations must be in \[1, 100\] \(got -1\)"),
    ("max_iterations", 101, r"max_iterations must be in \[1, 100\]"),
    ("sigma_iterations", 2**31 - 1, r"TrackerOptions.sigma_iterations must be in \[0, 20\] \(got 2147483647\)"),
    ("residual_tolerance", float("nan"), r"TrackerOptions.residual_tolerance must be finite and > 0 \(got nan\)"),
    ("max_solves", 9, r"max_solves must be in \[1, 8\]"),
    ("max_gap", 0, r"max_gap must be >= 1"),
])
def test_set_options_validates_and_leaves_the_tracker_unchanged_on_error(make, field, value, message):
    tracker, model, poses = make()
    o = tracker.options
    setattr(o, field, value)
    with pytest.raises(hx.HexapodError, match=message):
        tracker.set_options(o)
    assert tracker.options.max_iterations == 6 and tracker.options.sigma_iterations == 1
    assert tracker.update(model.inverse_kinematics(poses[5])).status == _core.TrackStatus.OK


def test_set_options_applies_valid_options_and_keeps_the_state():
    tracker, s, poses = _stewart()
    o = tracker.options
    o.max_iterations = 1
    o.guard_branch = False
    o.max_measurement_step = 1e-9                 # recomputes the allowance: the next cycle is a jump
    tracker.set_options(o)
    assert tracker.options.max_iterations == 1 and not tracker.options.guard_branch
    assert np.allclose(tracker.pose, poses[4], atol=1e-12)
    assert tracker.update(s.inverse_kinematics(poses[5])).status == _core.TrackStatus.LENGTH_JUMP
    o.max_measurement_step = float("nan")          # back to the default allowance (5 % of the stroke)
    tracker.set_options(o)
    r = tracker.update(s.inverse_kinematics(poses[6]))   # a new measurement (a repeat would be "stalled")
    assert r.status == _core.TrackStatus.OK and r.iterations == 1


def test_options_of_the_wrong_type_are_a_type_error():
    tracker, _, _ = _stewart()
    with pytest.raises(TypeError):
        tracker.set_options({"max_iterations": 3})
    with pytest.raises(TypeError):
        _core.TrackerOptions().max_iterations = 2**40   # beyond a C int: refused, not wrapped
