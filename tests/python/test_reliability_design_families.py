"""Bad input to the design families (hexapod.design), found by fuzz/python/fuzz_design_family.py
(docs/reliability.md, docs/bad_inputs.md): every refusal is a HexapodError (a ValueError) or a
TypeError naming the field, with a message of bounded length; nothing is silently taken as a
number that is not one, and no given value is silently dropped."""
import math

import numpy as np
import pytest

import hexapod as hx
from hexapod.design import Constraint, FunctionFamily, Parameter, TaskSpace, family_from_geometry, parse_constraint
from hexapod.geometry_io import preset

HUGE = 10 ** 400  # an int beyond the float range: float() raises OverflowError


def type1(vary=None, **kwargs):
    return family_from_geometry(preset("paper-type1"), vary, **kwargs)


def scaled_type1(**parameters):
    """A user family's function (module level, picklable): platform radius from the first value."""
    return preset("paper-type1").with_values(platform_radius=next(iter(parameters.values())))


@pytest.mark.parametrize("call, message", [
    (lambda: type1({"platform_radius": None}), r"vary\['platform_radius'\] must be a \(lower, upper\) pair"),
    (lambda: type1({"platform_radius": (10, 20, 30)}), r"vary\['platform_radius'\] must be a \(lower, upper\) pair"),
    (lambda: type1({"platform_radius": "10:30"}), r"vary\['platform_radius'\] must be a \(lower, upper\) pair"),
    (lambda: type1({"platform_radius": ("10", 30)}), "parameter platform_radius: lower bound must be a number"),
    (lambda: type1({"platform_radius": (False, True)}), "lower bound must be a number .got False"),
    (lambda: type1({5: (10, 30)}), "name must be a string .got 5"),
    (lambda: type1([("platform_radius", (10, 30))]), "vary must map parameter names to values"),
    (lambda: type1({"platform_radius": (10, 30)}, fixed=[1, 2]), "fixed must map parameter names to values"),
    (lambda: type1({"platform_radius": (10, 30)}, stroke_ratio="2"), "stroke_ratio must be a number .got '2'"),
    (lambda: type1({"platform_radius": (10, 30)}, max_base_radius="x"), "max_base_radius must be a number"),
    (lambda: family_from_geometry("paper-type1"), "needs a GeometryFile"),
    (lambda: Constraint("volume", ">=", None), "constraint on 'volume': limit must be a number .got None"),
    (lambda: parse_constraint(5), "a constraint must be a Constraint or text"),
])
def test_wrong_types_are_type_errors_naming_the_field(call, message):
    with pytest.raises(TypeError, match=message):
        call()


@pytest.mark.parametrize("call, message", [  # was OverflowError ("int too large to convert to float")
    (lambda: type1({"platform_radius": (HUGE, 30)}), "lower bound must be finite .got an integer beyond the float"),
    (lambda: type1({"min_length": (40, 50)}, stroke_ratio=HUGE), "stroke_ratio must be finite"),
    (lambda: Parameter("r", 0, HUGE), "parameter r: upper bound must be finite"),
    (lambda: type1({"platform_radius": (10, 30)}).values([HUGE]), r"design vector\[0\] must be finite"),
    (lambda: Constraint("volume", ">=", HUGE), "constraint on 'volume': limit must be finite"),
    (lambda: TaskSpace("box", (0, 0, HUGE), (1, 1, 1)), r"task space: lower\[2\] must be finite"),
    (lambda: type1({"platform_radius": (10, 30)}, max_base_radius=math.nan), "max_base_radius must be finite and > 0"),
    (lambda: TaskSpace("box", (0, 0, 0), (1e200, 1, 1)), "within \\+-1e100"),
])
def test_numbers_beyond_the_float_range_are_hexapod_errors(call, message):
    with pytest.raises(hx.HexapodError, match=message):
        call()


