"""The paper's dynamic simulation (PAPER.md 3.4-3.5): true pose -> IK lengths -> tracker -> error.

The loop runs in C++ (``simulate_tracking``); this module chooses the variants, condenses the runs
into the paper's form (worst absolute error in each 100-ms window, angles in degrees), writes
tables and draws the plots (matplotlib imported lazily).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Union

import numpy as np

from ..files import atomic_path, write_text

from .._core import (
    HexapodError,
    Predictor,
    StewartPlatform,
    TrackerOptions,
    TrackStatus,
    division_point_hexapod,
    sample_paper_trajectory,
    simulate_tracking,
)

MAX_TRAJECTORY_SAMPLES = 10_000_000  # kMaxTrajectorySamples (tracking/trajectory.hpp)
COORDINATES = ("x", "y", "z", "alpha", "beta", "gamma")
STATUS_NAMES = {int(s.value): s.name.lower() for s in TrackStatus.__members__.values()}


@dataclass(frozen=True)
class Variant:
    """One tracker configuration of the study."""

    name: str
    predictor: Predictor
    guard: bool
    latch: bool = True

    def options(self) -> TrackerOptions:
        o = TrackerOptions()
        o.predictor = self.predictor
        o.guard_branch = self.guard
        o.latch_branch_jump = self.latch
        return o


PREDICTORS = (Predictor.PREVIOUS, Predictor.LINEAR, Predictor.SKIP, Predictor.MIDPOINT, Predictor.QUADRATIC)
PREDICTOR_LABEL = {
    Predictor.PREVIOUS: "previous (naive)",
    Predictor.LINEAR: "eq. 22 linear",
    Predictor.SKIP: "eq. 23 skip",
    Predictor.MIDPOINT: "eq. 24 midpoint (reconstr.)",
    Predictor.QUADRATIC: "quadratic (ours)",
}


def default_variants() -> List[Variant]:
    """The naive start without and with the latch, each predictor with the monitor only, and each
    predictor with the branch guard."""
    variants = [Variant("previous, monitor only, no latch", Predictor.PREVIOUS, guard=False, latch=False)]
    variants += [Variant(f"{PREDICTOR_LABEL[p]}, monitor only", p, guard=False) for p in PREDICTORS]
    variants += [Variant(f"{PREDICTOR_LABEL[p]}, guarded", p, guard=True) for p in PREDICTORS]
    return variants


Trajectory = Union[str, np.ndarray, Callable[[float], np.ndarray]]


def trajectory_poses(trajectory: Trajectory, period: float = 1e-3, duration: float = 4.0) -> np.ndarray:
    """(N, 4, 4) true poses: 'A' / 'B' (eqs. 20-21), an array of poses, or a callable t -> 4x4."""
    if isinstance(trajectory, str):
        return sample_paper_trajectory(trajectory, period, duration)
    if callable(trajectory):
        if not (math.isfinite(period) and period > 0 and math.isfinite(duration) and duration >= 0):
            raise HexapodError(f"period must be finite and > 0 and duration finite and >= 0 "
                               f"(got period = {period!r}, duration = {duration!r})")
        n = int(round(duration / period)) + 1
        if n > MAX_TRAJECTORY_SAMPLES:  # the C++ sampler's limit (kMaxTrajectorySamples)
            raise HexapodError(f"duration / period gives {n} samples, more than the largest accepted "
                               f"{MAX_TRAJECTORY_SAMPLES}")
        return np.stack([np.asarray(trajectory(k * period), dtype=float) for k in range(n)])
    return np.asarray(trajectory, dtype=float)


def window_max(error: np.ndarray, window: int = 100) -> np.ndarray:
    """Worst absolute error of each coordinate in consecutive windows of `window` cycles."""
    n = (len(error) // window) * window
    return np.abs(error[:n]).reshape(-1, window, error.shape[1]).max(axis=1)


def flagged_ranges(run: Dict, period: float) -> List[str]:
    """Runs of consecutive non-ok cycles with the same status, as 't0-t1 s: status (n)'."""
    status = run["status"]
    time = run["time"]
    out = []
    k = 0
    while k < len(status):
        if status[k] == 0:
            k += 1
            continue
        j = k
        while j + 1 < len(status) and status[j + 1] == status[k]:
            j += 1
        out.append(f"{time[k]:.3f}-{time[j]:.3f} s: {STATUS_NAMES[int(status[k])]} ({j - k + 1})")
        k = j + 1
    return out


def run_study(
    trajectory: Trajectory,
    platform: Optional[StewartPlatform] = None,
    variants: Optional[Sequence[Variant]] = None,
    period: float = 1e-3,
    duration: float = 4.0,
    progress: Optional[Callable[[], None]] = None,
) -> List[Dict]:
    """Runs every variant along the trajectory (``progress()`` after each); each result is
    simulate_tracking's dict plus 'variant', 'window_max' and 'flagged_ranges'."""
    platform = platform or division_point_hexapod()
    poses = trajectory_poses(trajectory, period, duration)
    results = []
    for v in variants or default_variants():
        run = simulate_tracking(platform, poses, period, v.options())
        run["variant"] = v
        run["window_max"] = window_max(run["error"], max(1, int(round(0.1 / period))))
        run["flagged_ranges"] = flagged_ranges(run, period)
        run["stayed_on_branch"] = run["wrong"] == 0
        results.append(run)
        if progress:
            progress()
    return results


