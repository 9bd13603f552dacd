"""``hexapod solutions``: every real forward-kinematics solution (assembly mode) for given strut lengths."""

from __future__ import annotations

import contextlib
import json
import sys

import numpy as np

from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("solutions", help="all assembly modes (real FK solutions) for strut lengths")
    c.add_geometry_argument(p)
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--lengths", nargs=6, type=float, metavar="L", help="the six strut lengths")
    src.add_argument("--from-pose", nargs=6, type=float, metavar=("X", "Y", "Z", "ROLL", "PITCH", "YAW"),
                     help="use the lengths of this pose (angles in degrees)")
    c.add_output_argument(p, "--plot", metavar="FILE.png", help="draw a 3-D view of each assembly mode")
    c.add_output_argument(p, "--json", help="the result as JSON (to stdout when no OUT)", optional_value=True)
    c.add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import _core as hx

    c.check_output(args.json, "--json")
    c.check_output(args.plot, "--plot")
    if args.json == c.STDOUT and args.plot == c.STDOUT:
        raise c.UsageError("--json and --plot cannot both go to stdout")
    if args.plot:
        c.require_module("matplotlib", "--plot")
    platform = c.build_model(args.geometry)
    if not isinstance(platform, hx.StewartPlatform):
        raise hx.HexapodError(f"{args.geometry!r} is not a Stewart platform (solutions needs extensible struts)")
    if args.lengths is not None:
        lengths = np.asarray(args.lengths)
    else:
        x = np.asarray(args.from_pose, float)
        lengths = platform.inverse_kinematics(hx.pose_from_xyz_rpy(np.concatenate([x[:3], np.radians(x[3:])])))
    result = hx.solve_all(platform, lengths)
    if result.status == hx.Status.INVALID_INPUT:  # MAX_ITERATIONS (the work budget) is an answer: see reason
        raise hx.HexapodError(f"lengths {lengths.tolist()} are not valid (must be finite and > 0): {result.status}")
    r = result.report
    rows = []
    for k, mode in enumerate(result.solutions):
        xyz_rpy = hx.xyz_rpy_from_pose(mode.pose)
        rows.append({"mode": k, "xyz": xyz_rpy[:3].tolist(), "rpy_deg": np.degrees(xyz_rpy[3:]).tolist(),
                     "residual": mode.residual_norm, "sigma_min": mode.sigma_min, "feasible": mode.feasible})
    if args.json:
        c.write_output(args.json, json.dumps({
            "lengths": lengths.tolist(), "solutions": rows,
            "report": {k: getattr(r, k) for k in ("num_paths", "num_finite", "num_real", "num_at_infinity",
                                                  "num_singular", "num_failed", "attempts", "complete",
                                                  "path_steps", "budget_exhausted", "reason")}},
            indent=2) + "\n")
    if args.json != c.STDOUT:  # the table (on stderr while stdout carries the PNG)
        with contextlib.redirect_stdout(sys.stderr if args.plot == c.STDOUT else sys.stdout):
            _print_table(lengths, rows, r)
    if args.plot:
        from ..assembly_plot import draw_assembly_modes

        with c.output_path(args.plot, ".png") as path:
            draw_assembly_modes(platform, result.poses, str(path),
                                titles=[f"mode {k}: z={m.pose[2, 3]:.3g}" for k, m in enumerate(result.solutions)])
        if args.plot != c.STDOUT:
            c.message(args, f"wrote {args.plot}", c.uses_stdout(args.json))
    if args.json and args.json != c.STDOUT:
        c.message(args, f"wrote {args.json}", c.uses_stdout(args.plot))
    return 0


def _print_table(lengths, rows, r) -> None:
    print("lengths: " + " ".join(f"{v:.6g}" for v in lengths))
    print(f"{'mode':>4} {'x':>10} {'y':>10} {'z':>10} {'roll':>8} {'pitch':>8} {'yaw':>8} "
          f"{'residual':>9} {'sigma_min':>9} feasible")
    for row in rows:
        x, y, z = row["xyz"]
        roll, pitch, yaw = row["rpy_deg"]
        print(f"{row['mode']:>4} {x:>10.5f} {y:>10.5f} {z:>10.5f} {roll:>8.2f} {pitch:>8.2f} {yaw:>8.2f} "
              f"{row['residual']:>9.1e} {row['sigma_min']:>9.3g} {'yes' if row['feasible'] else 'no'}")
    print(f"{r.num_real} real of {r.num_finite} finite complex solutions; {r.num_at_infinity} paths at "
          f"infinity, {r.num_singular} singular, {r.num_failed} failed; "
          f"{'complete (40 of 40)' if r.complete else 'not certified complete (fewer than 40 finite: special design or failed paths)'}")
    if r.reason:
        print(f"why: {r.reason}")
