"""Layout of a generated loop: a random star-shaped polygon, its vertices rounded by circular arcs.

Lengths in metres, angles in radians (+ = left turn). The construction, step by step:

1. ``corners`` vertices of a star-shaped polygon round the origin: angles spread evenly with a random
   jitter, distances from the origin random; a share ``right_turn_share`` of them is pulled inwards, which
   makes those corners turn right (the loop is driven counter-clockwise, so most corners turn left);
2. each vertex is rounded by a circular arc (a fillet) of radius ``rho_i`` in
   ``[min_radius_m, max_radius_m]``; the corner that turns most gets exactly ``min_radius_m``;
3. the polygon is scaled so that straights plus arcs make exactly ``length_m``; every straight between
   two arcs must then be at least ``min_straight_m`` long;
4. the road (axis +- half its width) must not come near itself: two points of the axis farther apart than
   ``pi * min_radius_m`` along the loop must be at least ``road width + clearance_m`` apart in the plane
   (:func:`check_layout`). Arcs of radius above half the road width keep the inner border from folding.

A draw that fails step 3 or 4 is thrown away and the seeded generator draws again (at most
``MAX_ATTEMPTS`` times), so every layout handed out is valid, and the same spec gives the same layout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.trackgen.spec import GENERATOR_VERSION, TrackGenError, TrackGenSpec

MAX_ATTEMPTS = 400
CHECK_STEP_M = 1.0  # spacing of the axis samples for the clearance check [m]


@dataclass(frozen=True)
class Corner:
    """One rounded polygon vertex: the arc's centre [m], radius [m], signed turn [rad] (+ = left)."""

    centre: tuple[float, float]
    radius_m: float
    turn_rad: float
    start: tuple[float, float]  # tangent point where the arc begins [m]
    end: tuple[float, float]  # tangent point where it ends [m]


@dataclass(frozen=True)
class Layout:
    """A valid loop: corners in driving order (counter-clockwise), the straights between them."""

    spec: TrackGenSpec
    corners: tuple[Corner, ...]
    attempts: int

    @property
    def straights_m(self) -> tuple[float, ...]:
        """Length of the straight after each corner [m]."""
        n = len(self.corners)
        return tuple(math.dist(self.corners[i].end, self.corners[(i + 1) % n].start) for i in range(n))

    @property
    def length_m(self) -> float:
        """Loop length along the axis [m]: arcs plus straights."""
        return sum(c.radius_m * abs(c.turn_rad) for c in self.corners) + sum(self.straights_m)

    def axis(self, step_m: float = CHECK_STEP_M) -> np.ndarray:
        """The closed road axis sampled about every ``step_m`` metres, (N, 2) [m], first point not repeated."""
        pts: list[np.ndarray] = []
        n = len(self.corners)
        for i, c in enumerate(self.corners):
            pts.append(_arc_points(c, step_m)[:-1])
            nxt = self.corners[(i + 1) % n]
            pts.append(_line_points(c.end, nxt.start, step_m)[:-1])
        return np.vstack(pts)


def _arc_points(c: Corner, step_m: float) -> np.ndarray:
    """Points of a corner's arc from its start to its end tangent point (both included)."""
    k = max(2, math.ceil(c.radius_m * abs(c.turn_rad) / step_m) + 1)
    cx, cy = c.centre
    a0 = math.atan2(c.start[1] - cy, c.start[0] - cx)
    a = a0 + np.linspace(0.0, c.turn_rad, k)
    return np.column_stack((cx + c.radius_m * np.cos(a), cy + c.radius_m * np.sin(a)))


def _line_points(a: tuple[float, float], b: tuple[float, float], step_m: float) -> np.ndarray:
    k = max(2, math.ceil(math.dist(a, b) / step_m) + 1)
    t = np.linspace(0.0, 1.0, k)[:, None]
    return (1.0 - t) * np.asarray(a) + t * np.asarray(b)


def _turns(p: np.ndarray) -> np.ndarray:
    """Signed turn at each vertex of a closed polygon (N, 2) [rad], + = left."""
    d_in = p - np.roll(p, 1, axis=0)
    d_out = np.roll(p, -1, axis=0) - p
    h_in = np.arctan2(d_in[:, 1], d_in[:, 0])
    h_out = np.arctan2(d_out[:, 1], d_out[:, 0])
    return np.asarray((h_out - h_in + math.pi) % (2 * math.pi) - math.pi)