def test_a_design_vector_holds_real_numbers_only():
    family = type1({"platform_radius": (10, 30), "alpha_deg": (0, 60)})
    for bad, message in [(np.array([20 + 1j, 5]), "array of complex128"),  # was: the real part, a warning
                         ([True, 5], r"design vector\[0\] must be a number .got True"),  # was: 1.0
                         (["20", "5"], r"design vector\[0\] must be a number .got '20'"),  # was: 20.0
                         (np.array(["20", "5"]), "array of <U2"), ({"platform_radius": 20}, "got {'platform_radius'"),
                         ("20", "got '20'"), ([[20], [5]], r"design vector\[0\] must be a number .got \[20\]")]:
        with pytest.raises(TypeError, match=message):
            family.values(bad)
    assert family.values(np.array([20, 5], dtype=np.int32)) == {"platform_radius": 20.0, "alpha_deg": 5.0}
    assert family.values((np.float32(20.5), 5)) == {"platform_radius": 20.5, "alpha_deg": 5.0}
    # Outside the bounds is still a design (the bounds are the search box), passed through exactly.
    assert family.geometry([40.0, 70.0]).values["platform_radius"] == 40.0


def test_the_message_for_a_long_design_vector_is_short():
    with pytest.raises(hx.HexapodError, match="must hold 1 finite numbers") as error:
        type1({"platform_radius": (10, 30)}).values(np.zeros(100_000))  # was: all 100,000 zeros in the message
    assert len(str(error.value)) < 300


def test_default_bounds_of_a_negative_start_value_are_ordered():
    family = family_from_geometry(preset("paper-type2"), fixed={"height": -10.0})  # was: "lower < upper (got -5:-15)"
    i = family.names.index("height")
    assert (family.lower[i], family.upper[i]) == (-15.0, -5.0) and family.start[i] == -10.0
    family.build(family.start)
    with pytest.raises(hx.HexapodError, match="default bounds of height are relative to its start value, which is 0"):
        family_from_geometry(preset("paper-type2"), fixed={"height": 0.0})  # was: "lower < upper (got 0:0)"


def test_a_fixed_max_length_with_a_stroke_ratio_is_refused():
    """It was silently replaced by stroke_ratio * min_length."""
    with pytest.raises(hx.HexapodError, match="max_length cannot be fixed with a fixed stroke_ratio"):
        type1({"min_length": (40, 50)}, stroke_ratio=2.0, fixed={"max_length": 100.0})
    family = type1({"min_length": (40, 50)}, stroke_ratio=2.0, fixed={"tool_length": 5.0})
    assert family.geometry([42.0]).values["max_length"] == 84.0
    assert family.geometry([42.0]).values["tool_length"] == 5.0


def test_bounds_ratio_and_cap_are_stored_as_floats():
    family = type1({"base_radius": (np.int64(40), 60)}, max_base_radius=np.float32(60), stroke_ratio=2)
    p = family.parameters[0]
    assert (type(p.lower), type(p.upper), type(family.max_base_radius), type(family.stroke_ratio)) == (float,) * 4
    assert family.describe()["parameters"] == [{"name": "base_radius", "lower": 40.0, "upper": 60.0}]


def test_a_user_family_checks_its_function_result_parameters_and_start():
    params = (Parameter("r", 15, 35),)
    for result in (None, "a model", {"r": 20.0}):  # was: None returned by build(), AttributeError in geometry()
        family = FunctionFamily(lambda **p: result, params, (25.0,))
        for call in (family.build, family.geometry):
            with pytest.raises(TypeError, match="returned .*expected a StewartPlatform, a GuidewayHexapod or a Geom"):
                call([20.0])
    with pytest.raises(hx.HexapodError, match="named twice"):  # was: one parameter silently dropped
        FunctionFamily(scaled_type1, (Parameter("r", 15, 35), Parameter("r", 15, 35)), (25.0, 25.0))
    with pytest.raises(hx.HexapodError, match="start design lies outside the design bounds: r = 50"):
        FunctionFamily(scaled_type1, params, (50.0,))  # was: accepted (the search clipped it)
    with pytest.raises(TypeError, match="must be Parameter"):
        FunctionFamily(scaled_type1, ("r",), (25.0,))  # was: AttributeError
    with pytest.raises(TypeError, match="start_values must be a sequence"):
        FunctionFamily(scaled_type1, params, None)
    with pytest.raises(TypeError, match=r"start_values\[0\] \(r\) must be a number"):
        FunctionFamily(scaled_type1, params, ("25",))
    with pytest.raises(hx.HexapodError, match="name must not be empty"):
        Parameter("", 0, 1)
    family = FunctionFamily(scaled_type1, [Parameter("r", 15, 35)], [25])
    assert family.start_values == (25.0,) and family.parameters == params
    assert np.linalg.norm(np.asarray(family.build([20.0]).platform_anchors), axis=1) == pytest.approx(20.0)
