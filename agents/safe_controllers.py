"""Controllers beyond the paper: the fused controller with a safety layer, and the speed-profile variants.

* ``fusion_safe``: the paper's three terms (DDPG, APF, path tracking) with weights that adapt to the danger
  ahead, then a safety layer: the fused acceleration is bounded by a longitudinal envelope (IDM toward the
  curve speed profile, an RSS barrier on the gap to every vehicle in the ego's path), and the fused steering
  by the lane check (stay on the road, do not steer into a vehicle beside). Every term and every
  intervention is in the command's components (see :class:`SafeFusionController`). The envelope also
  stops for red lights, and for amber ones it can stop for comfortably (:mod:`agents.signal_stop`).
* ``fusion_profile``: the paper's fusion whose acceleration is bounded by the curve speed profile and the
  next traffic light only.
* ``tracking_profile``: the paper's path tracking with the speed profile as its target and bound.
* presets: ``agents/presets/*.toml`` (and the files or folders in ``$COSIM_PRESETS``, separated by the path
  separator) each register a controller named after the file, e.g. ``fusion_safe_tuned``.

The paper's ``fusion`` and ``tracking`` are untouched (agents/controllers.py).
"""

from __future__ import annotations

import math
import os
import tomllib
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from agents.apf import PAPER_APF, apf_paper
from agents.controllers import MPS_TO_KMH, load_policy
from agents.fusion import FusionWeights, fuse
from agents.inference import DDPGController  # torch-free
from agents.safety import (
    FALLBACK_ACCEL,
    OTHER_LENGTH_M,
    OTHER_WIDTH_M,
    EgoState,
    LaneChoiceParams,
    LaneChooser,
    Obstacle,
    accel_command,
    adaptive_weights,
    cbf_accel_bound,
    cut_in_closing_limit,
    danger_level,
    ego_state,
    friction_circle_decel,
    idm_acceleration,
    in_path,
    obstacles,
    road_friction,
    rss_safe_distance,
    sensors_usable,
    steer_for_offset,
    time_to_collision,
)
from agents.signal_stop import signal_gap
from agents.speed_profile import ProfilePoint, SpeedProfile, SpeedProfileParams
from agents.tracking import PAPER_TRACKING, PathTrackingController
from cosim.checks import check_numbers
from cosim.control import Command, Controller
from cosim.dynamics import VehicleParams
from cosim.geometry import Track
from cosim.registry import ControllerContext, PresetError, check_new_name, register
from cosim.road import FRICTION_AHEAD
from cosim.sensors import TorcsSensors
from cosim.signals import SIGNAL_AHEAD

# fusion_safe's curve profile: 0.75 mu g laterally (the friction circle's 25 % reserve on it leaves 0.35 mu g of
# braking at the profile's speed) and 4.5 m/s^2 planned braking; the speed-profile variants keep the defaults
FUSION_SAFE_PROFILE = SpeedProfileParams(lat_share=0.75, a_brake_mps2=4.5)
PRESET_DIR = Path(__file__).resolve().parent / "presets"
# the sums of half sizes below are for a default other body; each Obstacle adds its own (agents.safety)


