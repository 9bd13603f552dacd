"""Design families: which geometry parameters a search may change, within which bounds, and how a
parameter vector becomes a hexapod.

A family is a small picklable object: it is shipped to the Dask workers with each parameter vector,
and the worker builds the model there (``family.build(x)``). Three kinds:

- ``ParameterFamily`` over the paper's parametrisations (geometry files in parameter form,
  docs/geometry_files.md): type 1 (``base_radius`` r1, ``platform_radius`` r2, ``alpha_deg`` α,
  ``beta_deg`` β, ``min_length``, ``max_length``, ``tool_length``) and type 2 (``outer_radius`` r11,
  ``inner_radius`` r12, ``height`` h, ``rail_distance`` d, ``platform_radius`` r_b2, ``beta_deg`` β,
  ``strut_length`` l, ``tool_length``). Parameters not varied keep the start geometry's values;
  derived constraints: a fixed stroke ratio (``max_length = stroke_ratio * min_length``) and a
  maximum base radius (an upper bound on r1 / r11).
- ``FunctionFamily``: a user function ``f(**parameters)`` returning a model or a ``GeometryFile``.
  The function must be importable by the workers (defined in a module they can import, not in a
  notebook cell or ``__main__``), or registered with ``cloudpickle.register_pickle_by_value(module)``.
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Tuple

import numpy as np

from ..geometry_io import GeometryFile, GeometryFileError, _short, spec_from_model
from .checks import finite, pair, real

__all__ = ["Parameter", "Family", "ParameterFamily", "FunctionFamily", "family_from_geometry", "DEFAULT_VARY"]


@dataclasses.dataclass(frozen=True)
class Parameter:
    """One free design parameter: its geometry-file name and its bounds (degrees for ``*_deg``)."""

    name: str
    lower: float
    upper: float

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise TypeError(f"a design parameter's name must be a string (got {_short(self.name)})")
        if not self.name:
            raise GeometryFileError("a design parameter's name must not be empty")
        lower = real(self.lower, f"parameter {self.name}: lower bound")
        upper = real(self.upper, f"parameter {self.name}: upper bound")
        if not (math.isfinite(lower) and math.isfinite(upper)) or not lower < upper:
            raise GeometryFileError(f"parameter {self.name}: bounds must be finite with lower < upper "
                                    f"(got {lower:g}:{upper:g})")
        object.__setattr__(self, "lower", lower)  # floats from here on (an int or numpy bound too)
        object.__setattr__(self, "upper", upper)


class Family:
    """Interface of a design family (see the module doc)."""

    parameters: Tuple[Parameter, ...]

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.parameters]

    @property
    def lower(self) -> np.ndarray:
        return np.array([p.lower for p in self.parameters], dtype=float)

    @property
    def upper(self) -> np.ndarray:
        return np.array([p.upper for p in self.parameters], dtype=float)

    @property
    def start(self) -> np.ndarray:
        """The start design's parameter vector."""
        raise NotImplementedError

    def values(self, x: Sequence[float]) -> Dict[str, float]:
        x = self.check(x)
        return {p.name: float(v) for p, v in zip(self.parameters, x)}

    def check(self, x: Sequence[float]) -> np.ndarray:
        """``x`` as a float array: as many real numbers as parameters, all finite. Values outside
        the bounds are accepted (the bounds are the search box; a design outside it is still a
        design); a string, bool or complex number is a TypeError, not a number."""
        want = f"a design vector must hold {len(self.parameters)} finite numbers ({', '.join(self.names)})"
        if isinstance(x, np.ndarray):
            if x.dtype.kind not in "fiu":
                raise TypeError(f"{want}; got an array of {x.dtype}")
            x = x.astype(float)
        elif isinstance(x, (str, bytes, Mapping)) or not isinstance(x, (Sequence, np.ndarray)):
            raise TypeError(f"{want}; got {_short(x)}")
        else:
            x = np.array([real(v, f"design vector[{i}]") for i, v in enumerate(x)], dtype=float)
        if x.shape != (len(self.parameters),) or not np.isfinite(x).all():
            raise GeometryFileError(f"{want}; got {_short(x.tolist())}")
        return x

    def geometry(self, x: Sequence[float]) -> GeometryFile:
        """The design as a geometry file description (what ``best.toml`` holds)."""
        raise NotImplementedError

    def build(self, x: Sequence[float]):
        """The C++ model of design ``x``; every command builds the saved file the same way."""
        return self.geometry(x).build()

    def describe(self) -> dict:
        """A JSON description (stored with a run; a resumed run must describe the same family)."""
        raise NotImplementedError


# The free parameters (and bounds relative to the start value, or absolute for angles) when a
# caller names none: the platform's shape and the strut range, the base left as it is.
DEFAULT_VARY = {
    "stewart": {"platform_radius": (0.5, 1.5), "alpha_deg": (0.0, 90.0), "beta_deg": (0.0, 90.0),
                "min_length": (0.7, 1.3), "max_length": (0.7, 1.3)},
    "guideway": {"platform_radius": (0.5, 1.5), "beta_deg": (0.0, 90.0), "strut_length": (0.7, 1.3),
                 "height": (0.5, 1.5)},
}
_BASE_RADIUS = {"stewart": "base_radius", "guideway": "outer_radius"}


