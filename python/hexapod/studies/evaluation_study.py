"""The reproduction of the paper's TABLE I / TABLE II and Fig. 5, and the sensitivity study.

Regenerate everything in docs/results/evaluation/ (README.md, results.json, the maps) with::

    hexapod evaluate --sensitivity --out docs/results/evaluation

``--quick`` uses step 2 everywhere (a smoke run, not the committed numbers); ``--render-only``
rewrites README.md from results.json.
"""
from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any, Callable, Optional, TextIO

import numpy as np

from ..evaluation import PAPER_TABLE, EvaluationSettings, cross_section, evaluate, plot_section
from ..geometry_io import preset
from ..machine import machine_description

PRESETS = ("paper-type1", "paper-type2")
MEASURES = (("volume", "volume"), ("kappa", "κ"), ("sigma_min", "σ_min"), ("det_j", "\\|det J\\|"))


def _variants(step: float) -> list[tuple[str, str, Callable[[EvaluationSettings, Any], EvaluationSettings], dict]]:
    """(group, label, settings change, geometry change): each changes ONE assumption of the default."""
    same = lambda s, m: s  # noqa: E731
    v: list = [("default", "defaults (this project's choices)", same, {})]
    for h in (2 * step, step / 2):
        v.append(("grid step", f"step {h:g}", lambda s, m, h=h: s.replace(step=h), {}))
    for rings, az in ((0, 1), (1, 4), (1, 8), (1, 16), (3, 8), (6, 32)):
        label = "vertical axis only (1 axis)" if rings == 0 else f"{rings} ring(s) x {az} azimuths ({1 + rings * az} axes)"
        v.append(("orientation sampling", label, lambda s, m, r=rings, a=az: s.replace(tilt_levels=r, azimuths=a), {}))
    v.append(("spin rule", "no spin search (spin 0 only)", lambda s, m: s.replace(spin_search=False), {}))
    v.append(("spin rule", "spin search up to ±30°", lambda s, m: s.replace(spin_range_deg=30.0), {}))
    v.append(("spin rule", "spin search up to ±180° (10° steps)",
              lambda s, m: s.replace(spin_range_deg=180.0, spin_step_deg=10.0), {}))
    v.append(("Jacobian normalisation", "raw Jacobian (L = 1)", lambda s, m: s.replace(characteristic_length=1.0), {}))
    v.append(("Jacobian normalisation", "L = platform radius / 2",
              lambda s, m: s.replace(characteristic_length=m.characteristic_length / 2), {}))
    v.append(("Jacobian normalisation", "L = 2 x platform radius",
              lambda s, m: s.replace(characteristic_length=m.characteristic_length * 2), {}))
    v.append(("singularity cut", "max κ 100", lambda s, m: s.replace(max_condition_number=100.0), {}))
    v.append(("singularity cut", "no κ limit", lambda s, m: s.replace(max_condition_number=math.inf), {}))
    v.append(("strut diameter", "strut diameter 0 (no collision check)",
              lambda s, m: s.replace(assumed_strut_diameter=0.0), {}))
    v.append(("strut diameter", "strut diameter 3", lambda s, m: s.replace(assumed_strut_diameter=3.0), {}))
    v.append(("joint cones", "joint cones γ = 80° (axes ±z)", same, {"joint_half_angle_deg": 80.0}))
    v.append(("joint cones", "joint cones γ = 60° (axes ±z)", same, {"joint_half_angle_deg": 60.0}))
    for gamma in (60.0, 75.0):
        v.append(("joint cones", f"joint cones γ = {gamma:g}° about the home strut directions", same,
                  lambda spec, model, g=gamma: home_axis_cones(spec, model, g)))
    return v


def home_axis_cones(spec, model, gamma_deg: float):
    """The geometry in the general form with every joint cone (half-angle gamma) centred on the
    strut direction at the home pose (the strut diameter is the evaluation's assumption)."""
    from ..geometry_io import spec_from_model

    T = model.home_pose()
    lower = model.base_anchors if hasattr(model, "base_anchors") else model.slider_points(model.inverse_kinematics(T))
    w = model.platform_anchors_in_tool_frame @ T[:3, :3].T + T[:3, 3] - lower
    w /= np.linalg.norm(w, axis=1)[:, None]
    return spec_from_model(model, spec.name).with_values(
        base_axes=w.tolist(), platform_axes=(-w).tolist(), base_half_angle_deg=gamma_deg,
        platform_half_angle_deg=gamma_deg)


