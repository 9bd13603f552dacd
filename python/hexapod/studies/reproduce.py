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
from . import fk_study, guideway_tracking_study, tracking
from ..evaluation import PAPER_TABLE, EvaluationSettings, cross_section, evaluate, plot_section
from ..geometry_io import resolve_geometry
from ..machine import machine_line
from ..presets import DIETMAIER_LENGTHS, dietmaier_platform, preset
from ..progress import ProgressBar
from .report import Report, format_number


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
    fit = _fit_subsection(report)
    return {"summaries": summaries, "seconds": timings, "fit": fit}


FIT_JSON = Path(__file__).resolve().parents[3] / "docs" / "evaluation" / "fit.json"  # in a source checkout
_MEASURES = (("volume", "working-area volume"), ("kappa", "mean κ"), ("sigma_min", "mean σ_min"),
             ("det_j", "mean |det J|"))


_CHOICE = {"cone": "cone: half-angle 45° instead of 22.5°", "spin": "spin search about the tool axis",
           "L": "normalisation length L (another value)", "orientation": "sampling of tool axes (rings × azimuths)",
           "kappa cut": "κ cut-off", "cones": "joint cones", "strut_diameter": "strut diameter",
           "jacobian": "Jacobian in the normalised slider parameter s", "higher": "guideway end that is higher",
           "root": "slider root", "pairing": "leg pairing on the rails"}


def _share(d: float) -> str:
    return f"{100.0 * d:+.1f}%" if math.isfinite(d) else "no working area"


def _worst(score: float) -> str:
    """A fit's score: the worst |relative difference| (infinite: no working area)."""
    return f"{100.0 * score:.1f}%" if math.isfinite(score) else "no working area"


def _fit_subsection(report: Report, path: Path = FIT_JSON) -> Dict:
    """The joint search's best readings, read from fit.json (hexapod.studies.fidelity_study); nothing is
    recomputed here."""
    from .evaluation_study import load_fit
    from .fidelity_report import describe

    report.heading("The closest reading of the paper", level=3)
    if not path.exists():
        report.paragraph(f"No fidelity fit next to this package ({path} is missing; "
                         "`python -m hexapod.studies.fidelity_study docs/evaluation` writes it).")
        return {}
    fit = load_fit(path)
    t1, t2, c = fit["type1"], fit["type2"], fit["common"]
    report.paragraph(
        f"The numbers above use this project's reading of the paper, fixed before the comparison. A joint search "
        f"over the open points ({fit['readings_tried']} readings at grid step {fit['search_step']:g}, the best "
        f"re-evaluated at step {fit['confirm_step']:g}; `python -m hexapod.studies.fidelity_study`) finds the "
        f"reading below; its numbers are read from docs/evaluation/fit.json, not recomputed in this run. "
        f"Best reading, type 1: {describe(t1['settings'], t1['geometry_reading'])} (geometry `{t1['geometry']}`). "
        f"Type 2: {describe(t2['settings'], t2['geometry_reading'])} (geometry `{t2['geometry']}`). "
        f"The decisive choice is φ_max = 45° read as the apex angle of the cone of tool axes (half-angle 22.5°) "
        f"with no spin about the tool axis.")
    rows = [[label, t1["paper"][key], t1["ours"][key], _share(t1["diffs"][key]),
             t2["paper"][key], t2["ours"][key], _share(t2["diffs"][key])] for key, label in _MEASURES]
    rows.append(["worst |Δ|", "", "", _worst(t1['score']), "", "", _worst(t2['score'])])
    report.table(["quantity", "paper type 1", "best type 1", "Δ", "paper type 2", "best type 2", "Δ"], rows,
                 f"The best reading of each type at grid step {fit['confirm_step']:g} beside the paper's TABLE I/II.",
                 source="docs/evaluation/fit.json (hexapod.studies.fidelity_study)")
    worst = lambda d: max(abs(x) for x in d.values())  # noqa: E731
    report.paragraph(
        f"One reading for both types ({describe(c['settings'], {})}, the preset geometries): worst of the eight numbers {_worst(c['score'])} (type 1 "
        f"{_worst(worst(c['diffs']['type1']))}, type 2 {_worst(worst(c['diffs']['type2']))}).")
    report.table(["fit", "rank", "reading", "worst |Δ|"],
                 [[label, i, describe(f["settings"], f.get("geometry_reading", {})), _worst(f['score'])]
                  for label, r in (("type 1", t1), ("type 2", t2), ("both types", c))
                  for i, f in enumerate(r["confirmed"][:4], 1)],
                 f"How unique the fit is: the best readings and their runners-up, re-evaluated at grid step "
                 f"{fit['confirm_step']:g} (worst |Δ| over the numbers of the fit).",
                 source="docs/evaluation/fit.json, confirmed")
    groups: Dict[str, List[float]] = {}
    for kind, column in (("type1", 0), ("type2", 1)):
        for f in fit[kind]["around_best"]:
            best = groups.setdefault(f["group"], [math.nan, math.nan])
            if not best[column] <= f["score"]:  # the mildest change within the group (NaN: none yet)
                best[column] = f["score"]
    order = sorted(groups, key=lambda g: -max(s for s in groups[g] if not math.isnan(s)))
    report.table(["choice changed", "worst |Δ|, type 1", "worst |Δ|, type 2"],
                 [[_CHOICE.get(g, g), *("– (type 2 only)" if math.isnan(s) else _worst(s) for s in groups[g])]
                  for g in order],
                 f"Which single choices matter: each row changes one choice of the best reading (its mildest "
                 f"alternative; grid step {fit['search_step']:g}, where the best readings score "
                 f"{_worst(t1['coarse']['score'])} / {_worst(t2['coarse']['score'])}). All alternatives, the "
                 f"runners-up and the search space: docs/evaluation/fit.md.",
                 source="docs/evaluation/fit.json, around_best")
    return {"type1": t1["score"], "type2": t2["score"], "common": c["score"]}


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
    out: Dict = {}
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
    out["guideway"] = _guideway_subsection(report)
    return out


