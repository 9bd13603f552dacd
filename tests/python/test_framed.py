"""frames= on IK, FK, the trackers and validate_move (hexapod/framed.hpp): poses in and out are the
tool's pose in the user frame; checked against the algebra done by hand with numpy, both types."""
from __future__ import annotations

import pickle

import numpy as np
import pytest

import hexapod as hx

MODELS = {"stewart": hx.StewartPlatform.paper_type1, "guideway": hx.GuidewayHexapod.paper_type2}


def random_frames(rng: np.random.Generator, size: float) -> hx.Frames:
    user = hx.pose_from_xyz_rpy(np.r_[rng.uniform(-1, 1, 3) * size, rng.uniform(-np.pi, np.pi, 3)])
    tool = hx.pose_from_xyz_rpy(np.r_[rng.uniform(-0.3, 0.3, 3) * size, rng.uniform(-0.4, 0.4, 3)])
    return hx.Frames(T_base_user=user, T_platform_tool=tool, pivot=rng.uniform(-0.2, 0.2, 3) * size)


def by_hand(frames: hx.Frames, T_user_tool: np.ndarray) -> np.ndarray:
    """T_base_platform = T_base_user @ T_user_tool @ inv(T_platform_tool)."""
    return frames.T_base_user @ T_user_tool @ np.linalg.inv(frames.T_platform_tool)


def near_home(model, rng: np.random.Generator, count: int) -> np.ndarray:
    home = model.home_pose()
    size = model.characteristic_length
    out = []
    for _ in range(count):
        T = home @ hx.pose_from_xyz_rpy(np.r_[rng.uniform(-0.05, 0.05, 3) * size, rng.uniform(-0.05, 0.05, 3)])
        out.append(T)
    return np.array(out)


def test_ik_with_frames_hand_built():
    model = hx.StewartPlatform.paper_type1()
    home = model.home_pose()
    # User frame 10 along base x, turned 90 degrees about z; tool 5 above the platform origin.
    frames = hx.Frames(T_base_user=hx.pose_from_xyz_rpy([10, 0, 0, 0, 0, np.pi / 2]),
                       T_platform_tool=hx.pose_from_xyz_rpy([0, 0, 5, 0, 0, 0]))
    T_user_tool = hx.pose_from_xyz_rpy([1.0, 0.0, home[2, 3] + 5.0, 0, 0, 0])
    expected = hx.pose_from_xyz_rpy([10.0, 1.0, home[2, 3], 0, 0, np.pi / 2])  # worked out on paper
    np.testing.assert_allclose(model.inverse_kinematics(T_user_tool, frames=frames),
                               model.inverse_kinematics(expected), atol=1e-12)


@pytest.mark.parametrize("kind", MODELS)
def test_ik_fk_with_frames_equal_the_algebra_by_hand(kind):
    model = MODELS[kind]()
    rng = np.random.default_rng(1901)
    size = model.characteristic_length
    fk = hx.GuidewayForwardKinematics(model) if kind == "guideway" else hx.ForwardKinematics(model)
    for _ in range(10):
        frames = random_frames(rng, size)
        platform = near_home(model, rng, 4)
        targets = frames.user_tool_from_platform(platform)                          # (4, 4, 4)
        legs = model.inverse_kinematics(targets, frames=frames)                      # batch
        np.testing.assert_allclose(legs, model.inverse_kinematics(by_hand(frames, targets)), atol=1e-9 * size)
        guess = frames.user_tool_from_platform(platform[0] @ hx.pose_from_xyz_rpy([0.3, -0.2, 0.1, 0.01, 0, 0]))
        result = fk.solve(legs[0], guess, frames=frames)                           # IK -> FK round trip
        assert result.status in (hx.Status.OK, hx.Status.NEAR_SINGULAR)
        np.testing.assert_allclose(result.pose, targets[0], atol=1e-8 * size)
        plain = fk.solve(legs[0], by_hand(frames, guess))
        np.testing.assert_allclose(frames.platform_from_user_tool(result.pose), plain.pose, atol=1e-10 * size)
        assert result.iterations == plain.iterations
        # The module-level helper and a pickled Frames give the same.
        again = hx.forward_kinematics(model, legs[0], guess, frames=pickle.loads(pickle.dumps(frames)))
        np.testing.assert_allclose(again.pose, result.pose, atol=1e-12 * size)


@pytest.mark.parametrize("kind", MODELS)
def test_tracker_with_frames(kind):
    model = MODELS[kind]()
    rng = np.random.default_rng(1902)
    frames = random_frames(rng, model.characteristic_length)
    start = frames.user_tool_from_platform(model.home_pose())
    tracker_class = hx.GuidewayTracker if kind == "guideway" else hx.StewartTracker
    tracker = tracker_class(model, start, frames=frames)
    np.testing.assert_allclose(tracker.pose, model.home_pose(), atol=1e-12)  # the tracker's own pose: platform
    for k in range(1, 30):
        target = start @ hx.pose_from_xyz_rpy([0.01 * k, -0.005 * k, 0.0, 0.0, 0.001 * k, 0.0])
        result = tracker.update(model.inverse_kinematics(target, frames=frames), frames=frames)
        assert result.status == hx.TrackStatus.OK
        np.testing.assert_allclose(result.pose, target, atol=1e-8)
        assert result.prediction.shape == (4, 4)
    tracker.reset(start, frames=frames)
    np.testing.assert_allclose(tracker.pose, model.home_pose(), atol=1e-12)


@pytest.mark.parametrize("kind", MODELS)
def test_validate_move_with_frames_is_the_platform_move_about_the_pivot(kind):
    model = MODELS[kind]()
    rng = np.random.default_rng(1903)
    size = model.characteristic_length
    for _ in range(5):
        frames = random_frames(rng, size)
        ends = near_home(model, rng, 2)
        ends[1] = ends[1] @ hx.pose_from_xyz_rpy(np.r_[rng.uniform(-0.3, 0.3, 3) * size, rng.uniform(-0.3, 0.3, 3)])
        a, b = frames.user_tool_from_platform(ends)
        framed = hx.validate_move(model, a, b, frames=frames, min_sigma=1e-2)
        plain = hx.validate_move(model, ends[0], ends[1], frames.pivot_in_platform(), min_sigma=1e-2)
        assert (framed.feasible, framed.reason, framed.leg, framed.evaluations) == (
            plain.feasible, plain.reason, plain.leg, plain.evaluations)
        path = hx.validate_trajectory(model, np.array([a, b]), [0.0, 1.0], frames=frames, min_sigma=1e-2)
        plain_path = hx.validate_trajectory(model, ends, [0.0, 1.0], frames.pivot_in_platform(), min_sigma=1e-2)
        assert (path.feasible, path.reason, path.evaluations) == (plain_path.feasible, plain_path.reason,
                                                                  plain_path.evaluations)


def test_frames_argument_errors():
    model = hx.StewartPlatform.paper_type1()
    home = model.home_pose()
    frames = hx.Frames()
    with pytest.raises(TypeError, match="frames: expected Frames or None"):
        model.inverse_kinematics(home, frames="user")
    with pytest.raises(TypeError, match="frames"):
        hx.ForwardKinematics(model).solve(model.inverse_kinematics(home), home, frames=np.eye(4))
    with pytest.raises(hx.HexapodError, match="pivot"):
        hx.validate_move(model, home, home, [0.0, 0.0, 1.0], frames=frames)
    with pytest.raises(TypeError):
        model.inverse_kinematics(home, frames)  # keyword-only
