"""Numerical range: geometries from 1e-3 to 1e3 length units, poses near singularities,
near-coincident anchors. Each case is solved to tolerance or reported with a status/NaN row; no
NaN or Inf ever sits in an answer that claims to be one."""

import numpy as np
import pytest

import hexapod as hx

SCALES = [1e-3, 1e-2, 1.0, 1e2, 1e3]


def paper_stewart(k):
    return hx.StewartPlatform.from_parameters(base_radius=50 * k, platform_radius=25 * k, alpha=0.3, beta=0.4,
                                             min_length=45 * k, max_length=85 * k)


def paper_guideway(k):
    return hx.GuidewayHexapod.from_parameters(strut_length=70 * k, outer_radius=75 * k, inner_radius=10 * k,
                                              height=20 * k, rail_distance=3.5 * k, platform_radius=30 * k)


def poses_around(model, rng, n, k, position, angle):
    twists = np.column_stack([rng.uniform(-position, position, (n, 3)) * k, rng.uniform(-angle, angle, (n, 3))])
    return np.stack([hx.retract(model.home_pose(), tw) for tw in twists])


def assert_answers_finite(q, J, metrics):
    """Rows with an answer are finite; rows without are NaN throughout (never a half-filled row)."""
    for rows in (J.reshape(len(J), -1), metrics["singular_values"]):
        answered = ~np.isnan(rows).any(axis=1)
        assert np.isfinite(rows[answered]).all()
        assert np.isnan(rows[~answered]).all()
    assert not np.isinf(q).any()


@pytest.mark.parametrize("k", SCALES)
def test_stewart_geometry_scales_give_the_same_answers_scaled(k, rng):
    unit, scaled = paper_stewart(1.0), paper_stewart(k)
    poses = poses_around(unit, rng, 40, 1.0, 8.0, 0.25)
    poses_k = poses.copy()
    poses_k[:, :3, 3] *= k
    q, qk = unit.inverse_kinematics(poses), scaled.inverse_kinematics(poses_k)
    np.testing.assert_allclose(qk, k * q, rtol=1e-12)
    np.testing.assert_array_equal(scaled.reachable(poses_k), unit.reachable(poses))
    m, mk = unit.metrics(poses), scaled.metrics(poses_k)
    np.testing.assert_allclose(mk["condition_number"], m["condition_number"], rtol=1e-9)
    assert_answers_finite(qk, scaled.jacobian(poses_k), mk)


@pytest.mark.parametrize("k", SCALES)
def test_guideway_geometry_scales_give_the_same_answers(k, rng):
    unit, scaled = paper_guideway(1.0), paper_guideway(k)
    poses = poses_around(unit, rng, 40, 1.0, 3.0, 0.1)
    poses_k = poses.copy()
    poses_k[:, :3, 3] *= k
    s, sk = unit.inverse_kinematics(poses), scaled.inverse_kinematics(poses_k)
    np.testing.assert_allclose(sk, s, rtol=1e-9, atol=1e-12)  # slider parameters are unitless
    m, mk = unit.metrics(poses), scaled.metrics(poses_k)
    np.testing.assert_allclose(mk["condition_number"], m["condition_number"], rtol=1e-7)
    assert_answers_finite(sk, scaled.jacobian(poses_k), mk)


@pytest.mark.parametrize("k", SCALES)
def test_far_and_wild_poses_never_leak_nan_into_answers(k, rng):
    """Poses up to 1e6 geometry sizes away and any rotation: every row is an answer or NaN."""
    for model in (paper_stewart(k), paper_guideway(k)):
        n = 300
        xyz = rng.uniform(-1, 1, (n, 3)) * k * 10.0 ** rng.uniform(-3, 6, (n, 1))
        rpy = rng.uniform(-np.pi, np.pi, (n, 3))
        poses = np.column_stack([xyz, rpy])
        q = model.inverse_kinematics(poses)
        J = model.jacobian(poses)
        m = model.metrics(poses)
        assert_answers_finite(q, J, m)
        assert np.isin(model.check_constraints(poses), [int(c) for c in hx.Constraint.__members__.values()]).all()


