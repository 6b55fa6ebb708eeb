"""The safety layer's laws against hand-computed values, and the speed profile on known geometry."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from agents.idm_stanley import pure_pursuit_steer, stanley_steer
from agents.safe_controllers import (
    DEFAULT_SAFETY,
    PresetError,
    load_preset,
    params_to_toml,
    speed_keeping_floor,
)
from agents.safety import (
    EgoState,
    Obstacle,
    accel_command,
    adaptive_weights,
    cbf_accel_bound,
    cut_in_closing_limit,
    danger_level,
    friction_circle_decel,
    idm_acceleration,
    idm_desired_gap,
    in_path,
    rss_safe_distance,
    steer_for_offset,
    time_to_collision,
)
from agents.speed_profile import SpeedProfile, SpeedProfileParams, curve_speed, smoothed_curvature
from cosim import dynamics
from cosim.geometry import Track


def test_rss_safe_distance_by_hand() -> None:
    # v_r 20, v_f 15, rho 0.5, a_acc 2, a_bmin 4, a_bmax 8:
    # 20*0.5 + 2*0.25/2 + (20 + 0.5*2)^2 / 8 - 15^2 / 16 = 10 + 0.25 + 55.125 - 14.0625 = 51.3125 m
    assert rss_safe_distance(20.0, 15.0, 0.5, 2.0, 4.0, 8.0) == pytest.approx(51.3125)
    # a fast lead far outbrakes a standing ego: the bracket is negative, d_min = 0
    assert rss_safe_distance(0.0, 30.0, 0.5, 2.0, 4.0, 8.0) == 0.0


def test_cut_in_closing_limit_by_hand() -> None:
    # gap 10 m, braking 7 m/s^2 after 0.3 s: dv = 7 (sqrt(0.09 + 20/7) - 0.3) = 9.917071 m/s, and indeed
    # 9.917071 * 0.3 + 9.917071^2 / 14 = 2.975121 + 7.024879 = 10 m
    assert cut_in_closing_limit(10.0, 7.0, 0.3) == pytest.approx(9.917071, abs=1e-6)
    dv = cut_in_closing_limit(10.0, 7.0, 0.3)
    assert dv * 0.3 + dv * dv / 14.0 == pytest.approx(10.0)
    assert cut_in_closing_limit(0.0, 7.0, 0.3) == 0.0
    assert cut_in_closing_limit(-1.0, 7.0, 0.3) == 0.0


def test_in_path_stops_the_ego_at_its_lane_reference() -> None:
    # the ego at e = +1 m moving right at 2.7 m/s (a lane change to the axis); a car at e = -3.3 m ahead.
    # Extrapolated for 1 s the ego would be at -1.7 m, 1.6 m from the car (< 1.8 + 0.4): in the path; but it
    # stops at its reference e_ref = 0, 3.3 m from the car: not in the path
    ego = EgoState(s=0.0, e=1.0, psi=0.0, v_s=23.0, v_e=-2.7, speed=23.2, kappa=0.0)
    car = Obstacle(ds=10.0, e=-3.3, gap=5.5, v_s=15.0, v_e=0.0)
    assert in_path(car, ego, 1.8, 0.4, 1.0)
    assert not in_path(car, ego, 1.8, 0.4, 1.0, e_ref=0.0)
    assert in_path(car, ego, 1.8, 0.4, 1.0, e_ref=-3.3)  # changing into its lane: in the path


def test_friction_circle_decel_by_hand() -> None:
    # a curve needing 6 m/s^2 at mu 1, with the 25 % reserve: sqrt(9.81^2 - 7.5^2) = sqrt(96.2361 - 56.25)
    # = 6.323456 m/s^2 left to brake; without a reserve sqrt(96.2361 - 36) = 7.761192
    assert friction_circle_decel(6.0, 1.0) == pytest.approx(6.323456, abs=1e-6)
    assert friction_circle_decel(6.0, 1.0, reserve=1.0) == pytest.approx(7.761192, abs=1e-6)
    assert friction_circle_decel(0.0, 0.5) == pytest.approx(4.905)  # straight: all of mu g
    assert friction_circle_decel(12.0, 1.0) == pytest.approx(0.2 * 9.81)  # beyond the limit: the floor


def test_speed_keeping_floor_by_hand() -> None:
    # fused 0.1, envelope 0.6, danger 0.25, share 1: 0.1 + 1 * 0.75 * 0.5 = 0.475
    assert speed_keeping_floor(0.1, 0.6, 0.25, 1.0) == pytest.approx(0.475)
    assert speed_keeping_floor(0.1, 0.6, 0.0, 1.0) == pytest.approx(0.6)  # no danger: the envelope's pace
    assert speed_keeping_floor(0.1, 0.6, 1.0, 1.0) == pytest.approx(0.1)  # full danger: the paper's fusion
    assert speed_keeping_floor(0.1, 0.6, 0.0, 0.0) == pytest.approx(0.1)  # share 0: bounds only
    assert speed_keeping_floor(0.5, -0.2, 0.0, 1.0) == pytest.approx(0.5)  # never below the fused command


def test_idm_by_hand() -> None:
    # v 20, v0 30, s 30, dv 5, a 1.5, b 3, s0 2, T 1.5:
    # s* = 2 + 20*1.5 + 20*5 / (2*sqrt(4.5)) = 32 + 23.5702 = 55.5702 m
    # a = 1.5 * (1 - (20/30)^4 - (55.5702/30)^2) = 1.5 * (0.802469 - 3.431163) = -3.94305 m/s^2
    assert idm_desired_gap(20.0, 5.0, 2.0, 1.5, 1.5, 3.0) == pytest.approx(55.570226, rel=1e-6)
    a = idm_acceleration(20.0, 30.0, 30.0, 5.0, a_max=1.5, b=3.0, s0=2.0, T=1.5)
    assert a == pytest.approx(-3.943046, rel=1e-6)
    # free road at v0: zero; standing still on a free road: a_max
    assert idm_acceleration(30.0, 30.0, None, 0.0, a_max=1.5, b=3.0, s0=2.0, T=1.5) == pytest.approx(0.0)
    assert idm_acceleration(0.0, 30.0, None, 0.0, a_max=1.5, b=3.0, s0=2.0, T=1.5) == pytest.approx(1.5)
    # an opening gap (dv < 0) never makes s* smaller than s0
    assert idm_desired_gap(10.0, -50.0, 2.0, 1.5, 1.5, 3.0) == 2.0


def test_stanley_and_pure_pursuit_by_hand() -> None:
    # psi 0.1 rad, path 0.5 m left of the front axle, v 10, k 2.5, k_soft 1: 0.1 + atan(1.25 / 11) = 0.213151
    assert stanley_steer(0.1, 0.5, 10.0, 2.5, 1.0) == pytest.approx(0.2131510, rel=1e-6)
    # with the curvature feed-forward of a 20 m radius, wheelbase 2.6: + atan(0.13)
    assert stanley_steer(0.0, 0.0, 10.0, 2.5, 1.0, 1 / 20, 2.6) == pytest.approx(math.atan(0.13))
    # pure pursuit: goal 30 deg left at 10 m, L 2.6: atan(2*2.6*0.5 / 10) = atan(0.26)
    assert pure_pursuit_steer(math.radians(30), 10.0, 2.6) == pytest.approx(math.atan(0.26))


def test_curve_speed_by_hand() -> None:
    # R 15 m, a_lat 0.7 * 9.81: sqrt(6.867 * 15) = 10.1491 m/s
    assert curve_speed(1 / 15, 0.7 * 9.81) == pytest.approx(10.149138, rel=1e-6)
    assert math.isinf(curve_speed(0.0, 5.0))


def test_ttc_cbf_danger_weights_by_hand() -> None:
    assert time_to_collision(20.0, 5.0) == 4.0
    assert math.isinf(time_to_collision(20.0, -1.0))
    assert time_to_collision(-0.1, 5.0) == 0.0
    # h = 40 - 51.3125 = -11.3125; slope = 0.5 + 21/4 = 5.75; (1*h + (15 - 20)) / 5.75 = -2.83696
    assert cbf_accel_bound(40.0, 20.0, 15.0, 1.0, rho=0.5, a_acc=2.0, a_bmin=4.0, a_bmax=8.0) == pytest.approx(
        -2.8369565, rel=1e-6)
    # TTC 2.75 s halfway between warn 4 and crit 1.5; gap far above its warn distance
    assert danger_level(2.75, 100.0, 30.0, ttc_warn=4.0, ttc_crit=1.5, gap_crit=2.0) == pytest.approx(0.5)
    assert danger_level(math.inf, 16.0, 30.0, ttc_warn=4.0, ttc_crit=1.5, gap_crit=2.0) == pytest.approx(0.5)
    # danger 0.5 toward beta_max 0.6: beta 0.45, alpha and lambda scaled by 0.55 / 0.7
    a, b, lam = adaptive_weights(0.4, 0.3, 0.3, 0.5, 0.6)
    assert (a, b, lam) == pytest.approx((0.4 * 0.55 / 0.7, 0.45, 0.3 * 0.55 / 0.7))
    assert a + b + lam == pytest.approx(1.0)
    assert adaptive_weights(0.4, 0.3, 0.3, 0.0, 0.6) == pytest.approx((0.4, 0.3, 0.3))


def test_steer_for_offset_inverts_the_prediction() -> None:
    L, max_steer, v, t, psi, kappa, e = 2.6, 0.366, 15.0, 0.8, 0.05, 0.01, 0.3
    cmd = steer_for_offset(1.0, e, psi, v, kappa, t, L, max_steer)
    yaw_rate = v * math.tan(cmd * max_steer) / L
    e_t = e + v * t * math.sin(psi) + 0.5 * v * t * t * (yaw_rate - v * kappa)
    assert e_t == pytest.approx(1.0)


@pytest.mark.parametrize(("a", "v"), [(-3.0, 20.0), (-6.0, 15.0), (1.0, 10.0), (0.0, 25.0)])
def test_accel_command_gives_that_acceleration_in_our_dynamics(a: float, v: float) -> None:
    p = dynamics.VehicleParams()
    st = dynamics.initial_state(p, 0.0, 0.0, 0.0, v)
    for _ in range(10):  # settle gear and wheel speeds
        st = dynamics.step(p, st, 0.0, accel_command(0.0, st.vx, p, st.gear), 0.1)
    v0 = st.vx
    for _ in range(10):
        st = dynamics.step(p, st, 0.0, accel_command(a, st.vx, p, st.gear), 0.1)
    measured = (st.vx - v0) / 1.0
    assert measured == pytest.approx(a, abs=0.35 + 0.1 * abs(a))


# ------------------------------------------------------------------------------------------ profile
def _circle_track(radius: float, n: int = 400) -> Track:
    t = np.linspace(0.0, 2 * math.pi, n, endpoint=False)
    pts = np.column_stack((radius * np.cos(t), radius * np.sin(t)))
    length = 2 * math.pi * radius
    return Track("circle", Path("none.net.xml"), ("e0",), pts, [(0.0, "e0", False, 30.0, (length,))], 2, 7.0)


def _square_track(side: float) -> Track:
    """A square loop with sharp 90 degree corners (a raw polyline's kinks), vertices every metre."""
    edges = []
    corners = [(0, 0), (side, 0), (side, side), (0, side)]
    for (x0, y0), (x1, y1) in zip(corners, corners[1:] + corners[:1], strict=True):
        for k in range(int(side)):
            edges.append((x0 + (x1 - x0) * k / side, y0 + (y1 - y0) * k / side))
    pts = np.asarray(edges, dtype=float)
    return Track("square", Path("none.net.xml"), ("e0",), pts, [(0.0, "e0", False, 30.0, (4 * side,))], 2, 7.0)


def test_smoothed_curvature_of_a_circle_and_of_a_kink() -> None:
    tr = _circle_track(15.0)
    k = smoothed_curvature(tr, 10.0)
    assert np.allclose(k, 1 / 15.0, rtol=0.02)
    sq = _square_track(100.0)
    k = smoothed_curvature(sq, 10.0)
    # a 90 degree kink becomes the 90 degree turn spread over the 10 m window: peak (pi/2)/10
    assert k.max() == pytest.approx((math.pi / 2) / 10.0, rel=0.05)
    assert np.all(k >= -1e-9)


def test_profile_slows_for_the_curve_and_brakes_in_time() -> None:
    tr = _circle_track(15.0)
    prof = SpeedProfile(tr, mu=1.0, params=SpeedProfileParams(lat_share=0.7))
    # on the axis of an R 15 m circle: the friction speed; on the inner side (e = +2 m, left) slower
    assert prof.allowed_speed(10.0, 0.0) == pytest.approx(math.sqrt(0.7 * 9.81 * 15.0), rel=0.02)
    assert prof.allowed_speed(10.0, 2.0) == pytest.approx(math.sqrt(0.7 * 9.81 * 13.0), rel=0.02)
    # lower friction, lower speed
    assert SpeedProfile(tr, mu=0.5).allowed_speed(10.0) == pytest.approx(math.sqrt(0.35 * 9.81 * 15.0), rel=0.02)
    sq = _square_track(200.0)
    p = SpeedProfileParams(a_brake_mps2=3.0)
    prof = SpeedProfile(sq, mu=1.0, params=p)
    s, v = prof.lap_profile()
    # the backward pass: toward the corner, speeds fall no faster than braking at a_brake allows
    dv2 = np.diff(v ** 2)
    assert np.all(dv2 >= -2 * 3.0 * p.step_m - 1e-6)
    assert dv2.min() == pytest.approx(-2 * 3.0 * p.step_m)
    # and it equals the minimum form at every point (checked at a few)
    for x in (50.0, 180.0, 195.0, 399.0):
        i = int(round(x / p.step_m))
        assert prof.allowed_speed(x) == pytest.approx(v[i], rel=1e-3, abs=1e-3)
    # far before a corner the lane speed limit rules; at the corner the kink's speed
    assert SpeedProfile(_square_track(300.0), params=p).allowed_speed(100.0) == pytest.approx(30.0)
    # 100 m before the corner, whose smoothed curvature is full from 4 m before the vertex: sqrt(v_c^2 + 2*3*96)
    assert prof.allowed_speed(100.0) == pytest.approx(math.sqrt(v.min() ** 2 + 2 * 3.0 * 96.0), rel=1e-3)
    assert v[0] < 12.0


def test_accel_limit_brakes_for_the_corner_ahead() -> None:
    sq = _square_track(200.0)
    prof = SpeedProfile(sq, mu=1.0, params=SpeedProfileParams(a_brake_mps2=3.0))
    v_corner = float(prof.v_max(200.0))
    a, _ = prof.accel_limit(150.0, 0.0, 25.0)  # 50 m before the corner at 25 m/s
    # at least the constant deceleration that makes the corner: (v_c^2 - 25^2) / (2 * 50), looked up
    # within 1 m of the corner's apex
    assert a <= (v_corner ** 2 - 25.0 ** 2) / (2 * 51.0) + 1e-6
    a_free, _ = prof.accel_limit(20.0, 0.0, 20.0)
    assert a_free > 0.0
    # fusion_safe's bound brakes the same when a corner requires it ...
    near = prof.at(150.0, 0.0, 25.0)
    assert near.a_brake_only <= (v_corner ** 2 - 25.0 ** 2) / (2 * 51.0) + 1e-6
    # ... but far from it only pulls toward v_allowed: k_speed (v_allowed - v), here 1.5 * (30 - 10) = 30,
    # where a_limit also caps the acceleration toward the far corner as if accelerating all the way to it
    far = SpeedProfile(_square_track(300.0), params=SpeedProfileParams(a_brake_mps2=3.0)).at(100.0, 0.0, 10.0)
    assert far.v_allowed == pytest.approx(30.0)
    assert far.a_brake_only == pytest.approx(1.5 * (30.0 - 10.0))
    assert far.a_limit < far.a_brake_only


# ------------------------------------------------------------------------------------------ presets
def test_preset_round_trip_and_errors(tmp_path: Path) -> None:
    path = tmp_path / "x.toml"
    path.write_text(params_to_toml("x_tuned", DEFAULT_SAFETY, "test"))
    name, desc, params = load_preset(path)
    assert (name, desc, params) == ("x_tuned", "test", DEFAULT_SAFETY)
    path.write_text('name = "y"\n[params]\nbogus = 1.0\n')
    with pytest.raises(PresetError, match="params.bogus: unknown parameter"):
        load_preset(path)
    path.write_text('name = "y"\n[params]\nalpha = 0.9\n')
    with pytest.raises(PresetError, match="sum to 1"):
        load_preset(path)
    path.write_text('name = "y"\n[params]\nlane_hold_s = 3\n[params.profile]\nstep_m = 2\n')  # TOML integers
    assert load_preset(path)[2] == replace(DEFAULT_SAFETY, lane_hold_s=3.0,
                                           profile=replace(DEFAULT_SAFETY.profile, step_m=2.0))
    for bad, field in (("lane_hold_s = true", "SafetyParams.lane_hold_s"), ('lane_hold_s = "3"', "SafetyParams.lane_hold_s"),
                       ('[params.profile]\nstep_m = true', "SpeedProfileParams.step_m")):
        path.write_text(f'name = "y"\n[params]\n{bad}\n')
        with pytest.raises(PresetError, match=f"params: {field} must be a finite number"):
            load_preset(path)


# ------------------------------------------------------------------------------------------ on real SUMO
def test_the_speed_profile_keeps_path_tracking_on_a_users_tight_net() -> None:
    """A net made with netconvert from hand-written corners of R 10-15 m: the paper's tracking leaves the
    road, its profile variant drives a lap and more without leaving it, as fusion_safe does."""
    from cosim.runner import run_episode

    paper = run_episode("user_tight_corners", "tracking", seed=0, duration_s=60.0).summary
    assert paper["offroad_events"] > 0
    for ctrl in ("tracking_profile", "fusion_safe"):
        s = run_episode("user_tight_corners", ctrl, seed=0, duration_s=60.0).summary
        assert s["offroad_events"] == 0 and s["collisions"] == 0, (ctrl, s["offroad_events"])
        assert s["laps"] > 1.0, (ctrl, s["laps"])


@pytest.mark.parametrize("ctrl", ["fusion_safe", "fusion_profile", "tracking_profile", "idm_stanley"])
@pytest.mark.parametrize("bad", ["track_s_m", "track_pos", "angle", "speed_x", "nearby"])
def test_new_controllers_give_finite_commands_and_flag_broken_inputs(ctrl: str, bad: str) -> None:
    from cosim.registry import make_controller
    from cosim.runner import controller_context
    from cosim.scenario import load_scenario
    from cosim.sensors import TorcsSensors, empty_opponents

    c = make_controller(ctrl, controller_context(load_scenario("ext_slow_lead")))
    c.reset(0)
    good = dict(angle=0.01, track_pos=0.1, track=np.full(19, 20.0), opponents=empty_opponents(), speed_x=60.0,
                speed_y=0.0, speed_z=0.0, rpm=3000.0, wheel_spin_vel=np.full(4, 50.0), gear=3, track_s_m=100.0,
                nearby=((20.0, 0.0, 15.5),), nearby_velocity=((-3.0, 0.0),))
    ok = c.act(TorcsSensors(**good))  # type: ignore[arg-type]
    assert math.isfinite(ok.steer) and math.isfinite(ok.accel) and ok.components["invalid_input"] == 0.0
    broken = dict(good, **({"nearby": ((float("nan"), 0.0, 15.5),)} if bad == "nearby" else {bad: float("nan")}))
    cmd = c.act(TorcsSensors(**broken))  # type: ignore[arg-type]
    assert math.isfinite(cmd.steer) and math.isfinite(cmd.accel) and -1.0 <= cmd.accel <= 1.0
    if bad != "nearby":  # a broken neighbour row is dropped; a broken own reading is flagged
        assert cmd.components["invalid_input"] == 1.0


def test_lane_change_reference_is_a_half_cosine_and_the_policy_yields_its_steering_off_the_axis() -> None:
    from agents.safe_controllers import DEFAULT_SAFETY, lane_change_offset, lane_steer

    # 0 -> -3.33 m at a peak of 2 m/s: T = pi * 3.33 / 4 = 2.615 s; halfway in time, halfway in offset
    T = math.pi * 3.33 / 4.0
    assert lane_change_offset(0.0, -3.33, 0.0, 2.0) == pytest.approx(0.0)
    assert lane_change_offset(0.0, -3.33, T / 2, 2.0) == pytest.approx(-1.665)
    assert lane_change_offset(0.0, -3.33, T, 2.0) == pytest.approx(-3.33)
    assert lane_change_offset(0.0, -3.33, T + 5.0, 2.0) == -3.33
    # the peak lateral speed (at T/2) is the stated 2 m/s
    dt = 1e-4
    rate = (lane_change_offset(0.0, -3.33, T / 2 + dt, 2.0) - lane_change_offset(0.0, -3.33, T / 2 - dt, 2.0)) / (2 * dt)
    assert rate == pytest.approx(-2.0, rel=1e-4)
    # off the axis the policy's steering is path tracking's by default; share 1 keeps the policy's
    assert lane_steer(0.65, -0.41, DEFAULT_SAFETY.off_axis_policy_steer) == pytest.approx(-0.41)
    assert lane_steer(0.65, -0.41, 1.0) == pytest.approx(0.65)
    assert lane_steer(0.6, -0.4, 0.25) == pytest.approx(0.25 * 0.6 - 0.75 * 0.4)
