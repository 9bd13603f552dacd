"""Property tests (hypothesis): invariances every kinematic answer must respect.

- rigid change of the base frame: lengths and slider parameters unchanged, J' = J diag(G^T, G^T),
  metrics unchanged;
- uniform scaling of the geometry by k: lengths and slider travel scale by k, slider parameters do
  not; translational Jacobian columns unchanged, rotational columns times k; with the
  characteristic length scaled too (the default) every metric is unchanged;
- a consistent permutation of the legs permutes lengths and Jacobian rows and leaves metrics alone.

Profiles (tests/python/conftest.py): "ci" is derandomized with 30 examples; HEXAPOD_HYPOTHESIS_PROFILE=long
runs HEXAPOD_TEST_SAMPLES examples. FK round trips join when forward kinematics is on main.
"""

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import hexapod as hx  # noqa: E402

seeds = st.integers(min_value=0, max_value=2**32 - 1)
scales = st.sampled_from([1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3])


def ring(radius, degrees, z=0.0):
    a = np.radians(degrees)
    return np.column_stack([radius * np.cos(a), radius * np.sin(a), np.full(6, z)])


def random_stewart(rng, scale=1.0):
    """A general 6-6 platform: paired rings with random radii, pair angles and per-joint jitter."""
    alpha, beta = rng.uniform(5, 50, 2)
    base_deg = np.array([[120 * k - alpha / 2, 120 * k + alpha / 2] for k in range(3)]).ravel()
    plat_deg = np.array([[120 * k - 60 + beta / 2, 120 * k + 60 - beta / 2] for k in range(3)]).ravel()
    r1, r2 = rng.uniform(0.8, 1.2), rng.uniform(0.3, 0.7)
    base = ring(r1, base_deg) + rng.normal(0, 0.02, (6, 3))
    plat = ring(r2, plat_deg) + rng.normal(0, 0.02, (6, 3))
    return base * scale, plat * scale, 0.2 * scale, 3.0 * scale


def random_rigid(rng, reach=1.0):
    """A random rigid transform G (4x4) of the base frame."""
    G = np.eye(4)
    G[:3, :3] = hx.rotation_from_quaternion(rng.normal(size=4))
    G[:3, 3] = rng.uniform(-reach, reach, 3)
    return G


def random_pose(model, rng, scale=1.0, position=0.1, angle=0.2):
    twist = np.concatenate([rng.uniform(-position, position, 3) * scale, rng.uniform(-angle, angle, 3)])
    return hx.retract(model.home_pose(), twist)


def transform_points(G, points):
    return points @ G[:3, :3].T + G[:3, 3]


def block_rotation(G):
    B = np.zeros((6, 6))
    B[:3, :3] = B[3:, 3:] = G[:3, :3]
    return B


def assert_metrics_equal(a, b, rtol=1e-9):
    np.testing.assert_allclose(a.singular_values, b.singular_values, rtol=rtol, atol=1e-12 * a.sigma_max)
    np.testing.assert_allclose(a.condition_number, b.condition_number, rtol=1e-7)
    np.testing.assert_allclose(a.manipulability, b.manipulability, rtol=1e-7)


# ---------------------------------------------------------------- Stewart platform

@given(seed=seeds, scale=scales)
def test_stewart_base_frame_change(seed, scale):
    rng = np.random.default_rng(seed)
    base, plat, lmin, lmax = random_stewart(rng, scale)
    hexa = hx.StewartPlatform(base, plat, lmin, lmax)
    G = random_rigid(rng, 2.0 * scale)
    moved = hx.StewartPlatform(transform_points(G, base), plat, lmin, lmax)
    T = random_pose(hexa, rng, scale)
    T2 = G @ T
    np.testing.assert_allclose(moved.inverse_kinematics(T2), hexa.inverse_kinematics(T), rtol=1e-11)
    J, J2 = hexa.jacobian(T), moved.jacobian(T2)
    np.testing.assert_allclose(J2, J @ block_rotation(G).T, atol=1e-10 * max(1.0, scale))
    assert_metrics_equal(moved.metrics(T2), hexa.metrics(T))


