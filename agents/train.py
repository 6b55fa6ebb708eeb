"""Train the DDPG driving policy on an empty looped track (``cosim train``); readable top to bottom.

The learner (:mod:`agents.ddpg`) keeps the paper's hyperparameters (400-300 MLPs, actor lr 1e-4, critic lr
1e-3 with L2 0.01, gamma 0.99, batch 64, tau 0.001, buffer 1e5, OU theta 0.15 sigma 0.2). The loop:

1. reset the env (``cosim/LoopTrack-v0``, empty track) with a per-episode seed derived from ``cfg.seed``;
2. choose ``a = clip(mu(s) + eps * (OU + throttle bias), -1, 1)``; during the first ``random_steps``
   steps the actor is not used: ``a = clip(OU + throttle bias)`` (pure exploration);
3. step the env, store ``(s, a, r, s', terminated)`` (a time-limit truncation is stored with done = 0);
4. every env step do ``updates_per_step`` learner updates (fractional values accumulate) once the buffer
   holds ``learning_starts`` transitions;
5. every ``eval_every`` steps drive one greedy episode (no noise) on the training track from its
   scenario start and record laps, off-road and mean speed; the first time the policy completes a lap
   without leaving the road, the training wall time is recorded (``first_clean_lap_wall_s``). The
   evaluation has its own SUMO (over TraCI, libsumo holding the training one) and leaves the training env,
   its simulation and its episode in progress untouched: a seed gives the same training whether and however
   often it is evaluated;
6. checkpoint (learner, atomically) every ``checkpoint_every`` steps and at the end; the best greedy
   evaluation so far is kept as ``best.pt``.

Deviations from the paper, all for training speed on a 2-core CPU (the paper trained 13 h in TORCS), each a
:class:`TrainConfig` field so that it can be switched off:

* ``random_start``: episodes start at a uniformly random position along the loop (more varied states
  per wall-clock second than always starting on the same straight);
* ``episode_s``: training episodes are cut (truncated, bootstrapped) after this many simulated seconds;
* ``random_steps``: an initial phase of pure OU exploration with a throttle bias, before the actor acts;
* ``throttle_bias`` / ``brake_prob``: the exploration noise on the accel action has a positive mean
  (gym_torcs DDPG examples of the authors' era bias the throttle noise towards 0.5), and with probability
  ``brake_prob`` per episode-step block the bias flips to a brake for ``brake_block`` steps (the
  "stochastic brake" of those examples), so the critic sees braking too;
* ``eps_start`` -> ``eps_end`` over ``eps_decay_steps``: the exploration noise scale decays linearly;
* ``updates_per_step``: learner updates per env step (the paper: 1).

Arithmetic, not method: the learner's updates flush subnormal floats to 0 (:func:`agents.ddpg.flushed_subnormals`),
which keeps an update at its first-thousand-updates speed (exact IEEE subnormals make it 10-20x slower after a
few thousand updates of real training). ``exact_subnormals`` (``cosim train --exact-subnormals``) is the exact
path, the one ``agents/policies/ddpg_oval.pt`` was trained with; the two paths give different (each seeded and
deterministic) runs.

The training log (Parquet, one file) holds three kinds of rows, told apart by ``kind``:

* ``episode``: return, length, laps, progress, termination reason, off-road flag, wall time;
* ``window`` (every ``log_every`` env steps): mean Q of the sampled batches (``q_mean``, the paper's
  Figure 4 "average Q"), critic and actor loss, updates/s and env steps/s over the window, and the share of
  wall time spent in the environment and in learning;
* ``eval``: greedy return, laps, mean speed, clean-lap flag.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypedDict, cast

import numpy as np
import pandas as pd
import torch

from agents.ddpg import (
    DDPG,
    CheckpointMetadata,
    DDPGConfig,
    OrnsteinUhlenbeckNoise,
    load_checkpoint,
    load_learner,
    save_checkpoint,
    set_num_threads,
)
from agents.track_sets import TrackSampler, parse_track_set
from cosim import __version__ as COSIM_VERSION
from cosim import cliargs, rules
from cosim.dynamics import VehicleParams
from cosim.env import LoopTrackEnv
from cosim.observation import normalisation, observation_layout
from cosim.scenario import Scenario, ScenarioError, load_scenario
from cosim.trackgen import GeneratedTrack, friction_lap_speed
from cosim.tracks import load_track

LOG_NAME = "log.parquet"
CKPT_NAME = "checkpoint.pt"
BEST_NAME = "best.pt"
FINAL_NAME = "final.pt"
SUMMARY_NAME = "summary.json"


# --------------------------------------------------------------------------------------------- config
@dataclass(frozen=True)
class TrainConfig:
    """Everything a training run depends on (with the seed, it fixes the run)."""

    track: str = "oval_empty"
    """Training scenario (an empty-track scenario name or .toml path)."""
    steps: int = 100_000
    """Total env steps (control steps of the scenario's step length, 0.1 s) to train for."""
    seed: int = 0
    """Seeds torch, numpy, the replay buffer, the OU noise and every env reset."""
    random_start: bool = True
    """Start each training episode at a uniformly random position along the loop (deviation, for speed)."""
    episode_s: float = 60.0
    """Cut training episodes after this many simulated seconds (truncation, bootstrapped); 0 = the scenario's
    duration (deviation, for speed)."""
    random_steps: int = 3_000
    """Initial steps of pure exploration (OU + throttle bias, actor unused)."""
    learning_starts: int = 1_000
    """Transitions in the buffer before the first update (also after a resume: the buffer is not saved)."""
    updates_per_step: float = 1.0
    """Learner updates per env step (the paper: 1); fractional values accumulate."""
    throttle_bias: float = 0.4
    """Mean added to the accel exploration noise (scaled by eps like the noise)."""
    brake_prob: float = 0.02
    """Per step, probability to start a brake block (the bias becomes -throttle_bias)."""
    brake_block: int = 10
    """Length of a brake block in steps."""
    eps_start: float = 1.0
    """Exploration noise scale at the start."""
    eps_end: float = 0.1
    """Exploration noise scale after ``eps_decay_steps``."""
    eps_decay_steps: int = 60_000
    """Steps over which the noise scale decays linearly."""
    eval_every: int = 5_000
    """Env steps between greedy evaluations (0 = only at the end)."""
    eval_duration_s: float = 0.0
    """Simulated length of an evaluation episode; 0 = the scenario's duration."""
    log_every: int = 1_000
    """Env steps per logged update window."""
    checkpoint_every: int = 10_000
    """Env steps between learner checkpoints (always one at the end)."""
    reuse_sumo: bool = True
    """Restart episodes inside the running SUMO simulation on empty tracks (:meth:`cosim.world.World.restart_episode`)."""
    num_threads: int = 1
    """torch intra-op threads (1 is fastest for 400-300 MLPs with batch 64 on this CPU); learner updates that
    flush subnormals (the default) run on one thread whatever this says (:func:`agents.ddpg.flushed_subnormals`)."""
    exact_subnormals: bool = False
    """Learner updates with exact IEEE subnormal arithmetic, as ``ddpg_oval.pt`` was trained; 10-20x slower
    after a few thousand updates. False (default): updates flush subnormals to 0
    (:func:`agents.ddpg.flushed_subnormals`): the same method, another (seeded, deterministic) float path."""
    progress: bool = True
    """Show a tqdm progress bar."""
    ddpg: dict[str, Any] = dataclasses.field(default_factory=dict)
    """Overrides of :class:`agents.ddpg.DDPGConfig` (empty = the paper's hyperparameters)."""
    # -- training across tracks (agents.track_sets); all empty = the single track above
    tracks: str = ""
    """Training set, e.g. ``gen:0-499,oval_empty``: each episode draws one of them (empty = ``track`` alone)."""
    heldout: str = ""
    """Held-out set evaluated every ``eval_every`` steps, e.g. ``gen:100000-100019`` (empty = none)."""
    eval_train_tracks: int = 5
    """With a training set: also evaluate on its first this many tracks (the completion rate beside the
    held-out one)."""
    family: dict[str, Any] = dataclasses.field(default_factory=dict)
    """Overrides of the generated-track family (:data:`cosim.trackgen.FAMILY_DEFAULT`) for ``gen:`` items."""
    eval_laps: float = 0.0
    """Stop a greedy evaluation after this many laps (0 = drive the evaluation's whole duration)."""
    max_wall_s: float = 0.0
    """Stop training (at an episode's end) once this much wall time has passed, evaluations included
    (0 = no limit; ``steps`` still bounds the run)."""
    # -- reward shaping (deviation; all 0 = the paper's reward): the weights of cosim.rules.RewardShaping
    side_weight: float = 0.0
    """Subtract ``side_weight * speedX*|sin(angle)|/150`` (speed across the track axis)."""
    track_pos_weight: float = 0.0
    """Subtract ``track_pos_weight * speedX*|trackPos|/150`` (speed while off the axis)."""
    terminal_penalty: float = 0.0
    """Subtract this once when an episode ends off the road or facing backwards."""
    # -- fine-tuning a given actor (e.g. the DAgger policy); empty / 0 = the paper's random initialisation
    init_actor: str = ""
    """Checkpoint whose actor initialises the actor and its target (not with ``--resume``)."""
    critic_warmup_updates: int = 0
    """The first this many learner updates train the critic only (the actor and its target stay as given)."""

    def __post_init__(self) -> None:
        if self.steps < 0:
            raise ValueError(f"TrainConfig.steps must be >= 0, got {self.steps}")
        if self.updates_per_step < 0:
            raise ValueError(f"TrainConfig.updates_per_step must be >= 0, got {self.updates_per_step}")
        DDPGConfig.from_dict(self.ddpg)  # fails early on unknown keys
        if self.eval_laps < 0:
            raise ValueError(f"TrainConfig.eval_laps must be >= 0, got {self.eval_laps}")
        if self.critic_warmup_updates < 0:
            raise ValueError(f"TrainConfig.critic_warmup_updates must be >= 0, got {self.critic_warmup_updates}")

    def ddpg_config(self) -> DDPGConfig:
        d = {"seed": self.seed, "learning_starts": self.learning_starts, **self.ddpg}
        return DDPGConfig.from_dict(d)

    def shaping(self) -> rules.RewardShaping:
        """The reward shaping of this run (:class:`cosim.rules.RewardShaping`; all 0 = the paper's reward)."""
        return rules.RewardShaping(side=self.side_weight, track_pos=self.track_pos_weight,
                                   terminal=self.terminal_penalty)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class TrainResult:
    """What a run produced."""

    steps: int
    updates: int
    wall_s: float
    checkpoint: Path
    best_checkpoint: Path | None
    log_path: Path
    first_clean_lap_wall_s: float | None
    first_clean_lap_step: int | None
    updates_per_s: float
    env_share: float
    learn_share: float
    last_eval: dict[str, Any]
    best_eval: dict[str, Any]


# --------------------------------------------------------------------------------------------- helpers
def code_version() -> str:
    """``cosim.__version__`` plus the git commit (and ``-dirty``) when run from a git checkout."""
    root = Path(__file__).resolve().parent.parent
    if not (root / ".git").exists():  # an installed package (a venv inside a checkout is not the checkout)
        return COSIM_VERSION
    try:
        commit = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=root, capture_output=True,
                                text=True, timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, timeout=5, check=True).stdout.strip()
        return f"{COSIM_VERSION}+g{commit}{'-dirty' if dirty else ''}"
    except (OSError, subprocess.SubprocessError):
        return COSIM_VERSION


