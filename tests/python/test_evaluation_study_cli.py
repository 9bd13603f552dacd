"""The one evaluation command: `hexapod evaluate --sensitivity` writes the study that is committed in
docs/results/evaluation (re-rendered here from its results.json, which takes no computing)."""
import shutil
from pathlib import Path

from hexapod.cli import main

RESULTS = Path(__file__).resolve().parents[2] / "docs" / "results" / "evaluation"
FIT = Path(__file__).resolve().parents[2] / "docs" / "evaluation" / "fit.json"


def test_render_only_reproduces_the_committed_readme(tmp_path, capsys):
    shutil.copy(RESULTS / "results.json", tmp_path / "results.json")
    assert main(["evaluate", "--sensitivity", "--render-only", "--out", str(tmp_path), "--fit", str(FIT), "-q"]) == 0
    assert (tmp_path / "README.md").read_text(encoding="utf-8") == (RESULTS / "README.md").read_text(encoding="utf-8")
    assert capsys.readouterr().err == ""


def test_sensitivity_takes_no_geometry_and_the_geometry_form_takes_no_study_options(capsys):
    assert main(["evaluate", "paper-type1", "--sensitivity"]) == 2
    assert "it takes no GEOMETRY" in capsys.readouterr().err
    assert main(["evaluate", "paper-type1", "--quick"]) == 2
    assert "belong to --sensitivity" in capsys.readouterr().err
