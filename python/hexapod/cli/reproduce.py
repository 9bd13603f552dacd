"""``hexapod reproduce``: the paper's whole study as one report."""

from __future__ import annotations

from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("reproduce", help="run the paper's whole study and write one report")
    c.add_out_dir_argument(p, "reproduce", "report (report.md, report.html and the PNGs)")
    p.add_argument("--quick", action="store_true", help="coarse settings, about 30 s")
    c.add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    c.require_module("matplotlib", "reproduce (the report's figures)")
    out = c.prepare_out_dir(c.default_out("reproduce", args.out))
    from ..studies.reproduce import reproduce, summary_lines

    results = reproduce(out, quick=args.quick, quiet=args.quiet)
    print("\n".join(summary_lines(results)))
    return 0