def _draw(spec: TrackGenSpec, rng: np.random.Generator) -> tuple[Corner, ...] | None:
    """One random layout (steps 1-3 of the module docstring), or None when its straights do not fit."""
    n = spec.corners
    theta = 2.0 * math.pi * (np.arange(n) + rng.uniform(-0.3, 0.3, n)) / n
    inward = rng.random(n) < spec.right_turn_share
    dist = np.where(inward, rng.uniform(0.45, 0.7, n), rng.uniform(0.85, 1.15, n))
    p = np.column_stack((dist * np.cos(theta), dist * np.sin(theta)))
    phi = _turns(p)
    if np.any(np.abs(phi) < math.radians(15.0)) or np.any(np.abs(phi) > math.radians(165.0)):
        return None
    # corner radii: skewed towards tight corners; the tightest one is exactly min_radius_m
    rho = spec.min_radius_m + (spec.max_radius_m - spec.min_radius_m) * rng.random(n) ** 2
    rho[int(np.argmax(np.abs(phi)))] = spec.min_radius_m  # the sharpest turn is the tightest (a hairpin)
    tangent = rho * np.tan(0.5 * np.abs(phi))  # distance vertex -> tangent point [m]
    edge = np.hypot(*(np.roll(p, -1, axis=0) - p).T)  # polygon edge i: vertex i -> i+1 (unscaled)
    arcs = float(np.sum(rho * np.abs(phi)))
    scale = (spec.length_m + 2.0 * float(tangent.sum()) - arcs) / float(edge.sum())
    straights = scale * edge - tangent - np.roll(tangent, -1)
    if scale <= 0 or np.any(straights < spec.min_straight_m):
        return None
    p = p * scale
    corners = []
    for i in range(n):
        u_in = (p[i] - p[i - 1]) / np.hypot(*(p[i] - p[i - 1]))
        u_out = (p[(i + 1) % n] - p[i]) / np.hypot(*(p[(i + 1) % n] - p[i]))
        start = p[i] - tangent[i] * u_in
        end = p[i] + tangent[i] * u_out
        left = np.array((-u_in[1], u_in[0]))
        centre = start + math.copysign(rho[i], phi[i]) * left
        corners.append(Corner((float(centre[0]), float(centre[1])), float(rho[i]), float(phi[i]),
                              (float(start[0]), float(start[1])), (float(end[0]), float(end[1]))))
    return tuple(corners)


def check_layout(axis: np.ndarray, width_m: float, clearance_m: float, local_m: float) -> float:
    """Smallest plane distance [m] between two axis points more than ``local_m`` apart along the loop.

    The road of width ``width_m`` does not overlap itself (with ``clearance_m`` between borders) when the
    result is at least ``width_m + clearance_m``. ``axis``: closed polyline sampled evenly, (N, 2) [m].
    """
    seg = np.hypot(*(np.roll(axis, -1, axis=0) - axis).T)
    s = np.concatenate(([0.0], np.cumsum(seg)[:-1]))
    length = float(seg.sum())
    best = math.inf
    for i0 in range(0, len(axis), 256):  # blocks of rows keep the distance matrix small
        a = axis[i0:i0 + 256]
        d = np.hypot(a[:, None, 0] - axis[None, :, 0], a[:, None, 1] - axis[None, :, 1])
        ds = np.abs(s[i0:i0 + 256, None] - s[None, :])
        along = np.minimum(ds, length - ds)
        far = along > local_m
        if np.any(far):
            best = min(best, float(d[far].min()))
    return best


def generate(spec: TrackGenSpec) -> Layout:
    """The valid layout of a spec (deterministic: the same spec gives the same layout).

    Raises :class:`TrackGenError` when no draw out of ``MAX_ATTEMPTS`` fits (e.g. many large corners on a
    short loop).
    """
    rng = np.random.default_rng(np.random.SeedSequence([GENERATOR_VERSION, spec.seed]))
    need = spec.width_m + spec.clearance_m
    for attempt in range(1, MAX_ATTEMPTS + 1):
        corners = _draw(spec, rng)
        if corners is None:
            continue
        lay = Layout(spec, corners, attempt)
        if check_layout(lay.axis(), spec.width_m, spec.clearance_m, math.pi * spec.min_radius_m) >= need:
            return lay
    raise TrackGenError(
        f"no valid loop in {MAX_ATTEMPTS} draws for {spec.corners} corners on {spec.length_m:.0f} m "
        f"(radii {spec.min_radius_m:g}-{spec.max_radius_m:g} m, straights >= {spec.min_straight_m:g} m): "
        "lengthen the loop or use fewer or tighter corners")
