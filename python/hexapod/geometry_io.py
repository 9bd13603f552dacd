"""Hexapod geometry files (TOML): load, validate, save, and build the C++ model.

Format (docs/geometry_files.md has the full reference)::

    type = "stewart"          # "stewart" (type 1, extensible struts) or "guideway" (type 2)
    name = "paper_type1"      # optional

    [parameters]              # EITHER the paper's parametrisation (TABLE I) ...
    base_radius = 50.0
    platform_radius = 25.0
    alpha_deg = 0.0
    ...

    [geometry]                # ... OR the general form: anchors as six [x, y, z] rows
    base_anchors = [[50.0, 0.0, 0.0], ...]

    [joint_limits]            # optional in the general form (the parametrisation has its own keys)
    base_half_angle_deg = 180.0   # 180 = no limit
    strut_diameter = 1.0

Lengths are in the geometry's unit, angles in degrees (keys ending in ``_deg``). Every value is
checked on load; an error (``GeometryFileError``, a ``ValueError``) names the file and the field.
"""
from __future__ import annotations

import dataclasses
import math
import reprlib
try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib  # type: ignore[no-redef]
from pathlib import Path
from typing import Any

__all__ = ["GeometryFile", "GeometryFileError", "load_geometry", "save_geometry", "parse_geometry",
           "to_toml", "preset_names", "preset", "resolve_geometry", "spec_from_model"]


from ._core import HexapodError


# Geometry files are a few hundred bytes: anything bigger than this is refused before it is parsed
# (a 50 MB string value took 30 s), and nesting deeper than tomllib can recurse is an error too.
MAX_FILE_SIZE = 1 << 20

_repr = reprlib.Repr()
_repr.maxstring = _repr.maxother = 60
_repr.maxlist = _repr.maxdict = 8
_repr.maxlevel = 3


def _short(value: Any) -> str:
    """repr for an error message, at most a line however big or deep the value (reprlib)."""
    return _repr.repr(value)


class GeometryFileError(HexapodError):
    """A geometry file is malformed; the message names the file and the field (a ValueError)."""


# Field kinds: "length" (finite float), "positive" (> 0), "nonneg" (>= 0), "angle" (degrees),
# "points" (6 rows of 3 finite floats), "vec3", "branch" ("near_start" | "near_end").
_SCHEMA: dict[tuple[str, str], dict[str, tuple[str, Any]]] = {
    ("stewart", "parameters"): {
        "base_radius": ("positive", 50.0),
        "platform_radius": ("positive", 25.0),
        "alpha_deg": ("angle", 0.0),
        "beta_deg": ("angle", 0.0),
        "min_length": ("nonneg", 45.0),
        "max_length": ("positive", 85.0),
        "tool_length": ("length", 0.0),
        "joint_half_angle_deg": ("angle", 180.0),
        "strut_diameter": ("nonneg", 0.0),
    },
    ("guideway", "parameters"): {
        "strut_length": ("positive", 70.0),
        "outer_radius": ("positive", 75.0),
        "inner_radius": ("positive", 10.0),
        "height": ("length", 20.0),
        "rail_distance": ("nonneg", 3.5),
        "platform_radius": ("positive", 30.0),
        "beta_deg": ("angle", 0.0),
        "tool_length": ("length", 0.0),
        "joint_half_angle_deg": ("angle", 180.0),
        "strut_diameter": ("nonneg", 0.0),
    },
    ("stewart", "geometry"): {
        "base_anchors": ("points", None),
        "platform_anchors": ("points", None),
        "min_length": ("nonneg", None),
        "max_length": ("positive", None),
        "tool_offset": ("vec3", [0.0, 0.0, 0.0]),
    },
    ("guideway", "geometry"): {
        "guide_start": ("points", None),
        "guide_end": ("points", None),
        "platform_anchors": ("points", None),
        "strut_length": ("positive", None),
        "tool_offset": ("vec3", [0.0, 0.0, 0.0]),
        "branch": ("branch", "near_start"),
    },
}
_LIMITS_SCHEMA: dict[str, tuple[str, Any]] = {
    "base_half_angle_deg": ("angle", 180.0),
    "platform_half_angle_deg": ("angle", 180.0),
    "strut_diameter": ("nonneg", 0.0),
    "base_axes": ("points", None),  # None = the library default (+z)
    "platform_axes": ("points", None),  # None = the library default (-z, platform frame)
}
_TYPES = ("stewart", "guideway")


