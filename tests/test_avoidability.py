"""Per-run avoidability (cosim.avoidability): the stopping criterion by hand, and on real SUMO runs."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.avoidability import REACTION_S, required_gap, stopping_margin
from cosim.runner import run_episode

MU_G = 9.81


def _brute_margin(gap: float, v_e: float, v_f: float, a_e: float, a_f: float, t_r: float) -> float:
    t = np.linspace(0.0, t_r + v_e / a_e + 1.0, 200001)
    tb = np.clip(t - t_r, 0.0, v_e / a_e)
    x_e = v_e * np.minimum(t, t_r) + v_e * tb - 0.5 * a_e * tb * tb
    tf = np.minimum(t, v_f / a_f) if a_f > 0 else t
    x_f = v_f * tf - 0.5 * a_f * tf * tf
    return float((gap + x_f - x_e).min())


def test_stopping_rule_for_a_partner_at_constant_speed_by_hand() -> None:
    # cut-in 10 m ahead, ego 20 m/s, cutter 10 m/s: needs dv t_r + dv^2/(2 mu g) = 1 + 100/19.62 = 6.09684 m
    assert required_gap(10.0, MU_G, 0.1) == pytest.approx(6.0968399)
    assert stopping_margin(10.0, 20.0, 10.0, MU_G, 0.0, 0.1) == pytest.approx(10.0 - 6.0968399)
    # a stationary car 5 m ahead at 10 m/s: 1 + 100/19.62 = 6.0968 m needed, 1.0968 m short
    assert stopping_margin(5.0, 10.0, 0.0, MU_G, 0.0, 0.1) == pytest.approx(-1.0968399)
    # not closing: the gap itself is the smallest gap
    assert stopping_margin(3.0, 10.0, 12.0, MU_G, 0.0, 0.1) == pytest.approx(3.0)
    assert required_gap(-2.0, MU_G) == 0.0
    assert REACTION_S == 0.1


def test_stopping_margin_with_a_braking_lead_by_hand() -> None:
    # CCRb: both at 13.89 m/s, 12 m apart, the lead brakes at 6 m/s^2; the ego brakes at 9.81 after 0.1 s.
    # Speeds are equal at t* = (0 + 9.81 * 0.1) / (9.81 - 6) = 0.257480 s: x_f = 13.89 t* - 3 t*^2 = 3.377517,
    # x_e = 1.389 + 13.89 * 0.157480 - 4.905 * 0.157480^2 = 3.454763; smallest gap 12 - 0.077246 = 11.922754 m
    assert stopping_margin(12.0, 13.89, 13.89, MU_G, 6.0, 0.1) == pytest.approx(11.922754, abs=1e-5)


@pytest.mark.parametrize("case", [(12.0, 13.89, 13.89, 6.0), (4.0, 22.0, 8.0, 0.0), (9.0, 15.0, 10.0, 3.0),
                                  (20.0, 25.0, 10.0, 9.0), (2.0, 5.0, 14.0, 12.0), (30.0, 20.0, 0.0, 0.0)])
def test_stopping_margin_is_the_minimum_of_the_gap(case: tuple[float, float, float, float]) -> None:
    gap, v_e, v_f, a_f = case
    assert stopping_margin(gap, v_e, v_f, MU_G, a_f, 0.1) == pytest.approx(
        _brute_margin(gap, v_e, v_f, MU_G, a_f, 0.1), abs=1e-4)


def test_runs_classify_their_collisions_by_the_criterion() -> None:
    # ncap_cut_in seed 1: the cutter lands a few metres ahead of an ego ~10 m/s faster: unavoidable
    near = run_episode("ncap_cut_in", "fusion_safe", seed=1).summary
    assert near["cut_ins"] >= 1
    assert near["collisions_avoidable"] + near["collisions_unavoidable"] == near["collisions"]
    assert near["cut_in_margin_min_m"] < 0.0
    assert near["collisions_avoidable"] == 0
    # the safety suite's close cut-in is avoidable by braking, and the paper's fusion hits it anyway
    far = run_episode("safe_cut_in_close", "fusion", seed=0).summary
    assert far["collisions"] >= 1
    assert far["cut_ins"] >= 1 and far["cut_in_margin_min_m"] > 0.0
    assert far["collisions_avoidable"] == far["collisions"] and far["collisions_unavoidable"] == 0
