"""Greedy evaluation of a policy (no noise): one episode on a track, or one per track of a set, and the order
in which evaluations rank (which one is kept as ``best.pt``)."""

from __future__ import annotations

import functools
import math
from typing import Any, cast

import pandas as pd

from agents.ddpg import DDPG
from agents.train.config import TrainConfig
from cosim.dynamics import VehicleParams
from cosim.env import LoopTrackEnv
from cosim.scenario import Scenario
from cosim.trackgen import GeneratedTrack, friction_lap_speed
from cosim.tracks import load_track


def evaluate(learner_or_policy: Any, track: str | Scenario, seed: int = 0, duration_s: float = 0.0,
             max_laps: float = 0.0) -> dict[str, Any]:
    """One greedy episode (no noise) from the scenario's start: return, laps, clean lap, mean speed.

    ``clean_lap``: at least one lap was completed before the car first left the road (an off-road ends the
    episode, so ``laps >= 1`` at the end means the first lap was clean). ``max_laps`` > 0 ends the episode
    once that many laps are done (``eval_termination`` "laps"). The episode has its own SUMO: over TraCI
    when this process's libsumo is taken (during training: by the training env, which it leaves untouched).
    """
    env = LoopTrackEnv(track, random_start=False)
    if duration_s > 0:
        env.scenario = env.scenario.with_overrides(duration_s=duration_s)
    policy = learner_or_policy.act if isinstance(learner_or_policy, DDPG) else learner_or_policy
    try:
        obs, info = env.reset(seed=seed)
        ret, n, speed_sum, term = 0.0, 0, 0.0, ""
        while True:
            obs, r, terminated, truncated, info = env.step(policy(obs))
            ret += r
            n += 1
            speed_sum += info["speedX"] / 3.6
            if terminated or truncated:
                term = info["termination"] if terminated else "time_limit"
                break
            if max_laps > 0 and info["laps"] >= max_laps:
                term = "laps"
                break
    finally:
        env.close()
    laps = float(info["laps"])
    return {"eval_return": ret, "eval_length": n, "eval_laps": laps, "eval_termination": term,
            "eval_offroad": "offroad" in term, "eval_speed_mean_mps": speed_sum / max(n, 1),
            "clean_lap": laps >= 1.0}


def evaluate_set(policy: Any, cfg: TrainConfig, scenarios: list[Scenario], set_name: str,
                 seed: int) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Greedy episodes on each scenario of a set: per-track rows and the set's aggregate.

    Aggregate: ``completion`` (share of tracks with a clean lap), ``speed_mean_mps``, ``speed_share``
    (mean over tracks of mean speed / the track's friction-limited lap speed), ``speed_share_min`` (the lowest
    track's), ``offroad_share``.
    """
    rows = []
    for scn in scenarios:
        e = evaluate(policy, scn, seed=seed, duration_s=_eval_duration(cfg, scn), max_laps=cfg.eval_laps)
        vf = _friction_speed(scn)
        rows.append({**e, "set": set_name, "track": scn.name, "friction_speed_mps": vf,
                     "speed_share": e["eval_speed_mean_mps"] / vf})
    df = pd.DataFrame(rows)
    agg = {"set": set_name, "n_tracks": len(rows), "completion": float(df["clean_lap"].mean()),
           "speed_mean_mps": float(df["eval_speed_mean_mps"].mean()), "speed_share": float(df["speed_share"].mean()),
           "speed_share_min": float(df["speed_share"].min()), "offroad_share": float(df["eval_offroad"].mean()),
           "laps_mean": float(df["eval_laps"].mean())}
    return rows, agg


def eval_score(e: dict[str, Any]) -> tuple[float, float]:
    """Order evaluations on one track: clean laps first (whole laps before any off-road), then return."""
    return (math.floor(e["eval_laps"]), e["eval_return"])


def set_score(e: dict[str, Any]) -> tuple[float, float]:
    """Order evaluations across tracks: held-out (else training) completion rate, then speed share."""
    key = "heldout" if "heldout_completion" in e else "train"
    return (e[f"{key}_completion"], e[f"{key}_speed_share"])


def _friction_speed(scn: Scenario) -> float:
    """Friction-limited lap speed [m/s] of a scenario's track for its ego (:func:`cosim.trackgen.friction_lap_speed`)."""
    return _friction_speed_cached(scn.track, tuple(scn.loop_edges or ()), tuple(sorted(scn.ego.vehicle.items())))


@functools.lru_cache(maxsize=4096)
def _friction_speed_cached(track: str | GeneratedTrack, edges: tuple[str, ...],
                           vehicle: tuple[tuple[str, float], ...]) -> float:
    params = VehicleParams(**cast("dict[str, Any]", dict(vehicle)))
    return friction_lap_speed(load_track(track, list(edges) or None), params)


def _eval_duration(cfg: TrainConfig, scn: Scenario) -> float:
    """Evaluation episode length [s]: ``eval_duration_s``, or with ``eval_laps`` enough for that many laps
    at 6 m/s (slower counts as not completing), at most the scenario's duration."""
    if cfg.eval_duration_s > 0:
        return cfg.eval_duration_s
    if cfg.eval_laps > 0:
        lap = load_track(scn.track, scn.loop_edges).length
        return min(scn.duration_s, 10.0 + cfg.eval_laps * lap / 6.0)
    return scn.duration_s
