"""Ego vehicle dynamics: a single-track (bicycle) model with brush tyres, a friction limit and a drivetrain.

TORCS simulates tyres, so a car that corners too fast slides; a kinematic model never does. This module
integrates, in plain Python floats (it runs in the co-simulation hot loop):

* **Chassis** - planar single-track model in the body frame (x forward, y left), states ``vx``, ``vy``,
  ``yaw_rate``; static axle loads (no load transfer, no aero downforce).
* **Tyres** - lateral force per axle from the slip angle through the **Fiala brush model**
  (cubic in ``tan(alpha)``, saturating at the available friction), combined with the longitudinal force
  by a **friction circle** per axle: the longitudinal force is granted first (at most
  ``peak_long_fraction * mu * Fz``), the lateral force gets ``sqrt((mu Fz)^2 - Fx^2)``.
* **Drivetrain** - torque curve, automatic 6-speed gearbox, final drive, rear-wheel drive. While the
  drive force fits the traction limit the rear wheels roll with a small linear slip ratio; above it the
  rear axle spins up (its inertia includes the engine's reflected through the gearing) and the tyre
  transmits the friction-limited force, so ``wheel_spin`` of the rear wheels exceeds ``vx / r``.
  A slipping clutch holds the engine at ``rpm_launch`` (scaled by throttle) when pulling away.
* **Brakes** - ABS-like: each axle's brake force is capped at ``peak_long_fraction * mu * Fz``, wheels
  never lock (a little lateral grip remains while braking at the limit). No reverse: ``vx`` is clamped at 0.
* **Low speed** - below a speed of ``_V_KIN`` the lateral states follow the **kinematic bicycle** model
  exactly (nothing divides by a small speed, a standing car stays still); between ``_V_KIN`` and ``_V_DYN``
  the dynamic and kinematic lateral states are blended linearly in speed. Slip angles use
  ``max(vx, _V_KIN)``. Because ``vx`` never goes negative, a car that spins round by more than about
  90 deg loses its backward velocity component (a documented simplification).
* **Integration** - fixed substeps of at most ``_MAX_SUBSTEP`` (semi-implicit Euler: velocities first,
  then the pose with the new velocities). The substep keeps the explicit tyre dynamics stable above
  ``_V_KIN`` for the default tyres.

Conventions: world frame x/y [m], yaw [rad] math convention (0 = +x, counter-clockwise positive, wrapped
to [-pi, pi]); steering command +1 = full LEFT (TORCS), road-wheel angle = ``steer_cmd * max_steer``.
"""

from __future__ import annotations

import math
from array import array
from bisect import bisect_right
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from cosim.checks import check_numbers
from cosim.records import constructor

try:  # the compiled single-track step (cosim/_step.c, built by pip install); the Python one otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

