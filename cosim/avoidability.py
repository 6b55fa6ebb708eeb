"""Per-run avoidability: could braking at the friction limit have avoided each collision?

A collision counts against a controller only when the situation left it the room to avoid it. For every
other vehicle the :class:`AvoidabilityMonitor` watches, step by step, when it enters the ego's *path*
(its body overlaps the ego's lateral band widened by :data:`PATH_MARGIN_M`, in the track frame, and is not
wholly behind the ego's: ahead or beside) and when, in the
path, it starts to brake. Each such moment is an **onset** with the body gap ``g`` [m], the ego's speed
``v_e`` and the other's speed ``v_f`` along the track [m/s]:

* ``cut_in``: the other moved into the ego's band (its lateral motion toward the ego exceeded the ego's
  toward it); ``ego``: the ego moved into the other's band (its own choice: always avoidable);
* ``start``: the other was in the path when first seen (within :data:`RANGE_M`);
* ``brake``: the other, in the path, began decelerating harder than :data:`BRAKE_ONSET_MPS2`.

**The criterion.** At an onset the ego reacts after ``t_react`` (:data:`REACTION_S`, one control step)
and then brakes at ``a_e = min(mu g, max_brake_decel)`` (the ego's ``VehicleParams``: mu = 1 gives
9.81 m/s^2); the other keeps the mean deceleration ``a_f >= 0`` it actually had from the onset to the
collision. The onset is *avoidable* when the body gap stays positive::

    min over t >= 0 of  g + x_f(t) - x_e(t) > 0,
    x_e(t) = v_e t (t < t_react), then braking at a_e to a stop;  x_f(t) = v_f t - a_f t^2 / 2 to a stop.

For a partner at constant speed (``a_f = 0``) and closing speed ``dv = v_e - v_f > 0`` this is the
stopping-distance rule ``g > dv t_react + dv^2 / (2 a_e)`` (the NCAP cut-in files' stated bound with
``t_react = 0``). A collision is **avoidable** when any onset of its partner's present stay in the ego's
path was (there was a moment where braking at the limit would have sufficed), or when the partner has no
onset (it was never in the path: a contact the ego steered into); it is **unavoidable** when every onset
failed (a cut-in landing too close or beside the ego), or when the partner struck the ego from behind
(``ego_rear``, or a faster partner from behind that was never in the path: an overtaking car's side-swipe;
the follower's responsibility, as in RSS). Steering around is not credited: the criterion is braking only, so "unavoidable" is
conservative for a controller that could also swerve.

Summary columns (:func:`AvoidabilityMonitor.columns`): ``collisions_avoidable``,
``collisions_unavoidable``, ``cut_ins`` (onsets of kind ``cut_in``) and ``cut_in_margin_min_m`` (the
smallest ``g - dv t_react - dv^2 / (2 a_e)`` over them [m], NaN without one: negative = a cut-in braking
could not have survived).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from cosim.collisions import Contact
from cosim.dynamics import GRAVITY, VehicleParams
from cosim.geometry import Track
from cosim.session import Neighbours

if TYPE_CHECKING:
    from cosim.road import FrictionMap
    from cosim.world import Snapshot

REACTION_S = 0.1
"""The reaction time t_react of the criterion [s]: one control step (a command acts on the next step)."""
RANGE_M = 80.0
"""Vehicles within this body gap [m] are watched (beyond it nothing is unavoidable at road speeds)."""
PATH_MARGIN_M = 0.2
"""Lateral clearance [m] below which a vehicle counts as in the ego's path (bodies within it: a contact
follows from the least yaw or drift)."""
BRAKE_ONSET_MPS2 = 2.0
"""A vehicle in the path that decelerates harder than this [m/s^2] (after not doing so) makes a brake onset."""


@dataclass(frozen=True, slots=True)
class Onset:
    """A moment a vehicle entered the ego's path or braked in it (see the module docstring)."""

    time_s: float
    kind: str
    gap_m: float
    v_ego: float
    v_other: float
    a_ego: float = math.nan
    """The ego's braking limit there [m/s^2] (road friction under it; NaN: the monitor's dry one)."""


