"""Traffic lights along the loop: SUMO's signal programs read where the ego's path crosses them.

SUMO runs the net's signal programs (``tlLogic``) itself, as in any SUMO run; the co-simulation only reads
them. A **stop line** is where an edge of the loop ends at a junction whose connection to the loop's next
edge is signal-controlled (``tl`` and ``linkIndex`` of the net's ``<connection>``); its arc position
``s_m`` [m] on the track is the end of that edge (the start of the junction passage). The ego's state at a
stop line is the signal of the link from the ego's lane (the lane under its lateral offset on the approach
edge; the nearest lane with a link to the next edge when that one has none): SUMO's
``trafficlight.getRedYellowGreenState`` at ``linkIndex``, classified as

* green (``G``, ``g``; also ``o`` / ``O`` / ``s``: signal off or a stop sign, no light to obey): 0,
* amber (``y``, ``Y``): 1,
* red (``r``, ``R``, and ``u``, red-amber, which still forbids entering): 2,

and the time to its next switch [s] is ``getNextSwitch - now`` (SUMO's plan: exact for static programs,
its current estimate for actuated ones). The ego is placed with moveToXY, so SUMO's ``vehicle.getNextTLS``
is not used: the stop lines come from the track's own edge sequence.

**Red-light violation**: the ego's front bumper (its centre plus half its length along the track) passes a
stop line during a step while the ego's signal there is red.

:data:`SIGNAL_AHEAD` is the sensor (:class:`cosim.sensors.Sensor`) a controller requests to see the next
signal: ``(distance [m] from the front bumper to the stop line, state code, time to switch [s])``; with no
signal within ``SENSOR_RANGE_M`` ahead: ``(SENSOR_RANGE_M, 0, NaN)``; NaN time where SUMO gives none.
"""

from __future__ import annotations

import bisect
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import sumolib

from cosim.sensors import SENSOR_RANGE_M, Frame, TorcsSensors
from cosim.tracks import TrackError

if TYPE_CHECKING:
    from cosim.geometry import Track

GREEN, AMBER, RED = 0, 1, 2
_CLASS = {"G": GREEN, "g": GREEN, "o": GREEN, "O": GREEN, "s": GREEN, "y": AMBER, "Y": AMBER,
          "r": RED, "R": RED, "u": RED}
STATE_NAMES = {GREEN: "green", AMBER: "amber", RED: "red"}
SWITCH_SCALE_S = 60.0  # the policy's scale of the time to switch [s]


def classify(char: str) -> int:
    """GREEN, AMBER or RED for one character of SUMO's red-yellow-green state."""
    return _CLASS[char]


@dataclass(frozen=True)
class StopLine:
    """A signal-controlled junction entry on the loop: its arc position [m], the traffic light and the
    link index of each approach lane (0 = rightmost) that leads to the loop's next edge."""

    s_m: float
    edge: str
    next_edge: str
    tls: str
    links: tuple[tuple[int, int], ...]

    def link_of(self, lane: int) -> int:
        """The link index for the ego in ``lane``: its own, else that of the nearest lane with a link."""
        return min(self.links, key=lambda li: (abs(li[0] - lane), li[0]))[1]


@dataclass(frozen=True)
class SignalPlan:
    """The stop lines of a loop, sorted by arc position."""

    stops: tuple[StopLine, ...]

    @property
    def positions(self) -> list[float]:
        return [st.s_m for st in self.stops]


def _end_of_edge(track: Track, edge: str) -> float:
    """Arc position [m] where the loop's stretch on normal edge ``edge`` ends."""
    pieces = track.pieces
    for k, p in enumerate(pieces):
        if p.edge == edge and not p.internal:
            return pieces[k + 1].s0 if k + 1 < len(pieces) else track.length
    raise TrackError(f"net {track.net_file.name}: edge {edge!r} is not on the loop")


def _check_programs(net: sumolib.net.Net, net_file: Path, tls: str, need: int) -> None:
    """Raise TrackError unless traffic light ``tls`` has programs whose every phase gives link ``need``."""
    try:
        programs = net.getTLS(tls).getPrograms()
    except KeyError:
        programs = {}
    if not programs:
        raise TrackError(f"net {net_file.name}: tlLogic {tls!r}: no signal program for a connection of the loop")
    for pid, prog in programs.items():
        for k, ph in enumerate(prog.getPhases()):
            bad = sorted(set(ph.state) - set(_CLASS))
            if bad or len(ph.state) <= need:
                why = f"unknown signal {''.join(bad)!r}" if bad else \
                    f"{len(ph.state)} signals, the loop needs link {need}"
                raise TrackError(f"net {net_file.name}: tlLogic {tls!r} program {pid!r} phase {k}: "
                                 f"state {ph.state!r}: {why}")


