"""Figures of a design run (matplotlib, imported lazily): the objective history, the Pareto front
of two measures, and the best design drawn next to the start."""
from __future__ import annotations

import math
from pathlib import Path
from typing import List, Optional

import numpy as np

__all__ = ["plot_history", "plot_pareto", "plot_designs", "plot_all"]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_history(result, path) -> str:
    """Objective value of every evaluation in answer order, feasible ones filled, and the best so far."""
    plt = _plt()
    objective = result.problem.objectives[0]
    fig, ax = plt.subplots(figsize=(7, 4), constrained_layout=True)
    xs, ys, feasible = [], [], []
    for r in result.records:
        v = (r.get("values") or {}).get(objective.measure)
        if v is not None and math.isfinite(v):
            xs.append(r["index"]), ys.append(v), feasible.append(bool(r.get("feasible")))
    xs, ys, feasible = np.array(xs), np.array(ys), np.array(feasible, dtype=bool)
    if xs.size:
        ax.scatter(xs[feasible], ys[feasible], s=10, label="feasible")
        ax.scatter(xs[~feasible], ys[~feasible], s=10, facecolors="none", edgecolors="tab:red", label="infeasible")
        best, line = None, []
        for x, y, f in zip(xs, ys, feasible):
            if f and (best is None or objective.better(y, best)):
                best = y
            line.append(np.nan if best is None else best)
        ax.step(xs, line, where="post", color="black", label="best feasible so far")
    if result.start_value is not None and not isinstance(result.start_value, list):
        ax.axhline(result.start_value, color="0.5", linestyle="--", label="start design")
    ax.set_xlabel("evaluation")
    ax.set_ylabel(f"{objective.measure} ({objective.sense})")
    ax.set_title(f"{result.kind} ({result.algorithm}): {len(result.records)} evaluations")
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)


def plot_pareto(result, path, x: Optional[str] = None, y: Optional[str] = None, y_limit: Optional[float] = None) -> str:
    """Every evaluated design in the plane of two measures (default: the first two objectives, or
    the objective and the first constraint), the non-dominated ones joined; ``y_limit`` draws a
    constraint's limit."""
    plt = _plt()
    names = [o.measure for o in result.problem.objectives] + [c.measure for c in result.problem.constraints]
    x = x or names[0]
    y = y or (names[1] if len(names) > 1 else names[0])
    senses = {o.measure: o.sense for o in result.problem.objectives}
    from .objectives import MEASURES

    sense = lambda n: senses.get(n, MEASURES.get(n, "min"))  # noqa: E731
    pts = []
    for r in result.records:
        v = r.get("values") or {}
        if r.get("status") == "ok" and v.get(x) is not None and v.get(y) is not None:
            pts.append((v[x], v[y], bool(r.get("feasible")), r.get("role") == "start"))
    fig, ax = plt.subplots(figsize=(6.5, 4.8), constrained_layout=True)
    if pts:
        a = np.array([(p[0], p[1]) for p in pts])
        f = np.array([p[2] for p in pts])
        ax.scatter(a[:, 0], a[:, 1], s=9, c=np.where(f, "tab:blue", "0.7"), label="evaluated")
        score = np.column_stack([a[:, 0] * (1 if sense(x) == "min" else -1), a[:, 1] * (1 if sense(y) == "min" else -1)])
        front = [i for i in range(len(a))
                 if not np.any(np.all(score <= score[i], axis=1) & np.any(score < score[i], axis=1))]
        front = sorted(set(front), key=lambda i: a[i, 0])
        ax.plot(a[front, 0], a[front, 1], "o-", color="tab:orange", markersize=4, label=f"non-dominated ({len(front)})")
        for values, set_scale in ((a[:, 0], ax.set_xscale), (a[:, 1], ax.set_yscale)):
            if values.min() > 0 and values.max() / values.min() > 20:  # e.g. kappa of near-singular designs
                set_scale("log")
        s = [p for p in pts if p[3]]
        if s:
            ax.scatter([s[0][0]], [s[0][1]], marker="*", s=160, color="black", label="start design", zorder=5)
        if result.best is not None:
            bv = result.best["values"]
            ax.scatter([bv[x]], [bv[y]], marker="P", s=120, color="tab:green", label="best", zorder=5)
    if y_limit is not None:
        ax.axhline(y_limit, color="tab:red", linestyle=":", label=f"{y} limit {y_limit:.4g}")
    ax.set_xlabel(f"{x} ({sense(x)})")
    ax.set_ylabel(f"{y} ({sense(y)})")
    ax.set_title(f"{x} vs {y}: {len(pts)} designs")
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)


def _draw(ax, model, title: str, view: str) -> None:
    T = np.asarray(model.home_pose())
    plate = np.asarray(model.platform_anchors_in_tool_frame) @ T[:3, :3].T + T[:3, 3]
    if hasattr(model, "base_anchors"):
        base = np.asarray(model.base_anchors)
        rails = None
    else:  # guideway: the legs start at the sliders' home positions, rails drawn in grey
        start, end = np.asarray(model.guide_start), np.asarray(model.guide_end)
        s = np.asarray(model.inverse_kinematics(T), dtype=float)
        base = start + s[:, None] * (end - start)
        rails = (start, end)
    i, j = (0, 1) if view == "top" else (0, 2)
    ring = lambda p: np.vstack([p, p[:1]])  # noqa: E731
    ax.plot(*ring(base)[:, [i, j]].T, color="0.4")
    ax.plot(*ring(plate)[:, [i, j]].T, color="tab:blue", linewidth=2)
    if rails is not None:
        for a, b in zip(*rails):
            ax.plot([a[i], b[i]], [a[j], b[j]], color="0.75", linewidth=3)
    for k in range(6):
        ax.plot([base[k, i], plate[k, i]], [base[k, j], plate[k, j]], color="tab:orange")
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x")
    ax.set_ylabel("y" if view == "top" else "z")


def plot_designs(result, path) -> str:
    """The start and the best design at their home poses, top and side views."""
    plt = _plt()
    family = result.problem.family
    designs = [("start", result.start)] + ([("best", result.best)] if result.best is not None else [])
    fig, axes = plt.subplots(2, len(designs), figsize=(4.6 * len(designs), 8), constrained_layout=True, squeeze=False)
    names = [o.measure for o in result.problem.objectives]
    for col, (label, record) in enumerate(designs):
        model = family.build(record["x"])
        v = record.get("values") or {}
        text = ", ".join(f"{n} {v.get(n):.4g}" for n in names if v.get(n) is not None)
        _draw(axes[0, col], model, f"{label}: {text}", "top")
        _draw(axes[1, col], model, f"{label} (side)", "side")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return str(path)


def plot_all(result, out) -> List[str]:
    """history.png, designs.png and (two or more measures) pareto.png in ``out``."""
    out = Path(out)
    paths = [plot_history(result, out / "history.png"), plot_designs(result, out / "designs.png")]
    if len(result.problem.measures) > 1:
        paths.append(plot_pareto(result, out / "pareto.png"))
    return paths