def test_stewart_approaching_a_zero_length_strut():
    """The Jacobian exists (finite, unit rows) close to a zero-length strut and is reported singular
    once the strut is shorter than 1e-9 of the geometry size (its direction would be rounding noise)."""
    s = paper_stewart(1.0)
    touching = np.eye(4)
    touching[:3, 3] = s.base_anchors[0] - s.platform_anchors_in_tool_frame[0]
    for eps in [1e-2, 1e-4, 1e-6]:
        T = touching.copy()
        T[2, 3] += eps
        J = s.jacobian(T)
        assert np.isfinite(J).all()
        np.testing.assert_allclose(np.linalg.norm(J[:, :3], axis=1), 1.0, rtol=1e-12)
        assert s.inverse_kinematics(T)[0] == pytest.approx(eps, rel=1e-6)
    for eps in [1e-9, 1e-12, 0.0]:  # size 50: below 5e-8 the strut counts as zero length
        T = touching.copy()
        T[2, 3] += eps
        with pytest.raises(hx.HexapodError, match="no answer at this pose"):
            s.jacobian(T)
        assert np.isnan(s.jacobian(T[None])).all()


def test_guideway_approaching_a_strut_perpendicular_to_its_guideway():
    """Guideway 0 is turned about its home joint until it is perpendicular to strut 0: sigma_min -> 0
    smoothly (kappa finite and growing like 1/theta) and the exact singularity is a status
    (HexapodError for one pose, a NaN row in a batch), not a division by zero."""
    g = paper_guideway(1.0)
    T = g.home_pose()
    s = g.inverse_kinematics(T)
    joint = g.slider_points(s)[0]
    w = (T[:3, :3] @ g.platform_anchors_in_tool_frame[0] + T[:3, 3]) - joint
    w /= np.linalg.norm(w)
    n = np.cross(w, [0.0, 0.0, 1.0])
    n /= np.linalg.norm(n)

    def turned(theta):
        d = np.cos(theta) * n + np.sin(theta) * w
        start, end = g.guide_start.copy(), g.guide_end.copy()
        start[0], end[0] = joint - 5.0 * d, joint + 5.0 * d
        return hx.GuidewayHexapod(start, end, g.platform_anchors, g.strut_length)

    kappas = []
    for theta in [0.1, 1e-3, 1e-5, 1e-7]:
        model = turned(theta)
        assert model.inverse_kinematics(T)[0] == pytest.approx(0.5, abs=1e-6)  # the joint stays put
        m = model.metrics(T)
        assert np.isfinite(m.condition_number) and np.isfinite(model.jacobian(T)).all()
        kappas.append(m.condition_number)
    assert all(b > 10 * a for a, b in zip(kappas, kappas[1:]))
    perpendicular = turned(0.0)
    with pytest.raises(hx.HexapodError, match="no answer at this pose"):
        perpendicular.jacobian(T)
    assert np.isnan(perpendicular.metrics(T[None])["condition_number"]).all()


@pytest.mark.parametrize("k", [1e-3, 1.0, 1e3])
@pytest.mark.parametrize("eps", [1e-2, 1e-6, 1e-9, 1e-12])
def test_near_coincident_anchors_are_solved_or_refused(k, eps):
    """Three base anchors pulled together: accepted while they are distinguishable (and then the
    answers are finite), refused with the 'coincident anchors' message once they are not."""
    s = paper_stewart(1.0)
    base = s.base_anchors.copy()
    base[1] = base[0] + eps * np.array([1.0, 0.5, 0.0]) * 50.0
    base[2] = base[0] + eps * np.array([-0.5, 1.0, 0.0]) * 50.0
    try:
        model = hx.StewartPlatform(k * base, k * s.platform_anchors, 0.0, 200.0 * k)
    except hx.HexapodError as error:
        assert "coincident anchors" in str(error)
        assert eps * 50.0 <= 1e-9 * 50.0 * 1.01  # refused only below the documented 1e-9 relative tolerance
        return
    T = model.home_pose()
    q = model.inverse_kinematics(T)
    assert np.isfinite(q).all()
    J = model.jacobian(T)
    assert np.isfinite(J).all()
    m = model.metrics(T)
    assert np.isfinite(m.sigma_min) and m.condition_number >= 1.0  # near-degenerate: large, but a number
