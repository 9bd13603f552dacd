"""Fidelity search (issue 19): which reading of the paper's open points reproduces TABLE I / II?

A *reading* is one choice for every open point of PAPER.md section 2: a geometry reading (type 2:
which guideway end is higher, which slider root, how the legs of a guideway pair are paired with
the platform joints, strut diameter; both types: joint cones about the home strut directions) and
the ``EvaluationSettings`` (orientation sampling, spin rule, Jacobian normalisation length L, κ
cut-off). Its score is the worst relative difference over the four paper numbers of its type
(volume, mean κ, mean σ_min, mean |det J|).

The search is staged to fit a 2-core machine shared with other jobs:

1. *screen*: every axis alone, the others at the project defaults, L fitted for each value
   (L is a continuous knob that moves all three measures, so a reading is scored at its best L);
2. *joint*: the full grid over the axes that matter (cone reading x orientation sampling x spin
   rule, x the usable type-2 layout readings), volume first at the default L, then L fitted for the readings whose
   volume is within ``VOLUME_SHORTLIST`` of the paper's;
3. *refine*: κ cut-off, spin step, the neighbouring orientation samplings, strut diameter and
   joint cones, and a finer L around the best few;
4. *confirm*: the best few readings of each type at the paper's step (1); the best there is
   written to fit.json.

Besides the per-type fits, one set of settings for both types (L = each hexapod's own length) is
searched over the joint grid (``common`` in fit.json), and the sensitivity around each best reading
(one choice changed at a time) is recorded.

Run (about 7 min on 2 busy cores, 12 min of single-thread evaluations; with ``--cache FILE`` a
rerun only evaluates what is new; a fresh run reproduces the committed fit.json exactly)::

    PYTHONPATH=python nice -n 10 python3 -m hexapod.studies.fidelity_study docs/evaluation

Writes ``fit.json`` (the best readings, their numbers at the coarse and the paper's step, the search
space and the number of readings tried), ``fit.md`` and the TOML geometries of the best readings.
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, Iterable, Optional

import numpy as np

from ..evaluation import PAPER_TABLE, EvaluationSettings, evaluate
from ..geometry_io import parse_geometry, preset, save_geometry, spec_from_model
from ..machine import machine_description

TYPES = {"type1": "paper-type1", "type2": "paper-type2"}
MEASURES = ("volume", "kappa", "sigma_min", "det_j")

#: Geometry readings and their defaults (the presets). "cones" = None or the half-angle (deg) of
#: every joint cone, centred on the strut direction at the home pose.
GEOMETRY_DEFAULTS = {
    "type1": {"cones": None},
    "type2": {"higher": "inner", "root": "near_start", "pairing": "crossed", "strut_diameter": 1.0, "cones": None},
}
GEOMETRY_AXES = {
    "type1": {"cones": [None, 90.0, 75.0]},
    "type2": {"higher": ["inner", "outer"], "root": ["near_start", "near_end"], "pairing": ["crossed", "same_joint"],
              "strut_diameter": [0.0, 1.0, 3.0], "cones": [None, 90.0, 80.0, 75.0]},
}
#: Orientation samplings (rings, azimuths): (0, 1) is the vertical axis only.
ORIENTATIONS = [(0, 1), (1, 4), (1, 6), (1, 8), (1, 16), (2, 8), (2, 16), (3, 8), (3, 16), (4, 16), (6, 32)]
#: Spin rules: None = no spin search, else (range, step) in degrees.
SPINS = [None, (5.0, 5.0), (10.0, 5.0), (15.0, 5.0), (30.0, 5.0), (45.0, 5.0), (60.0, 5.0), (90.0, 5.0), (120.0, 10.0), (180.0, 10.0)]
KAPPA_CUTS = [100.0, 1000.0, math.inf]
#: phi_max = 45 deg read as the cone's half-angle (the project's reading) or as its apex angle.
CONES = [45.0, 22.5]
#: The joint grid uses a subset of the screened samplings and spin rules (the 2-core budget).
JOINT_ORIENTATIONS = [(0, 1), (1, 8), (2, 8), (3, 16), (4, 16), (6, 32)]
JOINT_SPINS = [None, (5.0, 5.0), (10.0, 5.0), (15.0, 5.0), (30.0, 5.0), (45.0, 5.0), (60.0, 5.0), (120.0, 10.0)]
JOINT_SHORTLIST = 20
#: Azimuth counts tried around the best samplings (every count from 4 to 8, then 12 and 16).
NEIGHBOUR_AZIMUTHS = (4, 5, 6, 7, 8, 12, 16)
#: How many of the best coarse readings are re-evaluated at the paper's step to pick the best.
CONFIRM_TOP = 6
#: L as multiples of the hexapod's own length (mean platform joint radius: 25 / 30), coarse grid;
#: the best is refined by a parabola through its neighbours on a log scale.
L_FACTORS = [0.4, 0.55, 0.7, 0.85, 1.0, 1.2, 1.45, 1.75, 2.1]
VOLUME_SHORTLIST = 0.12
#: The settings every reading states in full (EvaluationSettings' defaults for those not searched).
SETTING_DEFAULTS = {k: v for k, v in vars(EvaluationSettings()).items() if k not in ("step", "threads", "bounds")}


# --- readings ------------------------------------------------------------------------------------

def build_spec(kind: str, g: dict):
    """The geometry (a GeometryFile) of a geometry reading; the preset itself for the defaults."""
    spec = preset(TYPES[kind])
    if g == GEOMETRY_DEFAULTS[kind]:
        return spec
    model = spec.build()
    general = spec_from_model(model, f"{TYPES[kind]}-fit")
    values = dict(general.values)
    if kind == "type2":
        start, end = np.array(values["guide_start"]), np.array(values["guide_end"])
        height = end[0, 2] - start[0, 2]
        if g["higher"] == "outer":  # the outer (s = 0) ends at z = h, the inner ends at z = 0
            start[:, 2], end[:, 2] = height, 0.0
        values["guide_start"], values["guide_end"] = start.tolist(), end.tolist()
        values["branch"] = g["root"]
        if g["pairing"] == "same_joint":  # both legs of a guideway pair to the platform joint above the pair
            p = np.array(values["platform_anchors"])
            for i in range(6):
                angle = math.atan2(p[i, 1], p[i, 0]) + (math.pi / 3 if i % 2 == 0 else -math.pi / 3)
                radius = math.hypot(p[i, 0], p[i, 1])
                p[i, :2] = radius * math.cos(angle), radius * math.sin(angle)
            values["platform_anchors"] = p.tolist()
    limits = {"strut_diameter": float(g.get("strut_diameter", spec.values["strut_diameter"]))}
    if g["cones"] is not None:
        m = parse_geometry({"type": general.type, "geometry": values}).build()
        T = m.home_pose()
        lower = m.base_anchors if kind == "type1" else m.slider_points(m.inverse_kinematics(T))
        w = m.platform_anchors @ T[:3, :3].T + T[:3, 3] - lower
        w /= np.linalg.norm(w, axis=1)[:, None]
        limits.update(base_axes=w.tolist(), platform_axes=(-w).tolist(), base_half_angle_deg=float(g["cones"]),
                      platform_half_angle_deg=float(g["cones"]))
    return parse_geometry({"type": general.type, "name": general.name, "geometry": values, "joint_limits": limits})


def settings_of(s: dict, step: float) -> EvaluationSettings:
    return EvaluationSettings(step=step, threads=1, **s)


def _evaluate(job: tuple) -> dict:
    kind, g, s, step = job
    model = build_spec(kind, g).build()
    start = time.perf_counter()
    summary = evaluate(model, settings_of(s, step)).summary()
    out = {"volume": summary["volume"], "points": summary["points"], "seconds": time.perf_counter() - start,
           "L": summary["characteristic_length"]}
    for key in MEASURES[1:]:
        out[key] = summary[key]["mean"]
    if kind == "type2":
        out["guide_length"] = float(np.mean(model.guide_lengths))
    return out


def key_of(kind: str, g: dict, s: dict, step: float) -> str:
    return json.dumps([kind, g, s, step], sort_keys=True, default=str)


def score(kind: str, r: dict) -> tuple[float, dict]:
    """Worst |relative difference| to the paper and the signed differences."""
    paper = PAPER_TABLE[TYPES[kind]]
    diffs = {}
    for key in MEASURES:
        x = r.get(key)
        diffs[key] = (x - paper[key]) / paper[key] if x is not None and math.isfinite(x) else math.inf
    return max(abs(d) for d in diffs.values()), diffs


def s_normalised(r: dict) -> dict:
    """Type 2 with J in the normalised slider parameter s (ds/dx): every row divided by the guideway
    length G (all six equal here), so κ is unchanged, σ_min / G and |det J| / G^6."""
    G = r["guide_length"]
    return dict(r, sigma_min=r["sigma_min"] / G, det_j=r["det_j"] / G ** 6)


class Search:
    """Evaluations with a JSON-lines cache and a process pool of at most ``workers`` processes."""

    def __init__(self, cache: Optional[Path], workers: int, log=sys.stderr):
        self.cache_path, self.workers, self.log = cache, workers, log
        self.results: dict[str, dict] = {}
        self.tried: set[str] = set()
        if cache is not None and cache.exists():
            for line in cache.read_text().splitlines():
                k, v = json.loads(line)
                self.results[k] = v
        self.pool = ProcessPoolExecutor(max_workers=workers) if workers > 1 else None

    def run(self, jobs: Iterable[tuple]) -> list[dict]:
        jobs = list(jobs)
        keys = [key_of(*j) for j in jobs]
        self.tried.update(keys)
        todo = [(k, j) for k, j in dict(zip(keys, jobs)).items() if k not in self.results]
        if todo:
            t0 = time.perf_counter()
            mapped = self.pool.map(_evaluate, [j for _, j in todo]) if self.pool else map(_evaluate, [j for _, j in todo])
            with (self.cache_path.open("a") if self.cache_path else open("/dev/null", "w")) as f:
                for (k, _), r in zip(todo, mapped):
                    self.results[k] = r
                    f.write(json.dumps([k, r]) + "\n")
            print(f"  {len(todo)} evaluations in {time.perf_counter() - t0:.0f} s", file=self.log, flush=True)
        return [self.results[k] for k in keys]

    def fit_L(self, kind: str, g: dict, s: dict, step: float, factors=L_FACTORS) -> dict:
        """The best L for a reading (coarse grid, then a parabola on log L through the best and its
        neighbours): {"settings", "result", "score", "diffs"}."""
        own = 25.0 if kind == "type1" else 30.0
        base = {k: v for k, v in dict(SETTING_DEFAULTS, **s).items() if k != "characteristic_length"}
        Ls = [round(own * f, 4) for f in factors]
        rs = self.run((kind, g, dict(base, characteristic_length=L), step) for L in Ls)
        scores = [score(kind, r)[0] for r in rs]
        i = int(np.argmin(scores))
        if 0 < i < len(Ls) - 1 and all(math.isfinite(scores[j]) for j in (i - 1, i, i + 1)):
            x = np.log(Ls[i - 1:i + 2])
            a, b, _ = np.polyfit(x, scores[i - 1:i + 2], 2)
            if a > 0:
                L = round(float(np.exp(np.clip(-b / (2 * a), x[0], x[2]))), 3)
                r = self.run([(kind, g, dict(base, characteristic_length=L), step)])[0]
                if score(kind, r)[0] < scores[i]:
                    Ls.append(L), rs.append(r), scores.append(score(kind, r)[0])
                    i = len(Ls) - 1
        best = dict(base, characteristic_length=Ls[i])
        worst, diffs = score(kind, rs[i])
        return {"geometry": g, "settings": best, "result": rs[i], "score": worst, "diffs": diffs}


def spin_settings(spin) -> dict:
    if spin is None:
        return {"spin_search": False}
    return {"spin_search": True, "spin_range_deg": spin[0], "spin_step_deg": spin[1]}


def orientation_settings(o) -> dict:
    return {"tilt_levels": o[0], "azimuths": o[1]}


# --- the stages ----------------------------------------------------------------------------------

def screen(search: Search, kind: str, step: float) -> list[dict]:
    """Each axis alone (the others at the defaults), each value scored at its best L."""
    g0, rows = GEOMETRY_DEFAULTS[kind], []
    variants: list[tuple[str, str, dict, dict]] = [("default", "defaults", g0, {})]
    for o in ORIENTATIONS:
        variants.append(("orientation", f"{o[0]} rings x {o[1]}", g0, orientation_settings(o)))
    for spin in SPINS:
        variants.append(("spin", "no spin" if spin is None else f"±{spin[0]:g}° step {spin[1]:g}°", g0,
                         spin_settings(spin)))
    for cone in CONES[1:]:
        variants.append(("cone", f"φ_max as apex angle (half-angle {cone:g}°)", g0, {"cone_deg": cone}))
    for cut in KAPPA_CUTS:
        variants.append(("kappa cut", f"κ ≤ {cut:g}", g0, {"max_condition_number": cut}))
    for axis, values in GEOMETRY_AXES[kind].items():
        for v in values:
            if v != g0[axis]:
                variants.append((axis, f"{axis} = {v}", dict(g0, **{axis: v}), {}))
    for group, label, g, s in variants:
        fit = search.fit_L(kind, g, s, step)
        rows.append(dict(fit, group=group, label=label))
        print(f"{kind} screen {label:28s} score {fit['score']:.3f} L={fit['settings']['characteristic_length']:g}",
              file=search.log, flush=True)
    if kind == "type2":  # the s-normalised Jacobian: derived from the default reading's best L
        d = rows[0]
        r = s_normalised(d["result"])
        worst, diffs = score(kind, r)
        rows.append(dict(d, group="jacobian", label="J in normalised s (ds/dx)", result=r, score=worst, diffs=diffs,
                         derived=True))
    return rows


def joint(search: Search, kind: str, step: float, layouts: list[dict]) -> list[dict]:
    """Orientation x spin (x layouts): volume at the default L, then L fitted for the shortlist."""
    combos = list(itertools.product(layouts, CONES, JOINT_ORIENTATIONS, JOINT_SPINS))
    jobs = [(kind, g, dict(SETTING_DEFAULTS, cone_deg=c, **orientation_settings(o), **spin_settings(sp)), step)
            for g, c, o, sp in combos]
    results = search.run(jobs)
    paper_volume = PAPER_TABLE[TYPES[kind]]["volume"]
    closeness = sorted((abs(r["volume"] / paper_volume - 1), i) for i, r in enumerate(results))
    shortlist = [jobs[i] for d, i in closeness[:JOINT_SHORTLIST] if d <= VOLUME_SHORTLIST]
    print(f"{kind} joint: {len(jobs)} readings, {len(shortlist)} within ±{VOLUME_SHORTLIST:.0%} of the paper's "
          f"volume", file=search.log, flush=True)
    fits = [search.fit_L(kind, g, s, step) for _, g, s, _ in shortlist]
    return sorted(fits, key=lambda f: f["score"])


def refine(search: Search, kind: str, step: float, fits: list[dict], keep: int = 4) -> list[dict]:
    """κ cut-off x spin step around the best readings, L refitted on a finer grid."""
    out = list(fits)
    for f in fits[:keep]:
        s = dict(f["settings"])
        L0 = s["characteristic_length"] / (25.0 if kind == "type1" else 30.0)
        fine = [round(L0 * x, 4) for x in (0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15)]
        steps = [s["spin_step_deg"] / 2, s["spin_step_deg"]] if s["spin_search"] else [None]
        for cut, spin_step in itertools.product(KAPPA_CUTS, steps):
            t = dict(s, max_condition_number=cut)
            if spin_step is not None:
                t["spin_step_deg"] = spin_step
            out.append(search.fit_L(kind, f["geometry"], t, step, factors=fine))
        if s["tilt_levels"] > 0:  # the neighbouring orientation samplings
            for rings, az in itertools.product(range(max(1, s["tilt_levels"] - 1), s["tilt_levels"] + 2), NEIGHBOUR_AZIMUTHS):
                t = dict(s, tilt_levels=rings, azimuths=az)
                out.append(search.fit_L(kind, f["geometry"], t, step, factors=fine))
        for axis in ("strut_diameter", "cones"):  # the geometry readings that only trim the volume
            for v in GEOMETRY_AXES[kind].get(axis, []):
                if v != f["geometry"][axis]:
                    out.append(search.fit_L(kind, dict(f["geometry"], **{axis: v}), s, step, factors=fine))
    best: dict[str, dict] = {}
    for f in out:  # one entry per reading
        k = key_of(kind, f["geometry"], f["settings"], step)
        best.setdefault(k, f)
    return sorted(best.values(), key=lambda f: f["score"])


def around_best(search: Search, kind: str, step: float, best: dict) -> list[dict]:
    """One choice at a time changed from the best reading (L kept, then L refitted): which single
    choices the fit depends on."""
    s0, g0, rows = best["settings"], best["geometry"], []
    variants: list[tuple[str, str, dict, dict]] = []
    for cone in CONES:
        if cone != s0["cone_deg"]:
            variants.append(("cone", f"cone half-angle {cone:g}°", g0, dict(s0, cone_deg=cone)))
    for o in ORIENTATIONS:
        if o != (s0["tilt_levels"], s0["azimuths"]):
            variants.append(("orientation", f"{o[0]} rings x {o[1]}", g0, dict(s0, **orientation_settings(o))))
    for spin in SPINS:
        if spin_settings(spin) != {k: s0[k] for k in spin_settings(spin)} or (spin is None) != (not s0["spin_search"]):
            label = "no spin" if spin is None else f"spin ±{spin[0]:g}° step {spin[1]:g}°"
            variants.append(("spin", label, g0, dict(s0, **spin_settings(spin))))
    for cut in KAPPA_CUTS:
        if cut != s0["max_condition_number"]:
            variants.append(("kappa cut", f"κ ≤ {cut:g}", g0, dict(s0, max_condition_number=cut)))
    own = 25.0 if kind == "type1" else 30.0
    for L in sorted({own, round(s0["characteristic_length"] * 0.8, 3), round(s0["characteristic_length"] * 1.2, 3)}):
        if L != s0["characteristic_length"]:
            variants.append(("L", f"L = {L:g}", g0, dict(s0, characteristic_length=L)))
    for axis, values in GEOMETRY_AXES[kind].items():
        for v in values:
            if v != g0[axis]:
                variants.append((axis, f"{axis} = {v}", dict(g0, **{axis: v}), s0))
    results = search.run((kind, g, s, step) for _, _, g, s in variants)
    if kind == "type2":  # the Jacobian in the normalised slider parameter s: derived, no evaluation
        r = s_normalised(best["result"])
        worst, diffs = score(kind, r)
        rows.append({"group": "jacobian", "label": "J in normalised s (ds/dx)", "geometry": g0, "settings": s0,
                     "result": r, "score": worst, "diffs": diffs, "refit_score": None, "refit_L": None})
    for (group, label, g, s), r in zip(variants, results):
        worst, diffs = score(kind, r)
        refit = None
        if group != "L":  # the better of the coarse L grid and a fine one around the best reading's L
            fine = [round(s0["characteristic_length"] / own * x, 4) for x in (0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15)]
            refit = min((search.fit_L(kind, g, s, step), search.fit_L(kind, g, s, step, factors=fine)),
                        key=lambda f: f["score"])
        rows.append({"group": group, "label": label, "geometry": g, "settings": s, "result": r, "score": worst,
                     "diffs": diffs, "refit_score": refit["score"] if refit else None,
                     "refit_L": refit["settings"]["characteristic_length"] if refit else None})
    return rows


def common_reading(search: Search, step: float) -> list[dict]:
    """One set of EvaluationSettings for both types, L = each hexapod's own length (the mean
    platform joint radius): the joint grid of both types, scored by the worst of the eight numbers."""
    combos = list(itertools.product(CONES, JOINT_ORIENTATIONS, JOINT_SPINS))
    settings = [dict(SETTING_DEFAULTS, cone_deg=c, **orientation_settings(o), **spin_settings(sp)) for c, o, sp in combos]
    out = []
    for s in settings:
        r1, r2 = search.run([("type1", GEOMETRY_DEFAULTS["type1"], s, step), ("type2", GEOMETRY_DEFAULTS["type2"], s, step)])
        (w1, d1), (w2, d2) = score("type1", r1), score("type2", r2)
        out.append({"settings": s, "score": max(w1, w2), "type1": {"result": r1, "diffs": d1, "score": w1},
                    "type2": {"result": r2, "diffs": d2, "score": w2}})
    out.sort(key=lambda f: f["score"])
    best = out[0]["settings"]
    if best["tilt_levels"] > 0:  # the neighbouring samplings of the best
        for rings, az in itertools.product(range(max(1, best["tilt_levels"] - 1), best["tilt_levels"] + 2), NEIGHBOUR_AZIMUTHS):
            s = dict(best, tilt_levels=rings, azimuths=az)
            if any(f["settings"] == s for f in out):
                continue
            r1, r2 = search.run([("type1", GEOMETRY_DEFAULTS["type1"], s, step), ("type2", GEOMETRY_DEFAULTS["type2"], s, step)])
            (w1, d1), (w2, d2) = score("type1", r1), score("type2", r2)
            out.append({"settings": s, "score": max(w1, w2), "type1": {"result": r1, "diffs": d1, "score": w1},
                        "type2": {"result": r2, "diffs": d2, "score": w2}})
        out.sort(key=lambda f: f["score"])
    return out


def layouts_for(search: "Search", kind: str, step: float) -> list[dict]:
    """Type-2 layouts of the joint grid: every (higher, root, pairing) that has a usable working
    area with the vertical tool axis alone (the least demanding orientation set): some points, mean
    κ below 100. A layout that fails this cannot be rescued by the settings."""
    g0 = GEOMETRY_DEFAULTS[kind]
    if kind == "type1":
        return [g0]
    out = []
    for higher, root, pairing in itertools.product(*(GEOMETRY_AXES[kind][a] for a in ("higher", "root", "pairing"))):
        g = dict(g0, higher=higher, root=root, pairing=pairing)
        r = search.run([(kind, g, dict(SETTING_DEFAULTS, tilt_levels=0, azimuths=1), step)])[0]
        usable = r["points"] > 0 and r["kappa"] < 100
        print(f"{kind} layout {higher}/{root}/{pairing}: {r['points']} points with the vertical axis, "
              f"κ {r['kappa']:.3g} -> {'kept' if usable else 'dropped'}", file=search.log, flush=True)
        if usable:
            out.append(g)
    return out


def _reading_json(kind: str, f: dict) -> dict:
    return {"geometry_reading": f["geometry"], "settings": f["settings"], "score": f["score"],
            "diffs": f["diffs"], "ours": {k: f["result"][k] for k in MEASURES}}


def confirm(search: Search, kind: str, fit: dict, step: float, out: Path) -> dict:
    """The best reading at the paper's step, with its geometry as a preset name or a TOML file."""
    g = fit["geometry"]
    spec = build_spec(kind, g)
    if g == GEOMETRY_DEFAULTS[kind]:
        geometry = TYPES[kind]
    else:
        path = out / f"fit_{kind}.toml"
        save_geometry(spec, path)
        geometry = str(path)
    r = search.run([(kind, g, fit["settings"], step)])[0]
    worst, diffs = score(kind, r)
    return {"geometry": geometry, "geometry_reading": g, "settings": dict(fit["settings"], step=step),
            "ours": {k: r[k] for k in MEASURES}, "paper": PAPER_TABLE[TYPES[kind]], "diffs": diffs, "score": worst,
            "coarse": {"settings": dict(fit["settings"], step=fit["step"]), "ours": {k: fit["result"][k] for k in MEASURES},
                       "score": fit["score"]}}


