"""One result type for the metrics of one and of N poses (issue #14 item 5): hexapod.KinematicMetrics
with float fields for one pose and arrays with N rows for N, indexed like an array."""

import copy
import pickle

import numpy as np
import pytest

import hexapod as hx

FIELDS = ("singular_values", "condition_number", "sigma_min", "sigma_max", "manipulability")
N = 5


@pytest.fixture(scope="module")
def poses():
    rng = np.random.default_rng(14)
    xyz = rng.uniform(-2, 2, (N, 3)) + [0, 0, 60]
    return hx.pose_from_xyz_rpy(np.hstack([xyz, rng.uniform(-0.1, 0.1, (N, 3))]))


@pytest.fixture(scope="module")
def platform():
    return hx.preset("paper-type1")


def assert_same_metrics(a, b):
    assert a.shape == b.shape
    for field in FIELDS:
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))


def test_one_type_for_one_pose_and_for_n(platform, poses):
    one, batch = platform.metrics(poses[0]), platform.metrics(poses)
    assert type(one) is type(batch) is hx.KinematicMetrics
    assert one.shape == () and batch.shape == (N,) and len(batch) == N
    for field in ("condition_number", "sigma_min", "sigma_max", "manipulability"):
        assert type(getattr(one, field)) is float
        assert getattr(batch, field).shape == (N,) and getattr(batch, field).dtype == np.float64
    assert one.singular_values.shape == (6,) and batch.singular_values.shape == (N, 6)
    J = platform.jacobian(poses)
    assert type(hx.kinematic_metrics(J[0])) is type(hx.kinematic_metrics(J)) is hx.KinematicMetrics
    assert_same_metrics(hx.kinematic_metrics(J, platform.characteristic_length), batch)


def test_indexing_a_batch_gives_the_single_pose_results(platform, poses):
    batch = platform.metrics(poses)
    for k in range(N):
        assert_same_metrics(batch[k], platform.metrics(poses[k]))
        assert type(batch[k].sigma_min) is float and repr(batch[k]) == repr(platform.metrics(poses[k]))
    assert_same_metrics(batch[-1], batch[N - 1])
    assert_same_metrics(batch[1:4], platform.metrics(poses[1:4]))
    mask = np.array([True, False, True, False, True])
    assert_same_metrics(batch[mask], platform.metrics(poses[mask]))
    assert_same_metrics(batch[[3, 0]], platform.metrics(poses[[3, 0]]))
    assert batch[2:2].shape == (0,)
    assert [batch[k].sigma_min for k in range(len(batch))] == list(batch.sigma_min)


def test_a_field_by_name_and_dict_still_work(platform, poses):
    batch, one = platform.metrics(poses), platform.metrics(poses[0])
    np.testing.assert_array_equal(batch["sigma_min"], batch.sigma_min)  # the former dict result's access
    assert one["condition_number"] == one.condition_number
    assert list(batch) == list(batch.keys()) == list(one) == list(FIELDS)  # iteration: the field names
    assert set(dict(batch)) == set(FIELDS) and dict(one)["sigma_min"] == one.sigma_min
    with pytest.raises(KeyError, match=r"'kappa' \(fields: singular_values, condition_number"):
        batch["kappa"]


def test_one_pose_has_no_length_or_items(platform, poses):
    one = platform.metrics(poses[0])
    with pytest.raises(TypeError, match=r"len\(\) of the metrics of one pose"):
        len(one)
    with pytest.raises(TypeError, match="cannot be indexed"):
        one[0]


def test_bad_indices_are_refused(platform, poses):
    batch = platform.metrics(poses)
    with pytest.raises(IndexError):
        batch[N]
    for bad in [(0, 1), None, Ellipsis, True, np.zeros((2, 2), dtype=int)]:
        with pytest.raises(TypeError, match="KinematicMetrics index: expected an int, a slice"):
            batch[bad]


def test_poses_without_an_answer_hold_nan():
    guide = hx.GuidewayHexapod.paper_type2()
    far = np.stack([guide.home_pose()] * N)
    far[1, :3, 3] += 1e6  # the sliders cannot reach: no Jacobian
    batch = guide.metrics(far)
    assert np.isnan(batch.sigma_min[1]) and np.isnan(batch[1].condition_number)
    assert np.isfinite(batch.sigma_min[[0, 2, 3, 4]]).all()


@pytest.mark.parametrize("which", ["one", "batch"])
def test_pickle_copy_and_repr(platform, poses, which):
    m = platform.metrics(poses[0] if which == "one" else poses)
    for clone in (pickle.loads(pickle.dumps(m)), copy.copy(m), copy.deepcopy(m)):
        assert type(clone) is hx.KinematicMetrics
        assert_same_metrics(clone, m)
    deep = copy.deepcopy(m)
    deep.singular_values[...] = 0.0  # a deep copy owns its arrays
    assert m.singular_values.max() > 0.0
    text = repr(m)
    assert text.startswith("KinematicMetrics(" + ("shape=(5,), " if which == "batch" else "condition_number="))
    assert f"sigma_min={m.sigma_min!r}" in text if which == "one" else "sigma_min=[" in text


def test_constructor_checks_shapes():
    one = hx.KinematicMetrics(np.arange(6.0)[::-1], 2.5, 1.0, 2.5, 3.0)
    assert one.shape == () and one.sigma_max == 2.5
    batch = hx.KinematicMetrics(np.ones((3, 6)), np.ones(3), np.ones(3), np.ones(3), np.ones(3))
    assert batch.shape == (3,)
    with pytest.raises(hx.HexapodError, match=r"sigma_min: expected shape \(3,\), as condition_number; got \(2,\)"):
        hx.KinematicMetrics(np.ones((3, 6)), np.ones(3), np.ones(2), np.ones(3), np.ones(3))
    with pytest.raises(hx.HexapodError, match=r"singular_values: expected shape \(3, 6\)"):
        hx.KinematicMetrics(np.ones((3, 5)), np.ones(3), np.ones(3), np.ones(3), np.ones(3))
    with pytest.raises(hx.HexapodError, match=r"sigma_min: expected a number \(one pose"):
        hx.KinematicMetrics(np.ones(6), 1.0, np.ones(3), 1.0, 1.0)
    with pytest.raises(hx.HexapodError, match=r"condition_number: expected a number \(one pose\) or shape \(N,\)"):
        hx.KinematicMetrics(np.ones(6), np.ones((2, 2)), 1.0, 1.0, 1.0)


def test_the_old_batch_name_is_an_alias():
    assert hx.KinematicMetricsBatch is hx.KinematicMetrics
    assert "KinematicMetrics" in hx.__all__
