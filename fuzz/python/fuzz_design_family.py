#!/usr/bin/env python3
"""Coverage-guided fuzz target (atheris) for the design families, hexapod.design (issue #18).

The bytes choose a family and its inputs, most of them near the paper's values so that the real
branches are explored, one in eight where a geometry degenerates (paired anchors that merge, sizes
near the set-up limits 1e-180 and 1e100), one in eight hostile (NaN, +-inf, 0, negative, 1e300,
1e-320, an integer beyond the float range, a bool, a string, None, a list, a complex number):

- ``family_from_geometry`` on paper-type1 / paper-type2 with fuzzed ``vary`` bounds (also unknown
  names, wrong shapes), ``fixed`` values, ``stroke_ratio`` and ``max_base_radius``; or a
  ``FunctionFamily`` (``Parameter`` bounds, start values, a user function that returns a model, a
  GeometryFile, or a wrong type);
- a design vector (the start, inside the bounds, on them, outside, hostile elements, wrong length
  or container) to ``values`` / ``geometry`` / ``build``;
- one time in four a cheap evaluation of the design (``run_job``: one tool axis, no spin search,
  a grid of at most a few thousand points) judged by a ``Problem`` with fuzzed objectives and
  constraints.

Contract: every call returns a valid answer or raises ``hexapod.HexapodError`` / ``ValueError`` /
``TypeError`` with a message (of bounded length); never another exception, never a hang (atheris'
-timeout reports one), never a silently wrong value: a design's geometry holds exactly the given
parameter values (the fixed ones and the derived max_length too), its model has them (radii,
lengths, tool offset, against the C++ ``from_parameters`` called directly), a design vector is
accepted only if it is real numbers, a record says "ok" with finite-or-None measures or
"invalid" with a message.

Run (docs/reliability.md): PYTHONPATH=python python fuzz/python/fuzz_design_family.py \
    -atheris_runs=2000 -seed=1 /tmp/corpus fuzz/corpus/design_family
"""
import dataclasses
import json
import math
import numbers
import sys

import atheris

with atheris.instrument_imports(include=["hexapod"]):
    import numpy as np

    import hexapod
    from hexapod.design import FunctionFamily, Parameter, ParameterFamily, Problem, family_from_geometry
    from hexapod.design.objectives import MEASURES, Constraint, TaskSpace
    from hexapod.design.records import _normal
    from hexapod.design.task import DesignJob, run_job
    from hexapod.evaluation import EvaluationSettings
    from hexapod.geometry_io import GeometryFile, preset

ALLOWED = (hexapod.HexapodError, ValueError, TypeError)
MAX_MESSAGE = 1000  # an error message is a line or two, however big the input
STARTS = {"stewart": preset("paper-type1"), "guideway": preset("paper-type2")}
HOSTILE = [math.nan, math.inf, -math.inf, 0.0, -1.0, 1e300, -1e300, 1e-320, 10 ** 400, True, "12", None,
           [1.0], 1 + 1j, np.float64(math.nan), 2 ** 70]
# Values where a geometry degenerates or reaches a set-up limit: paired anchors that merge (60 or
# 120 degrees apart), the angle range's ends, sizes near 1e-180 / 1e100 (kMinGeometrySize,
# kMaxCoordinate), a tiny length.
DEGENERATE = [60.0, 120.0, 180.0, 90.0, 59.999999, 1e-9, 1e-181, 1e-179, 1e100, 2e100]


def is_real(v) -> bool:
    """What a design vector, a bound or a ratio may hold: a real number that is not a bool."""
    return isinstance(v, (numbers.Real, np.floating, np.integer)) and not isinstance(v, (bool, np.bool_))


