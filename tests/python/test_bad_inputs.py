"""The bad-input catalogue (docs/bad_inputs.md), Python side: every row of the catalogue that goes
through the bindings is one case here, with the exact error type and message (or the NaN row)."""

import numpy as np
import pytest

import hexapod as hx

S = hx.StewartPlatform.paper_type1()
S66 = hx.StewartPlatform.from_parameters(alpha=0.3, beta=0.4)  # six distinct joints per side
G = hx.GuidewayHexapod.paper_type2()
HOME = S.home_pose()
NOT_A_POSE = r"not a valid pose \(non-finite entries, or a 4x4 matrix that is not rigid"
POSE_SHAPE = r"expected shape \(4, 4\), \(N, 4, 4\), \(6,\) or \(N, 6\) \[x, y, z, roll, pitch, yaw\]; got "


def with_entry(T, index, value):
    T = np.array(T, dtype=float)
    T[index] = value
    return T


# ------------------------------------------------------------------ poses (every pose entry point)

POSE_METHODS = ["inverse_kinematics", "jacobian", "metrics", "check_constraints", "reachable"]

BAD_POSES = [
    ("nan translation", with_entry(HOME, (0, 3), np.nan), "poses: " + NOT_A_POSE),
    ("inf rotation", with_entry(HOME, (1, 1), np.inf), "poses: " + NOT_A_POSE),
    ("nan rotation", with_entry(HOME, (2, 2), np.nan), "poses: " + NOT_A_POSE),
    ("non-orthonormal", with_entry(HOME, (0, 1), 0.01), "poses: " + NOT_A_POSE),
    ("reflection", np.diag([1.0, 1.0, -1.0, 1.0]), "poses: " + NOT_A_POSE),
    ("bad last row", with_entry(HOME, (3, 0), 0.5), "poses: " + NOT_A_POSE),
    ("nan xyz-rpy", np.array([0, 0, 60, np.nan, 0, 0]), "poses: " + NOT_A_POSE),
    ("3x3", np.eye(3), "poses: " + POSE_SHAPE + r"\(3, 3\)"),
    ("(N,4,3)", np.zeros((2, 4, 3)), "poses: " + POSE_SHAPE + r"\(2, 4, 3\)"),
    ("(5,)", np.zeros(5), "poses: " + POSE_SHAPE + r"\(5,\)"),
    ("string", "pose", "poses: expected an array of numbers, got str"),
    ("None", None, "poses: expected an array of numbers, got None"),
    ("complex", HOME.astype(complex), "poses: expected real numbers, got a complex array"),
]


@pytest.mark.parametrize("model", [S, G], ids=["stewart", "guideway"])
@pytest.mark.parametrize("method", POSE_METHODS)
@pytest.mark.parametrize("label,pose,message", BAD_POSES, ids=[b[0] for b in BAD_POSES])
def test_bad_pose_raises_with_message(model, method, label, pose, message):
    with pytest.raises(hx.HexapodError, match="^" + message):
        getattr(model, method)(pose)


def test_bad_pose_in_a_batch_names_its_index():
    poses = np.stack([HOME, HOME, with_entry(HOME, (2, 3), np.inf)])
    with pytest.raises(hx.HexapodError, match=r"^poses\[2\]: " + NOT_A_POSE):
        S.inverse_kinematics(poses)


@pytest.mark.parametrize("entry", [(i, j) for i in range(4) for j in range(4)])
def test_nan_anywhere_in_a_batch_matrix_is_refused(entry):
    """Every entry of every matrix is checked, also when the others are fine (a NaN once slipped past
    a max() over the rigidity defects and the IK answered with stale lengths)."""
    poses = np.stack([HOME, with_entry(HOME, entry, np.nan)])
    for method in POSE_METHODS:
        with pytest.raises(hx.HexapodError, match=r"^poses\[1\]: " + NOT_A_POSE):
            getattr(S, method)(poses)


