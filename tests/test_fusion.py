"""Fusion: weighted blend numbers, clipping flags, weight validation, invalid inputs."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agents.fusion import PAPER_WEIGHTS, FusionWeights, fuse

KEYS = {"delta_l", "tau_l", "delta_f", "tau_f", "delta_p", "tau_p", "alpha", "beta", "lam", "steer_raw",
        "accel_raw", "clipped_steer", "clipped_accel", "invalid_input"}


def test_paper_weights() -> None:
    assert (PAPER_WEIGHTS.alpha, PAPER_WEIGHTS.beta, PAPER_WEIGHTS.lam) == (0.4, 0.3, 0.3)


def test_blend_numbers() -> None:
    # delta = 0.4*0.5 + 0.3*(-0.2) + 0.3*0.1 = 0.17; tau = 0.4*0.8 + 0.3*(-0.5) + 0.3*0.6 = 0.35
    cmd = fuse(0.5, 0.8, -0.2, -0.5, 0.1, 0.6)
    assert cmd.steer == pytest.approx(0.17)
    assert cmd.accel == pytest.approx(0.35)
    c = cmd.components
    assert set(c) == KEYS
    assert (c["delta_l"], c["tau_l"], c["delta_f"], c["tau_f"], c["delta_p"], c["tau_p"]) == (
        0.5, 0.8, -0.2, -0.5, 0.1, 0.6)
    assert (c["alpha"], c["beta"], c["lam"]) == (0.4, 0.3, 0.3)
    assert c["clipped_steer"] == 0.0 and c["clipped_accel"] == 0.0 and c["invalid_input"] == 0.0
    assert c["steer_raw"] == pytest.approx(0.17)


def test_custom_weights() -> None:
    cmd = fuse(1.0, 1.0, 0.0, -1.0, -1.0, 0.0, FusionWeights(1.0, 0.0, 0.0))
    assert (cmd.steer, cmd.accel) == (1.0, 1.0)


def test_clipping_flags() -> None:
    # APF term huge (a car 1 m away): 0.4*0 + 0.3*(-10) + 0.3*0 = -3 -> clipped to -1
    cmd = fuse(0.0, 1.0, -10.0, 5.0, 0.0, 1.0)
    assert cmd.steer == -1.0 and cmd.components["steer_raw"] == pytest.approx(-3.0)
    assert cmd.accel == 1.0 and cmd.components["accel_raw"] == pytest.approx(0.4 + 1.5 + 0.3)
    assert cmd.components["clipped_steer"] == 1.0 and cmd.components["clipped_accel"] == 1.0


def test_nan_input_replaced_and_flagged() -> None:
    cmd = fuse(math.nan, 0.5, 0.0, math.inf, 0.2, 0.0)
    assert cmd.components["invalid_input"] == 1.0
    assert cmd.components["delta_l"] == 0.0 and cmd.components["tau_f"] == 0.0
    assert cmd.steer == pytest.approx(0.3 * 0.2)
    assert cmd.accel == pytest.approx(0.4 * 0.5)


def test_negative_weight_rejected() -> None:
    with pytest.raises(ValueError, match=r"beta.*>= 0.*-0\.1"):
        FusionWeights(alpha=0.8, beta=-0.1, lam=0.3)


def test_sum_not_one_rejected() -> None:
    with pytest.raises(ValueError, match=r"sum to 1.*alpha=0\.5.*beta=0\.3.*lam=0\.3"):
        FusionWeights(alpha=0.5, beta=0.3, lam=0.3)


def test_nan_weight_rejected() -> None:
    with pytest.raises(ValueError, match=r"lam.*finite.*nan"):
        FusionWeights(alpha=0.4, beta=0.3, lam=math.nan)
    with pytest.raises(ValueError, match=r"alpha.*finite"):
        FusionWeights(alpha=math.inf, beta=0.3, lam=0.3)


def test_sum_tolerance() -> None:
    FusionWeights(0.1, 0.2, 0.7)  # 0.1 + 0.2 + 0.7 = 1.0000000000000002 within 1e-9


anything = st.floats(allow_nan=True, allow_infinity=True, width=64)


@st.composite
def weights(draw: st.DrawFn) -> FusionWeights:
    a = draw(st.floats(0.0, 1.0))
    b = draw(st.floats(0.0, 1.0 - a))
    return FusionWeights(a, b, max(0.0, 1.0 - a - b))


@settings(max_examples=300, deadline=None)
@given(st.lists(anything, min_size=6, max_size=6), weights())
def test_outputs_finite_and_in_range(values: list[float], w: FusionWeights) -> None:
    cmd = fuse(*values, weights=w)
    assert -1.0 <= cmd.steer <= 1.0 and -1.0 <= cmd.accel <= 1.0
    assert all(math.isfinite(v) for k, v in cmd.components.items() if k not in ("steer_raw", "accel_raw"))
    assert not math.isnan(cmd.components["steer_raw"]) and not math.isnan(cmd.components["accel_raw"])
    expected_invalid = not all(math.isfinite(v) for v in values)
    assert cmd.components["invalid_input"] == (1.0 if expected_invalid else 0.0)
