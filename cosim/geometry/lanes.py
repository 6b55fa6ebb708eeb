"""Lane topology along the loop: the SUMO edges the axis passes, their lanes, widths, speeds and permissions.

Units: metres, m/s. Lane 0 is the rightmost lane (SUMO's convention); a lane's SUMO id is ``edge_index``.
The width and the lane count may change along the loop (2 lanes feeding 1): every query takes the arc
length ``s`` [m] at which it is asked, or falls back to the narrowest cross-section.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

from cosim.geometry.frame import TrackFrame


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


def scale_pieces(piece_specs: list[tuple[float, str, bool, float, tuple[float, ...]]] | list[Piece],
                 raw_len: float, length: float) -> tuple[Piece, ...]:
    """The pieces on the resampled axis: each raw start arc length [m] scaled by ``length / raw_len``, each
    piece ending where the next begins (the last one at the end of the loop)."""
    scale = length / raw_len
    pieces = []
    specs = [p if isinstance(p, Piece) else Piece(p[0], p[0], p[1], p[2], p[3], p[4]) for p in piece_specs]
    for j, p in enumerate(specs):
        s1 = specs[j + 1].s0 if j + 1 < len(specs) else raw_len
        pieces.append(Piece(p.s0 * scale, s1 * scale, p.edge, p.internal, p.speed, p.lane_lengths,
                            p.lane_widths, p.allowed))
    return tuple(pieces)


class LaneTopology(TrackFrame):
    """The lane part of :class:`cosim.geometry.Track`: pieces (edge stretches along s) and lane queries.

    Set up by :meth:`_init_lanes`; ``lanes`` (the fewest of any edge) and ``lane_width`` [m] (of the
    narrowest cross-section) are set by the track.
    """

    lanes: int
    lane_width: float

    def _init_lanes(self, pieces: tuple[Piece, ...]) -> None:
        """Store the pieces and the loop's speed limits [m/s] (length-weighted mean of the edges, and max)."""
        self.pieces = pieces
        normal_pieces = [p for p in pieces if not p.internal]
        tot = sum(p.s1 - p.s0 for p in normal_pieces)
        self.max_speed_limit = max(p.speed for p in pieces)
        self.speed_limit = min(sum(p.speed * (p.s1 - p.s0) for p in normal_pieces) / tot, self.max_speed_limit)
        self._piece_starts = [p.s0 for p in pieces]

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