def test_accepted_dtypes_and_layouts_are_converted():
    """float32, ints, nested lists and non-contiguous views are poses too (converted to float64)."""
    expected = S.inverse_kinematics(HOME)
    for variant in (HOME.astype(np.float32), HOME.tolist(), np.asfortranarray(HOME),
                    np.stack([HOME, HOME])[:, :, :][0]):
        np.testing.assert_allclose(S.inverse_kinematics(variant), expected, rtol=1e-6)
    assert S.inverse_kinematics(np.eye(4, dtype=np.int32)).shape == (6,)
    assert S.inverse_kinematics(np.zeros((0, 4, 4))).shape == (0, 6)  # empty batch: empty answer


# ------------------------------------------------------------------ out-of-stroke, unreachable, singular

def test_out_of_stroke_lengths_are_returned_and_flagged():
    far = with_entry(HOME, (2, 3), HOME[2, 3] + 100.0)
    q = S.inverse_kinematics(far)
    assert np.isfinite(q).all() and (q > S.max_length).all()
    assert S.check_constraints(far) == hx.Constraint.STROKE
    assert not S.reachable(far)


def test_guideway_unreachable_gives_nan_sliders_and_no_jacobian():
    high = with_entry(G.home_pose(), (2, 3), 600.0)
    assert np.isnan(G.inverse_kinematics(high)).all()
    assert G.check_constraints(high) == hx.Constraint.SLIDER
    with pytest.raises(hx.HexapodError, match=r"^jacobian: no answer at this pose \(singular or unreachable\)"):
        G.jacobian(high)
    with pytest.raises(hx.HexapodError, match=r"^metrics: no answer at this pose"):
        G.metrics(high)
    batch = G.jacobian(np.stack([G.home_pose(), high]))
    assert np.isfinite(batch[0]).all() and np.isnan(batch[1]).all()


# ------------------------------------------------------------------ metrics options

@pytest.mark.parametrize("length", [0.0, -1.0, np.nan, np.inf])
def test_bad_characteristic_length(length):
    with pytest.raises(hx.HexapodError, match=r"^characteristic_length must be finite and > 0"):
        S.metrics(HOME, characteristic_length=length)
    with pytest.raises(hx.HexapodError, match=r"^characteristic_length must be finite and > 0"):
        hx.kinematic_metrics(np.eye(6), length)


def test_characteristic_length_of_the_wrong_type():
    with pytest.raises(hx.HexapodError, match=r"^characteristic_length: expected a number, got str"):
        S.metrics(HOME, characteristic_length="1")


def test_kinematic_metrics_bad_matrices():
    with pytest.raises(hx.HexapodError, match=r"^jacobian: expected shape \(6, 6\) or \(N, 6, 6\); got \(6, 5\)"):
        hx.kinematic_metrics(np.zeros((6, 5)))
    with pytest.raises(hx.HexapodError, match=r"^jacobian: must be finite"):
        hx.kinematic_metrics(with_entry(np.eye(6), (0, 0), np.nan))
    batch = hx.kinematic_metrics(np.stack([np.eye(6), np.full((6, 6), np.inf)]))
    assert batch["condition_number"][0] == 1.0 and np.isnan(batch["condition_number"][1])
    singular = hx.kinematic_metrics(np.diag([1.0, 1, 1, 1, 1, 0]))
    assert singular.condition_number == np.inf and singular.sigma_min == 0.0 and singular.manipulability == 0.0
    tiny = hx.kinematic_metrics(np.eye(6), 1e-310)  # columns overflow: NaN, not "singular"
    assert np.isnan(tiny.condition_number)


# ------------------------------------------------------------------ geometry (set-up path)

def stewart(**changes):
    args = dict(base_anchors=S.base_anchors, platform_anchors=S.platform_anchors, min_length=45.0, max_length=85.0)
    args.update(changes)
    return hx.StewartPlatform(**args)


