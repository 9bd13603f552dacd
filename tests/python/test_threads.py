"""Concurrency: the batch functions release the GIL, and models used from several threads at once
answer exactly what they answer serially (they are immutable; every call has its own workspace)."""

import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import hexapod as hx

from conftest import sample_count

MODELS = {
    "stewart": hx.StewartPlatform.paper_type1,
    "guideway": hx.GuidewayHexapod.paper_type2,
}


def random_poses(model, rng, n):
    home = model.home_pose()
    twists = np.column_stack([rng.uniform(-5, 5, (n, 3)), rng.uniform(-0.2, 0.2, (n, 3))])
    xyz_rpy = hx.xyz_rpy_from_pose(home) + twists
    return xyz_rpy  # (N, 6) rows: the batch converts them in C++


def batch_calls(model, poses):
    m = model.metrics(poses)
    return [model.inverse_kinematics(poses), model.jacobian(poses), m["singular_values"], m["condition_number"],
            model.check_constraints(poses)]


@pytest.mark.parametrize("name", MODELS)
def test_threads_give_the_serial_results(name, rng):
    shared = MODELS[name]()
    chunks = [random_poses(shared, rng, sample_count(2000)) for _ in range(8)]
    serial = [batch_calls(shared, c) for c in chunks]
    # One shared model and one model per thread, 4 threads at once, each chunk twice.
    own = [MODELS[name]() for _ in chunks]
    with ThreadPoolExecutor(max_workers=4) as pool:
        on_shared = list(pool.map(lambda c: batch_calls(shared, c), chunks))
        on_own = list(pool.map(lambda mc: batch_calls(*mc), zip(own, chunks)))
    for expected, got_shared, got_own in zip(serial, on_shared, on_own):
        for e, a, b in zip(expected, got_shared, got_own):
            np.testing.assert_array_equal(a, e)
            np.testing.assert_array_equal(b, e)


def test_single_pose_calls_from_threads_match_serial(rng):
    model = hx.StewartPlatform.paper_type1()
    poses = random_poses(model, rng, 200)
    serial = [model.inverse_kinematics(p) for p in poses]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(model.inverse_kinematics, poses))
    for e, a in zip(serial, threaded):
        np.testing.assert_array_equal(a, e)


def releases_the_gil(call) -> bool:
    """With a huge switch interval the interpreter never forces a GIL hand-over, so the main thread
    can only observe the worker *inside* `call()` if that call released the GIL itself."""
    state = {"inside": False, "seen_inside": False}
    entered = threading.Event()

    def worker():
        state["inside"] = True
        entered.set()  # wakes the main thread, which then needs the GIL
        call()
        state["inside"] = False

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        entered.wait()
        state["seen_inside"] = state["inside"]  # runs only once the worker let go of the GIL
        thread.join()
    finally:
        sys.setswitchinterval(old)
    return state["seen_inside"]


@pytest.mark.parametrize("call", ["inverse_kinematics", "jacobian", "metrics", "check_constraints"])
def test_batch_calls_release_the_gil(call, rng):
    model = hx.StewartPlatform.paper_type1()
    poses = random_poses(model, rng, 200_000)
    assert releases_the_gil(lambda: getattr(model, call)(poses)), f"{call} held the GIL for its whole batch"


def test_kinematic_metrics_batch_releases_the_gil(rng):
    model = hx.StewartPlatform.paper_type1()
    J = model.jacobian(random_poses(model, rng, 100_000))
    assert releases_the_gil(lambda: hx.kinematic_metrics(J))


def test_fk_batches_from_threads_match_serial(rng):
    model = hx.StewartPlatform.paper_type1()
    poses = np.stack([hx.pose_from_xyz_rpy(p) for p in random_poses(model, rng, 400)])
    lengths = model.inverse_kinematics(poses)
    chunks = np.array_split(np.arange(len(poses)), 8)
    fk = hx.ForwardKinematics(model)
    serial = [fk.solve_batch(lengths[c], poses[c]) for c in chunks]
    with ThreadPoolExecutor(max_workers=4) as pool:
        shared = list(pool.map(lambda c: fk.solve_batch(lengths[c], poses[c]), chunks))
        own = list(pool.map(lambda c: hx.ForwardKinematics(model).solve_batch(lengths[c], poses[c]), chunks))
    for e, a, b in zip(serial, shared, own):
        for key in ("poses", "status", "iterations", "residual_norm", "sigma_min"):
            np.testing.assert_array_equal(a[key], e[key])
            np.testing.assert_array_equal(b[key], e[key])


def test_fk_batch_releases_the_gil(rng):
    model = hx.StewartPlatform.paper_type1()
    poses = np.stack([hx.pose_from_xyz_rpy(p) for p in random_poses(model, rng, 20_000)])
    lengths = model.inverse_kinematics(poses)
    fk = hx.ForwardKinematics(model)
    assert releases_the_gil(lambda: fk.solve_batch(lengths, poses))
