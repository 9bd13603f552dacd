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
    # [sensors] length_offsets: per-leg sensor offsets (docs/calibration.md); None = all zero.
    length_offsets: list[float] | None = None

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
        if self.length_offsets is not None:
            raw["sensors"] = {"length_offsets": list(self.length_offsets)}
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
        unknown = sorted(set(raw) - {"type", "name", "parameters", "geometry", "joint_limits", "sensors"})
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
        spec = GeometryFile(type=kind, form=form, values=values, joint_limits=limits, name=name)
        spec.length_offsets = _parse_sensors(raw.get("sensors"))
        return spec
    except GeometryFileError as error:
        raise GeometryFileError(f"{source}: {error}") from None


# --- [sensors]: the leg sensors' zero offsets (calibration, docs/calibration.md) ------------------
# reading = geometric joint-to-joint length + length_offsets[i] (guideway: slider travel + offset).

def _parse_sensors(table: Any) -> list[float] | None:
    if table is None:
        return None
    if not isinstance(table, dict):
        raise GeometryFileError(f"sensors must be a table (got {table!r})")
    unknown = sorted(set(table) - {"length_offsets"})
    if unknown:
        raise GeometryFileError(f"sensors: unknown field {unknown[0]!r} (known: length_offsets)")
    offsets = table.get("length_offsets")
    if not isinstance(offsets, list) or len(offsets) != 6:
        raise GeometryFileError(f"sensors.length_offsets must be a list of 6 numbers (got {offsets!r})")
    return [_check(v, "length", f"sensors.length_offsets[{i}]") for i, v in enumerate(offsets)]


def _sensors_toml(spec: GeometryFile) -> list[str]:
    if spec.length_offsets is None:
        return []
    return ["", "[sensors]", f"length_offsets = {_toml_value(list(spec.length_offsets))}"]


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
    lines += _sensors_toml(spec)
    return "\n".join(lines) + "\n"


def save_geometry(spec: GeometryFile, path: str | Path) -> None:
    """Writes the TOML file (whole or not at all: a temporary file renamed into place)."""
    from .files import write_text

    write_text(path, to_toml(spec))


# --- presets (the registry is hexapod.presets) ------------------------------------------------

def preset_names() -> list[str]:
    from .presets import preset_names as names

    return names()


def preset(name: str) -> GeometryFile:
    """A named geometry (``hexapod.presets``) as a file description: the paper presets in the parameter
    form (TABLE I as published: no joint-cone limit, no strut diameter), the others in the general
    form. ``preset(name).build()`` is the same model as ``hexapod.preset(name)``."""
    from .presets import PARAMETER_FORM, PRESETS

    if name in PARAMETER_FORM:
        return parse_geometry({"type": PARAMETER_FORM[name], "name": name, "parameters": {}}, source=f"preset {name}")
    if name not in PRESETS:
        raise GeometryFileError(f"unknown preset {_short(name)} (known: {', '.join(preset_names())})")
    return spec_from_model(PRESETS[name](), name)


def spec_from_model(model, name: str = "") -> GeometryFile:
    """The general-form description of a built model: every field, the tool offset and the joint
    limits included, so that ``spec_from_model(m).build()`` has the same properties and the same IK
    as ``m`` (angles pass through degrees, so a limit may differ from ``m``'s in the last bit).

    The file's ``platform_anchors`` are in the plate frame (the frame the constructor takes, before
    ``tool_offset`` moves the pose to the tool), as the model's ``platform_anchors`` are."""
    import numpy as np

    from . import _core

    rows = lambda a: [[float(x) for x in row] for row in np.asarray(a)]  # noqa: E731
    offset = np.asarray(model.tool_offset, dtype=float)
    plate_anchors = rows(model.platform_anchors)
    if hasattr(model, "base_anchors"):
        raw: dict[str, Any] = {"type": "stewart", "geometry": {
            "base_anchors": rows(model.base_anchors), "platform_anchors": plate_anchors,
            "min_length": float(model.min_length), "max_length": float(model.max_length),
            "tool_offset": offset.tolist()}}
    else:
        raw = {"type": "guideway", "geometry": {
            "guide_start": rows(model.guide_start), "guide_end": rows(model.guide_end),
            "platform_anchors": plate_anchors, "strut_length": float(model.strut_length),
            "tool_offset": offset.tolist(),
            "branch": "near_start" if model.branch == _core.SliderBranch.NEAR_START else "near_end"}}
    limits, default = model.joint_limits, _core.JointLimits()
    raw["joint_limits"] = {"base_half_angle_deg": math.degrees(limits.base_half_angle),
                           "platform_half_angle_deg": math.degrees(limits.platform_half_angle),
                           "strut_diameter": float(limits.strut_diameter)}
    for key in ("base_axes", "platform_axes"):  # written only when they are not the library default
        axes = np.asarray(getattr(limits, key))
        if not np.array_equal(axes, np.asarray(getattr(default, key))):
            raw["joint_limits"][key] = rows(axes)
    if name:
        raw["name"] = name
    offsets = [float(x) for x in getattr(model, "length_offsets", [0.0] * 6)]
    if any(offsets):
        raw["sensors"] = {"length_offsets": offsets}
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
    model = _build_model(spec)
    if spec.length_offsets is not None:
        model = model.with_length_offsets(spec.length_offsets)
    return model


def _build_model(spec: GeometryFile):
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
