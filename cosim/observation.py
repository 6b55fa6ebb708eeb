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
    SENSOR_RANGE_M,
    SPEED,
    TRACK_POS,
    WHEEL_SPIN,
    Sensor,
    TorcsSensors,
)

try:  # the compiled observation of the built-in sensors (cosim/_step.c); each sensor's encode otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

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
    """The normalised observation (float32) for ``observation_layout(sensors)``.

    For the built-in sensors, one compiled call (cosim/_step.c ``observation``) fills it with the same
    bits; anything else (a sensor of your own, a reading of another shape) goes through each ``encode``.
    """
    plan = _compiled_plan(sensors) if _step is not None else None
    if plan is not None:
        out = np.empty(plan[1], dtype=np.float32)
        if _step.observation(out, s, plan[0]) is not None:
            return out
    return np.concatenate([sensor.encode(s) for sensor in sensors]).astype(np.float32)


_PLANS: dict[int, tuple[Sequence[Sensor], tuple[tuple[tuple[str, float, int, bool], ...], int] | None]] = {}


def _compiled_plan(sensors: Sequence[Sensor]) -> tuple[tuple[tuple[str, float, int, bool], ...], int] | None:
    """(items, entries) of the compiled observation for ``sensors`` (cached per sequence), None when a
    sensor is not a built-in one or the extension is not built. Items: (field, scale, entries, None reads NaN)."""
    cacheable = isinstance(sensors, tuple)  # a list may change between calls
    got = _PLANS.get(id(sensors)) if cacheable else None
    if got is not None and got[0] is sensors:
        return got[1]
    plan: tuple[tuple[tuple[str, float, int, bool], ...], int] | None = None
    if _step is not None:
        items: list[tuple[str, float, int, bool]] = []
        for x in sensors:
            if x is ANGLE:
                items.append(("angle", ANGLE.scale, 0, False))
            elif x is TRACK_POS:
                items.append(("track_pos", TRACK_POS.scale, 0, False))
            elif x is SPEED:
                items += [(f, SPEED.scale, 0, False) for f in ("speed_x", "speed_y", "speed_z")]
            elif x is RPM:
                items.append(("rpm", RPM.scale, 0, False))
            elif x is WHEEL_SPIN:
                items.append(("wheel_spin_vel", WHEEL_SPIN.scale, len(WHEEL_SPIN.layout), False))
            elif x is OPPONENTS:
                items.append(("opponents", OPPONENTS.scale, len(OPPONENTS.layout), False))
            elif x is RANGE_FINDERS or x is FOCUS:
                items.append((x.name, SENSOR_RANGE_M, len(x.layout), True))
            else:
                break
        else:
            plan = (tuple(items), sum(max(c, 1) for _, _, c, _ in items))
    if cacheable:
        if len(_PLANS) >= 64:
            _PLANS.clear()
        _PLANS[id(sensors)] = (sensors, plan)
    return plan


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