@dataclass(frozen=True)
class SafetyParams:
    """Parameters of ``fusion_safe`` (units in the names; the sources of each law in :mod:`agents.safety`).

    Fusion: ``alpha``, ``beta``, ``lam`` at danger 0 (0.4 / 0.2 / 0.4, rounded from the tuning study's best
    trial, ``agents/presets/fusion_safe_tuned.toml``; the paper's are 0.4 / 0.3 / 0.3), ``beta_max`` the APF
    weight at danger 1. Danger: ``ttc_warn_s`` / ``ttc_crit_s`` and a gap ramp from the RSS distance down to ``idm_s0_m``.
    IDM: ``idm_a_max``, ``idm_b``, ``idm_T_s``, ``idm_s0_m``. RSS and its barrier: ``rss_rho_s``,
    ``rss_a_acc``, ``rss_a_bmin``, ``rss_a_bmax``, ``cbf_gamma`` [1/s]. Lane check: ``lat_margin_m`` beside
    other vehicles, ``road_margin_m`` inside the road edges (for the ego's body), ``lat_horizon_s``,
    ``long_margin_m`` (longitudinal overlap that counts as beside), ``path_horizon_s`` (how far ahead a
    vehicle drifting into the ego's band counts as in its path). ``cruise_factor``: cruise speed as a share
    of the lane speed limit. ``keep_speed`` in [0, 1]: the share of the speed-keeping floor (the envelope's
    own acceleration as a lower bound, faded by the danger; 0 = the layer only bounds the fused command).
    Defensive passing (off by default: in the cut-in tests it slows the ego without avoiding the
    collisions there, which land too close to brake for): ``cut_in_decel_mps2`` (0 = off; e.g. 7) the
    braking assumed against a slower vehicle ahead in the next lane cutting in (:func:`agents.safety.cut_in_closing_limit`, reaction ``rss_rho_s``), the
    closing-speed excess shed with time constant ``cut_in_tau_s``. Lane band: the ego's centre is kept from
    drifting beyond ``lane_width / 2 - lane_keep_margin_m`` of its lateral reference (a SUMO driver beside
    sees a car whose centre crossed a lane line as in the next lane, and moves into the lane it left; a
    margin of half a lane or more turns the band off). Lane choice (MOBIL-style, :class:`agents.safety.LaneChooser`): ``lane_gain_mps2``
    the acceleration gain that makes it leave the axis for a lane, ``lane_b_safe_mps2`` the braking it may
    impose on a new follower, ``lane_hold_s`` the time between changes. ``off_axis_policy_steer`` in [0, 1]:
    the policy's share of its own steering term while the reference is a lane off the axis (the rest is path
    tracking's steering toward that lane): the policy steers by its range finders toward the road's axis,
    which it cannot be told to leave, so at 1 it holds the ego about 1 m short of the lane it moved to.
    ``lane_change_rate_mps``: the peak lateral speed of the reference the policy and path tracking see when
    it moves to a newly chosen lane, along a half cosine (:func:`lane_change_offset`; 3.3 m take 2.6 s at
    2 m/s, arriving with no lateral speed; a jump saturates path tracking's steering at highway speed and
    overshoots the lane, a constant rate too).
    ``profile``: the curve speed profile (``FUSION_SAFE_PROFILE``: 0.75 mu g, 4.5 m/s^2).
    """

    alpha: float = 0.4
    beta: float = 0.2
    lam: float = 0.4
    beta_max: float = 0.5
    ttc_warn_s: float = 4.0
    ttc_crit_s: float = 1.5
    idm_a_max: float = 2.5
    idm_b: float = 3.0
    idm_T_s: float = 1.2
    idm_s0_m: float = 2.5
    rss_rho_s: float = 0.3
    rss_a_acc: float = 1.0
    rss_a_bmin: float = 6.0
    rss_a_bmax: float = 8.0
    cbf_gamma: float = 1.0
    lat_margin_m: float = 0.4
    road_margin_m: float = 0.2
    lat_horizon_s: float = 0.8
    long_margin_m: float = 2.0
    path_horizon_s: float = 1.0
    cruise_factor: float = 1.0
    keep_speed: float = 1.0
    cut_in_decel_mps2: float = 0.0
    cut_in_tau_s: float = 1.0
    lane_keep_margin_m: float = 0.5
    lane_gain_mps2: float = 0.47
    lane_b_safe_mps2: float = 2.0
    lane_hold_s: float = 3.0
    off_axis_policy_steer: float = 0.0
    lane_change_rate_mps: float = 2.0
    profile: SpeedProfileParams = field(default_factory=lambda: FUSION_SAFE_PROFILE)

    def __post_init__(self) -> None:
        FusionWeights(self.alpha, self.beta, self.lam)  # validates the weights
        check_numbers(self, (f.name for f in fields(self) if f.name != "profile"), 0.0)
        check_numbers(self, ("rss_a_bmin", "rss_a_bmax", "idm_a_max", "idm_b", "lat_horizon_s", "cruise_factor",
                             "cut_in_tau_s", "lane_change_rate_mps"), 0.0, lo_open=True)
        check_numbers(self, ("keep_speed", "off_axis_policy_steer"), 0.0, 1.0)
        if self.ttc_crit_s >= self.ttc_warn_s:
            raise ValueError("SafetyParams.ttc_crit_s must be < ttc_warn_s")
        if not self.beta <= self.beta_max <= 1.0:
            raise ValueError("SafetyParams.beta_max must be in [beta, 1]")


DEFAULT_SAFETY = SafetyParams()


