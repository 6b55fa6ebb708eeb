"""The policy's observation vector: a list of sensors, each laid out and normalised as gym_torcs does.

gym_torcs scales: angle / pi, track / 200, trackPos as is, speedX/Y/Z / 300, wheelSpinVel / 100,
rpm / 10000, focus / 200, opponents / 200. The observation is the concatenation of each sensor's
``encode`` (see :class:`cosim.sensors.Sensor`), and its layout (entry names in order) the concatenation of
their ``layout``. The layout travels with every checkpoint so that a policy never silently meets a
different observation; :func:`sensors_for_layout` turns a stored layout back into its sensors.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cosim.sensors import (
    ANGLE,
    FOCUS,
    OPPONENTS,
    RANGE_FINDERS,
    RPM,
    SPEED,
    TRACK_POS,
    WHEEL_SPIN,
    Sensor,
    TorcsSensors,
)

BASE_SENSORS: tuple[Sensor, ...] = (ANGLE, RANGE_FINDERS, TRACK_POS, SPEED, WHEEL_SPIN, RPM)
"""The authors' observation without focus and opponents (29 entries): what the shipped policy reads."""
KNOWN_SENSORS: tuple[Sensor, ...] = (*BASE_SENSORS, FOCUS, OPPONENTS)



def gym_torcs_sensors(focus: bool = False, opponents: bool = False) -> tuple[Sensor, ...]:
    """The authors' sensor list: the base sensors, then the 5 focus rays and the 36 opponent sectors if asked."""
    return (*BASE_SENSORS, *((FOCUS,) if focus else ()), *((OPPONENTS,) if opponents else ()))


SCALES: dict[str, float] = {
    "angle": math.pi,
    "track": 200.0,
    "trackPos": 1.0,
    "speed": 300.0,
    "wheelSpinVel": 100.0,
    "rpm": 10000.0,
    "focus": 200.0,
    "opponents": 200.0,
}


def observation_layout(sensors: Sequence[Sensor] = BASE_SENSORS) -> tuple[str, ...]:
    """Names of the observation entries of ``sensors``, in order (29 for the base sensors)."""
    return tuple(name for s in sensors for name in s.layout)


def observation_vector(s: TorcsSensors, sensors: Sequence[Sensor] = BASE_SENSORS) -> np.ndarray:
    """The normalised observation (float32) for ``observation_layout(sensors)``."""
    return np.concatenate([sensor.encode(s) for sensor in sensors]).astype(np.float32)


def sensors_for_layout(layout: Sequence[str], extra: Sequence[Sensor] = ()) -> tuple[Sensor, ...]:
    """The sensors whose layouts, concatenated, give ``layout`` (built-in ones and ``extra``).

    ValueError naming the first entry no known sensor starts with.
    """
    known = (*extra, *KNOWN_SENSORS)
    layout = tuple(layout)
    out: list[Sensor] = []
    i = 0
    while i < len(layout):
        match = next((k for k in known if k.layout and layout[i : i + len(k.layout)] == k.layout), None)
        if match is None:
            raise ValueError(f"unknown observation layout ({len(layout)} entries; entry {i} {layout[i]!r} "
                             "starts no known sensor's layout)")
        out.append(match)
        i += len(match.layout)
    return tuple(out)


def normalisation() -> dict[str, float]:
    """The scale of each observation group (stored in checkpoints)."""
    return dict(SCALES)
