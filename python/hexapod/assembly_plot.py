"""Drawings of assembly modes: one 3-D view per real forward-kinematics solution (matplotlib, lazy)."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .files import atomic_path


def draw_assembly_modes(platform, poses: Sequence[np.ndarray], path: str, max_plots: int = 40, titles=None) -> str:
    """Saves a PNG grid with a 3-D view of the platform at each pose (base in grey, legs, platform in
    colour) on common axes. Returns the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    poses = list(poses)[:max_plots]
    base = np.asarray(platform.base_anchors)
    plate = np.asarray(platform.platform_anchors_in_tool_frame)
    n = max(1, len(poses))
    cols = min(5, n)
    rows = math.ceil(n / cols)
    fig = plt.figure(figsize=(3.2 * cols, 3.2 * rows))
    # Common limits so that the modes can be compared.
    points = [base] + [plate @ np.asarray(T)[:3, :3].T + np.asarray(T)[:3, 3] for T in poses]
    allp = np.vstack(points)
    centre = 0.5 * (allp.max(axis=0) + allp.min(axis=0))
    half = 0.5 * max(1e-9, float((allp.max(axis=0) - allp.min(axis=0)).max()))
    for k, T in enumerate(poses):
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        T = np.asarray(T)
        top = plate @ T[:3, :3].T + T[:3, 3]
        ring = np.vstack([base, base[:1]])
        ax.plot(ring[:, 0], ring[:, 1], ring[:, 2], color="0.5")
        ring = np.vstack([top, top[:1]])
        ax.plot(ring[:, 0], ring[:, 1], ring[:, 2], color="tab:blue", linewidth=2)
        for i in range(6):
            ax.plot([base[i, 0], top[i, 0]], [base[i, 1], top[i, 1]], [base[i, 2], top[i, 2]], color="tab:orange")
        for axis, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
            axis(c - half, c + half)
        ax.set_title(titles[k] if titles else f"mode {k}", fontsize=9)
        ax.tick_params(labelsize=6)
    if not poses:
        fig.text(0.5, 0.5, "no real solution", ha="center")
    fig.tight_layout()
    with atomic_path(path) as tmp:  # no half-written PNG on Ctrl-C
        fig.savefig(tmp, dpi=90)
    plt.close(fig)
    return path
