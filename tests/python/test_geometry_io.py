"""Geometry files: round trips, validation messages naming the field, presets."""
import numpy as np
import pytest

import hexapod as hx
from hexapod.geometry_io import (GeometryFileError, load_geometry, parse_geometry, preset, preset_names,
                                 resolve_geometry, save_geometry, spec_from_model, to_toml)


@pytest.mark.parametrize("name", ["paper-type1", "paper-type2", "industrial"])
def test_presets_round_trip_through_toml(tmp_path, name):
    spec = preset(name)
    path = tmp_path / f"{name}.toml"
    save_geometry(spec, path)
    again = load_geometry(path)
    assert again == spec
    assert to_toml(again) == to_toml(spec)
    a, b = spec.build(), again.build()
    home = a.home_pose()
    np.testing.assert_array_equal(a.inverse_kinematics(home), b.inverse_kinematics(home))


def test_parameter_presets_match_the_library_factories():
    built = preset("paper-type1").build()
    factory = hx.StewartPlatform.paper_type1()
    np.testing.assert_allclose(built.base_anchors, factory.base_anchors)
    np.testing.assert_allclose(built.platform_anchors, factory.platform_anchors)
    g = preset("paper-type2").build()
    np.testing.assert_allclose(g.guide_start, hx.GuidewayHexapod.paper_type2().guide_start)
    assert "paper-type1" in preset_names()


def test_general_form_round_trips_with_joint_limits(tmp_path):
    spec = spec_from_model(hx.GuidewayHexapod.paper_type2(), "rails")
    spec = spec.with_values(strut_diameter=1.5, base_half_angle_deg=70.0)
    path = tmp_path / "rails.toml"
    save_geometry(spec, path)
    again = load_geometry(path)
    assert again == spec
    assert again.joint_limits["strut_diameter"] == 1.5
    model = again.build()
    assert model.strut_length == 70.0


def test_floats_survive_exactly(tmp_path):
    spec = preset("paper-type1").with_values(base_radius=50.1 + 1e-13, tool_length=-0.1)
    save_geometry(spec, tmp_path / "g.toml")
    assert load_geometry(tmp_path / "g.toml").values["base_radius"] == 50.1 + 1e-13


@pytest.mark.parametrize("text, message", [
    ('type = "delta"\n[parameters]\n', "type must be"),
    ('type = "stewart"\n', "exactly one of the tables"),
    ('type = "stewart"\n[parameters]\nbase_radius = -5.0\n', "parameters.base_radius must be > 0 (got -5)"),
    ('type = "stewart"\n[parameters]\nbase_radis = 5.0\n', "unknown field 'base_radis'"),
    ('type = "stewart"\n[parameters]\nmax_length = "long"\n', "parameters.max_length must be a number"),
    ('type = "stewart"\n[parameters]\nalpha_deg = 200.0\n', "parameters.alpha_deg must lie in [0, 180]"),
    ('type = "stewart"\n[parameters]\nmin_length = 90.0\n', "max_length must be greater than min_length"),
    ('type = "guideway"\n[geometry]\nguide_start = [[0.0, 0.0, 0.0]]\n', "geometry.guide_start must be a list of 6"),
    ('type = "stewart"\n[geometry]\nbase_anchors = [[1.0, 2.0]]\n', "geometry.base_anchors"),
    ('type = "stewart"\n[parameters]\n[joint_limits]\n', "[joint_limits] belongs to the [geometry] form"),
    ('type = "stewart"\n[parameters\n', "not valid TOML"),
])
def test_bad_files_name_the_field(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(GeometryFileError) as error:
        load_geometry(path)
    assert message in str(error.value)
    assert str(path) in str(error.value)
    assert isinstance(error.value, ValueError)


def test_missing_required_field_of_the_general_form():
    with pytest.raises(GeometryFileError, match="geometry.max_length is missing"):
        parse_geometry({"type": "stewart", "geometry": {
            "base_anchors": [[1.0, 0.0, 0.0]] * 6, "platform_anchors": [[1.0, 0.0, 0.0]] * 6, "min_length": 1.0}})


def test_resolve_geometry_names_presets_or_files(tmp_path):
    assert resolve_geometry("paper-type2").type == "guideway"
    with pytest.raises(GeometryFileError, match="neither a preset"):
        resolve_geometry(tmp_path / "missing.toml")