def stopping_margin(gap: float, v_ego: float, v_other: float, a_ego: float, a_other: float = 0.0,
                    t_react: float = REACTION_S) -> float:
    """The smallest body gap [m] left when the ego, at ``v_ego`` [m/s], brakes at ``a_ego`` [m/s^2] after
    ``t_react`` [s] and the other, from ``v_other``, decelerates at ``a_other`` >= 0; > 0 = avoidable.

    The gap ``g(t) = gap + x_f(t) - x_e(t)`` is piecewise quadratic with breakpoints ``t_react`` and the two
    stops; on each piece its minimum is at an end or where the two speeds are equal, ``t* = (v_e - v_f +
    a_e t_react) / (a_e - a_f)`` (the only convex piece: both braking, a_e > a_f); after the ego stops the
    gap no longer shrinks. So the minimum is the least of g at these candidates.
    """
    v_e, v_f, a_e, a_f = max(v_ego, 0.0), max(v_other, 0.0), max(a_ego, 1e-6), max(a_other, 0.0)
    t_stop_e = t_react + v_e / a_e
    t_stop_f = v_f / a_f if a_f > 0.0 else math.inf

    def g(t: float) -> float:
        tb = min(max(t - t_react, 0.0), v_e / a_e)
        x_e = v_e * min(t, t_react) + v_e * tb - 0.5 * a_e * tb * tb
        tf = min(t, t_stop_f)
        return gap + v_f * tf - 0.5 * a_f * tf * tf - x_e

    cands = [0.0, min(t_react, t_stop_e), t_stop_e]
    if t_stop_f < t_stop_e:
        cands.append(t_stop_f)
    if a_e > a_f:
        t_eq = (v_e - v_f + a_e * t_react) / (a_e - a_f)
        if t_react <= t_eq <= min(t_stop_e, t_stop_f):
            cands.append(t_eq)
    return min(g(t) for t in cands)


def required_gap(dv: float, a_ego: float, t_react: float = REACTION_S) -> float:
    """The stopping-distance rule for a partner at constant speed: ``dv t_react + dv^2 / (2 a_ego)`` [m]
    for a closing speed ``dv`` > 0 [m/s] (0 when not closing)."""
    dv = max(dv, 0.0)
    return dv * t_react + dv * dv / (2.0 * a_ego)


@dataclass
class _Watch:
    in_path: bool
    e: float
    v: float
    braking: bool
    ds: float = 0.0
    onsets: list[Onset] = field(default_factory=list)
    speeds: list[tuple[float, float]] = field(default_factory=list)  # (time, v along) while in the path


