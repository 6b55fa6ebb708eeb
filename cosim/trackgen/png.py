"""A PNG of a track: road borders, axis, start and direction of travel, and a title with its size [m]."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from cosim.geometry import Track


def track_picture(track: Track, path: Path, title: str = "") -> Path:
    """A PNG of a track: road borders, axis (:func:`cosim.render.draw_track`), start and direction, title."""
    import matplotlib.pyplot as plt

    from cosim.render import draw_track

    fig, ax = plt.subplots(figsize=(6.0, 6.0), dpi=110)
    draw_track(ax, track, color="black")
    _start_arrow(ax, track, "tab:red")
    r_min = 1.0 / float(np.abs(track.curvature).max())
    ax.set_title(title or f"{track.name}: {track.length:.0f} m, {track.lanes} x {track.lane_width:.2f} m, "
                 f"tightest R {r_min:.0f} m", fontsize=9)
    return _save(fig, ax, path)


def loop_picture(track: Track, path: Path, stop_s: tuple[float, ...] = ()) -> Path:
    """A PNG of the loop found on a net: every normal lane of the net in grey, the loop's road
    (:func:`cosim.render.draw_track`), its start and direction, its junction passages' stop lines (``stop_s``,
    arc positions [m] of the signalised ones) as red bars, and a title with its length and tightest radius."""
    import matplotlib.pyplot as plt
    import sumolib

    from cosim.render import draw_track

    net = sumolib.net.readNet(str(track.net_file))
    fig, ax = plt.subplots(figsize=(7.0, 7.0), dpi=110)
    for edge in net.getEdges():
        for lane in edge.getLanes():
            xy = np.asarray(lane.getShape())
            ax.plot(xy[:, 0], xy[:, 1], color="0.8", lw=1.0, zorder=0)
    draw_track(ax, track, color="black")
    _start_arrow(ax, track, "tab:blue")
    for s in stop_s:
        x, y, h = track.pose_at(s)
        half = 0.5 * track.width_at(s)
        nx, ny = -math.sin(h) * half, math.cos(h) * half
        ax.plot([x - nx, x + nx], [y - ny, y + ny], color="tab:red", lw=2.5)
    r_min = 1.0 / float(np.abs(track.curvature).max())
    ax.set_title(f"{track.name}: loop of {len(track.edges)} edges, {track.length:.0f} m, tightest R {r_min:.0f} m, "
                 f"{len(stop_s)} signalised stop lines (red)", fontsize=9)
    ax.set_aspect("equal")
    return _save(fig, ax, path)


def _start_arrow(ax: Any, track: Track, color: str) -> None:
    """A 25 m arrow at the loop's start, in the direction of travel."""
    x0, y0, h0 = track.pose_at(0.0)
    ax.annotate("", xy=(x0 + 25 * math.cos(h0), y0 + 25 * math.sin(h0)), xytext=(x0, y0),
                arrowprops={"arrowstyle": "->", "color": color, "lw": 1.5})


def _save(fig: Any, ax: Any, path: Path) -> Path:
    """Axis labels [m], the figure written to ``path`` and closed."""
    import matplotlib.pyplot as plt

    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
