"""The controller registry the episode and batch runners use: a name -> a factory.

Every factory takes a :class:`ControllerContext` (what the world knows: the track's speed limit, the step,
the scenario's cruise speed) and returns an object following :class:`agents.base.Controller`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from agents.base import Command, Controller
from cosim.dynamics import VehicleParams
from cosim.geometry import Track
from cosim.sensors import TorcsSensors


@dataclass(frozen=True, slots=True)
class ControllerContext:
    """What a controller may know of the world before it starts (units in the names)."""

    speed_limit_mps: float
    target_speed_mps: float
    step_length_s: float
    policy_path: str | None = None
    track: Track | None = None
    """The loaded loop (curvature, speed limits, widths ahead); None when the controller is built without one."""
    vehicle: VehicleParams | None = None
    """The ego's vehicle parameters (friction ``mu``, size); None = the defaults."""


Factory = Callable[[ControllerContext], Controller]
_REGISTRY: dict[str, tuple[Factory, str]] = {}


def register(name: str, description: str) -> Callable[[Factory], Factory]:
    """Decorator: register a controller factory under ``name``."""

    def deco(factory: Factory) -> Factory:
        _REGISTRY[name] = (factory, description)
        return factory

    return deco


def controller_names() -> list[str]:
    """Registered controller names, in registration order."""
    _load_builtin()
    return list(_REGISTRY)


def describe() -> dict[str, str]:
    _load_builtin()
    return {k: d for k, (_, d) in _REGISTRY.items()}


def make_controller(name: str, ctx: ControllerContext) -> Controller:
    """Build the controller ``name``; unknown names list the known ones."""
    _load_builtin()
    if name not in _REGISTRY:
        raise KeyError(f"unknown controller {name!r}; known: {', '.join(_REGISTRY)}")
    return _REGISTRY[name][0](ctx)


class SumoDriver:
    """SUMO's own driver models (Krauss car following, LC2013 lane changing) drive the ego: a human reference."""

    name = "sumo"
    drives_in_sumo = True

    def reset(self, seed: int | None = None) -> None:
        return None

    def act(self, sensors: TorcsSensors) -> Command:
        return Command(0.0, 0.0, {})


@register("sumo", "SUMO's own driver models drive the ego (reference human driver model)")
def _sumo(ctx: ControllerContext) -> Controller:
    return SumoDriver()


def _load_builtin() -> None:
    # the built-in controllers register themselves on import
    from agents import controllers, idm_stanley, safe_controllers  # noqa: F401
