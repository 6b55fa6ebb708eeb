"""Artificial potential field (APF) collision avoidance: the repulsive force turned into (delta_f, tau_f).

Paper, "Artificial potential field" subsection, repulsive force of the obstacles ``i`` around the ego::

    F_rep_x = -sum_i cos(theta_i) / d_i**eta        [1/m**eta]
    F_rep_y = -sum_i sin(theta_i) / d_i**eta        [1/m**eta]

with ``theta_i`` [rad] the bearing of obstacle ``i`` in the ego frame, ``d_i`` [m] its distance and ``eta`` [-]
the distance exponent (Table 1: eta = 1.5, k_fx = 20, k_fy = 10).

Two forms are implemented:

``paper`` preset (:func:`repulsive_force_paper`)
    The authors' TORCS code (gym_torcs.py of alzmxx/RL_with_Model) over the 36 opponent sectors::

        delta_f = sum_i -k_fx * sin((i+1) * 10 deg) / d_i**eta      steering [-], +left
        tau_f   = sum_i  k_fy * cos((i+1) * 10 deg) / d_i**eta      acceleration [-], <0 brakes

    ``d_i`` [m] is the sector reading (centre-to-centre, 200 m = none). With TORCS's sector convention
    (``cosim.sensors``: sector = floor((180 + yaw - bearing) / 10)) the angle ``phi_i = (i+1)*10 deg`` equals
    ``180 deg - theta`` plus the upper-edge bias of one sector (0..10 deg), so ``sin(phi) ~ sin(theta)`` and
    ``cos(phi) ~ -cos(theta)``: ``delta_f ~ k_fx * F_rep_y`` and ``tau_f ~ k_fy * F_rep_x``. A car straight ahead
    (sector 18, phi = 190 deg) brakes (and steers slightly left, the bias); one on the left (sector 9,
    phi = 100 deg) steers right. Note the paper's gain names: the authors use ``k_fx`` = 20 on *steering* and
    ``k_fy`` = 10 on *acceleration*; we keep those values on those channels. Deviation kept small on purpose:
    readings at or beyond the 200 m sensor range count as "no vehicle", so an empty road gives exactly 0.0
    (the authors' sum gives about 1e-4 there).

``exact`` geometry (:func:`repulsive_force_exact`)
    Per vehicle, with the true bearing ``theta_i = atan2(y_i, x_i)`` (ego body frame, x forward, y left) and
    the body-to-body gap ``d_i``, floored at ``min_distance_m`` so it stays finite; vehicles beyond
    ``cutoff_m`` contribute exactly 0::

        delta_f = k_fx * F_rep_y        (obstacle left  -> F_rep_y < 0 -> steer right)
        tau_f   = k_fy * F_rep_x        (obstacle ahead -> F_rep_x < 0 -> brake)

Guards (both forms): NaN, inf and negative distances are "no reading": ignored and counted in
:attr:`APFResult.n_invalid`; outputs are always finite.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim import kernels
from cosim.checks import check_numbers
from cosim.control import NOTHING_EXTRA, Command
from cosim.sensors import N_SECTORS, SECTOR_DEG, SENSOR_RANGE_M, TorcsSensors

# Sector angles of the authors' sum, phi_i = (i+1)*10 deg, i = 0..35 [rad]; tables computed once.
SECTOR_PHI_RAD: np.ndarray = np.deg2rad((np.arange(N_SECTORS) + 1.0) * SECTOR_DEG)
SIN_PHI: np.ndarray = np.sin(SECTOR_PHI_RAD)
COS_PHI: np.ndarray = np.cos(SECTOR_PHI_RAD)
SIN_PHI.setflags(write=False)
COS_PHI.setflags(write=False)
_SIN_PHI: tuple[float, ...] = tuple(SIN_PHI.tolist())  # Python floats for the per-step loop in apf_paper
_COS_PHI: tuple[float, ...] = tuple(COS_PHI.tolist())


@dataclass(frozen=True)
class APFParams:
    """Repulsive-field constants.

    k_fx [-]: steering gain (authors: 20). k_fy [-]: acceleration gain (authors: 10). eta [-]: distance
    exponent (1.5). sensor_range_m [m]: readings >= this are "no vehicle" (paper preset). cutoff_m [m]: exact
    mode ignores vehicles whose gap exceeds it. min_distance_m [m]: distance floor so 1/d**eta stays finite.
    """

    k_fx: float = 20.0
    k_fy: float = 10.0
    eta: float = 1.5
    sensor_range_m: float = SENSOR_RANGE_M
    cutoff_m: float = 50.0
    min_distance_m: float = 0.5

    def __post_init__(self) -> None:
        check_numbers(self, ("k_fx", "k_fy"))
        check_numbers(self, ("eta", "sensor_range_m", "cutoff_m", "min_distance_m"), 0.0, lo_open=True)

    def max_abs_per_vehicle(self) -> tuple[float, float]:
        """Largest |delta_f|, |tau_f| one vehicle can produce (at the distance floor)."""
        inv = 1.0 / self.min_distance_m**self.eta
        return abs(self.k_fx) * inv, abs(self.k_fy) * inv


PAPER_APF = APFParams()


@dataclass(frozen=True, slots=True)
class APFResult:
    """The APF output: delta_f [-] (steer, +left), tau_f [-] (accel, <0 brakes), vehicles counted, bad readings."""

    delta_f: float
    tau_f: float
    n_vehicles: int
    n_invalid: int

    @property
    def invalid(self) -> bool:
        return self.n_invalid > 0


def apf_paper(opponents: np.ndarray, params: APFParams = PAPER_APF) -> APFResult:
    """The authors' sector sums (``paper`` preset) with counts; see :func:`repulsive_force_paper`.

    A plain-Python loop over the 36 readings (compiled when built): cheaper than numpy on an array this
    small, and the fusion calls it every step.
    """
    d = opponents
    if type(d) is not np.ndarray or d.dtype != np.float64:
        d = np.asarray(opponents, dtype=float)
    if d.size != N_SECTORS:
        raise ValueError(f"opponents must have {N_SECTORS} sectors, got shape {np.shape(opponents)}")
    rng, floor, neg_eta = params.sensor_range_m, params.min_distance_m, -params.eta
    got = kernels.apf_sums(np.ascontiguousarray(d).ravel(), SIN_PHI, COS_PHI, rng, floor, neg_eta)
    if got is not None:  # the same loop compiled (same bits); None: the Python loop below
        s_sum, c_sum, n, n_invalid = got
        if n == 0:
            return APFResult(0.0, 0.0, 0, n_invalid)
        return APFResult(-params.k_fx * s_sum, params.k_fy * c_sum, n, n_invalid)
    n_invalid = n = 0
    s_sum = c_sum = 0.0
    for x, sin_phi, cos_phi in zip(d.ravel().tolist(), _SIN_PHI, _COS_PHI, strict=True):
        if x < rng:  # False for NaN and +inf
            if x >= 0.0:  # a vehicle in range (finite, non-negative)
                inv = (x if x > floor else floor) ** neg_eta
                s_sum += sin_phi * inv
                c_sum += cos_phi * inv
                n += 1
            else:  # negative (or -inf): no reading
                n_invalid += 1
        elif x != x or x == math.inf:  # NaN or +inf: no reading; finite >= range: no vehicle
            n_invalid += 1
    if n == 0:
        return APFResult(0.0, 0.0, 0, n_invalid)
    return APFResult(-params.k_fx * s_sum, params.k_fy * c_sum, n, n_invalid)


def repulsive_force_paper(opponents: np.ndarray, params: APFParams = PAPER_APF) -> tuple[float, float]:
    """Paper preset: ``delta_f = sum_i -k_fx*sin((i+1)*10deg)/d_i**eta``, ``tau_f = sum_i k_fy*cos((i+1)*10deg)/d_i**eta``.

    opponents: the 36 TORCS sector readings [m] (200 m = none). Returns (delta_f [-], tau_f [-]).
    """
    r = apf_paper(opponents, params)
    return r.delta_f, r.tau_f


def apf_exact(rel_positions: np.ndarray, gaps: np.ndarray, params: APFParams = PAPER_APF) -> APFResult:
    """Exact-geometry repulsive force with counts; see :func:`repulsive_force_exact`."""
    p = np.asarray(rel_positions, dtype=float).reshape(-1, 2)
    g = np.asarray(gaps, dtype=float).reshape(-1)
    if p.shape[0] != g.shape[0]:
        raise ValueError(f"rel_positions has {p.shape[0]} rows but gaps has {g.shape[0]} entries")
    if g.shape[0] == 0:
        return APFResult(0.0, 0.0, 0, 0)
    ok = np.isfinite(g) & (g >= 0.0) & np.isfinite(p).all(axis=1)
    n_invalid = int(np.count_nonzero(~ok))
    use = ok & (np.where(ok, g, np.inf) <= params.cutoff_m)
    if not use.any():
        return APFResult(0.0, 0.0, 0, n_invalid)
    x, y = p[use, 0], p[use, 1]
    theta = np.arctan2(y, x)  # bearing [rad], ccw from the ego heading (left positive)
    inv = np.maximum(g[use], params.min_distance_m) ** (-params.eta)
    f_x = -float(np.dot(np.cos(theta), inv))  # F_rep_x [1/m**eta], longitudinal
    f_y = -float(np.dot(np.sin(theta), inv))  # F_rep_y [1/m**eta], lateral (+left)
    return APFResult(params.k_fx * f_y, params.k_fy * f_x, int(np.count_nonzero(use)), n_invalid)


def repulsive_force_exact(
    rel_positions: np.ndarray, gaps: np.ndarray, params: APFParams = PAPER_APF
) -> tuple[float, float]:
    """Exact mode: ``F_x = -sum cos(theta_i)/d_i**eta``, ``F_y = -sum sin(theta_i)/d_i**eta``; ``delta_f = k_fx*F_y``, ``tau_f = k_fy*F_x``.

    rel_positions: (n, 2) obstacle positions in the ego body frame [m] (x forward, y left); gaps: (n,)
    body-to-body distances [m]. Vehicles with gap > ``cutoff_m`` give exactly 0. Returns (delta_f, tau_f).
    """
    r = apf_exact(rel_positions, gaps, params)
    return r.delta_f, r.tau_f


class APFController:
    """The APF term alone as a :class:`~cosim.control.Controller` (paper preset on the 36 opponent sectors)."""

    name = "apf"
    requirements = NOTHING_EXTRA  # reads the opponent sectors only

    def __init__(self, params: APFParams = PAPER_APF) -> None:
        self.params = params

    def reset(self, seed: int | None = None) -> None:
        """Stateless: nothing to reset."""

    def act(self, sensors: TorcsSensors) -> Command:
        r = apf_paper(sensors.opponents, self.params)
        steer = min(1.0, max(-1.0, r.delta_f))
        accel = min(1.0, max(-1.0, r.tau_f))
        return Command(
            steer=steer,
            accel=accel,
            components={
                "delta_f": r.delta_f,
                "tau_f": r.tau_f,
                "apf_vehicles": float(r.n_vehicles),
                "apf_invalid": float(r.n_invalid),
            },
        )
