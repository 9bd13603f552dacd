"""``hexapod track``: the paper's movements A and B through the tracker, every variant; tables and plots."""

from __future__ import annotations

from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser("track", help="simulate tracking of movements A and B (tables + PNG plots)")
    p.add_argument("trajectories", nargs="*", default=["A", "B"], help="movements to run: A and/or B")
    p.add_argument("--out", default="docs/tracking", help="directory for results.md and the PNGs")
    p.add_argument("--period-ms", type=float, default=1.0, help="sampling period T in ms (paper: 1)")
    p.add_argument("--duration", type=float, default=4.0, help="run length in s (paper: 4)")
    p.add_argument("--no-plots", action="store_true", help="tables only")
    p.set_defaults(func=run)


def run(args) -> int:
    from .._core import HexapodError
    from ..tracking import write_report

    bad = [t for t in args.trajectories if t not in ("A", "B")]
    if bad:
        raise HexapodError(f"unknown movement {bad[0]!r}; choose A and/or B")

    text = write_report(Path(args.out), args.trajectories, plots=not args.no_plots,
                        period=args.period_ms * 1e-3, duration=args.duration)
    print(text)
    print(f"written: {Path(args.out) / 'results.md'}" + ("" if args.no_plots else " and PNGs"))
    return 0
