"""``hexapod reproduce``: the paper's whole study as one report (Markdown + PNG + one HTML page).

Every number in the report comes from the library in this run: the stages call the same study
functions as ``hexapod evaluate``, ``hexapod fk-study``, ``hexapod track`` and ``hexapod solutions``.
Seeds are fixed, so the same command gives the same numbers (the measured speeds aside).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List

import numpy as np

from .. import _core
from . import fk_study, tracking
from ..evaluation import PAPER_TABLE, EvaluationSettings, cross_section, evaluate, plot_section
from ..geometry_io import resolve_geometry
from ..machine import machine_line
from ..presets import DIETMAIER_LENGTHS, dietmaier_platform, preset
from ..progress import ProgressBar
from .report import Report


@dataclass(frozen=True)
class Plan:
    """How much of each stage to run: the default, or --quick."""

    evaluation_step: float
    map_step: float
    fk_poses: int
    fk_repeats: int  # timing passes of the FK grid (each case keeps its fastest)
    tracking_plots: str  # "key" (two variants per movement) or "all"
    all_solutions_repeats: int
    quiet: bool = False  # no progress bars

    @staticmethod
    def make(quick: bool, quiet: bool = False) -> "Plan":
        if quick:
            return Plan(evaluation_step=4.0, map_step=2.0, fk_poses=20, fk_repeats=1, tracking_plots="key",
                        all_solutions_repeats=3, quiet=quiet)
        return Plan(evaluation_step=1.0, map_step=0.5, fk_poses=200, fk_repeats=3, tracking_plots="all",
                    all_solutions_repeats=20, quiet=quiet)

    def bar(self, total: int, label: str) -> ProgressBar:
        return ProgressBar(total, label, enabled=not self.quiet)


def _pct(ours: float, paper: float) -> str:
    return f"{100.0 * (ours - paper) / paper:+.1f}%" if math.isfinite(ours) else "-"


def stage_evaluation(report: Report, plan: Plan) -> Dict:
    """TABLE I / II and the Fig. 5 maps for both paper presets."""
    report.heading("1. Kinematic evaluation (paper §III, TABLE I/II, Fig. 5)")
    settings = EvaluationSettings(step=plan.evaluation_step)
    summaries, timings, diameters = {}, {}, {}
    for name in ("paper-type1", "paper-type2"):
        spec = resolve_geometry(name)  # the same geometry as `hexapod evaluate paper-type1`
        model = spec.build()
        diameters[name] = settings.model_for(model).joint_limits.strut_diameter
        with plan.bar(1, f"evaluate {name}") as bar:
            start = time.perf_counter()
            evaluation = evaluate(model, settings, bar.callback())
            timings[name] = time.perf_counter() - start
        summaries[name] = evaluation.summary()
        z = evaluation.centroid_z()
        if math.isfinite(z):
            with plan.bar(1, f"map {name} z={z:g}") as bar:
                section = cross_section(model, settings.replace(step=plan.map_step), "z", z, bar.callback())
            path = report.figure_path(f"fig5_{name}.png")
            plot_section(section, path, f"{name}: κ and σ_min over z = {z:g}")
            report.figure(path, f"Fig. 5 analogue, {name}: condition number κ and smallest singular value "
                                f"σ_min over the horizontal plane z = {z:g} (grid step {plan.map_step:g}); the "
                                f"black line is the boundary of the working area.",
                          source="hexapod.evaluation.cross_section, plot_section")
    rows = []
    for key, label in (("volume", "working-area volume"), ("kappa", "mean κ"), ("sigma_min", "mean σ_min"),
                       ("det_j", "mean |det J|")):
        row = [label]
        for name in ("paper-type1", "paper-type2"):
            s = summaries[name]
            ours = s["volume"] if key == "volume" else s[key]["mean"]
            paper = PAPER_TABLE[name][key]
            row += [paper, ours, _pct(ours, paper)]
        rows.append(row)
    report.table(["quantity", "paper type 1", "ours type 1", "Δ", "paper type 2", "ours type 2", "Δ"], rows,
                 "The paper's TABLE I and TABLE II beside this run's numbers; Δ is our value relative to the paper's.",
                 source="hexapod.evaluation.evaluate(...).summary()")
    report.paragraph(
        f"Assumptions (the paper leaves them open; each is a parameter of EvaluationSettings): grid step "
        f"{settings.step:g} length units (volume = points × step³); tool axes: the vertical plus "
        f"{settings.tilt_levels} rings × {settings.azimuths} azimuths inside the {settings.cone_deg:g}° cone "
        f"({settings.orientations} orientations, every one required); spin about the tool axis 0 when feasible, "
        f"else searched in ±{settings.spin_range_deg:g}° by {settings.spin_step_deg:g}°; rotational Jacobian "
        f"columns divided by the platform's mean joint radius (type 1: "
        f"{summaries['paper-type1']['characteristic_length']:g}, type 2: "
        f"{summaries['paper-type2']['characteristic_length']:g}); poses with κ > {settings.max_condition_number:g} "
        f"count as singular; no joint-cone limit and strut diameter {diameters['paper-type1']:g} / "
        f"{diameters['paper-type2']:g} (TABLE I gives neither). "
        f"How each assumption moves each number: docs/results/evaluation/README.md (sensitivity table).")
    return {"summaries": summaries, "seconds": timings}


def stage_forward_kinematics(report: Report, plan: Plan) -> Dict:
    """The static comparison of formulations × algorithms (paper §V)."""
    report.heading("2. Forward kinematics: formulations × algorithms (paper §V)")
    fk = _core.ForwardKinematics(preset("industrial"))
    cases = sum(fk.supports(s.formulation) for s in fk_study.solvers()) * len(fk_study.DISTANCES)
    with plan.bar(cases * plan.fk_repeats, "fk study") as bar:
        rows = fk_study.run_study("industrial", poses=plan.fk_poses, progress=bar.advance, repeats=plan.fk_repeats)
    ranking = fk_study.summary(rows)
    report.table(["formulation", "algorithm", "real-time", "success rate", "median µs / solve",
                  "median evaluations", "max pose error"],
                 [[r["formulation"], r["algorithm"], "yes" if r["real_time"] else "no (NLopt)",
                   f"{100 * r['success_rate']:.1f}%",
                   r["median_time_us"], r["median_evaluations"], r["max_error"]] for r in ranking],
                 f"Every formulation and algorithm, ranked over four initial-guess distances (near to very far; "
                 f"{plan.fk_poses} seeded poses of the industrial hexapod at each). A solve succeeds when it "
                 f"converges to the true pose within {fk_study.SUCCESS_ERROR:g}. Combinations succeeding at least "
                 f"{fk_study.RANK_SUCCESS:.0%} of the time come first, fastest first.",
                 source="hexapod.studies.fk_study.run_study, summary", show=10)
    path = report.figure_path("fk_study.png")
    fk_study.plot_study(rows, ranking, path, "FK static study: success rate and time per solve")
    report.figure(path, "Success rate (left) and median time per solve (right, log scale) of each combination, "
                        "by distance of the initial guess from the true pose.",
                  source="hexapod.studies.fk_study.plot_study")

    def place(formulation: str, algorithm: str) -> str:
        for k, r in enumerate(ranking, 1):
            if r["formulation"] == formulation and r["algorithm"] == algorithm:
                return f"#{k} ({r['success_rate']:.0%} success, {r['median_time_us']:.3g} µs)"
        return "not run"

    best = ranking[0]
    report.paragraph(
        f"Paper: NR on F2 best; Hooke–Jeeves and Fletcher–Powell on F1 next. Here: the winner is "
        f"{best['algorithm']} on {best['formulation']} ({best['success_rate']:.0%} success, "
        f"{best['median_time_us']:.3g} µs median); NR on F2 (canonical) ranks "
        f"{place('canonical', 'newton_raphson')}; Hooke–Jeeves on F1 {place('squared_rpy', 'hooke_jeeves')}; "
        f"Fletcher–Powell on F1 {place('squared_rpy', 'fletcher_powell')}. Full tables: docs/results/fk_study/.")
    return {"ranking": ranking}


def _plot_selection(results: List[Dict], plan: Plan) -> List[Dict]:
    if plan.tracking_plots == "all":
        return results
    names = {"previous, monitor only, no latch", "quadratic (ours), guarded"}
    return [r for r in results if r["variant"].name in names] or results[:2]


def stage_tracking(report: Report, plan: Plan) -> Dict:
    """Trajectories A and B at 1 kHz with every predictor (paper Figs. 7-10)."""
    report.heading("3. Dynamic tracking of trajectories A and B at 1 kHz (paper §IV, Figs. 7–10)")
    report.paragraph("Geometry: the `division-point` preset (docs/tracking/README.md says how it was chosen: "
                     "movement B crosses the singular surface, movement A does not).")
    out: Dict[str, List[Dict]] = {}
    for name in ("A", "B"):
        with plan.bar(len(tracking.default_variants()), f"track movement {name}") as bar:
            results = tracking.run_study(name, progress=bar.advance)
        out[name] = results
        report.table(["variant", "stayed on true branch", "max error", "cycles error > 1e-6",
                      "silent wrong (error > 1e-6, status ok)", "flagged cycles", "worst iterations / cycle"],
                     [[r["variant"].name, "yes" if r["stayed_on_branch"] else "NO", r["max_error"], r["wrong"],
                       r["silent_wrong"], r["flagged"], r["max_iterations"]] for r in results],
                     f"Movement {name}: 4000 control cycles at T = 1 ms, one row per tracker configuration. "
                     f"A silent wrong cycle is an error above 1e-6 that the tracker reported as ok.",
                     source="hexapod.studies.tracking.run_study")
        for r in _plot_selection(results, plan):
            path = report.figure_path(f"track_{name}_{tracking.slug(r['variant'].name)}.png")
            tracking.plot_errors(r, path, f"movement {name}: {r['variant'].name}")
            report.figure(path, f"Movement {name}, {r['variant'].name}: the worst absolute error in each 100-ms "
                                f"window, positions (left) and angles (right); ticks at the bottom mark the cycles "
                                f"the tracker flagged.", source="hexapod.studies.tracking.plot_errors")
    return out


def stage_all_solutions(report: Report, plan: Plan, tracking_results: Dict[str, List[Dict]]) -> Dict:
    """Every assembly mode: Dietmaier's 40-real platform and the B geometry at its division point."""
    report.heading("4. All assembly modes (beyond the paper)")
    platform = dietmaier_platform()
    times = []
    with plan.bar(plan.all_solutions_repeats, "solve_all dietmaier") as bar:
        for _ in range(plan.all_solutions_repeats):
            start = time.perf_counter()
            result = _core.solve_all(platform, DIETMAIER_LENGTHS)
            times.append(time.perf_counter() - start)
            bar.advance()
    residual = float(np.abs(platform.inverse_kinematics(result.poses) - DIETMAIER_LENGTHS).max()) if len(result) else math.nan
    r = result.report
    report.table(["platform", "real solutions", "finite complex", "complete", "worst leg residual",
                  "median time (Python call)"],
                 [["Dietmaier 1998", len(result), r.num_finite, "yes" if r.complete else "no", residual,
                   f"{1e3 * float(np.median(times)):.2f} ms"]],
                 f"Dietmaier's platform, whose lengths have 40 real assembly modes (the most a 6-6 platform "
                 f"can have): found, finite complex solutions and the worst leg-length residual "
                 f"(path-tracker kernels: {_core.path_tracker_kernels()}).", source="hexapod.solve_all")

    geometry = _core.division_point_hexapod()
    naive = tracking_results["B"][0]
    k = int(np.nanargmin(naive["sigma_min"]))
    truth = tracking.trajectory_poses("B")[k]
    lengths = geometry.inverse_kinematics(truth)
    modes = _core.nearby_assembly_modes(geometry, lengths, truth)
    report.table(["mode", "z", "roll°", "pitch°", "yaw°", "distance to the true pose", "σ_min"],
                 [[i + 1, m.pose[2, 3], *np.degrees(_core.rpy_from_pose(m.pose)[1]), m.distance, m.mode.sigma_min]
                  for i, m in enumerate(modes)],
                 f"Trajectory B at t = {naive['time'][k]:.3f} s, where σ_min along B is smallest "
                 f"({naive['sigma_min'][k]:.3g}): the real assembly modes of the same six lengths, nearest first.",
                 source="hexapod.nearby_assembly_modes")
    report.paragraph("At a division point two of these modes merge with the true pose: that is the "
                     "'equivalent trajectory' a tracker can jump to with a residual of 1e-30.")
    return {"dietmaier_real": len(result), "dietmaier_ms": 1e3 * float(np.median(times)),
            "division_modes": len(modes), "division_time": float(naive["time"][k])}


