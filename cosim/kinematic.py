"""The kinematic bicycle: a second, simpler ego model (``ego.model = "kinematic_bicycle"`` in a scenario).

No tyres: the wheels never slip, so a car that corners too fast does not slide (what the default
single-track model of :mod:`cosim.dynamics` adds). At the centre of gravity (Rajamani, *Vehicle Dynamics
and Control*, 2nd ed., section 2.2; Kong et al. 2015), with road-wheel angle delta, wheelbase L, rear
axle distance l_r = L - l_f:

    beta = atan(l_r / L * tan(delta))        slip angle of the centre of gravity [rad]
    x' = v cos(psi + beta),  y' = v sin(psi + beta),  psi' = v sin(beta) / l_r,  v' = a

``delta`` follows ``steer_cmd * max_steer`` at most ``max_steer_rate``; ``a`` is ``accel_cmd *
KINEMATIC_MAX_ACCEL`` for throttle and ``accel_cmd * min(max_brake_decel, mu g)`` for braking; ``v >= 0``.
Semi-implicit Euler in substeps of at most 25 ms, as the single-track model. Outputs the same
:class:`~cosim.dynamics.VehicleState` (wheels rolling at ``v / r``, the gear the gearbox would pick).
"""

from __future__ import annotations

import math

from cosim.dynamics import _MAX_SUBSTEP, GRAVITY, VehicleParams, VehicleState, gear_for

KINEMATIC_MAX_ACCEL = 3.0  # acceleration at full throttle [m/s^2] (about the default car's in 2nd gear)


def kinematic_step(params: VehicleParams, state: VehicleState, steer_cmd: float, accel_cmd: float,
                   dt: float) -> VehicleState:
    """Advance the kinematic bicycle by ``dt`` [s]; commands in [-1, 1] (clipped; NaN / inf count as 0)."""
    if not 0.0 < dt < 1e6:
        raise ValueError(f"dt must be > 0 and finite, got {dt}")
    steer = min(max(steer_cmd, -1.0), 1.0) if math.isfinite(steer_cmd) else 0.0
    accel = min(max(accel_cmd, -1.0), 1.0) if math.isfinite(accel_cmd) else 0.0
    wb, lr = params.wheelbase, params.wheelbase - params.lf
    a = accel * KINEMATIC_MAX_ACCEL if accel >= 0.0 else accel * min(params.max_brake_decel, params.mu * GRAVITY)
    n = max(1, math.ceil(dt / _MAX_SUBSTEP - 1e-9))
    h = dt / n
    x, y, yaw, delta = state.x, state.y, state.yaw, state.steer_angle
    v = math.hypot(state.vx, state.vy)
    target, max_d = steer * params.max_steer, params.max_steer_rate * h
    beta = 0.0
    for _ in range(n):
        delta += min(max(target - delta, -max_d), max_d)
        v = max(0.0, v + a * h)
        beta = math.atan(lr / wb * math.tan(delta))
        x += h * v * math.cos(yaw + beta)
        y += h * v * math.sin(yaw + beta)
        yaw += h * v * math.sin(beta) / lr
    omega = v / params.wheel_radius
    gear, rpm = gear_for(params, omega)
    return VehicleState(
        x=x, y=y, yaw=math.remainder(yaw, 2.0 * math.pi), vx=v * math.cos(beta), vy=v * math.sin(beta),
        yaw_rate=v * math.sin(beta) / lr, gear=gear, rpm=rpm, wheel_spin=(omega, omega, omega, omega),
        steer_angle=delta,
    )