GRAVITY = 9.81  # [m/s^2]
_RPM_PER_RAD_S = 30.0 / math.pi  # [1/min per rad/s]
_V_KIN = 2.0  # [m/s] at or below: purely kinematic lateral motion
_V_DYN = 5.0  # [m/s] at or above: purely dynamic (tyre force) lateral motion
_MAX_SUBSTEP = 0.025  # [s] largest integration substep
_SPIN_EPS = 0.05  # [rad/s] rear axle speed above the grip limit that counts as spinning
_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True, slots=True)
class VehicleParams:
    """Parameters of a generic rear-wheel-drive mid-size sedan (about 1500 kg, 150 kW).

    Axle cornering stiffnesses give a mildly understeering car (gradient about 0.7 deg/g); the peak slip
    angle of the brush tyre is ``atan(3 mu Fz / C)``, about 10 deg front and 8 deg rear at mu = 1.
    """

    mass: float = 1500.0
    """Vehicle mass [kg]."""
    yaw_inertia: float = 2500.0
    """Moment of inertia about the vertical axis through the centre of gravity [kg m^2]."""
    length: float = 4.5
    """Body length, bumper to bumper [m]."""
    width: float = 1.8
    """Body width [m]."""
    wheelbase: float = 2.6
    """Distance front axle to rear axle [m]."""
    lf: float = 1.2
    """Distance centre of gravity to front axle [m] (rear: ``wheelbase - lf``)."""
    front_overhang: float = 0.95
    """Distance front axle to front bumper [m]."""
    track_width: float = 1.55
    """Lateral distance between left and right wheels [m] (only used for per-wheel spin speeds)."""
    wheel_radius: float = 0.32
    """Rolling radius of all four wheels [m]."""
    cornering_stiffness_front: float = 140000.0
    """Front axle (both tyres) cornering stiffness [N/rad]."""
    cornering_stiffness_rear: float = 150000.0
    """Rear axle (both tyres) cornering stiffness [N/rad]."""
    long_slip_stiffness: float = 15.0
    """Longitudinal slip stiffness per unit axle load [N/N per unit slip ratio] (only sets wheel speeds)."""
    mu: float = 1.0
    """Tyre-road friction coefficient [-]."""
    peak_long_fraction: float = 0.95
    """Share of the friction ``mu * Fz`` an axle can use longitudinally (ABS / traction peak) [-]."""
    max_steer: float = 0.366
    """Road-wheel angle at full steering command [rad] (TORCS steerLock)."""
    max_steer_rate: float = 4.0
    """Steering actuator rate limit [rad/s] (0 -> full lock in under 0.1 s)."""
    torque_curve_rpm: tuple[float, ...] = (1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0, 7000.0)
    """Engine speeds of the full-throttle torque curve [1/min], strictly increasing."""
    torque_curve_nm: tuple[float, ...] = (190.0, 240.0, 265.0, 280.0, 275.0, 245.0, 205.0)
    """Full-throttle engine torque at ``torque_curve_rpm`` [N m] (peak power about 154 kW at 6000/min)."""
    engine_brake_torque: float = 30.0
    """Engine drag torque with the throttle closed and the clutch engaged [N m]."""
    engine_inertia: float = 0.2
    """Engine rotating inertia [kg m^2] (reflected to the rear axle when the wheels spin)."""
    wheel_inertia: float = 1.2
    """Rotating inertia of one wheel [kg m^2]."""
    gear_ratios: tuple[float, ...] = (3.6, 2.2, 1.5, 1.15, 0.92, 0.75)
    """Gearbox ratios, first to top gear [-], strictly decreasing."""
    final_drive: float = 3.7
    """Differential (final drive) ratio [-]."""
    driveline_efficiency: float = 0.9
    """Engine-to-wheel torque efficiency [-]."""
    rpm_idle: float = 1000.0
    """Idle engine speed, lowest reported rpm [1/min]."""
    rpm_launch: float = 3000.0
    """Engine speed held by the slipping clutch at full throttle when pulling away [1/min]."""
    rpm_shift_down: float = 2500.0
    """Automatic gearbox shifts down below this engine speed [1/min]."""
    rpm_shift_up: float = 6000.0
    """Automatic gearbox shifts up above this engine speed [1/min]."""
    rpm_redline: float = 7000.0
    """Rev limiter: no engine torque at or above this speed; highest reported rpm [1/min]."""
    max_brake_decel: float = GRAVITY
    """Brake system capacity as a deceleration at full brake [m/s^2] (further limited by friction)."""
    brake_bias_front: float = 0.55
    """Share of the brake force demanded at the front axle [-]."""
    drag_coefficient: float = 0.30
    """Aerodynamic drag coefficient [-]."""
    frontal_area: float = 2.2
    """Frontal area [m^2]."""
    air_density: float = 1.2
    """Air density [kg/m^3]."""
    rolling_resistance: float = 0.012
    """Rolling resistance coefficient [-] (force = coefficient * m * g while moving)."""

    def __post_init__(self) -> None:
        check_numbers(self, (
            "mass", "yaw_inertia", "length", "width", "wheelbase", "lf", "track_width", "wheel_radius",
            "cornering_stiffness_front", "cornering_stiffness_rear", "long_slip_stiffness", "mu",
            "max_steer", "max_steer_rate", "engine_inertia", "wheel_inertia", "final_drive",
            "driveline_efficiency", "rpm_idle", "max_brake_decel", "peak_long_fraction",
        ), 0.0, lo_open=True)
        check_numbers(self, ("front_overhang", "engine_brake_torque", "drag_coefficient", "frontal_area",
                             "air_density", "rolling_resistance", "brake_bias_front"), 0.0)
        check_numbers(self, ("rpm_launch", "rpm_shift_down", "rpm_shift_up", "rpm_redline"))
        _check("lf", self.lf < self.wheelbase, "must be < wheelbase")
        _check("front_overhang", self.lf + self.front_overhang <= self.length, "lf + front_overhang must be <= length")
        _check("max_steer", self.max_steer < 1.5, "must be < 1.5 rad")
        _check("peak_long_fraction", self.peak_long_fraction <= 1.0, "must be <= 1")
        _check("driveline_efficiency", self.driveline_efficiency <= 1.0, "must be <= 1")
        _check("brake_bias_front", self.brake_bias_front <= 1.0, "must be <= 1")
        rpm, nm = self.torque_curve_rpm, self.torque_curve_nm
        _check("torque_curve_rpm", len(rpm) >= 2 and all(b > a for a, b in zip(rpm, rpm[1:], strict=False)),
               "needs >= 2 strictly increasing values")
        _check("torque_curve_nm", len(nm) == len(rpm) and all(t >= 0.0 for t in nm),
               "needs one torque >= 0 per torque_curve_rpm entry")
        _check("rpm_launch", self.rpm_idle <= self.rpm_launch < self.rpm_redline, "must be in [rpm_idle, rpm_redline)")
        _check("rpm_shift_down", self.rpm_idle < self.rpm_shift_down < self.rpm_shift_up,
               "must be in (rpm_idle, rpm_shift_up)")
        _check("rpm_shift_up", self.rpm_shift_up <= self.rpm_redline, "must be <= rpm_redline")
        g = self.gear_ratios
        _check("gear_ratios", len(g) >= 1 and all(r > 0.0 for r in g)
               and all(b < a for a, b in zip(g, g[1:], strict=False)), "must be positive and strictly decreasing")
        _check("gear_ratios", all(self.rpm_shift_up * b / a > self.rpm_shift_down for a, b in zip(g, g[1:], strict=False)),
               "steps too large: an upshift would drop below rpm_shift_down (gearbox would hunt)")

    @property
    def lr(self) -> float:
        """Distance centre of gravity to rear axle [m]."""
        return self.wheelbase - self.lf