DESIGN_RESULTS = Path(__file__).resolve().parents[3] / "docs" / "results" / "design"  # in a source checkout


def stage_design(report: Report, plan: Plan, results_dir: Path = DESIGN_RESULTS) -> Dict:
    """The design optimisation's result (docs/results/design, hexapod.studies.design_study), re-evaluated here."""
    report.heading("5. Design optimisation (beyond the paper)")
    best_toml = results_dir / "type1_best.toml"
    if not best_toml.exists():
        report.paragraph("The design study's result is not next to this package (it is committed in the "
                         "repository's docs/results/design/); `python -m hexapod.studies.design_study OUT` recomputes it.")
        return {}
    settings = EvaluationSettings(step=plan.evaluation_step)
    rows, found = [], {}
    for label, geometry in (("paper type 1 (TABLE I)", "paper-type1"), ("best design found", str(best_toml))):
        with plan.bar(1, f"evaluate {label}") as bar:
            summary = evaluate(resolve_geometry(geometry).build(), settings, bar.callback()).summary()
        found[geometry] = summary
        rows.append([label, summary["volume"], summary["kappa"]["mean"]])
    report.table(["design", "working-area volume", "mean κ"], rows,
                 f"Paper type 1 with its base radius and stroke ratio fixed: the design with the largest working "
                 f"area whose mean κ is no worse than the paper design's (DIRECT-L over platform radius, α, β and "
                 f"l_min; docs/design/README.md), both evaluated here at grid step {plan.evaluation_step:g}.",
                 source="hexapod.design.optimize, hexapod.studies.design_study")
    pareto = results_dir / "pareto_volume_kappa.png"
    if pareto.exists():
        import shutil

        path = report.figure_path("design_pareto_volume_kappa.png")
        shutil.copyfile(pareto, path)
        report.figure(path, "The trade-off between working-area volume and mean κ over the same design family "
                            "(NSGA-II front, grid step 4), with the paper design and the best design marked.",
                      source="hexapod.studies.design_study")
    paper, best = found["paper-type1"], found[str(best_toml)]
    return {"paper_volume": paper["volume"], "best_volume": best["volume"],
            "paper_kappa": paper["kappa"]["mean"], "best_kappa": best["kappa"]["mean"]}


