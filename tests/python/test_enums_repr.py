"""Real enums with one spelling, keyword-only options constructors, and reprs that show the values."""
import enum
import math
import pickle
import re

import numpy as np
import pytest

import hexapod as hx
from hexapod import _core
from value_instances import instances

ENUMS = sorted(name for name, value in vars(_core).items() if isinstance(value, type) and issubclass(value, enum.Enum))
#: Codes that batch calls also return as int arrays: IntEnum, so `codes == Status.OK` works.
INT_ENUMS = {"Status", "TrackStatus", "Constraint", "PointLimit", "CalibrationStatus", "MoveLimit"}
OPTIONS = {"FkOptions": hx.FkOptions, "TrackerOptions": hx.TrackerOptions, "WorkspaceOptions": hx.WorkspaceOptions,
           "CalibrationOptions": hx.CalibrationOptions, "CandidateOptions": hx.CandidateOptions}


def test_every_enum_is_found():
    expected = {"Status", "Constraint", "SliderBranch", "Formulation", "Algorithm", "PointLimit", "Predictor",
                "TrackStatus", "PaperTrajectory", "CalibrationResidual", "CalibrationLoss", "CalibrationStatus",
                "MoveLimit", "Frame"} | ({"NloptAlgorithm"} if hasattr(_core, "NloptAlgorithm") else set())
    assert set(ENUMS) == expected


@pytest.mark.parametrize("name", ENUMS)
def test_enums_are_real_enums_with_upper_case_members(name):
    cls = getattr(_core, name)
    assert issubclass(cls, enum.IntEnum if name in INT_ENUMS else enum.Enum)
    assert len(cls) >= 2
    for member in cls:
        assert re.fullmatch(r"[A-Z][A-Z0-9]*(_[A-Z0-9]+)*", member.name), member.name
        assert cls[member.name] is member and cls(member.value) is member
        assert pickle.loads(pickle.dumps(member)) is member
    assert getattr(hx, name) is cls


def test_enum_values_cross_into_cpp_and_back():
    assert hx.Status.OK.has_answer and hx.Status.NEAR_SINGULAR.has_answer and not hx.Status.UNREACHABLE.has_answer
    s = hx.StewartPlatform.paper_type1()
    codes = s.check_constraints(np.array([s.home_pose()] * 2))
    assert (codes == hx.Constraint.NONE).all() and s.check_constraints(s.home_pose()) is hx.Constraint.NONE
    assert str(hx.Formulation.LENGTH_SO3) == "length_so3" and f"{hx.Algorithm.HOOKE_JEEVES}" == "hooke_jeeves"
    assert str(hx.Predictor.QUADRATIC) == "quadratic" and str(hx.SliderBranch.NEAR_END) == "near_end"
    assert np.array_equal(hx.paper_trajectory(hx.PaperTrajectory.B, 0.3), hx.paper_trajectory("B", 0.3))
    with pytest.raises(TypeError):
        hx.FkOptions(formulation=0)  # a plain int is not a Formulation
    g = hx.GuidewayHexapod.paper_type2()
    assert g.branch is hx.SliderBranch.NEAR_START
    assert hx.MoveLimit.MAX_STROKE.label == "max_stroke" and hx.MoveLimit.NONE == 0 and str(hx.Frame.TOOL) == "tool"
    frames = hx.Frames(T_platform_tool=hx.pose_from_xyz_rpy([0.0, 0.0, 5.0, 0.2, 0.0, 0.0]))
    delta = hx.pose_from_xyz_rpy([1.0, 0.0, 0.0, 0.0, 0.1, 0.0])
    home = hx.StewartPlatform.paper_type1().home_pose()
    assert np.array_equal(frames.displace(home, delta, hx.Frame.TOOL), frames.displace(home, delta, "tool"))
    assert not np.array_equal(frames.displace(home, delta, hx.Frame.TOOL), frames.displace(home, delta))
    with pytest.raises(TypeError, match="nominal"):
        hx.calibrate(hx.FkOptions(), np.zeros((1, 6)), np.zeros((1, 6)))


@pytest.mark.parametrize("name", OPTIONS)
def test_options_take_every_field_as_keyword(name):
    cls = OPTIONS[name]
    default = cls()
    state = instances()[name].__getstate__()
    built = cls(**state)
    assert built == instances()[name] and built != default
    for field, value in state.items():
        assert np.array_equal(getattr(built, field), value) or (isinstance(value, float) and math.isnan(value))
    with pytest.raises(TypeError):
        cls(not_a_field=1)
    with pytest.raises(TypeError):
        cls(*list(state.values())[:1])  # keyword-only
    assert (default == 3) is False and (default != "x") is True


@pytest.mark.parametrize("call, message", [
    (lambda: hx.FkOptions(max_iterations=0), "max_iterations"),
    (lambda: hx.TrackerOptions(max_solves=0), "max_solves"),
    (lambda: hx.WorkspaceOptions(step=-1.0), "step"),
])
def test_keyword_constructors_validate(call, message):
    with pytest.raises(hx.HexapodError, match=message):
        call()


def test_options_repr_evaluates_back():
    namespace = {**vars(hx), "nan": math.nan}
    for name in OPTIONS:
        value = instances()[name]
        assert eval(repr(value), namespace) == value, repr(value)


@pytest.mark.parametrize("name", sorted(instances()))
def test_every_class_repr_shows_values(name):
    value = instances()[name]
    text = repr(value)
    assert text.startswith(type(value).__name__ + "(") and " object at 0x" not in text


def test_every_bound_class_has_a_value_repr():
    classes = {name for name, value in vars(_core).items()
               if isinstance(value, type) and not issubclass(value, (enum.Enum, Exception))}
    assert classes == set(instances()), ("a class without an instance in tests/python/value_instances.py "
                                         "(or an enum bound with py::enum_ instead of py::native_enum)")


def test_floats_are_shown_with_repr():
    s = hx.StewartPlatform.paper_type1()
    T = hx.retract(s.home_pose(), [0.3, -0.2, 0.1, 0.01, 0.02, -0.01])
    r = hx.ForwardKinematics(s).solve(s.inverse_kinematics(T), s.home_pose())
    assert r.residual_norm != 0 and r.residual_norm < 1e-10
    assert f"residual_norm={r.residual_norm!r}" in repr(r) and f"sigma_min={r.sigma_min!r}" in repr(r)
    assert "status=Status.OK" in repr(r)
