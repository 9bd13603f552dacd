"""Pickle, copy and deepcopy of every model, options and result class: the state is the parameters,
so a round trip gives bit-identical answers; models cross process boundaries (ProcessPoolExecutor);
a model rebuilt from its own properties is the same model."""
import copy
import multiprocessing
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import hexapod as hx
from value_instances import PICKLED, guideway_with_tool, instances, same_state, stewart_with_tool


def poses_near_home(model, n, seed):
    """n seeded poses around the home pose, as (N, 6) rows and as (N, 4, 4) matrices."""
    rng = np.random.default_rng(seed)
    rows = hx.xyz_rpy_from_pose(model.home_pose()) + rng.uniform(-1, 1, (n, 6)) * [3, 3, 3, 0.1, 0.1, 0.1]
    return np.array([hx.pose_from_xyz_rpy(r) for r in rows])


def assert_same_model(a, b):
    """Bit-identical IK, Jacobians, metrics, constraints and FK on seeded poses."""
    poses = poses_near_home(a, 50, seed=7)
    assert np.array_equal(a.inverse_kinematics(poses), b.inverse_kinematics(poses), equal_nan=True)
    assert np.array_equal(a.jacobian(poses), b.jacobian(poses), equal_nan=True)
    assert np.array_equal(a.check_constraints(poses), b.check_constraints(poses))
    ma, mb = a.metrics(poses), b.metrics(poses)
    assert all(np.array_equal(ma[k], mb[k], equal_nan=True) for k in ma)
    assert np.array_equal(a.home_pose(), b.home_pose())
    assert a.characteristic_length == b.characteristic_length
    solver = hx.ForwardKinematics if isinstance(a, hx.StewartPlatform) else hx.GuidewayForwardKinematics
    q = a.inverse_kinematics(poses[:10])
    ra = solver(a).solve_batch(q, a.home_pose())
    rb = solver(b).solve_batch(q, b.home_pose())
    for key in ("poses", "status", "iterations", "residual_norm", "sigma_min"):
        assert np.array_equal(ra[key], rb[key], equal_nan=True), key


@pytest.mark.parametrize("name", PICKLED)
def test_pickle_copy_and_deepcopy_keep_every_field(name):
    original = instances()[name]
    for clone in [pickle.loads(pickle.dumps(original, protocol)) for protocol in (2, pickle.HIGHEST_PROTOCOL)] + \
            [copy.copy(original), copy.deepcopy(original)]:
        assert type(clone) is type(original) and clone is not original
        assert same_state(original.__getstate__(), clone.__getstate__())
        assert repr(clone) == repr(original)


@pytest.mark.parametrize("model", [stewart_with_tool(), guideway_with_tool(), hx.StewartPlatform.paper_type1(),
                                   hx.GuidewayHexapod.paper_type2(), hx.industrial_hexapod()],
                         ids=["stewart-tool", "guideway-tool", "type1", "type2", "industrial"])
def test_pickled_model_answers_bit_for_bit(model):
    assert_same_model(model, pickle.loads(pickle.dumps(model)))
    assert_same_model(model, copy.deepcopy(model))


def test_pickled_results_keep_failed_answers_exactly():
    """A failed solve's pose is the last iterate (not rigid, maybe NaN): it comes back as it was."""
    s = hx.StewartPlatform.paper_type1()
    failed = hx.ForwardKinematics(s).solve([np.nan] * 6, s.home_pose())
    assert failed.status == hx.Status.INVALID_INPUT
    again = pickle.loads(pickle.dumps(failed))
    assert np.array_equal(again.pose, failed.pose, equal_nan=True) and again.status is hx.Status.INVALID_INPUT


def test_copied_tracker_continues_identically():
    s = stewart_with_tool()
    home = s.home_pose()
    tracker = hx.StewartTracker(s, home)
    steps = [hx.retract(home, [0.01 * k, 0, 0.02 * k, 0, 0.001 * k, 0]) for k in range(1, 6)]
    tracker.update(s.inverse_kinematics(steps[0]))
    twin = copy.deepcopy(tracker)
    for T in steps[1:]:
        a, b = tracker.update(s.inverse_kinematics(T)), twin.update(s.inverse_kinematics(T))
        assert same_state(a.__getstate__(), b.__getstate__())