STAGES: List[Callable] = [stage_evaluation, stage_forward_kinematics, stage_tracking, stage_all_solutions, stage_design]


def reproduce(out_dir: Path, quick: bool = False, quiet: bool = False) -> Dict:
    """Runs every stage into `out_dir`; returns what each stage measured plus the report paths.
    Progress bars on stderr unless ``quiet``."""
    plan = Plan.make(quick, quiet)
    report = Report(Path(out_dir), "hexapod: the paper's study, reproduced")
    report.paragraph(f"Machine: {machine_line()}. Mode: {'--quick' if quick else 'default'}. "
                     f"Command: hexapod reproduce{' --quick' if quick else ''} --out {out_dir}")
    start = time.perf_counter()
    results: Dict = {"evaluation": stage_evaluation(report, plan)}
    results["forward_kinematics"] = stage_forward_kinematics(report, plan)
    results["tracking"] = stage_tracking(report, plan)
    results["all_solutions"] = stage_all_solutions(report, plan, results["tracking"])
    results["design"] = stage_design(report, plan)
    results["seconds"] = time.perf_counter() - start
    report.heading("6. Measured speeds")
    nr = next(r for r in results["forward_kinematics"]["ranking"]
              if r["formulation"] == "length_so3" and r["algorithm"] == "newton_raphson")
    ev = results["evaluation"]["seconds"]
    report.table(["what", "time"], [
        ["kinematic evaluation, paper type 1 (grid step %g, 49 tool axes, both cores)" % plan.evaluation_step,
         f"{ev['paper-type1']:.2f} s"],
        ["kinematic evaluation, paper type 2 (same settings)", f"{ev['paper-type2']:.2f} s"],
        ["FK, Newton on SO(3), median per solve (industrial hexapod, timed in C++)", f"{nr['median_time_us']:.3g} µs"],
        ["all assembly modes, Dietmaier, median per Python call", f"{results['all_solutions']['dietmaier_ms']:.2f} ms"],
        ["this whole report", f"{results['seconds']:.1f} s"],
    ], f"Machine: {machine_line()}. Shared machine: absolute times drift; the benchmarks in bench/ "
       f"compare against baselines in the same run (tracker latency: bench/bench_tracking).")
    results["markdown"], results["html"] = report.write()
    return results


def summary_lines(results: Dict) -> List[str]:
    ev = results["evaluation"]["summaries"]
    best = results["forward_kinematics"]["ranking"][0]
    b = results["tracking"]["B"]
    guarded = [r for r in b if r["variant"].guard]
    lines = [
        f"evaluation: volume type 1 {ev['paper-type1']['volume']:.0f} (paper 16919), type 2 "
        f"{ev['paper-type2']['volume']:.0f} (paper 16677); mean κ {ev['paper-type1']['kappa']['mean']:.3f} / "
        f"{ev['paper-type2']['kappa']['mean']:.3f} (paper 1.835 / 2.655)",
        f"forward kinematics: best {best['algorithm']} on {best['formulation']}, "
        f"{best['success_rate']:.0%} success, {best['median_time_us']:.3g} µs median",
        f"tracking B: silent wrong-branch cycles, naive {b[0]['silent_wrong']}, guarded predictors "
        f"{[r['silent_wrong'] for r in guarded]}",
        f"all assembly modes: Dietmaier {results['all_solutions']['dietmaier_real']} real in "
        f"{results['all_solutions']['dietmaier_ms']:.2f} ms",
        f"report: {results['markdown']} and {results['html']} ({results['seconds']:.1f} s)",
    ]
    return lines
