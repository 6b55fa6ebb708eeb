"""The built-in controllers, registered by name for the episode and batch runners."""

from __future__ import annotations

from agents.base import Controller
from agents.registry import ControllerContext, register
from agents.tracking import PathTrackingController

MPS_TO_KMH = 3.6


@register("tracking", "the paper's path-tracking controller alone (delta_p, tau_p)")
def make_tracking(ctx: ControllerContext) -> Controller:
    ctrl = PathTrackingController(target_speed_kmh=ctx.target_speed_mps * MPS_TO_KMH)
    ctrl.needs_range_finders = False  # type: ignore[attr-defined]
    return ctrl