@pytest.mark.parametrize("name", ["StewartTracker", "GuidewayTracker", "ForwardKinematics", "GuidewayForwardKinematics"])
def test_solvers_copy_but_do_not_pickle(name):
    """Solvers and trackers hold derived state; pickle the model and the options instead."""
    solver = instances()[name]
    assert type(copy.copy(solver)) is type(solver)
    with pytest.raises(TypeError):
        pickle.dumps(solver)


def test_bad_state_is_refused():
    state = hx.FkOptions().__getstate__()
    with pytest.raises(ValueError, match="unknown field"):
        hx.FkOptions.__new__(hx.FkOptions).__setstate__({**state, "max_iteration": 3})
    old = {k: v for k, v in state.items() if k != "near_singular_sigma"}  # a pickle from before a field existed
    restored = hx.FkOptions.__new__(hx.FkOptions)
    restored.__setstate__(old)
    assert restored == hx.FkOptions()
    geometry = hx.StewartPlatform.paper_type1().__getstate__()
    with pytest.raises(hx.HexapodError, match="min_length"):  # a model's state goes through its constructor
        hx.StewartPlatform.__new__(hx.StewartPlatform).__setstate__({**geometry, "min_length": 100.0})


def lengths_in_worker(model, poses):
    return type(model).__name__, model.inverse_kinematics(poses)


def test_models_cross_process_boundaries():
    """ProcessPoolExecutor (spawn: nothing inherited, everything pickled) with two workers."""
    models = [stewart_with_tool(), guideway_with_tool()]
    poses = [poses_near_home(m, 20, seed=3) for m in models]
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        results = list(pool.map(lengths_in_worker, models, poses))
    for model, p, (name, lengths) in zip(models, poses, results):
        assert name == type(model).__name__
        assert np.array_equal(lengths, model.inverse_kinematics(p), equal_nan=True)


@pytest.mark.parametrize("model", [stewart_with_tool(), hx.industrial_hexapod()], ids=["tool", "industrial"])
def test_stewart_rebuilt_from_its_properties_is_the_same_model(model):
    rebuilt = hx.StewartPlatform(model.base_anchors, model.platform_anchors, model.min_length, model.max_length,
                                 tool_offset=model.tool_offset, joint_limits=model.joint_limits)
    assert same_state(rebuilt.__getstate__(), model.__getstate__())
    assert_same_model(model, rebuilt)


@pytest.mark.parametrize("model", [guideway_with_tool(), hx.GuidewayHexapod.paper_type2()], ids=["tool", "type2"])
def test_guideway_rebuilt_from_its_properties_is_the_same_model(model):
    rebuilt = hx.GuidewayHexapod(model.guide_start, model.guide_end, model.platform_anchors, model.strut_length,
                                 tool_offset=model.tool_offset, branch=model.branch, joint_limits=model.joint_limits)
    assert same_state(rebuilt.__getstate__(), model.__getstate__())
    assert_same_model(model, rebuilt)


@pytest.mark.parametrize("model", [stewart_with_tool(), guideway_with_tool()], ids=["stewart", "guideway"])
def test_platform_anchors_frames(model):
    """platform_anchors: plate frame (the constructor's); platform_anchors_in_tool_frame: what poses move."""
    assert np.any(model.tool_offset != 0)
    assert np.array_equal(model.platform_anchors_in_tool_frame, model.platform_anchors - model.tool_offset)
    T = model.home_pose()
    if isinstance(model, hx.StewartPlatform):
        tips = model.platform_anchors_in_tool_frame @ T[:3, :3].T + T[:3, 3]
        np.testing.assert_allclose(np.linalg.norm(tips - model.base_anchors, axis=1), model.inverse_kinematics(T),
                                   rtol=1e-14)


@pytest.mark.parametrize("model", [stewart_with_tool(), guideway_with_tool()], ids=["stewart", "guideway"])
def test_pickle_keeps_the_sensor_offsets(model):
    """A calibrated model's length_offsets travel with it (they are not constructor arguments)."""
    calibrated = model.with_length_offsets([0.1, -0.2, 0.3, 0.0, 0.05, -0.15])
    for clone in (pickle.loads(pickle.dumps(calibrated)), copy.deepcopy(calibrated)):
        assert np.array_equal(clone.length_offsets, calibrated.length_offsets)
        assert_same_model(calibrated, clone)
