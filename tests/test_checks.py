"""The parameter dataclasses refuse what is not a finite number in range, naming the class and the field."""

from __future__ import annotations

import math

import pytest

from agents.apf import APFParams
from agents.safe_controllers import SafetyParams
from agents.speed_profile import SpeedProfileParams
from agents.tracking import TrackingParams
from cosim.checks import check_numbers
from cosim.dynamics import VehicleParams

CASES = [  # (class, field, bad value, the range the message states)
    (VehicleParams, "mass", 0.0, "> 0"),
    (VehicleParams, "mass", math.inf, "> 0"),
    (VehicleParams, "drag_coefficient", -0.1, ">= 0"),
    (VehicleParams, "rpm_redline", math.nan, ""),
    (SpeedProfileParams, "lat_share", 1.5, "in (0, 1]"),
    (SpeedProfileParams, "step_m", 0.0, "> 0"),
    (TrackingParams, "eta1", math.nan, ""),
    (TrackingParams, "throttle_step", -0.01, ">= 0"),
    (APFParams, "eta", 0.0, "> 0"),
    (APFParams, "k_fx", math.inf, ""),
    (SafetyParams, "keep_speed", 1.2, "in [0, 1]"),
    (SafetyParams, "idm_b", 0.0, "> 0"),
    (SafetyParams, "lane_hold_s", True, ">= 0"),  # a bool is not a number here
]


@pytest.mark.parametrize(("cls", "name", "value", "rng"), CASES, ids=[f"{c.__name__}.{n}={v}" for c, n, v, _ in CASES])
def test_bad_field_is_refused_with_class_field_and_range(cls: type, name: str, value: object, rng: str) -> None:
    with pytest.raises(ValueError) as err:
        cls(**{name: value})
    expected = f"{cls.__name__}.{name} must be a finite number{' ' + rng if rng else ''}, got {value!r}"
    assert str(err.value) == expected


@pytest.mark.parametrize("cls", [VehicleParams, SpeedProfileParams, TrackingParams, APFParams, SafetyParams])
def test_defaults_pass(cls: type) -> None:
    cls()


def test_check_numbers_open_and_closed_ends() -> None:
    class P:
        a = 1.0
        b = 0.0

    check_numbers(P(), ("a",), 0.0, 1.0)  # closed ends: 1 is in [0, 1]
    with pytest.raises(ValueError, match=r"P.a must be a finite number in \[0, 1\), got 1.0"):
        check_numbers(P(), ("a",), 0.0, 1.0, hi_open=True)
    check_numbers(P(), ("b",), 0.0)
    with pytest.raises(ValueError, match=r"P.b must be a finite number > 0, got 0.0"):
        check_numbers(P(), ("b",), 0.0, lo_open=True)
    with pytest.raises(ValueError, match=r"P.a must be a finite number <= 0.5, got 1.0"):
        check_numbers(P(), ("a",), hi=0.5)
