"""The road borders and the TORCS-style range finders cast against them.

Units: metres, degrees for the sensor layout. The borders are the polylines ``e = +-width_at(s)/2`` of the
track frame (:mod:`cosim.geometry.frame`), simplified (Douglas-Peucker, ``BORDER_TOLERANCE_M``) into
segments at most ``BORDER_MAX_SEGMENT_M`` long, sorted by arc length so that a ray is tested only against
the segments near the car. Ray angles are clockwise from the heading (TORCS: -90 = left, +90 = right).
"""

from __future__ import annotations

import bisect
import math
from functools import lru_cache

import numpy as np

from cosim.geometry.frame import TrackFrame
from cosim.geometry.polyline import _simplify

try:  # the compiled inner loop of the range finders (cosim/_rays.c, built by pip install); numpy otherwise
    import cosim._rays as _rays
except ImportError:  # pragma: no cover - a source tree without the built extension
    _rays = None  # type: ignore[assignment]

BORDER_TOLERANCE_M = 0.03
BORDER_MAX_SEGMENT_M = 20.0
_SENTINEL_SIDE = np.array((-1.0, 1.0))
_SENTINEL_SIDE.setflags(write=False)


@lru_cache(maxsize=64)
def _ray_angles(angles_deg: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Per sensor layout (cached): i * the ray angles [rad] (clockwise from the heading) twice over, and
    the phases (i, ..., i, 1, ..., 1) that turn ``conj(rot)`` into the rows (sin, cos) and (cos, -sin)."""
    a = np.radians(np.asarray(angles_deg, dtype=float))
    n = len(a)
    ia = 1j * np.concatenate((a, a))
    phase = np.concatenate((np.full(n, 1j), np.ones(n, dtype=complex)))
    ia.setflags(write=False)
    phase.setflags(write=False)
    return ia, phase


@lru_cache(maxsize=64)
def _ray_radians(angles_deg: tuple[float, ...]) -> np.ndarray:
    """The ray angles [rad] of a sensor layout (cached), for the compiled range finders."""
    a = np.radians(np.asarray(angles_deg, dtype=float))
    a.setflags(write=False)
    return a


@lru_cache(maxsize=256)
def _row_starts(n: int, w: int) -> np.ndarray:
    """Flat index of the first column of each of n rows of width w."""
    out = np.arange(n) * w
    out.setflags(write=False)
    return out


class RangeFinders(TrackFrame):
    """The border part of :class:`cosim.geometry.Track`: border polylines and range finders.

    Set up by :meth:`_build_borders` once the frame is.
    """

    def _build_borders(self) -> None:
        """Border polylines at e = +-width_at(s)/2 and the simplified, s-sorted segment table for range finders."""
        half = 0.5 * self.node_width[:, None]
        left = self.centre + half * self._normal
        right = self.centre - half * self._normal
        left.setflags(write=False)
        right.setflags(write=False)
        self._left, self._right = left, right
        max_gap = max(2, round(BORDER_MAX_SEGMENT_M * self._n / self.length))
        # per border: the kept vertices of the closed chain twice over (arc length of each segment start, +
        # length on the second lap), so that any window of segments along s is one contiguous slice
        chains = []
        for border in (left, right):
            closed = np.vstack((border, border[:1]))
            idx = _simplify(closed, BORDER_TOLERANCE_M, max_gap)
            verts = closed[idx[:-1]]
            s0 = [float(self.s_nodes[i]) for i in idx[:-1]]
            chains.append((np.vstack((verts, verts, verts[:1])), s0 + [s + self.length for s in s0]))
        (self._bl_xy, self._bl_s), (self._br_xy, self._br_s) = chains
        self._bl_xy.setflags(write=False)
        self._br_xy.setflags(write=False)
        self._border_windows: dict[tuple[int, int, int, int], np.ndarray] = {}

    def border_polylines(self) -> tuple[np.ndarray, np.ndarray]:
        """(left, right) road borders, each (N,2) [m], closed (first vertex not repeated)."""
        return self._left, self._right

    def _border_window(self, key: tuple[int, int, int, int]) -> np.ndarray:
        """The border vertices of a window as complex numbers x + iy [m], cached per window.

        ``key`` = (first, end) segment index on the doubled left chain, then on the right chain. Layout: two
        placeholders (the per-ray sentinel segment, overwritten in ray space), a NaN, the left vertices, NaN,
        the right vertices, NaN. A NaN vertex makes no segment with its neighbours, so the chains, the
        sentinel and consecutive rays (rows, once flattened) never pair up.
        """
        win = self._border_windows.get(key)
        if win is None:
            a0, a1, b0, b1 = key
            gap = np.full((1, 2), np.nan)
            xy = np.vstack((np.zeros((2, 2)), gap, self._bl_xy[a0:a1 + 1], gap, self._br_xy[b0:b1 + 1], gap))
            win = xy[:, 0] + 1j * xy[:, 1]
            win.setflags(write=False)
            if len(self._border_windows) >= 4096:
                self._border_windows.clear()
            self._border_windows[key] = win
        return win

    def range_finders(self, x: float, y: float, yaw: float, angles_deg: tuple[float, ...] | list[float],
                      max_range: float = 200.0, s_hint: float | None = None) -> np.ndarray:
        """Distances [m] from (x, y) to the road borders along ``yaw - radians(angle)`` for each angle.

        Angles are clockwise from the heading (TORCS: -90 = left, +90 = right). A ray that meets no border
        within ``max_range`` reads ``max_range``. Off the road (|e| > width_at(s)/2) every entry is -1, as TORCS.
        Only border segments within about [s - 40, s + max_range + 20] m of arc length are tested.
        """
        ia, phase = _ray_angles(tuple(angles_deg))
        n = len(ia) // 2
        _, _, e, s = self._frame(x, y, s_hint)
        if abs(e) > 0.5 * self.width_at(s):
            return np.full(n, -1.0)
        span = max_range + 2.0 * BORDER_MAX_SEGMENT_M + 20.0
        if span >= self.length:
            key = (0, len(self._bl_s) // 2, 0, len(self._br_s) // 2)
        else:
            s_lo = (s - 2.0 * BORDER_MAX_SEGMENT_M) % self.length
            s_hi = s_lo + span
            key = (bisect.bisect_left(self._bl_s, s_lo), bisect.bisect_right(self._bl_s, s_hi),
                   bisect.bisect_left(self._br_s, s_lo), bisect.bisect_right(self._br_s, s_hi))
        # rot_k = exp(i (angle_k - yaw)) turns vertex q (relative to the car) into ray k's frame (ray = +x):
        # side[k, v] = Im(rot_k q_v) = cos qy + sin qx is its offset from the ray line (+ = left) and
        # along[k, v] = Re(rot_k q_v) = cos qx - sin qy its distance along the ray; one (2n, 2) @ (2, W) product
        regular = 0.0 < max_range < math.inf
        if _rays is not None and regular:  # the same arithmetic per segment, compiled (agrees to 1e-9 m)
            return np.array(_rays.cast(self._border_window(key), x, y, yaw, _ray_radians(tuple(angles_deg)),
                                       max_range))
        basis = (np.exp(complex(0.0, yaw) - ia) * phase).view(np.float64).reshape(2 * n, 2)
        q = (self._border_window(key) - complex(x, y)).view(np.float64).reshape(-1, 2).T
        ray = basis @ q
        # segment (max_range, -1) -> (max_range, +1) in every ray's frame: each ray hits it at max_range
        ray[:n, :2] = _SENTINEL_SIDE
        ray[n:, :2] = max_range if regular else 0.0
        w = ray.shape[1]
        side = ray[:n].ravel()
        along = ray[n:].ravel()
        i = (side[:-1] * side[1:] <= 0.0).nonzero()[0]  # segment ends on both sides of the ray line
        j = i + 1
        sa = side[i]
        ra = along[i]
        den = side[j] - sa
        if np.count_nonzero(den) < len(den):  # a segment lying on the ray line: ignored (its neighbours are hit)
            den[den == 0.0] = np.nan
        r = ra - sa * (along[j] - ra) / den
        if not regular:  # zero, negative, infinite or NaN range: reduce as the plain definition does
            ok = r > 0.0
            out = np.full(n, max_range)
            np.minimum.at(out, i[ok] // w, r[ok])
            return np.minimum(out, max_range)
        r[r <= 0.0] = np.nan  # behind the car
        # i is sorted by ray; each ray's run starts at its sentinel (r = max_range); fmin skips the NaNs
        return np.fmin.reduceat(r, i.searchsorted(_row_starts(n, w)))