# ------------------------------------------------------------------------------------------ presets
def params_from_dict(data: dict[str, Any], source: str) -> SafetyParams:
    """SafetyParams from a preset's ``[params]`` table (``[params.profile]`` for the speed profile); what it does
    not state is ``fusion_safe``'s default."""
    known = {f.name for f in fields(SafetyParams)}
    flat = dict(data)
    prof = flat.pop("profile", {})
    for k in flat:
        if k not in known:
            raise PresetError(f"{source}: params.{k}: unknown parameter (known: {', '.join(sorted(known))})")
    pknown = {f.name for f in fields(SpeedProfileParams)}
    for k in prof:
        if k not in pknown:
            raise PresetError(f"{source}: params.profile.{k}: unknown parameter")
    def number(v: Any) -> Any:  # TOML integers become floats; anything else goes to the fields' own checks
        return float(v) if isinstance(v, int) and not isinstance(v, bool) else v

    try:
        return SafetyParams(**{k: number(v) for k, v in flat.items()},
                            profile=replace(FUSION_SAFE_PROFILE, **{k: number(v) for k, v in prof.items()}))
    except (TypeError, ValueError) as exc:
        raise PresetError(f"{source}: params: {exc}") from None


def params_to_toml(name: str, params: SafetyParams, description: str, extra: dict[str, Any] | None = None) -> str:
    """A preset file's text: ``name``, ``controller``, ``description``, ``[params]``, ``[params.profile]``."""
    lines = [f"name = {name!r}".replace("'", '"'), 'controller = "fusion_safe"',
             f"description = {description!r}".replace("'", '"')]
    for k, v in (extra or {}).items():
        lines.append(f"{k} = {v!r}".replace("'", '"'))
    lines += ["", "[params]"]
    for f in fields(SafetyParams):
        if f.name != "profile":
            lines.append(f"{f.name} = {float(getattr(params, f.name))!r}")
    lines += ["", "[params.profile]"]
    for f in fields(SpeedProfileParams):
        lines.append(f"{f.name} = {float(getattr(params.profile, f.name))!r}")
    return "\n".join(lines) + "\n"


def load_preset(path: Path) -> tuple[str, str, SafetyParams]:
    """(name, description, params) of a preset file."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise PresetError(f"{path}: cannot read the preset: {exc}") from None
    if data.get("controller", "fusion_safe") != "fusion_safe":
        raise PresetError(f"{path}: controller: only fusion_safe presets exist, got {data.get('controller')!r}")
    name = str(data.get("name", path.stem))
    return name, str(data.get("description", "")), params_from_dict(dict(data.get("params", {})), str(path))


def preset_files() -> list[Path]:
    """The bundled presets, then those named by ``$COSIM_PRESETS`` (files or folders)."""
    out = sorted(PRESET_DIR.glob("*.toml"))
    for item in filter(None, os.environ.get("COSIM_PRESETS", "").split(os.pathsep)):
        p = Path(item)
        out += sorted(p.glob("*.toml")) if p.is_dir() else [p]
    return out


_PRESET_NAMES: set[str] = set()  # names registered by presets (a later preset file may replace one)


def register_presets() -> list[str]:
    """Register one ``fusion_safe`` controller per preset file; returns their names (idempotent). A preset
    cannot take a built-in's name (``fusion``) nor a name that is not a file name (PresetError)."""
    names = []
    for path in preset_files():
        name, desc, params = load_preset(path)
        why = check_new_name(name, _PRESET_NAMES)
        if why is not None:
            raise PresetError(f"{path}: name: {why}")
        _PRESET_NAMES.add(name)

        def factory(ctx: ControllerContext, _n: str = name, _p: SafetyParams = params) -> Controller:
            return make_safe_fusion(ctx, _p, _n)

        register(name, desc or f"fusion_safe with the preset {path.name}")(factory)
        names.append(name)
    return names


# ------------------------------------------------------------------------------------------ controllers
class ProfileTracking(PathTrackingController):
    """The paper's path tracking whose cruise target is the speed profile's allowed speed at the ego (the
    paper's slow-down with steering is replaced by the profile), its throttle bounded by the profile."""

    name = "tracking_profile"

    def __init__(self, profile: SpeedProfile, vehicle: VehicleParams, bound: bool = True) -> None:
        super().__init__(replace(PAPER_TRACKING, steer_slowdown_kmh=0.0))
        self.profile, self.vehicle, self.bound = profile, vehicle, bound
        self.requirements = self.requirements.with_sensors(SIGNAL_AHEAD)

    def act(self, sensors: TorcsSensors, point: ProfilePoint | None = None) -> Command:
        """``point``: the profile at the ego when the caller computed it already (else computed here)."""
        if not sensors_usable(sensors):
            return Command(0.0, FALLBACK_ACCEL, {"invalid_input": 1.0})
        if point is None:
            e = float(sensors.track_pos) * 0.5 * self.profile.track.width_at(float(sensors.track_s_m))
            point = self.profile.at(float(sensors.track_s_m), e, max(float(sensors.speed_x) / MPS_TO_KMH, 0.0))
        self.params = replace(self.params, target_speed_kmh=point.v_allowed * MPS_TO_KMH)
        cmd = super().act(sensors)
        v = float(sensors.speed_x) / MPS_TO_KMH
        a_signal = signal_accel(sensors, v, point.v_allowed)
        cap = accel_command(min(point.a_limit, a_signal), v, self.vehicle, int(sensors.gear))
        comps = dict(cmd.components)
        comps.update(v_allowed_mps=point.v_allowed, a_curve_mps2=point.a_limit, accel_cap=cap,
                     a_signal_mps2=min(a_signal, 1e3))
        accel = min(cmd.accel, cap) if self.bound else cmd.accel
        return Command(cmd.steer, accel, comps)


