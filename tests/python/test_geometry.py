"""What the Python layer adds over the C++ tests: shapes, batches, errors, pose interchange."""

import numpy as np
import pytest

import hexapod as hx


def random_poses(model, rng, n, position=5.0, angle=0.2):
    home = model.home_pose()
    twists = np.column_stack([rng.uniform(-position, position, (n, 3)), rng.uniform(-angle, angle, (n, 3))])
    return np.stack([hx.retract(home, tw) for tw in twists])


@pytest.mark.parametrize("model", [hx.StewartPlatform.paper_type1(), hx.GuidewayHexapod.paper_type2()])
def test_batch_matches_single_calls(model, rng):
    poses = random_poses(model, rng, 50)
    q = model.inverse_kinematics(poses)
    J = model.jacobian(poses)
    m = model.metrics(poses)
    assert q.shape == (50, 6) and J.shape == (50, 6, 6)
    assert m["singular_values"].shape == (50, 6) and m["condition_number"].shape == (50,)
    for k in (0, 17, 49):
        np.testing.assert_array_equal(q[k], model.inverse_kinematics(poses[k]))
        np.testing.assert_array_equal(J[k], model.jacobian(poses[k]))
        single = model.metrics(poses[k])
        assert single.condition_number == m["condition_number"][k]
        np.testing.assert_allclose(hx.kinematic_metrics(J[k], model.characteristic_length).singular_values,
                                   m["singular_values"][k], rtol=1e-15)
    batch = hx.kinematic_metrics(J, model.characteristic_length)
    np.testing.assert_allclose(batch["manipulability"], m["manipulability"], rtol=1e-15)


def test_xyz_rpy_rows_are_poses_too(rng):
    model = hx.StewartPlatform.paper_type1()
    rows = np.column_stack([rng.uniform(-5, 5, (20, 2)), rng.uniform(40, 60, 20), rng.uniform(-0.3, 0.3, (20, 3))])
    matrices = np.stack([hx.pose_from_xyz_rpy(r) for r in rows])
    np.testing.assert_allclose(model.inverse_kinematics(rows), model.inverse_kinematics(matrices), rtol=1e-14)
    np.testing.assert_allclose(hx.xyz_rpy_from_pose(matrices[3]), rows[3], atol=1e-13)


def test_pose_helpers_round_trip_and_match_scipy(rng):
    from scipy.spatial.transform import Rotation

    t, rpy = np.array([1.0, -2.0, 3.0]), np.array([0.3, -0.2, 1.4])
    T = hx.pose_from_rpy(t, rpy)
    np.testing.assert_allclose(T[:3, :3], Rotation.from_euler("xyz", rpy).as_matrix(), atol=1e-15)  # extrinsic x,y,z
    back_t, back_rpy = hx.rpy_from_pose(T)
    np.testing.assert_allclose(back_rpy, rpy, atol=1e-14)
    np.testing.assert_allclose(back_t, t)
    q = hx.quaternion_from_pose(T)
    np.testing.assert_allclose(hx.pose_from_quaternion(t, q), T, atol=1e-15)
    r = Rotation.from_rotvec([0.2, -0.5, 0.1])
    Ts = hx.pose_from_scipy(t, r)
    np.testing.assert_allclose(Ts[:3, :3], r.as_matrix(), atol=1e-15)
    np.testing.assert_allclose(hx.scipy_rotation(Ts).as_rotvec(), r.as_rotvec(), atol=1e-15)
    np.testing.assert_allclose(hx.rotation_vector_from_pose(Ts), r.as_rotvec(), atol=1e-15)
    np.testing.assert_allclose(hx.pose_from_rotation_vector(t, r.as_rotvec()), Ts, atol=1e-15)


@pytest.mark.parametrize(
    "poses, message",
    [
        (np.zeros((3, 3)), r"expected shape \(4, 4\), \(N, 4, 4\), \(6,\) or \(N, 6\)"),
        (np.full((4, 4), np.nan), "not a valid pose"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), "not a valid pose"),
        ("not an array", "expected an array of numbers"),
        (np.zeros((5, 7)), "got \\(5, 7\\)"),
    ],
)
def test_bad_poses_raise_hexapod_error(poses, message):
    model = hx.StewartPlatform.paper_type1()
    with pytest.raises(hx.HexapodError, match=message):
        model.inverse_kinematics(poses)


def test_bad_pose_in_a_batch_is_named_by_index():
    model = hx.StewartPlatform.paper_type1()
    poses = np.stack([model.home_pose()] * 5)
    poses[3, 0, 3] = np.inf
    with pytest.raises(hx.HexapodError, match=r"poses\[3\]"):
        model.jacobian(poses)
    assert issubclass(hx.HexapodError, ValueError)


def test_bad_geometry_messages():
    good = hx.StewartPlatform.paper_type1()
    with pytest.raises(hx.HexapodError, match="max_length must be greater than min_length"):
        hx.StewartPlatform(good.base_anchors, good.platform_anchors, min_length=90, max_length=85)
    with pytest.raises(hx.HexapodError, match=r"base_anchors: expected shape \(6, 3\)"):
        hx.StewartPlatform(good.base_anchors[:5], good.platform_anchors, 45, 85)
    collinear = np.column_stack([np.arange(6.0), 2 * np.arange(6.0), np.zeros(6)])
    with pytest.raises(hx.HexapodError, match="collinear"):
        hx.StewartPlatform(collinear, good.platform_anchors, 45, 85)
    g = hx.GuidewayHexapod.paper_type2()
    end = g.guide_end.copy()
    end[2] = g.guide_start[2]
    with pytest.raises(hx.HexapodError, match="guideway 2 has zero length"):
        hx.GuidewayHexapod(g.guide_start, end, g.platform_anchors, 70.0)
    with pytest.raises(hx.HexapodError, match="strut_length"):
        hx.GuidewayHexapod.from_parameters(strut_length=-1.0)


def test_constraints_and_reachability():
    model = hx.StewartPlatform.paper_type1()
    home = model.home_pose()
    high = home.copy()
    high[2, 3] += 100
    assert model.check_constraints(home) == hx.Constraint.NONE
    assert model.check_constraints(high) == hx.Constraint.STROKE
    assert model.reachable(home) and not model.reachable(high)
    np.testing.assert_array_equal(model.reachable(np.stack([home, high])), [True, False])
    g = hx.GuidewayHexapod.paper_type2()
    s = g.inverse_kinematics(g.home_pose())
    eq = g.equivalent_stewart(s)
    np.testing.assert_allclose(eq.inverse_kinematics(g.home_pose()), 70.0, rtol=1e-12)
    assert hx.Status.UNREACHABLE.name == "UNREACHABLE" and not hx.Status.UNREACHABLE.has_answer


def test_singular_guideway_jacobian_is_an_error_single_and_nan_in_batch():
    g = hx.GuidewayHexapod.paper_type2()
    flat_start = g.platform_anchors.copy()
    flat_start[:, 2] = 0.0
    flat_end = flat_start.copy()
    flat_start[:, 0] -= 5
    flat_end[:, 0] += 5
    perpendicular = hx.GuidewayHexapod(flat_start, flat_end, g.platform_anchors, 70.0)
    above = hx.pose_from_rpy([0, 0, 70.0], [0, 0, 0])
    with pytest.raises(hx.HexapodError, match="no answer"):
        perpendicular.jacobian(above)
    J = perpendicular.jacobian(np.stack([above, above]))
    assert np.isnan(J).all()


def test_cli_info_runs():
    from hexapod.cli import main

    assert main(["info", "paper-type1"]) == 0
    assert main(["info", "no-such-preset"]) == 2
