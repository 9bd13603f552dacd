"""``hexapod calibrate NOMINAL MEASUREMENTS.csv --out calibrated.toml``: identify the real machine
from measured poses and leg readings (docs/calibration.md), print the before/after table."""

from __future__ import annotations

import math
import sys

from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("calibrate", help="identify joint positions and sensor offsets from measurements")
    c.add_geometry_argument(p, "nominal", help=c.geometry_help("the nominal geometry"))
    p.add_argument("measurements", help="CSV: header x,y,z,roll,pitch,yaw,q1..q6 (radians; roll_deg.. for degrees) "
                   "or t00..t23 (4x4 rows) and q1..q6; one row per measured pose")
    c.add_output_argument(p, "--out", metavar="FILE.toml", help="write the calibrated geometry here")
    p.add_argument("--free", nargs="+", metavar="NAME", default=None,
                   help="parameters to identify: names, points (base_anchors[0]), groups (base_anchors, "
                   "platform_anchors, length_offsets, guide_start, guide_end, strut_length) or all; -NAME removes")
    p.add_argument("--fix", nargs="+", metavar="NAME", default=[],
                   help="parameters to keep at their nominal values (same names; removed from --free or the default)")
    p.add_argument("--residual", choices=["lengths", "poses"], default="lengths",
                   help="lengths: IK residuals (default); poses: FK pose residuals weighted by the noise below")
    p.add_argument("--position-noise", type=float, help="pose measurement noise, length unit (--residual poses)")
    p.add_argument("--rotation-noise-deg", type=float, help="pose measurement noise, degrees (--residual poses)")
    p.add_argument("--loss", choices=["linear", "huber", "cauchy"], default="linear", help="robust loss per pose")
    p.add_argument("--loss-scale", type=float, help="robust loss scale in residual units (default: automatic)")
    c.add_output_argument(p, "--plot", metavar="FILE.png", help="draw the residuals before and after")
    p.add_argument("--parameters", action="store_true", help="print every identified parameter with its std")
    c.add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from ..calibration import calibrate, calibrated_geometry, plot_residuals, read_measurements
    from ..geometry_io import to_toml

    c.check_input(args.measurements, "MEASUREMENTS")
    c.check_output(args.out, "--out")
    c.check_output(args.plot, "--plot")
    if args.plot is not None:
        c.require_module("matplotlib", "--plot")
    if args.out == c.STDOUT and args.plot == c.STDOUT:
        raise c.UsageError("--out and --plot cannot both be '-' (stdout)")
    to_stdout = c.uses_stdout(args.out, args.plot)
    spec = c.load_geometry_arg(args.nominal)
    nominal = spec.build()
    poses, lengths = read_measurements(args.measurements)
    free = (args.free or []) + [f"-{name}" for name in args.fix]
    result = calibrate(nominal, poses, lengths, free_parameters=free or None, residual=args.residual,
                       position_noise=args.position_noise,
                       rotation_noise=None if args.rotation_noise_deg is None else math.radians(args.rotation_noise_deg),
                       loss=args.loss, loss_scale=args.loss_scale)
    unit = "noise units" if args.residual == "poses" else "reading units"
    c.result(f"calibration of {args.nominal} from {len(lengths)} poses, {len(result.parameter_names)} free "
             f"parameters ({unit}), status {result.status.name.lower()}", to_stdout)
    c.result(result.table(), to_stdout)
    if args.parameters or not result.solved:
        c.result("\n" + result.parameter_table(), to_stdout)
    if args.plot:
        with c.output_path(args.plot, ".png") as tmp:
            plot_residuals(result, tmp)
        c.message(args, f"residual plot: {args.plot}", to_stdout)
    if not result.solved:
        print(f"\nhexapod calibrate: {result.message}", file=sys.stderr)
        for line in result.unidentifiable[:20]:
            print(f"  unidentifiable: {line}", file=sys.stderr)
        if len(result.unidentifiable) > 20:
            print(f"  ... and {len(result.unidentifiable) - 20} more", file=sys.stderr)
        return 3
    if result.message:
        print(f"warning: {result.message}", file=sys.stderr)
    if args.out:
        c.write_output(args.out, to_toml(calibrated_geometry(spec, result.model)))
        c.message(args, f"calibrated geometry: {args.out}", to_stdout)
    return 0