def table(results: List[Dict], title: str) -> str:
    """Markdown table: one row per variant."""
    lines = [
        f"### {title}",
        "",
        "| variant | stayed on true branch | max error | cycles error > 1e-6 | silent wrong (error > 1e-6, ok) "
        "| flagged cycles | worst Newton iterations / cycle |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in results:
        lines.append(
            f"| {r['variant'].name} | {'yes' if r['stayed_on_branch'] else 'NO'} | {r['max_error']:.2e} | {r['wrong']} "
            f"| {r['silent_wrong']} | {r['flagged']} | {r['max_iterations']} |"
        )
    return "\n".join(lines) + "\n"


def flagged_table(results: List[Dict], title: str, limit: int = 12) -> str:
    """Every flagged cycle of each variant, as runs of equal status."""
    lines = [f"### {title}", ""]
    for r in results:
        ranges = r["flagged_ranges"]
        shown = ranges if len(ranges) <= limit else ranges[:limit] + [f"... {len(ranges) - limit} more runs"]
        lines.append(f"- **{r['variant'].name}**: " + ("; ".join(shown) if shown else "none"))
    return "\n".join(lines) + "\n"


def plot_errors(result: Dict, path: Path, title: str) -> None:
    """The paper's form: worst absolute error per 100-ms window, positions and angles (deg) in
    separate log-scale panels."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    w = result["window_max"]
    t = 0.1 * (np.arange(len(w)) + 1)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharex=True)
    floor = 1e-17
    for i, name in enumerate(COORDINATES):
        ax = axes[0 if i < 3 else 1]
        ax.semilogy(t, np.maximum(w[:, i], floor), marker="o", markersize=3, label=name)
    for ax, label in zip(axes, ("position error [length unit]", "angle error [deg]")):
        ax.set_xlabel("t [s] (end of 100-ms window)")
        ax.set_ylabel(label)
        ax.axhline(1e-12, color="grey", lw=0.6, ls=":")
        ax.axhline(1e-6, color="red", lw=0.6, ls="--")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7)
    flagged = result["time"][result["status"] != 0]
    if len(flagged):
        for ax in axes:
            ax.plot(flagged, np.full(len(flagged), floor * 10), "|", color="black", ms=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    with atomic_path(path) as tmp:  # no half-written PNG on Ctrl-C
        fig.savefig(tmp, dpi=90)
    plt.close(fig)


def slug(text: str) -> str:
    """'eq. 24 midpoint (reconstr.), guarded' -> 'eq_24_midpoint_reconstr_guarded'."""
    return re.sub(r"[^0-9a-z]+", "_", text.lower()).strip("_")


def write_report(out: Path, trajectories: Sequence[str] = ("A", "B"), plots: bool = True,
                 period: float = 1e-3, duration: float = 4.0, progress: Optional[Callable[[], None]] = None) -> str:
    """Runs the study, writes docs-ready tables (results.md) and PNGs into `out`; returns the markdown.
    ``progress()`` is called after each variant's run and after each plot (len(default_variants()) per
    trajectory, twice that with plots)."""
    out.mkdir(parents=True, exist_ok=True)
    parts = []
    for name in trajectories:
        results = run_study(name, period=period, duration=duration, progress=progress)
        parts.append(table(results, f"Movement {name}"))
        if name != "A" or any(r["flagged"] for r in results):
            parts.append(flagged_table(results, f"Movement {name}: flagged cycles"))
        if plots:
            for r in results:
                file = f"{name}_{slug(r['variant'].name)}.png"
                plot_errors(r, out / file, f"movement {name}: {r['variant'].name}")
                if progress:
                    progress()
    text = "\n".join(parts)
    write_text(out / "results.md", text)
    return text