def _write_parquet_atomic(df: pd.DataFrame, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        df.to_parquet(tmp, index=False)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _write_json_atomic(obj: Any, path: Path) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    with os.fdopen(fd, "w") as f:
        json.dump(obj, f, indent=2, default=str)
    os.replace(tmp, path)


def _episode_seed(seed: int, episode: int) -> int:
    return (int(seed) * 1_000_003 + int(episode) * 7_919 + 17) % (2**31 - 1)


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


def _eval_score(e: dict[str, Any]) -> tuple[float, float]:
    """Order evaluations: clean laps first (whole laps before any off-road), then return."""
    return (math.floor(e["eval_laps"]), e["eval_return"])


# --------------------------------------------------------------------------------------------- across tracks
def shaped_reward(cfg: TrainConfig, reward: float, info: dict[str, Any], terminated: bool) -> float:
    """The env's step reward less the run's shaping terms (:func:`cosim.rules.shaped_reward`; all 0: unchanged)."""
    return rules.shaped_reward(reward, cfg.shaping(), float(info["speedX"]), float(info["angle"]),
                               float(info["trackPos"]), info["termination"] if terminated else "")


@dataclass
class TrackSets:
    """The training set (one scenario drawn per episode), and what is evaluated during training."""

    train: list[Scenario]
    heldout: list[Scenario]
    sampler: TrackSampler
    multi: bool  # a set rather than the single ``cfg.track``

    @classmethod
    def from_config(cls, cfg: TrainConfig) -> TrackSets:
        family = dict(cfg.family) or None
        if cfg.tracks:
            train = parse_track_set(cfg.tracks, family=family, source="--tracks", training=True)
        else:
            train = [load_scenario(cfg.track)]
        heldout = parse_track_set(cfg.heldout, family=family, source="--heldout") if cfg.heldout else []
        clash = {str(s.track) for s in train} & {str(s.track) for s in heldout}
        if clash:
            raise ScenarioError("--heldout", "heldout", f"tracks also in the training set: {sorted(clash)[:3]}")
        return cls(train, heldout, TrackSampler(train, cfg.seed), bool(cfg.tracks or cfg.heldout))

    def eval_sets(self, cfg: TrainConfig) -> dict[str, list[Scenario]]:
        """Name -> scenarios evaluated every ``eval_every`` steps: some training tracks and the held-out set."""
        sets = {"train": self.train[: max(cfg.eval_train_tracks, 1)]}
        if self.heldout:
            sets["heldout"] = self.heldout
        return sets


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


def _set_score(e: dict[str, Any]) -> tuple[float, float]:
    """Order evaluations across tracks: held-out (else training) completion rate, then speed share."""
    key = "heldout" if "heldout_completion" in e else "train"
    return (e[f"{key}_completion"], e[f"{key}_speed_share"])


# --------------------------------------------------------------------------------------------- exploration
class Exploration:
    """``eps * (OU noise + bias)``: the paper's OU process plus a throttle bias with random brake blocks."""

    def __init__(self, cfg: TrainConfig, ddpg_cfg: DDPGConfig, rng: np.random.Generator) -> None:
        self.cfg = cfg
        self.rng = rng
        self.ou = OrnsteinUhlenbeckNoise(ddpg_cfg.action_dim, ddpg_cfg.ou_theta, ddpg_cfg.ou_sigma,
                                         ddpg_cfg.ou_mu, ddpg_cfg.ou_dt, seed=int(rng.integers(2**31 - 1)))
        self.brake_left = 0

    def reset(self) -> None:
        self.ou.reset()
        self.brake_left = 0

    def eps(self, step: int) -> float:
        c = self.cfg
        if c.eps_decay_steps <= 0:
            return c.eps_end
        frac = min(1.0, step / c.eps_decay_steps)
        return c.eps_start + frac * (c.eps_end - c.eps_start)

    def sample(self, step: int) -> np.ndarray:
        n = self.ou.sample()
        if self.brake_left > 0:
            self.brake_left -= 1
            bias = -self.cfg.throttle_bias
        else:
            if self.rng.random() < self.cfg.brake_prob:
                self.brake_left = self.cfg.brake_block
            bias = self.cfg.throttle_bias
        n[1] += bias
        return (self.eps(step) * n).astype(np.float32)


# --------------------------------------------------------------------------------------------- training
class _Window(TypedDict):
    """Counters of one logging window (``log_every`` env steps) of :func:`train`."""

    t0: float  # perf_counter at the window's start [s]
    env: float  # time in the environment [s]
    learn: float  # time in learner updates [s]
    steps: int
    updates: int
    q: list[float]  # per-update q_mean
    cl: list[float]  # per-update critic loss
    al: list[float]  # per-update actor loss


def _metadata(cfg: TrainConfig, learner: DDPG, step: int, extra: dict[str, Any]) -> CheckpointMetadata:
    return CheckpointMetadata(
        obs_layout=observation_layout(), obs_normalisation=normalisation(),
        hyperparameters=learner.config.to_dict(), training_track=cfg.tracks or cfg.track, seed=cfg.seed, steps=step,
        code_version=code_version(), extra={"train_config": cfg.to_dict(), **extra},
    )


def train(cfg: TrainConfig, out: Path, resume: Path | None = None) -> TrainResult:
    """Train for ``cfg.steps`` env steps in total (a resume continues the count); write into ``out``.

    ``out`` receives ``checkpoint.pt`` (learner, latest), ``final.pt`` (learner at the end), ``best.pt``
    (best greedy evaluation), ``log.parquet`` and ``summary.json``.
    """
    from tqdm import tqdm

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    set_num_threads(cfg.num_threads)

    rows: list[dict[str, Any]] = []
    step, wall_offset, episode = 0, 0.0, 0
    first_clean: tuple[float, int] | None = None
    best_eval: dict[str, Any] = {}
    if resume is not None:
        learner, meta = load_learner(resume, expected_obs_layout=observation_layout(), num_threads=cfg.num_threads,
                                     flush_subnormals=not cfg.exact_subnormals)
        step = int(meta.steps)
        ex = meta.extra or {}
        wall_offset = float(ex.get("wall_s", 0.0))
        episode = int(ex.get("episodes", 0))
        if ex.get("first_clean_lap_wall_s") is not None:
            first_clean = (float(ex["first_clean_lap_wall_s"]), int(ex["first_clean_lap_step"]))
        best_eval = dict(ex.get("best_eval") or {})
        for log_path in (Path(resume).parent / LOG_NAME, out / LOG_NAME):
            if log_path.is_file():
                prev = pd.read_parquet(log_path)
                rows = prev[prev["step"] <= step].to_dict("records")
                break
    else:
        learner = DDPG(cfg.ddpg_config(), num_threads=cfg.num_threads, flush_subnormals=not cfg.exact_subnormals)
        if cfg.init_actor:
            init, _meta = load_checkpoint(cfg.init_actor, expected_obs_layout=observation_layout(), as_inference=False)
            assert isinstance(init, torch.nn.Module)
            learner.actor.load_state_dict(init.state_dict())
            learner.actor_target.load_state_dict(init.state_dict())
    # every random stream is seeded from (seed, step at which this run segment starts)
    seg_seed = [int(cfg.seed), int(step)]
    torch.manual_seed(int(np.random.SeedSequence(seg_seed).generate_state(1)[0]))
    np.random.seed(int(np.random.SeedSequence([*seg_seed, 1]).generate_state(1)[0]))  # noqa: NPY002 - also seed legacy global users
    rng = np.random.default_rng(np.random.SeedSequence([*seg_seed, 2]))
    learner.buffer.rng = np.random.default_rng(np.random.SeedSequence([*seg_seed, 3]))
    explore = Exploration(cfg, learner.config, rng)

    sets = TrackSets.from_config(cfg)

    def open_env(scn: Scenario) -> LoopTrackEnv:
        """The training env on one scenario (episodes cut at ``episode_s``)."""
        e = LoopTrackEnv(scn, random_start=cfg.random_start, reuse_sumo=cfg.reuse_sumo)
        if cfg.episode_s > 0:
            e.scenario = e.scenario.with_overrides(duration_s=min(cfg.episode_s, e.scenario.duration_s))
        return e

    env_track = sets.train[0].name
    env = open_env(sets.train[0])

    def env_for(episode: int) -> LoopTrackEnv:
        """The env of an episode's drawn track: the running one when the track is the same."""
        nonlocal env, env_track
        scn = sets.sampler.draw(episode)
        if scn.name != env_track:
            env.close()
            env, env_track = open_env(scn), scn.name
        return env

    t_start = time.perf_counter()
    t_env = t_learn = 0.0
    win: _Window = {"t0": t_start, "env": 0.0, "learn": 0.0, "steps": 0, "updates": 0, "q": [], "cl": [], "al": []}
    update_credit = 0.0
    last_eval: dict[str, Any] = {}
    ckpt_path, best_path, log_path = out / CKPT_NAME, out / BEST_NAME, out / LOG_NAME

    def wall() -> float:
        return wall_offset + time.perf_counter() - t_start

    def extra() -> dict[str, Any]:
        return {"wall_s": wall(), "episodes": episode, "updates": learner.updates,
                "first_clean_lap_wall_s": first_clean[0] if first_clean else None,
                "first_clean_lap_step": first_clean[1] if first_clean else None,
                "best_eval": best_eval, "last_eval": last_eval,
                "env_time_s": t_env, "learn_time_s": t_learn}

    def checkpoint(path: Path) -> None:
        save_checkpoint(path, learner, _metadata(cfg, learner, step, extra()))
        _write_parquet_atomic(pd.DataFrame(rows), log_path)

    def run_eval() -> None:
        if sets.multi:
            run_set_eval()
            return
        nonlocal first_clean, best_eval, last_eval
        e = evaluate(learner, cfg.track, seed=cfg.seed, duration_s=cfg.eval_duration_s)
        w = wall()
        if e["clean_lap"] and first_clean is None:
            first_clean = (w, step)
        last_eval = e
        rows.append({"kind": "eval", "step": step, "wall_s": w, "updates": learner.updates, **e})
        if not best_eval or _eval_score(e) > _eval_score(best_eval):
            best_eval = {**e, "step": step, "wall_s": w}
            save_checkpoint(best_path, learner, _metadata(cfg, learner, step, extra()))

    def run_set_eval() -> None:
        """Across tracks: evaluate on training tracks and the held-out set; best = held-out completion."""
        nonlocal first_clean, best_eval, last_eval
        e: dict[str, Any] = {}
        for name, scns in sets.eval_sets(cfg).items():
            per_track, agg = evaluate_set(learner, cfg, scns, name, cfg.seed)
            w = wall()
            rows.extend({"kind": "eval", "step": step, "wall_s": w, "updates": learner.updates, **r}
                        for r in per_track)
            rows.append({"kind": "eval_set", "step": step, "wall_s": w, "updates": learner.updates, **agg})
            e.update({f"{name}_{k}": v for k, v in agg.items() if k != "set"})
        w = wall()
        key = "heldout" if sets.heldout else "train"
        if first_clean is None and e[f"{key}_completion"] >= 0.9:
            first_clean = (w, step)
        last_eval = {**e, "step": step, "wall_s": w}
        if not best_eval or _set_score(e) > _set_score(best_eval):
            best_eval = last_eval
            save_checkpoint(best_path, learner, _metadata(cfg, learner, step, extra()))

    bar = tqdm(total=cfg.steps, initial=min(step, cfg.steps), disable=not cfg.progress, unit="step",
               dynamic_ncols=True, mininterval=2.0)
    t0 = time.perf_counter()
    obs, _info = env_for(episode).reset(seed=_episode_seed(cfg.seed, episode))
    explore.reset()
    t_env += time.perf_counter() - t0
    ep_ret, ep_len, ep_t0 = 0.0, 0, wall()
    out_of_time = False
    try:
        while step < cfg.steps and not out_of_time:
            # act
            if step < cfg.random_steps:
                action = np.clip(explore.sample(0), -1.0, 1.0)
            else:
                action = np.clip(learner.act(obs) + explore.sample(step), -1.0, 1.0)
            # environment
            t0 = time.perf_counter()
            next_obs, reward, terminated, truncated, info = env.step(action)
            reward = shaped_reward(cfg, reward, info, terminated)
            dt = time.perf_counter() - t0
            t_env += dt
            win["env"] += dt
            learner.observe(obs, action, reward, next_obs, terminated)
            obs = next_obs
            ep_ret += reward
            ep_len += 1
            step += 1
            win["steps"] += 1
            # learn
            if learner.ready():
                update_credit += cfg.updates_per_step
                t0 = time.perf_counter()
                while update_credit >= 1.0:
                    update_credit -= 1.0
                    m = learner.update(train_actor=learner.updates >= cfg.critic_warmup_updates)
                    win["q"].append(m["q_mean"])
                    win["cl"].append(m["critic_loss"])
                    win["al"].append(m["actor_loss"])
                    win["updates"] += 1
                dt = time.perf_counter() - t0
                t_learn += dt
                win["learn"] += dt
            # greedy evaluation, side-effect free: the training env (its SUMO, its episode) is left as it is,
            # the evaluation's own SUMO runs over TraCI beside it (libsumo holds one simulation per process).
            # The last step's evaluation is the final one below.
            if cfg.eval_every and step % cfg.eval_every == 0 and step < cfg.steps:
                run_eval()
            # episode end
            if terminated or truncated:
                rows.append({"kind": "episode", "step": step, "wall_s": wall(), "updates": learner.updates,
                             "episode": episode, "track": env_track, "return": ep_ret, "length": ep_len, "laps": float(info["laps"]),
                             "progress_m": float(info["progress_m"]),
                             "termination": info["termination"] if terminated else "time_limit",
                             "offroad": bool(info["offroad"]), "episode_wall_s": wall() - ep_t0})
                episode += 1
                out_of_time = cfg.max_wall_s > 0 and wall() >= cfg.max_wall_s
                if out_of_time:
                    break
                t0 = time.perf_counter()
                obs, _info = env_for(episode).reset(seed=_episode_seed(cfg.seed, episode))
                explore.reset()
                dt = time.perf_counter() - t0
                t_env += dt
                win["env"] += dt
                ep_ret, ep_len, ep_t0 = 0.0, 0, wall()
            # update window
            if step % cfg.log_every == 0:
                now = time.perf_counter()
                span = max(now - win["t0"], 1e-9)
                rows.append({"kind": "window", "step": step, "wall_s": wall(), "updates": learner.updates,
                             "q_mean": float(np.mean(win["q"])) if win["q"] else float("nan"),
                             "critic_loss": float(np.mean(win["cl"])) if win["cl"] else float("nan"),
                             "actor_loss": float(np.mean(win["al"])) if win["al"] else float("nan"),
                             "updates_per_s": win["updates"] / span, "env_steps_per_s": win["steps"] / span,
                             "learn_updates_per_s": win["updates"] / win["learn"] if win["learn"] else float("nan"),
                             "env_share": win["env"] / span, "learn_share": win["learn"] / span,
                             "eps": explore.eps(step)})
                bar.set_postfix_str(
                    f"Q {rows[-1]['q_mean']:.2f} ups {rows[-1]['updates_per_s']:.0f} ep {episode} "
                    f"laps {last_eval.get('eval_laps', float('nan')):.2f}", refresh=False)
                win = {"t0": now, "env": 0.0, "learn": 0.0, "steps": 0, "updates": 0, "q": [], "cl": [], "al": []}
            if cfg.checkpoint_every and step % cfg.checkpoint_every == 0:
                checkpoint(ckpt_path)
            bar.update(1)
    finally:
        bar.close()
        env.close()
    run_eval()  # the training env is closed by now
    checkpoint(ckpt_path)
    checkpoint(out / FINAL_NAME)
    seg_wall = time.perf_counter() - t_start
    result = TrainResult(
        steps=step, updates=learner.updates, wall_s=wall(), checkpoint=out / FINAL_NAME,
        best_checkpoint=best_path if best_path.exists() else None, log_path=log_path,
        first_clean_lap_wall_s=first_clean[0] if first_clean else None,
        first_clean_lap_step=first_clean[1] if first_clean else None,
        updates_per_s=(learner.updates / t_learn) if t_learn else float("nan"),
        env_share=t_env / seg_wall if seg_wall else float("nan"),
        learn_share=t_learn / seg_wall if seg_wall else float("nan"),
        last_eval=last_eval, best_eval=best_eval,
    )
    _write_json_atomic({**dataclasses.asdict(result), "config": cfg.to_dict(), "code_version": code_version(),
                        "segment_wall_s": seg_wall, "resumed_from": str(resume) if resume else None},
                       out / SUMMARY_NAME)
    return result


# --------------------------------------------------------------------------------------------- CLI
def cmd_train(args: argparse.Namespace) -> int:
    """``cosim train``: bad arguments are one line and exit 2 before anything runs; a full disk or a folder
    that cannot be written mid-run is one line and exit 1, with the last checkpoint kept."""
    from agents.ddpg import CheckpointError
    from cosim.runner import check_writable

    try:
        ddpg_over = json.loads(args.ddpg) if args.ddpg else {}
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"--ddpg: not JSON ({exc.msg} at character {exc.pos})") from None
    if not isinstance(ddpg_over, dict):
        raise CheckpointError(f"--ddpg: expected a JSON object like '{{\"batch_size\": 64}}' (got {args.ddpg!r})")
    try:
        cfg = _train_config(args, ddpg_over)
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"cosim train: {exc}") from None
    check_writable(Path(args.out))
    try:
        res = train(cfg, Path(args.out), resume=Path(args.resume) if args.resume else None)
    except OSError as exc:
        kept = Path(args.out) / CKPT_NAME
        print(f"cosim: error: writing to {args.out} failed: {exc.strerror or exc}; the last checkpoint is "
              f"{kept if kept.is_file() else 'not written yet'} (free space, then --resume {kept})", file=sys.stderr)
        return 1
    return _report(res)


