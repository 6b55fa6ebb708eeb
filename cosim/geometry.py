"""Track geometry of a looped SUMO road: curvilinear frame, projection and TORCS-style range finders.

Units: metres, radians, m/s. Yaw/heading use the math convention (0 = +x axis, counter-clockwise positive).
Arc length ``s`` runs along the road axis in the driving direction, in ``[0, length)``; the lateral offset
``e`` is positive to the LEFT of the axis (TORCS ``trackPos = e / (width / 2)``).

The axis is a closed polyline resampled to ~1 m. Between two vertices the frame uses the *linearly
interpolated vertex normals* ``N(t) = (1 - t) N_i + t N_{i+1}``, so a point is written
``p = a_i + t (b_i - a_i) + e N(t)``.  That frame covers the road without gaps or overlaps (for
``|e| < 1/|curvature|``), makes ``s``, ``e`` and the heading continuous, and makes ``pose_at`` and
``project`` exact inverses.  The road borders are the polylines ``e = +-width_at(s)/2`` of that frame: the
width [m] and the lane count may change along the loop (2 lanes feeding 1), and ``trackPos``, the range
finders and the off-road test use the local width.

Build a :class:`Track` with :func:`cosim.tracks.load_track` (it builds and validates the net).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, cast

import numpy as np

from cosim.records import constructor

try:  # the compiled inner loop of the range finders (cosim/_rays.c, built by pip install); numpy otherwise
    import cosim._rays as _rays
except ImportError:  # pragma: no cover - a source tree without the built extension
    _rays = None  # type: ignore[assignment]
try:  # the compiled projection walk (cosim/_step.c); the Python walk otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source tree without the built extension
    _step = None  # type: ignore[assignment]

TWO_PI = 2.0 * math.pi
RESAMPLE_SPACING_M = 1.0
CURVATURE_SMOOTHING_M = 6.0
BORDER_TOLERANCE_M = 0.03
BORDER_MAX_SEGMENT_M = 20.0
_WALK_LIMIT = 48
_SENTINEL_SIDE = np.array((-1.0, 1.0))
_SENTINEL_SIDE.setflags(write=False)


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


@dataclass(frozen=True, slots=True)
class Piece:
    """A stretch of the closed axis that belongs to one SUMO edge (normal or junction-internal).

    s0, s1 [m]: start / end arc length on the track axis; edge: normal edge id (for an internal piece, the
    next normal edge, so that positions there map to its start); internal: whether it is a junction lane;
    speed [m/s]: the lane speed limit; lane_lengths [m]: SUMO's length of each lane (index 0 = rightmost);
    lane_widths [m] and allowed (the SUMO vehicle classes each lane permits) per lane, those of the next
    normal edge for an internal piece (empty when unknown).
    """

    s0: float
    s1: float
    edge: str
    internal: bool
    speed: float
    lane_lengths: tuple[float, ...]
    lane_widths: tuple[float, ...] = ()
    allowed: tuple[frozenset[str], ...] = ()

    @property
    def lanes(self) -> int:
        """Number of lanes of this stretch."""
        return len(self.lane_lengths)


def _polyline_length(p: np.ndarray) -> np.ndarray:
    """Cumulative arc length [m] at each vertex of an open polyline (N,2)."""
    d = np.hypot(np.diff(p[:, 0]), np.diff(p[:, 1]))
    return np.concatenate(([0.0], np.cumsum(d)))


def _resample_open(p: np.ndarray, n: int) -> np.ndarray:
    """Resample an open polyline to n vertices evenly spaced in arc length (end points kept)."""
    c = _polyline_length(p)
    if c[-1] <= 0.0:
        return np.repeat(p[:1], n, axis=0)
    t = np.linspace(0.0, c[-1], n)
    return np.column_stack((np.interp(t, c, p[:, 0]), np.interp(t, c, p[:, 1])))


def mean_axis(shapes: list[list[tuple[float, float]]]) -> np.ndarray:
    """Road axis (N,2) [m] as the vertex-wise mean of parallel lane shapes (resampled when counts differ)."""
    arrs = [np.asarray(s, dtype=float) for s in shapes]
    if len({len(a) for a in arrs}) != 1:
        n = max(len(a) for a in arrs)
        arrs = [_resample_open(a, n) for a in arrs]
    return np.mean(arrs, axis=0)


def _simplify(points: np.ndarray, tol: float, max_gap: int) -> list[int]:
    """Douglas-Peucker on an open polyline: kept vertex indices, at most ``max_gap`` vertices apart."""
    keep = {0, len(points) - 1}
    stack = [(0, len(points) - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        a, b = points[i], points[j]
        ab = b - a
        nrm = math.hypot(ab[0], ab[1])
        mid = points[i + 1:j] - a
        if nrm > 0.0:
            dist = np.abs(ab[0] * mid[:, 1] - ab[1] * mid[:, 0]) / nrm
        else:
            dist = np.hypot(mid[:, 0], mid[:, 1])
        k = int(np.argmax(dist))
        if dist[k] > tol or j - i > max_gap:
            m = i + 1 + k if dist[k] > tol else (i + j) // 2
            keep.add(m)
            stack.extend(((i, m), (m, j)))
    return sorted(keep)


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


class Track:
    """Closed road axis of a looped SUMO track with a fast curvilinear frame (see the module docstring).

    Attributes: name; net_file (Path); edges (loop order, normal edges only); length [m]; width [m] (road
    width = sum of lane widths, the narrowest edge of the loop; :meth:`width_at` gives the local width);
    lanes (the fewest lanes of any edge; :meth:`lanes_at` gives the local count); lane_width [m]; centre (N,2) [m];
    s_nodes (N,) [m]; heading (N,) [rad]; curvature (N,) [1/m]; pieces (edge stretches along s);
    speed_limit [m/s] (length-weighted mean of the edge speeds); max_speed_limit [m/s].
    """

    def __init__(self, name: str, net_file: Path, edges: tuple[str, ...], axis: np.ndarray,
                 piece_specs: list[tuple[float, str, bool, float, tuple[float, ...]]] | list[Piece],
                 lanes: int, width: float, widths: np.ndarray | None = None) -> None:
        """Build from a raw closed axis polyline (first vertex not repeated) and piece boundaries.

        ``piece_specs``: :class:`Piece` objects whose s0 is the raw arc length at the piece start [m] (or
        tuples (s0, edge id, internal?, speed [m/s], lane lengths)); ``widths``: the road width [m] at each
        raw axis vertex (None: ``width`` everywhere).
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
        seg = np.roll(centre, -1, axis=0) - centre
        seg_len = np.hypot(seg[:, 0], seg[:, 1])
        s_nodes = np.concatenate(([0.0], np.cumsum(seg_len)[:-1]))
        length = float(seg_len.sum())
        theta = np.arctan2(seg[:, 1], seg[:, 0])
        turn = (theta - np.roll(theta, 1) + math.pi) % TWO_PI - math.pi  # turn at vertex i
        heading = np.roll(theta, 1) + 0.5 * turn
        heading = (heading + math.pi) % TWO_PI - math.pi
        # curvature from the heading change over +-k vertices (robust to the source polyline's spacing)
        k = max(1, round(0.5 * CURVATURE_SMOOTHING_M / (length / n)))
        unwrapped = np.unwrap(heading)
        ext_h = np.concatenate((unwrapped[-k:] - TWO_PI * round(turn.sum() / TWO_PI), unwrapped,
                                unwrapped[:k] + TWO_PI * round(turn.sum() / TWO_PI)))
        cum = np.concatenate(([0.0], np.cumsum(seg_len)))
        ext_s = np.concatenate((cum[n - k:n] - length, cum[:n], cum[:k] + length))
        kappa_raw = (ext_h[2 * k:] - ext_h[:-2 * k]) / (ext_s[2 * k:] - ext_s[:-2 * k])
        kappa = np.convolve(np.concatenate((kappa_raw[-1:], kappa_raw, kappa_raw[:1])), np.ones(3) / 3.0,
                            mode="valid")
        normal = np.column_stack((-np.sin(heading), np.cos(heading)))
        dnormal = np.roll(normal, -1, axis=0) - normal
        dheading = (np.roll(heading, -1) - heading + math.pi) % TWO_PI - math.pi

        scale = length / raw_len
        pieces = []
        specs = [p if isinstance(p, Piece) else Piece(p[0], p[0], p[1], p[2], p[3], p[4]) for p in piece_specs]
        for j, p in enumerate(specs):
            s1 = specs[j + 1].s0 if j + 1 < len(specs) else raw_len
            pieces.append(Piece(p.s0 * scale, s1 * scale, p.edge, p.internal, p.speed, p.lane_lengths,
                                p.lane_widths, p.allowed))

        for a in (centre, s_nodes, heading, kappa, normal, seg, seg_len, dnormal, dheading, node_width):
            a.setflags(write=False)
        self.name = name
        self.net_file = Path(net_file)
        self.edges = tuple(edges)
        self.length = length
        self.lanes = int(lanes)
        self.width = float(width)
        self.lane_width = self.width / self.lanes
        self.node_width = node_width
        self._width_list = node_width.tolist()
        self.centre = centre
        self.s_nodes = s_nodes
        self.heading = heading
        self.curvature = kappa
        self.pieces = tuple(pieces)
        normal_pieces = [p for p in pieces if not p.internal]
        tot = sum(p.s1 - p.s0 for p in normal_pieces)
        self.max_speed_limit = max(p.speed for p in pieces)
        self.speed_limit = min(sum(p.speed * (p.s1 - p.s0) for p in normal_pieces) / tot, self.max_speed_limit)
        self._n = n
        self._normal = normal
        self._seg = seg
        self._seg_len = seg_len
        self._dnormal = dnormal
        self._dheading = dheading
        self._piece_starts = [p.s0 for p in pieces]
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
        self._build_borders()

    # ------------------------------------------------------------------ construction helpers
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

    def __setattr__(self, key: str, value: Any) -> None:
        """Attributes are set once in ``__init__`` (the track is shared between episodes)."""
        if key in self.__dict__:
            raise AttributeError(f"Track.{key} is read-only")
        object.__setattr__(self, key, value)

    def __repr__(self) -> str:
        return (f"Track({self.name!r}, length={self.length:.1f} m, width={self.width:.2f} m, "
                f"lanes={self.lanes}, edges={len(self.edges)})")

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

        With ``s_hint`` (e.g. the previous step's s) only a few segments near it are visited (plain floats,
        a few microseconds); without it, all segments are searched at once with numpy.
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

    def _piece_at(self, s: float) -> Piece:
        """The edge stretch containing arc length s [m]."""
        j = bisect.bisect_right(self._piece_starts, float(s) % self.length) - 1
        return self.pieces[max(j, 0)]

    def speed_limit_at(self, s: float) -> float:
        """SUMO lane speed limit [m/s] at arc length s [m]."""
        return self._piece_at(s).speed

    def edge_at(self, s: float) -> tuple[str, float]:
        """(normal edge id, offset [m] along the axis from the edge start) at arc length s [m].

        Inside a junction (internal lane) this is the next normal edge at offset 0.
        """
        s = float(s) % self.length
        p = self._piece_at(s)
        return p.edge, (0.0 if p.internal else s - p.s0)

    def lane_position(self, s: float, lane: int) -> tuple[str, int, float]:
        """(edge id, lane index, SUMO lane position [m]) for inserting/moving a SUMO vehicle at s on a lane.

        The axis offset is scaled to the lane's own length (inner lanes of a curve are shorter) and clamped
        to [0, lane length - 0.1].  Lane 0 is the rightmost lane (SUMO's convention).
        """
        s = float(s) % self.length
        p = self._piece_at(s)
        if not 0 <= lane < len(p.lane_lengths):
            raise ValueError(f"lane {lane} does not exist on edge {p.edge!r} ({len(p.lane_lengths)} lanes)")
        lane_len = p.lane_lengths[lane]
        if p.internal:
            return p.edge, lane, 0.0
        pos = (s - p.s0) * lane_len / max(p.s1 - p.s0, 1e-9)
        return p.edge, lane, min(max(pos, 0.0), max(lane_len - 0.1, 0.0))

    def width_at(self, s: float) -> float:
        """Road width [m] at arc length s [m] (sum of the lane widths there, blended across junctions)."""
        s = float(s) % self.length
        i = self._segment_of(s)
        t = (s - self._s_list[i]) / self._len_list[i]
        w0 = self._width_list[i]
        return w0 + t * (self._width_list[(i + 1) % self._n] - w0)

    def lanes_at(self, s: float) -> int:
        """Number of lanes at arc length s [m] (inside a junction: those of the next edge)."""
        return self._piece_at(s).lanes

    def _lane_edges(self, s: float) -> list[float]:
        """Lateral offsets e [m] of the lane boundaries at s, from the right border to the left one."""
        p = self._piece_at(s)
        w = self.width_at(s)
        lw = p.lane_widths or tuple(w / p.lanes for _ in range(p.lanes))
        scale = w / sum(lw)
        out = [-0.5 * w]
        for x in lw:
            out.append(out[-1] + x * scale)
        return out

    def lane_offset(self, lane: int, s: float | None = None) -> float:
        """Lateral offset e [m] of the centre of lane ``lane`` (0 = rightmost) from the axis.

        Without ``s``: on the narrowest cross-section (``lanes`` lanes of ``lane_width``); with ``s``: at
        that arc length (ValueError if the lane does not exist there).
        """
        if s is None:
            return (lane - 0.5 * (self.lanes - 1)) * self.lane_width
        b = self._lane_edges(s)
        if not 0 <= lane < len(b) - 1:
            raise ValueError(f"lane {lane} does not exist at s={float(s) % self.length:.1f} m ({len(b) - 1} lanes)")
        return 0.5 * (b[lane] + b[lane + 1])

    def lane_at(self, e: float, s: float | None = None) -> int:
        """Index of the lane (0 = rightmost) that contains lateral offset e [m], clamped to the road.

        Without ``s`` on the narrowest cross-section; with ``s`` at that arc length.
        """
        if s is None:
            i = math.floor((e + 0.5 * self.width) / self.lane_width)
            return min(max(i, 0), self.lanes - 1)
        b = self._lane_edges(s)
        return min(max(bisect.bisect_right(b, e) - 1, 0), len(b) - 2)

    def lanes_forbidding(self, vclass: str) -> list[str]:
        """SUMO ids (``edge_index``) of the loop's lanes that do not allow vehicle class ``vclass``."""
        return [f"{p.edge}_{k}" for p in self.pieces if not p.internal
                for k, allowed in enumerate(p.allowed) if vclass not in allowed]

    def default_vclass(self) -> str:
        """A SUMO vehicle class the loop can carry: ``passenger`` when every edge has a lane allowing it,
        else the class allowed on the most of the loop's lanes among those every edge allows (ties: by name).
        """
        normal = [p for p in self.pieces if not p.internal and p.allowed]
        if not self.edges_forbidding("passenger") or not normal:
            return "passenger"
        classes = sorted(set().union(*(a for p in normal for a in p.allowed)))
        usable = [c for c in classes if not self.edges_forbidding(c)]
        if not usable:
            return "passenger"  # nothing fits: the scenario check names the lanes
        return max(usable, key=lambda c: (sum(c in a for p in normal for a in p.allowed), -classes.index(c)))

    def edges_forbidding(self, vclass: str) -> list[str]:
        """Loop edges on which no lane allows ``vclass`` (a route of that class cannot pass them)."""
        return [p.edge for p in self.pieces if not p.internal and p.allowed and not any(vclass in a for a in p.allowed)]

    def delta_s(self, s0: float, s1: float) -> float:
        """Signed progress [m] from s0 to s1 along the loop, in (-length/2, length/2]."""
        d = (s1 - s0) % self.length
        return d - self.length if d > 0.5 * self.length else d

    def border_polylines(self) -> tuple[np.ndarray, np.ndarray]:
        """(left, right) road borders, each (N,2) [m], closed (first vertex not repeated)."""
        return self._left, self._right

    # ------------------------------------------------------------------ range finders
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