@dataclasses.dataclass
class GeometryFile:
    """A validated geometry description. ``values`` holds every field of the chosen form (defaults
    filled in); ``joint_limits`` is used by the general form only."""

    type: str
    form: str  # "parameters" or "geometry"
    values: dict[str, Any]
    joint_limits: dict[str, Any] = dataclasses.field(default_factory=dict)
    name: str = ""

    def build(self):
        """The C++ model: hexapod.StewartPlatform or hexapod.GuidewayHexapod."""
        return _build(self)

    def with_values(self, **changes: Any) -> "GeometryFile":
        """A copy with some fields changed (validated), e.g. ``spec.with_values(strut_diameter=2)``."""
        values = dict(self.values)
        limits = dict(self.joint_limits)
        for key, value in changes.items():
            if key in values:
                values[key] = value
            elif self.form == "geometry" and key in _LIMITS_SCHEMA:
                limits[key] = value
            else:
                raise GeometryFileError(f"{self.type} {self.form}: unknown field {_short(key)}")
        raw: dict[str, Any] = {"type": self.type, self.form: values}
        if self.name:
            raw["name"] = self.name
        if self.form == "geometry":
            raw["joint_limits"] = {k: v for k, v in limits.items() if v is not None}
        return parse_geometry(raw, source="<with_values>")


