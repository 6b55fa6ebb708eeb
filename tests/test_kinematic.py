"""The kinematic bicycle (``ego.model = "kinematic_bicycle"``): physics with numbers, and in the world."""

from __future__ import annotations

import math

import pytest

from cosim import dynamics
from cosim.dynamics import VehicleParams, initial_state, vehicle_model
from cosim.kinematic import KINEMATIC_MAX_ACCEL, kinematic_step
from cosim.scenario import Scenario, ScenarioError
from cosim.world import World

P = VehicleParams()


def drive(state, steer: float, accel: float, seconds: float, dt: float = 0.1):  # noqa: ANN001, ANN201
    for _ in range(round(seconds / dt)):
        state = kinematic_step(P, state, steer, accel, dt)
    return state


def test_two_seconds_at_20_mps_move_40_m() -> None:
    s = drive(initial_state(P, 0.0, 0.0, 0.0, 20.0), 0.0, 0.0, 2.0)
    assert (s.x, s.y, s.yaw, s.speed) == pytest.approx((40.0, 0.0, 0.0, 20.0))
    assert s.wheel_spin == pytest.approx((20.0 / P.wheel_radius,) * 4)  # rolling, no slip


def test_full_throttle_from_rest_and_full_brake() -> None:
    s = drive(initial_state(P, 0.0, 0.0, 0.0, 0.0), 0.0, 1.0, 2.0)
    assert s.speed == pytest.approx(2.0 * KINEMATIC_MAX_ACCEL)  # 6 m/s after 2 s
    assert s.x == pytest.approx(0.5 * KINEMATIC_MAX_ACCEL * 2.0**2, rel=0.02)  # 6 m (Euler: 6.075 m)
    stopped = drive(initial_state(P, 0.0, 0.0, 0.0, 10.0), 0.0, -1.0, 2.0)
    assert stopped.speed == 0.0 and stopped.x == pytest.approx(10.0**2 / (2 * 9.81), rel=0.03)  # 5.1 m, no reverse


def test_steady_turn_has_the_bicycle_yaw_rate() -> None:
    delta = 0.1  # road-wheel angle [rad]
    s = drive(initial_state(P, 0.0, 0.0, 0.0, 10.0), delta / P.max_steer, 0.0, 3.0)
    lr = P.wheelbase - P.lf  # 1.4 m
    beta = math.atan(lr / P.wheelbase * math.tan(delta))  # 0.05397 rad
    assert s.steer_angle == pytest.approx(delta)
    assert s.yaw_rate == pytest.approx(10.0 * math.sin(beta) / lr)  # 0.3853 rad/s
    assert s.yaw_rate == pytest.approx(0.3853, abs=1e-4)
    assert s.vy == pytest.approx(10.0 * math.sin(beta))  # the centre of gravity slips inwards by beta


def test_too_fast_for_the_curve_slides_only_with_tyres() -> None:
    """At 30 m/s and 0.1 rad the kinematic car turns on R = 26 m (3.5 g); the single-track one cannot."""
    kin = drive(initial_state(P, 0.0, 0.0, 0.0, 30.0), 0.1 / P.max_steer, 0.0, 1.0)
    dyn = initial_state(P, 0.0, 0.0, 0.0, 30.0)
    for _ in range(10):
        dyn = dynamics.step(P, dyn, 0.1 / P.max_steer, 0.0, 0.1)
    assert kin.speed * kin.yaw_rate > 3.0 * 9.81  # lateral acceleration beyond any tyre's grip
    assert kin.vy > 0.0  # its centre of gravity moves inwards by the geometric slip angle only
    assert dyn.vy < -3.0  # the tyre model saturates: the car slides outwards (6.4 m/s here)


def test_a_scenario_chooses_the_model_and_the_world_drives_it() -> None:
    scn = Scenario.model_validate({"name": "kin", "track": "oval", "duration_s": 5.0,
                                   "ego": {"speed_mps": 15.0, "model": "kinematic_bicycle"}})
    assert vehicle_model(scn.ego.model).name == "kinematic_bicycle"
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        for _ in range(20):
            snap = w.step(0.0, 0.0)
    finally:
        w.close()
    assert w.model.name == "kinematic_bicycle"
    assert snap.ego.speed == pytest.approx(15.0) and snap.progress_m == pytest.approx(15.0 * 2.1, rel=0.02)
    with pytest.raises((ScenarioError, ValueError), match="unknown vehicle model 'tricycle'"):
        Scenario.model_validate({"name": "x", "track": "oval", "ego": {"model": "tricycle"}})
