"""The world: SUMO traffic + the ego's own dynamics + sensors + collision monitor, one step at a time.

Knows nothing of RL. Each :meth:`World.step` takes a steering and an acceleration command in [-1, 1]
(TORCS: steer +1 = full left; accel < 0 brakes) and returns a frozen :class:`Snapshot`:

1. commands sanitised (NaN/inf -> 0, flagged ``invalid_input``) and clipped to [-1, 1];
2. the ego's single-track model integrated over the step (skipped when SUMO drives the ego);
3. the ego placed in SUMO with moveToXY so SUMO drivers see it; SUMO steps;
4. neighbours read from the context subscription; ego projected on the track;
5. TORCS sensors, contacts (oriented rectangles), collision / off-road events;
6. scripted events whose trigger (time or gap) is reached are applied for the next step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np

from cosim import dynamics
from cosim.collisions import Box, Contact, EventMonitor, check_contacts
from cosim.geometry import Projection, Track
from cosim.scenario import Scenario, check_against_track
from cosim.sensors import (
    FOCUS_ANGLES_DEG,
    NEARBY_RANGE_M,
    SENSOR_RANGE_M,
    TRACK_ANGLES_DEG,
    TorcsSensors,
    opponent_sectors,
)
from cosim.session import EGO_ID, Neighbours, SumoSession
from cosim.tracks import load_track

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

    @property
    def offroad(self) -> bool:
        return abs(self.sensors.track_pos) > 1.0


def _relative_velocity(ego: dynamics.VehicleState, c: float, s: float, speed: float, yaw: float) -> tuple[float, float]:
    """Another vehicle's velocity relative to the ego, in the ego's body frame (forward, left) [m/s].

    ``c``, ``s``: cos and sin of the ego's yaw; ``speed`` [m/s] and ``yaw`` [rad] of the other vehicle.
    """
    wx = speed * math.cos(yaw) - (ego.vx * c - ego.vy * s)
    wy = speed * math.sin(yaw) - (ego.vx * s + ego.vy * c)
    return wx * c + wy * s, wy * c - wx * s


def _sanitise(cmd: float) -> tuple[float, bool]:
    if not math.isfinite(cmd):
        return 0.0, True
    return min(max(cmd, -1.0), 1.0), False


class World:
    """One scenario's co-simulation.

    ``ego_by_sumo``: SUMO's driver moves the ego (the ``sumo`` controller); ``range_finders=False`` skips the
    19 track rays (NaN in the sensors) for controllers that never read them; ``focus`` adds the 5 focus rays.
    """

    def __init__(
        self,
        scenario: Scenario,
        seed: int | None = None,
        ego_by_sumo: bool = False,
        backend: str = "libsumo",
        gui: bool = False,
        focus: bool = False,
        range_finders: bool = True,
    ) -> None:
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else seed
        self.track: Track = load_track(scenario.track, scenario.loop_edges)
        self.params = dynamics.VehicleParams(**cast("dict[str, Any]", scenario.ego.vehicle))
        check_against_track(scenario, self.track, self.params.length, self.params.width)
        self.ego_by_sumo = ego_by_sumo
        self.focus = focus
        self.range_finders = range_finders
        self.dt = scenario.step_length_s
        self.session = SumoSession(
            scenario, self.track, self.seed, self.params.length, self.params.width,
            ego_by_sumo=ego_by_sumo, backend=backend, gui=gui,
        )
        self._angles = TRACK_ANGLES_DEG
        self._focus_angles = FOCUS_ANGLES_DEG
        self.monitor = EventMonitor()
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
        self.monitor = EventMonitor()
        self._pending = list(enumerate(scn.events))
        x, y, heading = self.track.pose_at(start_s, scn.ego.lateral_offset_m)
        if self.ego_by_sumo:
            x, y, heading, _ = self.session.ego_pose()
        self.state = dynamics.initial_state(self.params, x, y, heading, scn.ego.speed_mps)
        self._s_prev = self.track.project(x, y, heading).s
        self._progress = 0.0
        if not self.ego_by_sumo:
            # the others were inserted and move during the next step: the ego coasts through it with them
            self.state = dynamics.step(self.params, self.state, 0.0, 0.0, self.dt)
            self.session.move_ego(self.state.x, self.state.y, self.state.yaw, self.state.speed)
        self.session.step()
        self._t0 = self.session.time  # episode time is 0 at the first snapshot
        self.snapshot = self._observe(0.0, 0.0, False, ())
        return self.snapshot

    def step(self, steer: float, accel: float) -> Snapshot:
        """Advance one step with the ego's commands in [-1, 1] (ignored when SUMO drives the ego)."""
        if self.state is None:
            raise RuntimeError("World.step() before reset()")
        steer, bad_s = _sanitise(steer)
        accel, bad_a = _sanitise(accel)
        if not self.ego_by_sumo:
            self.state = dynamics.step(self.params, self.state, steer, accel, self.dt)
            st = self.state
            self.session.move_ego(st.x, st.y, st.yaw, st.speed)
        self.session.step()
        fired = self._apply_events()
        self.snapshot = self._observe(steer, accel, bad_s or bad_a, fired)
        return self.snapshot

    def close(self) -> None:
        """Close open events and SUMO."""
        self.monitor.finish()
        self.session.close()

    # ------------------------------------------------------------------------------------------------
    def _observe(self, steer: float, accel: float, invalid: bool, fired: tuple[str, ...]) -> Snapshot:
        assert self.state is not None
        if self.ego_by_sumo:
            x, y, yaw, v = self.session.ego_pose()
            self.state = dynamics.initial_state(self.params, x, y, yaw, v)
        st = self.state
        nb = self.session.neighbours()
        tr = self.track
        proj = tr.project(st.x, st.y, st.yaw, s_hint=self._s_prev)
        self._progress += tr.delta_s(self._s_prev, proj.s)
        self._s_prev = proj.s
        half_w = 0.5 * tr.width
        track_pos = proj.e / half_w
        if self.range_finders:
            rays = tr.range_finders(st.x, st.y, st.yaw, self._angles, SENSOR_RANGE_M, s_hint=proj.s)
        else:
            rays = np.full(len(self._angles), np.nan)  # not computed: the controller does not read them
        focus = (
            tr.range_finders(st.x, st.y, st.yaw, self._focus_angles, SENSOR_RANGE_M, s_hint=proj.s)
            if self.focus
            else None
        )
        c, s = math.cos(st.yaw), math.sin(st.yaw)
        ego_box = Box(st.x, st.y, st.yaw, self.params.length, self.params.width)
        contact = check_contacts(ego_box, st.vx * c - st.vy * s, st.vx * s + st.vy * c, nb)
        near = [i for i, g in enumerate(contact.gaps) if g < NEARBY_RANGE_M]
        sensors = TorcsSensors(
            angle=proj.heading_error,
            track_pos=track_pos,
            track=rays,
            opponents=opponent_sectors(st.x, st.y, st.yaw, nb.x, nb.y),
            speed_x=st.vx * MPS_TO_KMH,
            speed_y=st.vy * MPS_TO_KMH,
            speed_z=0.0,
            rpm=st.rpm,
            wheel_spin_vel=np.asarray(st.wheel_spin, dtype=float),
            gear=st.gear,
            focus=focus,
            dist_from_start=self._progress,
            valid=not invalid,
            nearby=tuple(
                ((nb.x[i] - st.x) * c + (nb.y[i] - st.y) * s, (nb.y[i] - st.y) * c - (nb.x[i] - st.x) * s, contact.gaps[i])
                for i in near
            ),
            track_s_m=proj.s,
            nearby_velocity=tuple(_relative_velocity(st, c, s, nb.speed[i], nb.yaw[i]) for i in near),
        )
        sumo_partners = self.session.sumo_collisions() if contact.partners else []
        t = self.session.time - self._t0
        new_col, new_off = self.monitor.update(t, contact, sumo_partners, track_pos)
        return Snapshot(
            time=t,
            ego=st,
            proj=proj,
            sensors=sensors,
            neighbours=nb,
            contact=contact,
            new_collision=new_col,
            new_offroad=new_off,
            progress_m=self._progress,
            laps=self._progress / tr.length,
            steer=steer,
            accel=accel,
            invalid_input=invalid,
            fired_events=fired,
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


__all__ = ["World", "Snapshot", "EGO_ID"]
