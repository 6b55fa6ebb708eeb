"""The world: SUMO traffic + the ego's own dynamics + sensors + collision monitor, one step at a time.

Knows nothing of RL. Each :meth:`World.step` takes a steering and an acceleration command in [-1, 1]
(TORCS: steer +1 = full left; accel < 0 brakes) and returns a frozen :class:`Snapshot`:

1. commands sanitised (NaN/inf -> 0, flagged ``invalid_input``) and clipped to [-1, 1];
2. the ego's vehicle model (the scenario's ``ego.model``, default the single-track model) integrated over
   the step (skipped when SUMO drives the ego);
3. the ego placed in SUMO with moveToXY so SUMO drivers see it; SUMO steps;
4. scripted events whose trigger (time or gap) is reached are applied for the next step;
5. the observation, in named stages (:data:`STAGES`): neighbours read from the context subscription, the ego
   projected on the track, contacts (oriented rectangles), the ray sensors, the opponent sectors, the
   other requested sensors, the collision / off-road monitor, the snapshot.

What is measured follows the controller's :class:`cosim.control.Requirements` (its sensors; whether SUMO
drives the ego). ``on_stage(name, seconds)``, when given, is called after every stage (a profiler's hook).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np

from cosim import dynamics
from cosim.collisions import Box, Contact, EventMonitor, check_contacts
from cosim.control import DEFAULT_REQUIREMENTS, Requirements
from cosim.geometry import Projection, Track
from cosim.records import constructor
from cosim.road import friction_map
from cosim.scenario import Scenario, check_against_track
from cosim.sensors import (
    FOCUS,
    NEARBY_RANGE_M,
    OPPONENTS,
    RANGE_FINDERS,
    FieldSensor,
    Frame,
    RaySensor,
    Sensor,
    TorcsSensors,
)
from cosim.session import EGO_ID, Neighbours, SumoSession
from cosim.signals import SignalMonitor, signal_plan
from cosim.tracks import load_track

try:  # the compiled nearby rows (cosim/_step.c, built by pip install); the Python loop otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

MPS_TO_KMH = 3.6


@dataclass(frozen=True, slots=True)
class Snapshot:
    """The world after one step. Times [s] (episode time, 0 at reset), distances [m], speeds [m/s]."""

    time: float
    ego: dynamics.VehicleState
    proj: Projection
    sensors: TorcsSensors
    neighbours: Neighbours
    contact: Contact
    new_collision: bool
    new_offroad: bool
    progress_m: float
    laps: float
    steer: float
    accel: float
    invalid_input: bool
    fired_events: tuple[str, ...] = field(default_factory=tuple)
    red_light_violation: bool = False
    """The ego's front passed a stop line during this step while its signal was red (:mod:`cosim.signals`)."""

    @property
    def offroad(self) -> bool:
        return abs(self.sensors.track_pos) > 1.0


_new_snapshot = constructor(Snapshot)
_new_sensors = constructor(TorcsSensors)
_new_frame = constructor(Frame)

STAGES: tuple[str, ...] = (
    "dynamics", "move", "sumo_step", "events",  # World.step before the observation
    "neighbours", "projection", "contacts", "rays", "sectors", "sensors", "monitor", "snapshot",  # _observe
)
"""The named stages of one world step, in order; ``on_stage`` receives each name with its seconds."""

StageHook = Callable[[str, float], None]


class _Clock:
    """Times consecutive stages for ``hook``; does nothing without one."""

    __slots__ = ("hook", "last")

    def __init__(self, hook: StageHook | None) -> None:
        self.hook = hook
        self.last = time.perf_counter() if hook is not None else 0.0

    def lap(self, stage: str) -> None:
        if self.hook is not None:
            now = time.perf_counter()
            self.hook(stage, now - self.last)
            self.last = now


def _nearby(st: dynamics.VehicleState, nb: Neighbours, gaps: tuple[float, ...]) -> tuple[
        tuple[tuple[float, float, float], ...], tuple[tuple[float, float], ...]]:
    """``TorcsSensors.nearby`` and ``nearby_velocity``: each vehicle with a gap below ``NEARBY_RANGE_M`` in the
    ego's body frame, (x forward, y left, gap) [m] and its velocity relative to the ego (vx, vy) [m/s].

    The compiled port (cosim/_step.c, bit-identical) when it is built, else :func:`_nearby_py`.
    """
    if _step is not None:
        out = _step.nearby(st.x, st.y, st.yaw, st.vx, st.vy, gaps, nb.x, nb.y, nb.yaw, nb.speed, NEARBY_RANGE_M)
        if out is not None:  # None: a non-finite value, which the Python version handles
            return cast("tuple[tuple[tuple[float, float, float], ...], tuple[tuple[float, float], ...]]", out)
    return _nearby_py(st, nb, gaps)


