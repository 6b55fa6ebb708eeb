"""The reward and the end of an episode, defined once: the gymnasium env and the episode runner both use these.

The paper (Sec. "Problem formulation", MDP ``(S, A, T, r, gamma)``, and Sec. "Deterministic policy gradient")
takes as reward ``r(s_t, a_t)`` "the vehicle speed projected along the track direction", normalised so
that the one-step reward lies in about ``[0, 2]`` (Sec. "Experiments": "we normalize the projected speed
along the track, constraining it to the range [0, 2]"). Here, with TORCS units (speedX in km/h, angle = the
heading error in rad):

    r_progress = speedX * cos(angle) / 150                                   (the paper's reward)

Further terms, all off by default so that the default reward is exactly the paper's:

    r_speed     = speedX / 150                      (speed along the car's own axis)
    r_lateral   = -|trackPos|                       (lateral deviation, normalised by the local half-width)
    r_collision = -1 on the step a collision starts
    r_offroad   = -1 on the step the ego leaves the road
    r = sum_k w_k r_k                                (weights w_k: :class:`RewardWeights`)

Training may shape the reward further (:class:`RewardShaping`, a deviation, off by default; v = speedX / 150):

    r_shaped = r - w_side v |sin(angle)| - w_track_pos v |trackPos| - w_terminal [the episode ends off the
               road or facing backwards]                                 (:func:`shaped_reward`)

An episode ends (:func:`end_reasons`) when the ego is off the road beyond ``offroad_track_pos``, has faced
backwards for ``backwards_s``, collides (if ``on_collision``), or makes less than ``no_progress_kmh``
along the track after ``warmup_s``. :data:`TRAINING_END` is gym_torcs's rule, which the paper trains
with; :data:`EVALUATION_END` is the runner's (a run continues through contacts and short excursions and
ends only when the ego is lost).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from cosim.world import Snapshot

PAPER_REWARD_SCALE_KMH = 150.0  # speed along the track that earns a reward of 1 [km/h]


def along_track_speed_kmh(speed_x_kmh: float, angle_rad: float) -> float:
    """The speed projected on the track direction [km/h]: ``speedX cos(angle)`` (the paper's reward, unscaled)."""
    return speed_x_kmh * math.cos(angle_rad)


def paper_reward(speed_x_kmh: float, angle_rad: float) -> float:
    """The paper's reward ``r(s_t, a_t) = speedX cos(angle) / 150`` (speedX in km/h, angle in rad)."""
    return along_track_speed_kmh(speed_x_kmh, angle_rad) / PAPER_REWARD_SCALE_KMH


@dataclass(frozen=True, slots=True)
class RewardWeights:
    """Weights ``w_k`` of the reward terms (dimensionless). The default is the paper's reward.

    The one list of the terms: the env's ``config["reward"]`` (:class:`cosim.env.RewardConfig`) is built from
    these fields, their defaults and their ``metadata["doc"]``."""

    progress: float = field(default=1.0, metadata={"doc": "speed along the track / 150 km/h"})
    speed: float = field(default=0.0, metadata={"doc": "speed along the car's axis / 150 km/h"})
    lateral: float = field(default=0.0, metadata={"doc": "-|trackPos| (lateral deviation)"})
    collision: float = field(default=0.0, metadata={"doc": "-1 when a collision starts"})
    offroad: float = field(default=0.0, metadata={"doc": "-1 when the ego leaves the road"})


PAPER_REWARD = RewardWeights()


def reward_terms(snap: Snapshot) -> dict[str, float]:
    """The unweighted reward terms ``r_k`` of one step (see the module docstring)."""
    s = snap.sensors
    return {
        "progress": paper_reward(s.speed_x, s.angle),
        "speed": s.speed_x / PAPER_REWARD_SCALE_KMH,
        "lateral": -abs(s.track_pos),
        "collision": -1.0 if snap.new_collision else 0.0,
        "offroad": -1.0 if snap.new_offroad else 0.0,
    }


def reward(terms: dict[str, float], weights: RewardWeights = PAPER_REWARD) -> float:
    """``r = sum_k w_k r_k`` over the terms whose weight is not zero (the paper's reward by default)."""
    total = 0.0
    for f in fields(weights):
        w = getattr(weights, f.name)
        if w != 0.0:
            total += w * terms[f.name]
    return total


@dataclass(frozen=True, slots=True)
class RewardShaping:
    """Weights of the training-only shaping penalties (``cosim train``); all 0, the default, leaves the reward as it is."""

    side: float = 0.0
    """Times ``speedX |sin(angle)| / 150``: speed across the track axis."""
    track_pos: float = 0.0
    """Times ``speedX |trackPos| / 150``: speed while off the axis."""
    terminal: float = 0.0
    """Once, on the step an episode ends for one of :data:`LOST_REASONS`."""


LOST_REASONS = ("offroad", "backwards")  # end reasons that pay the terminal shaping penalty


def shaped_reward(reward: float, shaping: RewardShaping, speed_x_kmh: float, angle_rad: float, track_pos: float,
                  end_reasons: str = "") -> float:
    """``reward`` less the shaping penalties of one step (see the module docstring); ``end_reasons``: why the
    episode ends at this step, comma-joined as the env's ``info["termination"]`` ("" while it goes on)."""
    if not (shaping.side or shaping.track_pos or shaping.terminal):
        return reward
    v = speed_x_kmh / PAPER_REWARD_SCALE_KMH
    r = reward - shaping.side * v * abs(math.sin(angle_rad))
    r -= shaping.track_pos * v * abs(track_pos)
    if any(k in end_reasons for k in LOST_REASONS):
        r -= shaping.terminal
    return r


@dataclass(frozen=True, slots=True)
class EpisodeEnd:
    """When an episode ends. ``offroad_track_pos`` [-] (|trackPos| beyond it ends), ``backwards_s`` [s]
    (facing backwards, cos(angle) < 0, this long ends; 0 = at once), ``on_collision``, ``no_progress_kmh``
    [km/h] (less speed along the track ends, after ``warmup_s`` [s]; None = never)."""

    offroad_track_pos: float = 1.0
    backwards_s: float = 0.0
    on_collision: bool = True
    no_progress_kmh: float | None = 5.0
    warmup_s: float = 5.0


TRAINING_END = EpisodeEnd()
EVALUATION_END = EpisodeEnd(offroad_track_pos=3.0, backwards_s=3.0, on_collision=False, no_progress_kmh=None)


class EndTracker:
    """Applies an :class:`EpisodeEnd` step by step (it keeps the time spent facing backwards)."""

    def __init__(self, rule: EpisodeEnd, step_length_s: float) -> None:
        self.rule, self.dt = rule, step_length_s
        self.backwards = 0.0

    def reset(self) -> None:
        self.backwards = 0.0

    def update(self, snap: Snapshot) -> tuple[str, ...]:
        """Feed one step; the reasons the episode ends now (empty: it goes on)."""
        return end_reasons(snap, self.rule, self._advance(snap))

    def _advance(self, snap: Snapshot) -> float:
        self.backwards = self.backwards + self.dt if math.cos(snap.sensors.angle) < 0 else 0.0
        return self.backwards


def end_reasons(snap: Snapshot, rule: EpisodeEnd, backwards_time_s: float) -> tuple[str, ...]:
    """Why the episode ends at this step: ``offroad``, ``backwards``, ``collision``, ``no_progress`` (or ())."""
    s = snap.sensors
    out = []
    if abs(s.track_pos) > rule.offroad_track_pos:
        out.append("offroad")
    if math.cos(s.angle) < 0 and backwards_time_s >= rule.backwards_s:
        out.append("backwards")
    if rule.on_collision and snap.new_collision:
        out.append("collision")
    if (rule.no_progress_kmh is not None and snap.time > rule.warmup_s
            and along_track_speed_kmh(s.speed_x, s.angle) < rule.no_progress_kmh):
        out.append("no_progress")
    return tuple(out)
