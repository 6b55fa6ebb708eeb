"""A curvature-aware speed profile: how fast the ego may drive at each point of the track ahead.

Friction limit in a curve (steady cornering, lateral acceleration ``v^2 * kappa``)::

    v_curve(s) = sqrt(a_lat_max / |kappa_path(s)|),    a_lat_max = lat_share * mu * g          [m/s]

``kappa_path`` is the curvature of the path the ego drives, at its lateral offset ``e`` from the axis
(``kappa / (1 - kappa * e)``: the inner side of a curve is tighter), from the track's axis curvature
smoothed over ``curvature_window_m`` (:func:`smoothed_curvature`), so the kinks of a raw SUMO polyline
(junction joints, coarse shapes) count as the gentle turn a car drives through them, while a real corner
longer than the window keeps its full curvature. The profile is also capped by the lane speed limit of each
edge and the controller's cruise speed: ``v_max(s) = min(v_curve(s), speed_limit(s), v_cruise)``.

Braking in time (the backward pass): at constant deceleration ``a_brake`` the ego can still reach every
point ahead at no more than its ``v_max`` when::

    v_allowed(s) = min over s' >= s of sqrt(v_max(s')^2 + 2 * a_brake * (s' - s))               [m/s]

looking ahead at least the braking distance ``v^2 / (2 * a_brake)`` from the highest speed of the profile.
:meth:`SpeedProfile.backward_pass` computes this recursively over a whole profile (tested equal to the
minimum form). :meth:`SpeedProfile.accel_limit` turns it into an acceleration bound [m/s^2]: the constant
deceleration that brings the ego to each ``v_max(s')`` ahead, ``(v_max(s')^2 - v^2) / (2 * (s' - s))``,
and a proportional pull toward ``v_max`` at the ego itself. Sources: the friction-circle speed of a curve
(e.g. Rajamani, *Vehicle Dynamics and Control*, 2012) and the forward-backward speed profile of minimum-
time planners (e.g. Velenis & Tsiotras 2008; Lipp & Boyd 2014).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from cosim.checks import check_numbers
from cosim.dynamics import GRAVITY
from cosim.geometry import Track


@dataclass(frozen=True)
class SpeedProfileParams:
    """lat_share [-]: share of mu*g used laterally; a_brake_mps2 [m/s^2]: planned deceleration (backward
    pass); curvature_window_m [m]: curvature smoothing window; margin_m [m]: look-ahead beyond the braking
    distance; step_m [m]: profile resolution; k_speed [1/s]: pull toward v_max at the ego; min_speed_mps
    [m/s]: floor of the profile (a crawl through any corner)."""

    lat_share: float = 0.7
    a_brake_mps2: float = 3.5
    curvature_window_m: float = 10.0
    margin_m: float = 20.0
    step_m: float = 1.0
    k_speed: float = 1.5
    min_speed_mps: float = 3.0

    def __post_init__(self) -> None:
        check_numbers(self, (f.name for f in fields(self)), 0.0, lo_open=True)
        check_numbers(self, ("lat_share",), 0.0, 1.0, lo_open=True)


DEFAULT_PROFILE = SpeedProfileParams()


def curve_speed(kappa: float | np.ndarray, a_lat_max: float) -> float | np.ndarray:
    """``v = sqrt(a_lat_max / |kappa|)`` [m/s] (inf on a straight, kappa = 0); kappa [1/m], a_lat_max [m/s^2]."""
    k = np.abs(np.asarray(kappa, dtype=float))
    with np.errstate(divide="ignore"):
        v = np.sqrt(a_lat_max / k)
    return float(v) if v.ndim == 0 else v


def smoothed_curvature(track: Track, window_m: float) -> np.ndarray:
    """Axis curvature [1/m] at each vertex of ``track.centre``, as the heading change over ``window_m``.

    ``kappa_w(s) = (theta(s + w/2) - theta(s - w/2)) / w`` on the unwrapped heading of the closed axis: a
    corner longer than ``w`` keeps its curvature, a kink of angle ``d`` becomes ``d / w``.
    """
    s = np.asarray(track.s_nodes, dtype=float)
    n = len(s)
    theta = np.unwrap(np.asarray(track.heading, dtype=float))
    total_turn = theta[-1] - theta[0] + ((track.heading[0] - track.heading[-1] + math.pi) % (2 * math.pi) - math.pi)
    half = 0.5 * window_m
    # the heading is a function of s on a loop: theta(s + L) = theta(s) + total turn
    s_ext = np.concatenate((s - track.length, s, s + track.length))
    th_ext = np.concatenate((theta - total_turn, theta, theta + total_turn))
    ahead = np.interp(s + half, s_ext, th_ext)
    behind = np.interp(s - half, s_ext, th_ext)
    out = (ahead - behind) / window_m
    assert out.shape == (n,)
    return out


@dataclass(frozen=True, slots=True)
class ProfilePoint:
    """The profile at the ego: ``v_allowed`` [m/s] (the backward pass), ``v_here`` [m/s] (v_max at the ego),
    ``a_limit`` [m/s^2] (the acceleration bound of :meth:`SpeedProfile.accel_limit`), ``a_brake_only``
    [m/s^2]: ``k_speed (v_allowed - v)``, and at most ``req`` when ``req`` < 0 (``req``: the constant
    acceleration that reaches every point ahead at its v_max). The same braking for the corners ahead, but
    no bound on accelerating below ``v_allowed``: ``a_limit``'s ``req`` > 0 also caps the acceleration
    toward a far point as if the ego had to arrive there accelerating all the way, while ``v_allowed``
    already keeps the braking distance (``fusion_safe`` uses this one)."""

    v_allowed: float
    v_here: float
    a_limit: float
    a_brake_only: float = math.inf


class SpeedProfile:
    """The speed profile of one track for one vehicle (friction ``mu``) and cruise speed (see the module).

    The smoothed curvature and the speed limits are tabulated once on a grid of ``step_m`` round the loop;
    a query reads the window ahead of the ego from it (no search), so a step costs tens of microseconds.
    """

    def __init__(self, track: Track, mu: float = 1.0, cruise_mps: float = math.inf,
                 params: SpeedProfileParams = DEFAULT_PROFILE) -> None:
        self.track, self.params = track, params
        self.a_lat_max = params.lat_share * mu * GRAVITY
        self.cruise_mps = float(cruise_mps)
        s_nodes = np.asarray(track.s_nodes, dtype=float)
        kappa_nodes = smoothed_curvature(track, params.curvature_window_m)
        n = max(8, int(math.ceil(track.length / params.step_m)))
        self._ds = track.length / n
        grid = np.arange(n) * self._ds
        self._kappa = np.interp(grid, s_nodes, kappa_nodes, period=track.length)
        limits = np.array([track.speed_limit_at(float(x)) for x in grid])
        self._limit = np.minimum(limits, self.cruise_mps)
        self._n = n
        v_top = float(self._limit.max())
        self.lookahead_m = v_top ** 2 / (2.0 * params.a_brake_mps2) + params.margin_m
        self._k_ahead = np.arange(int(math.ceil(self.lookahead_m / self._ds)) + 1)
        self._offsets = self._k_ahead * self._ds
        self._two_a_off = 2.0 * params.a_brake_mps2 * self._offsets
        self._last: tuple[tuple[float, float, float], ProfilePoint] | None = None

    def kappa_at(self, s: float | np.ndarray) -> np.ndarray:
        """Smoothed axis curvature [1/m] at arc lengths ``s`` [m] (wrapping)."""
        s_arr = np.mod(np.asarray(s, dtype=float), self.track.length)
        grid = np.arange(self._n + 1) * self._ds
        return np.interp(s_arr, grid, np.append(self._kappa, self._kappa[0]))

    def _v_max_of(self, kappa: np.ndarray, limit: np.ndarray, e: float) -> np.ndarray:
        # curvature of the parallel path at offset e (+ left): tighter on the inner side of the curve
        k_path = np.abs(kappa) / np.maximum(1.0 - kappa * e, 0.2)
        with np.errstate(divide="ignore"):
            v_curve = np.sqrt(self.a_lat_max / k_path)
        return np.maximum(np.minimum(v_curve, limit), self.params.min_speed_mps)

    def v_max(self, s: float | np.ndarray, e: float = 0.0) -> np.ndarray:
        """``min(v_curve, speed limit, cruise)`` [m/s] at arc lengths ``s`` [m], on the path at offset ``e`` [m]."""
        s_arr = np.mod(np.asarray(s, dtype=float), self.track.length)
        i = np.minimum((s_arr / self._ds).astype(int), self._n - 1)
        return self._v_max_of(self.kappa_at(s_arr), self._limit[i], e)

    def backward_pass(self, v_max: np.ndarray, ds: float) -> np.ndarray:
        """Speeds [m/s] from which every later point of ``v_max`` (spaced ``ds`` [m]) is reachable by
        braking at ``a_brake``: ``v[i] = min(v_max[i], sqrt(v[i+1]^2 + 2 a_brake ds))``, from the end back."""
        out = np.array(v_max, dtype=float)
        two_a_ds = 2.0 * self.params.a_brake_mps2 * ds
        for i in range(len(out) - 2, -1, -1):
            out[i] = min(out[i], math.sqrt(out[i + 1] ** 2 + two_a_ds))
        return out

    def lap_profile(self, e: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """(s [m], v_allowed [m/s]) over a whole lap at offset ``e``: the backward pass run round the loop
        twice so the braking before the start line is included."""
        s = np.arange(self._n) * self._ds
        vm = self._v_max_of(np.tile(self._kappa, 2), np.tile(self._limit, 2), e)
        v = self.backward_pass(vm, self._ds)
        return s, v[: self._n]

    def at(self, s: float, e: float, v: float) -> ProfilePoint:
        """The profile at the ego (arc length ``s`` [m], offset ``e`` [m], speed ``v`` [m/s]); the last
        query is cached, so the controllers of one step share it."""
        key = (s, e, v)
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        i0 = int(s / self._ds) % self._n
        idx = (self._k_ahead + i0) % self._n
        ahead = self._v_max_of(self._kappa[idx], self._limit[idx], e)
        v_allowed = float(np.min(np.sqrt(ahead * ahead + self._two_a_off)))
        v_here = float(ahead[0])
        req = float(np.min((ahead[1:] ** 2 - v * v) / (2.0 * self._offsets[1:])))
        k = self.params.k_speed
        a_brake_only = min(k * (v_allowed - v), req) if req < 0.0 else k * (v_allowed - v)
        point = ProfilePoint(v_allowed, v_here, min(k * (v_here - v), req), a_brake_only)
        self._last = (key, point)
        return point

    def allowed_speed(self, s: float, e: float = 0.0) -> float:
        """``v_allowed`` [m/s] at the ego (arc length ``s`` [m], offset ``e`` [m]): the backward pass's value."""
        return self.at(s, e, 0.0).v_allowed

    def accel_limit(self, s: float, e: float, v: float) -> tuple[float, float]:
        """(acceleration bound [m/s^2], v_max at the ego [m/s]) for the ego at speed ``v`` [m/s].

        The bound is the smaller of ``k_speed * (v_max(s) - v)`` and, over the points ahead, the constant
        deceleration ``(v_max(s')^2 - v^2) / (2 (s' - s))`` that reaches each of them at its ``v_max``
        (negative: brake at least that hard now). It is applied as an upper bound on the acceleration.
        """
        p = self.at(s, e, v)
        return p.a_limit, p.v_here
