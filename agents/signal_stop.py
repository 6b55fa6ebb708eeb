"""Stopping for traffic lights: when a controller must stop at the next stop line, and the gap it stops within.

The next signal comes from :data:`cosim.signals.SIGNAL_AHEAD` (distance ``d`` [m] from the front bumper to
the stop line, its state for the ego's lane, the time to its next switch). The rule, shared by
``fusion_safe``, ``idm_stanley``, ``fusion_profile`` and ``tracking_profile`` (the paper's ``fusion`` ignores
signals, as in the paper):

* **red** (and SUMO's red-amber): stop;
* **amber**: stop when the ego can stop comfortably, i.e. the constant deceleration that brings it to rest
  ``STOP_MARGIN_M`` before the line, ``v^2 / (2 (d - STOP_MARGIN_M))``, is at most
  ``AMBER_COMFORT_DECEL_MPS2`` = 3.0 m/s^2 (about 0.3 g, the comfortable braking of a driver at an amber
  light, e.g. the 3.0-3.4 m/s^2 of the ITE's yellow-interval practice); also when SUMO says the light turns
  red before the ego, at its speed, reaches the line (``d / v`` > time to switch) and it can still stop at
  ``AMBER_FIRM_DECEL_MPS2`` = 6.0 m/s^2; otherwise drive on through it (it clears the line on amber);
* **green**: nothing.

To stop, the stop line is a stationary leader for the controller's IDM: the virtual gap
``d - STOP_MARGIN_M + s0`` makes IDM's standstill gap ``s0`` fall ``STOP_MARGIN_M`` before the line.
"""

from __future__ import annotations

import math

from cosim.sensors import TorcsSensors
from cosim.signals import AMBER, RED, signal_reading

AMBER_COMFORT_DECEL_MPS2 = 3.0
AMBER_FIRM_DECEL_MPS2 = 6.0  # the braking accepted at amber when driving on would cross at red [m/s^2]
STOP_MARGIN_M = 1.0  # the front bumper stops this far before the stop line [m]


def must_stop(state: int, distance_m: float, v: float, to_switch_s: float = math.nan) -> bool:
    """True when the ego must stop at a stop line ``distance_m`` [m] ahead at speed ``v`` [m/s], its light
    switching in ``to_switch_s`` [s] (NaN: unknown) (module rule)."""
    if state == RED:
        return True
    if state != AMBER:
        return False
    v = max(v, 0.0)
    need = v * v / (2.0 * max(distance_m - STOP_MARGIN_M, 0.1))  # constant deceleration to stop in time
    if need <= AMBER_COMFORT_DECEL_MPS2:
        return True
    red_first = math.isfinite(to_switch_s) and distance_m > v * to_switch_s
    return red_first and need <= AMBER_FIRM_DECEL_MPS2


def signal_gap(sensors: TorcsSensors, v: float, s0_m: float) -> float | None:
    """The gap [m] to the stop line as a stationary IDM leader with standstill gap ``s0_m`` [m], or None when
    the next signal does not ask the ego to stop."""
    d, state, to_switch = signal_reading(sensors)
    if not math.isfinite(d) or not must_stop(state, d, v, to_switch):
        return None
    return max(d - STOP_MARGIN_M + s0_m, 0.0)
