"""The curvilinear frame of a closed road axis: resampling, heading and curvature, projection, poses along s.

Units: metres, radians. Yaw/heading use the math convention (0 = +x axis, counter-clockwise positive).
Arc length ``s`` runs along the axis in the driving direction, in ``[0, length)``; the lateral offset ``e``
is positive to the LEFT of the axis (TORCS ``trackPos = e / (width / 2)``).

The axis is a closed polyline resampled to ~1 m. Between two vertices the frame uses the *linearly
interpolated vertex normals* ``N(t) = (1 - t) N_i + t N_{i+1}``, so a point is written
``p = a_i + t (b_i - a_i) + e N(t)``.  That frame covers the road without gaps or overlaps (for
``|e| < 1/|curvature|``), makes ``s``, ``e`` and the heading continuous, and makes ``pose_at`` and
``project`` exact inverses. The road width ``width_at(s)`` [m] is interpolated along s the same way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, cast

import numpy as np

from cosim.geometry.polyline import _polyline_length
from cosim.records import constructor

try:  # the compiled projection walk (cosim/_step.c); the Python walk otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source tree without the built extension
    _step = None  # type: ignore[assignment]

TWO_PI = 2.0 * math.pi
RESAMPLE_SPACING_M = 1.0
CURVATURE_SMOOTHING_M = 6.0
_WALK_LIMIT = 48


def wrap_angle(a: float) -> float:
    """Wrap an angle [rad] to [-pi, pi)."""
    return (a + math.pi) % TWO_PI - math.pi


@dataclass(frozen=True, slots=True)
class Projection:
    """A point expressed in the track frame.

    s [m] arc length in [0, length); e [m] lateral offset (+ left); heading_error [rad] = track heading - yaw
    wrapped to [-pi, pi) (TORCS ``angle``); curvature [1/m] of the axis at s (+ = turning left);
    segment = index of the axis polyline segment (use it as the next ``s_hint`` source if you like).
    """

    s: float
    e: float
    heading_error: float
    curvature: float
    segment: int


_new_projection = constructor(Projection)  # Projection(...), faster (cosim.records)


def resample_axis(axis: np.ndarray, width: float,
                  widths: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, float]:
    """(centre (n,2) [m], road width at each vertex (n,) [m], raw loop length [m]) of a raw closed axis.

    The axis (first vertex not repeated) is resampled evenly to about ``RESAMPLE_SPACING_M``; ``widths``
    (the road width at each raw vertex, None: ``width`` everywhere) is interpolated along it.
    """
    raw = np.asarray(axis, dtype=float)
    closed = np.vstack((raw, raw[:1]))
    c = _polyline_length(closed)
    raw_len = float(c[-1])
    n = max(8, round(raw_len / RESAMPLE_SPACING_M))
    t = np.arange(n) * (raw_len / n)
    centre = np.column_stack((np.interp(t, c, closed[:, 0]), np.interp(t, c, closed[:, 1])))
    if widths is None:
        node_width = np.full(n, float(width))
    else:
        w_raw = np.asarray(widths, dtype=float)
        node_width = np.interp(t, c, np.concatenate((w_raw, w_raw[:1])))
    return centre, node_width, raw_len


class FrameArrays(NamedTuple):
    """Per-vertex arrays of a resampled closed axis (see :func:`frame_arrays`)."""

    s_nodes: np.ndarray  # arc length of each vertex [m]
    seg: np.ndarray  # segment vectors b_i - a_i (n,2) [m]
    seg_len: np.ndarray  # segment lengths [m]
    length: float  # loop length [m]
    heading: np.ndarray  # vertex headings [rad]
    curvature: np.ndarray  # smoothed vertex curvature [1/m]
    normal: np.ndarray  # unit left normals N_i (n,2)
    dnormal: np.ndarray  # N_{i+1} - N_i (n,2)
    dheading: np.ndarray  # heading change over each segment, wrapped [rad]


def frame_arrays(centre: np.ndarray) -> FrameArrays:
    """Arc lengths, headings (the mean of the two adjacent segment directions), curvature and normals."""
    seg = np.roll(centre, -1, axis=0) - centre
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    s_nodes = np.concatenate(([0.0], np.cumsum(seg_len)[:-1]))
    length = float(seg_len.sum())
    theta = np.arctan2(seg[:, 1], seg[:, 0])
    turn = (theta - np.roll(theta, 1) + math.pi) % TWO_PI - math.pi  # turn at vertex i
    heading = np.roll(theta, 1) + 0.5 * turn
    heading = (heading + math.pi) % TWO_PI - math.pi
    kappa = _curvature(heading, turn, seg_len, length)
    normal = np.column_stack((-np.sin(heading), np.cos(heading)))
    dnormal = np.roll(normal, -1, axis=0) - normal
    dheading = (np.roll(heading, -1) - heading + math.pi) % TWO_PI - math.pi
    return FrameArrays(s_nodes, seg, seg_len, length, heading, kappa, normal, dnormal, dheading)


def _curvature(heading: np.ndarray, turn: np.ndarray, seg_len: np.ndarray, length: float) -> np.ndarray:
    """Vertex curvature [1/m] from the heading change over +-k vertices, k spanning about
    ``CURVATURE_SMOOTHING_M`` of arc length (robust to the source polyline's spacing), then a 3-vertex mean."""
    n = len(heading)
    k = max(1, round(0.5 * CURVATURE_SMOOTHING_M / (length / n)))
    unwrapped = np.unwrap(heading)
    ext_h = np.concatenate((unwrapped[-k:] - TWO_PI * round(turn.sum() / TWO_PI), unwrapped,
                            unwrapped[:k] + TWO_PI * round(turn.sum() / TWO_PI)))
    cum = np.concatenate(([0.0], np.cumsum(seg_len)))
    ext_s = np.concatenate((cum[n - k:n] - length, cum[:n], cum[:k] + length))
    kappa_raw = (ext_h[2 * k:] - ext_h[:-2 * k]) / (ext_s[2 * k:] - ext_s[:-2 * k])
    kappa = np.convolve(np.concatenate((kappa_raw[-1:], kappa_raw, kappa_raw[:1])), np.ones(3) / 3.0,
                        mode="valid")
    return kappa


class TrackFrame:
    """The frame part of :class:`cosim.geometry.Track`: projection and the poses, curvature and width along s.

    Set up by :meth:`_init_frame`; ``width`` [m] (the narrowest road width) is set by the track.
    """

    width: float

    def _init_frame(self, centre: np.ndarray, node_width: np.ndarray, f: FrameArrays) -> None:
        """Store the frame's arrays (read-only) and the plain-float copies the scalar paths use."""
        s_nodes, seg, seg_len, heading, kappa, normal, dnormal, dheading = (
            f.s_nodes, f.seg, f.seg_len, f.heading, f.curvature, f.normal, f.dnormal, f.dheading)
        for a in (centre, s_nodes, heading, kappa, normal, seg, seg_len, dnormal, dheading, node_width):
            a.setflags(write=False)
        self.length = f.length
        self.node_width = node_width
        self._width_list = node_width.tolist()
        self.centre = centre
        self.s_nodes = s_nodes
        self.heading = heading
        self.curvature = kappa
        self._n = len(centre)
        self._normal = normal
        self._seg = seg
        self._seg_len = seg_len
        self._dnormal = dnormal
        self._dheading = dheading
        # cross(u, D) and cross(u, N0) per segment: coefficients of the projection quadratic
        self._qa = -(seg[:, 0] * dnormal[:, 1] - seg[:, 1] * dnormal[:, 0])
        self._cun0 = seg[:, 0] * normal[:, 1] - seg[:, 1] * normal[:, 0]
        # plain-float rows for the hinted scalar path
        self._rows = list(zip(centre[:, 0].tolist(), centre[:, 1].tolist(), seg[:, 0].tolist(),
                              seg[:, 1].tolist(), normal[:, 0].tolist(), normal[:, 1].tolist(),
                              dnormal[:, 0].tolist(), dnormal[:, 1].tolist(), self._qa.tolist(),
                              self._cun0.tolist(), strict=True))
        self._rows_c = np.array(self._rows, dtype=float).tobytes()  # the same rows for cosim/_step.c's walk
        self._s_list = s_nodes.tolist()
        self._len_list = seg_len.tolist()
        self._head_list = heading.tolist()
        self._dhead_list = dheading.tolist()
        self._kappa_list = kappa.tolist()

    # ------------------------------------------------------------------ projection
    def _walk(self, i: int, x: float, y: float) -> tuple[int, float, float] | None:
        """Walk from segment i to the segment whose frame contains (x, y); None if it does not settle.

        Per segment, t solves cross(q - t u, N0 + t D) = 0 (q = p - a, u = b - a, D = N1 - N0), a quadratic
        whose root near the linear one is taken; the first step jumps by the whole segments t spans.
        """
        if _step is not None:  # the compiled port (bit-identical); False: a non-finite value, left to Python
            got = _step.walk(self._rows_c, i, x, y, _WALK_LIMIT)
            if got is not False:
                return cast("tuple[int, float, float] | None", got)
        n = self._n
        rows = self._rows
        last_step = 0
        for it in range(_WALK_LIMIT):
            ax, ay, ux, uy, n0x, n0y, dx, dy, qa, cun0 = rows[i]
            qx = x - ax
            qy = y - ay
            b = (qx * dy - qy * dx) - cun0
            c = qx * n0y - qy * n0x
            if -1e-12 < qa < 1e-12:
                t = -c / b if b != 0.0 else 0.0
            else:
                disc = b * b - 4.0 * qa * c
                den = -b + math.sqrt(disc) if disc >= 0.0 else -b
                t = 2.0 * c / den if den != 0.0 else 0.0
            if 0.0 <= t <= 1.0 or (t > 1.0 and last_step == -1) or (t < 0.0 and last_step == 1):
                t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)  # clamp at a boundary between two frames
                rx = qx - t * ux
                ry = qy - t * uy
                nx = n0x + t * dx
                ny = n0y + t * dy
                return i, t, (rx * nx + ry * ny) / (nx * nx + ny * ny)
            if it == 0 and (t > 2.0 or t < -1.0):
                jump = max(-16, min(16, math.floor(t)))
                i = (i + jump) % n
                continue
            last_step = 1 if t > 1.0 else -1
            i = (i + last_step) % n
        return None

    def _global(self, x: float, y: float) -> tuple[int, float, float]:
        """Vectorised search over all segments: (segment, t, e) with the smallest |e|."""
        c = self.centre
        qx = x - c[:, 0]
        qy = y - c[:, 1]
        dn = self._dnormal
        nrm = self._normal
        b = (qx * dn[:, 1] - qy * dn[:, 0]) - self._cun0
        cc = qx * nrm[:, 1] - qy * nrm[:, 0]
        a = self._qa
        disc = b * b - 4.0 * a * cc
        ok = disc >= 0.0
        den = -b + np.sqrt(np.where(ok, disc, 0.0))
        t = 2.0 * cc / np.where(den == 0.0, 1e-300, den)
        rx = qx - t * self._seg[:, 0]
        ry = qy - t * self._seg[:, 1]
        nx = nrm[:, 0] + t * dn[:, 0]
        ny = nrm[:, 1] + t * dn[:, 1]
        e = (rx * nx + ry * ny) / (nx * nx + ny * ny)
        valid = ok & (t >= -1e-9) & (t <= 1.0 + 1e-9)  # tolerance: frames meet exactly at the vertices
        if valid.any():
            i = int(np.argmin(np.where(valid, np.abs(e), np.inf)))
            return i, min(max(float(t[i]), 0.0), 1.0), float(e[i])
        i = int(np.argmin(qx * qx + qy * qy))  # beyond every frame: nearest vertex
        return i, 0.0, float(qx[i] * nrm[i, 0] + qy[i] * nrm[i, 1])

    def _segment_of(self, s: float) -> int:
        """Index of the axis segment containing arc length s in [0, length)."""
        i = min(int(s * self._n / self.length), self._n - 1)
        sl = self._s_list
        while i + 1 < self._n and sl[i + 1] <= s:
            i += 1
        while i > 0 and sl[i] > s:
            i -= 1
        return i

    def project(self, x: float, y: float, yaw: float = 0.0, s_hint: float | None = None) -> Projection:
        """Project a point [m] (and a yaw [rad]) onto the track frame.

        With ``s_hint`` (e.g. the previous step's s) only a few segments near it are visited (plain floats);
        without it, all segments are searched at once with numpy.
        """
        i, t, e, s = self._frame(x, y, s_hint)
        h = self._head_list[i] + t * self._dhead_list[i]
        k0 = self._kappa_list[i]
        k1 = self._kappa_list[(i + 1) % self._n]
        return _new_projection(s, e, (h - yaw + math.pi) % TWO_PI - math.pi, k0 + t * (k1 - k0), i)

    # ------------------------------------------------------------------ queries along s
    def pose_at(self, s: float, e: float = 0.0) -> tuple[float, float, float]:
        """(x [m], y [m], heading [rad]) at arc length s [m] (wrapping) and lateral offset e [m] (+ left)."""
        s = float(s) % self.length
        i = self._segment_of(s)
        t = (s - self._s_list[i]) / self._len_list[i]
        ax, ay, ux, uy, n0x, n0y, dx, dy, _, _ = self._rows[i]
        x = ax + t * ux + e * (n0x + t * dx)
        y = ay + t * uy + e * (n0y + t * dy)
        return x, y, wrap_angle(self._head_list[i] + t * self._dhead_list[i])

    def curvature_at(self, s: float) -> float:
        """Signed axis curvature [1/m] at arc length s [m] (+ = turning left), smoothed over ~8 m."""
        s = float(s) % self.length
        i = self._segment_of(s)
        t = (s - self._s_list[i]) / self._len_list[i]
        k0 = self._kappa_list[i]
        k1 = self._kappa_list[(i + 1) % self._n]
        return k0 + t * (k1 - k0)

    def width_at(self, s: float) -> float:
        """Road width [m] at arc length s [m] (sum of the lane widths there, blended across junctions)."""
        s = float(s) % self.length
        i = self._segment_of(s)
        t = (s - self._s_list[i]) / self._len_list[i]
        w0 = self._width_list[i]
        return w0 + t * (self._width_list[(i + 1) % self._n] - w0)

    def delta_s(self, s0: float, s1: float) -> float:
        """Signed progress [m] from s0 to s1 along the loop, in (-length/2, length/2]."""
        d = (s1 - s0) % self.length
        return d - self.length if d > 0.5 * self.length else d

    def _frame(self, x: float, y: float, s_hint: float | None) -> tuple[int, float, float, float]:
        """(segment, t along it, e [m], s [m]) of the point: a local walk from ``s_hint``, else a global search."""
        found = None
        if s_hint is not None:
            found = self._walk(self._segment_of(float(s_hint) % self.length), x, y)
            if found is not None and abs(found[2]) > 2.0 * self.width:
                found = None  # far off the road: let the global search decide
        i, t, e = found if found is not None else self._global(x, y)
        s = self._s_list[i] + t * self._len_list[i]
        if s >= self.length:
            s -= self.length
        return i, t, e, s