def run(out: Path, step: float, confirm_step: float, workers: int, cache: Optional[Path], log=sys.stderr) -> dict:
    search = Search(cache, workers, log)
    report: dict[str, Any] = {"machine": machine_description(), "search_step": step, "confirm_step": confirm_step,
                              "space": {"orientations": ORIENTATIONS, "spins": SPINS, "cones": CONES,
                                        "joint_orientations": JOINT_ORIENTATIONS, "joint_spins": JOINT_SPINS,
                                        "neighbour_azimuths": NEIGHBOUR_AZIMUTHS, "kappa_cuts": KAPPA_CUTS,
                                        "L_factors": L_FACTORS, "geometry": GEOMETRY_AXES,
                                        "volume_shortlist": VOLUME_SHORTLIST}}
    report["space"] = json.loads(json.dumps(report["space"]))  # tuples as lists, as fit.json stores them
    t0 = time.perf_counter()
    for kind in TYPES:
        screened = screen(search, kind, step)
        fits = joint(search, kind, step, layouts_for(search, kind, step))
        fits = refine(search, kind, step, fits)
        for f in fits:
            f["step"] = step
        if not fits:
            fits = sorted(screened, key=lambda r: r["score"])
        # The best few (distinct numbers) at the paper's step: the coarse grid moves the volume by a
        # few per cent, so the ranking is decided there.
        distinct, seen = [], set()
        for f in fits:
            numbers = tuple(round(f["result"][k], 9) for k in MEASURES)
            if numbers not in seen:
                seen.add(numbers)
                distinct.append(f)
        top = distinct[:CONFIRM_TOP]
        fine = search.run((kind, f["geometry"], f["settings"], confirm_step) for f in top)
        order = sorted(range(len(top)), key=lambda i: score(kind, fine[i])[0])
        best = dict(top[order[0]], step=step)
        report[kind] = confirm(search, kind, best, confirm_step, out)
        report[kind]["confirmed"] = [
            {"geometry_reading": top[i]["geometry"], "settings": top[i]["settings"], "coarse_score": top[i]["score"],
             "score": score(kind, fine[i])[0], "diffs": score(kind, fine[i])[1]} for i in order]
        report[kind]["screen"] = [dict(_reading_json(kind, r), group=r["group"], label=r["label"]) for r in screened]
        others = [f for f in fits if (f["geometry"], f["settings"]) != (best["geometry"], best["settings"])]
        report[kind]["runners_up"] = [_reading_json(kind, f) for f in others[:10]]
        report[kind]["joint_readings"] = len(fits)
        report[kind]["around_best"] = [
            {"group": r["group"], "label": r["label"], "score": r["score"], "diffs": r["diffs"],
             "refit_score": r["refit_score"], "refit_L": r["refit_L"]}
            for r in around_best(search, kind, step, dict(best, settings={k: v for k, v in best["settings"].items()}))]
    common = common_reading(search, step)
    checks = []
    for f in common[:CONFIRM_TOP]:
        rs = search.run([(kind, GEOMETRY_DEFAULTS[kind], f["settings"], confirm_step) for kind in TYPES])
        checks.append((max(score(k, r)[0] for k, r in zip(TYPES, rs)), f, dict(zip(TYPES, rs))))
    checks.sort(key=lambda x: x[0])
    _, c, confirmed = checks[0]
    report["common"] = {
        "settings": dict(c["settings"], step=confirm_step), "geometry": {k: TYPES[k] for k in TYPES},
        "ours": {k: {m: confirmed[k][m] for m in MEASURES} for k in TYPES},
        "diffs": {k: score(k, confirmed[k])[1] for k in TYPES},
        "score": max(score(k, confirmed[k])[0] for k in TYPES), "coarse_score": c["score"],
        "runners_up": [{"settings": f["settings"], "score": f["score"], "type1": f["type1"]["diffs"],
                        "type2": f["type2"]["diffs"]} for f in common[1:9]],
        "confirmed": [{"settings": f["settings"], "coarse_score": f["score"], "score": w} for w, f, _ in checks]}
    for kind in TYPES:  # the best the project's own cone reading (half-angle 45 deg) reaches
        half = [(k, v) for k, v in search.results.items() if k in search.tried and json.loads(k)[0] == kind
                and json.loads(k)[2].get("cone_deg", 45.0) == 45.0 and json.loads(k)[3] == step]
        report[kind]["half_angle_45"] = {
            "best_score": min(score(kind, v)[0] for _, v in half),
            "best_kappa_diff": min(abs(score(kind, v)[1]["kappa"]) for _, v in half),
            "best_kappa_diff_volume_within_25": min((abs(score(kind, v)[1]["kappa"]) for _, v in half
                                                     if abs(score(kind, v)[1]["volume"]) <= 0.25), default=math.inf),
            "readings": len(half)}
    report["readings_tried"] = len(search.tried)
    #: single-thread wall time of every evaluation of this run (cached ones included, as measured)
    report["evaluation_seconds"] = sum(search.results[k]["seconds"] for k in search.tried)
    report["seconds"] = time.perf_counter() - t0
    return report


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", type=Path, help="output folder (docs/evaluation)")
    parser.add_argument("--step", type=float, default=4.0, help="grid step of the search (default 4)")
    parser.add_argument("--confirm-step", type=float, default=1.0, help="grid step of the confirmation (paper: 1)")
    parser.add_argument("--workers", type=int, default=2, help="processes (default 2, one thread each)")
    parser.add_argument("--cache", type=Path, default=None, help="JSON-lines cache of evaluations (resumable)")
    parser.add_argument("--render-only", action="store_true", help="rewrite fit.md from OUT/fit.json")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    if args.render_only:
        report = json.loads((args.out / "fit.json").read_text())
    else:
        report = run(args.out, args.step, args.confirm_step, args.workers, args.cache)
        (args.out / "fit.json").write_text(json.dumps(report, indent=1, default=str) + "\n")
    from .fidelity_report import render
    (args.out / "fit.md").write_text(render(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