STEWART_BAD = [
    ("anchor shape", dict(base_anchors=np.zeros((5, 3))), r"base_anchors: expected shape \(6, 3\), one row per leg; got \(5, 3\)"),
    ("anchor nan", dict(platform_anchors=with_entry(S.platform_anchors, (2, 0), np.nan)), r"platform_anchors\[2\] is not finite"),
    ("anchor huge", dict(base_anchors=S.base_anchors * 1e99), r"base_anchors\[0\] exceeds the largest accepted coordinate 1e100"),
    ("collinear", dict(base_anchors=np.column_stack([np.arange(6.0), 2 * np.arange(6.0), np.zeros(6)])),
     r"base_anchors: the anchors are collinear or coincident"),
    ("3 legs one joint", dict(base_anchors=np.array([S.base_anchors[0]] * 3 + list(S.base_anchors[3:]))),
     r"base_anchors: 3 legs share the anchor .*coincident anchors"),
    ("duplicated leg", dict(platform_anchors=np.array([S66.platform_anchors[0]] * 2 + list(S66.platform_anchors[2:])),
                            base_anchors=np.array([S66.base_anchors[0]] * 2 + list(S66.base_anchors[2:]))),
     r"legs 0 and 1 join the same two anchors \(duplicated leg\)"),
    ("lengths nan", dict(max_length=np.nan), r"min_length and max_length must be finite \(got 45, nan\)"),
    ("min negative", dict(min_length=-1.0), r"min_length must be >= 0 \(got -1\)"),
    ("max <= min", dict(min_length=90.0), r"max_length must be greater than min_length \(got min_length = 90, max_length = 85\)"),
    ("max huge", dict(max_length=1e101), r"max_length exceeds the largest accepted length 1e100"),
    ("tool shape", dict(tool_offset=[0.0, 0.0]), r"tool_offset: expected shape \(3,\); got \(2,\)"),
    ("tool nan", dict(tool_offset=[0.0, 0.0, np.nan]), r"tool_offset is not finite"),
]


@pytest.mark.parametrize("label,changes,message", STEWART_BAD, ids=[b[0] for b in STEWART_BAD])
def test_bad_stewart_geometry(label, changes, message):
    with pytest.raises(hx.HexapodError, match="^" + message):
        stewart(**changes)


PARAMETER_BAD = [
    (hx.StewartPlatform.from_parameters, dict(base_radius=0.0), r"base_radius \(r1\) must be finite and > 0 \(got 0\)"),
    (hx.StewartPlatform.from_parameters, dict(platform_radius=np.inf), r"platform_radius \(r2\) must be finite and > 0"),
    (hx.StewartPlatform.from_parameters, dict(alpha=2.5), r"alpha must lie in \[0, 120\) degrees"),
    (hx.StewartPlatform.from_parameters, dict(beta=-0.1), r"beta must lie in \[0, 120\) degrees"),
    (hx.StewartPlatform.from_parameters, dict(tool_length=np.nan), r"tool_length is not finite"),
    (hx.StewartPlatform.from_parameters, dict(joint_half_angle=0.0), r"joint_limits.base_half_angle must be > 0"),
    (hx.StewartPlatform.from_parameters, dict(strut_diameter=-1.0), r"joint_limits.strut_diameter must be finite and >= 0"),
    (hx.GuidewayHexapod.from_parameters, dict(strut_length=0.0), r"strut_length \(l\) must be finite and > 0"),
    (hx.GuidewayHexapod.from_parameters, dict(inner_radius=-1.0), r"inner_radius \(r12\) must be finite and > 0"),
    (hx.GuidewayHexapod.from_parameters, dict(rail_distance=50.0), r"rail_distance \(d\) must lie in \[0, 2 min\(r11, r12\)\)"),
    (hx.GuidewayHexapod.from_parameters, dict(height=np.nan), r"height \(h\) is not finite"),
    (hx.GuidewayHexapod.from_parameters, dict(beta=3.0), r"beta must lie in \[0, 120\) degrees"),
]


