"""The safety layer's laws: safe distance, car following, time-to-collision, barrier bound, lane check.

Each law is one function with its source; :class:`agents.safe_controllers.SafeFusionController` composes
them. Units: metres, seconds, m/s, m/s^2; lateral offsets ``e`` + left of the track axis (TORCS trackPos
times half the road width); steering commands +1 = full left.

* **RSS safe longitudinal distance** (Shalev-Shwartz, Shammah, Shashua 2017, Definition 1), ego (rear) speed
  ``v_r``, lead speed ``v_f``, response time ``rho``, the ego's worst acceleration during it ``a_acc``, its
  minimum braking ``a_bmin``, the lead's maximum braking ``a_bmax``::

      d_min = [ v_r*rho + a_acc*rho^2/2 + (v_r + rho*a_acc)^2 / (2*a_bmin) - v_f^2 / (2*a_bmax) ]_+

* **IDM** (Treiber, Hennecke, Helbing 2000), gap ``s``, closing speed ``dv = v - v_lead``::

      a = a_max * [1 - (v/v0)^delta - (s*/s)^2],   s* = s0 + max(0, v*T + v*dv / (2*sqrt(a_max*b)))

* **Control barrier function** (Ames et al. 2017, 2019) on ``h = gap - d_min(v, v_f)``: keeping ``h >= 0``
  requires ``dh/dt + gamma*h >= 0``. With ``dh/dt = (v_f - v) - (dd_min/dv) * a`` (lead acceleration taken
  as 0 at this instant) that is one linear bound on the ego's acceleration, :func:`cbf_accel_bound`. The
  filter ``min (a - a_ref)^2 s.t. a <= bound`` is a one-dimensional QP whose solution is the clip
  ``min(a_ref, bound)``: no solver is needed, and the lateral bounds below are box constraints on steering,
  so the two-input QP separates the same way.
* **Defensive passing** (the stopping-distance rule turned into a speed bound): a slower vehicle ``gap``
  ahead in the next lane could cut in at any moment; the closing speed on it is kept below the one from
  which braking at ``decel`` after ``rho`` still avoids it, ``dv rho + dv^2/(2 decel) <= gap``
  (:func:`cut_in_closing_limit`).
* **Friction circle** (Kamm): in a curve needing the lateral acceleration ``a_lat = v^2 kappa`` the brakes
  may use only ``sqrt((mu g)^2 - (1.25 a_lat)^2)`` (:func:`friction_circle_decel`, a 25 % lateral reserve); every braking command is held
  to it, so braking in a curve never takes the steering away.
* **Time-to-collision** ``TTC = gap / closing speed`` (closing > 0), the usual surrogate safety measure.
* **Lane check**: the ego's lateral offset predicted ``horizon_s`` ahead for a steering command (kinematic
  bicycle, small angles), ``e(T) = e + v*T*sin(psi) + v*T^2/2 * (v*tan(delta)/L - v*kappa)``, must stay on
  the road and clear of every vehicle beside it: solved for the steering command, a box ``[lo, hi]``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from cosim.dynamics import GRAVITY, VehicleParams
from cosim.geometry import Track
from cosim.sensors import TorcsSensors

KMH_TO_MPS = 1.0 / 3.6


# ------------------------------------------------------------------------------------------ the laws
def rss_safe_distance(v_r: float, v_f: float, rho: float, a_acc: float, a_bmin: float, a_bmax: float) -> float:
    """RSS minimal safe longitudinal distance [m] (see the module docstring); speeds [m/s], rho [s], a [m/s^2]."""
    v_r, v_f = max(v_r, 0.0), max(v_f, 0.0)
    d = v_r * rho + 0.5 * a_acc * rho * rho + (v_r + rho * a_acc) ** 2 / (2.0 * a_bmin) - v_f * v_f / (2.0 * a_bmax)
    return max(d, 0.0)


def rss_distance_slope(v_r: float, rho: float, a_acc: float, a_bmin: float) -> float:
    """``d d_min / d v_r`` [s] = rho + (v_r + rho*a_acc) / a_bmin (where d_min > 0)."""
    return rho + (max(v_r, 0.0) + rho * a_acc) / a_bmin


def idm_desired_gap(v: float, dv: float, s0: float, T: float, a_max: float, b: float) -> float:
    """IDM desired gap ``s* = s0 + max(0, v*T + v*dv / (2*sqrt(a_max*b)))`` [m]; dv = v - v_lead [m/s]."""
    return s0 + max(0.0, v * T + v * dv / (2.0 * math.sqrt(a_max * b)))


def idm_acceleration(v: float, v0: float, s: float | None, dv: float, *, a_max: float, b: float, s0: float,
                     T: float, delta: float = 4.0) -> float:
    """IDM acceleration [m/s^2]; ``s`` None = no lead (free road). The gap is floored at 0.1 m."""
    free = 1.0 - (max(v, 0.0) / max(v0, 1e-3)) ** delta
    if s is None:
        return a_max * free
    s_star = idm_desired_gap(max(v, 0.0), dv, s0, T, a_max, b)
    return a_max * (free - (s_star / max(s, 0.1)) ** 2)


def cut_in_closing_limit(gap: float, decel: float, rho: float) -> float:
    """The largest closing speed [m/s] on a vehicle ``gap`` [m] ahead in the next lane from which, should it
    cut in now, braking at ``decel`` [m/s^2] after ``rho`` [s] still stops short of it (it at constant speed):
    the root of ``dv rho + dv^2 / (2 decel) = gap``, ``dv = decel (sqrt(rho^2 + 2 gap / decel) - rho)``."""
    g = max(gap, 0.0)
    return decel * (math.sqrt(rho * rho + 2.0 * g / decel) - rho)


def friction_circle_decel(a_lat: float, mu: float, reserve: float = 1.25, floor_share: float = 0.2) -> float:
    """The deceleration [m/s^2] the tyres can give beside the lateral acceleration ``a_lat`` [m/s^2] a curve
    needs (Kamm's friction circle, as :mod:`cosim.dynamics` grants it), keeping ``reserve`` times that
    lateral need for steering (load transfer, corrections): ``sqrt((mu g)^2 - (reserve a_lat)^2)``, at least
    ``floor_share * mu g``. Braking harder takes the lateral force the curve needs: the car slides out."""
    cap = mu * GRAVITY
    need = reserve * a_lat
    return max(math.sqrt(max(cap * cap - need * need, 0.0)), floor_share * cap)


def time_to_collision(gap: float, closing: float) -> float:
    """``gap / closing`` [s] when closing [m/s] > 0, else inf; a gap <= 0 gives 0."""
    if gap <= 0.0:
        return 0.0
    return gap / closing if closing > 1e-6 else math.inf


def cbf_accel_bound(gap: float, v: float, v_f: float, gamma: float, *, rho: float, a_acc: float, a_bmin: float,
                    a_bmax: float) -> float:
    """Largest ego acceleration [m/s^2] with ``dh/dt + gamma*h >= 0`` for ``h = gap - d_min_RSS(v, v_f)``."""
    h = gap - rss_safe_distance(v, v_f, rho, a_acc, a_bmin, a_bmax)
    return (gamma * h + (v_f - v)) / rss_distance_slope(v, rho, a_acc, a_bmin)


def danger_level(ttc: float, gap: float, gap_warn: float, *, ttc_warn: float, ttc_crit: float,
                 gap_crit: float) -> float:
    """Danger in [0, 1]: the larger of the TTC ramp (0 at ttc_warn, 1 at ttc_crit) and the gap ramp (0 at
    gap_warn, 1 at gap_crit); all [s] or [m]."""
    d_ttc = (ttc_warn - ttc) / max(ttc_warn - ttc_crit, 1e-6) if math.isfinite(ttc) else 0.0
    d_gap = (gap_warn - gap) / max(gap_warn - gap_crit, 1e-6)
    return min(1.0, max(0.0, d_ttc, d_gap))


def adaptive_weights(alpha: float, beta: float, lam: float, danger: float, beta_max: float) -> tuple[float, float, float]:
    """Fusion weights with the APF's share raised with danger: ``beta' = beta + danger*(beta_max - beta)``,
    alpha and lambda scaled by ``(1 - beta') / (alpha + lambda)`` so the three still sum to 1."""
    b = beta + min(1.0, max(0.0, danger)) * (max(beta_max, beta) - beta)
    rest = alpha + lam
    k = (1.0 - b) / rest if rest > 0.0 else 0.0
    return alpha * k, b, lam * k


def steer_for_offset(e_target: float, e: float, psi: float, v: float, kappa: float, horizon_s: float,
                     wheelbase: float, max_steer: float) -> float:
    """The steering command [-] whose predicted offset ``horizon_s`` ahead is ``e_target`` [m].

    Inverts ``e(T) = e + v*T*sin(psi) + v*T^2/2 * (v*tan(delta)/L - v*kappa)`` (psi [rad]: heading relative
    to the track, + left; kappa [1/m] the track's curvature) for ``delta = command * max_steer``.
    """
    v = max(v, 1.0)
    t = horizon_s
    yaw_rate = 2.0 * (e_target - e - v * t * math.sin(psi)) / (v * t * t) + v * kappa
    return math.atan(yaw_rate * wheelbase / v) / max_steer


def accel_command(a: float, v: float, p: VehicleParams, gear: int | None = None) -> float:
    """The command in [-1, 1] that gives the ego acceleration ``a`` [m/s^2] at speed ``v`` [m/s].

    Inverse of the longitudinal model of :mod:`cosim.dynamics`: drag and rolling resistance are added back,
    a deceleration beyond them is a brake fraction of ``max_brake_decel``, an acceleration a throttle
    fraction of the full-throttle drive force at this speed (in ``gear``, the sensors' gear; None = the best
    gear), traction-limited.
    """
    v = max(v, 0.0)
    resist = (0.5 * p.air_density * p.drag_coefficient * p.frontal_area * v * v) / p.mass
    resist += p.rolling_resistance * GRAVITY if v > 0.1 else 0.0
    need = a + resist
    if need <= 0.0:
        return max(-1.0, need / p.max_brake_decel)
    return min(1.0, need / full_throttle_accel(v, p, gear))


def full_throttle_accel(v: float, p: VehicleParams, gear: int | None = None) -> float:
    """Drive acceleration [m/s^2] at full throttle and speed ``v`` [m/s] in ``gear`` (1-based; None = the
    best gear within the rev range), at most the rear axle's traction limit."""
    omega = max(v, 0.5) / p.wheel_radius
    best = 0.0
    ratios = p.gear_ratios
    if gear is not None and 1 <= gear <= len(ratios):
        ratios = (ratios[gear - 1],)
    for g in ratios:
        ratio = g * p.final_drive
        rpm = max(omega * ratio * 30.0 / math.pi, p.rpm_launch if g == p.gear_ratios[0] else 0.0)
        if rpm >= p.rpm_redline:
            continue
        torque = _interp(rpm, p.torque_curve_rpm, p.torque_curve_nm)
        best = max(best, torque * ratio * p.driveline_efficiency / p.wheel_radius / p.mass)
    traction = p.peak_long_fraction * p.mu * GRAVITY * p.lf / p.wheelbase
    return max(min(best, traction), 0.5)


def _interp(x: float, xs: tuple[float, ...], ys: tuple[float, ...]) -> float:
    if x <= xs[0]:
        return ys[0]
    for x0, x1, y0, y1 in zip(xs, xs[1:], ys, ys[1:], strict=False):
        if x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return ys[-1]


# ------------------------------------------------------------------------------------------ the scene
@dataclass(frozen=True, slots=True)
class Obstacle:
    """Another vehicle in the track frame: ``ds`` [m] arc length from the ego (+ ahead), ``e`` [m] lateral
    offset from the axis, ``gap`` [m] body-to-body, ``v_s`` / ``v_e`` [m/s] its velocity along / across the
    track (world, not relative)."""

    ds: float
    e: float
    gap: float
    v_s: float
    v_e: float
    length: float = 4.5
    width: float = 1.8
    """Its body [m] (``TorcsSensors.nearby_size``; 4.5 x 1.8 m, :data:`OTHER_LENGTH_M` x :data:`OTHER_WIDTH_M`,
    when the sensors give none)."""

    @property
    def extra_half_length(self) -> float:
        """Half its length beyond the default body's [m]: added to sums of half lengths made for that body."""
        return 0.5 * (self.length - OTHER_LENGTH_M)

    @property
    def extra_half_width(self) -> float:
        """Half its width beyond the default body's [m]: added to sums of half widths made for that body."""
        return 0.5 * (self.width - OTHER_WIDTH_M)


OTHER_LENGTH_M, OTHER_WIDTH_M = 4.5, 1.8  # the body assumed for a vehicle whose size the sensors do not give [m]


@dataclass(frozen=True, slots=True)
class EgoState:
    """The ego in the track frame: s, e [m], psi [rad] (heading relative to the track, + left), v_s, v_e
    [m/s], speed [m/s], kappa [1/m] (the track's curvature at s)."""

    s: float
    e: float
    psi: float
    v_s: float
    v_e: float
    speed: float
    kappa: float


def sensors_usable(sensors: TorcsSensors) -> bool:
    """Whether the readings the safety layer needs (arc length, trackPos, angle, speeds) are finite."""
    return math.isfinite(float(sensors.track_s_m) + float(sensors.track_pos) + float(sensors.angle)
                         + float(sensors.speed_x) + float(sensors.speed_y))


def road_friction(sensors: TorcsSensors) -> tuple[float, float]:
    """(lowest road mu ahead, road mu under the car) [-] from the friction-ahead sensor (cosim.road); (1, 1),
    dry, when it is not measured or reads nothing finite."""
    got = sensors.readings.get("friction_ahead")
    mus = [float(m) for m in got] if got is not None else []
    if not mus or not all(math.isfinite(m) for m in mus):
        return 1.0, 1.0
    return min(mus), mus[0]


FALLBACK_ACCEL = -0.3
"""The command [-] a controller on this layer applies when its inputs are unusable: brake gently, steer 0."""


def ego_state(sensors: TorcsSensors, track: Track) -> EgoState:
    """The ego's track-frame state from its sensors (``track_s_m``, ``track_pos``, ``angle``, speeds)."""
    e = float(sensors.track_pos) * 0.5 * track.width_at(float(sensors.track_s_m))  # trackPos is local
    psi = -float(sensors.angle)
    vx, vy = float(sensors.speed_x) * KMH_TO_MPS, float(sensors.speed_y) * KMH_TO_MPS
    c, s = math.cos(psi), math.sin(psi)
    return EgoState(float(sensors.track_s_m), e, psi, vx * c - vy * s, vx * s + vy * c, math.hypot(vx, vy),
                    track.curvature_at(float(sensors.track_s_m)))


def obstacles(sensors: TorcsSensors, track: Track, ego: EgoState) -> list[Obstacle]:
    """Every vehicle of ``sensors.nearby`` (with ``nearby_velocity``) projected onto the track frame."""
    if not sensors.nearby:
        return []
    x0, y0, h0 = track.pose_at(ego.s, ego.e)
    yaw = h0 + ego.psi
    c, s = math.cos(yaw), math.sin(yaw)
    vx_e = float(sensors.speed_x) * KMH_TO_MPS
    vy_e = float(sensors.speed_y) * KMH_TO_MPS
    vel = sensors.nearby_velocity or ((0.0, 0.0),) * len(sensors.nearby)
    sizes = sensors.nearby_size or ((OTHER_LENGTH_M, OTHER_WIDTH_M),) * len(sensors.nearby)
    out = []
    for (bx, by, gap), (rvx, rvy), (length, width) in zip(sensors.nearby, vel, sizes, strict=False):
        if not math.isfinite(bx + by + gap + rvx + rvy):
            continue  # a broken reading is no vehicle (the caller flags invalid input)
        px, py = x0 + bx * c - by * s, y0 + bx * s + by * c
        along = bx * math.cos(ego.psi) - by * math.sin(ego.psi)
        p = track.project(px, py, 0.0, s_hint=(ego.s + along) % track.length)
        h = p.heading_error  # track heading at the obstacle (yaw 0 was passed)
        ax, ay = rvx + vx_e, rvy + vy_e  # its velocity in the ego's body frame
        wx, wy = ax * c - ay * s, ax * s + ay * c
        out.append(Obstacle(track.delta_s(ego.s, p.s), p.e, float(gap),
                            wx * math.cos(h) + wy * math.sin(h), -wx * math.sin(h) + wy * math.cos(h),
                            float(length), float(width)))
    return out


def in_path(ob: Obstacle, ego: EgoState, half_widths: float, lat_margin: float, horizon_s: float,
            e_ref: float | None = None) -> bool:
    """Whether the vehicle overlaps the ego's lateral band now or within ``horizon_s`` [s] (both move
    sideways at their present rates, the ego's rate counted only toward the vehicle, and, when the ego is
    moving toward its lateral reference ``e_ref`` [m] (a lane change), only as far as that reference)."""
    reach = half_widths + ob.extra_half_width + lat_margin  # half_widths: the ego's and a default body's
    for t in (0.0, 0.5 * horizon_s, horizon_s):
        e_o = ob.e + ob.v_e * t
        toward = ego.v_e * t if (ego.v_e > 0.0) == (e_o > ego.e) else 0.0
        if e_ref is not None and (e_ref - ego.e) * toward > 0.0:  # heading for the reference: it stops there
            toward = math.copysign(min(abs(toward), abs(e_ref - ego.e)), toward)
        if abs(e_o - (ego.e + toward)) < reach:
            return True
    return False


# ------------------------------------------------------------------------------------------ lane choice
@dataclass(frozen=True)
class LaneChoiceParams:
    """MOBIL-style lane choice (Kesting, Treiber, Helbing 2007): change when the ego's IDM acceleration in
    the target gains ``gain_mps2`` [m/s^2] (``home_gain_mps2`` to return home, usually <= 0: a bias), the new
    follower need not brake harder than ``b_safe_mps2`` [m/s^2], nobody is beside the ego there
    (``long_margin_m`` [m]), and ``hold_s`` [s] passed since the last change."""

    gain_mps2: float = 0.3
    home_gain_mps2: float = -0.05
    b_safe_mps2: float = 2.0
    long_margin_m: float = 3.0
    hold_s: float = 3.0


class LaneChooser:
    """Chooses the lateral reference ``e_ref`` [m] among ``home`` (the axis, or the start lane) and the lane
    centres next to the current reference, from the vehicles in the track frame (see LaneChoiceParams).

    The IDM used to score a lane is passed in as ``accel(gap, closing)`` (None gap = free road) so the caller's
    parameters and speed profile apply. Per call, one step of ``dt`` [s]."""

    def __init__(self, home: float, lane_centres: list[float], half_widths: float, half_lengths: float,
                 lat_margin: float, params: LaneChoiceParams, dt: float) -> None:
        self.home, self.centres = home, sorted(lane_centres)
        self.half_widths, self.half_lengths, self.lat_margin = half_widths, half_lengths, lat_margin
        self.params, self.dt = params, dt
        self.e_ref = home
        self._since = math.inf

    def reset(self) -> None:
        self.e_ref = self.home
        self._since = math.inf

    def _options(self) -> list[float]:
        pts = sorted({*self.centres, self.home})
        i = min(range(len(pts)), key=lambda k: abs(pts[k] - self.e_ref))
        return [pts[j] for j in (i - 1, i + 1) if 0 <= j < len(pts)]

    def _lane_accel(self, e_c: float, ego: EgoState, obs: list[Obstacle], accel: Any) -> float:
        """The ego's IDM acceleration behind the vehicles ahead in the lane centred at ``e_c``."""
        a = accel(None, 0.0)
        for ob in obs:
            if ob.ds > 0.0 and abs(ob.e - e_c) < self.half_widths + ob.extra_half_width + self.lat_margin:
                a = min(a, accel(max(ob.gap, 0.0), ego.v_s - ob.v_s))
        return float(a)

    def _safe_to_move(self, e_c: float, ego: EgoState, obs: list[Obstacle], idm_follower: Any) -> bool:
        """Nobody beside the ego in the band it sweeps to ``e_c``; the new follower need not brake hard."""
        lo, hi = min(e_c, ego.e), max(e_c, ego.e)
        for ob in obs:
            hw = self.half_widths + ob.extra_half_width  # the ego's and this body's half widths
            reach = hw + self.lat_margin
            if not (lo - reach < ob.e < hi + reach) or abs(ob.e - ego.e) < hw:
                continue  # outside the swept band, or in the ego's own lane (the envelope's business)
            if abs(ob.ds) < self.half_lengths + ob.extra_half_length + self.params.long_margin_m:
                return False
            if ob.ds < 0.0 and abs(ob.e - e_c) < reach and idm_follower(ob, max(ob.gap, 0.0)) < -self.params.b_safe_mps2:
                return False
        return True

    def update(self, ego: EgoState, obs: list[Obstacle], accel: Any, idm_follower: Any) -> float:
        """One decision step; returns the lateral reference e_ref [m].

        ``accel(gap, closing)``: the ego's IDM acceleration behind a vehicle (gap None = free road);
        ``idm_follower(obstacle, gap)``: a follower's IDM acceleration behind the ego."""
        self._since += self.dt
        if self._since < self.params.hold_s:
            return self.e_ref
        a_here = self._lane_accel(self.e_ref, ego, obs, accel)
        best, best_gain = None, 0.0
        for e_c in self._options():
            need = self.params.home_gain_mps2 if e_c == self.home else self.params.gain_mps2
            gain = self._lane_accel(e_c, ego, obs, accel) - a_here
            if gain > need and (best is None or gain > best_gain) and self._safe_to_move(e_c, ego, obs, idm_follower):
                best, best_gain = e_c, gain
        if best is not None:
            self.e_ref, self._since = best, 0.0
        return self.e_ref
