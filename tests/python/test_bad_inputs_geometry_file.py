"""Bad-input catalogue, geometry files (docs/bad_inputs.md): every malformed file gives a
GeometryFileError (a hexapod.HexapodError, a ValueError) naming the file and the field; and the
regressions found by fuzz/python/fuzz_geometry_file.py stay fixed."""
import pytest

import hexapod as hx
from hexapod.geometry_io import (GeometryFileError, load_geometry, parse_geometry, preset, resolve_geometry,
                                 save_geometry, spec_from_model, to_toml)

GENERAL = '''type = "stewart"
[geometry]
base_anchors = [[50.0, 0.0, 0.0], [25.0, 43.3, 0.0], [-25.0, 43.3, 0.0], [-50.0, 0.0, 0.0], [-25.0, -43.3, 0.0], [25.0, -43.3, 0.0]]
platform_anchors = [[20.0, 5.0, 0.0], [5.0, 20.0, 0.0], [-15.0, 15.0, 0.0], [-20.0, -5.0, 0.0], [-5.0, -20.0, 0.0], [15.0, -15.0, 0.0]]
min_length = 40.0
max_length = 90.0
'''


def write(tmp_path, data):
    path = tmp_path / "g.toml"
    if isinstance(data, bytes):
        path.write_bytes(data)
    else:
        path.write_text(data, encoding="utf-8")
    return path


def error_of(tmp_path, data):
    path = write(tmp_path, data)
    with pytest.raises(GeometryFileError) as error:
        load_geometry(path)
    assert isinstance(error.value, hx.HexapodError) and isinstance(error.value, ValueError)
    assert str(error.value).startswith(f"{path}: ")
    return str(error.value)[len(str(path)) + 2:]


def test_the_general_form_used_below_is_valid(tmp_path):
    assert load_geometry(write(tmp_path, GENERAL)).type == "stewart"


@pytest.mark.parametrize("text, message", [
    # malformed TOML
    ('type = "stewart"\n[parameters\n', "not valid TOML: "),
    ('type = "stewart"\ntype = "guideway"\n', "not valid TOML: "),
    ('type = \n', "not valid TOML: "),
    # missing keys
    (GENERAL.replace("max_length = 90.0\n", ""), "geometry.max_length is missing"),
    (GENERAL.replace('type = "stewart"\n', ""), "type must be \"stewart\" or \"guideway\" (got None)"),
    # wrong types
    (GENERAL.replace("min_length = 40.0", 'min_length = "40"'), "geometry.min_length must be a number (got '40')"),
    (GENERAL.replace("min_length = 40.0", "min_length = true"), "geometry.min_length must be a number (got True)"),
    (GENERAL.replace("min_length = 40.0", "min_length = [40.0]"), "geometry.min_length must be a number"),
    ('type = "stewart"\nparameters = 3\n', "parameters must be a table (got 3)"),
    ('type = "stewart"\nname = 5\n[parameters]\n', "name must be a string (got 5)"),
    # NaN / Inf / huge
    (GENERAL.replace("max_length = 90.0", "max_length = nan"), "geometry.max_length must be finite (got nan)"),
    (GENERAL.replace("max_length = 90.0", "max_length = -inf"), "geometry.max_length must be finite (got -inf)"),
    (GENERAL.replace("max_length = 90.0", "max_length = 1e400"), "geometry.max_length must be finite (got inf)"),
    (GENERAL.replace("[50.0, 0.0, 0.0]", "[50.0, nan, 0.0]"), "geometry.base_anchors[0][1] must be finite (got nan)"),
    # wrong lengths of arrays
    (GENERAL.replace("[50.0, 0.0, 0.0], ", ""), "geometry.base_anchors must be a list of 6 [x, y, z] points"),
    (GENERAL.replace("[50.0, 0.0, 0.0]", "[50.0, 0.0]"), "geometry.base_anchors[0] must be a list of 3 numbers"),
    (GENERAL + "tool_offset = [1.0, 2.0]\n", "geometry.tool_offset must be a list of 3 numbers (got [1.0, 2.0])"),
    # unknown keys and tables
    (GENERAL + "colour = 1\n", "geometry: unknown field 'colour'"),
    ('extra = 1\n' + GENERAL, "unknown top-level field 'extra'"),
    (GENERAL + "[joint_limits]\nbase_half_angle = 30.0\n", "joint_limits: unknown field 'base_half_angle'"),
    # values out of range, and what only the C++ constructor knows
    (GENERAL.replace("min_length = 40.0", "min_length = -1.0"), "geometry.min_length must be >= 0 (got -1)"),
    (GENERAL + "[joint_limits]\nbase_half_angle_deg = 190.0\n", "joint_limits.base_half_angle_deg must lie in [0, 180] degrees"),
    (GENERAL.replace("min_length = 40.0", "min_length = 95.0"), "max_length must be greater than min_length"),
    (GENERAL.replace("[25.0, 43.3, 0.0]", "[50.0, 0.0, 0.0]").replace("[-25.0, 43.3, 0.0]", "[50.0, 0.0, 0.0]"),
     "3 legs share the anchor"),
])
def test_malformed_files_name_the_field(tmp_path, text, message):
    assert message in error_of(tmp_path, text)