@dataclasses.dataclass(frozen=True)
class ParameterFamily(Family):
    """The paper's parametrisation of one hexapod type around a start geometry (parameter form)."""

    start_geometry: GeometryFile
    parameters: Tuple[Parameter, ...]
    stroke_ratio: Optional[float] = None  #: max_length = stroke_ratio * min_length (type 1 only)
    max_base_radius: Optional[float] = None  #: r1 (type 1) or r11 (type 2) must not exceed it

    def __post_init__(self):
        spec = self.start_geometry
        if not isinstance(spec, GeometryFile):
            raise TypeError(f"ParameterFamily.start_geometry must be a GeometryFile (got {_short(spec)})")
        object.__setattr__(self, "parameters", _parameters(self.parameters))
        if spec.form != "parameters":
            raise GeometryFileError("a parameter family needs a geometry in parameter form "
                                    "(a [parameters] table or the paper-type1 / paper-type2 presets)")
        if not self.parameters:
            raise GeometryFileError("a design family needs at least one free parameter")
        names = [p.name for p in self.parameters]
        for name in names:
            if name not in spec.values or name in ("joint_half_angle_deg", "strut_diameter"):
                known = [k for k in spec.values if k not in ("joint_half_angle_deg", "strut_diameter")]
                raise GeometryFileError(f"{spec.type} family: unknown design parameter {_short(name)} "
                                        f"(known: {', '.join(known)})")
        if self.stroke_ratio is not None:
            if spec.type != "stewart":
                raise GeometryFileError("stroke_ratio applies to type 1 (stewart) families only")
            ratio = real(self.stroke_ratio, "stroke_ratio")
            if not (math.isfinite(ratio) and ratio > 1):
                raise GeometryFileError(f"stroke_ratio must be > 1 (got {ratio!r})")
            object.__setattr__(self, "stroke_ratio", ratio)
            if "max_length" in names:
                raise GeometryFileError("max_length cannot vary with a fixed stroke_ratio (it is derived)")
        if self.max_base_radius is not None:
            cap = real(self.max_base_radius, "max_base_radius")
            if not (math.isfinite(cap) and cap > 0):
                raise GeometryFileError(f"max_base_radius must be finite and > 0 (got {cap!r})")
            object.__setattr__(self, "max_base_radius", cap)
            key = _BASE_RADIUS[spec.type]
            bound = next((p.upper for p in self.parameters if p.name == key), spec.values[key])
            if not bound <= self.max_base_radius:
                raise GeometryFileError(f"{key} may reach {bound:g}, above max_base_radius {self.max_base_radius:g}")
        start = np.array([spec.values[n] for n in names])
        outside = [f"{n} = {v:g} not in [{p.lower:g}, {p.upper:g}]"
                   for n, v, p in zip(names, start, self.parameters) if not p.lower <= v <= p.upper]
        if outside:
            raise GeometryFileError(f"the start geometry lies outside the design bounds: {'; '.join(outside)}")

    @property
    def start(self) -> np.ndarray:
        return np.array([self.start_geometry.values[p.name] for p in self.parameters], dtype=float)

    def geometry(self, x: Sequence[float]) -> GeometryFile:
        changes = self.values(x)
        if self.stroke_ratio is not None:
            changes["max_length"] = self.stroke_ratio * changes.get("min_length", self.start_geometry.values["min_length"])
        return self.start_geometry.with_values(**changes)

    def describe(self) -> dict:
        return {"kind": "parameters", "type": self.start_geometry.type, "start": dict(self.start_geometry.values),
                "name": self.start_geometry.name,
                "parameters": [dataclasses.asdict(p) for p in self.parameters],
                "stroke_ratio": self.stroke_ratio, "max_base_radius": self.max_base_radius}


