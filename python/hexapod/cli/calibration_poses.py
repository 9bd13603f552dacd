"""``hexapod calibration-poses GEOMETRY -k 30``: where to measure before measuring — K poses of the
working area chosen D-optimally for the calibration (docs/calibration.md)."""

from __future__ import annotations

import math

import numpy as np

from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("calibration-poses", help="choose K poses that make a calibration identifiable")
    c.add_geometry_argument(p)
    p.add_argument("-k", type=int, default=30, help="number of poses to measure (default 30)")
    p.add_argument("--candidates", type=int, default=500, help="working-area candidates to choose from (default 500)")
    p.add_argument("--max-angle-deg", type=float, default=15.0, help="largest roll/pitch/yaw of a candidate")
    p.add_argument("--radius", type=float, help="half-width of the candidate position box around home "
                   "(default 0.3 of the stroke / mean guideway length)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--free", nargs="+", metavar="NAME", default=None, help="parameters to identify (as calibrate)")
    c.add_output_argument(p, "--out", metavar="FILE.csv", help="write the chosen poses with their nominal readings "
                   "(the measurement file format, to be overwritten with real readings)")
    c.add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import _core as hx
    from ..calibration import calibration_candidates, calibration_design, select_calibration_poses, write_measurements
    c.check_output(args.out, "--out")
    if args.k < 1:
        raise c.UsageError(f"-k {args.k}: must be >= 1")
    to_stdout = c.uses_stdout(args.out)
    say = lambda text: c.result(text, to_stdout)  # noqa: E731
    model = c.build_model(args.geometry)
    candidates = calibration_candidates(model, count=args.candidates, max_angle=math.radians(args.max_angle_deg),
                                        radius=args.radius, seed=args.seed)
    if args.k > len(candidates):
        raise hx.HexapodError(f"-k {args.k}: only {len(candidates)} feasible candidates were found")
    chosen = select_calibration_poses(model, candidates, args.k, args.free)
    first = calibration_design(model, candidates[: args.k], args.free)
    if args.out:  # the file first: a reader of the table that closes early (| head) must not cost it
        poses = candidates[chosen.indices]
        with c.output_path(args.out, ".csv") as tmp:
            write_measurements(tmp, poses, model.inverse_kinematics(poses))
    say(f"{args.k} of {len(candidates)} feasible candidates, chosen for the largest det(J^T J):")
    say(f"{'':<22}{'chosen':>14}{'first K':>14}")
    for label, a, b in [("observability index", chosen.observability_index, first.observability_index),
                        ("sigma_min", chosen.sigma_min, first.sigma_min),
                        ("condition number", chosen.condition_number, first.condition_number)]:
        say(f"{label:<22}{a:>14.5g}{b:>14.5g}")
    say(f"identifiable: {'yes' if chosen.identifiable else 'NO (add poses, widen the area or free fewer parameters)'}")
    say(f"{'#':>3} {'x':>11} {'y':>11} {'z':>11} {'roll_deg':>9} {'pitch_deg':>9} {'yaw_deg':>9}")
    for n, k in enumerate(chosen.indices):
        x = hx.xyz_rpy_from_pose(candidates[k])
        say(f"{n:>3} {x[0]:>11.5g} {x[1]:>11.5g} {x[2]:>11.5g} " + " ".join(f"{v:>9.3f}" for v in np.degrees(x[3:])))
    if args.out:
        c.message(args, f"poses: {args.out}", to_stdout)
    return 0
