"""``hexapod limits``: how far the platform can travel along each base axis (and turn about it
through the pivot) from a pose, with what stops each end."""

from __future__ import annotations

import json
import math

from ._pose_args import POSE_METAVAR, add_common, pose_from_flag

AXES = ("x", "y", "z", "rx", "ry", "rz")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "limits", help="travel interval along and about each base axis from a pose",
        description="For x, y, z (the pivot translated along the base axes) and rx, ry, rz (rotations about the base "
                    "axes through the pivot, at most +-180 deg searched), the interval of travel keeping every "
                    "constraint, the other five coordinates held. Rotations are printed in degrees.")
    add_common(p)
    p.add_argument("--pose", nargs=6, type=float, metavar=POSE_METAVAR, required=True,
                   help="the pose: position and roll/pitch/yaw in degrees")
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import _core
    from ._common import build_model

    model = build_model(args.geometry)
    T = pose_from_flag(args.pose, "--pose")
    result = _core.axis_limits_result(model, T, args.pivot, min_sigma=args.min_sigma)
    if result.status == _core.Status.UNREACHABLE:
        reason, leg = result.reason[0][0], result.leg[0][0]
        raise _core.HexapodError(f"the pose itself violates {reason.label}" + (f" of leg {leg}" if leg >= 0 else ""))
    if result.status == _core.Status.INVALID_INPUT:
        raise _core.HexapodError("limits: invalid input")
    rows = []
    for k, name in enumerate(AXES):
        lo, hi = (float(v) for v in result.limits[k])
        scale = math.degrees(1.0) if k >= 3 else 1.0
        rows.append({"axis": name, "min": lo * scale, "max": hi * scale,
                     "min_reason": result.reason[k][0].label, "max_reason": result.reason[k][1].label,
                     "min_leg": result.leg[k][0], "max_leg": result.leg[k][1],
                     "min_other_leg": result.other_leg[k][0], "max_other_leg": result.other_leg[k][1]})
    if args.json:
        print(json.dumps({"limits": rows, "rotation_unit": "deg", "undecided": result.status == _core.Status.MAX_ITERATIONS}))
        return 0
    print(f"{'axis':>4} {'min':>12} {'max':>12}  stopped by (min | max)")
    for row in rows:
        def why(side):
            leg, other, reason = row[f"{side}_leg"], row[f"{side}_other_leg"], row[f"{side}_reason"]
            if reason == "none":
                return "search range"
            if other >= 0:
                return f"{reason} legs {leg}+{other}"
            return reason + (f" leg {leg}" if leg >= 0 else "")
        unit = "deg" if row["axis"].startswith("r") else ""
        print(f"{row['axis']:>4} {row['min']:>12.6f} {row['max']:>12.6f}  {why('min')} | {why('max')} {unit}".rstrip())
    return 0
