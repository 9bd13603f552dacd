"""Typing: the committed stubs match the built module, py.typed ships, mypy passes on the examples,
inspect.signature works, and one version number everywhere."""
import glob
import inspect
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import hexapod as hx
from hexapod import _core

ROOT = Path(__file__).resolve().parents[2]
STUB = ROOT / "python" / "hexapod" / "_core.pyi"
NEEDS_NLOPT = pytest.mark.skipif(not hasattr(_core, "NloptAlgorithm"),
                                 reason="the committed stubs describe the module built with NLopt")


def stubs(*args):
    return subprocess.run([sys.executable, str(ROOT / "scripts" / "stubs.py"),
                           "--module-dir", str(Path(_core.__file__).parents[1]), *args],
                          capture_output=True, text=True, timeout=120, check=False)


@NEEDS_NLOPT
def test_committed_stubs_are_up_to_date():
    run = stubs("--check", "--output", str(STUB))
    assert run.returncode == 0, f"{run.stderr}\n{run.stdout[-3000:]}"


@NEEDS_NLOPT
def test_stale_stubs_are_detected(tmp_path):
    stale = tmp_path / "_core.pyi"
    stale.write_text(STUB.read_text().replace("def inverse_kinematics(self, poses: numpy.typing.ArrayLike,",
                                              "def inverse_kinematics(self, poses: object,", 1))
    run = stubs("--check", "--output", str(stale))
    assert run.returncode == 1 and "inverse_kinematics" in run.stdout


def test_stubs_type_arrays_as_numpy():
    text = STUB.read_text()
    assert ("def inverse_kinematics(self, poses: numpy.typing.ArrayLike, *, frames: Frames | None = None) -> "
            "numpy.typing.NDArray[numpy.float64]") in text
    assert "OK = 0" in text and "class HexapodError(ValueError)" in text
    untyped = re.findall(r"\b(\w*(?:pose|poses|lengths|sliders|anchors|axes|offset|rpy|translation|jacobian|guess|guesses|"
                         r"measurement|quaternion|rotation|twist|vector|current))(?:\w*): (?:typing\.Any|object)\b", text)
    assert not untyped, untyped


def test_package_is_typed_and_exports_its_api():
    assert (ROOT / "python" / "hexapod" / "py.typed").is_file()
    assert all(hasattr(hx, name) for name in hx.__all__)
    public = {name for name in dir(_core) if not name.startswith("_")}
    assert public <= set(hx.__all__), sorted(public - set(hx.__all__))


@pytest.mark.skipif(os.environ.get("HEXAPOD_SANITIZED") == "1",
                    reason="a static check: the dev run covers it (the sanitizer run stages another package tree)")
def test_mypy_passes_on_the_examples(tmp_path):
    examples = sorted(glob.glob(str(ROOT / "examples" / "*.py")))
    assert examples
    run = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(ROOT / "pyproject.toml"),
                          "--cache-dir", str(tmp_path / "mypy"), *examples],
                         capture_output=True, text=True, cwd=ROOT, timeout=300, check=False)
    assert run.returncode == 0, run.stdout + run.stderr


def test_inspect_signature_works():
    sig = inspect.signature(hx.StewartPlatform.inverse_kinematics)
    assert list(sig.parameters) == ["self", "poses", "frames"]
    assert list(inspect.signature(hx.StewartPlatform.paper_type1().inverse_kinematics).parameters) == ["poses", "frames"]
    options = inspect.signature(hx.TrackerOptions)
    assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in options.parameters.values())
    assert options.parameters["max_iterations"].default == 6
    assert inspect.signature(hx.pose_from_rpy).parameters.keys() == {"translation", "rpy"}


def test_every_function_has_a_signature_except_overloads():
    missing = []
    for name, value in vars(_core).items():
        functions = [(name, value)] if callable(value) and not isinstance(value, type) else []
        if isinstance(value, type) and value.__module__ == "hexapod._core":
            functions = [(f"{name}.{attr}", v) for attr, v in vars(value).items()
                         if callable(v) and type(v).__name__ == "instancemethod" and not attr.startswith("_pybind11")]
        for label, function in functions:
            try:
                inspect.signature(function)
            except ValueError:
                missing.append(label)
    assert set(missing) <= {"default_bounds", "evaluate_workspace"}, missing  # overloaded: no single signature


def test_one_version_number():
    cmake = re.search(r"project\(hexapod VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)
    pyproject = re.search(r'^version = "([0-9.]+)"', (ROOT / "pyproject.toml").read_text(), re.M).group(1)
    assert hx.__version__ == _core.__version__ == cmake == pyproject
