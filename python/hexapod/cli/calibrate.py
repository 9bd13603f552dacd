"""``hexapod calibrate NOMINAL MEASUREMENTS.csv --out calibrated.toml``: identify the real machine
from measured poses and leg readings (docs/calibration.md), print the before/after table."""

from __future__ import annotations

import math
import sys


def register(subparsers) -> None:
    p = subparsers.add_parser("calibrate", help="identify joint positions and sensor offsets from measurements")
    p.add_argument("nominal", help="the nominal geometry: a preset name or a TOML file (docs/geometry_files.md)")
    p.add_argument("measurements", help="CSV: header x,y,z,roll,pitch,yaw,q1..q6 (radians; roll_deg.. for degrees) "
                   "or t00..t23 (4x4 rows) and q1..q6; one row per measured pose")
    p.add_argument("--out", metavar="FILE.toml", help="write the calibrated geometry here")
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
    p.add_argument("--plot", metavar="FILE.png", help="draw the residuals before and after")
    p.add_argument("--parameters", action="store_true", help="print every identified parameter with its std")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..calibration import calibrate, calibrated_geometry, plot_residuals, read_measurements
    from ..geometry_io import resolve_geometry, save_geometry

    spec = resolve_geometry(args.nominal)
    nominal = spec.build()
    poses, lengths = read_measurements(args.measurements)
    free = (args.free or []) + [f"-{name}" for name in args.fix]
    result = calibrate(nominal, poses, lengths, free_parameters=free or None, residual=args.residual,
                       position_noise=args.position_noise,
                       rotation_noise=None if args.rotation_noise_deg is None else math.radians(args.rotation_noise_deg),
                       loss=args.loss, loss_scale=args.loss_scale)
    unit = "noise units" if args.residual == "poses" else "reading units"
    print(f"calibration of {args.nominal} from {len(lengths)} poses, {len(result.parameter_names)} free parameters "
          f"({unit}), status {result.status.name.lower()}")
    print(result.table())
    if args.parameters or not result.solved:
        print()
        print(result.parameter_table())
    if args.plot:
        plot_residuals(result, args.plot)
        print(f"residual plot: {args.plot}")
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
        save_geometry(calibrated_geometry(spec, result.model), args.out)
        print(f"calibrated geometry: {args.out}")
    return 0
