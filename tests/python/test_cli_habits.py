"""The habits every `hexapod` command shares (hexapod/cli/_common.py): --version, --quiet, '-' for
stdout, preset or TOML geometry, ./hexapod-out defaults, validation before work, one-line failures."""
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hexapod as hx
from hexapod.cli import build_parser, main
from hexapod.files import atomic_path, write_text
from hexapod.geometry_io import preset, save_geometry
from hexapod.progress import ProgressBar

PYTHON_DIR = str(Path(hx.__file__).resolve().parent.parent)


def one_line_error(capsys, start="hexapod"):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(start) and "Traceback" not in err[0], err
    return err[0]


def commands():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sub.choices


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"hexapod {hx.__version__}"


def test_every_command_has_quiet_and_help():
    for name, parser in commands().items():
        flags = {s for a in parser._actions for s in a.option_strings}
        assert {"--quiet", "-q", "--help"} <= flags, name


def test_json_dash_is_stdout_and_creates_no_file(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["evaluate", "paper-type1", "--step", "8", "--orientations", "1", "--json", "-", "--quiet"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["summary"]["orientations"] == 1  # only JSON on stdout
    assert "working-area volume" in captured.err  # the human summary moves to stderr
    assert not (tmp_path / "-").exists()
    lengths = [str(v) for v in hx.dietmaier_lengths()]
    assert main(["solutions", "dietmaier", "--lengths", *lengths, "--json"]) == 0  # flag alone: stdout
    assert len(json.loads(capsys.readouterr().out)["solutions"]) == 40
    assert main(["solutions", "dietmaier", "--lengths", *lengths, "--json", "modes.json", "-q"]) == 0
    assert len(json.loads((tmp_path / "modes.json").read_text())["solutions"]) == 40


def test_geometry_arguments_take_a_toml_file(tmp_path, capsys):
    path = tmp_path / "p1.toml"
    save_geometry(preset("paper-type1"), path)
    assert main(["info", str(path), "industrial"]) == 0
    out = capsys.readouterr().out
    assert f"== {path}" in out and "== industrial" in out
    poses = hx.sample_paper_trajectory("A", 1e-3, 0.02)
    np.save(tmp_path / "a.npy", poses)
    division = tmp_path / "division.toml"
    from hexapod.geometry_io import spec_from_model

    save_geometry(spec_from_model(hx.division_point_hexapod()), division)
    assert main(["track", "--poses", str(tmp_path / "a.npy"), "--geometry", str(division), "--no-plots",
                 "--out", str(tmp_path / "t"), "-q"]) == 0
    assert "User trajectory" in capsys.readouterr().out


def test_default_output_folder_is_hexapod_out_of_the_current_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["track", "A", "--duration", "0.05", "--no-plots", "-q"]) == 0
    assert (tmp_path / "hexapod-out" / "track" / "results.md").exists()
    assert main(["track", "A", "--out", "-", "--no-plots"]) == 2
    assert "'-' (stdout) is not one" in one_line_error(capsys)


@pytest.mark.parametrize("argv, code, message", [
    (["evaluate", "paper-type1", "--map", "q=3"], 2, "argument --map: must look like z=VALUE"),
    (["evaluate", "paper-type1", "--json", "/no/such/folder/out.json"], 1, "folder /no/such/folder does not exist"),
    (["evaluate", "paper-type1", "--plot", "."], 2, "--plot .: is a folder"),
    (["evaluate", "no-such-geometry"], 2, "neither a preset"),
    (["track", "--poses", "/no/such/poses.npy", "--no-plots"], 1, "--poses /no/such/poses.npy: no such file"),
    (["fk-study", "--poses", "0"], 2, "argument --poses: must be >= 1"),
    (["info", "paper-type3"], 2, "neither a preset"),
    (["evaluate"], 2, "give a GEOMETRY"),
])
def test_bad_arguments_fail_at_once_in_one_line(capsys, argv, code, message):
    assert main(argv) == code
    line = one_line_error(capsys)
    assert message in line
    # refused before any work: no progress bar was drawn (the error is the only stderr line)


def test_missing_matplotlib_is_one_line(monkeypatch, capsys, tmp_path):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "matplotlib" else real(name, *a))
    assert main(["evaluate", "paper-type1", "--plot", str(tmp_path / "m.png")]) == 1
    assert "--plot needs matplotlib, which is not installed (pip install 'hexapod[plot]')" in one_line_error(capsys)
    assert not (tmp_path / "m.png").exists()


def test_ctrl_c_exits_130_without_a_half_written_file(monkeypatch, capsys, tmp_path):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr("hexapod.evaluation.evaluate", interrupted)
    assert main(["evaluate", "paper-type1", "--json", str(tmp_path / "o.json"), "-q"]) == 130
    assert one_line_error(capsys) == "hexapod: error: interrupted"
    assert list(tmp_path.iterdir()) == []
    target = tmp_path / "report.md"
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []  # neither the target nor the temporary file
    write_text(target, "whole")
    assert target.read_text() == "whole" and len(list(tmp_path.iterdir())) == 1


def test_broken_pipe_is_quiet():
    env = dict(os.environ, PYTHONPATH=PYTHON_DIR)
    command = [sys.executable, "-c", "import sys; from hexapod.cli import main; sys.exit(main(sys.argv[1:]))",
               "info", "paper-type1", "paper-type2", "industrial", "dietmaier", "division-point"]
    with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env) as process:
        process.stdout.readline()
        process.stdout.close()  # what `| head -1` does
        err = process.stderr.read().decode()
        code = process.wait(timeout=60)
    assert "Traceback" not in err and "BrokenPipe" not in err, err
    assert code in (0, 141)


def test_progress_bar_estimates_the_time_left():
    now = [0.0]
    stream = io.StringIO()
    bar = ProgressBar(4, "work", stream=stream, clock=lambda: now[0])
    with bar:
        for _ in range(4):
            now[0] += 2.0
            bar.advance()
            if bar.done == 1:
                assert bar.remaining() == pytest.approx(6.0)
                assert "2.0s elapsed, ~6.0s left" in bar.timing()
    assert "100%" in stream.getvalue()
    quiet = io.StringIO()
    with ProgressBar(3, "quiet", stream=quiet, enabled=False) as silent:
        silent.advance(3)
    assert quiet.getvalue() == ""
