"""``hexapod evaluate``: working area, averaged κ / σ_min / |det J|, and Fig. 5-style maps."""

from __future__ import annotations

import json
import math

from .._core import HexapodError


def register(subparsers) -> None:
    from ..evaluation import EvaluationSettings

    d = EvaluationSettings()
    p = subparsers.add_parser(
        "evaluate", help="kinematic evaluation: working area over an orientation cone, averaged metrics, maps",
        description="Working area (every tool axis in the cone feasible) and the averages of the condition "
                    "number, smallest singular value and |det J| over it (paper TABLE I/II, Fig. 5).")
    p.add_argument("geometry", metavar="GEOMETRY", help="a preset name (paper-type1, paper-type2, ...) or a TOML file")
    p.add_argument("--step", type=float, default=d.step, help=f"grid step in length units (default {d.step:g})")
    p.add_argument("--cone-deg", type=float, default=d.cone_deg,
                   help=f"half-angle of the cone of tool axes, degrees (default {d.cone_deg:g})")
    p.add_argument("--orientations", default=f"{d.tilt_levels}x{d.azimuths}",
                   help="tool axes per point: RINGSxAZIMUTHS (plus the vertical axis) or a count N "
                        f"(3 rings, enough azimuths); default {d.tilt_levels}x{d.azimuths} = {d.orientations} axes")
    p.add_argument("--no-spin", action="store_true", help="no search about the tool axis (spin always 0)")
    p.add_argument("--spin-range-deg", type=float, default=d.spin_range_deg,
                   help=f"largest |spin| tried when spin 0 is infeasible (default {d.spin_range_deg:g})")
    p.add_argument("--spin-step-deg", type=float, default=d.spin_step_deg,
                   help=f"spin search step (default {d.spin_step_deg:g})")
    p.add_argument("--characteristic-length", type=float, default=d.characteristic_length,
                   help="length dividing the rotational Jacobian columns; 0 = the hexapod's own, 1 = raw J")
    p.add_argument("--max-kappa", type=float, default=d.max_condition_number,
                   help=f"poses with a larger condition number count as singular (default {d.max_condition_number:g})")
    p.add_argument("--strut-diameter", type=float, default=None,
                   help="override the geometry's strut diameter (collision check)")
    p.add_argument("--joint-limit-deg", type=float, default=None,
                   help="override the geometry's joint-cone half-angle (parameter-form geometries)")
    p.add_argument("--threads", type=int, default=0, help="worker threads (0 = all cores)")
    p.add_argument("--map", metavar="AXIS=VALUE", help="also compute a cross-section map, e.g. z=48")
    p.add_argument("--json", metavar="OUT", help="write the summary (and the map) as JSON")
    p.add_argument("--plot", metavar="OUT.png", help="draw the map (at --map, default: the working area's centroid z)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


class ProgressBar:
    """Adapts the evaluation's progress(done, total) callback to the shared bar (hexapod.progress)."""

    def __init__(self, label: str, enabled: bool = True, stream=None):
        self.label, self.enabled, self.stream = label, enabled, stream
        self.bar = None
        self.closed = False

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or total <= 0 or self.closed:
            return
        if self.bar is None:
            from ..progress import ProgressBar as Bar

            self.bar = Bar(total, self.label, stream=self.stream)
        if done >= total:
            self.bar.close()
            self.closed = True
        else:
            self.bar.update(done)


def _apply_overrides(spec, args):
    changes = {}
    if args.strut_diameter is not None:
        changes["strut_diameter"] = args.strut_diameter
    if args.joint_limit_deg is not None:
        if spec.form == "parameters":
            changes["joint_half_angle_deg"] = args.joint_limit_deg
        else:
            changes["base_half_angle_deg"] = changes["platform_half_angle_deg"] = args.joint_limit_deg
    return spec.with_values(**changes) if changes else spec


def format_summary(name: str, summary: dict) -> str:
    lines = [f"{name}: working-area volume {summary['volume']:g} ({summary['points']} points x step^3, "
             f"step {summary['step']:g}, {summary['orientations']} tool axes per point)"]
    for key, label in (("kappa", "kappa     "), ("sigma_min", "sigma_min "), ("det_j", "|det J|   ")):
        s = summary[key]
        lines.append(f"  {label} mean {s['mean']:.4g}  min {s['min']:.4g}  max {s['max']:.4g}")
    lines.append(f"  Jacobian rotational columns / {summary['characteristic_length']:g}; "
                 f"{100 * summary['spun_fraction']:.1f}% of the orientations needed a spin about the tool axis")
    outside = ", ".join(f"{k} {v}" for k, v in summary["outside_by_limit"].items())
    lines.append(f"  grid {summary['grid_shape']} = {summary['grid_points']} points; outside by: {outside or '-'}")
    return "\n".join(lines)


def run(args) -> int:
    from ..evaluation import EvaluationSettings, cross_section, evaluate, parse_map, parse_orientations, plot_section
    from ..geometry_io import resolve_geometry

    spec = _apply_overrides(resolve_geometry(args.geometry), args)
    model = spec.build()
    rings, azimuths = parse_orientations(args.orientations)
    settings = EvaluationSettings(step=args.step, cone_deg=args.cone_deg, tilt_levels=rings, azimuths=azimuths,
                                  spin_search=not args.no_spin, spin_range_deg=args.spin_range_deg,
                                  spin_step_deg=args.spin_step_deg, characteristic_length=args.characteristic_length,
                                  max_condition_number=args.max_kappa, threads=args.threads)
    show = not args.quiet
    evaluation = evaluate(model, settings, ProgressBar("working area", show))
    summary = evaluation.summary()
    print(format_summary(spec.name or str(args.geometry), summary))
    output = {"geometry": spec.name or str(args.geometry), "settings": vars(settings), "summary": summary}

    section = None
    if args.map or args.plot:
        axis, value = parse_map(args.map) if args.map else ("z", evaluation.centroid_z())
        if not math.isfinite(value):
            raise HexapodError("the working area is empty: give the map plane with --map AXIS=VALUE")
        section = cross_section(model, settings, axis, value, ProgressBar("map", show))
        print(f"map {axis} = {value:g}: area {section.area:g}, kappa mean "
              f"{_nanmean(section.kappa):.4g}, sigma_min mean {_nanmean(section.sigma_min):.4g}")
        output["map"] = section.to_json()
    if args.plot:
        plot_section(section, args.plot, f"{spec.name or args.geometry}: {section.axis} = {section.value:g}")
        print(f"wrote {args.plot}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(output, f, indent=1, default=_json_default)
        print(f"wrote {args.json}")
    return 0


def _nanmean(a) -> float:
    import numpy as np

    return float(np.nanmean(a)) if np.isfinite(a).any() else math.nan


def _json_default(value):
    import numpy as np

    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, tuple):
        return list(value)
    raise TypeError(f"not JSON serialisable: {value!r}")
