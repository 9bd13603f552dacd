"""The ``hexapod`` command. Each module in this package that defines ``register(subparsers)`` adds
one subcommand; ``register`` sets ``func`` (called with the parsed args, returns an exit code).
The conventions every command follows (geometry arguments, outputs, ``-`` for stdout, --quiet,
progress, exit codes) are at the top of ``_common.py``."""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from typing import List, Optional


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line on stderr (exit 2), pointing at --help."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    from .. import __version__

    parser = _Parser(prog="hexapod", description="Kinematics of Stewart-platform manipulators.")
    parser.add_argument("--version", action="version", version=f"hexapod {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        loaded = importlib.import_module(f"{__name__}.{module.name}")
        if hasattr(loaded, "register"):
            loaded.register(subparsers)
    return parser


def main(argv: Optional[List[str]] = None) -> int:
    """Runs one command; every failure is one line on stderr and an exit code (see _common.py)."""
    try:
        return _run(argv)
    except KeyboardInterrupt:
        _error("interrupted")
        return 130
    except BrokenPipeError:
        _silence_stdout()
        return 141  # 128 + SIGPIPE, as a shell reports a command killed by a closed pipe


def _run(argv: Optional[List[str]]) -> int:
    from .._core import HexapodError
    from ._common import CommandError, UsageError

    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:  # usage errors (2), --help and --version (0): returned, not raised
        return exit_.code if isinstance(exit_.code, int) else 2
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, inside the BrokenPipeError handler
        return code
    except (UsageError, HexapodError) as error:
        _error(str(error))
        return 2
    except CommandError as error:
        _error(str(error))
        return 1
    except ModuleNotFoundError as error:
        _error(f"{error.name or error} is not installed (pip install 'hexapod[plot]' for matplotlib, "
               f"'hexapod[scipy]' for scipy)")
        return 1
    except OSError as error:
        if isinstance(error, BrokenPipeError):
            raise
        where = f"{error.filename}: " if error.filename else ""
        _error(f"{where}{error.strerror or error}")
        return 1


def _error(text: str) -> None:
    print(f"hexapod: error: {text}", file=sys.stderr)


def _silence_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null so that the interpreter's final flush is quiet."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
