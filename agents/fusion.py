"""Fusion of the three controllers (paper, Methodology/Framework)::

    delta = alpha * delta_l + beta * delta_f + lambda * delta_p      steering [-], +1 = full left
    tau   = alpha * tau_l   + beta * tau_f   + lambda * tau_p        acceleration [-], < 0 brakes
    s.t.  alpha + beta + lambda = 1                                   (Table 1: 0.4, 0.3, 0.3)

``_l`` = DDPG policy, ``_f`` = artificial potential field, ``_p`` = path tracking. The authors' code does not
clip the sum; an actuator does, so the result is clipped to [-1, 1] and the clipping is recorded. (In the
authors' gym_torcs.py the 0.3 named ``beta`` multiplies path tracking and ``gama`` the APF; the paper's
naming is used here, and with beta = lambda = 0.3 the two are the same.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.control import Command


@dataclass(frozen=True)
class FusionWeights:
    """alpha [-] on DDPG, beta [-] on APF, lam [-] (the paper's lambda) on path tracking; finite, >= 0, sum 1."""

    alpha: float = 0.4
    beta: float = 0.3
    lam: float = 0.3

    def __post_init__(self) -> None:
        for name in ("alpha", "beta", "lam"):
            value = getattr(self, name)
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise ValueError(f"FusionWeights.{name} must be a finite number, got {value!r}") from None
            if not math.isfinite(number):
                raise ValueError(f"FusionWeights.{name} must be a finite number, got {value!r}")
            if number < 0.0:
                raise ValueError(f"FusionWeights.{name} must be >= 0, got {value!r}")
        total = float(self.alpha) + float(self.beta) + float(self.lam)
        if abs(total - 1.0) > 1e-9:
            raise ValueError(
                f"FusionWeights must sum to 1 (alpha + beta + lam), got alpha={self.alpha!r} + "
                f"beta={self.beta!r} + lam={self.lam!r} = {total!r}"
            )


PAPER_WEIGHTS = FusionWeights()


def _clean(x: float) -> tuple[float, bool]:
    """(value, was_invalid): non-finite or non-numeric inputs become 0.0."""
    try:
        v = float(x)
    except (TypeError, ValueError):
        return 0.0, True
    if not math.isfinite(v):
        return 0.0, True
    return v, False


_NAMES = ("delta_l", "tau_l", "delta_f", "tau_f", "delta_p", "tau_p")


def fuse(
    delta_l: float,
    tau_l: float,
    delta_f: float,
    tau_f: float,
    delta_p: float,
    tau_p: float,
    weights: FusionWeights = PAPER_WEIGHTS,
) -> Command:
    """Weighted blend ``delta = alpha*delta_l + beta*delta_f + lam*delta_p`` (same for tau), clipped to [-1, 1].

    Non-finite components (NaN, inf) are replaced by 0 and flagged ``invalid_input = 1.0``. ``components``
    records every (cleaned) term, the weights, the pre-clip values ``steer_raw`` / ``accel_raw`` and the
    clip flags ``clipped_steer`` / ``clipped_accel`` (1.0 / 0.0).
    """
    if not (
        type(delta_l) is float
        and type(tau_l) is float
        and type(delta_f) is float
        and type(tau_f) is float
        and type(delta_p) is float
        and type(tau_p) is float
        and math.isfinite(delta_l + tau_l + delta_f + tau_f + delta_p + tau_p)
    ):
        # not six finite Python floats (a non-finite sum of finite terms also lands here: same result)
        values: dict[str, float] = {}
        invalid = False
        for name, raw in zip(_NAMES, (delta_l, tau_l, delta_f, tau_f, delta_p, tau_p), strict=True):
            v, bad = _clean(raw)
            values[name] = v
            invalid |= bad
        delta_l, tau_l, delta_f, tau_f, delta_p, tau_p = values.values()
    else:  # the per-step case: nothing to clean
        invalid = False
    a, b, lam = weights.alpha, weights.beta, weights.lam
    steer_raw = a * delta_l + b * delta_f + lam * delta_p
    accel_raw = a * tau_l + b * tau_f + lam * tau_p
    # steer_raw / accel_raw can only be +-inf (overflow of huge finite terms), never NaN; clip handles both.
    steer = min(1.0, max(-1.0, steer_raw)) if not math.isnan(steer_raw) else 0.0
    accel = min(1.0, max(-1.0, accel_raw)) if not math.isnan(accel_raw) else 0.0
    components = {
        "delta_l": delta_l,
        "tau_l": tau_l,
        "delta_f": delta_f,
        "tau_f": tau_f,
        "delta_p": delta_p,
        "tau_p": tau_p,
        "alpha": a,
        "beta": b,
        "lam": lam,
        "steer_raw": steer_raw,
        "accel_raw": accel_raw,
        "clipped_steer": 1.0 if steer != steer_raw else 0.0,
        "clipped_accel": 1.0 if accel != accel_raw else 0.0,
        "invalid_input": 1.0 if invalid else 0.0,
    }
    return Command(steer=steer, accel=accel, components=components)
