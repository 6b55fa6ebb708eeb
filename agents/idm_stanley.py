"""``idm_stanley``: a classical baseline. IDM for speed and gaps, Stanley steering on a lane centre.

It drives our single-track dynamics (not SUMO's driver), from the same sensors as the fusion:

* **Speed**: IDM (Treiber, Hennecke, Helbing 2000, :func:`agents.safety.idm_acceleration`) with the curve
  speed profile's allowed speed as ``v0`` (:mod:`agents.speed_profile`), against every vehicle in the ego's
  path (``TorcsSensors.nearby`` with ``nearby_velocity``, in the track frame), bounded by the profile's
  braking; the acceleration becomes a command through the inverse vehicle model
  (:func:`agents.safety.accel_command`).
* **Traffic lights**: the stop line of a red light (or of an amber one it can stop for comfortably) is a
  stationary IDM leader (:mod:`agents.signal_stop`).
* **Steering**: Stanley (Hoffmann, Tomlin, Montemerlo, Thrun 2007)::

      delta = psi_e + atan(k * e_f / (k_soft + v)) + atan(L * kappa)          [rad road-wheel angle]

  ``psi_e`` [rad] the heading error (TORCS ``angle``), ``e_f`` [m] the front axle's offset from the lane
  centre, counted toward it (a car left of the centre steers right), ``k`` [1/s] the gain, ``k_soft`` [m/s]
  the softening speed. The last term, the steady-state steer of the curve (curvature ``kappa`` at the front
  axle), is the usual feed-forward added to Stanley on curved paths. The command is ``delta / max_steer``.
  The lane is the one the ego starts in (SUMO's lane under the ego; on a two-lane road the axis is a lane
  line, so the ego keeps to a lane instead).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from agents.safety import (
    FALLBACK_ACCEL,
    LaneChoiceParams,
    LaneChooser,
    accel_command,
    ego_state,
    idm_acceleration,
    in_path,
    obstacles,
    sensors_usable,
)
from agents.signal_stop import signal_gap
from agents.speed_profile import SpeedProfile, SpeedProfileParams
from cosim.control import Command, Controller, Requirements
from cosim.dynamics import VehicleParams
from cosim.geometry import Track
from cosim.registry import ControllerContext, register
from cosim.sensors import TorcsSensors
from cosim.signals import SIGNAL_AHEAD


@dataclass(frozen=True)
class IDMStanleyParams:
    """IDM: a_max [m/s^2], b [m/s^2], T_s [s], s0_m [m], delta [-]; Stanley: k [1/s], k_soft [m/s];
    lat_margin_m [m] and path_horizon_s [s] for which vehicles count as in the lane; the speed profile."""

    a_max: float = 1.5
    b: float = 3.0
    T_s: float = 1.2
    s0_m: float = 2.5
    delta: float = 4.0
    k: float = 2.5
    k_soft: float = 1.0
    lat_margin_m: float = 0.4
    path_horizon_s: float = 1.0
    profile: SpeedProfileParams = SpeedProfileParams()


def stanley_steer(psi_e: float, e_f: float, v: float, k: float, k_soft: float, kappa: float = 0.0,
                  wheelbase: float = 0.0) -> float:
    """Stanley road-wheel angle [rad]: ``psi_e + atan(k*e_f/(k_soft+v)) + atan(wheelbase*kappa)``.

    psi_e [rad] heading error (path heading minus yaw); e_f [m] the offset of the path from the front axle,
    + when the path is to the left; v [m/s]; kappa [1/m] path curvature (+ left).
    """
    return psi_e + math.atan2(k * e_f, k_soft + max(v, 0.0)) + math.atan(wheelbase * kappa)


def pure_pursuit_steer(alpha: float, lookahead_m: float, wheelbase: float) -> float:
    """Pure pursuit road-wheel angle [rad]: ``atan(2 * L * sin(alpha) / l_d)`` (alpha: bearing of the goal
    point from the rear axle's heading [rad], l_d the look-ahead distance [m])."""
    return math.atan2(2.0 * wheelbase * math.sin(alpha), lookahead_m)


class IDMStanleyController:
    """IDM + Stanley (see the module docstring). Components: ``a_idm_mps2``, ``a_curve_mps2``,
    ``v_allowed_mps``, ``lead_gap_m``, ``lane_offset_m``, ``stanley_rad`` and the commands."""

    requirements = Requirements(sensors=(SIGNAL_AHEAD,))  # angle, trackPos, speeds, nearby vehicles, the next signal

    def __init__(self, track: Track, vehicle: VehicleParams, params: IDMStanleyParams = IDMStanleyParams(),
                 cruise_mps: float = math.inf, step_s: float = 0.1) -> None:
        self.name = "idm_stanley"
        self.track, self.vehicle, self.params = track, vehicle, params
        self.profile = SpeedProfile(track, vehicle.mu, cruise_mps, params.profile)
        self._lane_e: float | None = None
        self._half_widths = 0.5 * (vehicle.width + 1.8)
        self._half_lengths = 0.5 * (vehicle.length + 4.5)
        self._step_s = step_s
        self.lanes: LaneChooser | None = None

    def reset(self, seed: int | None = None) -> None:
        self._lane_e = None
        self.lanes = None

    def _idm(self, v: float, v0: float, gap: float | None, closing: float) -> float:
        p = self.params
        return idm_acceleration(v, v0, gap, closing, a_max=p.a_max, b=p.b, s0=p.s0_m, T=p.T_s, delta=p.delta)

    def act(self, sensors: TorcsSensors) -> Command:
        if not sensors_usable(sensors):
            return Command(0.0, FALLBACK_ACCEL, {"invalid_input": 1.0})
        p, tr, veh = self.params, self.track, self.vehicle
        ego = ego_state(sensors, tr)
        if self.lanes is None:
            home = tr.lane_offset(tr.lane_at(ego.e))
            self.lanes = LaneChooser(home, [tr.lane_offset(i) for i in range(tr.lanes)], self._half_widths,
                                     self._half_lengths, p.lat_margin_m, LaneChoiceParams(home_gain_mps2=0.0),
                                     self._step_s)
        v = max(ego.v_s, 0.0)
        point = self.profile.at(ego.s, ego.e, v)
        v0 = point.v_allowed
        a = self._idm(v, v0, None, 0.0)
        gap_min = math.inf
        obs = obstacles(sensors, tr, ego)
        lane_e = self.lanes.update(
            ego, obs, lambda gap, closing: self._idm(v, v0, gap, closing),
            lambda ob, gap: self._idm(max(ob.v_s, 0.0), max(ob.v_s, 1.0), gap, ob.v_s - v))
        self._lane_e = lane_e
        for ob in obs:
            if ob.ds > 0.0 and in_path(ob, ego, self._half_widths, p.lat_margin_m, p.path_horizon_s):
                a = min(a, self._idm(v, v0, max(ob.gap, 0.0), v - ob.v_s))
                gap_min = min(gap_min, ob.gap)
        stop_gap = signal_gap(sensors, v, p.s0_m)  # a red (or a comfortably stoppable amber) light ahead
        a_signal = self._idm(v, v0, stop_gap, v) if stop_gap is not None else math.inf
        a_curve = point.a_limit
        a_cmd = min(a, a_curve, a_signal)
        accel = accel_command(a_cmd, v, veh, int(sensors.gear))
        s_front = ego.s + veh.lf * math.cos(ego.psi)
        e_front = ego.e + veh.lf * math.sin(ego.psi)
        delta = stanley_steer(float(sensors.angle), lane_e - e_front, v, p.k, p.k_soft,
                              tr.curvature_at(s_front), veh.wheelbase)
        steer = max(-1.0, min(1.0, delta / veh.max_steer))
        return Command(steer, accel, {
            "a_idm_mps2": a, "a_curve_mps2": a_curve, "v_allowed_mps": v0, "lead_gap_m": min(gap_min, 1e3),
            "lane_offset_m": lane_e, "stanley_rad": delta, "a_signal_mps2": min(a_signal, 1e3),
            "invalid_input": 0.0 if math.isfinite(delta + accel) else 1.0,
        })


@register("idm_stanley", "classical baseline: IDM (gaps, curve speed profile as v0) + Stanley steering on the lane")
def _idm_stanley(ctx: ControllerContext) -> Controller:
    if ctx.track is None:
        raise ValueError("idm_stanley needs the track (ControllerContext.track)")
    vehicle = ctx.vehicle or VehicleParams()
    from agents.safe_controllers import cruise_speed

    return IDMStanleyController(ctx.track, vehicle, cruise_mps=cruise_speed(ctx, 1.0), step_s=ctx.step_length_s)
