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
    p.add_argument("--poses", help="a user trajectory instead: .npy file of (N, 4, 4) poses sampled at --period-ms, "
                   "run on --geometry")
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
    with c.progress(args, len(default_variants()) * len(args.trajectories), "track") as bar:
        text = write_report(out, args.trajectories, plots=not args.no_plots,
                            period=args.period_ms * 1e-3, duration=args.duration, progress=bar.advance)
    print(text)
    c.message(args, f"written: {out / 'results.md'}" + ("" if args.no_plots else " and PNGs"))
    return 0


def run_user(args) -> int:
    import numpy as np

    from .._core import HexapodError
    from ..studies.tracking import default_variants, flagged_table, plot_errors, run_study, slug, table

    c.check_input(args.poses, "--poses")
    model = c.build_model(args.geometry)
    if not args.no_plots:
        c.require_module("matplotlib", "track's plots (or --no-plots)")
    out = c.prepare_out_dir(c.default_out("track", args.out))
    try:
        poses = np.load(args.poses, allow_pickle=False)
    except (ValueError, OSError) as error:
        raise c.CommandError(f"--poses {args.poses}: not a .npy array file ({error})") from None
    if poses.ndim != 3 or poses.shape[1:] != (4, 4):
        raise HexapodError(f"--poses {args.poses}: expected an (N, 4, 4) array of poses, got shape {poses.shape}")
    with c.progress(args, len(default_variants()), "track") as bar:
        results = run_study(poses, model, period=args.period_ms * 1e-3, progress=bar.advance)
    text = table(results, f"User trajectory {args.poses} on {args.geometry}") + "\n" + flagged_table(results, "Flagged cycles")
    if not args.no_plots:
        for r in results:
            plot_errors(r, out / f"user_{slug(r['variant'].name)}.png", f"{args.poses}: {r['variant'].name}")
    print(text)
    return 0