def _nearby_py(st: dynamics.VehicleState, nb: Neighbours, gaps: tuple[float, ...]) -> tuple[
        tuple[tuple[float, float, float], ...], tuple[tuple[float, float], ...]]:
    """:func:`_nearby` in plain Python floats: the reference and the fallback."""
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    evx, evy = st.vx * c - st.vy * s, st.vx * s + st.vy * c  # ego velocity, world frame [m/s]
    nearby, nearby_v = [], []
    for i, g in enumerate(gaps):
        if not g < NEARBY_RANGE_M:
            continue
        dx, dy = nb.x[i] - st.x, nb.y[i] - st.y
        nearby.append((dx * c + dy * s, dy * c - dx * s, g))
        rvx, rvy = nb.speed[i] * math.cos(nb.yaw[i]) - evx, nb.speed[i] * math.sin(nb.yaw[i]) - evy
        nearby_v.append((rvx * c + rvy * s, rvy * c - rvx * s))
    return tuple(nearby), tuple(nearby_v)


def _sanitise(cmd: float) -> tuple[float, bool]:
    if not math.isfinite(cmd):
        return 0.0, True
    return min(max(cmd, -1.0), 1.0), False


class World:
    """One scenario's co-simulation.

    ``requirements`` (default: the 19 range finders, our dynamics drive the ego) is what the controller
    needs (see :class:`cosim.control.Requirements`): SUMO drives the ego when ``sumo_drives``; the ray sensors
    listed are measured (the range finders read NaN when not listed); any other sensor listed is measured
    into ``TorcsSensors.readings``. ``on_stage``: a timing hook, see :data:`STAGES`.
    """

    def __init__(
        self,
        scenario: Scenario,
        seed: int | None = None,
        requirements: Requirements = DEFAULT_REQUIREMENTS,
        sumo_api: str = "libsumo",
        gui: bool = False,
        on_stage: StageHook | None = None,
    ) -> None:
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else seed
        self.track: Track = load_track(scenario.track, scenario.loop_edges)
        self.params = dynamics.VehicleParams(**cast("dict[str, Any]", scenario.ego.vehicle))
        self.model: dynamics.VehicleModel = dynamics.vehicle_model(scenario.ego.model)
        check_against_track(scenario, self.track, self.params.length, self.params.width)
        self.friction = friction_map(scenario, self.track)
        self._wet: dict[float, dynamics.VehicleParams] = {}  # road mu -> the ego's params on it
        self.requirements = requirements
        self.ego_by_sumo = requirements.sumo_drives
        self.on_stage = on_stage
        self.dt = scenario.step_length_s
        self.session = SumoSession(
            scenario, self.track, self.seed, self.params.length, self.params.width,
            ego_by_sumo=self.ego_by_sumo, sumo_api=sumo_api, gui=gui,
        )
        wanted: list[Sensor] = list(requirements.sensors)
        self._rays: tuple[RaySensor, ...] = tuple(x for x in wanted if isinstance(x, RaySensor))
        self._others: tuple[Sensor, ...] = tuple(x for x in wanted if not isinstance(x, RaySensor | FieldSensor))
        self._no_track = np.full(len(RANGE_FINDERS.angles_deg), np.nan)
        self.monitor = EventMonitor(self.session.vclass_of)
        self.signal_plan = signal_plan(self.track)  # the loop's stop lines (TrackError when unreadable)
        self.signals = SignalMonitor(self.signal_plan, self.track, self.params.length)
        self.state: dynamics.VehicleState | None = None
        self.snapshot: Snapshot | None = None

    # ------------------------------------------------------------------------------------------------
    @property
    def alone(self) -> bool:
        """True when SUMO holds nothing but our ego (no traffic, no named vehicles, ego not SUMO-driven)."""
        scn = self.scenario
        return not (self.ego_by_sumo or scn.vehicles or scn.traffic.vehicle_count(self.track.length))

    def reset(self) -> Snapshot:
        """(Re)start SUMO for this scenario and seed; the ego at its start pose. Returns the first snapshot."""
        self.session.start()
        return self._begin_episode(self.scenario.ego.start_s_m)

    def restart_episode(self, start_s_m: float | None = None) -> Snapshot:
        """A new episode in the running simulation, the ego at ``start_s_m`` [m] (default: the scenario's).

        Only for a world that is :attr:`alone`: nothing else in SUMO remembers the last episode, so this
        equals a full :meth:`reset` (tested) at a fraction of its cost; DDPG training restarts thousands of
        short episodes this way.
        """
        if not self.alone:
            raise ValueError(f"scenario {self.scenario.name!r}: restart_episode needs a track without other vehicles")
        if not self.session.running:
            self.session.start()
        return self._begin_episode(self.scenario.ego.start_s_m if start_s_m is None else start_s_m)

    def _begin_episode(self, start_s: float) -> Snapshot:
        scn = self.scenario
        self.monitor = EventMonitor(self.session.vclass_of)
        self.signals = SignalMonitor(self.signal_plan, self.track, self.params.length)
        self._pending = list(enumerate(scn.events))
        x, y, heading = self.track.pose_at(start_s, scn.ego.lateral_offset_m)
        if self.ego_by_sumo:
            x, y, heading, _ = self.session.ego_pose()
        self.state = self.model.initial_state(self.params, x, y, heading, scn.ego.speed_mps)
        self._s_prev = self.track.project(x, y, heading).s
        self._progress = 0.0
        if not self.ego_by_sumo:
            # the others were inserted and move during the next step: the ego coasts through it with them
            self.state = self.model.step(self.params_here(), self.state, 0.0, 0.0, self.dt)
            self.session.move_ego(self.state.x, self.state.y, self.state.yaw, self.state.speed)
        self.session.step()
        self._t0 = self.session.time  # episode time is 0 at the first snapshot
        self.snapshot = self._observe(0.0, 0.0, False, (), _Clock(self.on_stage))
        return self.snapshot

    def step(self, steer: float, accel: float) -> Snapshot:
        """Advance one step with the ego's commands in [-1, 1] (ignored when SUMO drives the ego)."""
        if self.state is None:
            raise RuntimeError("World.step() before reset()")
        clock = _Clock(self.on_stage)
        steer, bad_s = _sanitise(steer)
        accel, bad_a = _sanitise(accel)
        if not self.ego_by_sumo:
            self.state = st = self.model.step(self.params_here(), self.state, steer, accel, self.dt)
            clock.lap("dynamics")
            self.session.move_ego(st.x, st.y, st.yaw, st.speed)
            clock.lap("move")
        self.session.step()
        clock.lap("sumo_step")
        fired = self._apply_events()
        clock.lap("events")
        self.snapshot = self._observe(steer, accel, bad_s or bad_a, fired, clock)
        return self.snapshot

    def params_here(self) -> dynamics.VehicleParams:
        """The ego's parameters on the road under its centre: tyre mu x the road's mu there (cosim.road)."""
        mu = self.friction.mu_at(self._s_prev)
        if mu == 1.0:
            return self.params  # dry road: the very parameters (the compiled step caches their packing)
        got = self._wet.get(mu)
        if got is None:
            got = self._wet[mu] = dataclasses.replace(self.params, mu=self.params.mu * mu)
        return got

    def close(self) -> None:
        """Close open events and SUMO."""
        self.monitor.finish()
        self.session.close()

    # ------------------------------------------------------------------------------------------------ stages
    def _observe(self, steer: float, accel: float, invalid: bool, fired: tuple[str, ...], clock: _Clock) -> Snapshot:
        assert self.state is not None
        if self.ego_by_sumo:
            x, y, yaw, v = self.session.ego_pose()
            self.state = self.model.initial_state(self.params, x, y, yaw, v)
        st = self.state
        nb = self.session.neighbours()
        clock.lap("neighbours")
        proj = self._projection(st)
        clock.lap("projection")
        contact = self._contacts(st, nb)
        clock.lap("contacts")
        t = self.session.time - self._t0
        signal, ran_red = self.signals.observe(proj.s, proj.e, self.session.traffic_light)
        frame = _new_frame(t, st, proj, self.track, nb, contact, signal if self.signal_plan.stops else None,
                           self.friction)
        rays = {r.name: r.measure(frame) for r in self._rays}
        clock.lap("rays")
        opponents = OPPONENTS.measure(frame)
        clock.lap("sectors")
        sensors = self._sensors(frame, rays, opponents, invalid)
        clock.lap("sensors")
        sumo_partners = self.session.sumo_collisions() if contact.partners else []
        new_col, new_off = self.monitor.update(t, contact, sumo_partners, sensors.track_pos, nb)
        clock.lap("monitor")
        snap = _new_snapshot(
            time=t, ego=st, proj=proj, sensors=sensors, neighbours=nb, contact=contact, new_collision=new_col,
            new_offroad=new_off, progress_m=self._progress, laps=self._progress / self.track.length, steer=steer,
            accel=accel, invalid_input=invalid, fired_events=fired, red_light_violation=ran_red,
        )
        clock.lap("snapshot")
        return snap

    def _projection(self, st: dynamics.VehicleState) -> Projection:
        """The ego on the track axis (s, e, heading error); progress along the loop accumulates [m]."""
        proj = self.track.project(st.x, st.y, st.yaw, s_hint=self._s_prev)
        self._progress += self.track.delta_s(self._s_prev, proj.s)
        self._s_prev = proj.s
        return proj

    def _contacts(self, st: dynamics.VehicleState, nb: Neighbours) -> Contact:
        """Body-to-body gaps, contacts and time-to-collision against every neighbour (oriented rectangles)."""
        c, s = math.cos(st.yaw), math.sin(st.yaw)
        ego_box = Box(st.x, st.y, st.yaw, self.params.length, self.params.width)
        return check_contacts(ego_box, st.vx * c - st.vy * s, st.vx * s + st.vy * c, nb)

    def _sensors(self, f: Frame, rays: dict[str, np.ndarray], opponents: np.ndarray, invalid: bool) -> TorcsSensors:
        """The TORCS sensors of this step; the requested non-ray sensors measured into ``readings``."""
        st, nb, proj = f.state, f.neighbours, f.proj
        nearby, nearby_v = _nearby(st, nb, f.contact.gaps)
        readings = {k: v for k, v in rays.items() if k not in (RANGE_FINDERS.name, FOCUS.name)}  # rays of your own
        readings.update((x.name, x.measure(f)) for x in self._others)
        return _new_sensors(
            angle=proj.heading_error,
            track_pos=proj.e / (0.5 * self.track.width_at(proj.s)),  # against the local borders
            track=rays.get(RANGE_FINDERS.name, self._no_track),
            opponents=opponents,
            speed_x=st.vx * MPS_TO_KMH,
            speed_y=st.vy * MPS_TO_KMH,
            speed_z=0.0,
            rpm=st.rpm,
            wheel_spin_vel=np.asarray(st.wheel_spin, dtype=float),
            gear=st.gear,
            focus=rays.get(FOCUS.name),
            dist_from_start=self._progress,
            valid=not invalid,
            nearby=nearby,
            track_s_m=proj.s,
            nearby_velocity=nearby_v,
            readings=readings,
            nearby_size=tuple((nb.length[i], nb.width[i]) for i, g in enumerate(f.contact.gaps) if g < NEARBY_RANGE_M),
        )

    def _apply_events(self) -> tuple[str, ...]:
        """Fire the scripted events whose time or gap trigger is reached (each fires once)."""
        if not self._pending:
            return ()
        fired: list[str] = []
        t = self.session.time - self._t0
        snap = self.snapshot
        keep = []
        for k, ev in self._pending:
            due = ev.at_s is not None and t >= ev.at_s - 1e-9
            if not due and ev.when_gap_m is not None and snap is not None:
                gap = self._gap_ahead(snap, ev.vehicle)
                due = gap is not None and 0.0 <= gap <= ev.when_gap_m
            if not due:
                keep.append((k, ev))
                continue
            s = self.session
            if ev.action == "change_lane":
                assert ev.lane is not None
                s.change_lane(ev.vehicle, ev.lane, ev.duration_s)
            elif ev.action == "set_speed":
                assert ev.speed_mps is not None
                s.set_speed(ev.vehicle, ev.speed_mps)
            elif ev.action == "brake":
                assert ev.decel_mps2 is not None
                s.brake(ev.vehicle, ev.decel_mps2, ev.speed_mps or 0.0)
            else:
                s.set_speed(ev.vehicle, 0.0)
            fired.append(f"{ev.action}:{ev.vehicle}")
        self._pending = keep
        return tuple(fired)

    def _gap_ahead(self, snap: Snapshot, vid: str) -> float | None:
        """Arc-length distance [m] from the ego to vehicle ``vid`` along the loop (None if out of range)."""
        try:
            i = snap.neighbours.ids.index(vid)
        except ValueError:
            return None
        p = self.track.project(float(snap.neighbours.x[i]), float(snap.neighbours.y[i]), 0.0, s_hint=snap.proj.s)
        return self.track.delta_s(snap.proj.s, p.s)


__all__ = ["World", "Snapshot", "STAGES", "StageHook", "EGO_ID"]
