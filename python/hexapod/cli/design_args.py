"""Arguments shared by ``hexapod optimize`` and ``hexapod sweep`` (no command of its own): the
design family, the measures, the evaluation settings (the flags of ``hexapod evaluate``, so that
``hexapod evaluate DIR/best.toml`` with the same flags reproduces ``best_value``) and the run."""

from __future__ import annotations

import json
import re
import sys

from .._core import HexapodError
from ._common import add_quiet


def add_arguments(p, kind: str) -> None:
    from ..design.runner import DEFAULT_WORKERS
    from ..evaluation import EvaluationSettings

    d = EvaluationSettings()
    p.add_argument("geometry", metavar="GEOMETRY",
                   help="the start design: paper-type1, paper-type2 or a TOML file in parameter form")
    g = p.add_argument_group("design family")
    g.add_argument("--vary", action="append", metavar="NAME=LO:HI", default=None,
                   help="a free parameter and its bounds (repeat; geometry-file names, degrees for *_deg); "
                        "default: the platform radius and angles and the strut range around the start")
    g.add_argument("--fix", action="append", metavar="NAME=VALUE", default=None,
                   help="set a parameter of the start geometry (repeat); it stays fixed unless also in --vary")
    g.add_argument("--stroke-ratio", metavar="R|start", default=None,
                   help="fix max_length = R * min_length (type 1); 'start' keeps the start geometry's ratio")
    g.add_argument("--max-base-radius", type=float, default=None, metavar="R",
                   help="upper bound on the base radius (r1; r11 of type 2)")
    g = p.add_argument_group("objectives and constraints")
    g.add_argument("--objective", action="append", metavar="MEASURE", default=None,
                   help="volume (default), kappa, gci, sigma_min_worst, task_coverage; repeat for a Pareto "
                        "search (NSGA-II)")
    g.add_argument("--constraint", action="append", metavar="EXPR", default=[],
                   help="e.g. kappa<=start (no worse than the start design), volume>=12000 (repeat)")
    g.add_argument("--task-box", type=float, nargs=6, metavar=("X0", "Y0", "Z0", "X1", "Y1", "Z1"),
                   help="required task space, a box (adds task_coverage>=1 unless named otherwise)")
    g.add_argument("--task-cylinder", type=float, nargs=5, metavar=("CX", "CY", "R", "Z0", "Z1"),
                   help="required task space, an upright cylinder")
    g.add_argument("--task-cone-deg", type=float, default=0.0,
                   help="tool axes the task space needs, half-angle in degrees (default 0: vertical only)")
    g = p.add_argument_group("evaluation settings (as hexapod evaluate)")
    g.add_argument("--step", type=float, default=d.step, metavar="S", help=f"grid step (default {d.step:g})")
    g.add_argument("--cone-deg", type=float, default=d.cone_deg, help=f"cone of tool axes (default {d.cone_deg:g})")
    g.add_argument("--orientations", default=f"{d.tilt_levels}x{d.azimuths}", help="RINGSxAZIMUTHS or a count")
    g.add_argument("--no-spin", action="store_true", help="no search about the tool axis")
    g.add_argument("--spin-range-deg", type=float, default=d.spin_range_deg)
    g.add_argument("--spin-step-deg", type=float, default=d.spin_step_deg)
    g.add_argument("--characteristic-length", type=float, default=d.characteristic_length,
                   help="divides the rotational Jacobian columns; 0 = each design's own (unit-invariant), 1 = raw J")
    g.add_argument("--max-kappa", type=float, default=d.max_condition_number)
    g = p.add_argument_group("run")
    g.add_argument("--evaluations", type=int, default=100, metavar="N", help="evaluation budget (default 100; plus the start design)")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--out", default=f"hexapod-out/{kind}", metavar="DIR", help=f"output directory (default hexapod-out/{kind})")
    g.add_argument("--resume", action="store_true", help="continue the run in --out, skipping recorded evaluations")
    g.add_argument("--scheduler", metavar="ADDR", default=None,
                   help="tcp://HOST:PORT of an existing Dask scheduler (default: a local cluster)")
    g.add_argument("--workers", type=int, default=DEFAULT_WORKERS,
                   help=f"worker processes of the local cluster (default {DEFAULT_WORKERS}, one per core)")
    g.add_argument("--timeout", type=float, default=300.0,
                   help="give up when no evaluation finishes for this many seconds (default 300)")
    g.add_argument("--retries", type=int, default=2, help="retries of a failed task (default 2)")
    g.add_argument("--no-plots", action="store_true", help="no history / Pareto / design figures")
    add_quiet(g)


