"""Geometric collision detection: oriented rectangles of the ego and each vehicle, events merged over steps.

SUMO's own collision check is lane based and reports false collisions for a laterally offset ego (and none
for a real overlap with its default ``teleport`` action), so the truth here is geometry: two bodies collide
when their oriented rectangles intersect (separating-axis test). Consecutive contact steps with the same
partner make one :class:`CollisionEvent`. The same module gives the nearest body-to-body gap and the
time-to-collision used by the monitor.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from cosim.records import constructor
from cosim.session import Neighbours

try:  # the compiled contacts (cosim/_step.c, built by pip install); the Python version otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

NO_GAP_M = 200.0  # nearest gap reported when no vehicle is in range [m]
NO_TTC_S = math.inf


@dataclass(frozen=True, slots=True)
class Box:
    """An oriented rectangle: centre (x, y) [m], heading yaw [rad], length and width [m]."""

    x: float
    y: float
    yaw: float
    length: float
    width: float

    def corners(self) -> tuple[tuple[float, float], ...]:
        """The four corners, counter-clockwise from front-left [m]."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hl, hw = 0.5 * self.length, 0.5 * self.width
        x, y = self.x, self.y
        return (
            (x + c * hl - s * hw, y + s * hl + c * hw),
            (x - c * hl - s * hw, y - s * hl + c * hw),
            (x - c * hl + s * hw, y - s * hl - c * hw),
            (x + c * hl + s * hw, y + s * hl - c * hw),
        )


_HALF_PI = math.pi / 2
_NEAR_TOUCH_M = 1e-6  # below this gap, the gap is recomputed edge by edge (the reference definition)

_Corners = tuple[tuple[float, float], ...]
_Axes = tuple[tuple[float, float], tuple[float, float]]


def _axes(yaw: float) -> _Axes:
    """The two separating-axis directions of a box with heading ``yaw`` (along, across)."""
    return (math.cos(yaw), math.sin(yaw)), (math.cos(yaw + _HALF_PI), math.sin(yaw + _HALF_PI))


def _separated(ca: _Corners, cb: _Corners, axes: _Axes) -> bool:
    """True when one of ``axes`` separates the two corner sets (touching is not separated)."""
    (a0x, a0y), (a1x, a1y), (a2x, a2y), (a3x, a3y) = ca
    (b0x, b0y), (b1x, b1y), (b2x, b2y), (b3x, b3y) = cb
    for ux, uy in axes:
        p0, p1, p2, p3 = a0x * ux + a0y * uy, a1x * ux + a1y * uy, a2x * ux + a2y * uy, a3x * ux + a3y * uy
        q0, q1, q2, q3 = b0x * ux + b0y * uy, b1x * ux + b1y * uy, b2x * ux + b2y * uy, b3x * ux + b3y * uy
        if max(p0, p1, p2, p3) < min(q0, q1, q2, q3) or max(q0, q1, q2, q3) < min(p0, p1, p2, p3):
            return True
    return False


def _overlap(ca: _Corners, axes_a: _Axes, cb: _Corners, axes_b: _Axes) -> bool:
    """Separating-axis test on precomputed corners and axes (a's axes first, as :func:`boxes_overlap`)."""
    return not (_separated(ca, cb, axes_a) or _separated(ca, cb, axes_b))


def boxes_overlap(a: Box, b: Box) -> bool:
    """Separating-axis test for two oriented rectangles: True when they intersect (touching counts)."""
    return _overlap(a.corners(), _axes(a.yaw), b.corners(), _axes(b.yaw))


