"""The static forward-kinematics study (paper section V): every formulation x solver on seeded random
poses in the working area, from initial guesses at controlled distances from the truth.

All solving and timing happens in C++ (``ForwardKinematics.solve_batch`` / ``solve_nlopt_batch``, each
solve timed with a steady clock); this module only draws the poses, counts and writes the tables.
A run counts as a success when its status is OK and its pose error (max over |dt|, |log(R R_true^T)|)
is at most ``SUCCESS_ERROR``: converged, and to the true assembly mode. ``other_mode_rate`` counts the
runs that converged (status OK) to another solution of the same lengths.
"""

from __future__ import annotations

import csv
import math
import pathlib
from dataclasses import dataclass
from typing import Dict, List

import numpy as np

from .. import _core
from ..files import atomic_path
from ..presets import preset

SUCCESS_ERROR = 1e-6
#: The ranking lists the combinations with at least this success rate (all distances) fastest first.
RANK_SUCCESS = 0.95

#: Working area per preset: half-width of the translation box and of each angle (rad), around home.
WORKING_AREA: Dict[str, tuple] = {
    "industrial": (0.1, math.radians(15.0)),
    "paper-type1": (10.0, math.radians(15.0)),
}

#: Initial-guess distances: fraction of the translation half-width, rotation angle in degrees.
DISTANCES = (("near", 0.1, 1.5), ("mid", 0.5, 7.5), ("far", 1.0, 15.0), ("very-far", 2.0, 30.0))


@dataclass
class Solver:
    name: str
    formulation: "_core.Formulation"
    algorithm: object  # _core.Algorithm or _core.NloptAlgorithm
    nlopt: bool


def solvers(include_nlopt: bool = True) -> List[Solver]:
    out = []
    for f in _core.Formulation.__members__.values():
        for a in _core.Algorithm.__members__.values():
            out.append(Solver(f"{f} + {a}", f, a, False))
        if include_nlopt and hasattr(_core, "NloptAlgorithm"):
            for a in _core.NloptAlgorithm.__members__.values():
                out.append(Solver(f"{f} + {a}", f, a, True))
    return out


def _model(geometry):
    if not isinstance(geometry, str):
        return geometry, ""
    from ..presets import PRESETS

    if geometry in PRESETS:
        return preset(geometry), geometry
    from ..geometry_io import resolve_geometry

    spec = resolve_geometry(geometry)
    return spec.build(), spec.name


def draw_cases(model, poses: int, seed: int, half_width: float, half_angle: float):
    """Seeded random poses in the working area (in stroke) with their lengths."""
    rng = np.random.default_rng(seed)
    home = _core.xyz_rpy_from_pose(model.home_pose())
    truths, lengths = [], []
    while len(truths) < poses:
        x = home + np.concatenate([rng.uniform(-half_width, half_width, 3), rng.uniform(-half_angle, half_angle, 3)])
        T = _core.pose_from_xyz_rpy(x)
        q = model.inverse_kinematics(T)
        if np.all(q >= model.min_length) and np.all(q <= model.max_length):
            truths.append(T)
            lengths.append(q)
    return np.array(truths), np.array(lengths), rng


def guesses_at(truths: np.ndarray, rng, translation: float, angle_deg: float) -> np.ndarray:
    """Each truth moved by exactly `translation` and rotated by exactly `angle_deg`, random directions."""
    out = []
    for T in truths:
        v = rng.normal(size=3)
        w = rng.normal(size=3)
        twist = np.concatenate([translation * v / np.linalg.norm(v), math.radians(angle_deg) * w / np.linalg.norm(w)])
        out.append(_core.retract(T, twist))
    return np.array(out)


def _pose_error(P: np.ndarray, T: np.ndarray) -> float:
    try:
        return float(np.abs(_core.pose_error(P, T)).max())
    except _core.HexapodError:  # not a rigid pose: a diverged run
        return math.inf