def _check(name: str, ok: bool, msg: str) -> None:
    if not ok:
        raise ValueError(f"VehicleParams.{name} {msg}")


@dataclass(frozen=True, slots=True)
class VehicleState:
    """Ego vehicle state after a step."""

    x: float
    """Centre of gravity, world frame [m]."""
    y: float
    """Centre of gravity, world frame [m]."""
    yaw: float
    """Heading [rad], 0 = +x, counter-clockwise positive, in [-pi, pi]."""
    vx: float = 0.0
    """Body longitudinal velocity [m/s], >= 0."""
    vy: float = 0.0
    """Body lateral velocity [m/s], + = left."""
    yaw_rate: float = 0.0
    """Yaw rate [rad/s], + = counter-clockwise (turning left)."""
    gear: int = 1
    """Engaged gear, 1 .. len(gear_ratios)."""
    rpm: float = 1000.0
    """Engine speed [1/min]."""
    wheel_spin: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    """Wheel angular speeds [rad/s], TORCS order front-left, front-right, rear-left, rear-right."""
    steer_angle: float = 0.0
    """Actual road-wheel steering angle [rad], + = left."""

    @property
    def speed(self) -> float:
        """Speed of the centre of gravity [m/s]."""
        return math.hypot(self.vx, self.vy)

    def front_bumper(self, params: VehicleParams) -> tuple[float, float]:
        """World position of the middle of the front bumper [m] (what SUMO calls the vehicle position)."""
        d = params.lf + params.front_overhang
        return self.x + d * math.cos(self.yaw), self.y + d * math.sin(self.yaw)


