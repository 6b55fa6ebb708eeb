"""Top-down pictures of the track and vehicles (matplotlib, no screen needed)."""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from cosim.collisions import Box  # noqa: E402
from cosim.geometry import Track  # noqa: E402

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from cosim.world import Snapshot


def draw_track(ax: Axes, track: Track, *, color: str = "0.3") -> None:
    """Road borders (solid) and the axis (dashed) of a track on ``ax``, equal aspect."""
    left, right = track.border_polylines()
    for b in (left, right):
        closed = np.vstack([b, b[:1]])
        ax.plot(closed[:, 0], closed[:, 1], color=color, lw=0.8)
    c = np.vstack([track.centre, track.centre[:1]])
    ax.plot(c[:, 0], c[:, 1], color=color, lw=0.5, ls="--")
    ax.set_aspect("equal")


def _box_patch(box: Box, color: str) -> Polygon:
    return Polygon(np.array(box.corners()), closed=True, facecolor=color, edgecolor="k", lw=0.5)


class TopDownRenderer:
    """Draws one snapshot as an RGB array: a 60 m window around the ego over the whole track's borders."""

    def __init__(self, track: Track, size_px: int = 480, window_m: float = 60.0) -> None:
        self.track = track
        self.window = window_m
        dpi = 80
        self.fig, self.ax = plt.subplots(figsize=(size_px / dpi, size_px / dpi), dpi=dpi)
        draw_track(self.ax, track)
        self.ax.set_xticks([])
        self.ax.set_yticks([])
        self._patches: list[Polygon] = []

    def draw(self, snap: Snapshot, ego_length: float, ego_width: float) -> np.ndarray:
        for p in self._patches:
            p.remove()
        self._patches = []
        st, nb = snap.ego, snap.neighbours
        for i in range(len(nb)):
            box = Box(float(nb.x[i]), float(nb.y[i]), float(nb.yaw[i]), float(nb.length[i]), float(nb.width[i]))
            patch = _box_patch(box, "tab:blue")
            self.ax.add_patch(patch)
            self._patches.append(patch)
        ego = Box(st.x, st.y, st.yaw, ego_length, ego_width)
        patch = _box_patch(ego, "tab:red")
        self.ax.add_patch(patch)
        self._patches.append(patch)
        h = self.window / 2
        self.ax.set_xlim(st.x - h, st.x + h)
        self.ax.set_ylim(st.y - h, st.y + h)
        self.ax.set_title(f"t={snap.time:5.1f} s  v={st.speed * 3.6:5.1f} km/h  e={snap.proj.e:+.2f} m", fontsize=8)
        self.fig.canvas.draw()
        # matplotlib.use("Agg") above: the figure's canvas is an Agg canvas
        buf = np.asarray(cast("FigureCanvasAgg", self.fig.canvas).buffer_rgba())
        return np.ascontiguousarray(buf[..., :3])

    def close(self) -> None:
        plt.close(self.fig)