@functools.lru_cache(maxsize=32)
def _plan(net_file: str, mtime_ns: int, edges: tuple[str, ...], track: Track) -> SignalPlan:
    path = Path(net_file)
    try:
        net = sumolib.net.readNet(net_file, withInternal=True, withPrograms=True)
    except Exception as exc:  # sumolib raises bare SAX / OSError on broken files
        raise TrackError(f"net {path.name}: signals cannot be read ({exc})") from exc
    stops = []
    for k, eid in enumerate(edges):
        nxt = edges[(k + 1) % len(edges)]
        edge = net.getEdge(eid)
        conns = [c for to, cs in edge.getOutgoing().items() if to.getID() == nxt for c in cs]
        tl = [c for c in conns if c.getTLSID()]
        if not tl:
            continue
        tls = {c.getTLSID() for c in tl}
        if len(tls) > 1:
            raise TrackError(f"net {path.name}: edge {eid!r}: its lanes to {nxt!r} are controlled by several "
                             f"traffic lights {sorted(tls)}")
        links = tuple(sorted((c.getFromLane().getIndex(), c.getTLLinkIndex()) for c in tl))
        if any(i < 0 for _, i in links):
            raise TrackError(f"net {path.name}: edge {eid!r}: a connection to {nxt!r} has tl but no linkIndex")
        _check_programs(net, path, next(iter(tls)), max(i for _, i in links))
        stops.append(StopLine(_end_of_edge(track, eid) % track.length, eid, nxt, next(iter(tls)), links))
    return SignalPlan(tuple(sorted(stops, key=lambda st: st.s_m)))


def signal_plan(track: Track) -> SignalPlan:
    """The loop's stop lines, read from the track's net (cached); TrackError when its signals cannot be read
    (a connection naming a traffic light without a program, a phase too short or with an unknown signal)."""
    path = Path(track.net_file)
    return _plan(str(path), path.stat().st_mtime_ns, tuple(track.edges), track)


StateReader = Callable[[str], tuple[str, float]]
"""A traffic light's id -> (SUMO's red-yellow-green state string, seconds to its next switch)."""


class SignalMonitor:
    """Per step: the next signal on the ego's path (the :data:`SIGNAL_AHEAD` reading) and whether the ego
    ran a red light (module docstring). ``ego_length`` [m] places the front bumper."""

    def __init__(self, plan: SignalPlan, track: Track, ego_length: float) -> None:
        self.plan, self.track, self.half = plan, track, 0.5 * ego_length
        self._positions = plan.positions
        self._front: float | None = None
        self.violations = 0

    def _state(self, stop: StopLine, e: float, read: StateReader) -> tuple[int, float]:
        lane = self.track.lane_at(e, (stop.s_m - 0.5) % self.track.length)
        state, to_switch = read(stop.tls)
        return classify(state[stop.link_of(lane)]), to_switch

    def observe(self, s: float, e: float, read: StateReader) -> tuple[np.ndarray, bool]:
        """(the reading ``(distance, state, time to switch)``, red-light violation this step) with the ego's
        centre at arc position ``s`` [m] and lateral offset ``e`` [m]."""
        if not self.plan.stops:
            return np.array([SENSOR_RANGE_M, GREEN, math.nan]), False
        length = self.track.length
        front = (s + self.half) % length
        ran_red = False
        if self._front is not None:
            moved = self.track.delta_s(self._front, front)
            for stop in self.plan.stops:
                ahead = (stop.s_m - self._front) % length
                if 0.0 < ahead <= moved and self._state(stop, e, read)[0] == RED:
                    ran_red = True
        self._front = front
        self.violations += ran_red
        k = bisect.bisect_left(self._positions, front) % len(self._positions)
        stop = self.plan.stops[k]
        dist = (stop.s_m - front) % length
        if dist > SENSOR_RANGE_M:
            return np.array([SENSOR_RANGE_M, GREEN, math.nan]), ran_red
        code, to_switch = self._state(stop, e, read)
        return np.array([dist, float(code), to_switch if math.isfinite(to_switch) else math.nan]), ran_red


NO_SIGNAL = np.array([SENSOR_RANGE_M, GREEN, math.nan])


@dataclass(frozen=True)
class SignalSensor:
    """The next traffic light on the ego's path (module docstring): distance [m], state, time to switch [s].

    The world measures it every step its track has stop lines (:class:`SignalMonitor`); a controller lists it
    in its requirements to read it from ``TorcsSensors.readings[name]`` (:func:`signal_reading`).
    """

    name: str = "signal_ahead"

    @property
    def layout(self) -> tuple[str, ...]:
        return ("signal_distance", "signal_state", "signal_switch")

    def measure(self, frame: Frame) -> np.ndarray:
        return NO_SIGNAL.copy() if frame.signal is None else np.asarray(frame.signal, dtype=float)

    def encode(self, s: TorcsSensors) -> np.ndarray:
        d, state, t = signal_reading(s)
        return np.array([d / SENSOR_RANGE_M, state / RED, min(t, SWITCH_SCALE_S) / SWITCH_SCALE_S
                         if math.isfinite(t) else -1.0])


SIGNAL_AHEAD = SignalSensor()
"""The next-signal sensor (see :class:`SignalSensor`)."""


def signal_reading(s: TorcsSensors, name: str = SIGNAL_AHEAD.name) -> tuple[float, int, float]:
    """(distance to the stop line [m], GREEN / AMBER / RED, time to switch [s]) from a step's sensors;
    no signal ahead when the sensor was not measured."""
    r = s.readings.get(name)
    if r is None:
        return SENSOR_RANGE_M, GREEN, math.nan
    return float(r[0]), int(r[1]), float(r[2])