class AvoidabilityMonitor:
    """Watches the other vehicles' onsets and classifies each collision as it starts (module docstring).

    ``update`` once per step; ``columns`` at the end of the run.
    """

    def __init__(self, track: Track, vehicle: VehicleParams, step_s: float, t_react: float = REACTION_S,
                 friction: FrictionMap | None = None) -> None:
        self.track, self.vehicle, self.step_s, self.t_react = track, vehicle, step_s, t_react
        self.a_ego = min(vehicle.mu * GRAVITY, vehicle.max_brake_decel)
        self.friction = friction  # road mu along the loop (cosim.road): the braking limit where the ego is
        self._watch: dict[str, _Watch] = {}
        self._e_ego: float | None = None
        self._v_ego = 0.0
        self._in_contact: set[str] = set()
        self.cut_ins: list[Onset] = []
        self.verdicts: list[tuple[str, float, bool]] = []  # (partner, start time [s], avoidable)

    def observe(self, snap: Snapshot) -> None:
        """:meth:`update` from a world snapshot."""
        proj = snap.proj
        self.update(snap.time, proj.s, proj.e, snap.ego.speed * math.cos(proj.heading_error), snap.neighbours,
                    snap.contact)

    def update(self, time_s: float, ego_s: float, ego_e: float, ego_v_along: float, nb: Neighbours,
               contact: Contact) -> None:
        """One step: the ego's arc length and offset [m], its speed along the track [m/s], the neighbours
        and this step's contacts (their ``gaps`` and ``partners``)."""
        e_prev = ego_e if self._e_ego is None else self._e_ego
        de_ego = ego_e - e_prev
        self._e_ego, self._v_ego = ego_e, ego_v_along
        half_w, half_l = 0.5 * self.vehicle.width, 0.5 * self.vehicle.length
        a_here = self.a_ego if self.friction is None else min(
            self.vehicle.mu * self.friction.mu_at(ego_s) * GRAVITY, self.vehicle.max_brake_decel)
        seen = set()
        for k, vid in enumerate(nb.ids):
            gap = contact.gaps[k] if k < len(contact.gaps) else math.inf
            if not gap < RANGE_M:
                continue
            seen.add(vid)
            p = self.track.project(nb.x[k], nb.y[k], nb.yaw[k], s_hint=ego_s)
            ds = self.track.delta_s(ego_s, p.s)
            v = nb.speed[k] * math.cos(p.heading_error)
            now = ds > -half_l - 0.5 * nb.length[k] and abs(p.e - ego_e) < half_w + 0.5 * nb.width[k] + PATH_MARGIN_M
            w = self._watch.get(vid)
            if w is None:
                w = self._watch[vid] = _Watch(now, p.e, v, False)
                if now:
                    w.onsets.append(Onset(time_s, "start", gap, ego_v_along, v, a_here))
                decel = 0.0
            else:
                decel = (w.v - v) / self.step_s
                if now and not w.in_path:
                    side = math.copysign(1.0, w.e - e_prev)  # where the other was, seen from the ego
                    toward_other, toward_ego = de_ego * side, (w.e - p.e) * side
                    kind = "cut_in" if toward_ego >= toward_other else "ego"
                    w.onsets, w.speeds = [Onset(time_s, kind, gap, ego_v_along, v, a_here)], []
                    if kind == "cut_in":
                        self.cut_ins.append(w.onsets[0])
                elif now and decel > BRAKE_ONSET_MPS2 and not w.braking:
                    w.onsets.append(Onset(time_s, "brake", gap, ego_v_along, v, a_here))
                elif not now and vid not in contact.partners:
                    w.onsets, w.speeds = [], []  # left the path: a later entry is a new stay
            w.in_path, w.e, w.v, w.braking, w.ds = now, p.e, v, decel > BRAKE_ONSET_MPS2, ds
            if w.onsets:
                w.speeds.append((time_s, v))
        for vid in [v for v in self._watch if v not in seen]:
            del self._watch[vid]  # out of range: a later return is a new stay
        kinds = dict(zip(contact.partners, contact.contact_types, strict=False))
        for pid in contact.partners:
            if pid not in self._in_contact:
                self.verdicts.append((pid, time_s, self.avoidable(pid, time_s, kinds.get(pid, ""))))
        self._in_contact = set(contact.partners)

    def avoidable(self, partner: str, time_s: float, contact_type: str) -> bool:
        """Whether braking at the limit from one of ``partner``'s onsets would have avoided a collision
        starting at ``time_s`` [s] (module docstring)."""
        if contact_type == "ego_rear":
            return False
        w = self._watch.get(partner)
        if w is None or not w.onsets:
            # never in the path: the ego steered into it (avoidable), unless it came from behind, faster
            return not (w is not None and w.ds < 0.0 and w.v > self._v_ego)
        v_end = w.speeds[-1][1] if w.speeds else w.v
        for o in w.onsets:
            if o.kind == "ego":
                return True
            a_f = max((o.v_other - v_end) / max(time_s - o.time_s, self.step_s), 0.0)
            a_e = self.a_ego if math.isnan(o.a_ego) else o.a_ego
            if stopping_margin(o.gap_m, o.v_ego, o.v_other, a_e, a_f, self.t_react) > 0.0:
                return True
        return False

    def columns(self) -> dict[str, float | int]:
        """The summary columns (module docstring)."""
        avoid = sum(v for _, _, v in self.verdicts)
        margins = [o.gap_m - required_gap(o.v_ego - o.v_other, self.a_ego, self.t_react) for o in self.cut_ins]
        return {
            "collisions_avoidable": avoid,
            "collisions_unavoidable": len(self.verdicts) - avoid,
            "cut_ins": len(self.cut_ins),
            "cut_in_margin_min_m": min(margins) if margins else math.nan,
        }