def cruise_speed(ctx: ControllerContext, cruise_factor: float) -> float:
    """The cruise speed [m/s]: the scenario's stated ``ego.target_speed_mps``
    (``ctx.scenario_target_speed_mps``) when there is one, else ``cruise_factor`` times the lane speed
    limits (the profile caps it per edge)."""
    assert ctx.track is not None
    if ctx.scenario_target_speed_mps is not None:
        return ctx.scenario_target_speed_mps
    return cruise_factor * ctx.track.max_speed_limit


def signal_accel(sensors: TorcsSensors, v: float, v0: float, params: SafetyParams | None = None) -> float:
    """The acceleration bound [m/s^2] of the next traffic light (:mod:`agents.signal_stop`): IDM (``params``'
    gains, default ``fusion_safe``'s) behind its stop line as a stationary leader; inf when it lets the ego go."""
    p = params or DEFAULT_SAFETY
    gap = signal_gap(sensors, v, p.idm_s0_m)
    if gap is None:
        return math.inf
    return idm_acceleration(max(v, 0.0), v0, gap, max(v, 0.0), a_max=p.idm_a_max, b=p.idm_b, s0=p.idm_s0_m,
                            T=p.idm_T_s)


def _profile_for(ctx: ControllerContext, params: SpeedProfileParams, cruise_factor: float) -> tuple[SpeedProfile, VehicleParams]:
    if ctx.track is None:
        raise ValueError("this controller needs the track (ControllerContext.track)")
    vehicle = ctx.vehicle or VehicleParams()
    return SpeedProfile(ctx.track, vehicle.mu, cruise_speed(ctx, cruise_factor), params), vehicle


def lane_change_offset(e_from: float, e_to: float, t: float, peak_rate: float) -> float:
    """The lateral reference [m] ``t`` [s] into a lane change from ``e_from`` to ``e_to`` [m]: a half cosine,
    ``e_from + (e_to - e_from) (1 - cos(pi t / T)) / 2`` with ``T = pi |e_to - e_from| / (2 peak_rate)``, so
    the lateral speed rises from 0 to ``peak_rate`` [m/s] and is 0 again on arrival; ``e_to`` after ``T``."""
    duration = math.pi * abs(e_to - e_from) / (2.0 * peak_rate)
    if t >= duration:
        return e_to
    return e_from + (e_to - e_from) * 0.5 * (1.0 - math.cos(math.pi * t / duration))


def lane_steer(delta_l: float, delta_p: float, policy_share: float) -> float:
    """The policy term's steering [-] while the lateral reference is a lane off the axis: ``policy_share``
    of the policy's own ``delta_l``, the rest path tracking's ``delta_p`` toward that lane (the policy's range
    finders see the road's edges, so it steers toward the axis whatever offset it is given)."""
    return policy_share * delta_l + (1.0 - policy_share) * delta_p


def speed_keeping_floor(fused: float, cap: float, danger: float, share: float) -> float:
    """The speed-keeping floor [-] on the acceleration command: ``fused + share (1 - danger) [cap - fused]_+``.

    ``cap`` is the envelope's command (IDM toward the profile speed ``min(limit, target, curve)`` behind
    every vehicle in the path, the RSS barrier, the curve bound), so with no danger and ``share`` 1 the ego
    drives at the envelope's acceleration (the pace IDM would keep); as the danger rises to 1 the floor
    fades to the paper's fused command, which the envelope then only bounds from above.
    """
    return fused + share * (1.0 - min(max(danger, 0.0), 1.0)) * max(cap - fused, 0.0)


