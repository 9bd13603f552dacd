"""`hexapod reproduce --quick`: the report's parts exist and its numbers agree with the library API."""

import numpy as np

import hexapod as hx
from hexapod.studies import tracking
from hexapod.cli import main
from hexapod.evaluation import EvaluationSettings, evaluate
from hexapod.geometry_io import resolve_geometry
from hexapod.presets import DIETMAIER_LENGTHS, dietmaier_platform
from hexapod.studies.reproduce import Plan, reproduce


def test_reproduce_quick_report_matches_the_api(tmp_path):
    results = reproduce(tmp_path, quick=True)
    md, page = results["markdown"], results["html"]
    text = md.read_text()
    for part in ("1. Kinematic evaluation", "2. Forward kinematics", "3. Dynamic tracking", "4. All assembly modes",
                 "Machine:"):
        assert part in text
    for figure in ("fig5_paper-type1.png", "fig5_paper-type2.png", "fk_study.png"):
        assert (tmp_path / figure).stat().st_size > 1000 and f"({figure})" in text
    assert page.read_text().count("data:image/png;base64,") == len(list(tmp_path.glob("*.png")))

    # the same numbers, recomputed through the public API
    plan = Plan.make(quick=True)
    model = resolve_geometry("paper-type1").build()
    volume = evaluate(model, EvaluationSettings(step=plan.evaluation_step)).summary()["volume"]
    assert results["evaluation"]["summaries"]["paper-type1"]["volume"] == volume
    assert f"| working-area volume | 16919 | {volume:.6g} |" in text
    dietmaier = hx.solve_all(dietmaier_platform(), DIETMAIER_LENGTHS)
    assert results["all_solutions"]["dietmaier_real"] == len(dietmaier) == 40
    b = tracking.run_study("B")
    assert [r["silent_wrong"] for r in results["tracking"]["B"]] == [r["silent_wrong"] for r in b]
    assert np.isfinite(results["seconds"])


def test_reproduce_is_a_cli_command(capsys):
    assert main(["reproduce", "--help"]) == 0  # main returns the exit code of --help, it does not raise
    assert "--quick" in capsys.readouterr().out
