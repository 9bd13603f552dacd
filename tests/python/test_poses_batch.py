"""Pose helpers for one pose and for batches, nearest_rotation, poses from files, metrics of N poses."""
import numpy as np
import pytest

import hexapod as hx
from hexapod import _core

RNG = np.random.default_rng(7)
N = 5
T3 = RNG.uniform(-1, 1, (N, 3))
RPY = RNG.uniform(-1, 1, (N, 3))


def test_pose_from_rpy_single_and_batch():
    single = hx.pose_from_rpy(T3[0], RPY[0])
    assert single.shape == (4, 4)
    np.testing.assert_array_equal(single, _core.pose_from_rpy(T3[0], RPY[0]))
    batch = hx.pose_from_rpy(T3, RPY)
    assert batch.shape == (N, 4, 4)
    for k in range(N):
        np.testing.assert_array_equal(batch[k], _core.pose_from_rpy(T3[k], RPY[k]))
    shared = hx.pose_from_rpy([0, 0, 1], RPY)  # one translation broadcast over N angles
    np.testing.assert_array_equal(shared[:, :3, 3], np.tile([0, 0, 1.0], (N, 1)))
    assert hx.pose_from_rpy(T3[:1], RPY[:1]).shape == (1, 4, 4)  # a batch of one stays a batch
    with pytest.raises(hx.HexapodError, match=r"batch sizes differ \(5 and 2\)"):
        hx.pose_from_rpy(T3, RPY[:2])


def test_xyz_rpy_and_rpy_from_pose_round_trip_in_batches():
    rows = np.hstack([T3, RPY])
    poses = hx.pose_from_xyz_rpy(rows)
    assert poses.shape == (N, 4, 4)
    np.testing.assert_array_equal(hx.pose_from_xyz_rpy(rows[2]), poses[2])
    t, rpy = hx.rpy_from_pose(poses)
    assert t.shape == rpy.shape == (N, 3)
    np.testing.assert_allclose(t, T3, atol=1e-15)
    np.testing.assert_allclose(rpy, RPY, atol=1e-12)
    t1, rpy1 = hx.rpy_from_pose(poses[0])
    assert t1.shape == rpy1.shape == (3,)
    with pytest.raises(hx.HexapodError, match=r"xyz_rpy: expected shape \(6,\) or \(N, 6\)"):
        hx.pose_from_xyz_rpy(np.zeros((2, 5)))


def test_scipy_batch_rotation():
    Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
    rot = Rotation.from_euler("xyz", RPY)  # scipy "xyz" extrinsic = Rz Ry Rx
    poses = hx.pose_from_scipy(T3, rot)
    assert poses.shape == (N, 4, 4)
    np.testing.assert_allclose(poses, hx.pose_from_rpy(T3, RPY), atol=1e-12)
    back = hx.scipy_rotation(poses)
    assert len(back) == N
    np.testing.assert_allclose(back.as_matrix(), poses[:, :3, :3], atol=1e-12)
    one = hx.scipy_rotation(poses[1])
    assert one.single
    np.testing.assert_allclose(hx.pose_from_scipy(T3[1], one), poses[1], atol=1e-12)
    np.testing.assert_allclose(hx.pose_from_scipy([0, 0, 0], rot)[:, :3, :3], poses[:, :3, :3])
    with pytest.raises(hx.HexapodError, match="one rotation takes one"):
        hx.pose_from_scipy(T3, one)


