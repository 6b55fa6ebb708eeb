"""The world on real SUMO: sensors for hand-placed vehicles, collisions, SUMO drivers reacting to the ego."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.control import Requirements
from cosim.scenario import Scenario
from cosim.world import World


def scenario(**kw: object) -> Scenario:
    base: dict[str, object] = {"name": "test", "track": "oval", "duration_s": 60.0, "traffic": {"count": 0}}
    base.update(kw)
    return Scenario.model_validate(base)


def hold(snap, speed_mps: float) -> tuple[float, float]:
    """A tiny axis-keeping, speed-holding driver for the tests (not a project controller)."""
    s = snap.sensors
    steer = 3.18 * s.angle - 2.0 * s.track_pos
    accel = float(np.clip(0.5 * (speed_mps - snap.ego.speed), -1.0, 1.0))
    return steer, accel


def test_car_straight_ahead_is_in_sector_18_and_one_to_the_left_in_sector_9() -> None:
    scn = scenario(
        ego={"start_s_m": 100.0, "speed_mps": 10.0},  # on the first straight of the oval
        vehicles=[
            {"id": "ahead", "ahead_m": 30.0, "lane": 1, "speed_mps": 10.0},
            {"id": "left", "ahead_m": 0.0, "lane": 2, "speed_mps": 10.0},
        ],
    )
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        opp = snap.sensors.opponents
        seen = {int(i) for i in np.nonzero(opp < 200.0)[0]}
        assert seen == {18, 9}, opp
        assert opp[18] == pytest.approx(30.0, abs=1.5)
        assert opp[9] == pytest.approx(w.track.lane_width, abs=0.5)
        assert len(snap.neighbours) == 2
    finally:
        w.close()


def test_collision_detected_for_an_overlap_and_merged_into_one_event() -> None:
    scn = scenario(
        ego={"start_s_m": 100.0, "speed_mps": 15.0},
        vehicles=[{"id": "stopped", "ahead_m": 25.0, "lane": 1, "speed_mps": 0.0}],
    )
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        contact_steps = 0
        for _ in range(60):  # drive straight into it at full throttle
            snap = w.step(3.18 * snap.sensors.angle - 2.0 * snap.sensors.track_pos, 1.0)
            contact_steps += bool(snap.contact.partners)
        w.monitor.finish()
        assert contact_steps >= 2
        assert len(w.monitor.collisions) == 1
        ev = w.monitor.collisions[0]
        assert ev.partner == "stopped"
        assert ev.rel_speed_mps > 10.0
        assert ev.steps == contact_steps
    finally:
        w.close()


def test_no_collision_for_a_car_2_5_m_to_the_side_on_the_same_lane() -> None:
    scn = scenario(
        ego={"start_s_m": 50.0, "lateral_offset_m": 2.5, "speed_mps": 10.0},
        vehicles=[{"id": "beside", "ahead_m": 0.0, "lane": 1, "speed_mps": 10.0}],
    )
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        gaps = []
        for _ in range(10):
            snap = w.step(3.18 * snap.sensors.angle - 2.0 * (snap.proj.e - 2.5) / 5.0, 0.05)
            gaps.append(snap.contact.nearest_gap_m)
        w.monitor.finish()
        assert w.monitor.collisions == []
        # 2.5 m between centres, 1.8 m wide bodies: about 0.7 m between them
        assert min(gaps) == pytest.approx(2.5 - 1.8, abs=0.25)
    finally:
        w.close()


def test_background_car_brakes_behind_a_slow_ego() -> None:
    scn = scenario(
        ego={"start_s_m": 100.0, "speed_mps": 5.0},
        vehicles=[{"id": "follower", "ahead_m": -40.0, "lane": 1, "speed_mps": 20.0, "keep_speed": False}],
    )
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        speeds = []
        for _ in range(300):
            snap = w.step(*hold(snap, 5.0))
            i = snap.neighbours.ids.index("follower")
            speeds.append(float(snap.neighbours.speed[i]))
        w.monitor.finish()
        assert speeds[0] > 15.0
        assert speeds[-1] < 7.0  # it slowed to the ego's pace instead of driving through it
        assert w.monitor.collisions == []
        assert snap.contact.nearest_gap_m > 1.0
    finally:
        w.close()


def test_scripted_events_fire_once_at_their_trigger() -> None:
    scn = scenario(
        ego={"start_s_m": 100.0, "speed_mps": 10.0},
        vehicles=[{"id": "lead", "ahead_m": 40.0, "lane": 1, "speed_mps": 10.0}],
        events=[
            {"vehicle": "lead", "action": "change_lane", "lane": 2, "at_s": 2.0},
            {"vehicle": "lead", "action": "stop", "when_gap_m": 200.0},
        ],
    )
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        fired = []
        for _ in range(100):
            snap = w.step(*hold(snap, 10.0))
            fired += list(snap.fired_events)
        assert sorted(fired) == ["change_lane:lead", "stop:lead"]
        i = snap.neighbours.ids.index("lead")
        assert snap.neighbours.speed[i] < 0.5
        assert w.session.ts.vehicle.getLaneIndex("lead") == 2
    finally:
        w.close()


def test_ego_moved_by_move_to_xy_is_where_our_dynamics_put_it() -> None:
    w = World(scenario(ego={"start_s_m": 10.0, "lateral_offset_m": 1.2, "speed_mps": 12.0}), seed=0)
    try:
        snap = w.reset()
        for _ in range(30):
            snap = w.step(0.0, 0.2)
        x, y, yaw, v = w.session.ego_pose()
        assert (x, y) == pytest.approx((snap.ego.x, snap.ego.y), abs=0.05)
        assert math.cos(yaw - snap.ego.yaw) > 0.999
        assert v == pytest.approx(snap.ego.speed, abs=0.05)
    finally:
        w.close()


def test_sumo_driven_ego_follows_its_lane() -> None:
    w = World(scenario(ego={"start_s_m": 10.0, "speed_mps": 10.0}), seed=0, requirements=Requirements(sensors=(), sumo_drives=True))
    try:
        snap = w.reset()
        for _ in range(200):
            snap = w.step(0.0, 0.0)
        assert snap.progress_m > 150.0
        # SUMO's driver keeps to a lane centre (it moves right on an empty road: the keep-right rule)
        assert min(abs(snap.proj.e - w.track.lane_offset(k)) for k in range(w.track.lanes)) < 0.3
    finally:
        w.close()
