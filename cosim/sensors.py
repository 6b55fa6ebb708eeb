"""TORCS-style sensors (SCR championship semantics, as gym_torcs reads them).

Conventions (TORCS's, kept on purpose):

* ``angle`` [rad] = track tangent heading minus car yaw, wrapped to [-pi, pi].
* ``track_pos`` [-] = lateral offset from the track axis / half the road width; +1 left edge, -1 right edge.
* ``track`` [m]: 19 range finders at ``TRACK_ANGLES_DEG`` measured *clockwise* from the car's heading
  (index 0 = -90 deg points to the car's left, index 18 = +90 deg to its right), 200 m when nothing is hit.
* ``opponents`` [m]: 36 sectors of 10 deg; sector ``i = floor((180 + car_angle) / 10)`` with
  ``car_angle = ego yaw - bearing`` in degrees (so a car straight ahead is in sector 18, one to the left in
  sector 9); the reading is the smallest centre-to-centre distance, 200 m where there is none.
* ``speed_x`` / ``speed_y`` [km/h]: body-frame longitudinal / lateral (+left) speed.
* ``rpm`` [1/min], ``wheel_spin_vel`` [rad/s] in TORCS order (front-left, front-right, rear-left, rear-right).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

TRACK_ANGLES_DEG: tuple[float, ...] = (
    -90, -75, -60, -45, -30, -20, -15, -10, -5, 0, 5, 10, 15, 20, 30, 45, 60, 75, 90,
)
FOCUS_ANGLES_DEG: tuple[float, ...] = (-2, -1, 0, 1, 2)
SENSOR_RANGE_M = 200.0
N_SECTORS = 36
SECTOR_DEG = 10.0
NEARBY_RANGE_M = 150.0  # gap within which TorcsSensors.nearby lists a vehicle [m] (a stopping distance at 30 m/s)


@dataclass(frozen=True, slots=True)
class TorcsSensors:
    """One step's raw sensor readings, in TORCS units (see the module docstring)."""

    angle: float
    track_pos: float
    track: np.ndarray
    opponents: np.ndarray
    speed_x: float
    speed_y: float
    speed_z: float
    rpm: float
    wheel_spin_vel: np.ndarray
    gear: int
    focus: np.ndarray | None = None
    dist_from_start: float = 0.0
    valid: bool = True
    extras: dict[str, float] = field(default_factory=dict)
    nearby: tuple[tuple[float, float, float], ...] = ()
    """Vehicles within ``NEARBY_RANGE_M`` (body-to-body gap): (x forward [m], y left [m], gap [m]) of each
    centre in the ego's body frame. Not a TORCS sensor: the exact-geometry APF reads it."""
    track_s_m: float = 0.0
    """Arc length of the ego's projection on the loop [m] (where to look up the track ahead)."""
    nearby_velocity: tuple[tuple[float, float], ...] = ()
    """For each row of ``nearby``, the other vehicle's velocity relative to the ego in the ego's body frame:
    (vx forward, vy left) [m/s]."""


def empty_opponents() -> np.ndarray:
    """36 sectors with no vehicle: all at the sensor range [m]."""
    return np.full(N_SECTORS, SENSOR_RANGE_M)


def wrap_angle(a: float) -> float:
    """Wrap an angle [rad] to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def opponent_sectors(
    ego_x: float, ego_y: float, ego_yaw: float, xs: Sequence[float], ys: Sequence[float]
) -> np.ndarray:
    """TORCS's 36 opponent sectors [m] from other cars' centres (xs, ys) [m] around the ego's centre.

    As in scr_server's ObstacleSensors: ``bearing = atan2(other - ego)`` in degrees, ``car_angle = ego yaw -
    bearing`` normalised to (-180, 180], ``sector = floor((180 + car_angle) / 10)``, reading = the smallest
    centre-to-centre distance in the sector, capped at 200 m. Plain floats: for the 10-60 cars in range a
    Python loop is several times faster than numpy on arrays this small.

    Guards: a non-finite ego pose gives NaN in every sector (no valid reading: the APF counts them invalid);
    cars at a non-finite or far position are skipped; a huge yaw is wrapped so the angle stays finite.
    """
    if not (math.isfinite(ego_x) and math.isfinite(ego_y) and math.isfinite(ego_yaw)):
        return np.full(N_SECTORS, np.nan)
    if abs(ego_yaw) > 1.0e3:  # math.degrees would overflow; |yaw| <= 1000 rad is used exactly as given
        ego_yaw = math.remainder(ego_yaw, 2.0 * math.pi)
    out = [SENSOR_RANGE_M] * N_SECTORS
    yaw_deg = math.degrees(ego_yaw)
    for x, y in zip(xs, ys, strict=True):
        dx, dy = x - ego_x, y - ego_y
        d = math.hypot(dx, dy)
        if not d < SENSOR_RANGE_M:  # also drops NaN positions
            continue
        car_angle = yaw_deg - math.degrees(math.atan2(dy, dx))
        car_angle = 180.0 - (180.0 - car_angle) % 360.0  # into (-180, 180]
        i = min(int((180.0 + car_angle) // SECTOR_DEG), N_SECTORS - 1)
        if d < out[i]:
            out[i] = d
    return np.array(out)
