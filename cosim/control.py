"""The controller contract: what every controller (fusion, DDPG, APF + tracking, SUMO's driver) follows.

A controller states what it needs of the world in one typed field, ``requirements`` (a frozen
:class:`Requirements`): the sensors the world must measure for it, whether SUMO's own driver moves the ego,
and the policy file it drives with. The world and the runner read that field and nothing else. The
controllers themselves live above the world (``agents``) and register through :mod:`cosim.plugins`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from cosim.sensors import RANGE_FINDERS, Sensor, TorcsSensors


@dataclass(frozen=True, slots=True)
class Command:
    """A control command in actuator units: steer +1 = full left, -1 = full right; accel < 0 brakes.

    ``components`` names every term that produced it (e.g. ``delta_l``, ``tau_f``, ``alpha``, ``clipped_steer``)
    so the trace can show which term drove each action.
    """

    steer: float
    accel: float
    components: dict[str, float] = field(default_factory=dict)


def command_problem(cmd: object) -> str | None:
    """Why ``cmd`` cannot drive (None: it can): not a :class:`Command`, or a steer or accel that is not a
    finite number. The runner stops a run at such a command with status ``invalid``."""
    if not isinstance(cmd, Command):
        return f"act returned {type(cmd).__name__}, not a cosim.control.Command"

    def finite(v: object) -> bool:
        try:
            return not isinstance(v, bool) and math.isfinite(float(v))  # type: ignore[arg-type]
        except (TypeError, ValueError):
            return False

    bad = [f"{k} = {v!r}" for k, v in (("steer", cmd.steer), ("accel", cmd.accel)) if not finite(v)]
    return f"a non-finite command ({', '.join(bad)})" if bad else None


@dataclass(frozen=True, slots=True)
class Requirements:
    """What a controller needs of the world.

    ``sensors``: the sensors the world measures beyond the fields every step has (angle, trackPos, speeds,
    rpm, wheel spin, opponents): e.g. :data:`cosim.sensors.RANGE_FINDERS` (the 19 track rays),
    :data:`cosim.sensors.FOCUS` (the 5 focus rays) or a sensor of your own (its reading in
    ``TorcsSensors.readings[name]``). Rays not requested read NaN. ``sumo_drives``: SUMO's own driver
    models move the ego (the controller's commands are ignored). ``policy_path``: the checkpoint the
    controller drives with (None: none), so that a backend can ship it to where the run executes.
    """

    sensors: tuple[Sensor, ...] = (RANGE_FINDERS,)
    sumo_drives: bool = False
    policy_path: str | None = None

    def __post_init__(self) -> None:
        for s in self.sensors:
            if not isinstance(s, Sensor):
                raise TypeError(f"Requirements.sensors: {s!r} is not a cosim.sensors.Sensor "
                                "(name, layout, measure, encode)")
        names = [s.name for s in self.sensors]
        if len(set(names)) != len(names):
            raise ValueError(f"Requirements.sensors: a sensor name appears twice: {names}")

    def with_sensors(self, *more: Sensor) -> Requirements:
        """These requirements plus ``more`` sensors (those already listed by name are kept once)."""
        sensors = list(self.sensors)
        for s in more:
            if all(s.name != t.name for t in sensors):
                sensors.append(s)
        return Requirements(tuple(sensors), self.sumo_drives, self.policy_path)


class CheckpointError(ValueError):
    """A checkpoint cannot be used: missing, unreadable, incomplete, or not matching what the caller expects."""


DEFAULT_REQUIREMENTS = Requirements()
"""The 19 range finders, our dynamics drive the ego: what the shipped policy needs."""
NOTHING_EXTRA = Requirements(sensors=())
"""No sensor beyond the per-step fields (e.g. path tracking, which never reads the range finders)."""


@runtime_checkable
class Controller(Protocol):
    """Maps TORCS sensors to a command; ``requirements`` says what the world must provide."""

    name: str
    requirements: Requirements

    def reset(self, seed: int | None = None) -> None: ...

    def act(self, sensors: TorcsSensors) -> Command: ...


__all__ = ["DEFAULT_REQUIREMENTS", "NOTHING_EXTRA", "CheckpointError", "Command", "Controller", "Requirements"]