def run_study(
    geometry="industrial",
    poses: int = 200,
    seed: int = 1,
    max_evaluations: int = 20000,
    include_nlopt: bool = True,
    progress=None,
    repeats: int = 3,
) -> List[dict]:
    """Runs the grid. The solves are deterministic; only their times vary, so the whole grid is timed
    `repeats` times, interleaved, and each case keeps its fastest time (the machine is shared: this
    removes preemption from the medians without favouring the combinations that ran first).
    ``geometry``: a preset name, a TOML file or a StewartPlatform (the working area of a preset is
    WORKING_AREA's, otherwise 0.1 length units and 15 degrees around home)."""
    model, name = _model(geometry)
    half_width, half_angle = WORKING_AREA.get(name, (0.1, math.radians(15.0)))
    truths, lengths, rng = draw_cases(model, poses, seed, half_width, half_angle)
    guesses = {name: guesses_at(truths, rng, frac * half_width, deg) for name, frac, deg in DISTANCES}
    fk = _core.ForwardKinematics(model)
    grid = [(solver, distance) for solver in solvers(include_nlopt) if fk.supports(solver.formulation)
            for distance, _, _ in DISTANCES]

    def solve(solver: Solver, distance: str) -> dict:
        options = _core.FkOptions(
            formulation=solver.formulation,
            max_iterations=1000,
            max_evaluations=max_evaluations,
            residual_tolerance=1e-12,
            compute_sigma_min=False,
        )
        if solver.nlopt:
            return _core.solve_nlopt_batch(fk, lengths, guesses[distance], solver.algorithm, options, seed)
        options.algorithm = solver.algorithm
        return fk.solve_batch(lengths, guesses[distance], options, lanes=False)  # per-solve times

    results = []
    for solver, distance in grid:
        results.append(solve(solver, distance))
        if progress:
            progress()
    for _ in range(repeats - 1):
        for k, (solver, distance) in enumerate(grid):
            results[k]["time_ns"] = np.minimum(results[k]["time_ns"], solve(solver, distance)["time_ns"])
            if progress:
                progress()
    rows = []
    for (solver, distance), out in zip(grid, results):
        errors = np.array([_pose_error(P, T) for P, T in zip(out["poses"], truths)])
        ok = (out["status"] == 0) & (errors <= SUCCESS_ERROR)
        rows.append(
            {
                "formulation": str(solver.formulation),
                "algorithm": str(solver.algorithm),
                "real_time": not solver.nlopt,
                "distance": distance,
                "runs": len(truths),
                "success_rate": float(ok.mean()),
                "other_mode_rate": float(((out["status"] == 0) & (errors > SUCCESS_ERROR)).mean()),
                "median_iterations": float(np.median(out["iterations"])),
                "median_evaluations": float(np.median(out["evaluations"])),
                "median_time_us": float(np.median(out["time_ns"]) / 1e3),
                "p99_time_us": float(np.quantile(out["time_ns"], 0.99) / 1e3),
                "median_error": float(np.median(errors[ok])) if ok.any() else float("nan"),
                "max_error": float(errors[ok].max()) if ok.any() else float("nan"),
            }
        )
    return rows


def summary(rows: List[dict]) -> List[dict]:
    """One row per combination over all distances: those with at least RANK_SUCCESS success fastest first,
    then the others by success rate."""
    by: Dict[tuple, List[dict]] = {}
    for r in rows:
        by.setdefault((r["formulation"], r["algorithm"]), []).append(r)
    out = []
    for (f, a), rs in by.items():
        out.append(
            {
                "formulation": f,
                "algorithm": a,
                "real_time": rs[0]["real_time"],
                "success_rate": float(np.mean([r["success_rate"] for r in rs])),
                "other_mode_rate": float(np.mean([r["other_mode_rate"] for r in rs])),
                "median_time_us": float(np.median([r["median_time_us"] for r in rs])),
                "median_evaluations": float(np.median([r["median_evaluations"] for r in rs])),
                "max_error": float(np.nanmax([r["max_error"] for r in rs])) if any(
                    not math.isnan(r["max_error"]) for r in rs) else float("nan"),
            }
        )
    out.sort(key=lambda r: (r["success_rate"] < RANK_SUCCESS, r["median_time_us"] if r["success_rate"] >= RANK_SUCCESS
                            else -r["success_rate"]))
    return out


