"""``hexapod fk-study``: the static forward-kinematics comparison (tables + plot)."""

from __future__ import annotations

import shlex

from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("fk-study", help="static FK study: every formulation x solver (Markdown, CSV, PNG)")
    c.add_geometry_argument(p, "--geometry", "--preset", dest="geometry", default="industrial",
                            help=c.geometry_help() + "; default: industrial")
    p.add_argument("--poses", type=c.positive_int, default=200, help="random poses per initial-guess distance")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--max-evaluations", type=c.positive_int, default=20000)
    p.add_argument("--repeats", type=c.positive_int, default=3, help="timing passes over the grid (fastest kept)")
    p.add_argument("--no-nlopt", action="store_true", help="leave out the NLopt comparators")
    p.add_argument("--no-plot", action="store_true")
    c.add_out_dir_argument(p, "fk-study", "tables and the plot")
    c.add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from .._core import ForwardKinematics, HexapodError, StewartPlatform
    from ..studies import fk_study

    model = c.build_model(args.geometry)
    if not isinstance(model, StewartPlatform):
        raise HexapodError(f"{args.geometry!r} is not a Stewart platform (the FK study needs extensible struts)")
    if not args.no_plot:
        c.require_module("matplotlib", "fk-study's plot (or --no-plot)")
    out = c.prepare_out_dir(c.default_out("fk-study", args.out))
    fk = ForwardKinematics(model)
    cases = sum(fk.supports(s.formulation) for s in fk_study.solvers(not args.no_nlopt)) * len(fk_study.DISTANCES)
    with c.progress(args, cases * args.repeats, "fk-study") as bar:
        rows = fk_study.run_study(args.geometry, args.poses, args.seed, args.max_evaluations, not args.no_nlopt,
                                  bar.advance, args.repeats)
    command = (
        f"hexapod fk-study --geometry {shlex.quote(args.geometry)} --poses {args.poses} --seed {args.seed} "
        f"--max-evaluations {args.max_evaluations} --repeats {args.repeats}"
        + (" --no-nlopt" if args.no_nlopt else "") + f" --out {shlex.quote(str(out))}"
    )
    title = f"Static forward-kinematics study: {args.geometry}, {args.poses} poses, seed {args.seed}"
    for path in fk_study.write_outputs(rows, out, title, command, not args.no_plot):
        print(path)
    return 0