@given(seed=seeds, scale=scales, k=st.sampled_from([1e-3, 0.37, 2.0, 1e3]))
def test_stewart_uniform_scaling(seed, scale, k):
    rng = np.random.default_rng(seed)
    base, plat, lmin, lmax = random_stewart(rng, scale)
    hexa = hx.StewartPlatform(base, plat, lmin, lmax)
    big = hx.StewartPlatform(k * base, k * plat, k * lmin, k * lmax)
    T = random_pose(hexa, rng, scale)
    Tk = T.copy()
    Tk[:3, 3] *= k
    np.testing.assert_allclose(big.inverse_kinematics(Tk), k * hexa.inverse_kinematics(T), rtol=1e-11)
    J, Jk = hexa.jacobian(T), big.jacobian(Tk)
    np.testing.assert_allclose(Jk[:, :3], J[:, :3], atol=1e-11)                 # translational: unchanged
    np.testing.assert_allclose(Jk[:, 3:], k * J[:, 3:], atol=1e-11 * k * scale)  # rotational: times k
    assert big.characteristic_length == pytest.approx(k * hexa.characteristic_length, rel=1e-12)
    assert_metrics_equal(big.metrics(Tk), hexa.metrics(T))  # default length scales with the geometry
    # With the same (unscaled) length the rotational columns differ by k: the metrics do change.
    raw, raw_k = hx.kinematic_metrics(J, 1.0), hx.kinematic_metrics(Jk, 1.0)
    np.testing.assert_allclose(raw_k.manipulability, k**3 * raw.manipulability, rtol=1e-7)


@given(seed=seeds, perm=st.permutations(range(6)))
def test_stewart_leg_permutation(seed, perm):
    rng = np.random.default_rng(seed)
    base, plat, lmin, lmax = random_stewart(rng)
    perm = list(perm)
    hexa = hx.StewartPlatform(base, plat, lmin, lmax)
    shuffled = hx.StewartPlatform(base[perm], plat[perm], lmin, lmax)
    poses = np.stack([random_pose(hexa, rng) for _ in range(4)])
    np.testing.assert_array_equal(shuffled.inverse_kinematics(poses), hexa.inverse_kinematics(poses)[:, perm])
    np.testing.assert_array_equal(shuffled.jacobian(poses), hexa.jacobian(poses)[:, perm, :])
    m, ms = hexa.metrics(poses), shuffled.metrics(poses)
    np.testing.assert_allclose(ms["singular_values"], m["singular_values"], rtol=1e-12)
    np.testing.assert_array_equal(shuffled.reachable(poses), hexa.reachable(poses))


# ---------------------------------------------------------------- guideway hexapod

def random_guideway(rng, scale=1.0):
    p = dict(strut_length=rng.uniform(60, 80), outer_radius=rng.uniform(65, 85), inner_radius=rng.uniform(5, 15),
             height=rng.uniform(10, 30), rail_distance=rng.uniform(0, 5), platform_radius=rng.uniform(25, 35),
             beta=np.radians(rng.uniform(0, 40)))
    model = hx.GuidewayHexapod.from_parameters(**p)
    return (model.guide_start * scale / 70, model.guide_end * scale / 70,
            model.platform_anchors * scale / 70, model.strut_length * scale / 70)


@given(seed=seeds, scale=scales)
def test_guideway_base_frame_change(seed, scale):
    rng = np.random.default_rng(seed)
    start, end, plat, l = random_guideway(rng, scale)
    g = hx.GuidewayHexapod(start, end, plat, l)
    G = random_rigid(rng, scale)
    moved = hx.GuidewayHexapod(transform_points(G, start), transform_points(G, end), plat, l)
    T = random_pose(g, rng, scale, position=0.02, angle=0.05)
    T2 = G @ T
    np.testing.assert_allclose(moved.inverse_kinematics(T2), g.inverse_kinematics(T), rtol=1e-8, atol=1e-10)
    J, J2 = g.jacobian(T), moved.jacobian(T2)
    np.testing.assert_allclose(J2, J @ block_rotation(G).T, rtol=1e-7, atol=1e-9 * np.abs(J).max())
    assert_metrics_equal(moved.metrics(T2), g.metrics(T), rtol=1e-7)


