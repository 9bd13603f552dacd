"""docs/evaluation/fit.json (issue 19): the stored best readings re-evaluate to the stored numbers."""
import json
import math
import os
from pathlib import Path

import pytest

from hexapod.evaluation import PAPER_TABLE, EvaluationSettings, evaluate
from hexapod.studies.fidelity_study import MEASURES, TYPES, build_spec, score
from hexapod.geometry_io import resolve_geometry

ROOT = Path(__file__).resolve().parents[2]
FIT = json.loads((ROOT / "docs/evaluation/fit.json").read_text())


def _summary(kind: str, settings: dict) -> dict:
    geometry = FIT[kind]["geometry"]
    path = ROOT / geometry
    model = resolve_geometry(path if path.exists() else geometry).build()
    s = evaluate(model, EvaluationSettings(**settings)).summary()
    return {"volume": s["volume"], **{k: s[k]["mean"] for k in MEASURES[1:]}}


@pytest.mark.parametrize("kind", list(TYPES))
def test_fit_json_is_consistent(kind):
    r = FIT[kind]
    assert r["paper"] == PAPER_TABLE[TYPES[kind]]
    assert set(r["ours"]) == set(MEASURES)
    EvaluationSettings(**r["settings"]).options()  # valid keyword arguments and values
    worst, diffs = score(kind, r["ours"])
    assert worst == pytest.approx(r["score"]) and diffs == pytest.approx(r["diffs"])
    # the geometry is a preset or a TOML file of the repository, and it is the stated reading
    geometry = r["geometry"]
    spec = resolve_geometry(ROOT / geometry if (ROOT / geometry).exists() else geometry)
    assert spec == build_spec(kind, r["geometry_reading"]) or spec.values == build_spec(kind, r["geometry_reading"]).values
    assert FIT["readings_tried"] > 100
    # the stored reading is the best of those confirmed at the paper's step
    assert r["score"] == pytest.approx(min(f["score"] for f in r["confirmed"]))
    assert r["confirmed"][0]["settings"] == {k: v for k, v in r["settings"].items() if k != "step"}


@pytest.mark.parametrize("kind", list(TYPES))
def test_coarse_numbers_reproduce(kind):
    coarse = FIT[kind]["coarse"]
    assert coarse["settings"]["step"] >= 3  # a few seconds at most
    ours = _summary(kind, coarse["settings"])
    assert ours == pytest.approx(coarse["ours"], rel=1e-9)


@pytest.mark.skipif(os.environ.get("HEXAPOD_SANITIZED") == "1",
                    reason="step 1 takes ~5 s here, minutes under ASan; the coarse check runs the same code")
@pytest.mark.parametrize("kind", list(TYPES))
def test_paper_step_numbers_reproduce(kind):
    ours = _summary(kind, FIT[kind]["settings"])
    assert ours == pytest.approx(FIT[kind]["ours"], rel=1e-9)
    assert math.isfinite(FIT[kind]["score"])
