"""``hexapod fk-study``: the static forward-kinematics comparison (tables + plot)."""

from __future__ import annotations

import pathlib


def register(subparsers) -> None:
    p = subparsers.add_parser("fk-study", help="static FK study: every formulation x solver (Markdown, CSV, PNG)")
    p.add_argument("--preset", default="industrial", help="geometry (default: industrial)")
    p.add_argument("--poses", type=int, default=200, help="random poses per initial-guess distance")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--max-evaluations", type=int, default=20000)
    p.add_argument("--repeats", type=int, default=3, help="timing passes over the grid (fastest kept)")
    p.add_argument("--no-nlopt", action="store_true", help="leave out the NLopt comparators")
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--out", default="docs/fk_study", help="output directory")
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import fk_study

    from ..progress import ProgressBar

    total = len(fk_study.solvers(not args.no_nlopt)) * len(fk_study.DISTANCES) * max(1, args.repeats)
    with ProgressBar(total, "fk-study") as bar:
        rows = fk_study.run_study(args.preset, args.poses, args.seed, args.max_evaluations, not args.no_nlopt,
                                  bar.advance, max(1, args.repeats))
    command = (
        f"hexapod fk-study --preset {args.preset} --poses {args.poses} --seed {args.seed} "
        f"--max-evaluations {args.max_evaluations} --repeats {args.repeats}" + (" --no-nlopt" if args.no_nlopt else "") + f" --out {args.out}"
    )
    title = f"Static forward-kinematics study: {args.preset}, {args.poses} poses, seed {args.seed}"
    for path in fk_study.write_outputs(rows, pathlib.Path(args.out), title, command, not args.no_plot):
        print(path)
    return 0
