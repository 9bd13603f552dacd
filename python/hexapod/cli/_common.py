"""What every ``hexapod`` command does the same way. A new command follows these rules by using
these helpers (``hexapod/cli/evaluate.py`` and ``solutions.py`` are worked examples):

1. **Geometry.** Every geometry argument takes a preset name or a TOML file:
   ``add_geometry_argument(p)`` declares it, ``load_geometry_arg(text)`` (or ``build_model``)
   resolves it. Never call ``hexapod.preset`` on a user string directly.
2. **Outputs.** ``-`` means stdout for every file output (``add_output_argument``). File outputs
   are validated before any work (``check_output``: the folder exists and is writable, the path is
   not a folder) and written whole or not at all (``write_output`` / ``output_path``: temp file +
   rename, so Ctrl-C leaves no half-written file). A folder output (``--out``) defaults to
   ``./hexapod-out/<command>/`` (``default_out``), never to a folder of the source tree, and is
   created before the work starts (``prepare_out_dir``). While data goes to stdout, messages go to
   stderr (``message``).
3. **Validation first.** Parse and check every argument (``argparse`` ``type=`` functions, e.g.
   ``map_plane``; ``require_module('matplotlib', '--plot')``; input files with ``check_input``)
   before any computation: a wrong ``--map q=3`` is refused at once.
4. **Progress and --quiet.** Every command has ``--quiet`` (``add_quiet``); anything that may run
   longer than a second shows ``hexapod.progress.ProgressBar`` (``progress(args, total, label)``)
   on stderr, with the time left.
5. **Failures.** Raise ``UsageError`` (bad argument: exit 2), ``hexapod.HexapodError`` (bad input
   value: exit 2) or ``CommandError`` (the run failed: exit 1). ``hexapod.cli.main`` prints every
   failure as one line ``hexapod: error: ...`` on stderr, never a traceback: also an ``OSError``
   (unwritable output, missing input: exit 1), a missing optional module (exit 1), Ctrl-C (exit 130)
   and a closed pipe (``hexapod ... | head``: quiet, exit 141).
"""

from __future__ import annotations

import argparse
import contextlib
import importlib.util
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Iterator, Optional, Tuple, Union

STDOUT = "-"
OUT_ROOT = "hexapod-out"


class UsageError(Exception):
    """A wrong argument: one line on stderr, exit 2."""


class CommandError(Exception):
    """The command could not do its work: one line on stderr, exit 1."""


# --- geometry ------------------------------------------------------------------------------------

def geometry_help(what: str = "geometry") -> str:
    from ..presets import preset_names

    return f"{what}: a preset ({', '.join(preset_names())}) or a geometry TOML file (docs/geometry_files.md)"


def add_geometry_argument(parser, *flags: str, **kwargs) -> None:
    """``parser.add_argument(*flags)`` for a geometry (positional ``geometry`` when no flags)."""
    kwargs.setdefault("help", geometry_help())
    kwargs.setdefault("metavar", "GEOMETRY")
    parser.add_argument(*(flags or ("geometry",)), **kwargs)


def load_geometry_arg(text: str):
    """The ``GeometryFile`` of a preset name or a TOML path (errors name the argument)."""
    from ..geometry_io import resolve_geometry

    return resolve_geometry(text)


def build_model(text: str):
    """The model (StewartPlatform or GuidewayHexapod) of a preset name or a TOML path."""
    from ..presets import PRESETS

    if text in PRESETS:
        return PRESETS[text]()
    return load_geometry_arg(text).build()


def geometry_label(text: str, spec=None) -> str:
    return (spec.name if spec is not None and spec.name else "") or str(text)


# --- outputs -------------------------------------------------------------------------------------

def add_output_argument(parser, flag: str, metavar: str = "OUT", help: str = "", optional_value: bool = False) -> None:
    """A file output; ``-`` is stdout. With ``optional_value`` the flag alone means stdout."""
    text = (help + "; " if help else "") + "'-' = stdout"
    if optional_value:
        parser.add_argument(flag, metavar=metavar, nargs="?", const=STDOUT, help=text + " (the default when no OUT)")
    else:
        parser.add_argument(flag, metavar=metavar, help=text)


def add_out_dir_argument(parser, command: str, what: str = "results") -> None:
    parser.add_argument("--out", metavar="DIR", default=None,
                        help=f"folder for the {what} (default: ./{OUT_ROOT}/{command}/)")


def default_out(command: str, out: Optional[str]) -> Path:
    """The folder a command writes into: the user's ``--out`` or ``./hexapod-out/<command>``."""
    if out == STDOUT:
        raise UsageError("--out names a folder; '-' (stdout) is not one")
    return Path(out) if out else Path(OUT_ROOT) / command