def _check(value: Any, kind: str, where: str) -> Any:
    def number(v: Any, what: str) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise GeometryFileError(f"{what} must be a number (got {_short(v)})")
        try:
            x = float(v)
        except OverflowError:  # an integer beyond the float range (found by fuzz_geometry_file)
            raise GeometryFileError(f"{what} must be finite (got an integer beyond the float range, "
                                    f"{v.bit_length()} bits)") from None
        if not math.isfinite(x):
            raise GeometryFileError(f"{what} must be finite (got {_short(v)})")
        return x

    if kind in ("length", "positive", "nonneg", "angle"):
        v = number(value, where)
        if kind == "positive" and not v > 0:
            raise GeometryFileError(f"{where} must be > 0 (got {v:g})")
        if kind == "nonneg" and not v >= 0:
            raise GeometryFileError(f"{where} must be >= 0 (got {v:g})")
        if kind == "angle" and not 0 <= v <= 180:
            raise GeometryFileError(f"{where} must lie in [0, 180] degrees (got {v:g})")
        return v
    if kind == "vec3":
        if not isinstance(value, list) or len(value) != 3:
            raise GeometryFileError(f"{where} must be a list of 3 numbers (got {_short(value)})")
        return [number(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if kind == "points":
        if not isinstance(value, list) or len(value) != 6:
            raise GeometryFileError(f"{where} must be a list of 6 [x, y, z] points (got {_short(value)})")
        return [_check(p, "vec3", f"{where}[{i}]") for i, p in enumerate(value)]
    if kind == "branch":
        if value not in ("near_start", "near_end"):
            raise GeometryFileError(f"{where} must be \"near_start\" or \"near_end\" (got {_short(value)})")
        return value
    raise AssertionError(kind)


def _fill(table: Any, schema: dict[str, tuple[str, Any]], where: str) -> dict[str, Any]:
    if not isinstance(table, dict):
        raise GeometryFileError(f"{where} must be a table (got {_short(table)})")
    unknown = sorted(set(table) - set(schema))
    if unknown:
        raise GeometryFileError(f"{where}: unknown field {_short(unknown[0])} (known: {', '.join(schema)})")
    values: dict[str, Any] = {}
    for key, (kind, default) in schema.items():
        if key in table:
            values[key] = _check(table[key], kind, f"{where}.{key}")
        elif default is None and schema is not _LIMITS_SCHEMA:  # limits' axes may be left out
            raise GeometryFileError(f"{where}.{key} is missing")
        else:
            values[key] = default
    return values


def parse_geometry(raw: dict[str, Any], source: str = "<geometry>") -> GeometryFile:
    """Validates a parsed TOML document (a dict)."""
    try:
        unknown = sorted(set(raw) - {"type", "name", "parameters", "geometry", "joint_limits"})
        if unknown:
            raise GeometryFileError(f"unknown top-level field {_short(unknown[0])}")
        kind = raw.get("type")
        if kind not in _TYPES:
            raise GeometryFileError(f"type must be \"stewart\" or \"guideway\" (got {_short(kind)})")
        name = raw.get("name", "")
        if not isinstance(name, str):
            raise GeometryFileError(f"name must be a string (got {_short(name)})")
        forms = [f for f in ("parameters", "geometry") if f in raw]
        if len(forms) != 1:
            raise GeometryFileError("exactly one of the tables [parameters] or [geometry] is required")
        form = forms[0]
        values = _fill(raw[form], _SCHEMA[(kind, form)], form)
        limits: dict[str, Any] = {}
        if "joint_limits" in raw:
            if form == "parameters":
                raise GeometryFileError("[joint_limits] belongs to the [geometry] form; with [parameters] use "
                                        "parameters.joint_half_angle_deg and parameters.strut_diameter")
            limits = _fill(raw["joint_limits"], _LIMITS_SCHEMA, "joint_limits")
        elif form == "geometry":
            limits = {k: d for k, (_, d) in _LIMITS_SCHEMA.items()}
        return GeometryFile(type=kind, form=form, values=values, joint_limits=limits, name=name)
    except GeometryFileError as error:
        raise GeometryFileError(f"{source}: {error}") from None


def load_geometry(path: str | Path) -> GeometryFile:
    """Reads and validates a TOML geometry file."""
    path = Path(path)
    try:
        with open(path, "rb") as file:  # read at most the cap (a FIFO or /dev/zero has no size)
            data = file.read(MAX_FILE_SIZE + 1)
    except OSError as error:
        raise GeometryFileError(f"{path}: cannot read: {error.strerror}") from None
    if len(data) > MAX_FILE_SIZE:
        raise GeometryFileError(f"{path}: larger than {MAX_FILE_SIZE} bytes, the largest accepted geometry file")
    try:
        raw = tomllib.loads(data.decode("utf-8"))
    except RecursionError:
        raise GeometryFileError(f"{path}: not valid TOML for a geometry: arrays or tables nested too deeply") from None
    except UnicodeDecodeError as error:  # found by fuzz_geometry_file: was a bare UnicodeDecodeError
        raise GeometryFileError(f"{path}: not UTF-8 text (TOML files are UTF-8): byte {error.start}") from None
    except tomllib.TOMLDecodeError as error:
        raise GeometryFileError(f"{path}: not valid TOML: {error}") from None
    except ValueError as error:  # e.g. an integer of more than 4300 digits (found by fuzz_geometry_file)
        raise GeometryFileError(f"{path}: not valid TOML: {error}") from None
    spec = parse_geometry(raw, source=str(path))
    try:
        spec.build()  # the C++ checks (e.g. max_length > min_length) name the field too
    except ValueError as error:
        raise GeometryFileError(f"{path}: {error}") from None
    return spec


# TOML basic strings: backslash and quote escaped, and every control character (a raw newline in a
# name made the saved file unreadable; found by fuzz_geometry_file).
_TOML_ESCAPES = {"\\": "\\\\", '"': '\\"', "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f", "\r": "\\r"}
_TOML_ESCAPES.update({chr(c): f"\\u{c:04x}" for c in [*range(0x20), 0x7F] if chr(c) not in _TOML_ESCAPES})


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        text = repr(float(value))
        return text if ("." in text or "e" in text or "n" in text) else text + ".0"
    if isinstance(value, str):
        return '"' + "".join(_TOML_ESCAPES.get(c, c) for c in value) + '"'
    if isinstance(value, list):
        if value and isinstance(value[0], list):
            return "[\n" + "".join(f"  {_toml_value(v)},\n" for v in value) + "]"
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} to TOML")


def to_toml(spec: GeometryFile) -> str:
    """The TOML text of a geometry (floats written with repr, so load(save(x)) == x exactly)."""
    lines = ["# hexapod geometry file (docs/geometry_files.md)", f"type = {_toml_value(spec.type)}"]
    if spec.name:
        lines.append(f"name = {_toml_value(spec.name)}")
    lines += ["", f"[{spec.form}]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in spec.values.items()]
    if spec.form == "geometry":
        limits = {k: v for k, v in spec.joint_limits.items() if v is not None}
        if limits:
            lines += ["", "[joint_limits]"] + [f"{k} = {_toml_value(v)}" for k, v in limits.items()]
    return "\n".join(lines) + "\n"


def save_geometry(spec: GeometryFile, path: str | Path) -> None:
    Path(path).write_text(to_toml(spec), encoding="utf-8")


# --- presets -----------------------------------------------------------------------------------

_PRESETS: dict[str, dict[str, Any]] = {
    # TABLE I plus the evaluation's assumptions: no joint-cone limit (gamma is not given) and a
    # strut diameter of 1 (it must stay below the type-2 rail distance d = 3.5). See docs/evaluation.
    "paper-type1": {"type": "stewart", "name": "paper-type1",
                    "parameters": {"joint_half_angle_deg": 180.0, "strut_diameter": 1.0}},
    "paper-type2": {"type": "guideway", "name": "paper-type2",
                    "parameters": {"joint_half_angle_deg": 180.0, "strut_diameter": 1.0}},
}


def preset_names() -> list[str]:
    from .presets import PRESETS

    return sorted(set(_PRESETS) | set(PRESETS))


def preset(name: str) -> GeometryFile:
    """A named geometry as a file description: the paper presets in parameter form (with the
    evaluation's assumptions), the other ``hexapod.PRESETS`` in the general form."""
    if name in _PRESETS:
        return parse_geometry(_PRESETS[name], source=f"preset {name}")
    from .presets import PRESETS

    if name not in PRESETS:
        raise GeometryFileError(f"unknown preset {_short(name)} (known: {', '.join(preset_names())})")
    return spec_from_model(PRESETS[name](), name)


def spec_from_model(model, name: str = "") -> GeometryFile:
    """The general-form description of a built model (platform anchors in the tool frame, so the
    tool offset is zero; joint limits are not recoverable from the model and are left at none)."""
    rows = lambda a: [[float(x) for x in row] for row in a]  # noqa: E731
    if hasattr(model, "base_anchors"):
        raw = {"type": "stewart", "geometry": {
            "base_anchors": rows(model.base_anchors), "platform_anchors": rows(model.platform_anchors),
            "min_length": float(model.min_length), "max_length": float(model.max_length)}}
    else:
        from . import _core

        raw = {"type": "guideway", "geometry": {
            "guide_start": rows(model.guide_start), "guide_end": rows(model.guide_end),
            "platform_anchors": rows(model.platform_anchors), "strut_length": float(model.strut_length),
            "branch": "near_start" if model.branch == _core.SliderBranch.NEAR_START else "near_end"}}
    if name:
        raw["name"] = name
    return parse_geometry(raw, source=f"model {name}")


def resolve_geometry(name_or_path: str | Path) -> GeometryFile:
    """A preset name (``paper-type1``) or the path of a TOML file."""
    if str(name_or_path) in preset_names():
        return preset(str(name_or_path))
    path = Path(name_or_path)
    if not path.exists():
        raise GeometryFileError(f"{name_or_path}: neither a preset ({', '.join(preset_names())}) nor a file")
    return load_geometry(path)


# --- building the C++ model ----------------------------------------------------------------------

def _build(spec: GeometryFile):
    import numpy as np

    from . import _core

    v = spec.values
    rad = math.radians
    if spec.form == "parameters":
        if spec.type == "stewart":
            return _core.StewartPlatform.from_parameters(
                base_radius=v["base_radius"], platform_radius=v["platform_radius"], alpha=rad(v["alpha_deg"]),
                beta=rad(v["beta_deg"]), min_length=v["min_length"], max_length=v["max_length"],
                joint_half_angle=rad(v["joint_half_angle_deg"]), tool_length=v["tool_length"],
                strut_diameter=v["strut_diameter"])
        return _core.GuidewayHexapod.from_parameters(
            strut_length=v["strut_length"], outer_radius=v["outer_radius"], inner_radius=v["inner_radius"],
            height=v["height"], rail_distance=v["rail_distance"], platform_radius=v["platform_radius"],
            beta=rad(v["beta_deg"]), tool_length=v["tool_length"], joint_half_angle=rad(v["joint_half_angle_deg"]),
            strut_diameter=v["strut_diameter"])

    lim = spec.joint_limits
    limits = _core.JointLimits(
        base_half_angle=rad(lim["base_half_angle_deg"]), platform_half_angle=rad(lim["platform_half_angle_deg"]),
        base_axes=None if lim.get("base_axes") is None else np.array(lim["base_axes"]),
        platform_axes=None if lim.get("platform_axes") is None else np.array(lim["platform_axes"]),
        strut_diameter=lim["strut_diameter"])
    if spec.type == "stewart":
        return _core.StewartPlatform(np.array(v["base_anchors"]), np.array(v["platform_anchors"]),
                                     min_length=v["min_length"], max_length=v["max_length"],
                                     tool_offset=np.array(v["tool_offset"]), joint_limits=limits)
    branch = _core.SliderBranch.NEAR_START if v["branch"] == "near_start" else _core.SliderBranch.NEAR_END
    return _core.GuidewayHexapod(np.array(v["guide_start"]), np.array(v["guide_end"]), np.array(v["platform_anchors"]),
                                 strut_length=v["strut_length"], tool_offset=np.array(v["tool_offset"]),
                                 branch=branch, joint_limits=limits)
