"""Issue 20, item 6: geometry files of any size or nesting are a GeometryFileError with a short
message: a size cap before parsing, deep nesting caught, values cut in messages."""

import pytest

import hexapod as hx
from hexapod.geometry_io import MAX_FILE_SIZE, GeometryFileError, load_geometry, parse_geometry

HEADER = 'type = "stewart"\n[geometry]\n'


def error_of(path):
    with pytest.raises(GeometryFileError) as error:
        load_geometry(path)
    assert isinstance(error.value, hx.HexapodError)
    message = str(error.value)
    assert message.startswith(f"{path}: ") and len(message) < 300 + len(str(path))
    return message[len(str(path)) + 2:]


@pytest.mark.parametrize("depth", [500, 20000])
def test_arrays_nested_deeply_are_a_geometry_file_error_not_a_recursion_error(tmp_path, depth):
    path = tmp_path / "deep.toml"
    path.write_text(HEADER + "base_anchors = " + "[" * depth + "]" * depth + "\n")
    assert error_of(path) == "not valid TOML for a geometry: arrays or tables nested too deeply"


def test_tables_nested_deeply_too(tmp_path):
    path = tmp_path / "deep_tables.toml"
    path.write_text(HEADER + "base_anchors = " + "{a = " * 500 + "1" + "}" * 500 + "\n")
    assert error_of(path) == "not valid TOML for a geometry: arrays or tables nested too deeply"


def test_a_file_beyond_the_size_cap_is_refused_before_parsing(tmp_path):
    path = tmp_path / "big.toml"
    path.write_text(HEADER + 'name = "' + "x" * MAX_FILE_SIZE + '"\n')   # was: 30 s for 50 MB
    assert error_of(path) == f"larger than {MAX_FILE_SIZE} bytes, the largest accepted geometry file"


def test_an_endless_file_is_read_only_up_to_the_cap():
    assert error_of("/dev/zero") == f"larger than {MAX_FILE_SIZE} bytes, the largest accepted geometry file"


def test_a_long_value_is_cut_in_the_message(tmp_path):
    path = tmp_path / "long.toml"
    path.write_text(HEADER + 'base_anchors = "' + "x" * 100_000 + '"\n')   # under the cap, but wrong
    message = error_of(path)
    assert message.startswith("geometry.base_anchors must be a list of 6 [x, y, z] points (got 'xxx")
    assert "..." in message and len(message) < 200


def test_parse_geometry_cuts_deep_or_long_values_too():
    deep = []
    for _ in range(200):
        deep = [deep]
    with pytest.raises(GeometryFileError, match=r"geometry.base_anchors must be a list of 6 .*\[\[\[\.\.\.\]\]\]") as e:
        parse_geometry({"type": "stewart", "geometry": {"base_anchors": deep}})
    assert len(str(e.value)) < 200
    with pytest.raises(GeometryFileError) as e:
        parse_geometry({"type": "y" * 10**6})
    assert len(str(e.value)) < 200