@pytest.mark.parametrize("factory,changes,message", PARAMETER_BAD, ids=[f"{i}" for i in range(len(PARAMETER_BAD))])
def test_bad_parameters(factory, changes, message):
    with pytest.raises(hx.HexapodError, match="^" + message):
        factory(**changes)


def guideway(**changes):
    args = dict(guide_start=G.guide_start, guide_end=G.guide_end, platform_anchors=G.platform_anchors,
                strut_length=70.0)
    args.update(changes)
    return hx.GuidewayHexapod(**args)


GUIDEWAY_BAD = [
    ("zero length", dict(guide_end=np.array(list(G.guide_end[:2]) + [G.guide_start[2]] + list(G.guide_end[3:]))),
     r"guideway 2 has zero length \(guide_start == guide_end\)"),
    ("end nan", dict(guide_start=with_entry(G.guide_start, (4, 1), np.nan)), r"guideway 4 has a non-finite end point"),
    ("end huge", dict(guide_end=with_entry(G.guide_end, (0, 2), -1e300)),
     r"guideway 0 has an end point beyond the largest accepted coordinate 1e100"),
    ("strut inf", dict(strut_length=np.inf), r"strut_length must be finite, > 0 and <= 1e100 \(got inf\)"),
    ("strut zero", dict(strut_length=0.0), r"strut_length must be finite, > 0 and <= 1e100 \(got 0\)"),
    ("shape", dict(guide_start=np.zeros((6, 2))), r"guide_start: expected shape \(6, 3\), one row per leg; got \(6, 2\)"),
]


@pytest.mark.parametrize("label,changes,message", GUIDEWAY_BAD, ids=[b[0] for b in GUIDEWAY_BAD])
def test_bad_guideway_geometry(label, changes, message):
    with pytest.raises(hx.HexapodError, match="^" + message):
        guideway(**changes)


def test_bad_branch_is_a_type_error():
    with pytest.raises(TypeError):
        guideway(branch=5)


def test_bad_joint_limits():
    with pytest.raises(hx.HexapodError, match=r"^joint_limits.base_axes\[0\] must be a finite unit vector"):
        hx.JointLimits(base_axes=np.zeros((6, 3)))
    with pytest.raises(hx.HexapodError, match=r"^joint_limits.platform_half_angle must be > 0 \(got nan\)"):
        hx.JointLimits(platform_half_angle=np.nan)


def test_bad_sliders():
    with pytest.raises(hx.HexapodError, match=r"^sliders: expected shape \(6,\), one value per leg; got \(5,\)"):
        G.slider_points([0.5] * 5)
    with pytest.raises(hx.HexapodError, match=r"^sliders: must be finite"):
        G.slider_points([np.nan] * 6)
    with pytest.raises(hx.HexapodError, match=r"^slider parameters must be finite"):
        G.equivalent_stewart([np.nan] * 6)


# ------------------------------------------------------------------ pose helpers

def test_bad_pose_helper_arguments():
    with pytest.raises(hx.HexapodError, match=r"^translation: expected shape \(3,\) or \(N, 3\); got \(2,\)"):
        hx.pose_from_rpy([0, 0], [0, 0, 0])
    with pytest.raises(hx.HexapodError, match=r"^rotation: not a rotation matrix"):
        hx.so3_log(np.zeros((3, 3)))
    with pytest.raises(hx.HexapodError, match=r"^rotation_vector: must be finite"):
        hx.so3_exp([np.nan, 0, 0])
    with pytest.raises(hx.HexapodError, match=r"^quaternion: must be finite and non-zero"):
        hx.rotation_from_quaternion([0, 0, 0, 0])
    with pytest.raises(hx.HexapodError, match=r"^twist: expected shape \(6,\) as \(v, w\); got \(5,\)"):
        hx.retract(HOME, [0, 0, 0, 0, 0])
    R = hx.so3_exp([1e200, 0, 0])  # a huge rotation vector is still a rotation (angle mod 2 pi)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