_new_state = constructor(VehicleState)


def initial_state(params: VehicleParams, x: float, y: float, yaw: float, speed: float = 0.0) -> VehicleState:
    """State driving straight at ``speed`` [m/s] with wheels rolling, the gear the gearbox would pick."""
    if not (math.isfinite(speed) and speed >= 0.0):
        raise ValueError(f"speed must be finite and >= 0, got {speed}")
    omega = speed / params.wheel_radius
    gear, rpm = gear_for(params, omega)
    return VehicleState(x=float(x), y=float(y), yaw=math.remainder(float(yaw), _TWO_PI), vx=float(speed),
                        gear=gear, rpm=rpm, wheel_spin=(omega, omega, omega, omega))


def gear_for(params: VehicleParams, omega: float) -> tuple[int, float]:
    """(gear, engine rpm) the automatic gearbox picks at rear-wheel speed ``omega`` [rad/s]: the lowest gear
    below the up-shift speed; rpm held within [idle, redline]."""
    gear = len(params.gear_ratios)
    for i, ratio in enumerate(params.gear_ratios):
        if omega * ratio * params.final_drive * _RPM_PER_RAD_S <= params.rpm_shift_up:
            gear = i + 1
            break
    rpm = omega * params.gear_ratios[gear - 1] * params.final_drive * _RPM_PER_RAD_S
    return gear, min(max(rpm, params.rpm_idle), params.rpm_redline)


def _fiala(stiffness: float, tan_alpha: float, fmax: float) -> float:
    """Fiala brush tyre lateral force [N] for ``tan(slip angle)``, saturating at ``fmax`` [N]."""
    z = stiffness * tan_alpha
    if z >= 3.0 * fmax:
        return fmax
    if z <= -3.0 * fmax:
        return -fmax
    return z - z * abs(z) / (3.0 * fmax) + z * z * z / (27.0 * fmax * fmax)


def _packed(params: VehicleParams) -> bytes:
    """``params`` as the compiled step reads them (cosim/_step.c): the scalars, then each curve with its length."""
    got = _PACKED.get(id(params))
    if got is not None and got[0] is params:
        return got[1]
    p = params
    scalars = (p.mass, p.yaw_inertia, p.wheelbase, p.lf, p.track_width, p.wheel_radius,
               p.cornering_stiffness_front, p.cornering_stiffness_rear, p.long_slip_stiffness, p.mu,
               p.peak_long_fraction, p.max_steer, p.max_steer_rate, p.engine_brake_torque, p.engine_inertia,
               p.wheel_inertia, p.final_drive, p.driveline_efficiency, p.rpm_idle, p.rpm_launch, p.rpm_shift_down,
               p.rpm_shift_up, p.rpm_redline, p.max_brake_decel, p.brake_bias_front, p.drag_coefficient,
               p.frontal_area, p.air_density, p.rolling_resistance)
    values = (*scalars, len(p.torque_curve_rpm), *p.torque_curve_rpm, *p.torque_curve_nm, len(p.gear_ratios),
              *p.gear_ratios)
    packed = array("d", (float(v) for v in values)).tobytes()
    if len(_PACKED) >= 64:
        _PACKED.clear()
    _PACKED[id(params)] = (params, packed)
    return packed


_PACKED: dict[int, tuple[VehicleParams, bytes]] = {}


