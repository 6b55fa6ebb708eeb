"""Procedural tracks: closed loops of straights and circular corners, written as plain SUMO XML.

A generated track is fixed by a :class:`TrackGenSpec` (a seed and a handful of parameters, all with units).
The construction, step by step:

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
The layout is written as nodes and edges with shapes (``spreadType="center"``, so an edge's shape is the
road axis, corners and straights joining tangentially), with fixed number formatting, and built with
netconvert into ``<cache>/generated/<name>/`` (:func:`generated_dir`), like the bundled tracks
(:mod:`cosim.tracks`). netconvert's header comment (its date and the paths it was given) is dropped, so the same spec gives the
same net file byte for byte.

In a scenario: ``track = { generated = { seed = 7, min_radius_m = 15.0 } }`` (:class:`GeneratedTrack`).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from cosim.paths import cache_dir

if TYPE_CHECKING:
    from cosim.dynamics import VehicleParams
    from cosim.geometry import Track

MAX_ATTEMPTS = 400
ARC_STEP_M = 2.0  # largest spacing of the shape points on an arc [m]
CHECK_STEP_M = 1.0  # spacing of the axis samples for the clearance check [m]
GENERATOR_VERSION = 1  # part of the cache key: bump when the construction changes
GRAVITY = 9.81  # [m/s^2]


class TrackGenSpec(BaseModel):
    """Parameters of a generated loop (all lengths in metres, speeds in m/s); unknown keys are rejected."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: Annotated[int, Field(ge=0)] = Field(default=0, description="generator seed: fixes the layout")
    length_m: Annotated[float, Field(ge=200.0, le=20_000.0)] = Field(default=1000.0, description="loop length [m]")
    corners: Annotated[int, Field(ge=3, le=40)] = Field(default=8, description="number of corners")
    min_radius_m: Annotated[float, Field(ge=10.0, le=2000.0)] = Field(
        default=15.0, description="radius of the tightest corner [m] (down to 10 m)")
    max_radius_m: Annotated[float, Field(ge=10.0, le=5000.0)] = Field(
        default=80.0, description="largest corner radius [m]")
    min_straight_m: Annotated[float, Field(ge=0.0, le=2000.0)] = Field(
        default=15.0, description="shortest straight between two corners [m]")
    right_turn_share: Annotated[float, Field(ge=0.0, le=0.5)] = Field(
        default=0.25, description="share of polygon vertices pulled inwards (right-hand corners) [-]")
    lanes: Annotated[int, Field(ge=1, le=6)] = Field(default=2, description="number of lanes")
    lane_width_m: Annotated[float, Field(ge=2.5, le=5.0)] = Field(default=3.5, description="lane width [m]")
    speed_mps: Annotated[float, Field(gt=0.0, le=100.0)] = Field(default=25.0, description="speed limit [m/s]")
    clearance_m: Annotated[float, Field(ge=0.0, le=100.0)] = Field(
        default=4.0, description="least gap between the borders of two non-adjacent stretches of road [m]")

    @model_validator(mode="after")
    def _consistent(self) -> TrackGenSpec:
        if self.max_radius_m < self.min_radius_m:
            raise ValueError(f"max_radius_m: {self.max_radius_m} is below min_radius_m {self.min_radius_m}")
        half = 0.5 * self.width_m
        if self.min_radius_m <= half + 1.0:
            raise ValueError(f"min_radius_m: {self.min_radius_m} m is too tight for a {self.width_m:.1f} m "
                             f"road (needs more than half the width + 1 m, {half + 1.0:.1f} m)")
        return self

    @property
    def width_m(self) -> float:
        """Road width [m] (lanes x lane width)."""
        return self.lanes * self.lane_width_m

    def key(self) -> str:
        """Short hash of every parameter and the generator version (part of the track's name)."""
        blob = json.dumps({"v": GENERATOR_VERSION, **self.model_dump()}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:10]

    @property
    def name(self) -> str:
        """Track name, e.g. ``gen_s7_3fa9c01b2e``: the seed and the hash of the parameters."""
        return f"gen_s{self.seed}_{self.key()}"


