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

Sensors are objects of one small protocol, :class:`Sensor`: a name, the observation entries it contributes
(``layout``), ``measure(frame)`` (its raw reading from what the world knows at one step, a :class:`Frame`)
and ``encode(sensors)`` (its normalised observation entries). A controller lists the sensors it needs in its
``requirements`` (:class:`cosim.control.Requirements`); the world measures exactly those, and a policy's
observation is the concatenation of its sensors' encodings (:mod:`cosim.observation`). The built-in ones:
the always-present fields (:data:`ANGLE`, :data:`TRACK_POS`, :data:`SPEED`, :data:`WHEEL_SPIN`, :data:`RPM`,
:data:`OPPONENTS`), and the ray sensors measured on request (:data:`RANGE_FINDERS`, :data:`FOCUS`). A sensor of
your own stores its reading in ``TorcsSensors.readings[name]``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

try:  # the compiled opponent sectors (cosim/_step.c, built by pip install); the Python loop otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

if TYPE_CHECKING:
    from cosim.collisions import Contact
    from cosim.dynamics import VehicleState
    from cosim.geometry import Projection, Track
    from cosim.road import FrictionMap
    from cosim.session import Neighbours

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
    """Arc length of the ego's projection on the loop [m] (0 at the loop's start)."""
    nearby_velocity: tuple[tuple[float, float], ...] = ()
    """For each row of ``nearby``, that vehicle's velocity relative to the ego in the ego's body frame:
    (vx forward, vy left) [m/s]."""
    readings: Mapping[str, np.ndarray] = field(default_factory=dict)
    """The raw reading of every requested sensor that is not one of the fields above, by sensor name."""
    nearby_size: tuple[tuple[float, float], ...] = ()
    """For each row of ``nearby``, that vehicle's body (length, width) [m] as SUMO has it."""


@dataclass(frozen=True, slots=True)
class Frame:
    """What a sensor sees at one step: the ego's state, its projection on the track, the neighbours, the
    road friction along the loop (:mod:`cosim.road`; None: dry everywhere)."""

    time: float
    state: VehicleState
    proj: Projection
    track: Track
    neighbours: Neighbours
    contact: Contact
    signal: np.ndarray | None = None
    """The next traffic light on the ego's path (:mod:`cosim.signals`); None on a loop without signals."""
    friction: FrictionMap | None = None
    """The road's friction along the loop (:mod:`cosim.road`); None on a dry road of one friction."""


@runtime_checkable
class Sensor(Protocol):
    """One sensor: its name, its observation entries, how the world measures it and how a policy sees it."""

    @property
    def name(self) -> str:
        """Its key in ``TorcsSensors.readings`` (unique among a controller's sensors)."""
        ...

    @property
    def layout(self) -> tuple[str, ...]:
        """Its observation entry names, in order."""
        ...

    def measure(self, frame: Frame) -> np.ndarray:
        """The raw reading at this step (units in the sensor's docstring)."""
        ...

    def encode(self, s: TorcsSensors) -> np.ndarray:
        """The normalised observation entries, ``len(layout)`` of them (gym_torcs's scales)."""
        ...


@dataclass(frozen=True)
class FieldSensor:
    """A reading every step has (a field of :class:`TorcsSensors`); ``scale`` normalises it for a policy."""

    name: str
    layout: tuple[str, ...]
    read: Callable[[TorcsSensors], np.ndarray | float]
    scale: float
    from_frame: Callable[[Frame], np.ndarray]

    def measure(self, frame: Frame) -> np.ndarray:
        return self.from_frame(frame)

    def encode(self, s: TorcsSensors) -> np.ndarray:
        v = self.read(s)
        if isinstance(v, float | int):  # a scalar field: one entry (the same division as numpy's)
            return np.array((float(v) / self.scale,))
        return np.atleast_1d(np.asarray(v, dtype=float)) / self.scale


