"""The ``hexapod`` command. Each module in this package that defines ``register(subparsers)`` adds
one subcommand; ``register`` sets ``func`` (called with the parsed args, returns an exit code)."""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from typing import List, Optional


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="hexapod", description="Kinematics of Stewart-platform manipulators.")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        loaded = importlib.import_module(f"{__name__}.{module.name}")
        if hasattr(loaded, "register"):
            loaded.register(subparsers)
    return parser


def main(argv: Optional[List[str]] = None) -> int:
    try:
        return _run(argv)
    except KeyboardInterrupt:  # Ctrl-C: the long calls stop promptly; no traceback, the shell's code
        print("hexapod: interrupted", file=sys.stderr)
        return 130


def _run(argv: Optional[List[str]]) -> int:
    from .._core import HexapodError

    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except HexapodError as error:
        print(f"hexapod: error: {error}", file=sys.stderr)
        return 2
