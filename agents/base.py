"""The one controller protocol every controller (fusion, DDPG, APF + tracking, SUMO's driver) follows."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from cosim.sensors import TorcsSensors


@dataclass(frozen=True, slots=True)
class Command:
    """A control command in actuator units: steer +1 = full left, -1 = full right; accel < 0 brakes.

    ``components`` names every term that produced it (e.g. ``delta_l``, ``tau_f``, ``alpha``, ``clipped_steer``)
    so the trace can show which term drove each action.
    """

    steer: float
    accel: float
    components: dict[str, float] = field(default_factory=dict)


@runtime_checkable
class Controller(Protocol):
    """Maps TORCS sensors to a command.

    ``drives_in_sumo`` True means SUMO's own driver moves the ego. A controller that never reads the 19 track
    range finders may set ``needs_range_finders = False`` so the world skips computing them.
    """

    name: str
    drives_in_sumo: bool

    def reset(self, seed: int | None = None) -> None: ...

    def act(self, sensors: TorcsSensors) -> Command: ...