@dataclass
class _Lead:
    gap: float = math.inf
    closing: float = 0.0
    v_lead: float = 0.0
    a_idm: float = math.inf
    a_cbf: float = math.inf
    d_rss: float = 0.0
    n: int = 0


class SafeFusionController:
    """``fusion_safe``: the paper's fusion with adaptive weights and a safety layer (module docstring).

    Per step: (1) the scene in the track frame (ego, every nearby vehicle); (2) the vehicles in the ego's
    path and, for each, IDM's acceleration toward the profile speed and the RSS barrier's bound; (3) the
    danger (TTC, gap) and the adapted weights; (4) the paper's three terms fused with them; (5) the
    acceleration clipped to the envelope ``min(a_idm, a_cbf, a_curve)`` and the steering to the lane
    check's box. Components: every term of :func:`agents.fusion.fuse` plus ``danger``, ``lead_gap_m``,
    ``lead_closing_mps``, ``lead_ttc_s``, ``rss_d_min_m``, ``a_idm_mps2``, ``a_cbf_mps2``, ``a_curve_mps2``,
    ``a_cap_mps2``, ``accel_cap``, ``accel_fused``, ``accel_override`` (fused minus applied, >= 0),
    ``steer_lo``, ``steer_hi``, ``steer_fused``, ``steer_override`` (applied minus fused), ``safety_long``
    and ``safety_lat`` (1.0 when the layer overrode that channel), ``v_allowed_mps``.
    """

    def __init__(self, name: str, policy: DDPGController, track: Track, vehicle: VehicleParams,
                 params: SafetyParams = DEFAULT_SAFETY, step_s: float = 0.1, cruise_mps: float | None = None) -> None:
        self.name, self.policy, self.track, self.vehicle, self.params = name, policy, track, vehicle, params
        # the policy's own input unchanged
        self.requirements = policy.requirements.with_sensors(SIGNAL_AHEAD, FRICTION_AHEAD)
        cruise = params.cruise_factor * track.max_speed_limit if cruise_mps is None else cruise_mps
        self.profile = SpeedProfile(track, vehicle.mu, cruise, params.profile)
        self._wet_profiles: dict[float, SpeedProfile] = {}  # road mu ahead -> the curve profile on it
        self.tracking = ProfileTracking(self.profile, vehicle, bound=False)
        self._half_widths = 0.5 * (vehicle.width + OTHER_WIDTH_M)
        self._half_lengths = 0.5 * (vehicle.length + OTHER_LENGTH_M)
        lanes = LaneChoiceParams(gain_mps2=params.lane_gain_mps2, b_safe_mps2=params.lane_b_safe_mps2,
                                 hold_s=params.lane_hold_s)
        self.step_s = step_s
        # the reference path tracking follows [m]: from _lc_from to lanes.e_ref along lane_change_offset
        self._e_track = self._lc_from = self._lc_to = self._lc_t = 0.0
        self.lanes = LaneChooser(0.0, [track.lane_offset(i) for i in range(track.lanes)], self._half_widths,
                                 self._half_lengths, params.lat_margin_m, lanes, step_s)

    def reset(self, seed: int | None = None) -> None:
        self.tracking.reset(seed)
        self.policy.reset(seed)
        self.lanes.reset()
        self._e_track = self._lc_from = self._lc_to = self.lanes.e_ref
        self._lc_t = 0.0

    def _idm(self, v: float, v0: float, gap: float | None, closing: float) -> float:
        p = self.params
        return idm_acceleration(v, v0, gap, closing, a_max=p.idm_a_max, b=p.idm_b, s0=p.idm_s0_m, T=p.idm_T_s)

    # -- (2) the longitudinal envelope
    def _leads(self, ego: EgoState, obs: list[Obstacle], v0: float) -> _Lead:
        p = self.params
        out = _Lead()
        for ob in obs:
            if ob.ds <= self._half_lengths + ob.extra_half_length or not in_path(ob, ego, self._half_widths, p.lat_margin_m,
                                                         p.path_horizon_s, self.lanes.e_ref):
                continue  # beside (bodies overlapping lengthwise: braking cannot help, the lane check's) or not in the path
            v = max(ego.v_s, 0.0)
            closing = v - ob.v_s
            gap = max(ob.gap, 0.0)
            a_idm = idm_acceleration(v, v0, gap, closing, a_max=p.idm_a_max, b=p.idm_b, s0=p.idm_s0_m, T=p.idm_T_s)
            a_cbf = cbf_accel_bound(gap - p.idm_s0_m, v, max(ob.v_s, 0.0), p.cbf_gamma, rho=p.rss_rho_s,
                                    a_acc=p.rss_a_acc, a_bmin=p.rss_a_bmin, a_bmax=p.rss_a_bmax)
            out.n += 1
            out.a_idm = min(out.a_idm, a_idm)
            out.a_cbf = min(out.a_cbf, a_cbf)
            if gap < out.gap:
                out.gap, out.closing, out.v_lead = gap, closing, ob.v_s
                out.d_rss = rss_safe_distance(v, max(ob.v_s, 0.0), p.rss_rho_s, p.rss_a_acc, p.rss_a_bmin,
                                              p.rss_a_bmax)
        return out

    def _defensive(self, ego: EgoState, obs: list[Obstacle]) -> float:
        """The defensive-passing bound [m/s^2]: for every slower vehicle ahead in the next lane (not in the
        path), ``a <= (v_o + dv_max(gap) - v) / cut_in_tau_s`` with :func:`cut_in_closing_limit`."""
        p = self.params
        if p.cut_in_decel_mps2 <= 0.0:
            return math.inf
        v = max(ego.v_s, 0.0)
        bound = math.inf
        for ob in obs:
            next_lane = self._half_widths + ob.extra_half_width + p.lat_margin_m + self.track.lane_width
            if ob.ds <= self._half_lengths + ob.extra_half_length or ob.v_s >= v or abs(ob.e - ego.e) > next_lane:
                continue  # beside or behind, faster, or beyond the next lane
            if in_path(ob, ego, self._half_widths, p.lat_margin_m, p.path_horizon_s, self.lanes.e_ref):
                continue  # a lead: IDM and the barrier's
            dv_max = cut_in_closing_limit(ob.gap, p.cut_in_decel_mps2, p.rss_rho_s)
            bound = min(bound, (max(ob.v_s, 0.0) + dv_max - v) / p.cut_in_tau_s)
        return bound

    # -- (5) the lane check
    def _steer_box(self, ego: EgoState, obs: list[Obstacle], e_ref: float = 0.0,
                   lane_keep: bool = True) -> tuple[float, float]:
        """The steering box [lo, hi]: on the road, clear of the vehicles beside, and (``lane_keep``) within
        ``lane_width / 2 - lane_keep_margin_m`` of the reference ``e_ref`` [m] (only against drifting out)."""
        p, veh, tr = self.params, self.vehicle, self.track
        t = p.lat_horizon_s
        edge = 0.5 * tr.width_at(ego.s) - 0.5 * veh.width - p.road_margin_m

        def steer_to(e_target: float) -> float:
            return steer_for_offset(e_target, ego.e, ego.psi, ego.speed, ego.kappa, t, veh.wheelbase, veh.max_steer)

        lo_road, hi_road = steer_to(-edge), steer_to(edge)
        lo, hi = lo_road, hi_road
        for ob in obs:
            rel = ob.v_s - ego.v_s
            near = min(abs(ob.ds), abs(ob.ds + rel * t)) if (ob.ds > 0) == (ob.ds + rel * t > 0) else 0.0
            side = ob.e - ego.e
            hw = self._half_widths + ob.extra_half_width  # the ego's and this body's half widths
            if near > self._half_lengths + ob.extra_half_length + p.long_margin_m or abs(side) < hw:
                continue  # not beside the ego within the horizon, or in its lane (the envelope's business)
            clear = hw + p.lat_margin_m
            if side > 0.0:
                hi = min(hi, steer_to(ob.e + ob.v_e * t - clear))
            else:
                lo = max(lo, steer_to(ob.e + ob.v_e * t + clear))
        if lane_keep and lo <= hi:  # the lane band: do not drift out of the reference lane (never forced in)
            band = 0.5 * tr.lane_width - p.lane_keep_margin_m
            lo_b, hi_b = max(lo, steer_to(min(e_ref - band, ego.e))), min(hi, steer_to(max(e_ref + band, ego.e)))
            if lo_b <= hi_b:
                lo, hi = lo_b, hi_b
        if lo > hi:  # boxed in beside: keep to the road only
            lo, hi = lo_road, hi_road
        if lo > hi:  # the road itself cannot be held: steer as far back as possible
            mid = 0.5 * (lo + hi)
            lo = hi = mid
        return max(-1.0, min(1.0, lo)), max(-1.0, min(1.0, hi))

    def _profile_on(self, mu_road: float) -> SpeedProfile:
        """The curve speed profile as if the whole loop had the road friction ``mu_road`` (the lowest the
        friction-ahead sensor sees, so the ego slows before a wet stretch); dry or better: the dry profile."""
        if mu_road >= 1.0:
            return self.profile
        key = round(mu_road, 3)
        got = self._wet_profiles.get(key)
        if got is None:
            got = self._wet_profiles[key] = SpeedProfile(self.track, self.vehicle.mu * key, self.profile.cruise_mps,
                                                         self.params.profile)
        return got

    def act(self, sensors: TorcsSensors) -> Command:
        if not sensors_usable(sensors):  # brake gently, steer straight, say why
            return Command(0.0, FALLBACK_ACCEL, {"invalid_input": 1.0, "safety_long": 1.0})
        p = self.params
        tr = self.track
        ego = ego_state(sensors, tr)
        obs = obstacles(sensors, tr, ego)
        v = max(ego.v_s, 0.0)
        mu_ahead, mu_here = road_friction(sensors)
        point = self._profile_on(mu_ahead).at(ego.s, ego.e, v)
        v_allowed, a_curve = point.v_allowed, point.a_brake_only
        lead = self._leads(ego, obs, v_allowed)
        a_idm = min(self._idm(v, v_allowed, None, 0.0), lead.a_idm)
        e_ref = self.lanes.update(
            ego, obs, lambda gap, closing: self._idm(v, v_allowed, gap, closing),
            lambda ob, gap: self._idm(max(ob.v_s, 0.0), max(ob.v_s, 1.0), gap, ob.v_s - v))
        # (3) danger and weights
        ttc = time_to_collision(lead.gap, lead.closing)
        danger = danger_level(ttc, lead.gap, max(lead.d_rss, p.idm_s0_m + 1.0), ttc_warn=p.ttc_warn_s,
                              ttc_crit=p.ttc_crit_s, gap_crit=p.idm_s0_m) if lead.n else 0.0
        alpha, beta, lam = adaptive_weights(p.alpha, p.beta, p.lam, danger, p.beta_max)
        # (4) the paper's three terms
        # in another lane than the axis, the policy and path tracking both see the offset from that lane, whose
        # reference moves there along a half cosine (and back to the axis the same way)
        if e_ref != self._lc_to:
            self._lc_from, self._lc_to, self._lc_t = self._e_track, e_ref, 0.0
        self._lc_t += self.step_s
        e_track = self._e_track = lane_change_offset(self._lc_from, self._lc_to, self._lc_t, p.lane_change_rate_mps)
        rel = sensors if e_track == 0.0 else replace(sensors, track_pos=(ego.e - e_track) / (0.5 * tr.width_at(ego.s)))
        lc = self.policy.act(rel).components
        f = apf_paper(sensors.opponents, PAPER_APF)
        pc = self.tracking.act(rel, point).components
        delta_l = lc["delta_l"] if e_track == 0.0 else lane_steer(lc["delta_l"], pc["delta_p"], p.off_axis_policy_steer)
        cmd = fuse(delta_l, lc["tau_l"], f.delta_f, f.tau_f, pc["delta_p"], pc["tau_p"],
                   FusionWeights(alpha, beta, lam))
        # (5) the safety layer
        a_def = self._defensive(ego, obs)
        a_signal = signal_accel(sensors, v, v_allowed, p)
        a_cap = min(a_idm, lead.a_cbf, a_curve, a_def, a_signal)
        accel_cap = accel_command(a_cap, v, self.vehicle, int(sensors.gear))
        accel_floor = speed_keeping_floor(cmd.accel, accel_cap, danger, p.keep_speed)
        accel = min(max(cmd.accel, accel_floor), accel_cap)
        # the friction circle: no braking beyond what the curve leaves (else the car slides out of it)
        a_lat = v * v * abs(ego.kappa) / max(1.0 - ego.kappa * ego.e, 0.1)
        brake_floor = accel_command(-friction_circle_decel(a_lat, self.vehicle.mu * mu_here), v, self.vehicle,
                                    int(sensors.gear))
        accel = max(accel, brake_floor)
        lo, hi = self._steer_box(ego, obs, e_ref, lane_keep=self.params.lane_keep_margin_m < 0.5 * tr.lane_width)
        steer = min(hi, max(lo, cmd.steer))
        # tau_p integrates its own previous value (as in apf_tracking): fed the capped command, the speed
        # rule would follow the cap down and never ask for speed again
        comps = dict(cmd.components)
        comps.update(
            danger=danger, lead_gap_m=min(lead.gap, 1e3), lead_closing_mps=lead.closing,
            lead_ttc_s=min(ttc, 1e3), rss_d_min_m=lead.d_rss, a_idm_mps2=a_idm, a_cbf_mps2=min(lead.a_cbf, 1e3),
            a_curve_mps2=a_curve, a_defensive_mps2=min(a_def, 1e3), a_signal_mps2=min(a_signal, 1e3), a_cap_mps2=min(a_cap, 1e3), accel_cap=accel_cap, accel_fused=cmd.accel,
            accel_override=cmd.accel - accel, steer_lo=lo, steer_hi=hi, steer_fused=cmd.steer,
            steer_override=steer - cmd.steer, accel_floor=accel_floor, brake_floor=brake_floor,
            safety_long=1.0 if accel != cmd.accel else 0.0,
            safety_lat=1.0 if steer != cmd.steer else 0.0, v_allowed_mps=v_allowed,
            target_speed_kmh=pc["target_speed_kmh"], e_ref_m=e_ref, e_track_m=e_track, delta_l_policy=lc["delta_l"],
            invalid_input=max(comps.get("invalid_input", 0.0), lc.get("invalid_obs", 0.0), float(f.invalid)),
            apf_vehicles=float(f.n_vehicles),
        )
        return Command(steer, accel, comps)


