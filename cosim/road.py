"""Road friction along the loop: SUMO's lane ``friction`` from the net, then the scenario's stretches.

The road friction coefficient mu_road [-] is piecewise constant over the loop's arc length s [m]:

1. the net's own lane attribute ``friction`` (SUMO >= 1.15; set with netedit, ``netconvert
   --default.friction`` or by hand; 1 where unset), per edge the lowest of its lanes' (a car may be on any);
2. ``[[road.friction]]`` stretches of the scenario on top, by arc length (``from_s_m``, ``to_s_m``; a
   stretch with ``from_s_m > to_s_m`` crosses the loop's start) or by edge ids; a later stretch wins.

The ego's tyre-road friction is ``[ego.vehicle] mu`` x mu_road at the ego's centre (:meth:`FrictionMap.mu_at`);
the world integrates each step with it. :class:`FrictionAhead` is the sensor of mu_road ahead of the ego.
"""

from __future__ import annotations

import bisect
import functools
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from cosim.scenario.errors import ScenarioError

if TYPE_CHECKING:
    from cosim.geometry import Track
    from cosim.scenario import Scenario
    from cosim.sensors import Frame, TorcsSensors

DRY_MU = 1.0  # SUMO's default lane friction: dry asphalt [-]


@dataclass(frozen=True)
class FrictionMap:
    """mu_road [-] over the loop: ``mus[i]`` from ``starts[i]`` [m] to the next start (the last to ``length``)."""

    starts: tuple[float, ...]
    mus: tuple[float, ...]
    length: float

    @property
    def uniform(self) -> bool:
        """True when the whole loop has one friction."""
        return len(set(self.mus)) <= 1

    def mu_at(self, s: float) -> float:
        """mu_road at arc length ``s`` [m] (taken modulo the loop length)."""
        i = bisect.bisect_right(self.starts, s % self.length) - 1
        return self.mus[max(i, 0)]

    def ahead(self, s: float, distances_m: tuple[float, ...]) -> np.ndarray:
        """mu_road at each distance [m] ahead of arc length ``s`` [m] along the loop."""
        return np.array([self.mu_at(s + d) for d in distances_m], dtype=float)


@functools.lru_cache(maxsize=32)
def _net_lane_friction(net_file: str, mtime_ns: int) -> dict[str, float]:
    """Lane id -> ``friction`` of every lane of the net that sets one (streamed, the net may be large)."""
    out: dict[str, float] = {}
    for _, el in ET.iterparse(net_file, events=("end",)):
        if el.tag == "lane":
            f = el.get("friction")
            if f is not None:
                try:
                    out[el.get("id", "")] = float(f)
                except ValueError:
                    out[el.get("id", "")] = math.nan  # not a number: refused by net_edge_friction
        elif el.tag in ("edge", "junction", "connection"):
            el.clear()
    return out


def net_edge_friction(track: Track, src: str) -> dict[str, float]:
    """Edge id -> the lowest lane ``friction`` of the edge, for the edges of the net that set one.

    A friction the co-simulation cannot drive on (not finite, <= 0) is a scenario error naming the lane.
    """
    path = Path(track.net_file)
    lanes = _net_lane_friction(str(path), path.stat().st_mtime_ns)
    out: dict[str, float] = {}
    for lane, mu in lanes.items():
        if not (math.isfinite(mu) and mu > 0.0):
            raise ScenarioError(str(path), f"lane {lane} friction", f"{mu} is not a road friction (a number > 0)")
        edge = lane.rsplit("_", 1)[0]
        out[edge] = min(mu, out.get(edge, math.inf))
    return out


def _intervals(scn: Scenario, track: Track, src: str) -> list[tuple[float, float, float]]:
    """The scenario's stretches as (from, to, mu) arc-length intervals within [0, L] (wrapping split)."""
    L, out = track.length, []
    ends = [p.s0 for p in track.pieces[1:]] + [L]
    for k, st in enumerate(scn.road.friction):
        if st.edges is not None:
            missing = [e for e in st.edges if e not in track.edges]
            if missing:
                raise ScenarioError(src, f"road.friction[{k}].edges", f"edge {missing[0]!r} is not on the loop "
                                    f"(loop edges: {', '.join(track.edges[:8])}{' ...' if len(track.edges) > 8 else ''})")
            out += [(p.s0, e, st.mu) for p, e in zip(track.pieces, ends, strict=True) if p.edge in st.edges]
            continue
        assert st.from_s_m is not None and st.to_s_m is not None
        for name, v in (("from_s_m", st.from_s_m), ("to_s_m", st.to_s_m)):
            if v > L:
                raise ScenarioError(src, f"road.friction[{k}].{name}",
                                    f"{v} m is outside the loop (length {L:.1f} m)")
        if st.from_s_m < st.to_s_m:
            out.append((st.from_s_m, st.to_s_m, st.mu))
        else:  # crosses the loop's start
            out += [(st.from_s_m, L, st.mu), (0.0, st.to_s_m, st.mu)]
    return out


def friction_map(scn: Scenario, track: Track) -> FrictionMap:
    """The loop's friction: the net's lane friction per piece, the scenario's stretches on top."""
    src = scn.source or scn.name
    net = net_edge_friction(track, src)
    L = track.length
    base = [(p.s0, net.get(p.edge, DRY_MU)) for p in track.pieces]  # an internal piece: its next edge's
    stretches = _intervals(scn, track, src)
    cuts = sorted({0.0, *(s for s, _ in base), *(a for a, _, _ in stretches), *(b for _, b, _ in stretches)} - {L})
    starts: list[float] = []
    mus: list[float] = []
    for i, a in enumerate(cuts):
        b = cuts[i + 1] if i + 1 < len(cuts) else L
        mid = 0.5 * (a + b)
        mu = base[max(bisect.bisect_right([s for s, _ in base], mid) - 1, 0)][1]
        for lo, hi, m in stretches:  # later stretches win
            if lo <= mid < hi:
                mu = m
        if not mus or mu != mus[-1]:
            starts.append(a)
            mus.append(mu)
    return FrictionMap(tuple(starts), tuple(mus), L)


# ------------------------------------------------------------------------------------------ the sensor
FRICTION_DISTANCES_M: tuple[float, ...] = (0.0, 10.0, 25.0, 50.0, 100.0, 150.0)


@dataclass(frozen=True)
class FrictionAhead:
    """mu_road [-] at ``distances_m`` ahead of the ego's projection on the loop (index 0: under the car).

    Stands in for a road-friction estimate (see the README): real cars infer it from wheel slip, from the
    tyre forces the steering and braking systems measure, from cameras, and from other cars' reports.
    Reading: ``TorcsSensors.readings["friction_ahead"]``; encoded as is (mu is of order 1).
    """

    distances_m: tuple[float, ...] = FRICTION_DISTANCES_M
    name: str = "friction_ahead"

    @property
    def layout(self) -> tuple[str, ...]:
        return tuple(f"mu_{d:g}m" for d in self.distances_m)

    def measure(self, frame: Frame) -> np.ndarray:
        if frame.friction is None:
            return np.full(len(self.distances_m), DRY_MU)
        return frame.friction.ahead(frame.proj.s, self.distances_m)

    def encode(self, s: TorcsSensors) -> np.ndarray:
        return np.asarray(s.readings[self.name], dtype=float)


FRICTION_AHEAD = FrictionAhead()
"""The friction-ahead sensor at :data:`FRICTION_DISTANCES_M`."""
