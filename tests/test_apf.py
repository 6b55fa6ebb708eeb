"""APF: the authors' sector sums against hand-worked values, exact-geometry signs and cut-off, guards."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agents.apf import (
    COS_PHI,
    SIN_PHI,
    APFController,
    APFParams,
    apf_exact,
    apf_paper,
    repulsive_force_exact,
    repulsive_force_paper,
)
from cosim.sensors import TorcsSensors, empty_opponents


def opponents_with(**sectors: float) -> np.ndarray:
    d = empty_opponents()
    for key, dist in sectors.items():
        d[int(key[1:])] = dist
    return d


def test_tables_are_sector_upper_edges() -> None:
    # phi_i = (i+1)*10 deg: sector 18 -> 190 deg, sector 9 -> 100 deg, sector 35 -> 360 deg.
    assert SIN_PHI[18] == pytest.approx(-0.17364817766693047)
    assert COS_PHI[18] == pytest.approx(-0.984807753012208)
    assert SIN_PHI[9] == pytest.approx(0.984807753012208)
    assert COS_PHI[35] == pytest.approx(1.0)


def test_empty_road_is_exactly_zero() -> None:
    assert repulsive_force_paper(empty_opponents()) == (0.0, 0.0)
    r = apf_paper(empty_opponents())
    assert r.n_vehicles == 0 and r.n_invalid == 0


def test_car_straight_ahead_20m_brakes() -> None:
    # tau_f = 10*cos(190 deg)/20**1.5 = 10*(-0.98480775)/89.4427191 = -0.11010485
    # delta_f = -20*sin(190 deg)/20**1.5 = -20*(-0.17364818)/89.4427191 = +0.03882891 (upper-edge bias: left)
    delta_f, tau_f = repulsive_force_paper(opponents_with(s18=20.0))
    assert tau_f == pytest.approx(-0.110104854025206, abs=1e-12)
    assert delta_f == pytest.approx(0.03882891294322174, abs=1e-12)
    assert tau_f < 0.0


def test_car_on_left_10m_steers_right() -> None:
    # delta_f = -20*sin(100 deg)/10**1.5 = -20*0.98480775/31.6227766 = -0.62284711
    # tau_f = 10*cos(100 deg)/10**1.5 = 10*(-0.17364818)/31.6227766 = -0.05491238
    delta_f, tau_f = repulsive_force_paper(opponents_with(s9=10.0))
    assert delta_f == pytest.approx(-0.6228471113822248, abs=1e-12)
    assert tau_f == pytest.approx(-0.05491237529650834, abs=1e-12)


def test_two_vehicles_sum() -> None:
    delta_f, tau_f = repulsive_force_paper(opponents_with(s18=20.0, s9=10.0))
    assert delta_f == pytest.approx(0.03882891294322174 - 0.6228471113822248, abs=1e-12)
    assert tau_f == pytest.approx(-0.110104854025206 - 0.05491237529650834, abs=1e-12)


def test_car_behind_accelerates() -> None:
    # sector 35 -> phi 360 deg: cos = 1 -> tau_f = 10/10**1.5 = +0.31622777
    _, tau_f = repulsive_force_paper(opponents_with(s35=10.0))
    assert tau_f == pytest.approx(10.0 / 10.0**1.5)


def test_bad_readings_ignored_and_flagged() -> None:
    d = opponents_with(s18=20.0)
    d[0], d[1], d[2] = np.nan, np.inf, -3.0
    r = apf_paper(d)
    assert r.n_invalid == 3 and r.invalid and r.n_vehicles == 1
    assert r.tau_f == pytest.approx(-0.110104854025206, abs=1e-12)


def test_distance_floor_keeps_finite() -> None:
    p = APFParams()
    r = apf_paper(opponents_with(s9=0.0))
    assert r.delta_f == pytest.approx(-20.0 * SIN_PHI[9] / p.min_distance_m**1.5)


def test_wrong_length_rejected() -> None:
    with pytest.raises(ValueError, match="36 sectors"):
        repulsive_force_paper(np.full(19, 200.0))


def test_params_validation() -> None:
    with pytest.raises(ValueError, match="eta"):
        APFParams(eta=0.0)
    with pytest.raises(ValueError, match="k_fx"):
        APFParams(k_fx=math.nan)


def test_exact_obstacle_ahead_brakes_without_steer() -> None:
    # F_x = -cos(0)/8**1.5 -> tau_f = 10*F_x = -0.44194174; F_y = 0
    delta_f, tau_f = repulsive_force_exact(np.array([[10.0, 0.0]]), np.array([8.0]))
    assert tau_f == pytest.approx(-0.44194173824159216)
    assert delta_f == pytest.approx(0.0, abs=1e-15)


def test_exact_obstacle_left_steers_right() -> None:
    # theta = +90 deg (left): F_y = -1/5**1.5 -> delta_f = 20*F_y = -1.78885438
    delta_f, tau_f = repulsive_force_exact(np.array([[0.0, 6.0]]), np.array([5.0]))
    assert delta_f == pytest.approx(-1.7888543819998317)
    assert tau_f == pytest.approx(0.0, abs=1e-12)
    # mirrored on the right: steer left
    delta_r, _ = repulsive_force_exact(np.array([[0.0, -6.0]]), np.array([5.0]))
    assert delta_r == pytest.approx(1.7888543819998317)


def test_exact_matches_paper_signs() -> None:
    # a car ahead-left at 30 deg: both forms brake and steer right
    theta = math.radians(30.0)
    pos = np.array([[20 * math.cos(theta), 20 * math.sin(theta)]])
    de, te = repulsive_force_exact(pos, np.array([20.0]))
    # TORCS sector of bearing +30 deg: car_angle = -30 -> floor(150/10) = 15
    dp, tp = repulsive_force_paper(opponents_with(s15=20.0))
    assert de < 0 and dp < 0 and te < 0 and tp < 0


def test_exact_cutoff_is_zero_and_empty_is_zero() -> None:
    p = APFParams(cutoff_m=50.0)
    assert repulsive_force_exact(np.array([[60.0, 0.0]]), np.array([55.0]), p) == (0.0, 0.0)
    assert repulsive_force_exact(np.zeros((0, 2)), np.zeros(0), p) == (0.0, 0.0)
    assert repulsive_force_exact(np.array([[50.0, 0.0]]), np.array([49.9]), p)[1] < 0.0


def test_exact_guards() -> None:
    r = apf_exact(np.array([[10.0, 0.0], [np.nan, 1.0], [5.0, 0.0]]), np.array([8.0, 3.0, -1.0]))
    assert r.n_invalid == 2 and r.n_vehicles == 1
    assert r.tau_f == pytest.approx(-0.44194173824159216)
    r0 = apf_exact(np.array([[1.0, 0.0]]), np.array([0.0]))
    assert r0.tau_f == pytest.approx(-10.0 / 0.5**1.5)
    with pytest.raises(ValueError, match="rows"):
        apf_exact(np.zeros((2, 2)), np.zeros(3))


def test_controller_components() -> None:
    s = TorcsSensors(angle=0.0, track_pos=0.0, track=np.full(19, 200.0), opponents=opponents_with(s9=10.0),
                     speed_x=50.0, speed_y=0.0, speed_z=0.0, rpm=3000.0, wheel_spin_vel=np.zeros(4), gear=2)
    ctl = APFController()
    ctl.reset(0)
    cmd = ctl.act(s)
    assert cmd.components["delta_f"] == pytest.approx(-0.6228471113822248)
    assert cmd.steer == pytest.approx(-0.6228471113822248)
    assert cmd.components["apf_invalid"] == 0.0


floats = st.floats(allow_nan=True, allow_infinity=True, width=64)


@settings(max_examples=200, deadline=None)
@given(st.lists(floats, min_size=36, max_size=36))
def test_paper_outputs_finite_and_bounded(values: list[float]) -> None:
    p = APFParams()
    bx, by = p.max_abs_per_vehicle()
    delta_f, tau_f = repulsive_force_paper(np.array(values), p)
    assert math.isfinite(delta_f) and math.isfinite(tau_f)
    assert abs(delta_f) <= 36 * bx + 1e-9 and abs(tau_f) <= 36 * by + 1e-9


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(floats, floats, floats), min_size=0, max_size=12))
def test_exact_outputs_finite_and_bounded(rows: list[tuple[float, float, float]]) -> None:
    p = APFParams()
    pos = np.array([[x, y] for x, y, _ in rows], dtype=float).reshape(-1, 2)
    gaps = np.array([g for _, _, g in rows], dtype=float)
    delta_f, tau_f = repulsive_force_exact(pos, gaps, p)
    bx, by = p.max_abs_per_vehicle()
    assert math.isfinite(delta_f) and math.isfinite(tau_f)
    assert abs(delta_f) <= len(rows) * bx + 1e-9 and abs(tau_f) <= len(rows) * by + 1e-9
