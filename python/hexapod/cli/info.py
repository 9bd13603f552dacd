"""``hexapod info``: geometry, inverse kinematics at the home pose and the kinematic metrics there."""

from __future__ import annotations

import numpy as np

from . import _common as c


def register(subparsers) -> None:
    p = subparsers.add_parser("info", help="geometry, IK and metrics at the home pose of presets or geometry files")
    c.add_geometry_argument(p, "geometries", nargs="*", default=["paper-type1", "paper-type2"],
                            help=c.geometry_help("geometries") + "; default: paper-type1 paper-type2")
    c.add_quiet(p)
    p.set_defaults(func=run)


def describe(name: str, model=None) -> str:
    model = c.build_model(name) if model is None else model
    home = model.home_pose()
    lines = [f"== {name}: {model!r}"]
    if hasattr(model, "base_anchors"):
        lines.append("base anchors (base frame):\n" + np.array2string(model.base_anchors, precision=4))
        lines.append(f"stroke: [{model.min_length:g}, {model.max_length:g}]")
        label = "strut lengths q"
    else:
        lines.append("guideway starts (s = 0):\n" + np.array2string(model.guide_start, precision=4))
        lines.append("guideway ends (s = 1):\n" + np.array2string(model.guide_end, precision=4))
        lines.append(f"strut length l: {model.strut_length:g}")
        label = "slider parameters s"
    lines.append("platform anchors (tool frame):\n" + np.array2string(model.platform_anchors_in_tool_frame, precision=4))
    lines.append("home pose:\n" + np.array2string(home, precision=6, suppress_small=True))
    lines.append(f"{label} at home: " + np.array2string(model.inverse_kinematics(home), precision=6))
    lines.append(f"constraints at home: {model.check_constraints(home)}")
    raw = model.metrics(home, characteristic_length=1.0)
    normalised = model.metrics(home)
    lines.append(
        f"metrics at home (raw J):        kappa={raw.condition_number:.4f} sigma_min={raw.sigma_min:.4f} "
        f"|det J|={raw.manipulability:.4g}"
    )
    lines.append(
        f"metrics at home (rotation / {model.characteristic_length:g}): kappa={normalised.condition_number:.4f} "
        f"sigma_min={normalised.sigma_min:.4f} |det J|={normalised.manipulability:.4g}"
    )
    return "\n".join(lines)


def run(args) -> int:
    models = [(name, c.build_model(name)) for name in args.geometries]  # every argument checked first
    for name, model in models:
        print(describe(name, model))
        print()
    return 0