def number(fdp, ref: float):
    """Mostly a number near ref (x 0 .. 2, sign kept), one time in eight a hostile value."""
    kind = fdp.ConsumeIntInRange(0, 15)
    if kind < 12:
        return ref * fdp.ConsumeIntInRange(0, 2000) / 1000.0 if ref else fdp.ConsumeIntInRange(-2000, 2000) / 10.0
    if kind < 14:
        return DEGENERATE[fdp.ConsumeIntInRange(0, len(DEGENERATE) - 1)]
    if kind == 14:
        return HOSTILE[fdp.ConsumeIntInRange(0, len(HOSTILE) - 1)]
    return fdp.ConsumeRegularFloat() if fdp.ConsumeBool() else fdp.ConsumeFloat()


def expect_error(error: BaseException) -> None:
    """The contract for a refusal: a documented type with a short, non-empty message."""
    if not isinstance(error, ALLOWED):
        raise error
    message = str(error)
    assert message.strip(), f"{type(error).__name__} without a message"
    assert len(message) <= MAX_MESSAGE, f"{type(error).__name__} message of {len(message)} characters"


def bounds_of(fdp, value: float):
    shape = fdp.ConsumeIntInRange(0, 15)
    if shape == 0:  # not a pair
        return number(fdp, value)
    if shape == 1:
        return (number(fdp, value), number(fdp, value), number(fdp, value))
    lo, hi = number(fdp, value), number(fdp, value)
    if shape < 8 and type(lo) is float and type(hi) is float and math.isfinite(value):  # around the value
        lo, hi = value - abs(float(lo)) / 2, value + abs(float(hi)) / 2
    return (lo, hi) if fdp.ConsumeBool() else [lo, hi]


def parameter_family(fdp):
    kind = "stewart" if fdp.ConsumeBool() else "guideway"
    spec = STARTS[kind]
    names = list(spec.values) + ["nope"]
    pick = lambda: names[fdp.ConsumeIntInRange(0, len(names) - 1)]  # noqa: E731
    ref = lambda name: spec.values.get(name, 1.0)  # noqa: E731
    fixed = {pick(): None for _ in range(fdp.ConsumeIntInRange(0, 2))}
    fixed = {name: number(fdp, ref(name)) for name in fixed} or None
    vary = None
    if fdp.ConsumeIntInRange(0, 3):
        vary = {pick(): None for _ in range(fdp.ConsumeIntInRange(0, 4))}
        vary = {name: bounds_of(fdp, ref(name)) for name in vary}
    stroke = number(fdp, 1.9) if fdp.ConsumeIntInRange(0, 3) == 0 else None
    max_base = number(fdp, 60.0) if fdp.ConsumeIntInRange(0, 3) == 0 else None
    try:
        family = family_from_geometry(spec, vary, stroke_ratio=stroke, max_base_radius=max_base, fixed=fixed)
    except Exception as error:  # noqa: BLE001  (the contract decides)
        expect_error(error)
        return None
    assert isinstance(family, ParameterFamily)
    # The family describes exactly what was asked for.
    assert family.start_geometry.type == kind
    if vary is not None:
        assert family.names == list(vary), (family.names, vary)
        for p, (lo, hi) in zip(family.parameters, vary.values()):
            assert is_real(lo) and is_real(hi) and (p.lower, p.upper) == (float(lo), float(hi)), (p, lo, hi)
    for name, value in (fixed or {}).items():
        assert is_real(value) and family.start_geometry.values[name] == float(value), (name, value)
    assert family.stroke_ratio is None or (is_real(stroke) and family.stroke_ratio == float(stroke))
    json.dumps(family.describe(), allow_nan=False)  # stored with a run: plain, finite JSON
    return family, fixed or {}


@dataclasses.dataclass(frozen=True)
class Maker:
    """A user family's function: the paper type 1 with its first parameter as the platform radius,
    as a model or a GeometryFile, or a wrong return type."""

    returns: int

    def __call__(self, **parameters):
        radius = next(iter(parameters.values()), 25.0)
        spec = STARTS["stewart"].with_values(platform_radius=radius)
        return [spec.build(), spec, None, "a model", parameters][self.returns]


