"""Issue 19 item 4: simulate_tracking for the guideway hexapod and the division-point study."""
import numpy as np
import pytest

import hexapod as hx
from hexapod.studies import guideway_tracking_study as study


@pytest.fixture(scope="module")
def result():
    return study.run_study(duration=1.6)  # the first division point (t = 1.363 s) and 0.24 s after it


def test_simulate_tracking_takes_a_guideway_hexapod():
    g = hx.GuidewayHexapod.paper_type2()
    poses = study.truth(g, duration=0.2)
    run = hx.simulate_tracking(g, poses)
    assert run["error"].shape == (len(poses) - 1, 6)
    assert run["max_error"] < 1e-9 and run["wrong"] == 0 and run["flagged"] == 0
    off = poses[:2].copy()
    off[1, 2, 3] += 100.0
    with pytest.raises(hx.HexapodError, match="off a guideway"):
        hx.simulate_tracking(g, off)


def test_movement_g_crosses_a_division_point(result):
    (first,) = result["division_points"]
    assert first["time"] == pytest.approx(1.363, abs=0.002)
    assert first["sigma_min"] < 1e-3 * result["sigma_min_median"]


def test_naive_tracker_leaves_the_branch_predictors_do_not(result):
    runs = {r["variant"]: r for r in result["runs"]}
    naive = runs["previous, monitor only, no latch"]
    assert naive["wrong"] > 100 and naive["silent_wrong"] > 100  # silently on the other branch
    assert runs["previous (naive), monitor only"]["silent_wrong"] == 0  # the latch flags it
    for name, r in runs.items():
        if not name.startswith("previous") or name.endswith("guarded"):
            assert r["wrong"] == 0 and r["silent_wrong"] == 0 and r["max_error"] < 1e-8, name
            assert 0 < r["flagged"] < 10, name  # the division point is flagged near-singular


def test_two_assembly_modes_meet_at_the_division_point(result):
    modes = {m["offset_ms"]: m for m in result["modes"]}
    assert all(m["nearest"][0] < 1e-9 for m in modes.values())  # the true pose is a mode
    second = {k: m["nearest"][1] for k, m in modes.items()}
    assert second[0] < 0.02 < second[-20] and second[0] < second[20] < second[200]
    assert len({m["real"] for m in modes.values()}) == 1  # they touch and part: the count is unchanged
    assert "t = 1.363 s" in study.render(result)
