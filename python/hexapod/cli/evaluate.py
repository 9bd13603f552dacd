"""``hexapod evaluate``: working area, averaged κ / σ_min / |det J|, and Fig. 5-style maps; with
``--sensitivity``, the paper's reproduction and sensitivity study (TABLE I / TABLE II, Fig. 5)."""

from __future__ import annotations

import json
import math

from .._core import HexapodError
from . import _common as c


def register(subparsers) -> None:
    from ..evaluation import EvaluationSettings

    d = EvaluationSettings()
    p = subparsers.add_parser(
        "evaluate", help="kinematic evaluation: working area over an orientation cone, averaged metrics, maps",
        description="Working area (every tool axis in the cone feasible) and the averages of the condition "
                    "number, smallest singular value and |det J| over it (paper TABLE I/II, Fig. 5). With "
                    "--sensitivity: the paper's reproduction with every assumption varied (docs/results/evaluation).")
    c.add_geometry_argument(p, nargs="?", help=c.geometry_help() + " (not with --sensitivity)")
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
                   help="strut diameter of the collision check (default: the geometry's own, or "
                        f"{d.assumed_strut_diameter:g} when it has none; 0 = no check)")
    p.add_argument("--joint-limit-deg", type=float, default=None,
                   help="override the geometry's joint-cone half-angle (parameter-form geometries)")
    p.add_argument("--threads", type=c.nonnegative_int, default=0, help="worker threads (0 = all cores)")
    p.add_argument("--map", metavar="AXIS=VALUE", type=c.map_plane, help="also compute a cross-section map, e.g. z=48")
    c.add_output_argument(p, "--json", help="write the summary (and the map) as JSON", optional_value=True)
    c.add_output_argument(p, "--plot", metavar="OUT.png",
                          help="draw the map (at --map, default: the working area's centroid z)")
    g = p.add_argument_group("the paper's sensitivity study")
    g.add_argument("--sensitivity", action="store_true",
                   help="reproduce TABLE I/II and Fig. 5 with one assumption changed at a time (README.md, "
                        "results.json and maps in --out)")
    c.add_out_dir_argument(g, "evaluation", "study (with --sensitivity)")
    g.add_argument("--quick", action="store_true", help="with --sensitivity: grid step 2 everywhere (a smoke run)")
    g.add_argument("--fit", metavar="FIT.json",
                   help="with --sensitivity: add the paragraph of a fidelity fit (docs/evaluation/fit.json, "
                        "written by python -m hexapod.studies.fidelity_study)")
    g.add_argument("--render-only", action="store_true", help="with --sensitivity: rewrite README.md from "
                   "--out/results.json")
    c.add_quiet(p)
    p.set_defaults(func=run)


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
    if args.sensitivity:
        return run_sensitivity(args)
    if args.geometry is None:
        raise c.UsageError("evaluate: give a GEOMETRY (a preset or a TOML file), or --sensitivity")
    if args.quick or args.render_only or args.out:
        raise c.UsageError("--out, --quick and --render-only belong to --sensitivity")
    from ..evaluation import EvaluationSettings, cross_section, evaluate, parse_orientations, plot_section

    # everything is checked before the work starts
    c.check_output(args.json, "--json")
    c.check_output(args.plot, "--plot")
    if args.json == c.STDOUT and args.plot == c.STDOUT:
        raise c.UsageError("--json and --plot cannot both go to stdout")
    if args.plot:
        c.require_module("matplotlib", "--plot")
    spec = _apply_overrides(c.load_geometry_arg(args.geometry), args)
    model = spec.build()
    rings, azimuths = parse_orientations(args.orientations)
    settings = EvaluationSettings(step=args.step, cone_deg=args.cone_deg, tilt_levels=rings, azimuths=azimuths,
                                  spin_search=not args.no_spin, spin_range_deg=args.spin_range_deg,
                                  spin_step_deg=args.spin_step_deg, characteristic_length=args.characteristic_length,
                                  max_condition_number=args.max_kappa, threads=args.threads)
    if args.strut_diameter is not None:
        settings = settings.replace(assumed_strut_diameter=args.strut_diameter)
    settings.options()  # validates every setting
    piped = c.uses_stdout(args.json, args.plot)
    name = c.geometry_label(args.geometry, spec)

    with c.progress(args, 1, "working area") as bar:
        evaluation = evaluate(model, settings, bar.callback())
    summary = evaluation.summary()
    c.result(format_summary(name, summary), piped)
    output = {"geometry": name, "settings": vars(settings), "summary": summary}

    section = None
    if args.map or args.plot:
        axis, value = args.map if args.map else ("z", evaluation.centroid_z())
        if not math.isfinite(value):
            raise HexapodError("the working area is empty: give the map plane with --map AXIS=VALUE")
        with c.progress(args, 1, "map") as bar:
            section = cross_section(model, settings, axis, value, bar.callback())
        c.result(f"map {axis} = {value:g}: area {section.area:g}, kappa mean "
                 f"{_nanmean(section.kappa):.4g}, sigma_min mean {_nanmean(section.sigma_min):.4g}", piped)
        output["map"] = section.to_json()
    if args.plot:
        with c.output_path(args.plot, ".png") as path:
            plot_section(section, path, f"{name}: {section.axis} = {section.value:g}")
        c.message(args, f"wrote {args.plot}" if args.plot != c.STDOUT else "wrote the map to stdout", True)
    if args.json:
        c.write_output(args.json, json.dumps(output, indent=1, default=_json_default) + "\n")
        if args.json != c.STDOUT:
            c.message(args, f"wrote {args.json}", True)
    return 0


def run_sensitivity(args) -> int:
    """The paper's reproduction and sensitivity study into --out (docs/results/evaluation)."""
    from ..files import write_text

    if args.geometry is not None:
        raise c.UsageError("--sensitivity runs on the two paper presets; it takes no GEOMETRY")
    if args.fit is not None:
        c.check_input(args.fit, "--fit")
    out = c.prepare_out_dir(c.default_out("evaluation", args.out))
    from ..studies.evaluation_study import load_fit, render_markdown, run_study, variant_count

    fit = load_fit(args.fit) if args.fit is not None else None

    if args.render_only:
        source = out / "results.json"
        c.check_input(str(source), "--render-only: results")
        results = json.loads(source.read_text(encoding="utf-8"))
        write_text(out / "README.md", render_markdown(results, fit))
        c.message(args, f"wrote {out / 'README.md'}")
        return 0
    c.require_module("matplotlib", "--sensitivity (the Fig. 5 maps)")
    step, map_step = (2.0, 2.0) if args.quick else (1.0, 0.5)
    with c.progress(args, variant_count(), "sensitivity study") as bar:
        results = run_study(step=step, map_step=map_step, out=out, progress=bar.advance)
    write_text(out / "results.json", json.dumps(results, indent=1, default=float) + "\n")
    write_text(out / "README.md", render_markdown(results, fit))
    c.message(args, f"wrote {out / 'README.md'}, results.json and the maps")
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