def function_family(fdp):
    n = fdp.ConsumeIntInRange(0, 3)
    names = ["r", "s", "t", "r", 5, ""]
    try:
        parameters = []
        for _ in range(n):
            name = names[fdp.ConsumeIntInRange(0, len(names) - 1)] if fdp.ConsumeIntInRange(0, 3) == 0 else \
                "rst"[len(parameters)]
            lo, hi = bounds_of(fdp, 25.0) if fdp.ConsumeIntInRange(0, 3) == 0 else (15.0, 35.0)
            parameters.append(Parameter(name, lo, hi))
        start = tuple(number(fdp, 25.0) if fdp.ConsumeIntInRange(0, 3) == 0 else 25.0
                      for _ in range(n + (fdp.ConsumeIntInRange(0, 7) == 0)))
        returns = fdp.ConsumeIntInRange(0, 4) if fdp.ConsumeIntInRange(0, 3) == 0 else fdp.ConsumeIntInRange(0, 1)
        family = FunctionFamily(Maker(returns), tuple(parameters), start, name="fuzz")
    except Exception as error:  # noqa: BLE001
        expect_error(error)
        return None
    names = family.names
    assert all(isinstance(name, str) and name for name in names) and len(set(names)) == len(names), names
    assert len(family.start) == len(names) and np.all(family.lower <= family.start), family
    assert np.all(family.start <= family.upper), family
    json.dumps(family.describe(), allow_nan=False)
    return family, {}


def design_vector(fdp, family):
    lower, upper, n = family.lower, family.upper, len(family.parameters)
    kind = fdp.ConsumeIntInRange(0, 11)
    if kind <= 1:
        x = list(family.start)
    elif kind <= 5:
        x = [lo + (hi - lo) * fdp.ConsumeIntInRange(0, 1000) / 1000.0 for lo, hi in zip(lower, upper)]
    elif kind == 6:
        x = [(lo if fdp.ConsumeBool() else hi) for lo, hi in zip(lower, upper)]
    elif kind == 7:  # outside the bounds: still a design (the bounds are the search box)
        x = [hi + (hi - lo) * fdp.ConsumeIntInRange(1, 100) / 10.0 for lo, hi in zip(lower, upper)]
    elif kind == 8:
        x = [number(fdp, v) for v in family.start]
    elif kind == 9:  # wrong length
        x = [number(fdp, 1.0) for _ in range(fdp.ConsumeIntInRange(0, 2 * n + 2))]
    else:  # wrong container or element type
        x = [list(family.start), {"a": 1.0}, "1.0", None, np.array(family.start, dtype=complex),
             np.array(family.start, dtype=np.float32), np.array(family.start).astype(str), (),
             np.array(family.start, dtype=object), 3.0, np.ones((n, 1)),
             np.zeros(fdp.ConsumeIntInRange(0, 5000))][fdp.ConsumeIntInRange(0, 11)]
        if isinstance(x, list):
            x = tuple(x)
    return x


def as_reals(x):
    """The design vector as floats if every element is a real number (else None)."""
    if isinstance(x, (str, bytes, dict)) or not hasattr(x, "__len__"):
        return None
    items = list(np.asarray(x).ravel()) if isinstance(x, np.ndarray) else list(x)
    if isinstance(x, np.ndarray) and x.ndim != 1:
        return None
    if not all(is_real(v) for v in items):
        return None
    try:
        return [float(v) for v in items]
    except OverflowError:  # an integer beyond the float range: not a design value
        return None


def check_values(family, x):
    """values(x): the names with exactly the given numbers, or an error for anything else."""
    reals = as_reals(x)
    try:
        values = family.values(x)
    except Exception as error:  # noqa: BLE001
        expect_error(error)
        return None
    assert reals is not None, f"accepted a design vector of non-real (or unrepresentable) numbers: {x!r}"
    assert len(reals) == len(family.parameters) and all(math.isfinite(v) for v in reals), x
    assert values == dict(zip(family.names, reals)), (values, x)
    return values


def close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-12 * max(abs(a), abs(b), 1e-300)