def step(params: VehicleParams, state: VehicleState, steer_cmd: float, accel_cmd: float, dt: float) -> VehicleState:
    """Advance the vehicle by ``dt`` [s].

    ``steer_cmd`` in [-1, 1], +1 = full left; ``accel_cmd`` in [-1, 1], > 0 throttle fraction, < 0 brake
    fraction. Out-of-range commands are clipped; NaN / inf commands count as 0.

    Runs the compiled port (cosim/_step.c, bit-identical) when it is built, else :func:`_step_py`.
    """
    if not 0.0 < dt < 1e6:
        raise ValueError(f"dt must be > 0 and finite, got {dt}")
    if _step is not None:
        w = state.wheel_spin
        out = _step.single_track(_packed(params), state.x, state.y, state.yaw, state.vx, state.vy, state.yaw_rate,
                                 int(state.gear), w[0], w[1], w[2], w[3], state.steer_angle, steer_cmd, accel_cmd, dt)
        if out is not None:  # None: a non-finite value, which the Python version handles
            return _new_state(*out)
    return _step_py(params, state, steer_cmd, accel_cmd, dt)


def _step_py(params: VehicleParams, state: VehicleState, steer_cmd: float, accel_cmd: float,
             dt: float) -> VehicleState:
    """:func:`step` in plain Python floats: the reference of the compiled port and its fallback."""
    if not 0.0 < dt < 1e6:
        raise ValueError(f"dt must be > 0 and finite, got {dt}")
    if not -1e300 < steer_cmd < 1e300:  # NaN, +-inf
        steer_cmd = 0.0
    if not -1e300 < accel_cmd < 1e300:
        accel_cmd = 0.0
    steer_cmd = 1.0 if steer_cmd > 1.0 else (-1.0 if steer_cmd < -1.0 else float(steer_cmd))
    accel_cmd = 1.0 if accel_cmd > 1.0 else (-1.0 if accel_cmd < -1.0 else float(accel_cmd))
    p = params
    n = int(dt / _MAX_SUBSTEP - 1e-9) + 1
    h = dt / n

    # --- per-call constants -------------------------------------------------------------------------
    m = p.mass
    iz = p.yaw_inertia
    wb = p.wheelbase
    lf = p.lf
    lr = wb - lf
    rw = p.wheel_radius
    half_track = 0.5 * p.track_width
    fz_f = m * GRAVITY * lr / wb
    fz_r = m * GRAVITY * lf / wb
    fmax_f = p.mu * fz_f
    fmax_r = p.mu * fz_r
    flong_f = p.peak_long_fraction * fmax_f
    flong_r = p.peak_long_fraction * fmax_r
    cf = p.cornering_stiffness_front
    cr = p.cornering_stiffness_rear
    cxf = p.long_slip_stiffness * fz_f
    cxr = p.long_slip_stiffness * fz_r
    kappa_peak_r = flong_r / cxr
    drag_k = 0.5 * p.air_density * p.drag_coefficient * p.frontal_area
    f_roll = p.rolling_resistance * m * GRAVITY
    throttle = accel_cmd if accel_cmd > 0.0 else 0.0
    brake = -accel_cmd if accel_cmd < 0.0 else 0.0
    f_brake = brake * m * p.max_brake_decel
    fb_f = min(f_brake * p.brake_bias_front, flong_f)
    fb_r = min(f_brake * (1.0 - p.brake_bias_front), flong_r)
    delta_target = steer_cmd * p.max_steer
    ddelta = p.max_steer_rate * h
    rpm_idle = p.rpm_idle
    rpm_redline = p.rpm_redline
    rpm_clutch = rpm_idle + throttle * (p.rpm_launch - rpm_idle)
    curve_rpm = p.torque_curve_rpm
    curve_nm = p.torque_curve_nm
    n_curve = len(curve_rpm)
    engine_drag = (1.0 - throttle) * p.engine_brake_torque

    # --- automatic gearbox (once per call) ----------------------------------------------------------
    ratios = p.gear_ratios
    wheel_spin = state.wheel_spin
    omega_r = 0.5 * (wheel_spin[2] + wheel_spin[3])
    gear = min(max(int(state.gear), 1), len(ratios))
    rpm_w = omega_r * ratios[gear - 1] * p.final_drive * _RPM_PER_RAD_S
    if rpm_w > p.rpm_shift_up and gear < len(ratios):
        gear += 1
    elif gear > 1 and rpm_w < p.rpm_shift_down and rpm_w * ratios[gear - 2] / ratios[gear - 1] < p.rpm_shift_up:
        gear -= 1
    ratio = ratios[gear - 1] * p.final_drive
    rpm_per_omega = ratio * _RPM_PER_RAD_S
    force_per_torque = ratio * p.driveline_efficiency / rw
    inertia_r = p.engine_inertia * ratio * ratio + 2.0 * p.wheel_inertia

    x, y, yaw = state.x, state.y, state.yaw
    vx, vy, r = state.vx, state.vy, state.yaw_rate
    delta = state.steer_angle
    fx_f = -fb_f if vx > 0.0 else 0.0
    fy_cap_f = math.sqrt(max(fmax_f * fmax_f - fx_f * fx_f, 1e-6 * fmax_f * fmax_f))
    rpm_e = rpm_idle
    sd = math.sin(delta)
    cd = math.cos(delta)
    td = sd / cd

    for _ in range(n):
        # steering actuator (rate limit)
        if delta != delta_target:
            if delta_target > delta + ddelta:
                delta += ddelta
            elif delta_target < delta - ddelta:
                delta -= ddelta
            else:
                delta = delta_target
            sd = math.sin(delta)
            cd = math.cos(delta)
            td = sd / cd

        # engine: clutch slips below rpm_clutch; rev limiter at the redline
        rpm_w = omega_r * rpm_per_omega
        rpm_e = rpm_w if rpm_w > rpm_clutch else rpm_clutch
        if rpm_e >= rpm_redline:
            torque = 0.0
        else:
            i = bisect_right(curve_rpm, rpm_e)
            if i <= 0:
                t_full = curve_nm[0]
            elif i >= n_curve:
                t_full = curve_nm[-1]
            else:
                r0 = curve_rpm[i - 1]
                t0 = curve_nm[i - 1]
                t_full = t0 + (curve_nm[i] - t0) * (rpm_e - r0) / (curve_rpm[i] - r0)
            torque = throttle * t_full
        if rpm_w >= rpm_idle:
            torque -= engine_drag
        f_demand = torque * force_per_torque - fb_r

        # rear axle: rolling with linear slip, or spinning at the traction limit
        v_ground = vx if vx > 0.0 else 0.0
        omega_grip_max = v_ground * (1.0 + kappa_peak_r) / rw
        if f_demand > flong_r or omega_r > omega_grip_max + _SPIN_EPS:
            fx_r = flong_r
            if omega_r < omega_grip_max:
                omega_r = omega_grip_max
            omega_r += h * (f_demand - fx_r) * rw / inertia_r
            if omega_r <= omega_grip_max:
                omega_r = v_ground * (1.0 + fx_r / cxr) / rw
        else:
            fx_r = f_demand if f_demand > -flong_r else -flong_r
            if vx <= 0.0 and fx_r < 0.0:
                fx_r = 0.0
            omega_r = v_ground * (1.0 + fx_r / cxr) / rw
        fy_cap_r = math.sqrt(max(fmax_r * fmax_r - fx_r * fx_r, 1e-6 * fmax_r * fmax_r))

        # lateral tyre forces (brush model) from the slip angles
        vxe = vx if vx > _V_KIN else _V_KIN
        q = vy + lf * r
        num = td * vxe - q
        den = vxe + td * q
        fy_f = _fiala(cf, num / den if den > 1e-3 else (1e6 if num > 0.0 else -1e6), fy_cap_f)
        fy_r = _fiala(cr, (lr * r - vy) / vxe, fy_cap_r)

        # body forces and semi-implicit Euler
        f_res = f_roll + drag_k * vx * vx if vx > 0.0 else 0.0
        fy_front_body = fx_f * sd + fy_f * cd
        # below _V_KIN the lateral forces come from a fictitious slip speed: they must not brake the car
        # (a steered car at rest pulls away); they blend in with the dynamic model up to _V_DYN
        v_now = math.sqrt(vx * vx + vy * vy)
        w_tyre = 0.0 if v_now <= _V_KIN else (1.0 if v_now >= _V_DYN else (v_now - _V_KIN) / (_V_DYN - _V_KIN))
        ax = (fx_f * cd - w_tyre * fy_f * sd + fx_r - f_res) / m + vy * r
        ay = (fy_front_body + fy_r) / m - vx * r
        r_dyn = r + h * (lf * fy_front_body - lr * fy_r) / iz
        vy_dyn = vy + h * ay
        vx += h * ax
        if vx < 0.0:
            vx = 0.0
        s2 = vx * vx + vy_dyn * vy_dyn
        if s2 >= _V_DYN * _V_DYN:
            vy = vy_dyn
            r = r_dyn
        else:
            r_kin = vx * td / wb
            vy_kin = lr * r_kin
            if s2 <= _V_KIN * _V_KIN:
                vy = vy_kin
                r = r_kin
            else:
                w = (math.sqrt(s2) - _V_KIN) / (_V_DYN - _V_KIN)
                vy = w * vy_dyn + (1.0 - w) * vy_kin
                r = w * r_dyn + (1.0 - w) * r_kin
        cy = math.cos(yaw)
        sy = math.sin(yaw)
        x += h * (vx * cy - vy * sy)
        y += h * (vx * sy + vy * cy)
        yaw += h * r

    # --- outputs --------------------------------------------------------------------------------------
    rpm_w = omega_r * rpm_per_omega
    rpm = rpm_w if rpm_w > rpm_clutch else rpm_clutch
    if rpm > rpm_redline:
        rpm = rpm_redline
    spin_f = 1.0 + fx_f / cxf
    d_omega = r * half_track / rw
    omega_f = vx * spin_f / rw
    return VehicleState(
        x=x, y=y, yaw=math.remainder(yaw, _TWO_PI), vx=vx, vy=vy, yaw_rate=r, gear=gear, rpm=rpm,
        wheel_spin=(omega_f - d_omega * spin_f, omega_f + d_omega * spin_f, omega_r - d_omega, omega_r + d_omega),
        steer_angle=delta,
    )


