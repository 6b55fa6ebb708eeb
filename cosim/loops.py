"""The automatic loop through a net: a proper circuit the ego can drive, found when a scenario gives no ``loop_edges``.

A circuit here is a closed sequence of normal edges, each leading to the next through one of SUMO's
connections, that

* makes no U-turn: an edge is never followed by its reverse (the edge from its end node back to its start
  node, netconvert's turnaround), so a grid of two-way streets is driven around its blocks, not out and
  back along one street;
* makes no turn tighter than the ego can drive: the junction passage from one edge to the next (SUMO's
  internal lanes) has a mean radius ``R = L_via / |dpsi|`` (``L_via`` [m] the mean length of the via lanes,
  ``dpsi`` [rad] the change of heading from the end of the edge to the start of the next) and a road of
  width ``W`` [m] (the narrower of the two edges); the ego's centre may use ``W_e = W - ego width`` of it.
  The widest arc through the turn within that band, the out-in-out line from the outer edge of the band to
  its inner edge at the apex and back, has the radius ``R_line = R - W_e / 2 + W_e / (1 - cos(dpsi / 2))``;
  the turn is drivable when ``R_line`` is at least ``min_radius_m`` (small kinks where a curved road's edges
  meet always are; a U-turn never is). The default ``min_radius_m`` is the kinematic turning radius of the
  default ego, ``wheelbase / tan(max_steer)`` (6.8 m, :class:`cosim.dynamics.VehicleParams`; ego width
  1.8 m). It is what the ego can drive, not the line a given controller takes (those that follow the lane
  centre need ``R`` itself); a connection without internal lanes is not checked;
* passes each junction (node) once.

Of all such circuits the **longest** (total edge length [m]) is taken; among equally long ones the one with
the fewest turns (a passage whose heading changes by more than ``TURN_DEG``), i.e. the most regular one; then
the first found (the search order is the net's file order, so the result is deterministic). The search is
exhaustive up to ``MAX_EXPANSIONS`` partial paths; beyond that the longest circuit found so far is taken.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sumolib

from cosim.dynamics import VehicleParams

MAX_EXPANSIONS = 200_000
TURN_DEG = 30.0  # a junction passage turning more than this counts as a turn (the tie-break) [deg]
_DEFAULT = VehicleParams()
DEFAULT_MIN_RADIUS_M = _DEFAULT.wheelbase / math.tan(_DEFAULT.max_steer)
"""The default ego's kinematic turning radius [m]: wheelbase / tan(max road-wheel angle)."""
DEFAULT_EGO_WIDTH_M = _DEFAULT.width


class NoCircuitError(ValueError):
    """The net has no circuit under the rules of this module; the message says why and what to do."""


@dataclass(frozen=True)
class Passage:
    """One edge-to-edge connection the circuit may use: the next edge, its turn [rad], mean radius [m] and the
    road's width there [m]."""

    to: str
    turn_rad: float
    radius_m: float
    width_m: float


def _heading(shape: list[tuple[float, float]], at_end: bool) -> float:
    (x0, y0), (x1, y1) = (shape[-2], shape[-1]) if at_end else (shape[0], shape[1])
    return math.atan2(y1 - y0, x1 - x0)


def passage(net: sumolib.net.Net, edge: sumolib.net.edge.Edge, nxt: sumolib.net.edge.Edge) -> Passage:
    """The turn and mean radius of the junction passage from ``edge`` to ``nxt`` (inf radius when straight
    or when the net has no internal lanes there; the via length is the mean over the lanes' connections)."""
    a = _heading(edge.getLanes()[0].getShape(), at_end=True)
    b = _heading(nxt.getLanes()[0].getShape(), at_end=False)
    turn = math.remainder(b - a, 2.0 * math.pi)
    width = min(sum(ln.getWidth() for ln in edge.getLanes()), sum(ln.getWidth() for ln in nxt.getLanes()))
    conns = edge.getOutgoing().get(nxt, [])
    vias = [c.getViaLaneID() for c in conns if c.getViaLaneID()]
    if not vias or abs(turn) < 1e-3:
        return Passage(nxt.getID(), turn, math.inf, width)
    length = sum(_via_length(net, v) for v in vias) / len(vias)
    return Passage(nxt.getID(), turn, length / abs(turn), width)


