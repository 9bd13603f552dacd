"""``hexapod track``: the paper's movements A and B through the tracker, every variant; tables and plots."""

from __future__ import annotations


from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("track", help="simulate tracking of movements A and B (tables + PNG plots)")
    p.add_argument("trajectories", nargs="*", default=["A", "B"], help="movements to run: A and/or B")
    c.add_out_dir_argument(p, "track", "results.md and the PNGs")
    p.add_argument("--period-ms", type=c.positive_float, default=1.0, help="sampling period T in ms (paper: 1)")
    p.add_argument("--duration", type=c.positive_float, default=4.0, help="run length in s (paper: 4)")
    p.add_argument("--no-plots", action="store_true", help="tables only")
    p.add_argument("--poses", help="a user trajectory instead: poses sampled at --period-ms, run on --geometry; a .npy "
                   "file of (N, 4, 4) or a CSV of 16 (or 12) values per row, each pose row-major (hexapod.load_poses)")
    p.add_argument("--orthonormalize", action="store_true",
                   help="project each --poses rotation onto the nearest rotation (rotations rounded in a file "
                        "fail the 1e-6 rigidity check)")
    c.add_geometry_argument(p, "--geometry", "--preset", dest="geometry", default="division-point",
                            help=c.geometry_help("geometry for --poses") + "; default: division-point")
    c.add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from ..studies.tracking import default_variants, write_report

    if args.poses:
        return run_user(args)
    bad = [t for t in args.trajectories if t not in ("A", "B")]
    if bad:
        raise c.UsageError(f"unknown movement {bad[0]!r}; choose A and/or B")
    if not args.no_plots:
        c.require_module("matplotlib", "track's plots (or --no-plots)")
    out = c.prepare_out_dir(c.default_out("track", args.out))
    steps = len(default_variants()) * len(args.trajectories) * (1 if args.no_plots else 2)  # runs, plots
    with c.progress(args, steps, "track") as bar:
        text = write_report(out, args.trajectories, plots=not args.no_plots,
                            period=args.period_ms * 1e-3, duration=args.duration, progress=bar.advance)
    print(text)
    c.message(args, f"written: {out / 'results.md'}" + ("" if args.no_plots else " and PNGs"))
    return 0


def run_user(args) -> int:
    from .._core import HexapodError
    from ..poses import load_poses
    from ..studies.tracking import default_variants, flagged_table, plot_errors, run_study, slug, table

    c.check_input(args.poses, "--poses")
    model = c.build_model(args.geometry)
    if not args.no_plots:
        c.require_module("matplotlib", "track's plots (or --no-plots)")
    out = c.prepare_out_dir(c.default_out("track", args.out))
    poses = load_poses(args.poses, orthonormalize=args.orthonormalize)
    if len(poses) < 2:
        raise HexapodError(f"--poses {args.poses}: a trajectory needs at least 2 poses (got {len(poses)})")
    with c.progress(args, len(default_variants()) * (1 if args.no_plots else 2), "track") as bar:
        results = run_study(poses, model, period=args.period_ms * 1e-3, progress=bar.advance)
        if not args.no_plots:
            for r in results:
                plot_errors(r, out / f"user_{slug(r['variant'].name)}.png", f"{args.poses}: {r['variant'].name}")
                bar.advance()
    text = table(results, f"User trajectory {args.poses} on {args.geometry}") + "\n" + flagged_table(results, "Flagged cycles")
    print(text)
    return 0
