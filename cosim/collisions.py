"""Geometric collision detection: oriented rectangles of the ego and each vehicle, events merged over steps.

SUMO's own collision check is lane based and reports false collisions for a laterally offset ego (and none
for a real overlap with its default ``teleport`` action), so the truth here is geometry: two bodies collide
when their oriented rectangles intersect (separating-axis test). Consecutive contact steps with the same
partner make one :class:`CollisionEvent`. The same module gives the nearest body-to-body gap and the
time-to-collision used by the monitor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.session import Neighbours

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


def boxes_overlap(a: Box, b: Box) -> bool:
    """Separating-axis test for two oriented rectangles: True when they intersect (touching counts)."""
    ca, cb = a.corners(), b.corners()
    for yaw in (a.yaw, a.yaw + math.pi / 2, b.yaw, b.yaw + math.pi / 2):
        ux, uy = math.cos(yaw), math.sin(yaw)
        pa = [px * ux + py * uy for px, py in ca]
        pb = [px * ux + py * uy for px, py in cb]
        if max(pa) < min(pb) or max(pb) < min(pa):
            return False
    return True


def _point_segment_dist(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    abx, aby = bx - ax, by - ay
    t = ((px - ax) * abx + (py - ay) * aby) / max(abx * abx + aby * aby, 1e-12)
    t = min(max(t, 0.0), 1.0)
    return math.hypot(px - ax - t * abx, py - ay - t * aby)


def box_gap(a: Box, b: Box) -> float:
    """Shortest distance between the two bodies [m]; 0 when they overlap."""
    if boxes_overlap(a, b):
        return 0.0
    ca, cb = a.corners(), b.corners()
    best = math.inf
    for p, poly in ((ca, cb), (cb, ca)):
        for k in range(4):
            (ax, ay), (bx, by) = poly[k], poly[(k + 1) % 4]
            for px, py in p:
                best = min(best, _point_segment_dist(px, py, ax, ay, bx, by))
    return best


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


def check_contacts(ego: Box, ego_vx: float, ego_vy: float, nb: Neighbours, exact_margin_m: float = 10.0) -> Contact:
    """Contacts, nearest gap and time-to-collision of the ego against its neighbours.

    Bodies are tested exactly (separating axes, polygon distance) for every vehicle whose centre is within
    the two half-diagonals plus ``exact_margin_m``; farther away the gap is the centre distance minus the
    two half-diagonals (a lower bound, off by at most a few metres at distances where it does not matter).
    ``ego_vx``/``ego_vy`` are world-frame velocities [m/s]. Time-to-collision is the gap divided by the
    closing speed along the line of centres, over the vehicles closing in. Plain floats (see Neighbours).
    """
    partners: list[str] = []
    rel: list[float] = []
    gaps: list[float] = []
    best_gap, best_id, ttc = NO_GAP_M, "", NO_TTC_S
    ego_half_diag = 0.5 * math.hypot(ego.length, ego.width)
    cos, sin, hypot = math.cos, math.sin, math.hypot
    for i, vid in enumerate(nb.ids):
        ox, oy, oyaw, ospeed = nb.x[i], nb.y[i], nb.yaw[i], nb.speed[i]
        dx, dy = ox - ego.x, oy - ego.y
        dist = hypot(dx, dy)
        reach = ego_half_diag + 0.5 * hypot(nb.length[i], nb.width[i])
        rvx, rvy = ospeed * cos(oyaw) - ego_vx, ospeed * sin(oyaw) - ego_vy
        if dist <= reach + exact_margin_m:
            gap = box_gap(ego, Box(ox, oy, oyaw, nb.length[i], nb.width[i]))
            if gap <= 0.0:
                partners.append(vid)
                rel.append(hypot(rvx, rvy))
        else:
            gap = dist - reach
        gaps.append(gap)
        if gap < best_gap:
            best_gap, best_id = gap, vid
        closing = -(dx * rvx + dy * rvy) / max(dist, 1e-6)  # > 0 when approaching [m/s]
        if closing > 1e-3 and gap / closing < ttc:
            ttc = gap / closing
    return Contact(tuple(partners), best_gap, best_id, ttc, tuple(rel), tuple(gaps))


@dataclass(frozen=True, slots=True)
class CollisionEvent:
    """One collision: partner id, start time [s], steps in contact, relative speed at first contact [m/s]."""

    partner: str
    time_s: float
    steps: int
    rel_speed_mps: float
    sumo_confirmed: bool


@dataclass(frozen=True, slots=True)
class OffroadEvent:
    """The ego's centre left the road: start time [s], steps off, largest |trackPos| reached."""

    time_s: float
    steps: int
    max_abs_track_pos: float


class EventMonitor:
    """Merges per-step contacts into collision events and per-step off-road flags into off-road events."""

    def __init__(self) -> None:
        self._open: dict[str, list] = {}
        self._offroad: list | None = None
        self.collisions: list[CollisionEvent] = []
        self.offroads: list[OffroadEvent] = []
        self.sumo_reports = 0

    def update(self, time_s: float, contact: Contact, sumo_partners: list[str], track_pos: float) -> tuple[bool, bool]:
        """Feed one step; returns (new collision this step, new off-road event this step)."""
        self.sumo_reports += len(sumo_partners)
        new_col = False
        now = dict(zip(contact.partners, contact.rel_speeds, strict=True))
        for pid in list(self._open):
            if pid not in now:
                self._close_collision(pid)
        for pid, rel in now.items():
            if pid in self._open:
                self._open[pid][2] += 1
                self._open[pid][4] = self._open[pid][4] or pid in sumo_partners
            else:
                self._open[pid] = [pid, time_s, 1, rel, pid in sumo_partners]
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

    def _close_collision(self, pid: str) -> None:
        p, t, n, rel, conf = self._open.pop(pid)
        self.collisions.append(CollisionEvent(p, t, n, rel, conf))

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