@dataclass(frozen=True)
class RaySensor:
    """Range finders [m] at ``angles_deg`` clockwise from the car's heading, up to ``SENSOR_RANGE_M``.

    Costly (one ray cast each), so measured only when a controller asks for it; NaN entries when not.
    """

    name: str
    prefix: str
    angles_deg: tuple[float, ...]

    @property
    def layout(self) -> tuple[str, ...]:
        return tuple(f"{self.prefix}_{i}" for i in range(len(self.angles_deg)))

    def measure(self, frame: Frame) -> np.ndarray:
        st = frame.state
        return frame.track.range_finders(st.x, st.y, st.yaw, self.angles_deg, SENSOR_RANGE_M, s_hint=frame.proj.s)

    def encode(self, s: TorcsSensors) -> np.ndarray:
        r = s.track if self.name == "track" else s.focus if self.name == "focus" else s.readings.get(self.name)
        if r is None:  # not measured: NaN, which a policy flags as an invalid observation
            return np.full(len(self.angles_deg), np.nan)
        return np.asarray(r, dtype=float) / SENSOR_RANGE_M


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
    centre-to-centre distance in the sector, capped at 200 m. Plain floats: cheaper than numpy for the
    10-60 cars in range.

    Guards: a non-finite ego pose gives NaN in every sector (no valid reading: the APF counts them invalid);
    cars at a non-finite or far position are skipped; a huge yaw is wrapped so the angle stays finite.
    """
    if _step is not None:  # the compiled port (cosim/_step.c, bit-identical); None: a case it leaves to Python
        filled = np.empty(N_SECTORS)
        if _step.sectors(filled, ego_x, ego_y, ego_yaw, xs, ys, N_SECTORS, SECTOR_DEG, SENSOR_RANGE_M) is not None:
            return filled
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


def _speeds(f: Frame) -> np.ndarray:
    return np.array([f.state.vx * 3.6, f.state.vy * 3.6, 0.0])


ANGLE = FieldSensor("angle", ("angle",), lambda s: s.angle, math.pi, lambda f: np.array([f.proj.heading_error]))
"""``angle`` [rad], track heading minus car yaw; scaled by 1/pi."""
TRACK_POS = FieldSensor("trackPos", ("trackPos",), lambda s: s.track_pos, 1.0,
                        lambda f: np.array([f.proj.e / (0.5 * f.track.width_at(f.proj.s))]))
"""``trackPos`` [-], lateral offset / half width."""
SPEED = FieldSensor("speed", ("speedX", "speedY", "speedZ"), lambda s: np.array([s.speed_x, s.speed_y, s.speed_z]),
                    300.0, _speeds)
"""Body-frame speeds [km/h]; scaled by 1/300."""
WHEEL_SPIN = FieldSensor("wheelSpinVel", tuple(f"wheelSpinVel_{i}" for i in range(4)), lambda s: s.wheel_spin_vel,
                         100.0, lambda f: np.asarray(f.state.wheel_spin, dtype=float))
"""Wheel spin velocities [rad/s], TORCS order; scaled by 1/100."""
RPM = FieldSensor("rpm", ("rpm",), lambda s: s.rpm, 10000.0, lambda f: np.array([f.state.rpm]))
"""Engine speed [1/min]; scaled by 1/10000."""
OPPONENTS = FieldSensor(
    "opponents", tuple(f"opponents_{i}" for i in range(N_SECTORS)), lambda s: s.opponents, SENSOR_RANGE_M,
    lambda f: opponent_sectors(f.state.x, f.state.y, f.state.yaw, f.neighbours.x, f.neighbours.y),
)
"""TORCS's 36 opponent sectors [m] (see :func:`opponent_sectors`); scaled by 1/200. Always measured (the APF)."""
RANGE_FINDERS = RaySensor("track", "track", TRACK_ANGLES_DEG)
"""The 19 track range finders [m]."""
FOCUS = RaySensor("focus", "focus", FOCUS_ANGLES_DEG)
"""The 5 focus rays [m] at -2..2 deg."""
FIELD_SENSORS: tuple[FieldSensor, ...] = (ANGLE, TRACK_POS, SPEED, WHEEL_SPIN, RPM, OPPONENTS)
"""The readings every step has, whatever a controller requests."""
