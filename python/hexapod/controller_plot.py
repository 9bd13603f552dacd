"""Figures of the controller features (docs/controller.md): the six axis intervals around a pose, and a
move's constraint margins along s with the certified first violation. matplotlib is imported lazily.

Regenerate the docs figure with ``python -m hexapod.controller_plot docs/results/controller/controller.png``."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from . import _core

AXES = ("x", "y", "z", "rx", "ry", "rz")


def draw_axis_limits(ax_translation, ax_rotation, model, T, pivot=None) -> None:
    """Horizontal bars of axis_limits_result (translations in length units, rotations in degrees),
    each end labelled with what stops it."""
    result = _core.axis_limits_result(model, T, pivot)
    if result.status not in (_core.Status.OK, _core.Status.MAX_ITERATIONS):
        raise _core.HexapodError(f"axis limits unavailable at this pose: {result.status}")
    for ax, rows, scale, unit in ((ax_translation, range(3), 1.0, "length"), (ax_rotation, range(3, 6), np.degrees(1.0), "deg")):
        for y, k in enumerate(rows):
            lo, hi = result.limits[k] * scale
            ax.barh(y, hi - lo, left=lo, height=0.5, color="#7aa6c2")
            for end, side, align in ((lo, 0, "right"), (hi, 1, "left")):
                leg = result.leg[k][side]
                label = result.reason[k][side].label.replace("none", "range end")
                ax.annotate(label + (f" {leg}" if leg >= 0 else ""), (end, y), xytext=(3 if side else -3, 0),
                            textcoords="offset points", ha=align, va="center", fontsize=7)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_yticks(range(3), [AXES[k] for k in rows])
        ax.set_xlabel(f"travel from the pose ({unit})")
        span = np.abs(result.limits[list(rows)] * scale).max()
        ax.set_xlim(-1.9 * span, 1.9 * span)


def draw_move_margins(ax, model, T_from, T_to, pivot=None, samples=801) -> None:
    """The smallest margin of each kind along the move (normalised by its value at s = 0 so that they
    share one axis) and the certified first violation."""
    s = np.linspace(0.0, 1.0, samples)
    margins = _core.move_margins(model, T_from, T_to, s, pivot)
    for name, values in margins.items():
        if np.all(np.isinf(values)):
            continue
        ax.plot(s, values / abs(values[0]) if values[0] else values, label=name)
    result = _core.validate_move(model, T_from, T_to, pivot)
    if not result.feasible and not np.isnan(result.first_violation):
        ax.axvline(result.first_violation, color="r", ls="--", lw=1)
        ax.annotate(f"first violation s = {result.first_violation:.6f}\n{result.reason.label}, leg {result.leg}",
                    (result.first_violation, 0.0), xytext=(5, 20), textcoords="offset points", fontsize=7, color="r")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("s along the move")
    ax.set_ylabel("margin / margin at s = 0")
    ax.legend(fontsize=7)


def controller_figure(path: str | Path) -> Path:
    """The docs figure: the 03_validate_move platform (50 deg cones, struts of diameter 2)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    model = _core.StewartPlatform.from_parameters(joint_half_angle=np.radians(50.0), strut_diameter=2.0)
    home = model.home_pose()
    pivot = [0.0, 0.0, 10.0]
    target = _core.pose_from_xyz_rpy([18.0, 6.0, home[2, 3] + 4.0, 0.08, -0.05, 0.3])
    fig = plt.figure(figsize=(11, 4.2))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.0, 1.1])
    ax_t, ax_r, ax_m = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[:, 1])
    draw_axis_limits(ax_t, ax_r, model, home, pivot)
    ax_t.set_title("axis limits at home (pivot 10 above the tool tip)", fontsize=9)
    draw_move_margins(ax_m, model, home, target, pivot)
    ax_m.set_title("margins along a move home -> (18, 6, +4, 4.6 deg, -2.9 deg, 17 deg)", fontsize=9)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


if __name__ == "__main__":  # pragma: no cover
    print(controller_figure(sys.argv[1] if len(sys.argv) > 1 else "docs/results/controller/controller.png"))
