"""Physics tests of the single-track vehicle model (cosim.dynamics), with numbers."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.dynamics import GRAVITY, VehicleParams, VehicleState, initial_state, step

DT = 0.1  # [s] the co-simulation control step
P = VehicleParams()


def _run(params, state, steer, accel, seconds, dt=DT):
    """Constant commands for ``seconds``; returns the list of states including the start."""
    states = [state]
    for _ in range(round(seconds / dt)):
        states.append(step(params, states[-1], steer, accel, dt))
    return states


def _hold_speed(params, state, steer, v_target, seconds):
    """Constant steer with a proportional speed controller; returns the list of states."""
    states = [state]
    for _ in range(round(seconds / DT)):
        s = states[-1]
        accel = max(-1.0, min(1.0, 2.0 * (v_target - s.vx)))
        states.append(step(params, s, steer, accel, DT))
    return states


def _fit_circle_radius(states) -> float:
    """Least-squares (Kasa) circle fit of the CG path [m]."""
    x = np.array([s.x for s in states])
    y = np.array([s.y for s in states])
    a = np.column_stack([x, y, np.ones_like(x)])
    c, *_ = np.linalg.lstsq(a, x * x + y * y, rcond=None)
    cx, cy = c[0] / 2.0, c[1] / 2.0
    return float(math.sqrt(c[2] + cx * cx + cy * cy))


def _world_velocity(s: VehicleState) -> tuple[float, float]:
    c, sn = math.cos(s.yaw), math.sin(s.yaw)
    return s.vx * c - s.vy * sn, s.vx * sn + s.vy * c


def _lateral_accels(states, dt=DT) -> list[float]:
    """Path-normal acceleration [m/s^2] between consecutive states (finite differences of world velocity)."""
    out = []
    for a, b in zip(states, states[1:], strict=False):
        va, vb = _world_velocity(a), _world_velocity(b)
        ax, ay = (vb[0] - va[0]) / dt, (vb[1] - va[1]) / dt
        mx, my = 0.5 * (va[0] + vb[0]), 0.5 * (va[1] + vb[1])
        v = math.hypot(mx, my)
        out.append(abs(ax * -my + ay * mx) / v if v > 0.5 else 0.0)
    return out


def _finite(s: VehicleState) -> bool:
    vals = [s.x, s.y, s.yaw, s.vx, s.vy, s.yaw_rate, s.rpm, s.steer_angle, *s.wheel_spin]
    return all(math.isfinite(v) for v in vals)


# --- parameters and state ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("field", "value"),
    [("mass", 0.0), ("yaw_inertia", -1.0), ("wheelbase", 0.0), ("lf", 2.6), ("mu", 0.0), ("mu", -0.5),
     ("max_steer", 0.0), ("wheel_radius", 0.0), ("gear_ratios", (3.6, 3.6, 1.0)), ("rpm_shift_up", 8000.0),
     ("torque_curve_nm", (1.0, 2.0)), ("peak_long_fraction", 1.5)],
)
def test_params_validation_names_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        VehicleParams(**{field: value})


def test_params_are_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        P.mass = 1.0  # type: ignore[misc]


def test_initial_state_consistent():
    s = initial_state(P, 1.0, 2.0, 0.5, 20.0)
    assert (s.x, s.y, s.yaw, s.vx, s.vy, s.yaw_rate) == (1.0, 2.0, 0.5, 20.0, 0.0, 0.0)
    assert s.speed == 20.0
    assert s.wheel_spin == pytest.approx((20.0 / P.wheel_radius,) * 4)
    assert P.rpm_shift_down <= s.rpm <= P.rpm_shift_up
    rpm = 20.0 / P.wheel_radius * P.gear_ratios[s.gear - 1] * P.final_drive * 30.0 / math.pi
    assert s.rpm == pytest.approx(rpm)
    rest = initial_state(P, 0.0, 0.0, 0.0, 0.0)
    assert rest.gear == 1 and rest.rpm == P.rpm_idle
    bx, by = initial_state(P, 0.0, 0.0, math.pi / 2, 0.0).front_bumper(P)
    assert bx == pytest.approx(0.0, abs=1e-12) and by == pytest.approx(P.lf + P.front_overhang)


# --- longitudinal --------------------------------------------------------------------------------------


def test_full_throttle_acceleration_0_100():
    states = [initial_state(P, 0.0, 0.0, 0.0, 0.0)]
    while states[-1].vx < 100.0 / 3.6:
        states.append(step(P, states[-1], 0.0, 1.0, DT))
        assert len(states) < 200, "0-100 km/h took more than 20 s"
    t_0_100 = (len(states) - 1) * DT
    assert 6.0 <= t_0_100 <= 12.0  # measured 7.5 s
    vx = [s.vx for s in states]
    assert all(b > a for a, b in zip(vx, vx[1:], strict=False)), "speed must rise monotonically"
    gears = [s.gear for s in states]
    assert all(b >= a for a, b in zip(gears, gears[1:], strict=False))
    assert {1, 2, 3} <= set(gears)
    assert all(P.rpm_idle <= s.rpm <= P.rpm_redline for s in states)
    assert all(s.y == 0.0 and s.yaw == 0.0 and s.vy == 0.0 for s in states)


def test_full_throttle_reaches_top_gear_and_plausible_top_speed():
    s = initial_state(P, 0.0, 0.0, 0.0, 0.0)
    rpms = []
    for _ in range(900):  # 90 s
        s = step(P, s, 0.0, 1.0, DT)
        rpms.append(s.rpm)
    assert s.gear == len(P.gear_ratios)
    assert 200.0 <= s.vx * 3.6 <= 290.0  # measured about 260 km/h
    assert min(rpms) >= P.rpm_idle and max(rpms) <= P.rpm_redline


@pytest.mark.parametrize("mu", [1.0, 0.5])
def test_braking_distance_from_100_kmh(mu):
    params = VehicleParams(mu=mu)
    v0 = 100.0 / 3.6
    states = [initial_state(params, 0.0, 0.0, 0.0, v0)]
    while states[-1].vx > 0.0:
        states.append(step(params, states[-1], 0.0, -1.0, DT))
        assert len(states) < 300
    distance = states[-1].x
    # ABS uses peak_long_fraction of the friction; drag and rolling resistance shorten it a little.
    expected = v0 * v0 / (2.0 * mu * GRAVITY * params.peak_long_fraction)
    assert distance == pytest.approx(expected, rel=0.15)  # measured 40.3 m (mu 1), 79.0 m (mu 0.5)
    # it stays stopped, never reverses
    after = _run(params, states[-1], 0.0, -1.0, 2.0)
    assert all(s.vx == 0.0 for s in after)
    assert after[-1].x == pytest.approx(distance, abs=1e-12)


def test_braking_distance_scales_with_friction():
    def distance(mu):
        params = VehicleParams(mu=mu)
        s = initial_state(params, 0.0, 0.0, 0.0, 100.0 / 3.6)
        while s.vx > 0.0:
            s = step(params, s, 0.0, -1.0, DT)
        return s.x

    assert distance(0.5) / distance(1.0) == pytest.approx(2.0, rel=0.1)  # measured 1.96


def test_wheel_spin_on_low_friction():
    params = VehicleParams(mu=0.3)
    s = initial_state(params, 0.0, 0.0, 0.0, 2.0)
    assert s.gear == 1
    spins = []
    for _ in range(10):
        s = step(params, s, 0.0, 1.0, DT)
        assert s.gear <= 2
        rear = 0.5 * (s.wheel_spin[2] + s.wheel_spin[3])
        front = 0.5 * (s.wheel_spin[0] + s.wheel_spin[1])
        spins.append(rear / front)
        assert front == pytest.approx(s.vx / params.wheel_radius, rel=1e-9)
    assert max(spins) > 1.5
    # traction-limited: acceleration about peak_long_fraction * mu * g * (rear load share)
    ax_limit = params.peak_long_fraction * params.mu * GRAVITY * params.lf / params.wheelbase
    assert (s.vx - 2.0) / 1.0 <= ax_limit * 1.01
    # on dry road, from cruising speed in 4th gear, the wheels barely slip
    dry = step(P, initial_state(P, 0.0, 0.0, 0.0, 25.0), 0.0, 1.0, DT)
    assert dry.wheel_spin[2] / dry.wheel_spin[0] == pytest.approx(1.0, abs=0.05)


# --- lateral -------------------------------------------------------------------------------------------


def _understeer_gradient(p: VehicleParams) -> float:
    """K [rad/(m/s^2)] of the linear single-track model."""
    return p.mass / p.wheelbase * (p.lr / p.cornering_stiffness_front - p.lf / p.cornering_stiffness_rear)


def test_steady_cornering_matches_understeer_prediction():
    steer = 0.142  # road-wheel angle 0.052 rad: kinematic radius 50 m
    delta = steer * P.max_steer
    states = _hold_speed(P, initial_state(P, 0.0, 0.0, 0.0, 10.0), steer, 10.0, 40.0)
    tail = states[-100:]
    v = float(np.mean([s.speed for s in tail]))
    predicted = (P.wheelbase + _understeer_gradient(P) * v * v) / math.tan(delta)
    r_fit = _fit_circle_radius(tail)
    r_rate = tail[-1].speed / tail[-1].yaw_rate
    assert r_fit == pytest.approx(predicted, rel=0.10)  # measured 52.3 m vs 52.2 m predicted
    assert r_rate == pytest.approx(predicted, rel=0.10)
    assert r_fit > P.wheelbase / math.tan(delta)  # understeer: wider than kinematic (50.0 m)
    assert tail[-1].steer_angle == pytest.approx(delta)


def test_low_speed_follows_kinematic_radius():
    steer = 1.0
    delta = P.max_steer
    r_kin = math.hypot(P.lr, P.wheelbase / math.tan(delta))  # CG circle of the kinematic bicycle
    states = _hold_speed(P, initial_state(P, 0.0, 0.0, 0.0, 1.5), steer, 1.5, 40.0)
    tail = states[-150:]
    assert max(s.speed for s in tail) < 2.0
    assert _fit_circle_radius(tail) == pytest.approx(r_kin, rel=0.02)  # 7.14 m
    assert tail[-1].speed / tail[-1].yaw_rate == pytest.approx(r_kin, rel=0.02)


def test_too_fast_slides_wide_and_saturates_lateral_acceleration():
    for mu in (1.0, 0.5):
        params = VehicleParams(mu=mu)
        steer = 0.5  # road-wheel angle 0.183 rad: kinematic radius 14 m
        r_kin = params.wheelbase / math.tan(steer * params.max_steer)
        v0 = 25.0  # v^2 / r_kin = 44 m/s^2 >> mu g
        states = _run(params, initial_state(params, 0.0, 0.0, 0.0, v0), steer, 0.0, 2.0)
        a_lat = _lateral_accels(states)
        assert max(a_lat) <= 1.05 * mu * GRAVITY  # measured max 0.98 mu g
        assert max(a_lat) >= 0.85 * mu * GRAVITY  # it does use the grip
        # path radius over the second second (after the steering settled) is much wider than kinematic
        radii = [0.5 * (a.speed + b.speed) ** 2 / acc for a, b, acc in zip(states[10:], states[11:], a_lat[10:],
                                                                               strict=False)]
        assert min(radii) > 2.0 * r_kin
        assert _fit_circle_radius(states[10:]) > 2.0 * r_kin
        assert all(_finite(s) for s in states)


def test_steer_direction_and_mirror_symmetry():
    start = initial_state(P, 0.0, 0.0, 0.0, 10.0)
    left = _run(P, start, 1.0, 0.2, 1.0)[-1]
    right = _run(P, start, -1.0, 0.2, 1.0)[-1]
    assert left.yaw > 0.1 and left.y > 0.0 and left.yaw_rate > 0.0
    assert right.yaw < -0.1 and right.y < 0.0 and right.yaw_rate < 0.0
    assert right.x == pytest.approx(left.x, abs=1e-9)
    assert right.y == pytest.approx(-left.y, abs=1e-9)
    assert right.yaw == pytest.approx(-left.yaw, abs=1e-9)
    assert right.vy == pytest.approx(-left.vy, abs=1e-9)
    assert right.wheel_spin == pytest.approx((left.wheel_spin[1], left.wheel_spin[0], left.wheel_spin[3],
                                              left.wheel_spin[2]), abs=1e-9)


def test_steering_actuator_is_fast_but_rate_limited():
    s = step(P, initial_state(P, 0.0, 0.0, 0.0, 10.0), 1.0, 0.0, DT)
    assert s.steer_angle == pytest.approx(P.max_steer)  # 0.366 rad reachable within one 0.1 s step
    s = step(P, initial_state(P, 0.0, 0.0, 0.0, 10.0), 1.0, 0.0, 0.05)
    assert s.steer_angle == pytest.approx(P.max_steer_rate * 0.05)


def test_yaw_is_wrapped():
    states = _hold_speed(P, initial_state(P, 0.0, 0.0, 3.0, 5.0), 1.0, 5.0, 30.0)
    assert all(-math.pi <= s.yaw <= math.pi for s in states)
    assert any(s.yaw < 0.0 for s in states)


# --- robustness ----------------------------------------------------------------------------------------


def test_standing_car_stays_still():
    start = initial_state(P, 3.0, 4.0, 1.0, 0.0)
    for steer in (0.0, 1.0):
        for accel in (0.0, -1.0):
            end = _run(P, start, steer, accel, 10.0)[-1]
            assert (end.x, end.y, end.vx, end.vy, end.yaw_rate) == (3.0, 4.0, 0.0, 0.0, 0.0)
            assert end.yaw == pytest.approx(1.0) and end.rpm == P.rpm_idle and end.gear == 1


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_commands_count_as_zero(bad):
    s = initial_state(P, 0.0, 0.0, 0.0, 15.0)
    assert step(P, s, bad, bad, DT) == step(P, s, 0.0, 0.0, DT)
    assert _finite(step(P, s, bad, 1.0, DT)) and _finite(step(P, s, 1.0, bad, DT))


def test_commands_are_clipped():
    s = initial_state(P, 0.0, 0.0, 0.0, 15.0)
    assert step(P, s, 5.0, -7.0, DT) == step(P, s, 1.0, -1.0, DT)


def test_bad_dt_rejected():
    s = initial_state(P, 0.0, 0.0, 0.0, 15.0)
    for dt in (0.0, -0.1, math.nan, math.inf):
        with pytest.raises(ValueError, match="dt"):
            step(P, s, 0.0, 0.0, dt)


_command = st.one_of(st.floats(-1.0, 1.0), st.sampled_from([math.nan, math.inf, -math.inf, 3.0, -3.0]))


@settings(max_examples=60, deadline=None)
@given(
    v0=st.floats(0.0, 60.0),
    mu=st.floats(0.2, 1.2),
    dt=st.sampled_from([0.02, 0.1, 0.2]),
    commands=st.lists(st.tuples(_command, _command), min_size=1, max_size=80),
)
def test_random_commands_keep_state_finite(v0, mu, dt, commands):
    params = VehicleParams(mu=mu)
    s = initial_state(params, 0.0, 0.0, 0.0, v0)
    for steer, accel in commands:
        for _ in range(3):
            s = step(params, s, steer, accel, dt)
            assert _finite(s)
            assert s.vx >= 0.0
            assert params.rpm_idle <= s.rpm <= params.rpm_redline
            assert 1 <= s.gear <= len(params.gear_ratios)
            assert abs(s.steer_angle) <= params.max_steer + 1e-12
            # no wheel turns backwards beyond the offset a yaw rate gives the two sides of an axle
            yaw_offset = abs(s.yaw_rate) * 0.5 * params.track_width / params.wheel_radius
            assert min(s.wheel_spin) > -1.0 - yaw_offset
            assert s.speed < 100.0