# ------------------------------------------------------------------------------------------------ the models
class VehicleModel(Protocol):
    """An ego vehicle model the world integrates (chosen by a scenario's ``ego.model``).

    Both functions take the shared :class:`VehicleParams` (each model reads the fields it uses) and give a
    :class:`VehicleState`, so every sensor (speeds, rpm, gear, wheel spin) reads the same fields.
    """

    @property
    def name(self) -> str: ...

    def initial_state(self, params: VehicleParams, x: float, y: float, yaw: float,
                      speed: float = 0.0) -> VehicleState: ...

    def step(self, params: VehicleParams, state: VehicleState, steer_cmd: float, accel_cmd: float,
             dt: float) -> VehicleState: ...


@dataclass(frozen=True)
class _Model:
    name: str
    initial_state: Callable[..., VehicleState]
    step: Callable[[VehicleParams, VehicleState, float, float, float], VehicleState]


SINGLE_TRACK: VehicleModel = _Model("single_track", initial_state, step)
"""The default: this module's single-track model with Fiala tyres, friction circle and drivetrain."""


def _kinematic() -> VehicleModel:
    from cosim.kinematic import kinematic_step

    return _Model("kinematic_bicycle", initial_state, kinematic_step)


def vehicle_model(name: str) -> VehicleModel:
    """The model of a scenario's ``ego.model``: ``single_track`` (default) or ``kinematic_bicycle``."""
    if name == "single_track":
        return SINGLE_TRACK
    if name == "kinematic_bicycle":
        return _kinematic()
    raise ValueError(f"unknown vehicle model {name!r} (known: {', '.join(VEHICLE_MODELS)})")


VEHICLE_MODELS: tuple[str, ...] = ("single_track", "kinematic_bicycle")