def prepare_out_dir(path: Path) -> Path:
    """Creates the output folder (before the work) and checks that it is writable."""
    try:
        path.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise UsageError(f"--out {path}: exists and is not a folder") from None
    except OSError as error:
        raise CommandError(f"--out {path}: cannot create the folder: {error.strerror}") from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise CommandError(f"--out {path}: folder is not writable")
    return path


def check_output(path: Optional[str], option: str) -> None:
    """Refuses (before any work) a file output that cannot be written."""
    if path is None or path == STDOUT:
        return
    p = Path(path)
    if p.is_dir():
        raise UsageError(f"{option} {path}: is a folder, not a file")
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise CommandError(f"{option} {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK | os.X_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise CommandError(f"{option} {path}: not writable")


def check_input(path: Optional[str], option: str) -> None:
    """Refuses (before any work) an input file that cannot be read."""
    if path is None:
        return
    p = Path(path)
    if not p.exists():
        raise CommandError(f"{option} {path}: no such file")
    if p.is_dir():
        raise CommandError(f"{option} {path}: is a folder, not a file")
    if not os.access(p, os.R_OK):
        raise CommandError(f"{option} {path}: not readable")


def uses_stdout(*paths: Optional[str]) -> bool:
    return any(p == STDOUT for p in paths)


def write_output(path: str, data: Union[str, bytes]) -> None:
    """Writes ``data`` to the file ``path`` atomically, or to stdout for ``-``."""
    if path == STDOUT:
        if isinstance(data, bytes):
            sys.stdout.flush()
            sys.stdout.buffer.write(data)
            sys.stdout.buffer.flush()
        else:
            sys.stdout.write(data)
            sys.stdout.flush()
        return
    from ..files import write_bytes, write_text

    (write_bytes if isinstance(data, bytes) else write_text)(path, data)


@contextlib.contextmanager
def output_path(path: str, suffix: str = "") -> Iterator[Path]:
    """A path for a writer that needs one (e.g. ``savefig``): a temp file renamed to ``path`` at
    the end, or, for ``-``, a temp file whose bytes are then copied to stdout."""
    if path != STDOUT:
        from ..files import atomic_path

        with atomic_path(path) as tmp:
            yield tmp
        return
    folder = tempfile.mkdtemp(prefix="hexapod-")
    try:
        tmp = Path(folder) / f"stdout{suffix}"
        yield tmp
        write_output(STDOUT, tmp.read_bytes())
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def message(args, text: str, data_on_stdout: bool = False) -> None:
    """A note for the user (``wrote ...``): stdout, or stderr while stdout carries data; silent
    with --quiet. The command's results are printed with ``result``, which --quiet keeps."""
    if getattr(args, "quiet", False):
        return
    print(text, file=sys.stderr if data_on_stdout else sys.stdout)


def result(text: str, data_on_stdout: bool = False) -> None:
    """The command's human-readable result (stderr while stdout carries data)."""
    print(text, file=sys.stderr if data_on_stdout else sys.stdout)


# --- validation ----------------------------------------------------------------------------------

def require_module(name: str, option: str, extra: str = "plot") -> None:
    """Refuses an option whose optional dependency is missing (before any work)."""
    if importlib.util.find_spec(name) is None:
        raise CommandError(f"{option} needs {name}, which is not installed (pip install 'hexapod[{extra}]')")


def map_plane(text: str) -> Tuple[str, float]:
    """argparse ``type=`` for ``AXIS=VALUE`` planes: ``z=48`` -> ("z", 48.0)."""
    match = re.fullmatch(r"\s*([xyz])\s*=\s*(\S+)\s*", text)
    if not match:
        raise argparse.ArgumentTypeError(f"must look like z=VALUE, x=VALUE or y=VALUE (got {text!r})")
    try:
        value = float(match.group(2))
    except ValueError:
        raise argparse.ArgumentTypeError(f"the value is not a number (got {text!r})") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"the value must be finite (got {text!r})")
    return match.group(1), value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not (value > 0 and value != float("inf")):
        raise argparse.ArgumentTypeError(f"must be finite and > 0 (got {text})")
    return value


def nonnegative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0 (got {text})")
    return value


def positive_int(text: str) -> int:
    value = nonnegative_int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1 (got {text})")
    return value


# --- progress ------------------------------------------------------------------------------------

def add_quiet(parser) -> None:
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no notes on stderr")


def progress(args, total: int, label: str):
    """The command's progress bar (stderr, with the time left; silent with --quiet)."""
    from ..progress import ProgressBar

    return ProgressBar(total, label, enabled=not getattr(args, "quiet", False))