@given(seed=seeds, k=st.sampled_from([1e-3, 0.37, 2.0, 1e3]))
def test_guideway_uniform_scaling(seed, k):
    rng = np.random.default_rng(seed)
    start, end, plat, l = random_guideway(rng)
    g = hx.GuidewayHexapod(start, end, plat, l)
    big = hx.GuidewayHexapod(k * start, k * end, k * plat, k * l)
    T = random_pose(g, rng, position=0.02, angle=0.05)
    Tk = T.copy()
    Tk[:3, 3] *= k
    np.testing.assert_allclose(big.inverse_kinematics(Tk), g.inverse_kinematics(T), rtol=1e-9, atol=1e-11)  # s: unitless
    J, Jk = g.jacobian(T), big.jacobian(Tk)
    tol = 1e-8 * np.abs(J).max()
    np.testing.assert_allclose(Jk[:, :3], J[:, :3], atol=tol)
    np.testing.assert_allclose(Jk[:, 3:], k * J[:, 3:], atol=k * tol)
    assert_metrics_equal(big.metrics(Tk), g.metrics(T), rtol=1e-7)


@given(seed=seeds, perm=st.permutations(range(6)))
def test_guideway_leg_permutation(seed, perm):
    rng = np.random.default_rng(seed)
    start, end, plat, l = random_guideway(rng)
    perm = list(perm)
    g = hx.GuidewayHexapod(start, end, plat, l)
    shuffled = hx.GuidewayHexapod(start[perm], end[perm], plat[perm], l)
    poses = np.stack([random_pose(g, rng, position=0.02, angle=0.05) for _ in range(4)])
    np.testing.assert_array_equal(shuffled.inverse_kinematics(poses), g.inverse_kinematics(poses)[:, perm])
    np.testing.assert_array_equal(shuffled.jacobian(poses), g.jacobian(poses)[:, perm, :])
    np.testing.assert_allclose(shuffled.metrics(poses)["condition_number"], g.metrics(poses)["condition_number"],
                               rtol=1e-10)


# ---------------------------------------------------------------- forward kinematics round trips

@given(seed=seeds, scale=scales)
def test_stewart_ik_fk_round_trip(seed, scale):
    """IK -> FK from a nearby guess returns the pose (Newton on SO(3), the default), on random 6-6
    geometries of any size; the reported residual is the real one."""
    rng = np.random.default_rng(seed)
    base, plat, lmin, lmax = random_stewart(rng, scale)
    hexa = hx.StewartPlatform(base, plat, lmin, lmax)
    T = random_pose(hexa, rng, scale)
    q = hexa.inverse_kinematics(T)
    guess = hx.retract(T, np.concatenate([rng.uniform(-0.01, 0.01, 3) * scale, rng.uniform(-0.01, 0.01, 3)]))
    r = hx.ForwardKinematics(hexa).solve(q, guess)
    assert r.status in (hx.Status.OK, hx.Status.NEAR_SINGULAR)
    assert np.abs(hexa.inverse_kinematics(r.pose) - q).max() <= r.residual_norm + 1e-12 * scale
    err = hx.pose_error(r.pose, T)
    assert np.abs(err[:3]).max() <= 1e-8 * scale and np.abs(err[3:]).max() <= 1e-8


@given(seed=seeds, perm=st.permutations(range(6)))
def test_fk_is_independent_of_the_leg_order(seed, perm):
    rng = np.random.default_rng(seed)
    base, plat, lmin, lmax = random_stewart(rng)
    perm = list(perm)
    hexa = hx.StewartPlatform(base, plat, lmin, lmax)
    shuffled = hx.StewartPlatform(base[perm], plat[perm], lmin, lmax)
    T = random_pose(hexa, rng)
    q = hexa.inverse_kinematics(T)
    guess = hx.retract(T, np.full(6, 0.005))
    a = hx.ForwardKinematics(hexa).solve(q, guess)
    b = hx.ForwardKinematics(shuffled).solve(q[perm], guess)
    assert a.status == b.status
    np.testing.assert_allclose(b.pose, a.pose, atol=1e-10)


@given(seed=seeds)
def test_fk_is_invariant_under_a_base_frame_change(seed):
    rng = np.random.default_rng(seed)
    base, plat, lmin, lmax = random_stewart(rng)
    hexa = hx.StewartPlatform(base, plat, lmin, lmax)
    G = random_rigid(rng, 2.0)
    moved = hx.StewartPlatform(transform_points(G, base), plat, lmin, lmax)
    T = random_pose(hexa, rng)
    q = hexa.inverse_kinematics(T)
    guess = hx.retract(T, np.full(6, 0.005))
    a = hx.ForwardKinematics(hexa).solve(q, guess)
    b = hx.ForwardKinematics(moved).solve(q, G @ guess)
    assert a.status == b.status
    np.testing.assert_allclose(b.pose, G @ a.pose, atol=1e-9)