class ProfileFusionController:
    """``fusion_profile``: the paper's fusion (fixed weights, paper APF) with the profile as the tracking
    target, its acceleration bounded by the curve speed profile only (no traffic safety layer)."""

    def __init__(self, name: str, policy: DDPGController, profile: SpeedProfile, vehicle: VehicleParams) -> None:
        self.name, self.policy, self.profile, self.vehicle = name, policy, profile, vehicle
        self.requirements = policy.requirements.with_sensors(SIGNAL_AHEAD)
        self.tracking = ProfileTracking(profile, vehicle, bound=False)

    def reset(self, seed: int | None = None) -> None:
        self.tracking.reset(seed)
        self.policy.reset(seed)

    def act(self, sensors: TorcsSensors) -> Command:
        if not sensors_usable(sensors):
            return Command(0.0, FALLBACK_ACCEL, {"invalid_input": 1.0, "safety_long": 1.0})
        lc = self.policy.act(sensors).components
        f = apf_paper(sensors.opponents, PAPER_APF)
        p = self.tracking.act(sensors)
        pc = p.components
        cmd = fuse(lc["delta_l"], lc["tau_l"], f.delta_f, f.tau_f, pc["delta_p"], pc["tau_p"])
        a_curve, cap = pc["a_curve_mps2"], pc["accel_cap"]
        accel = min(cmd.accel, cap)
        self.tracking.observe_applied(cmd.steer, accel)
        comps = dict(cmd.components)
        comps.update(a_curve_mps2=a_curve, accel_cap=cap, accel_fused=cmd.accel, accel_override=cmd.accel - accel,
                     safety_long=1.0 if accel < cmd.accel else 0.0, v_allowed_mps=pc["v_allowed_mps"])
        return Command(cmd.steer, accel, comps)