def _parse_vary(items):
    if not items:
        return None
    vary = {}
    for text in items:
        match = re.fullmatch(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*", text)
        if not match:
            raise HexapodError(f"--vary must look like NAME=LO:HI (got {text!r})")
        try:
            vary[match.group(1)] = (float(match.group(2)), float(match.group(3)))
        except ValueError:
            raise HexapodError(f"--vary {text!r}: bounds must be numbers") from None
    return vary


def _parse_fix(items):
    fixed = {}
    for text in items or ():
        name, sep, value = text.partition("=")
        try:
            fixed[name.strip()] = float(value) if sep else None
        except ValueError:
            fixed[name.strip()] = None
        if fixed[name.strip()] is None or not name.strip():
            raise HexapodError(f"--fix must look like NAME=VALUE with a number (got {text!r})")
    return fixed


def build(args):
    """(family, problem keyword arguments, runner) from the parsed arguments."""
    from ..design import DaskRunner, Problem, family_from_geometry
    from ..design.objectives import parse_task_space
    from ..evaluation import EvaluationSettings, parse_orientations
    from ..geometry_io import resolve_geometry

    spec = resolve_geometry(args.geometry)
    fixed = _parse_fix(args.fix)
    if fixed and spec.form == "parameters":
        spec = spec.with_values(**fixed)
    ratio = args.stroke_ratio
    if ratio is not None:
        if ratio == "start":
            if spec.type != "stewart":
                raise HexapodError("--stroke-ratio applies to type 1 (stewart) geometries only")
            ratio = spec.values["max_length"] / spec.values["min_length"]
        else:
            try:
                ratio = float(ratio)
            except ValueError:
                raise HexapodError(f"--stroke-ratio must be a number or 'start' (got {ratio!r})") from None
    family = family_from_geometry(spec, _parse_vary(args.vary), ratio, args.max_base_radius)
    rings, azimuths = parse_orientations(args.orientations)
    settings = EvaluationSettings(step=args.step, cone_deg=args.cone_deg, tilt_levels=rings, azimuths=azimuths,
                                  spin_search=not args.no_spin, spin_range_deg=args.spin_range_deg,
                                  spin_step_deg=args.spin_step_deg, characteristic_length=args.characteristic_length,
                                  max_condition_number=args.max_kappa)
    task = parse_task_space(args.task_box, args.task_cylinder, args.task_cone_deg)
    problem = {"objectives": args.objective or ["volume"], "constraints": args.constraint, "settings": settings,
               "task_space": task}
    Problem.make(family, **problem)  # every argument checked before a cluster starts
    runner = DaskRunner(args.scheduler, n_workers=args.workers, retries=args.retries, timeout=args.timeout,
                        connect_timeout=min(30.0, args.timeout))
    return family, problem, runner


def evaluate_flags(args) -> str:
    """The ``hexapod evaluate`` flags that give the run's settings."""
    flags = [f"--step {args.step:g}", f"--cone-deg {args.cone_deg:g}", f"--orientations {args.orientations}",
             f"--spin-range-deg {args.spin_range_deg:g}", f"--spin-step-deg {args.spin_step_deg:g}",
             f"--characteristic-length {args.characteristic_length:g}", f"--max-kappa {args.max_kappa:g}"]
    if args.no_spin:
        flags.append("--no-spin")
    return " ".join(flags)


def report(result, args) -> int:
    """Prints the outcome, writes the figures; returns the exit code."""
    out = result.out
    if not args.no_plots:
        from ..design.plots import plot_all

        plots = plot_all(result, out)
    else:
        plots = []
    data = result.to_json()
    print(f"{data['kind']} ({data['algorithm']}): {data['evaluations']} evaluations ({data['resumed']} from the log, "
          f"{data['failed']} failed) on {len(data['workers'])} workers of {data['scheduler']} in {data['seconds']:.1f} s")
    print(f"  objective {json.dumps(data['objective'])}: start {json.dumps(data['start_value'])}, "
          f"best {json.dumps(data['best_value'])}{'' if data['best_feasible'] else ' (NO feasible design)'}")
    if data["constraints"]:
        print(f"  constraints: {', '.join(data['constraints'])}")
    if data["best"]:
        params = ", ".join(f"{k} {v:.6g}" for k, v in data["best"]["parameters"].items())
        print(f"  best design: {params}")
    if data["pareto_front"]:
        print(f"  Pareto front: {len(data['pareto_front'])} designs")
    print(f"wrote {out}/result.json" + (f", {out}/best.toml" if data["best"] else "") +
          "".join(f", {p}" for p in plots))
    if data["best"]:
        print(f"check: hexapod evaluate {out}/best.toml {evaluate_flags(args)}")
    return 0


def interrupted(args) -> int:
    print(f"hexapod: interrupted; the finished evaluations are in {args.out}/records.jsonl: "
          f"run again with --resume", file=sys.stderr)
    return 130