def check_model(model, values: dict, kind: str) -> None:
    """The built model has the design's values: against the C++ constructor called directly and
    against the geometry's own radii and lengths."""
    rad = math.radians
    v = values
    if kind == "stewart":
        direct = hexapod.StewartPlatform.from_parameters(
            base_radius=v["base_radius"], platform_radius=v["platform_radius"], alpha=rad(v["alpha_deg"]),
            beta=rad(v["beta_deg"]), min_length=v["min_length"], max_length=v["max_length"],
            joint_half_angle=rad(v["joint_half_angle_deg"]), tool_length=v["tool_length"],
            strut_diameter=v["strut_diameter"])
        assert isinstance(model, hexapod.StewartPlatform), type(model)
        np.testing.assert_array_equal(model.base_anchors, direct.base_anchors)
        assert (model.min_length, model.max_length) == (v["min_length"], v["max_length"])
        for r in np.linalg.norm(np.asarray(model.base_anchors), axis=1):
            assert close(r, v["base_radius"]), (r, v)
    else:
        direct = hexapod.GuidewayHexapod.from_parameters(
            strut_length=v["strut_length"], outer_radius=v["outer_radius"], inner_radius=v["inner_radius"],
            height=v["height"], rail_distance=v["rail_distance"], platform_radius=v["platform_radius"],
            beta=rad(v["beta_deg"]), tool_length=v["tool_length"], joint_half_angle=rad(v["joint_half_angle_deg"]),
            strut_diameter=v["strut_diameter"])
        assert isinstance(model, hexapod.GuidewayHexapod), type(model)
        np.testing.assert_array_equal(model.guide_start, direct.guide_start)
        np.testing.assert_array_equal(model.guide_end, direct.guide_end)
        assert model.strut_length == v["strut_length"]
        for r in np.linalg.norm(np.asarray(model.guide_start), axis=1):
            assert close(r, v["outer_radius"]), (r, v)
        assert np.all(np.asarray(model.guide_end)[:, 2] == v["height"]), v
    np.testing.assert_array_equal(model.platform_anchors, direct.platform_anchors)
    for r in np.linalg.norm(np.asarray(model.platform_anchors), axis=1):
        assert close(r, v["platform_radius"]), (r, v)
    assert np.asarray(model.tool_offset).tolist() == [0.0, 0.0, v["tool_length"]]
    assert model.joint_limits.strut_diameter == v["strut_diameter"]


def check_design(family, fixed: dict, x, values: dict):
    """geometry(x) and build(x): the given values, the fixed ones and the derived ones."""
    try:
        spec = family.geometry(x)
        model = family.build(x)
    except Exception as error:  # noqa: BLE001
        expect_error(error)
        return None
    assert isinstance(spec, GeometryFile), type(spec)
    if isinstance(family, ParameterFamily):
        expected = dict(family.start_geometry.values, **values)
        if family.stroke_ratio is not None:
            expected["max_length"] = family.stroke_ratio * expected["min_length"]
        assert spec.values == expected, (spec.values, expected)
        for name, value in fixed.items():
            assert name in values or spec.values[name] == float(value), (name, value, spec.values)
        check_model(model, spec.values, spec.type)
    else:
        radius = next(iter(values.values()), 25.0)
        assert isinstance(model, hexapod.StewartPlatform), type(model)
        for r in np.linalg.norm(np.asarray(model.platform_anchors), axis=1):
            assert close(r, radius), (r, radius)
    return model


def model_scale(model) -> float:
    rows = [model.platform_anchors] + ([model.base_anchors] if hasattr(model, "base_anchors") else
                                       [model.guide_start, model.guide_end])
    lengths = [model.max_length] if hasattr(model, "max_length") else [model.strut_length]
    return max([float(np.abs(np.asarray(r)).max()) for r in rows] + lengths)