def _train_config(args: argparse.Namespace, ddpg_over: dict[str, Any]) -> TrainConfig:
    return TrainConfig(
        track=args.track, steps=args.steps, seed=args.seed, random_start=not args.fixed_start,
        episode_s=args.episode_s, random_steps=args.random_steps, learning_starts=args.learning_starts,
        updates_per_step=args.updates_per_step, throttle_bias=args.throttle_bias, brake_prob=args.brake_prob,
        eps_start=args.eps_start, eps_end=args.eps_end, eps_decay_steps=args.eps_decay_steps,
        eval_every=args.eval_every, log_every=args.log_every, checkpoint_every=args.checkpoint_every,
        num_threads=args.num_threads, exact_subnormals=args.exact_subnormals, reuse_sumo=not args.slow_reset,
        progress=not args.no_progress, ddpg=ddpg_over,
        **_multitrack_args(args),
    )


def _report(res: TrainResult) -> int:
    fc = f"{res.first_clean_lap_wall_s:.0f} s (step {res.first_clean_lap_step})" if res.first_clean_lap_wall_s \
        is not None else "never"
    print(f"steps {res.steps}  updates {res.updates}  wall {res.wall_s:.0f} s  updates/s {res.updates_per_s:.0f}  "
          f"env share {res.env_share:.1%}  learn share {res.learn_share:.1%}  first clean lap {fc}")
    print(f"last eval: {res.last_eval}")
    print(f"best eval: {res.best_eval}")
    print(f"wrote {res.checkpoint}, {res.best_checkpoint}, {res.log_path}")
    return 0


