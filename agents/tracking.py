"""Path tracking: the steering law toward the track axis and the speed controller (delta_p, tau_p).

Steering (paper, "Path tracking"; authors' gym_torcs.py ``control_steer``)::

    delta_p = eta1 * dPsi + eta2 * e          [-], +1 = full left

* ``dPsi`` [rad]: heading error, TORCS ``angle`` = track tangent heading minus car yaw (positive when the
  track turns to the left of the car, so the car must steer left).
* ``e`` [-]: tracking error, ``-trackPos`` (``trackPos`` = lateral offset / half width, +1 left edge), so a
  car left of the axis (trackPos > 0) gets e < 0 and steers right.
* ``eta1`` = 3.18 [1/rad] (the authors' 10/pi), ``eta2`` = 2 [-] (Table 1).

The output is clipped to the actuator range [-1, 1].

Speed (the authors' snakeoil-style throttle, ``tau_p``), per control step::

    v_target = max(v_min, target_speed_kmh - |steer| * steer_slowdown_kmh)      [km/h]
    tau     += +throttle_step  if speedX < v_target  else  -throttle_step
    tau     += 1 / (speedX + 0.1)                  if speedX < low_speed_kmh (10 km/h)   (launch boost)
    tau     -= traction_cut                        if |(w_RL + w_RR) - (w_FL + w_FR)| > 5 rad/s
    tau      = clip(tau, lower, 1),   lower = -1 if speedX > v_target + brake_margin_kmh else 0

The authors' target is 200 km/h and their throttle state is the previous (fused) TORCS accel command, which
never brakes (TORCS accel is in [0, 1]). Here the state is this controller's own previous ``tau_p`` unless the
runner reports the applied command via :meth:`PathTrackingController.observe_applied` (the authors' form), and
braking (tau < 0) is allowed only when the car is more than ``brake_margin_kmh`` above the target, as our
command convention (accel < 0 brakes) makes a brake available. ``|steer|`` is this step's delta_p (the
authors use the fused steer of the same step; pass ``observe_applied`` to use the last applied steer instead).
The 200 km/h slowdown slope was tuned for a 200 km/h target: with a lower target (e.g. 0.8 x the speed
limit) consider ``steer_slowdown_kmh`` about equal to the target.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from cosim.checks import check_numbers
from cosim.control import NOTHING_EXTRA, Command
from cosim.sensors import TorcsSensors


@dataclass(frozen=True)
class TrackingParams:
    """Path-tracking constants.

    eta1 [1/rad], eta2 [-]: steering gains. target_speed_kmh [km/h]: cruise target (authors: 200).
    steer_slowdown_kmh [km/h per unit |steer|]: target reduction with steering. min_target_kmh [km/h]: floor of
    the lowered target. throttle_step [-]: accel change per control step. low_speed_kmh [km/h]: below it the
    launch boost 1/(speedX+0.1) is added. traction_spin_threshold [rad/s] and traction_cut [-]: traction
    control. brake_margin_kmh [km/h]: braking allowed only this far above the target.
    """

    eta1: float = 3.18
    eta2: float = 2.0
    target_speed_kmh: float = 200.0
    steer_slowdown_kmh: float = 200.0
    min_target_kmh: float = 10.0
    throttle_step: float = 0.01
    low_speed_kmh: float = 10.0
    traction_spin_threshold: float = 5.0
    traction_cut: float = 0.2
    brake_margin_kmh: float = 10.0

    def __post_init__(self) -> None:
        check_numbers(self, ("eta1", "eta2"))
        check_numbers(self, ("target_speed_kmh", "steer_slowdown_kmh", "min_target_kmh", "throttle_step",
                             "low_speed_kmh", "traction_spin_threshold", "traction_cut", "brake_margin_kmh"), 0.0)


PAPER_TRACKING = TrackingParams()


def _finite_or_zero(x: float) -> float:
    return x if math.isfinite(x) else 0.0


def path_tracking_steer(angle: float, track_pos: float, params: TrackingParams = PAPER_TRACKING) -> float:
    """Steering law ``delta_p = eta1 * dPsi + eta2 * e`` with dPsi = angle [rad], e = -track_pos [-]; clipped to [-1, 1].

    Non-finite inputs count as 0 (no correction from that term).
    """
    d_psi = _finite_or_zero(float(angle))
    e = -_finite_or_zero(float(track_pos))
    delta_p = params.eta1 * d_psi + params.eta2 * e
    return min(1.0, max(-1.0, delta_p))


def target_speed(steer: float, params: TrackingParams = PAPER_TRACKING) -> float:
    """Lowered target ``v_target = max(v_min, target_speed_kmh - |steer| * steer_slowdown_kmh)`` [km/h]."""
    return max(params.min_target_kmh, params.target_speed_kmh - abs(steer) * params.steer_slowdown_kmh)


def traction_slip(wheel_spin_vel: np.ndarray) -> float:
    """Rear minus front wheel spin ``(w_RL + w_RR) - (w_FL + w_FR)`` [rad/s] (TORCS order FL, FR, RL, RR)."""
    w = np.asarray(wheel_spin_vel, dtype=float).reshape(-1)
    if w.shape[0] != 4 or not np.isfinite(w).all():
        return 0.0
    return float((w[2] + w[3]) - (w[0] + w[1]))


class PathTrackingController:
    """Path tracking as a :class:`~cosim.control.Controller`: ``act`` gives steer = delta_p, accel = tau_p."""

    name = "tracking"
    requirements = NOTHING_EXTRA  # reads angle, trackPos, speed and wheel spin: no rays

    def __init__(self, params: TrackingParams = PAPER_TRACKING, target_speed_kmh: float | None = None) -> None:
        if target_speed_kmh is not None:
            params = replace(params, target_speed_kmh=float(target_speed_kmh))
        self.params = params
        self._tau = 0.0
        self._applied_accel: float | None = None
        self._applied_steer: float | None = None

    def reset(self, seed: int | None = None) -> None:
        """Zero the throttle state (deterministic; the seed is unused)."""
        self._tau = 0.0
        self._applied_accel = None
        self._applied_steer = None

    def observe_applied(self, steer: float, accel: float) -> None:
        """Report the command actually applied (e.g. the fused one): the next step integrates from it.

        This is the authors' form, whose throttle state is the previous fused TORCS accel command.
        """
        if math.isfinite(accel):
            self._applied_accel = min(1.0, max(-1.0, float(accel)))
        if math.isfinite(steer):
            self._applied_steer = min(1.0, max(-1.0, float(steer)))

    def act(self, sensors: TorcsSensors) -> Command:
        p = self.params
        angle, track_pos = float(sensors.angle), float(sensors.track_pos)
        delta_p = path_tracking_steer(angle, track_pos, p)
        steer_for_target = self._applied_steer if self._applied_steer is not None else delta_p
        base = self._applied_accel if self._applied_accel is not None else self._tau
        self._applied_accel = None
        self._applied_steer = None

        speed_x = float(sensors.speed_x)
        w = sensors.wheel_spin_vel
        if type(w) is np.ndarray and w.dtype == np.float64 and w.shape == (4,):
            # the usual case, without numpy calls: finite check and traction_slip on four Python floats
            w0, w1, w2, w3 = w.tolist()
            wheels_ok = math.isfinite(w0) and math.isfinite(w1) and math.isfinite(w2) and math.isfinite(w3)
            slip = (w2 + w3) - (w0 + w1) if wheels_ok else 0.0
        else:
            wheels_ok = bool(np.isfinite(np.asarray(w, dtype=float)).all())
            slip = traction_slip(w)
        invalid = not (math.isfinite(angle) and math.isfinite(track_pos) and math.isfinite(speed_x) and wheels_ok)
        speed = speed_x if math.isfinite(speed_x) else 0.0  # [km/h]
        v_target = target_speed(steer_for_target, p)
        tau = base + (p.throttle_step if speed < v_target else -p.throttle_step)
        boost = 0.0
        if speed < p.low_speed_kmh:
            boost = 1.0 / (max(speed, 0.0) + 0.1)
            tau += boost
        cut = abs(slip) > p.traction_spin_threshold
        if cut:
            tau -= p.traction_cut
        lower = -1.0 if speed > v_target + p.brake_margin_kmh else 0.0
        tau_p = min(1.0, max(lower, tau))
        self._tau = tau_p
        return Command(
            steer=delta_p,
            accel=tau_p,
            components={
                "delta_p": delta_p,
                "tau_p": tau_p,
                "target_speed_kmh": v_target,
                "launch_boost": boost,
                "traction_cut": 1.0 if cut else 0.0,
                "invalid_input": 1.0 if invalid else 0.0,
            },
        )
