"""``hexapod reproduce``: the paper's whole study as one report."""

from __future__ import annotations

from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser("reproduce", help="run the paper's whole study and write one report")
    p.add_argument("--out", default="reports/paper", help="output folder (default: reports/paper)")
    p.add_argument("--quick", action="store_true", help="coarse settings, about 30 s")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..reproduce import reproduce, summary_lines

    results = reproduce(Path(args.out), quick=args.quick)
    print("\n".join(summary_lines(results)))
    return 0