class GeneratedTrack(BaseModel):
    """A scenario's ``track = { generated = { ... } }``: a track built by this module."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    generated: TrackGenSpec

    def __str__(self) -> str:
        return self.generated.name


class TrackGenError(ValueError):
    """No valid layout could be drawn for a spec (the parameters contradict each other)."""


# --------------------------------------------------------------------------------------------- layout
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


# --------------------------------------------------------------------------------------------- SUMO XML
def _fmt(points: np.ndarray) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in points)


def plain_xml(lay: Layout) -> tuple[str, str]:
    """(nodes, edges) plain SUMO XML of a layout: edges alternate straight / corner, driving order.

    The loop starts in the middle of the longest straight (edge ``start``), the rest of that straight is
    the last edge (``finish``).
    """
    spec = lay.spec
    n = len(lay.corners)
    straights = lay.straights_m
    first = int(np.argmax(straights))  # the straight after corner `first` is split in two
    order = [(first + 1 + k) % n for k in range(n)]  # corners in driving order from the start line
    c0 = lay.corners[first]
    c1 = lay.corners[order[0]]
    mid = ((c0.end[0] + c1.start[0]) / 2.0, (c0.end[1] + c1.start[1]) / 2.0)
    pieces: list[tuple[str, str, np.ndarray]] = []  # (edge id, kind, shape)
    pieces.append(("start", "straight", np.array([mid, c1.start])))
    for k, ci in enumerate(order):
        c = lay.corners[ci]
        pieces.append((f"c{k}", f"corner R {c.radius_m:.1f} m, {math.degrees(c.turn_rad):+.0f} deg",
                       _arc_points(c, ARC_STEP_M)))
        nxt = lay.corners[order[k + 1]] if k + 1 < n else None
        if nxt is not None:
            pieces.append((f"s{k}", "straight", np.array([c.end, nxt.start])))
        else:
            pieces.append(("finish", "straight", np.array([c.end, mid])))
    nodes = [f"n{k}" for k in range(len(pieces))]
    head = (f"<!-- generated track {spec.name}: cosim.trackgen v{GENERATOR_VERSION}, "
            f"{json.dumps(spec.model_dump(), sort_keys=True)} -->\n")
    nod = ['<?xml version="1.0" encoding="UTF-8"?>', head.rstrip(), "<nodes>"]
    for k, (_eid, _kind, shape) in enumerate(pieces):
        x, y = shape[0]
        nod.append(f'    <node id="{nodes[k]}" x="{x:.3f}" y="{y:.3f}" type="priority"/>')
    nod.append("</nodes>")
    edg = ['<?xml version="1.0" encoding="UTF-8"?>', head.rstrip(), "<edges>"]
    for k, (eid, kind, shape) in enumerate(pieces):
        length = float(np.sum(np.hypot(*np.diff(shape, axis=0).T)))
        edg.append(f"    <!-- {eid}: {kind}, {length:.1f} m -->")
        edg.append(f'    <edge id="{eid}" from="{nodes[k]}" to="{nodes[(k + 1) % len(pieces)]}" '
                   f'numLanes="{spec.lanes}" width="{spec.lane_width_m:.3f}" speed="{spec.speed_mps:.3f}" '
                   f'spreadType="center" priority="1" shape="{_fmt(shape)}"/>')
    edg.append("</edges>")
    return "\n".join(nod) + "\n", "\n".join(edg) + "\n"


def _write_if_changed(path: Path, text: str) -> None:
    from cosim.tracks import _write_atomic

    data = text.encode()
    if path.is_file() and path.read_bytes() == data:
        return
    _write_atomic(path, data)


_HEADER = re.compile(rb"<!-- generated on .*?-->\s*", re.DOTALL)


def generated_dir() -> Path:
    """Cache of generated tracks: ``<name>/<name>.{nod,edg}.xml`` and ``<name>/build/<name>.net.xml``."""
    return cache_dir() / "generated"


def write_sources(spec: TrackGenSpec, root: Path | None = None) -> Path:
    """Write ``<root>/<name>/<name>.{nod,edg}.xml`` for a spec (unchanged files are not touched)."""
    folder = (root or generated_dir()) / spec.name
    folder.mkdir(parents=True, exist_ok=True)
    nod, edg = plain_xml(generate(spec))
    _write_if_changed(folder / f"{spec.name}.nod.xml", nod)
    _write_if_changed(folder / f"{spec.name}.edg.xml", edg)
    return folder


_BUILT: dict[tuple[TrackGenSpec, Path | None], Path] = {}


def build(spec: TrackGenSpec, root: Path | None = None) -> Path:
    """The built ``.net.xml`` of a generated track (generated, written and netconverted once, then cached
    on disk and, per process, in memory)."""
    from cosim.tracks import build_net

    hit = _BUILT.get((spec, root))
    if hit is not None and hit.is_file():
        return hit
    net = build_net(write_sources(spec, root))
    data = net.read_bytes()
    stripped = _HEADER.sub(b"", data, count=1)
    if stripped != data:  # netconvert's header holds the date and the paths: drop it (byte-for-byte nets)
        stamp = net.with_name(net.name + ".sha256")
        digest = stamp.read_bytes()
        _write_if_changed(net, stripped.decode())
        stamp.write_bytes(digest)  # the sources did not change: keep the cache valid
    _BUILT[(spec, root)] = net
    return net


# --------------------------------------------------------------------------------------------- limits
def friction_speed_profile(curvature: np.ndarray, ds_m: float, mu: float, speed_cap_mps: np.ndarray | float,
                           accel_mps2: Callable[[float], float] | None = None,
                           brake_mps2: float | None = None) -> np.ndarray:
    """The fastest speed [m/s] at each of N evenly spaced samples (``ds_m`` apart) of a closed loop.

    1. corners: ``v(s) = sqrt(mu * g / |kappa(s)|)`` (lateral acceleration ``mu * g``), capped at
       ``speed_cap_mps``;
    2. round the loop forward, accelerating at most ``accel_mps2(v)`` (default ``mu * g``):
       ``v[i+1]**2 <= v[i]**2 + 2 a(v[i]) ds``; backward, braking at most ``brake_mps2`` (default
       ``mu * g``): ``v[i]**2 <= v[i+1]**2 + 2 b ds``; both twice round so that the wrap-around settles.

    A point-mass bound on the axis (no combined slip while braking in a corner, no line through the
    corners wider than the axis), so the friction allows no faster lap along the axis.
    """
    k = np.abs(np.asarray(curvature, dtype=float))
    cap = np.broadcast_to(np.asarray(speed_cap_mps, dtype=float), k.shape)
    v = np.minimum(np.sqrt(mu * GRAVITY / np.maximum(k, 1e-12)), cap)
    b = mu * GRAVITY if brake_mps2 is None else float(brake_mps2)
    n = len(v)
    v2 = (v**2).tolist()
    for _ in range(2):
        for i in range(2 * n):  # forward: acceleration limit
            j, jn = i % n, (i + 1) % n
            a = mu * GRAVITY if accel_mps2 is None else max(accel_mps2(math.sqrt(v2[j])), 0.0)
            v2[jn] = min(v2[jn], v2[j] + 2.0 * a * ds_m)
        for i in range(2 * n, 0, -1):  # backward: braking limit
            j, jp = i % n, (i - 1) % n
            v2[jp] = min(v2[jp], v2[j] + 2.0 * b * ds_m)
    return np.sqrt(np.asarray(v2))


def vehicle_limits(params: VehicleParams) -> tuple[Callable[[float], float], float]:
    """(drive acceleration a(v) [m/s^2], braking [m/s^2]) of the ego's vehicle model on a level road.

    Drive: the engine's peak power through the driveline, ``eta * P_max / (m v)``, at most the rear
    axle's traction ``peak_long_fraction * mu * g * lf / wheelbase`` (rear-wheel drive, static load),
    less aerodynamic drag ``0.5 rho c_d A v**2 / m``. Braking: ``peak_long_fraction * mu * g``, at most the
    brake system's ``max_brake_decel``.
    """
    p = params
    omega = np.asarray(p.torque_curve_rpm) * math.pi / 30.0
    p_max = float(np.max(np.asarray(p.torque_curve_nm) * omega)) * p.driveline_efficiency
    traction = p.peak_long_fraction * p.mu * GRAVITY * p.lf / p.wheelbase
    drag_k = 0.5 * p.air_density * p.drag_coefficient * p.frontal_area / p.mass

    def accel(v: float) -> float:
        return min(traction, p_max / (p.mass * max(v, 1.0))) - drag_k * v * v

    return accel, min(p.peak_long_fraction * p.mu * GRAVITY, p.max_brake_decel)


def friction_lap_speed(track: Track, params: VehicleParams | None = None,
                       speed_cap_mps: float = math.inf) -> float:
    """Friction-limited mean lap speed [m/s] of a track for the ego's vehicle: length / lap time.

    The speed profile is :func:`friction_speed_profile` over the track axis's curvature (smoothed over
    ~6 m, as the co-simulation uses it) with the vehicle's friction ``mu`` in the corners and its drive and
    brake limits (:func:`vehicle_limits`) on the straights, not capped by the track's speed limits (the
    policy sees none) unless ``speed_cap_mps`` is given; the lap time is ``sum(ds / v)``.
    """
    from cosim.dynamics import VehicleParams

    p = params or VehicleParams()
    accel, brake = vehicle_limits(p)
    ds = track.length / len(track.s_nodes)
    v = friction_speed_profile(track.curvature, ds, p.mu, speed_cap_mps, accel, brake)
    return float(track.length / np.sum(ds / v))


# --------------------------------------------------------------------------------------------- families
Range = tuple[float, float]
FAMILY_DEFAULT: dict[str, float | Range] = {
    "length_m": (700.0, 1600.0),
    "corners": (4, 11),
    "min_radius_m": (10.0, 30.0),
    "max_radius_m": (40.0, 120.0),
    "min_straight_m": (10.0, 40.0),
    "right_turn_share": (0.0, 0.4),
    "lanes": (1, 3),
    "lane_width_m": (3.0, 3.75),
    "speed_mps": (20.0, 30.0),
}
"""The family of tracks training and the ``unseen_tracks`` suite draw from: per parameter of
:class:`TrackGenSpec`, a value or a ``(low, high)`` range drawn uniformly (integers inclusive)."""
_INT_FIELDS = ("corners", "lanes", "seed")


def family_spec(seed: int, family: dict[str, float | Range] | None = None) -> TrackGenSpec:
    """The track of a family with this seed: each ranged parameter drawn from the seed, then validated.

    A draw whose parameters cannot give a valid loop (:class:`TrackGenError`) or contradict each other
    is drawn again from the same seeded stream, so every seed gives one valid track.
    """
    fam = FAMILY_DEFAULT if family is None else {**FAMILY_DEFAULT, **family}
    unknown = sorted(set(fam) - set(TrackGenSpec.model_fields) - {"seed"})
    if unknown:
        raise ValueError(f"unknown track parameters {unknown} (known: {', '.join(TrackGenSpec.model_fields)})")
    rng = np.random.default_rng(np.random.SeedSequence([GENERATOR_VERSION, 1, int(seed)]))
    last: Exception | None = None
    for _ in range(50):
        values: dict[str, float | int] = {}
        for key in sorted(fam):
            v = fam[key]
            if isinstance(v, tuple | list):
                lo, hi = float(v[0]), float(v[1])
                values[key] = int(rng.integers(int(lo), int(hi) + 1)) if key in _INT_FIELDS else float(
                    rng.uniform(lo, hi))
            else:
                values[key] = v
        try:
            spec = TrackGenSpec.model_validate({**values, "seed": int(seed)})
            generate(spec)
            return spec
        except (ValueError, TrackGenError) as exc:  # pydantic's ValidationError is a ValueError
            last = exc
    raise TrackGenError(f"family seed {seed}: no valid track in 50 draws ({last})")


# --------------------------------------------------------------------------------------------- picture, CLI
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


_CLI_FIELDS = {  # option -> TrackGenSpec field
    "seed": "seed", "length": "length_m", "corners": "corners", "min_radius": "min_radius_m",
    "max_radius": "max_radius_m", "min_straight": "min_straight_m", "right_turn_share": "right_turn_share",
    "lanes": "lanes", "lane_width": "lane_width_m", "speed": "speed_mps", "clearance": "clearance_m",
}


def cmd_tracks_generate(args: argparse.Namespace) -> int:
    """``cosim tracks generate``: write ``<name>.net.xml``, its plain XML sources and ``<name>.png``."""
    import shutil

    from pydantic import ValidationError

    from cosim.runner import check_writable
    from cosim.scenario import validation_to_error
    from cosim.tracks import load_track

    given = {f: getattr(args, o) for o, f in _CLI_FIELDS.items() if getattr(args, o) is not None}
    try:
        spec = family_spec(args.seed or 0) if args.family else TrackGenSpec.model_validate(given)
        if args.family and len(given) > 1:
            spec = TrackGenSpec.model_validate({**spec.model_dump(), **given})
    except ValidationError as exc:
        raise validation_to_error("cosim tracks generate", exc) from None
    out = Path(args.out)
    check_writable(out)
    net = build(spec)
    track = load_track(net)
    src = net.parent.parent
    for f in (net, src / f"{spec.name}.nod.xml", src / f"{spec.name}.edg.xml"):
        shutil.copyfile(f, out / f.name)
    png = track_picture(track, out / f"{spec.name}.png")
    lay = generate(spec)
    print(f"{spec.name}: {track.length:.1f} m, {len(lay.corners)} corners (radii "
          f"{min(c.radius_m for c in lay.corners):.1f}-{max(c.radius_m for c in lay.corners):.1f} m, "
          f"{sum(c.turn_rad < 0 for c in lay.corners)} turning right), {spec.lanes} x {spec.lane_width_m:.2f} m, "
          f"{spec.speed_mps:g} m/s; friction-limited lap speed {friction_lap_speed(track):.1f} m/s")
    print(f"scenario: track = {{ generated = {json.dumps(spec.model_dump()).replace(':', ' =')} }}")
    print(f"wrote {out / net.name}, {png}")
    return 0


def add_tracks_command(sub: argparse._SubParsersAction) -> None:
    """Register ``cosim tracks generate`` on the CLI's subparsers."""
    p = sub.add_parser("tracks", help="procedural tracks")
    tsub = p.add_subparsers(dest="tracks_command", required=True)
    g = tsub.add_parser("generate", help="generate a closed loop: its SUMO net and a picture")
    d = TrackGenSpec()
    for opt, field in _CLI_FIELDS.items():
        info = TrackGenSpec.model_fields[field]
        typ = int if isinstance(getattr(d, field), int) else float
        g.add_argument(f"--{opt.replace('_', '-')}", dest=opt, type=typ, default=None,
                       help=f"{info.description} (default {getattr(d, field)})")
    g.add_argument("--family", action="store_true",
                   help="draw the parameters from the training family (cosim.trackgen.FAMILY_DEFAULT) by --seed")
    g.add_argument("--out", type=Path, required=True, help="output folder")
    g.set_defaults(func=cmd_tracks_generate)
