"""`hexapod reproduce --quick`: the report's parts exist and its numbers agree with the library API."""

import json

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
    # issue 19: the fidelity fit (read from docs/evaluation/fit.json) and the guideway division-point study
    assert "### The closest reading of the paper" in text  # its content: test_the_fit_subsection_reads_fit_json
    assert "### The guideway hexapod (type 2) through a division point" in text and "t = 1.363 s" in text
    guideway = results["tracking"]["guideway"]
    assert guideway["naive_silent_wrong"] > 100 and guideway["silent_wrong"][-1] == 0 and guideway["modes_real"] == [4]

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


def test_the_fit_subsection_reads_fit_json(tmp_path):
    """Section 1's fidelity fit: the committed docs/evaluation/fit.json as it is (the sanitizer run stages the
    package away from docs/, so the path comes from this file), and one line when it is missing."""
    from pathlib import Path

    from hexapod.studies.report import Report
    from hexapod.studies.reproduce import _fit_subsection

    path = Path(__file__).resolve().parents[2] / "docs" / "evaluation" / "fit.json"
    fit = json.loads(path.read_text())
    report = Report(tmp_path, "fit")
    assert _fit_subsection(report, path) == {k: fit[k]["score"] for k in ("type1", "type2", "common")}
    text = report.markdown()
    assert "docs/evaluation/fit.md" in text and f"{fit['readings_tried']} readings" in text
    assert f"| worst \\|Δ\\| |  |  | {100 * fit['type1']['score']:.1f}% |" in text
    assert "| cone: half-angle 45° instead of 22.5° |" in text  # the single choices that matter
    missing = Report(tmp_path / "missing", "fit")
    assert _fit_subsection(missing, tmp_path / "fit.json") == {}
    assert "No fidelity fit next to this package" in missing.markdown()


def test_reproduce_is_a_cli_command(capsys):
    assert main(["reproduce", "--help"]) == 0  # main returns the exit code of --help, it does not raise
    assert "--quick" in capsys.readouterr().out


def test_the_report_re_evaluates_the_committed_design_result(tmp_path):
    """Section 5 evaluates the design study's best design (docs/results/design) again: at the study's grid
    step it gives the study's numbers, and the paper design is the paper preset's."""
    import json

    from hexapod.studies.report import Report
    from pathlib import Path

    from hexapod.studies.reproduce import stage_design

    results_dir = Path(__file__).resolve().parents[2] / "docs" / "results" / "design"  # the sanitizer run stages the package
    summary = json.loads((results_dir / "type1_summary.json").read_text())
    plan = Plan.make(quick=True, quiet=True)
    assert plan.evaluation_step == summary["step"]  # the study's step: its numbers must come back exactly
    report = Report(tmp_path, "design")
    found = stage_design(report, plan, results_dir)
    assert found["best_volume"] == summary["best"]["step 4"]["volume"]
    # κ to rounding: the study ran before the singular values moved from JacobiSVD to one-sided Jacobi
    assert np.isclose(found["best_kappa"], summary["best"]["step 4"]["kappa"], rtol=1e-12, atol=0)
    assert found["paper_volume"] == summary["paper"]["step 4"]["volume"]
    assert found["best_volume"] > 2 * found["paper_volume"] and found["best_kappa"] <= found["paper_kappa"]
    md, _ = report.write()
    assert "5. Design optimisation" in md.read_text() and (tmp_path / "design_pareto_volume_kappa.png").exists()
    assert stage_design(Report(tmp_path / "elsewhere", "design"), plan, tmp_path / "missing") == {}
