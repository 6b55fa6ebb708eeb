"""Friction limits: the fastest point-mass speed profile round a loop and the friction-limited lap speed.

Units: m/s, m/s^2, metres, 1/m for curvature; ``mu`` [-] is the tyre-road friction coefficient and
``g = GRAVITY`` [m/s^2].
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from cosim.dynamics import VehicleParams
    from cosim.geometry import Track

GRAVITY = 9.81  # [m/s^2]


def friction_speed_profile(curvature: np.ndarray, ds_m: float, mu: float, speed_cap_mps: np.ndarray | float,
                           accel_mps2: Callable[[float], float] | None = None,
                           brake_mps2: float | None = None) -> np.ndarray:
    """The fastest speed [m/s] at each of N evenly spaced samples (``ds_m`` apart) of a closed loop.

    1. corners: ``v(s) = sqrt(mu * g / |kappa(s)|)`` (lateral acceleration ``mu * g``), capped at
       ``speed_cap_mps``;
    2. round the loop forward, accelerating at most ``accel_mps2(v)`` (default ``mu * g``):
       ``v[i+1]**2 <= v[i]**2 + 2 a(v[i]) ds``; backward, braking at most ``brake_mps2`` (default
       ``mu * g``): ``v[i]**2 <= v[i+1]**2 + 2 b ds``; both twice round so that the wrap-around settles.

    A point-mass bound on the axis (no combined slip while braking in a corner, no line through the
    corners wider than the axis), so the friction allows no faster lap along the axis.
    """
    k = np.abs(np.asarray(curvature, dtype=float))
    cap = np.broadcast_to(np.asarray(speed_cap_mps, dtype=float), k.shape)
    v = np.minimum(np.sqrt(mu * GRAVITY / np.maximum(k, 1e-12)), cap)
    b = mu * GRAVITY if brake_mps2 is None else float(brake_mps2)
    n = len(v)
    v2 = (v**2).tolist()
    for _ in range(2):
        for i in range(2 * n):  # forward: acceleration limit
            j, jn = i % n, (i + 1) % n
            a = mu * GRAVITY if accel_mps2 is None else max(accel_mps2(math.sqrt(v2[j])), 0.0)
            v2[jn] = min(v2[jn], v2[j] + 2.0 * a * ds_m)
        for i in range(2 * n, 0, -1):  # backward: braking limit
            j, jp = i % n, (i - 1) % n
            v2[jp] = min(v2[jp], v2[j] + 2.0 * b * ds_m)
    return np.sqrt(np.asarray(v2))


def vehicle_limits(params: VehicleParams) -> tuple[Callable[[float], float], float]:
    """(drive acceleration a(v) [m/s^2], braking [m/s^2]) of the ego's vehicle model on a level road.

    Drive: the engine's peak power through the driveline, ``eta * P_max / (m v)``, at most the rear
    axle's traction ``peak_long_fraction * mu * g * lf / wheelbase`` (rear-wheel drive, static load),
    less aerodynamic drag ``0.5 rho c_d A v**2 / m``. Braking: ``peak_long_fraction * mu * g``, at most the
    brake system's ``max_brake_decel``.
    """
    p = params
    omega = np.asarray(p.torque_curve_rpm) * math.pi / 30.0
    p_max = float(np.max(np.asarray(p.torque_curve_nm) * omega)) * p.driveline_efficiency
    traction = p.peak_long_fraction * p.mu * GRAVITY * p.lf / p.wheelbase
    drag_k = 0.5 * p.air_density * p.drag_coefficient * p.frontal_area / p.mass

    def accel(v: float) -> float:
        return min(traction, p_max / (p.mass * max(v, 1.0))) - drag_k * v * v

    return accel, min(p.peak_long_fraction * p.mu * GRAVITY, p.max_brake_decel)


def friction_lap_speed(track: Track, params: VehicleParams | None = None,
                       speed_cap_mps: float = math.inf) -> float:
    """Friction-limited mean lap speed [m/s] of a track for the ego's vehicle: length / lap time.

    The speed profile is :func:`friction_speed_profile` over the track axis's curvature (smoothed over
    ~6 m, as the co-simulation uses it) with the vehicle's friction ``mu`` in the corners and its drive and
    brake limits (:func:`vehicle_limits`) on the straights, not capped by the track's speed limits (the
    policy sees none) unless ``speed_cap_mps`` is given; the lap time is ``sum(ds / v)``.
    """
    from cosim.dynamics import VehicleParams

    p = params or VehicleParams()
    accel, brake = vehicle_limits(p)
    ds = track.length / len(track.s_nodes)
    v = friction_speed_profile(track.curvature, ds, p.mu, speed_cap_mps, accel, brake)
    return float(track.length / np.sum(ds / v))