def check_evaluation(fdp, family, x, model):
    """A cheap evaluation judged by a fuzzed Problem: a record "ok" or "invalid", never a crash."""
    measures = list(MEASURES)
    objectives = [measures[fdp.ConsumeIntInRange(0, len(measures) - 2)] for _ in range(fdp.ConsumeIntInRange(1, 2))]
    if fdp.ConsumeIntInRange(0, 7) == 0:
        objectives.append(["nope", 5, None][fdp.ConsumeIntInRange(0, 2)])
    constraints = []
    for _ in range(fdp.ConsumeIntInRange(0, 2)):
        name = measures[fdp.ConsumeIntInRange(0, len(measures) - 2)]
        limit = "start" if fdp.ConsumeIntInRange(0, 3) == 0 else number(fdp, 10.0)
        constraints.append((name, "<=" if fdp.ConsumeBool() else ">=", limit, fdp.ConsumeBool()))
    step = model_scale(model) * fdp.ConsumeIntInRange(25, 100) / 100.0
    settings = EvaluationSettings(step=step, tilt_levels=0, spin_search=False, threads=1)
    try:
        constraints = [f"{name}{op}{limit}" if as_text else Constraint(name, op, limit)
                       for name, op, limit, as_text in constraints]
        problem = Problem.make(family, objectives, constraints, settings=settings)
    except Exception as error:  # noqa: BLE001
        expect_error(error)
        return
    record = run_job(DesignJob(family, tuple(x), problem.settings, problem.measures))
    assert record["status"] in ("ok", "invalid"), record
    if record["status"] == "invalid":
        assert record["error"].strip() and len(record["error"]) <= MAX_MESSAGE, record["error"]
    else:
        for m in problem.measures:
            value = record["values"][m]
            assert value is None or (isinstance(value, float) and math.isfinite(value)), (m, value)
        if "volume" in record["values"]:
            assert record["values"]["volume"] >= 0, record["values"]
    json.dumps(_normal(problem.header()), allow_nan=False)  # a run's header is plain JSON
    if problem.needs_start:  # the start design's values replace the "start" limits
        try:
            problem = problem.resolved(record["values"])
        except Exception as error:  # noqa: BLE001  (an undefined start value)
            expect_error(error)
            return
        assert not problem.needs_start and all(math.isfinite(c.limit) for c in problem.constraints), problem
    assessment = problem.assess(record)
    assert math.isfinite(assessment.violation) and assessment.violation >= 0, assessment
    assert len(assessment.scores) == len(problem.objectives)
    assert not assessment.feasible or record["status"] == "ok", (assessment, record)


def check_task_space(fdp):
    corner = lambda: tuple(number(fdp, 50.0) for _ in range(3))  # noqa: E731
    try:
        task = TaskSpace("box" if fdp.ConsumeBool() else "cylinder", corner(), corner(), number(fdp, 20.0),
                         number(fdp, 5.0))
    except Exception as error:  # noqa: BLE001
        expect_error(error)
        return
    lower, upper = task.bounds(4.0)
    assert np.isfinite(lower).all() and np.isfinite(upper).all() and np.all(lower <= upper), (task, lower, upper)


def test_one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    which = fdp.ConsumeIntInRange(0, 7)
    if which == 7:
        check_task_space(fdp)
        return
    made = function_family(fdp) if which == 6 else parameter_family(fdp)
    if made is None:
        return
    family, fixed = made
    with np.errstate(all="ignore"):  # bounds near the float range overflow here: refused below
        x = design_vector(fdp, family)
    values = check_values(family, x)
    if values is None:
        return
    model = check_design(family, fixed, x, values)
    if model is not None and fdp.ConsumeIntInRange(0, 3) == 0:
        check_evaluation(fdp, family, [float(v) for v in values.values()], model)


def main() -> None:
    # atheris' own libFuzzer even when scripts/fuzz.sh preloads it before the sanitizer runtimes
    # (auto-detection would then pick the copy without libFuzzer and split atheris' state in two).
    atheris.Setup(sys.argv, test_one_input, internal_libfuzzer=True)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