def family_from_geometry(spec: GeometryFile, vary: Optional[Mapping[str, Tuple[float, float]]] = None,
                         stroke_ratio: Optional[float] = None, max_base_radius: Optional[float] = None,
                         fixed: Optional[Mapping[str, float]] = None) -> ParameterFamily:
    """A family around ``spec``: ``vary`` maps parameter names to absolute (lower, upper) bounds;
    None = ``DEFAULT_VARY`` (bounds relative to the start value for lengths, absolute for angles;
    max_length dropped when the stroke ratio is fixed). ``fixed`` sets values of the start geometry
    first (e.g. ``{"tool_length": 10}``); they stay fixed unless also in ``vary``."""
    if not isinstance(spec, GeometryFile):
        raise TypeError(f"family_from_geometry needs a GeometryFile (got {_short(spec)})")
    if spec.form != "parameters":
        raise GeometryFileError("a design family needs a geometry in parameter form "
                                "(a [parameters] table or the paper-type1 / paper-type2 presets)")
    for what, table in (("vary", vary), ("fixed", fixed)):
        if table is not None and not isinstance(table, Mapping):
            raise TypeError(f"{what} must map parameter names to values (got {_short(table)})")
    if fixed:
        if stroke_ratio is not None and "max_length" in fixed:
            raise GeometryFileError("max_length cannot be fixed with a fixed stroke_ratio (it is derived: "
                                    "max_length = stroke_ratio * min_length)")
        spec = spec.with_values(**fixed)
    if vary is None:
        vary = {}
        for name, (lo, hi) in DEFAULT_VARY[spec.type].items():
            if name == "max_length" and stroke_ratio is not None:
                continue
            if name.endswith("_deg"):
                vary[name] = (lo, hi)
            else:  # relative to the start value, which may be negative (a guideway's height)
                v = spec.values[name]
                if v == 0:
                    raise GeometryFileError(f"the default bounds of {name} are relative to its start value, "
                                            f"which is 0: give its bounds in vary")
                vary[name] = (min(lo * v, hi * v), max(lo * v, hi * v))
        key = _BASE_RADIUS[spec.type]
        if max_base_radius is not None and key in vary:
            vary[key] = (vary[key][0], min(vary[key][1], max_base_radius))
    params = tuple(Parameter(n, *pair(b, f"vary[{_short(n)}]")) for n, b in vary.items())
    return ParameterFamily(spec, params, stroke_ratio, max_base_radius)


@dataclasses.dataclass(frozen=True)
class FunctionFamily(Family):
    """A user-defined family: ``function(**parameters)`` returns a StewartPlatform, a
    GuidewayHexapod or a GeometryFile (then ``best.toml`` is exactly that file; a model is saved in
    the general form, which keeps no joint limits: return a GeometryFile when the model has some)."""

    function: Callable[..., Any]
    parameters: Tuple[Parameter, ...]
    start_values: Tuple[float, ...]
    name: str = ""

    def __post_init__(self):
        if not callable(self.function):
            raise TypeError(f"FunctionFamily.function must be callable (got {_short(self.function)})")
        if not isinstance(self.name, str):
            raise TypeError(f"FunctionFamily.name must be a string (got {_short(self.name)})")
        params = _parameters(self.parameters)
        object.__setattr__(self, "parameters", params)
        if isinstance(self.start_values, (str, bytes, Mapping)) or not isinstance(self.start_values, Sequence):
            raise TypeError(f"start_values must be a sequence of numbers (got {_short(self.start_values)})")
        if len(self.start_values) != len(params):
            raise GeometryFileError(f"start_values must hold one value per parameter ({len(params)}); "
                                    f"got {len(self.start_values)}")
        start = tuple(finite(v, f"start_values[{i}] ({p.name})") for i, (v, p) in enumerate(zip(self.start_values, params)))
        outside = [f"{p.name} = {v:g} not in [{p.lower:g}, {p.upper:g}]"
                   for v, p in zip(start, params) if not p.lower <= v <= p.upper]
        if outside:
            raise GeometryFileError(f"the start design lies outside the design bounds: {'; '.join(outside)}")
        object.__setattr__(self, "start_values", start)

    @property
    def start(self) -> np.ndarray:
        return np.array(self.start_values, dtype=float)

    def _make(self, x: Sequence[float]):
        from .._core import GuidewayHexapod, StewartPlatform

        made = self.function(**self.values(x))
        if not isinstance(made, (GeometryFile, StewartPlatform, GuidewayHexapod)):
            fn = getattr(self.function, "__qualname__", type(self.function).__qualname__)
            raise TypeError(f"the family function {fn} returned {_short(made)}: expected a StewartPlatform, "
                            f"a GuidewayHexapod or a GeometryFile")
        return made

    def geometry(self, x: Sequence[float]) -> GeometryFile:
        made = self._make(x)
        if isinstance(made, GeometryFile):
            return made
        return spec_from_model(made, self.name)

    def build(self, x: Sequence[float]):
        made = self._make(x)
        return made.build() if isinstance(made, GeometryFile) else made

    def describe(self) -> dict:
        fn = self.function
        qualname = getattr(fn, "__qualname__", type(fn).__qualname__)
        return {"kind": "function", "function": f"{getattr(fn, '__module__', '?')}.{qualname}",
                "repr": repr(fn) if dataclasses.is_dataclass(fn) else "", "name": self.name,
                "parameters": [dataclasses.asdict(p) for p in self.parameters],
                "start": list(map(float, self.start_values))}


def _parameters(parameters: Any) -> Tuple[Parameter, ...]:
    """A family's parameters as a tuple of Parameter with distinct names."""
    if isinstance(parameters, (str, bytes, Mapping)) or not isinstance(parameters, Sequence):
        raise TypeError(f"a family's parameters must be a sequence of Parameter (got {_short(parameters)})")
    for p in parameters:
        if not isinstance(p, Parameter):
            raise TypeError(f"a family's parameters must be Parameter(name, lower, upper) (got {_short(p)})")
    names = [p.name for p in parameters]
    if len(set(names)) != len(names):
        raise GeometryFileError(f"design parameters named twice: {_short(names)}")
    return tuple(parameters)
