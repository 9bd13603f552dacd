"""TOML save -> load keeps every field of both model types (joint limits and tool offset included),
and one preset registry: hexapod.preset(name) and geometry_io.preset(name).build() are one model."""
import math

import numpy as np
import pytest

import hexapod as hx
from hexapod.geometry_io import load_geometry, preset, preset_names, save_geometry, spec_from_model

RNG = np.random.default_rng(11)


def _axes(rng):
    a = rng.normal(size=(6, 3)) + [0, 0, 8]
    return a / np.linalg.norm(a, axis=1)[:, None]


def _limits(rng):
    return hx.JointLimits(base_half_angle=math.radians(80.0), platform_half_angle=math.radians(77.5),
                          base_axes=_axes(rng), platform_axes=-_axes(rng), strut_diameter=0.01)


def _stewart():
    base = hx.StewartPlatform.paper_type1()
    return hx.StewartPlatform(base.base_anchors * 1.02 + RNG.normal(scale=0.2, size=(6, 3)),
                              base.platform_anchors + RNG.normal(scale=0.2, size=(6, 3)),
                              min_length=44.0, max_length=88.5, tool_offset=[0.5, -0.25, 7.0],
                              joint_limits=_limits(RNG))


def _guideway(branch=hx.SliderBranch.NEAR_START):
    g = hx.GuidewayHexapod.paper_type2()
    return hx.GuidewayHexapod(g.guide_start + RNG.normal(scale=0.05, size=(6, 3)),
                              g.guide_end + RNG.normal(scale=0.05, size=(6, 3)),
                              g.platform_anchors + RNG.normal(scale=0.05, size=(6, 3)), strut_length=70.25,
                              tool_offset=[0.1, 0.2, 5.0], branch=branch,
                              joint_limits=_limits(RNG))


def _random_poses(model, n=300):
    home = hx.xyz_rpy_from_pose(model.home_pose())
    rows = home + np.hstack([RNG.uniform(-8, 8, (n, 3)), RNG.uniform(-0.3, 0.3, (n, 3))])
    return hx.pose_from_xyz_rpy(rows)


PROPERTIES = {
    "stewart": ["base_anchors", "platform_anchors", "min_length", "max_length", "tool_offset",
                "characteristic_length"],
    "guideway": ["guide_start", "guide_end", "platform_anchors", "strut_length", "tool_offset", "branch",
                 "characteristic_length"],
}


def _guideway_near_end():  # the other branch (no pose of these is reachable on it)
    return _guideway(hx.SliderBranch.NEAR_END)


@pytest.mark.parametrize("make, kind", [(_stewart, "stewart"), (_guideway, "guideway"),
                                        (_guideway_near_end, "guideway")])
def test_every_field_survives_save_and_load(tmp_path, make, kind):
    model = make()
    spec = spec_from_model(model, "every-field")
    path = tmp_path / "g.toml"
    save_geometry(spec, path)
    again_spec = load_geometry(path)
    assert again_spec == spec  # the file description itself round-trips exactly
    again = again_spec.build()
    for name in PROPERTIES[kind]:
        a, b = getattr(model, name), getattr(again, name)
        if isinstance(a, np.ndarray):
            np.testing.assert_allclose(b, a, rtol=0, atol=1e-13, err_msg=name)
        else:
            assert b == a, name
    la, lb = model.joint_limits, again.joint_limits
    for name in ("base_half_angle", "platform_half_angle", "strut_diameter"):
        assert getattr(lb, name) == pytest.approx(getattr(la, name), rel=1e-15), name
    for name in ("base_axes", "platform_axes"):
        np.testing.assert_allclose(getattr(lb, name), getattr(la, name), rtol=0, atol=1e-15)
    poses = _random_poses(model)
    np.testing.assert_allclose(again.inverse_kinematics(poses), model.inverse_kinematics(poses), rtol=0, atol=1e-11)
    reachable = model.reachable(poses)
    assert reachable.sum() < len(poses)  # the limits matter for these poses ...
    assert reachable.any() or model.branch == hx.SliderBranch.NEAR_END
    np.testing.assert_array_equal(again.reachable(poses), reachable)  # ... and are kept
    np.testing.assert_array_equal(again.check_constraints(poses), model.check_constraints(poses))


@pytest.mark.parametrize("name", preset_names())
def test_one_registry_two_views(name):
    model, described = hx.preset(name), preset(name).build()
    assert type(model) is type(described)
    poses = _random_poses(model, 50)
    np.testing.assert_array_equal(described.inverse_kinematics(poses), model.inverse_kinematics(poses))
    np.testing.assert_array_equal(described.reachable(poses), model.reachable(poses))
    assert described.joint_limits.strut_diameter == model.joint_limits.strut_diameter
    np.testing.assert_array_equal(described.platform_anchors, model.platform_anchors)


def test_paper_presets_have_no_strut_diameter_the_evaluation_assumes_one():
    from hexapod.evaluation import EvaluationSettings

    model = hx.preset("paper-type1")
    assert model.joint_limits.strut_diameter == 0.0
    settings = EvaluationSettings()
    assert settings.assumed_strut_diameter == 1.0
    assert settings.model_for(model).joint_limits.strut_diameter == 1.0
    own = preset("paper-type1").with_values(strut_diameter=2.0).build()
    assert settings.model_for(own) is own  # a model's own diameter wins
    assert settings.replace(assumed_strut_diameter=0.0).model_for(model) is model
    with pytest.raises(hx.HexapodError, match="assumed_strut_diameter must be finite and >= 0"):
        settings.replace(assumed_strut_diameter=-1.0).options()


def test_unknown_preset_names_the_known_ones():
    with pytest.raises(hx.HexapodError, match=r"unknown preset 'nope' \(known: dietmaier, division-point"):
        hx.preset("nope")