def test_bad_branch_of_a_guideway_file(tmp_path):
    text = to_toml(spec_from_model(hx.GuidewayHexapod.paper_type2()))
    assert 'branch = "near_start"' in text
    message = error_of(tmp_path, text.replace('branch = "near_start"', 'branch = "middle"'))
    assert message == "geometry.branch must be \"near_start\" or \"near_end\" (got 'middle')"


def test_regression_fuzz_invalid_utf8_is_a_geometry_file_error(tmp_path):
    # Found by fuzz_geometry_file: was a bare UnicodeDecodeError.
    assert error_of(tmp_path, b'type = "stewart"\nname = "\xf3"\n') == "not UTF-8 text (TOML files are UTF-8): byte 25"


def test_regression_fuzz_huge_integers_are_geometry_file_errors(tmp_path):
    # Found by fuzz_geometry_file: an integer beyond the float range raised OverflowError, one of
    # more than 4300 digits a plain ValueError from the TOML decoder.
    text = GENERAL.replace("max_length = 90.0", "max_length = 1" + "0" * 400)
    assert error_of(tmp_path, text) == "geometry.max_length must be finite (got an integer beyond the float range, 1329 bits)"
    text = GENERAL.replace("max_length = 90.0", "max_length = 1" + "0" * 5000)
    assert error_of(tmp_path, text).startswith("not valid TOML: Exceeds the limit (4300")  # the wording differs from 3.10 to 3.11
    # The dict path too, where no decoder limits the digits (str() of such an int would raise).
    with pytest.raises(GeometryFileError, match="beyond the float range, 16610 bits"):
        parse_geometry({"type": "stewart", "parameters": {"base_radius": 10 ** 5000}})
    # Integers in range are lengths like any other.
    path = write(tmp_path, GENERAL.replace("max_length = 90.0", "max_length = 90"))
    assert load_geometry(path).values["max_length"] == 90.0


@pytest.mark.parametrize("name", ["two\nlines", "tab\tand \"quotes\" and \\", "nul\x00 del\x7f esc\x1b", "été ✓"])
def test_regression_fuzz_names_with_control_characters_round_trip(tmp_path, name):
    # Found by fuzz_geometry_file: a name with a newline was written raw, so the saved file did not load.
    spec = preset("paper-type1")
    spec.name = name
    save_geometry(spec, tmp_path / "named.toml")
    again = load_geometry(tmp_path / "named.toml")
    assert again == spec and again.name == name
    assert "\n" not in to_toml(spec).splitlines()[2]


def test_unknown_preset_and_missing_file(tmp_path):
    with pytest.raises(GeometryFileError, match="unknown preset 'paper-type3' \\(known: "):
        preset("paper-type3")
    with pytest.raises(GeometryFileError, match="paper-type3: neither a preset \\(.*paper-type1.*\\) nor a file"):
        resolve_geometry("paper-type3")
    with pytest.raises(GeometryFileError, match="cannot read"):
        load_geometry(tmp_path)  # a directory