def _multitrack_args(args: argparse.Namespace) -> dict[str, Any]:
    """The TrainConfig fields of training across tracks and of reward shaping, from the CLI."""
    family = json.loads(args.family) if args.family else {}
    if not isinstance(family, dict):
        raise ScenarioError("--family", "family", f"expected a JSON object (got {args.family!r})")
    return {"tracks": args.tracks, "heldout": args.heldout, "eval_train_tracks": args.eval_train_tracks,
            "family": {k: tuple(v) if isinstance(v, list) else v for k, v in family.items()},
            "eval_laps": args.eval_laps, "max_wall_s": args.max_wall_s, "side_weight": args.side_weight,
            "track_pos_weight": args.track_pos_weight, "terminal_penalty": args.terminal_penalty,
            "init_actor": str(args.init_actor or ""), "critic_warmup_updates": args.critic_warmup}


def _add_multitrack_options(p: argparse.ArgumentParser, d: TrainConfig) -> None:
    g = p.add_argument_group("training across tracks and reward shaping")
    g.add_argument("--tracks", default=d.tracks,
                   help="training set drawn per episode, e.g. gen:0-499,oval_empty (see agents.track_sets)")
    g.add_argument("--heldout", default=d.heldout, help="held-out set evaluated during training, e.g. gen:100000-100019")
    g.add_argument("--eval-train-tracks", type=int, default=d.eval_train_tracks,
                   help="training tracks evaluated beside the held-out set (default %(default)s)")
    g.add_argument("--family", default="", help='generated-track family overrides, JSON, e.g. \'{"min_radius_m": [10, 20]}\'')
    g.add_argument("--eval-laps", type=float, default=d.eval_laps, help="stop evaluations after this many laps")
    g.add_argument("--max-wall-s", type=float, default=d.max_wall_s,
                   help="stop training after this much wall time [s], evaluations included (0 = no limit)")
    g.add_argument("--side-weight", type=float, default=d.side_weight)
    g.add_argument("--track-pos-weight", type=float, default=d.track_pos_weight)
    g.add_argument("--terminal-penalty", type=float, default=d.terminal_penalty)
    g.add_argument("--init-actor", type=Path, default=None,
                   help="fine-tune: initialise the actor (and its target) from this checkpoint, e.g. the DAgger policy")
    g.add_argument("--critic-warmup", type=cliargs.nonneg_int, default=d.critic_warmup_updates,
                   help="fine-tune: the first this many updates train the critic only (default %(default)s)")


