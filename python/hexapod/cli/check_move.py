"""``hexapod check-move``: is the straight move between two poses feasible all the way (certified)?
Exit status 0 when feasible, 1 when not (the reason printed), 2 for usage errors."""

from __future__ import annotations

import json
import math

from ._pose_args import POSE_METAVAR, add_common, pose_from_flag


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "check-move", help="certified check of a straight move (exit 0 feasible, 1 infeasible)",
        description="Checks every pose of the straight move FROM -> TO (pivot translated linearly, rotation on the "
                    "geodesic about the pivot): stroke or slider range, joint cones, strut collisions, optional "
                    "sigma_min. No violation between samples is missed (docs/controller.md).")
    add_common(p)
    p.add_argument("--from", dest="pose_from", nargs=6, type=float, metavar=POSE_METAVAR, required=True,
                   help="start pose: position and roll/pitch/yaw in degrees")
    p.add_argument("--to", dest="pose_to", nargs=6, type=float, metavar=POSE_METAVAR, required=True, help="end pose")
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import _core
    from ._common import build_model

    model = build_model(args.geometry)
    T_from = pose_from_flag(args.pose_from, "--from")
    T_to = pose_from_flag(args.pose_to, "--to")
    result = _core.validate_move(model, T_from, T_to, args.pivot, min_sigma=args.min_sigma)
    if result.reason == _core.MoveLimit.INVALID_POSE:
        raise _core.HexapodError("check-move: invalid input")
    if args.json:
        print(json.dumps({
            "feasible": result.feasible, "reason": result.reason.label,
            "first_violation": None if math.isnan(result.first_violation) else result.first_violation,
            "leg": result.leg, "other_leg": result.other_leg, "clean_until": result.clean_until,
            "margin": result.margin if not result.feasible else None, "evaluations": result.evaluations}))
    elif result.feasible:
        print(f"feasible ({result.evaluations} poses evaluated)")
    else:
        print(f"infeasible: {result.message}")
    return 0 if result.feasible else 1