def _via_length(net: sumolib.net.Net, via: str) -> float:
    """Length [m] of a junction passage's internal lanes: the via lane and the internal lanes chained after it."""
    total, lane_id = 0.0, via
    for _ in range(8):
        lane = net.getLane(lane_id)
        total += lane.getLength()
        nxt = [c.getViaLaneID() for c in lane.getOutgoing() if c.getViaLaneID()]
        if not nxt:
            break
        lane_id = nxt[0]
    return total


def is_reverse(a: sumolib.net.edge.Edge, b: sumolib.net.edge.Edge) -> bool:
    """True when ``b`` leads back from ``a``'s end node to its start node (a U-turn)."""
    return b.getFromNode() is a.getToNode() and b.getToNode() is a.getFromNode()


def line_radius(p: Passage, ego_width_m: float = DEFAULT_EGO_WIDTH_M) -> float:
    """The radius [m] of the out-in-out line through passage ``p`` (module docstring); 0 for a U-turn."""
    if math.isinf(p.radius_m):
        return math.inf
    half = 0.5 * abs(p.turn_rad)
    if half >= 0.5 * math.pi - 1e-6:
        return 0.0
    band = max(p.width_m - ego_width_m, 0.0)
    return max(p.radius_m - 0.5 * band, 0.0) + band / (1.0 - math.cos(half))


def drivable(p: Passage, min_radius_m: float, ego_width_m: float = DEFAULT_EGO_WIDTH_M) -> bool:
    """Whether an ego of turning radius ``min_radius_m`` [m] can drive passage ``p`` (module docstring)."""
    return p.radius_m >= min_radius_m or line_radius(p, ego_width_m) >= min_radius_m


def passages(net: sumolib.net.Net, min_radius_m: float) -> dict[str, list[Passage]]:
    """For each normal edge, the passages a circuit may take: no U-turn, radius at least ``min_radius_m``."""
    out: dict[str, list[Passage]] = {}
    for e in net.getEdges():
        if e.getFunction() == "internal":
            continue
        ok = []
        for nxt in e.getOutgoing():
            if nxt.getFunction() == "internal" or is_reverse(e, nxt):
                continue
            p = passage(net, e, nxt)
            if drivable(p, min_radius_m):
                ok.append(p)
        out[e.getID()] = ok
    return out


def find_circuit(net: sumolib.net.Net, min_radius_m: float = DEFAULT_MIN_RADIUS_M,
                 max_expansions: int = MAX_EXPANSIONS) -> list[str]:
    """The longest circuit (module docstring), as edge ids starting at its first edge in file order.

    Raises NoCircuitError when there is none."""
    succ = passages(net, min_radius_m)
    order = {eid: k for k, eid in enumerate(succ)}
    length = {eid: net.getEdge(eid).getLength() for eid in succ}
    to_node = {eid: net.getEdge(eid).getToNode().getID() for eid in succ}
    turn_rad = math.radians(TURN_DEG)
    best: tuple[float, int, list[str]] = (0.0, 0, [])
    expansions = 0
    for start in order:  # circuits whose smallest-order edge is `start`
        stack = [(start, [start], frozenset({to_node[start]}), length[start], 0)]
        while stack and expansions < max_expansions:
            cur, path, nodes, total, turns = stack.pop()
            expansions += 1
            for p in succ[cur]:
                t = turns + (abs(p.turn_rad) > turn_rad)
                if p.to == start:
                    key = (round(total, 1), -t)
                    if key > (round(best[0], 1), -best[1]):
                        best = (total, t, path)
                elif order[p.to] > order[start] and to_node[p.to] not in nodes:
                    stack.append((p.to, [*path, p.to], nodes | {to_node[p.to]}, total + length[p.to], t))
    if not best[2]:
        raise NoCircuitError(
            f"no circuit without U-turns or turns tighter than R {min_radius_m:.1f} m that passes each junction "
            "once; give the loop's edges in the scenario's loop_edges")
    return best[2]