def make_safe_fusion(ctx: ControllerContext, params: SafetyParams = DEFAULT_SAFETY,
                     name: str = "fusion_safe") -> Controller:
    if ctx.track is None:
        raise ValueError(f"{name} needs the track (ControllerContext.track)")
    return SafeFusionController(name, load_policy(ctx.policy_path), ctx.track, ctx.vehicle or VehicleParams(),
                                params, ctx.step_length_s, cruise_speed(ctx, params.cruise_factor))


@register("fusion_safe", "the paper's fusion + adaptive weights + safety layer (IDM/RSS envelope, lane check, "
          "curve speed profile)")
def _fusion_safe(ctx: ControllerContext) -> Controller:
    return make_safe_fusion(ctx)


@register("fusion_profile", "the paper's fusion with its acceleration bounded by the curve speed profile")
def _fusion_profile(ctx: ControllerContext) -> Controller:
    profile, vehicle = _profile_for(ctx, DEFAULT_SAFETY.profile, DEFAULT_SAFETY.cruise_factor)
    return ProfileFusionController("fusion_profile", load_policy(ctx.policy_path), profile, vehicle)


@register("tracking_profile", "the paper's path tracking with the curve speed profile as target and bound")
def _tracking_profile(ctx: ControllerContext) -> Controller:
    profile, vehicle = _profile_for(ctx, DEFAULT_SAFETY.profile, DEFAULT_SAFETY.cruise_factor)
    return ProfileTracking(profile, vehicle)


register_presets()