def test_nearest_rotation_and_defect():
    poses = hx.pose_from_rpy(T3, RPY)
    rounded = np.round(poses[:, :3, :3], 5)  # what a CSV with 5 decimals gives
    defects = hx.rotation_defect(rounded)
    assert defects.shape == (N,) and (defects > 1e-6).any()
    projected = hx.nearest_rotation(rounded)
    assert projected.shape == (N, 3, 3)
    assert (hx.rotation_defect(projected) < 1e-14).all()
    np.testing.assert_allclose(projected, poses[:, :3, :3], atol=2e-5)
    single = hx.nearest_rotation(rounded[0])
    assert single.shape == (3, 3) and isinstance(hx.rotation_defect(single), float)
    reflection = np.diag([1.0, 1.0, -1.0])
    assert abs(np.linalg.det(hx.nearest_rotation(reflection)) - 1) < 1e-12  # onto SO(3), not O(3)
    with pytest.raises(hx.HexapodError, match=r"matrix\[1\]: must be finite"):
        hx.nearest_rotation(np.stack([np.eye(3), np.full((3, 3), np.nan)]))
    with pytest.raises(hx.HexapodError, match=r"expected shape \(3, 3\) or \(N, 3, 3\)"):
        hx.rotation_defect(np.eye(4))


def test_load_poses_from_a_rounded_csv(tmp_path):
    platform = hx.preset("paper-type1")
    poses = hx.pose_from_xyz_rpy(np.hstack([RNG.uniform(-3, 3, (N, 3)) + [0, 0, 60], 0.2 * RPY]))
    path = tmp_path / "poses.csv"
    lines = ["# m00..m23 of each pose", "m00,m01,m02,m03,m10,m11,m12,m13,m20,m21,m22,m23"]
    lines += [",".join(f"{v:.5f}" for v in T[:3].ravel()) for T in poses]
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(hx.HexapodError, match=r"poses.csv: pose \d is not rigid to 1e-06 .*orthonormalize=True"):
        hx.load_poses(path)
    loaded = hx.load_poses(path, orthonormalize=True)
    assert loaded.shape == (N, 4, 4)
    np.testing.assert_allclose(loaded, poses, atol=2e-5)
    lengths = platform.inverse_kinematics(loaded)  # accepted by every pose argument now
    np.testing.assert_allclose(lengths, platform.inverse_kinematics(poses), atol=1e-3)
    np.save(tmp_path / "poses.npy", poses)
    np.testing.assert_array_equal(hx.load_poses(tmp_path / "poses.npy"), poses)


def test_orthonormalize_refuses_a_matrix_far_from_any_rotation():
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(hx.HexapodError, match=r"pose 0: rotation block is not a rotation \(defect 4 > 0.01\)"):
        hx.orthonormalize_poses(bad)


def test_metrics_of_n_poses_have_the_single_pose_attributes():
    platform = hx.preset("paper-type1")
    poses = hx.pose_from_xyz_rpy(np.hstack([RNG.uniform(-2, 2, (N, 3)) + [0, 0, 60], 0.1 * RPY]))
    batch = platform.metrics(poses)
    assert isinstance(batch, hx.KinematicMetricsBatch) and len(batch) == N
    for k in range(N):
        one = platform.metrics(poses[k])
        for field in ("condition_number", "sigma_min", "sigma_max", "manipulability"):
            assert getattr(batch, field)[k] == getattr(one, field)
        np.testing.assert_array_equal(batch.singular_values[k], one.singular_values)
    np.testing.assert_array_equal(batch["sigma_min"], batch.sigma_min)  # the former dict access
    assert set(dict(batch)) == {"singular_values", "condition_number", "sigma_min", "sigma_max", "manipulability"}
    J = platform.jacobian(poses)
    assert isinstance(hx.kinematic_metrics(J), hx.KinematicMetricsBatch)
    assert repr(batch).startswith("KinematicMetrics(shape=(5,), ")


@pytest.mark.parametrize("bad", ["abc", None, [[1, 2], [3]]])
def test_non_numeric_arguments_are_hexapod_errors(bad):
    with pytest.raises(hx.HexapodError, match=r"^translation: expected (an array of numbers|shape)"):
        hx.pose_from_rpy(bad, [0, 0, 0])
    with pytest.raises(hx.HexapodError, match=r"^pose: expected (an array of numbers|shape)"):
        hx.rpy_from_pose(bad)