def _point_segment_dist(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    abx, aby = bx - ax, by - ay
    t = ((px - ax) * abx + (py - ay) * aby) / max(abx * abx + aby * aby, 1e-12)
    t = min(max(t, 0.0), 1.0)
    return math.hypot(px - ax - t * abx, py - ay - t * aby)


def _edge_gap(ca: _Corners, cb: _Corners) -> float:
    """Smallest corner-to-edge distance between two separated rectangles [m] (the reference definition)."""
    best = math.inf
    for p, poly in ((ca, cb), (cb, ca)):
        for k in range(4):
            (ax, ay), (bx, by) = poly[k], poly[(k + 1) % 4]
            for px, py in p:
                best = min(best, _point_segment_dist(px, py, ax, ay, bx, by))
    return best


def _corner_gap(dx: float, dy: float, ca: float, sa: float, ahl: float, ahw: float,
                cb: float, sb: float, bhl: float, bhw: float) -> float:
    """Distance [m] from rectangle A to the nearest corner of rectangle B (not inside A).

    (dx, dy): B's centre minus A's [m]; (ca, sa), (cb, sb): cos/sin of the headings; half lengths/widths.
    Each corner of B is taken into A's frame, where its distance to A is hypot of the excess over the
    half extents.
    """
    px = ca * dx + sa * dy  # B's centre in A's frame
    py = ca * dy - sa * dx
    rc = cb * ca + sb * sa  # B's heading relative to A's
    rs = sb * ca - cb * sa
    ux, uy = rc * bhl, rs * bhl  # half length / half width vectors of B in A's frame
    vx, vy = -rs * bhw, rc * bhw
    hypot = math.hypot
    best = math.inf
    for qx, qy in ((px + ux + vx, py + uy + vy), (px - ux + vx, py - uy + vy),
                   (px - ux - vx, py - uy - vy), (px + ux - vx, py + uy - vy)):
        ex = (qx if qx >= 0.0 else -qx) - ahl
        ey = (qy if qy >= 0.0 else -qy) - ahw
        d = hypot(ex if ex > 0.0 else 0.0, ey if ey > 0.0 else 0.0)
        if d < best:
            best = d
    return best


def _rect_gap(dx: float, dy: float, ca: float, sa: float, ahl: float, ahw: float,
              cb: float, sb: float, bhl: float, bhw: float) -> float:
    """Distance [m] between two separated rectangles: nearest corner of either to the other."""
    g1 = _corner_gap(dx, dy, ca, sa, ahl, ahw, cb, sb, bhl, bhw)
    g2 = _corner_gap(-dx, -dy, cb, sb, bhl, bhw, ca, sa, ahl, ahw)
    return g1 if g1 < g2 else g2


def box_gap(a: Box, b: Box) -> float:
    """Shortest distance between the two bodies [m]; 0 when they overlap."""
    ca, cb = a.corners(), b.corners()
    if _overlap(ca, _axes(a.yaw), cb, _axes(b.yaw)):
        return 0.0
    gap = _rect_gap(b.x - a.x, b.y - a.y, math.cos(a.yaw), math.sin(a.yaw), abs(0.5 * a.length),
                    abs(0.5 * a.width), math.cos(b.yaw), math.sin(b.yaw), abs(0.5 * b.length), abs(0.5 * b.width))
    return gap if gap >= _NEAR_TOUCH_M else _edge_gap(ca, cb)


@dataclass(frozen=True, slots=True)
class Contact:
    """This step's proximity figures: partners in contact, nearest gap [m] and time-to-collision [s].

    ``gaps`` holds every neighbour's body-to-body gap [m] in the order of ``Neighbours.ids``.
    """

    partners: tuple[str, ...]
    nearest_gap_m: float
    nearest_id: str
    ttc_s: float
    rel_speeds: tuple[float, ...]
    gaps: tuple[float, ...] = ()
    contact_types: tuple[str, ...] = ()  # one of CONTACT_TYPES per partner


_new_contact = constructor(Contact)

CONTACT_TYPES = ("ego_front", "ego_rear", "side")
"""``ego_front``: the ego's front into the other's rear; ``ego_rear``: the other's front into the ego's rear;
``side``: any contact on a flank (side-swipe, a cut-in's door into the ego's corner)."""


def contact_type(fwd_m: float, left_m: float, ego_half_len: float, ego_half_wid: float,
                 other_half_len: float, other_half_wid: float) -> str:
    """Classify a contact by where the other's centre lies in the ego's frame (forward, left [m]).

    The offsets are scaled by the reach of the two bodies along each axis (sum of half lengths, sum of half
    widths): a larger longitudinal share is a front or rear contact, otherwise a side contact.
    """
    lon = abs(fwd_m) / max(ego_half_len + other_half_len, 1e-6)
    lat = abs(left_m) / max(ego_half_wid + other_half_wid, 1e-6)
    if lon >= lat:
        return "ego_front" if fwd_m > 0 else "ego_rear"
    return "side"


def check_contacts(ego: Box, ego_vx: float, ego_vy: float, nb: Neighbours, exact_margin_m: float = 10.0) -> Contact:
    """Contacts, nearest gap and time-to-collision of the ego against its neighbours.

    Bodies are tested exactly (separating axes, polygon distance) for every vehicle whose centre is within
    the two half-diagonals plus ``exact_margin_m``; farther away the gap is the centre distance minus the
    two half-diagonals (a lower bound, off by at most a few metres at distances where it does not matter).
    ``ego_vx``/``ego_vy`` are world-frame velocities [m/s]. Time-to-collision is the gap divided by the
    closing speed along the line of centres, over the vehicles closing in.

    Runs the compiled port (cosim/_step.c, bit-identical) when it is built; it hands back to
    :func:`_check_contacts_py` for what it does not cover (non-finite values, bodies within 1e-6 m).
    """
    if _step is not None:
        out = _step.contacts(ego.x, ego.y, ego.yaw, ego.length, ego.width, ego_vx, ego_vy, nb.x, nb.y, nb.yaw,
                             nb.speed, nb.length, nb.width, exact_margin_m)
        if out is not None:
            gaps, idx, rel, kinds, best_gap, best_i, ttc = out
            ids = nb.ids
            return _new_contact(tuple([ids[i] for i in idx]), best_gap, ids[best_i] if best_i >= 0 else "", ttc,
                                tuple(rel), gaps, tuple([CONTACT_TYPES[k] for k in kinds]))
    return _check_contacts_py(ego, ego_vx, ego_vy, nb, exact_margin_m)


def _check_contacts_py(ego: Box, ego_vx: float, ego_vy: float, nb: Neighbours,
                       exact_margin_m: float = 10.0) -> Contact:
    """:func:`check_contacts` in plain Python floats (see Neighbours): the reference and the fallback."""
    partners: list[str] = []
    rel: list[float] = []
    types: list[str] = []
    gaps: list[float] = []
    best_gap, best_id, ttc = NO_GAP_M, "", NO_TTC_S
    ex, ey = ego.x, ego.y
    ego_half_diag = 0.5 * math.hypot(ego.length, ego.width)
    cos, sin, hypot = math.cos, math.sin, math.hypot
    # the ego's side of the exact test, computed once (lazily: most steps test nobody exactly)
    ego_corners: _Corners | None = None
    ego_axes = _axes(ego.yaw)
    (eca, esa), _ = ego_axes
    ehl, ehw = abs(0.5 * ego.length), abs(0.5 * ego.width)
    for vid, ox, oy, oyaw, ospeed, olen, owid in zip(nb.ids, nb.x, nb.y, nb.yaw, nb.speed, nb.length, nb.width,
                                                    strict=True):
        dx, dy = ox - ex, oy - ey
        dist = hypot(dx, dy)
        reach = ego_half_diag + 0.5 * hypot(olen, owid)
        oc, os_ = cos(oyaw), sin(oyaw)
        rvx, rvy = ospeed * oc - ego_vx, ospeed * os_ - ego_vy
        if dist <= reach + exact_margin_m:
            # farther apart than the two circumscribed circles: disjoint, no separating-axis test needed
            gap = 1.0 if dist > reach + _NEAR_TOUCH_M else -1.0
            if gap < 0.0:
                if ego_corners is None:
                    ego_corners = ego.corners()
                other = Box(ox, oy, oyaw, olen, owid)
                if _overlap(ego_corners, ego_axes, other.corners(), _axes(oyaw)):
                    gap = 0.0
            if gap != 0.0:
                gap = _rect_gap(dx, dy, eca, esa, ehl, ehw, oc, os_, abs(0.5 * olen), abs(0.5 * owid))
                if gap < _NEAR_TOUCH_M:  # (nearly) touching: the reference definition decides
                    gap = box_gap(ego, Box(ox, oy, oyaw, olen, owid))
            if gap <= 0.0:
                partners.append(vid)
                rel.append(hypot(rvx, rvy))
                types.append(contact_type(eca * dx + esa * dy, eca * dy - esa * dx, ehl, ehw,
                                          abs(0.5 * olen), abs(0.5 * owid)))
        else:
            gap = dist - reach
        gaps.append(gap)
        if gap < best_gap:
            best_gap, best_id = gap, vid
        closing = -(dx * rvx + dy * rvy) / (1e-6 if 1e-6 > dist else dist)  # > 0 when approaching [m/s]
        if closing > 1e-3:
            t = gap / closing
            if t < ttc:
                ttc = t
    return Contact(tuple(partners), best_gap, best_id, ttc, tuple(rel), tuple(gaps), tuple(types))


@dataclass(frozen=True, slots=True)
class CollisionEvent:
    """One collision: partner id, start time [s], steps in contact, impact speed and contact type.

    ``rel_speed_mps`` is the impact speed: the magnitude of the two bodies' relative velocity at the first
    contact step [m/s]. ``contact_type`` is one of :data:`CONTACT_TYPES`, at the first contact step.
    ``other_vclass``, ``other_length_m``, ``other_width_m``: the partner's SUMO class and body [m] ("" and
    NaN when unknown).
    """

    partner: str
    time_s: float
    steps: int
    rel_speed_mps: float
    sumo_confirmed: bool
    contact_type: str = ""
    other_vclass: str = ""
    other_length_m: float = math.nan
    other_width_m: float = math.nan


@dataclass(frozen=True, slots=True)
class OffroadEvent:
    """The ego's centre left the road: start time [s], steps off, largest |trackPos| reached."""

    time_s: float
    steps: int
    max_abs_track_pos: float


class EventMonitor:
    """Merges per-step contacts into collision events and per-step off-road flags into off-road events."""

    def __init__(self, vclass_of: Mapping[str, str] | None = None) -> None:
        self._vclass_of = vclass_of if vclass_of is not None else {}  # partner id -> SUMO vehicle class
        self._open: dict[str, list] = {}
        self._offroad: list | None = None
        self.collisions: list[CollisionEvent] = []
        self.offroads: list[OffroadEvent] = []
        self.sumo_reports = 0

    def update(self, time_s: float, contact: Contact, sumo_partners: list[str], track_pos: float,
               nb: Neighbours | None = None) -> tuple[bool, bool]:
        """Feed one step (``nb``: this step's neighbours, for the partners' bodies); returns (new collision
        this step, new off-road event this step)."""
        self.sumo_reports += len(sumo_partners)
        if not contact.partners and not self._open and self._offroad is None and not abs(track_pos) > 1.0:
            return False, False  # the usual step: nothing in contact, on the road, no event open
        new_col = False
        now = dict(zip(contact.partners, contact.rel_speeds, strict=True))
        kinds = dict(zip(contact.partners, contact.contact_types, strict=False))
        for pid in list(self._open):
            if pid not in now:
                self._close_collision(pid)
        for pid, rel in now.items():
            if pid in self._open:
                self._open[pid][2] += 1
                self._open[pid][4] = self._open[pid][4] or pid in sumo_partners
            else:
                self._open[pid] = [pid, time_s, 1, rel, pid in sumo_partners, kinds.get(pid, ""),
                                   *self._body(pid, nb)]
                new_col = True
        off = abs(track_pos) > 1.0
        new_off = False
        if off and self._offroad is None:
            self._offroad = [time_s, 1, abs(track_pos)]
            new_off = True
        elif off and self._offroad is not None:
            self._offroad[1] += 1
            self._offroad[2] = max(self._offroad[2], abs(track_pos))
        elif not off and self._offroad is not None:
            self._close_offroad()
        return new_col, new_off

    def _body(self, pid: str, nb: Neighbours | None) -> tuple[str, float, float]:
        """The partner's class and body (length, width) [m] as SUMO has them."""
        k = nb.ids.index(pid) if nb is not None and pid in nb.ids else -1
        size = (nb.length[k], nb.width[k]) if nb is not None and k >= 0 else (math.nan, math.nan)
        return self._vclass_of.get(pid, ""), float(size[0]), float(size[1])

    def _close_collision(self, pid: str) -> None:
        self.collisions.append(CollisionEvent(*self._open.pop(pid)))

    def _close_offroad(self) -> None:
        assert self._offroad is not None
        t, n, m = self._offroad
        self.offroads.append(OffroadEvent(t, n, m))
        self._offroad = None

    def finish(self) -> None:
        """Close the events still open at the end of the episode."""
        for pid in list(self._open):
            self._close_collision(pid)
        if self._offroad is not None:
            self._close_offroad()
        self.collisions.sort(key=lambda e: e.time_s)

    @property
    def n_collisions(self) -> int:
        return len(self.collisions) + len(self._open)

    @property
    def n_offroad(self) -> int:
        return len(self.offroads) + (self._offroad is not None)


def collision_columns(events: list[CollisionEvent]) -> dict[str, float | int]:
    """Summary columns of a run's collisions: ``impact_speed_max_mps`` and ``impact_speed_sum_mps``, the
    largest and the sum of the impact speeds (:attr:`CollisionEvent.rel_speed_mps`; 0 without a collision),
    and ``collisions_<type>`` counts for each of :data:`CONTACT_TYPES`."""
    speeds = [e.rel_speed_mps for e in events]
    out: dict[str, float | int] = {"impact_speed_max_mps": max(speeds, default=0.0),
                                   "impact_speed_sum_mps": math.fsum(speeds)}
    for kind in CONTACT_TYPES:
        out[f"collisions_{kind}"] = sum(e.contact_type == kind for e in events)
    return out


def collisions_by_vclass(events: list[CollisionEvent]) -> str:
    """The summary's ``collision_vclasses``: ``class:count`` of the partners, space separated, sorted by class
    ("" without a collision; ``?`` for a partner of unknown class)."""
    counts: dict[str, int] = {}
    for e in events:
        counts[e.other_vclass or "?"] = counts.get(e.other_vclass or "?", 0) + 1
    return " ".join(f"{k}:{counts[k]}" for k in sorted(counts))