def variant_count() -> int:
    """Progress steps of run_study with an output folder: every variant of both presets, then the maps."""
    return (len(_variants(1.0)) + 1) * len(PRESETS)


def run_study(step: float = 1.0, map_step: float = 0.5, out: Optional[Path] = None, log: Optional[TextIO] = None,
              progress: Optional[Callable[[], None]] = None) -> dict:
    """Every variant on both paper presets (``progress()`` after each evaluation; ``log``, when
    given, gets one line per variant), and with ``out`` the Fig. 5 maps written there."""
    base = EvaluationSettings(step=step)
    results: dict[str, Any] = {"settings": vars(base).copy(), "presets": {}, "machine": machine_description()}
    for name in PRESETS:
        spec = preset(name)
        model = spec.build()
        rows = []
        for group, label, change, geometry in _variants(step):
            if callable(geometry):
                variant_model = geometry(spec, model).build()
            else:
                variant_model = spec.with_values(**geometry).build() if geometry else model
            settings = change(base, model)
            start = time.perf_counter()
            summary = evaluate(variant_model, settings).summary()
            seconds = time.perf_counter() - start
            rows.append({"group": group, "label": label, "seconds": seconds, "summary": summary})
            if log is not None:
                print(f"{name:12s} {label:42s} V={summary['volume']:9.1f} κ={summary['kappa']['mean']:.3f} "
                      f"({seconds:.1f} s)", file=log, flush=True)
            if progress:
                progress()
        default = rows[0]["summary"]
        results["presets"][name] = {"geometry": spec.values, "rows": rows, "default": default,
                                    "characteristic_length": model.characteristic_length}
        if out is not None:
            z = evaluate(model, base).centroid_z()
            section = cross_section(model, base.replace(step=map_step), "z", z)
            path = out / f"fig5_{name}.png"
            plot_section(section, path, f"{name}: κ and σ_min over z = {z:g} (step {map_step:g}, "
                                        f"{base.orientations} tool axes, cone {base.cone_deg:g}°)")
            if progress:
                progress()
            results["presets"][name]["map"] = {"file": path.name, "z": z, "area": section.area,
                                               "kappa_mean": float(np.nanmean(section.kappa)),
                                               "sigma_min_mean": float(np.nanmean(section.sigma_min))}
    return results


def _value(summary: dict, key: str) -> float:
    return summary["volume"] if key == "volume" else summary[key]["mean"]


def _fmt(x: float, key: str = "") -> str:
    if x is None or not math.isfinite(x):
        return "–"
    if abs(x) >= 1e6:
        return f"{x:.3g}"
    return f"{x:.0f}" if key == "volume" or abs(x) >= 1000 else f"{x:.3f}"


def _pct(ours: float, ref: float) -> str:
    if not (math.isfinite(ours) and ref):
        return "–"
    if abs(ours / ref) >= 100:
        return f"×{ours / ref:.3g}"
    return f"{100.0 * (ours - ref) / ref:+.1f}%"


def _fit_section(fit: Optional[dict]) -> list[str]:
    """The joint-search paragraph (docs/evaluation/fit.json of ``hexapod.studies.fidelity_study``)."""
    if not fit:
        return []
    from .fidelity_report import describe

    c, t1, t2 = fit["common"], fit["type1"], fit["type2"]
    worst = lambda d: max(abs(x) for x in d.values())  # noqa: E731
    return [
        "## The closest reading of the paper (joint search, [docs/evaluation/fit.md](../../evaluation/fit.md))",
        "",
        f"The defaults above are this project's reading, chosen before the comparison. A joint search over the "
        f"open points (`python -m hexapod.studies.fidelity_study`, {fit['readings_tried']} readings at step "
        f"{fit['search_step']:g}, the best confirmed at step {fit['confirm_step']:g}) finds one set of settings "
        f"for both types — {describe(c['settings'], {})} of each hexapod, preset "
        f"geometries — that puts the eight TABLE I/II numbers within {100 * c['score']:.1f} % "
        f"(type 1 worst {100 * worst(c['diffs']['type1']):.1f} %, type 2 worst {100 * worst(c['diffs']['type2']):.1f} %). "
        f"Fitted separately: type 1 within {100 * t1['score']:.1f} % ({describe(t1['settings'], t1['geometry_reading'])}), "
        f"type 2 within {100 * t2['score']:.1f} % ({describe(t2['settings'], t2['geometry_reading'])}). "
        "The decisive choice is reading φ_max = 45° as the apex angle of the cone of tool axes (half-angle "
        "22.5°); the defaults are unchanged. fit.md has the runners-up and the sensitivity around the fit.",
        "",
    ]