def _guideway_subsection(report: Report) -> Dict:
    """The guideway hexapod through its division points (hexapod.studies.guideway_tracking_study; well under a
    second, so --quick runs it whole)."""
    report.heading("The guideway hexapod (type 2) through a division point", level=3)
    study = guideway_tracking_study.run_study()
    points = ", ".join(f"t = {d['time']:.3f} s (σ_min {format_number(d['sigma_min'])})"
                       for d in study["division_points"])
    report.paragraph(
        f"Geometry: the TABLE I type-2 preset (`paper-type2`). Movement G (1 ms period, 4 s) twists the platform "
        f"about the vertical up to 100° and back, with small translations and tilts, crossing the preset's twist "
        f"singularity (about 77°) twice. The measurement is the six slider parameters; the tracker solves the "
        f"equivalent 6-6 (struts of length l on the current sliders). Division points (local minima of σ_min of "
        f"the guideway Jacobian; median along the path {format_number(study['sigma_min_median'])}): {points}.")
    report.table(["variant", "stayed on true branch", "max error", "cycles error > 1e-6",
                  "silent wrong (error > 1e-6, status ok)", "flagged cycles", "worst iterations / cycle"],
                 [[r["variant"], "yes" if r["wrong"] == 0 else "NO", r["max_error"], r["wrong"], r["silent_wrong"],
                   r["flagged"], r["max_iterations"]] for r in study["runs"]],
                 "Movement G: 4000 control cycles at T = 1 ms, the predictors × guard of the type-1 study.",
                 source="hexapod.studies.guideway_tracking_study.run_study")
    report.table(["t [s]", "offset [ms]", "σ_min (true pose)", "real modes", "finite", "complete",
                  "nearest three"],
                 [[f"{m['time']:.3f}", f"{m['offset_ms']:+d}", m["sigma_min"], m["real"], m["finite"],
                   "yes" if m["complete"] else "no", ", ".join(format_number(d) for d in m["nearest"])]
                  for m in study["modes"]],
                 "The real assembly modes of the equivalent 6-6 (solve_all on the sliders of the true pose) before, "
                 "at and after each division point; nearest = distances of the closest modes to the true pose "
                 "(|Δt| + ‖ΔR‖_F): the first is the true pose, the second is the mode that meets it.",
                 source="hexapod.studies.guideway_tracking_study.assembly_modes, hexapod.solve_all")
    finite = sorted({m["finite"] for m in study["modes"]})
    report.paragraph(
        f"'complete: no' does not mean modes are missing: `complete` means all 40 solutions of a generic 6-6 were "
        f"found, and this equivalent 6-6 (six equal struts on the sliders of a symmetric design) is a special, "
        f"non-generic one with only {'/'.join(map(str, finite))} finite complex solutions. Every isolated "
        f"nonsingular solution is the end point of some homotopy path, so its real modes are all found "
        f"(docs/all_solutions.md, section 5; a numerical judgement, not a certified one). Exactly at a division "
        f"point two modes coincide and that argument no longer covers them; the sampled poses lie just off it, "
        f"and the count of real modes is the same on both sides. Full study: docs/results/tracking/guideway.md.")
    naive = study["runs"][0]
    return {"division_points": study["division_points"], "naive_silent_wrong": naive["silent_wrong"],
            "silent_wrong": [r["silent_wrong"] for r in study["runs"]],
            "modes_real": sorted({m["real"] for m in study["modes"]})}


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
