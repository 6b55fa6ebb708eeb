"""Path tracking: steering law signs and numbers, the speed controller's behaviour."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agents.tracking import (
    PathTrackingController,
    TrackingParams,
    path_tracking_steer,
    target_speed,
    traction_slip,
)
from cosim.control import Controller
from cosim.sensors import TorcsSensors, empty_opponents


def sensors(angle: float = 0.0, track_pos: float = 0.0, speed_x: float = 50.0,
            wheel_spin_vel: tuple[float, float, float, float] = (40.0, 40.0, 40.0, 40.0)) -> TorcsSensors:
    return TorcsSensors(angle=angle, track_pos=track_pos, track=np.full(19, 200.0), opponents=empty_opponents(),
                        speed_x=speed_x, speed_y=0.0, speed_z=0.0, rpm=4000.0,
                        wheel_spin_vel=np.array(wheel_spin_vel), gear=2)


def test_left_of_axis_steers_right() -> None:
    # trackPos 0.2 (left), aligned: delta_p = 3.18*0 + 2*(-0.2) = -0.4
    assert path_tracking_steer(0.0, 0.2) == pytest.approx(-0.4)


def test_heading_error_left_steers_left() -> None:
    # angle 0.05 rad (track turns left of the car), 0.1 right of the axis: 3.18*0.05 + 2*0.1 = 0.359
    assert path_tracking_steer(0.05, -0.1) == pytest.approx(0.359)


def test_combined_numbers_and_clip() -> None:
    # 3.18*0.1 + 2*(-0.2) = -0.082
    assert path_tracking_steer(0.1, 0.2) == pytest.approx(-0.082)
    assert path_tracking_steer(1.0, -1.0) == 1.0
    assert path_tracking_steer(-1.0, 1.0) == -1.0
    assert path_tracking_steer(math.nan, 0.2) == pytest.approx(-0.4)


def test_target_lowered_with_steering() -> None:
    p = TrackingParams(target_speed_kmh=100.0, steer_slowdown_kmh=200.0, min_target_kmh=10.0)
    assert target_speed(0.0, p) == 100.0
    assert target_speed(-0.25, p) == pytest.approx(50.0)
    assert target_speed(0.9, p) == 10.0


def test_traction_slip_rear_minus_front() -> None:
    assert traction_slip(np.array([10.0, 10.0, 14.0, 13.0])) == pytest.approx(7.0)
    assert traction_slip(np.array([np.nan, 0, 0, 0])) == 0.0


def test_protocol_and_names() -> None:
    c = PathTrackingController()
    assert isinstance(c, Controller)
    assert c.name == "tracking" and c.requirements.sumo_drives is False


def test_accelerates_below_target_in_steps() -> None:
    c = PathTrackingController(TrackingParams(target_speed_kmh=80.0))
    c.reset(0)
    taus = [c.act(sensors(speed_x=50.0)).accel for _ in range(5)]
    assert taus == pytest.approx([0.01, 0.02, 0.03, 0.04, 0.05])
    cmd = c.act(sensors(speed_x=50.0))
    assert set(cmd.components) >= {"delta_p", "tau_p"}
    assert cmd.components["tau_p"] == cmd.accel


def test_eases_off_above_target_but_no_brake_within_margin() -> None:
    c = PathTrackingController(target_speed_kmh=80.0)
    for _ in range(3):
        c.act(sensors(speed_x=50.0))
    assert c.act(sensors(speed_x=85.0)).accel == pytest.approx(0.02)
    for _ in range(10):
        tau = c.act(sensors(speed_x=85.0)).accel
    assert tau == 0.0  # within brake_margin_kmh (10) of target: lower bound 0


def test_brakes_when_well_above_target() -> None:
    c = PathTrackingController(target_speed_kmh=80.0)
    taus = [c.act(sensors(speed_x=120.0)).accel for _ in range(3)]
    assert taus == pytest.approx([-0.01, -0.02, -0.03])


def test_steering_lowers_target_and_slows() -> None:
    # trackPos 0.2 -> |delta_p| = 0.4 -> target 100 - 80 = 20 km/h < 50 km/h: throttle goes down
    p = TrackingParams(target_speed_kmh=100.0)
    c = PathTrackingController(p)
    cmd_straight = c.act(sensors(speed_x=50.0))
    c.reset()
    cmd_steer = c.act(sensors(track_pos=0.2, speed_x=50.0))
    assert cmd_straight.accel == pytest.approx(0.01)
    assert cmd_steer.components["target_speed_kmh"] == pytest.approx(20.0)
    assert cmd_steer.accel == pytest.approx(-0.01)  # 50 > 20 + 10 margin: braking allowed
    assert cmd_steer.steer == pytest.approx(-0.4)


def test_launch_boost_below_10kmh() -> None:
    c = PathTrackingController(target_speed_kmh=80.0)
    cmd = c.act(sensors(speed_x=0.0))
    assert cmd.components["launch_boost"] == pytest.approx(10.0)
    assert cmd.accel == 1.0
    cmd = PathTrackingController(target_speed_kmh=80.0).act(sensors(speed_x=9.9))
    assert cmd.accel == pytest.approx(0.01 + 1.0 / 10.0)


def test_traction_cut() -> None:
    c = PathTrackingController(target_speed_kmh=80.0)
    for _ in range(30):
        c.act(sensors(speed_x=50.0))  # tau = 0.30
    cmd = c.act(sensors(speed_x=50.0, wheel_spin_vel=(40.0, 40.0, 44.0, 43.0)))  # rear - front = 7 > 5
    assert cmd.components["traction_cut"] == 1.0
    assert cmd.accel == pytest.approx(0.30 + 0.01 - 0.2)
    assert -1.0 <= cmd.accel <= 1.0


def test_observe_applied_uses_fused_command_as_state() -> None:
    c = PathTrackingController(target_speed_kmh=80.0)
    c.act(sensors(speed_x=50.0))
    c.observe_applied(steer=0.0, accel=0.5)
    assert c.act(sensors(speed_x=50.0)).accel == pytest.approx(0.51)


def test_params_validation() -> None:
    with pytest.raises(ValueError, match="target_speed_kmh"):
        TrackingParams(target_speed_kmh=-1.0)
    with pytest.raises(ValueError, match="eta1"):
        TrackingParams(eta1=math.inf)