def add_train_command(sub: argparse._SubParsersAction) -> None:
    """Register ``cosim train`` on the CLI's subparsers."""
    d = TrainConfig()
    p = sub.add_parser("train", help="train the DDPG policy on an empty looped track")
    p.add_argument("--track", default=d.track, help="training scenario (default %(default)s)")
    p.add_argument("--steps", type=cliargs.nonneg_int, default=d.steps, help="total env steps (default %(default)s)")
    p.add_argument("--seed", type=cliargs.seed, default=d.seed)
    p.add_argument("--out", type=Path, required=True, help="output folder (checkpoints, log.parquet)")
    p.add_argument("--resume", type=Path, default=None, help="learner checkpoint to continue from")
    p.add_argument("--fixed-start", action="store_true", help="always start at the scenario's start")
    p.add_argument("--episode-s", type=cliargs.nonneg_float, default=d.episode_s, help="training episode cut [s], 0 = scenario's")
    p.add_argument("--random-steps", type=cliargs.nonneg_int, default=d.random_steps)
    p.add_argument("--learning-starts", type=cliargs.nonneg_int, default=d.learning_starts)
    p.add_argument("--updates-per-step", type=cliargs.nonneg_float, default=d.updates_per_step)
    p.add_argument("--throttle-bias", type=cliargs.unit_float, default=d.throttle_bias)
    p.add_argument("--brake-prob", type=cliargs.unit_float, default=d.brake_prob)
    p.add_argument("--eps-start", type=cliargs.nonneg_float, default=d.eps_start)
    p.add_argument("--eps-end", type=cliargs.nonneg_float, default=d.eps_end)
    p.add_argument("--eps-decay-steps", type=cliargs.nonneg_int, default=d.eps_decay_steps)
    p.add_argument("--eval-every", type=cliargs.nonneg_int, default=d.eval_every)
    p.add_argument("--log-every", type=cliargs.positive_int, default=d.log_every)
    p.add_argument("--checkpoint-every", type=cliargs.nonneg_int, default=d.checkpoint_every)
    p.add_argument("--num-threads", type=cliargs.threads, default=d.num_threads)
    p.add_argument("--exact-subnormals", action="store_true",
                   help="exact IEEE subnormal floats in the learner updates (how ddpg_oval.pt was trained; "
                        "10-20x slower after a few thousand updates); default: flushed to 0")
    p.add_argument("--slow-reset", action="store_true", help="restart SUMO at every episode")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--ddpg", default="", help='JSON overrides of DDPGConfig, e.g. \'{"batch_size": 64}\'')
    _add_multitrack_options(p, d)
    p.set_defaults(func=cmd_train)
