"""What the Python layer adds to solve_all: result types and shapes, batch, errors, the CLI."""

import json

import numpy as np
import pytest

import hexapod as hx
from hexapod.cli import main

from hexapod.presets import DIETMAIER_LENGTHS


@pytest.fixture
def dietmaier():
    return hx.dietmaier_platform()


def test_dietmaier_forty_real(dietmaier):
    result = hx.solve_all(dietmaier, DIETMAIER_LENGTHS)
    assert result.status == hx.Status.OK
    assert len(result) == 40 and result.report.num_finite == 40 and result.report.complete
    poses = result.poses
    assert poses.shape == (40, 4, 4)
    q = dietmaier.inverse_kinematics(poses)
    assert np.abs(q - DIETMAIER_LENGTHS).max() <= 1e-10
    np.testing.assert_array_equal(poses[5], result.solutions[5].pose)


def test_path_tracker_kernels_named():
    assert hx.path_tracker_kernels() in ("avx512", "avx2", "sse2", "neon", "generic")


def test_batch_matches_single(dietmaier):
    lengths = np.array([DIETMAIER_LENGTHS] * 3)
    lengths[1] *= 1.01
    results = hx.solve_all_batch(dietmaier, lengths, num_threads=2)
    assert len(results) == 3
    single = hx.solve_all(dietmaier, lengths[1])
    np.testing.assert_array_equal(results[1].poses, single.poses)
    with pytest.raises(hx.HexapodError, match=r"\(N, 6\)"):
        hx.solve_all_batch(dietmaier, np.ones((3, 5)))


def test_bad_input(dietmaier):
    assert hx.solve_all(dietmaier, [np.nan, 1, 1, 1, 1, 1]).status == hx.Status.INVALID_INPUT
    with pytest.raises(hx.HexapodError, match="lengths"):
        hx.solve_all(dietmaier, [1, 2, 3])
    with pytest.raises(hx.HexapodError, match="max_attempts"):
        hx.solve_all(dietmaier, DIETMAIER_LENGTHS, max_attempts=0)
    unreachable = hx.solve_all(dietmaier, [10, 0.1, 10, 0.1, 10, 0.1])
    assert unreachable.status == hx.Status.OK and len(unreachable) == 0


def test_nearby_modes(dietmaier):
    result = hx.solve_all(dietmaier, DIETMAIER_LENGTHS)
    modes = hx.nearby_assembly_modes(dietmaier, DIETMAIER_LENGTHS, result.poses[3])
    assert modes[0].distance < 1e-9 and modes[0].error.shape == (6,)
    assert all(a.distance <= b.distance for a, b in zip(modes, modes[1:]))


def test_cli_table_json_and_plot(tmp_path, capsys, dietmaier):
    from hexapod.geometry_io import save_geometry, spec_from_model

    geometry = tmp_path / "dietmaier.toml"
    save_geometry(spec_from_model(dietmaier, "dietmaier"), geometry)
    png = tmp_path / "modes.png"
    assert main(["solutions", str(geometry), "--lengths", *map(str, DIETMAIER_LENGTHS), "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "40 real of 40 finite" in out and "complete (40 of 40)" in out
    assert png.stat().st_size > 10000
    assert main(["solutions", "industrial", "--from-pose", "0", "0", "0.5", "0", "0", "0", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["report"]["num_finite"] == 28 and len(data["solutions"]) == 8
    assert main(["solutions", "no-such-geometry", "--lengths", "1", "1", "1", "1", "1", "1"]) == 2
    assert main(["solutions", "industrial", "--lengths", "1", "1", "nan", "1", "1", "1"]) == 2