def _cell(v):
    from .report import format_number

    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return format_number(v)
    return v


def _table(report, rows: List[dict], caption: str = "") -> None:
    keys = list(rows[0].keys())
    report.table(keys, [[_cell(r[k]) for k in keys] for r in rows], caption, show=10)  # the rest folded


def write_outputs(rows: List[dict], out_dir: pathlib.Path, title: str, command: str, plot: bool = True) -> List[pathlib.Path]:
    """fk_study.csv, fk_study.md + fk_study.html (shared Report), fk_study.png."""
    from .report import Report

    report = Report(out_dir, title)
    csv_path = report.out_dir / "fk_study.csv"
    with atomic_path(csv_path) as tmp, tmp.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    best = summary(rows)
    report.paragraph(f"Regenerate with `{command}`.")
    report.paragraph(
        f"Success = status OK and pose error <= {SUCCESS_ERROR:g}; other_mode = status OK at another solution of "
        "the same lengths (another assembly mode); times are per solve, measured in C++ (each case's fastest of "
        "`repeats` interleaved runs; medians and p99 over the cases)."
    )
    report.heading("Ranking (all distances)")
    report.paragraph(f"Combinations with success rate >= {RANK_SUCCESS:.0%} over all four distances, fastest "
                     "first; then the others, most successful first.")
    _table(report, best)
    paths = [csv_path]
    if plot:
        png = plot_study(rows, best, report.figure_path("fk_study.png"), title)
        report.figure(png, "Success rate and median time per solve, per initial-guess distance")
        paths.append(png)
    report.heading("Per initial-guess distance")
    _table(report, rows)
    paths.extend(report.write("fk_study"))
    return paths


def plot_study(rows: List[dict], best: List[dict], path: pathlib.Path, title: str) -> pathlib.Path:
    """Success rate and median time per solve of every combination (one row each, in ranking
    order, labels horizontal) for each initial-guess distance."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [f"{r['formulation']} + {r['algorithm']}" for r in best]
    y = np.arange(len(names))
    height = 0.8 / len(DISTANCES)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 1.2 + 0.36 * len(names)), sharey=True,
                                   gridspec_kw={"width_ratios": [1, 1.2]})
    for k, (distance, _, _) in enumerate(DISTANCES):
        lookup = {(r["formulation"], r["algorithm"]): r for r in rows if r["distance"] == distance}
        rates = [lookup[(b["formulation"], b["algorithm"])]["success_rate"] for b in best]
        times = [lookup[(b["formulation"], b["algorithm"])]["median_time_us"] for b in best]
        offset = (k - (len(DISTANCES) - 1) / 2) * height
        ax1.barh(y + offset, rates, height, label=distance)
        ax2.barh(y + offset, times, height, label=distance)
    ax1.set_yticks(y)
    ax1.set_yticklabels(names, fontsize=9)
    ax1.invert_yaxis()  # the best combination at the top
    ax1.set_xlim(0, 1)
    ax1.set_xlabel("success rate")
    ax2.set_xscale("log")
    ax2.set_xlabel("median time per solve [µs]")
    for ax in (ax1, ax2):
        ax.grid(True, axis="x", alpha=0.3)
    ax2.legend(title="initial guess", fontsize=8, loc="lower right")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    with atomic_path(path) as tmp:  # no half-written PNG on Ctrl-C
        fig.savefig(tmp, dpi=100)
    plt.close(fig)
    return path
