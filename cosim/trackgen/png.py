"""A PNG of a track: road borders, axis, start and direction of travel, and a title with its size [m]."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from cosim.geometry import Track


def track_picture(track: Track, path: Path, title: str = "") -> Path:
    """A PNG of a track: road borders, axis (:func:`cosim.render.draw_track`), start and direction, title."""
    import matplotlib.pyplot as plt

    from cosim.render import draw_track

    fig, ax = plt.subplots(figsize=(6.0, 6.0), dpi=110)
    draw_track(ax, track, color="black")
    x0, y0, h0 = track.pose_at(0.0)
    ax.annotate("", xy=(x0 + 25 * math.cos(h0), y0 + 25 * math.sin(h0)), xytext=(x0, y0),
                arrowprops={"arrowstyle": "->", "color": "tab:red", "lw": 1.5})
    r_min = 1.0 / float(np.abs(track.curvature).max())
    ax.set_title(title or f"{track.name}: {track.length:.0f} m, {track.lanes} x {track.lane_width:.2f} m, "
                 f"tightest R {r_min:.0f} m", fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