def render_markdown(results: dict, fit: Optional[dict] = None) -> str:
    s = results["settings"]
    p1, p2 = (results["presets"][n] for n in PRESETS)
    L1, L2 = p1["characteristic_length"], p2["characteristic_length"]
    lines = [
        "# Kinematic evaluation: reproduction of TABLE I / TABLE II and Fig. 5",
        "",
        "Generated by `hexapod evaluate --sensitivity --out docs/results/evaluation` "
        f"(machine: {results['machine']['cpu']}, {results['machine']['cores']} cores). Do not edit by hand.",
        "",
        "## Reproduction (defaults)",
        "",
        "| measure | paper type 1 | ours type 1 | diff | paper type 2 | ours type 2 | diff |",
        "|---|---|---|---|---|---|---|",
    ]
    for key, label in MEASURES:
        a, b = PAPER_TABLE["paper-type1"][key], PAPER_TABLE["paper-type2"][key]
        x, y = _value(p1["default"], key), _value(p2["default"], key)
        lines.append(f"| {label} | {_fmt(a, key)} | {_fmt(x, key)} | {_pct(x, a)} | {_fmt(b, key)} | {_fmt(y, key)} "
                     f"| {_pct(y, b)} |")
    for key, label in MEASURES[1:]:
        lines.append(f"| {label} min / max | | {_fmt(p1['default'][key]['min'])} / {_fmt(p1['default'][key]['max'])} | "
                     f"| | {_fmt(p2['default'][key]['min'])} / {_fmt(p2['default'][key]['max'])} | |")
    lines += [
        "",
        f"Working-area points: type 1 {p1['default']['points']}, type 2 {p2['default']['points']} "
        f"(volume = points × step³).",
        "",
        *_fit_section(fit),
        "## Assumptions (the paper leaves these open; each is a parameter)",
        "",
        "| assumption | default | where |",
        "|---|---|---|",
        "| units | the paper's length unit (TABLE I numbers as given); angles in degrees at the CLI | geometry files |",
        f"| grid step | {s['step']:g}; volume = number of working-area points × step³; grid points on multiples "
        "of the step inside an automatic box (every leg's reach, tool at or above the lowest base joint: the "
        "mirror-image working area below the base is excluded) | `--step` |",
        f"| orientation sampling | the vertical axis plus {s['tilt_levels']} rings at φ_max·k/{s['tilt_levels']} × "
        f"{s['azimuths']} azimuths = {1 + s['tilt_levels'] * s['azimuths']} tool axes, φ_max = {s['cone_deg']:g}° "
        "(the rim itself is sampled) | `--orientations`, `--cone-deg` |",
        "| tool orientation for an axis | the smallest rotation taking +z to the axis (no twist) | C++ |",
        f"| spin rule (6th DOF) | spin 0 if feasible, otherwise 0, ±{s['spin_step_deg']:g}°, ±{2 * s['spin_step_deg']:g}°, "
        f"… up to ±{s['spin_range_deg']:g}°, the first feasible one (smallest \\|spin\\|) | `--no-spin`, "
        "`--spin-range-deg`, `--spin-step-deg` |",
        f"| Jacobian normalisation | rotational columns divided by the mean platform joint radius: L = {L1:g} "
        f"(type 1), {L2:g} (type 2); type 2 uses J = L⁻¹K in slider travel (length units) | "
        "`--characteristic-length` |",
        f"| singular poses | a pose with κ > {s['max_condition_number']:g} counts as infeasible (spin search goes "
        "on; otherwise the point is outside) | `--max-kappa` |",
        "| joint limits γ | none (γ is not in TABLE I; cones around ±z with the platform tilted 45° leave nothing; "
        "cones about the home strut directions are in the sensitivity table) | geometry file |",
        f"| strut diameter | {s['assumed_strut_diameter'] if 'assumed_strut_diameter' in s else 1:g} (collisions: "
        "segment distance < diameter; the type-2 rails of a pair are only d = 3.5 apart) | "
        "`EvaluationSettings.assumed_strut_diameter`, `--strut-diameter` |",
        "| guideway branch | the slider root nearer the guideway start (outer end) | geometry file |",
        "| averages | κ, σ_min, \\|det J\\| averaged over the axes at each point, then over the working area; "
        "min / max over the per-point averages | C++ |",
        "",
        "## Sensitivity: one assumption changed at a time",
        "",
        "Each row changes one assumption from the defaults; the diff columns are relative to the paper. "
        "Time = wall time of the run on the machine above (2 threads; the machine was shared with other jobs, "
        "load average about 10, so times are several times what an idle machine gives).",
        "",
    ]
    for name in PRESETS:
        paper = PAPER_TABLE[name]
        lines += [f"### {name}", "",
                  "| group | variant | volume | κ | σ_min | \\|det J\\| | V vs paper | κ vs paper | σ_min vs paper "
                  "| \\|det J\\| vs paper | time [s] |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for row in results["presets"][name]["rows"]:
            sm = row["summary"]
            vals = [_value(sm, k) for k, _ in MEASURES]
            diffs = [_pct(v, paper[k]) for v, (k, _) in zip(vals, MEASURES)]
            lines.append(f"| {row['group']} | {row['label']} | "
                         + " | ".join(_fmt(v, k) for v, (k, _) in zip(vals, MEASURES)) + " | "
                         + " | ".join(diffs) + f" | {row['seconds']:.1f} |")
        lines.append("")
    lines += ["## Fig. 5: cross-section maps", ""]
    for name in PRESETS:
        m = results["presets"][name].get("map")
        if m:
            lines += [f"![{name}]({m['file']})", "",
                      f"{name}: horizontal plane z = {m['z']:g} (the working area's centroid height), area "
                      f"{m['area']:g}, mean κ {m['kappa_mean']:.3f}, mean σ_min {m['sigma_min_mean']:.3f} over the "
                      "section. Black line: the working-area boundary.", ""]
    lines += _discussion(results)
    return "\n".join(lines) + "\n"


def _row(results: dict, name: str, label_start: str) -> Optional[dict]:
    for row in results["presets"][name]["rows"]:
        if row["label"].startswith(label_start):
            return row["summary"]
    return None


def _discussion(results: dict) -> list[str]:
    out = ["## Reading the tables", ""]
    d1, d2 = (results["presets"][n]["default"] for n in PRESETS)
    v1 = _row(results, "paper-type1", "vertical axis only")
    raw1 = _row(results, "paper-type1", "raw Jacobian")
    ns1, ns2 = (_row(results, n, "no spin search") for n in PRESETS)
    rows1, rows2 = (results["presets"][n]["rows"] for n in PRESETS)
    smaller = [a["label"] for a, b in zip(rows1, rows2) if 0 < b["summary"]["volume"] < a["summary"]["volume"]]
    out += [
        f"- **Volume.** With the defaults the type-1 volume is {d1['volume']:.0f} "
        f"({_pct(d1['volume'], 16919)} vs 16919) and the type-2 volume {d2['volume']:.0f} "
        f"({_pct(d2['volume'], 16677)} vs 16677). The orientation sampling and the spin rule dominate: without "
        f"the spin search the volumes drop to {ns1['volume']:.0f} / {ns2['volume']:.0f}; the rim-only samplings "
        "move them by tens of per cent. No single change of one assumption gives both volumes (the joint "
        "search above does). "
        "The paper's type-2 volume is below its type-1 volume; ours is below only in these rows: "
        + ("; ".join(smaller) if smaller else "none") + ".",
        f"- **Normalisation.** The raw Jacobian gives type-1 κ = {raw1['kappa']['mean']:.1f} (the PAPER.md "
        "observation of κ ≈ 40 is at single poses); dividing the rotational columns by the platform radius "
        f"brings κ to {d1['kappa']['mean']:.2f}, the paper's order.",
        f"- **Averages.** With the upright tool only, type 1 gives κ {v1['kappa']['mean']:.3f}, σ_min "
        f"{v1['sigma_min']['mean']:.3f}, |det J| {v1['det_j']['mean']:.3f}, close to the paper's 1.835 / 1.022 / "
        "5.842: tilted orientations raise κ. The paper's type-1 averages are therefore consistent with an "
        "orientation set weighted towards small tilts, or with a different normalisation length; the type-2 "
        "numbers are matched by none of the single changes.",
        "- **Joint cones** with axes along the platform normal (the library default) and γ ≤ 80° leave no point "
        "where all 45° tilts are feasible: a 45° platform tilt adds directly to the platform-joint angle. Cones "
        "about the home strut directions need γ of about 60° or more before a working area appears (rows "
        "above), so γ is left open (no limit) by default.",
        "- Nothing here was tuned to a single paper number: the defaults were fixed before the comparison, and "
        "every alternative is in the sensitivity tables.",
        "",
    ]
    return out


def load_fit(path) -> dict:
    """A fidelity fit (docs/evaluation/fit.json, written by hexapod.studies.fidelity_study)."""
    return json.loads(Path(path).read_text(encoding="utf-8"))
