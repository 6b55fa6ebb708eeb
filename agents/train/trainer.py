"""The training loop as a class whose steps read top to bottom, as in SB3: :meth:`Trainer.learn` is a loop of
:meth:`~Trainer.collect` (one env step), :meth:`~Trainer.update` (the learner updates owed),
:meth:`~Trainer.evaluate` (greedy, side-effect free) and :meth:`~Trainer.checkpoint`; :func:`train` runs it."""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd
import torch

from agents.ddpg import CheckpointMetadata, save_checkpoint, set_num_threads
from agents.train.checkpoints import (
    BEST_NAME,
    CKPT_NAME,
    FINAL_NAME,
    LOG_NAME,
    SUMMARY_NAME,
    code_version,
    metadata,
    new_start,
    resumed_start,
    write_json_atomic,
)
from agents.train.config import TrainConfig
from agents.train.evaluation import eval_score, evaluate, evaluate_set, set_score
from agents.train.exploration import Exploration, episode_seed
from agents.train.tracks import TrackSets
from cosim import rules
from cosim.env import LoopTrackEnv
from cosim.runner import write_parquet_atomic
from cosim.scenario import Scenario

if TYPE_CHECKING:
    from tqdm import tqdm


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


def shaped_reward(cfg: TrainConfig, reward: float, info: dict[str, Any], terminated: bool) -> float:
    """The env's step reward less the run's shaping terms (:func:`cosim.rules.shaped_reward`; all 0: unchanged)."""
    return rules.shaped_reward(reward, cfg.shaping(), float(info["speedX"]), float(info["angle"]),
                               float(info["trackPos"]), info["termination"] if terminated else "")


@dataclass
class Window:
    """Counters of one logging window (``log_every`` env steps) and the log row they give."""

    t0: float  # perf_counter at the window's start [s]
    env: float = 0.0  # time in the environment [s]
    learn: float = 0.0  # time in learner updates [s]
    steps: int = 0
    updates: int = 0
    q: list[float] = field(default_factory=list)  # per-update q_mean
    cl: list[float] = field(default_factory=list)  # per-update critic loss
    al: list[float] = field(default_factory=list)  # per-update actor loss

    def add_update(self, m: dict[str, float]) -> None:
        self.q.append(m["q_mean"])
        self.cl.append(m["critic_loss"])
        self.al.append(m["actor_loss"])
        self.updates += 1

    def row(self, now: float) -> dict[str, float]:
        """Mean Q and losses of the window's updates, its rates, and the shares of wall time in env and learner."""
        span = max(now - self.t0, 1e-9)
        return {"q_mean": float(np.mean(self.q)) if self.q else float("nan"),
                "critic_loss": float(np.mean(self.cl)) if self.cl else float("nan"),
                "actor_loss": float(np.mean(self.al)) if self.al else float("nan"),
                "updates_per_s": self.updates / span, "env_steps_per_s": self.steps / span,
                "learn_updates_per_s": self.updates / self.learn if self.learn else float("nan"),
                "env_share": self.env / span, "learn_share": self.learn / span}


class Trainer:
    """One run segment: train up to ``cfg.steps`` env steps in total (a resume continues the count) into ``out``.

    ``out`` receives ``checkpoint.pt`` (learner, latest), ``final.pt`` (learner at the end), ``best.pt``
    (best greedy evaluation), ``log.parquet`` and ``summary.json``.
    """

    def __init__(self, cfg: TrainConfig, out: Path, resume: Path | None = None) -> None:
        self.cfg, self.out, self.resume = cfg, Path(out), resume
        self.out.mkdir(parents=True, exist_ok=True)
        set_num_threads(cfg.num_threads)
        start = resumed_start(cfg, resume, self.out) if resume is not None else new_start(cfg)
        self.learner = start.learner
        self.step, self.episode, self.wall_offset = start.step, start.episode, start.wall_offset
        self.first_clean, self.best_eval, self.rows = start.first_clean, start.best_eval, start.rows
        self.last_eval: dict[str, Any] = {}
        self.explore = Exploration(cfg, self.learner.config, self._seed_streams())
        self.sets = TrackSets.from_config(cfg)
        self.env_track = self.sets.train[0].name
        self.env = self._open_env(self.sets.train[0])
        self.ckpt_path, self.best_path, self.log_path = self.out / CKPT_NAME, self.out / BEST_NAME, self.out / LOG_NAME
        self.t_start = time.perf_counter()
        self.t_env = self.t_learn = 0.0
        self.win = Window(self.t_start)
        self.update_credit = 0.0
        # the training episode in progress
        self.obs = np.zeros(0, np.float32)
        self.ep_ret, self.ep_len, self.ep_t0 = 0.0, 0, 0.0

    # ------------------------------------------------------------------------------------------ the loop
    def learn(self) -> TrainResult:
        """Train until ``cfg.steps`` (or ``max_wall_s``, at an episode's end); then a final evaluation and checkpoint."""
        from tqdm import tqdm

        cfg = self.cfg
        bar = tqdm(total=cfg.steps, initial=min(self.step, cfg.steps), disable=not cfg.progress, unit="step",
                   dynamic_ncols=True, mininterval=2.0)
        self._reset_episode(in_window=False)
        try:
            while self.step < cfg.steps:
                terminated, truncated, info = self.collect()
                self.update()
                if cfg.eval_every and self.step % cfg.eval_every == 0 and self.step < cfg.steps:
                    self.evaluate()  # the last step's evaluation is the final one below
                if terminated or truncated:
                    self._end_episode(terminated, info)
                    if cfg.max_wall_s > 0 and self.wall() >= cfg.max_wall_s:
                        break
                    self._reset_episode()
                if self.step % cfg.log_every == 0:
                    self._log_window(bar)
                if cfg.checkpoint_every and self.step % cfg.checkpoint_every == 0:
                    self.checkpoint(self.ckpt_path)
                bar.update(1)
        finally:
            bar.close()
            self.env.close()
        self.evaluate()  # the training env is closed by now
        self.checkpoint(self.ckpt_path)
        self.checkpoint(self.out / FINAL_NAME)
        return self._result()

    def collect(self) -> tuple[bool, bool, dict[str, Any]]:
        """One env step with exploration (the actor unused during ``random_steps``); the transition is stored
        (a time-limit truncation with done = 0, so that its target bootstraps)."""
        cfg, learner = self.cfg, self.learner
        if self.step < cfg.random_steps:
            action = np.clip(self.explore.sample(0), -1.0, 1.0)
        else:
            action = np.clip(learner.act(self.obs) + self.explore.sample(self.step), -1.0, 1.0)
        t0 = time.perf_counter()
        next_obs, reward, terminated, truncated, info = self.env.step(action)
        reward = shaped_reward(cfg, reward, info, terminated)
        dt = time.perf_counter() - t0
        self.t_env += dt
        self.win.env += dt
        learner.observe(self.obs, action, reward, next_obs, terminated)
        self.obs = next_obs
        self.ep_ret += reward
        self.ep_len += 1
        self.step += 1
        self.win.steps += 1
        return terminated, truncated, info

    def update(self) -> None:
        """The learner updates owed once the buffer is ready: ``updates_per_step`` per env step, fractions carried;
        during ``critic_warmup_updates`` the critic only."""
        cfg, learner = self.cfg, self.learner
        if not learner.ready():
            return
        self.update_credit += cfg.updates_per_step
        t0 = time.perf_counter()
        while self.update_credit >= 1.0:
            self.update_credit -= 1.0
            self.win.add_update(learner.update(train_actor=learner.updates >= cfg.critic_warmup_updates))
        dt = time.perf_counter() - t0
        self.t_learn += dt
        self.win.learn += dt

    def evaluate(self) -> None:
        """Greedy evaluation on its own SUMO (over TraCI, libsumo holding the training one): the training env,
        its simulation and its episode are left as they are, so evaluating never changes the training."""
        if self.sets.multi:
            self._evaluate_sets()
        else:
            self._evaluate_track()

    def checkpoint(self, path: Path) -> None:
        """Save the learner (atomically) with the run's progress, and the log so far."""
        save_checkpoint(path, self.learner, self._metadata())
        write_parquet_atomic(pd.DataFrame(self.rows), self.log_path)

    # ------------------------------------------------------------------------------------------ episodes
    def _seed_streams(self) -> np.random.Generator:
        """Seed every random stream from (seed, step at which this run segment starts); the exploration's."""
        seg_seed = [int(self.cfg.seed), int(self.step)]
        torch.manual_seed(int(np.random.SeedSequence(seg_seed).generate_state(1)[0]))
        np.random.seed(int(np.random.SeedSequence([*seg_seed, 1]).generate_state(1)[0]))  # noqa: NPY002 - also seed legacy global users
        rng = np.random.default_rng(np.random.SeedSequence([*seg_seed, 2]))
        self.learner.buffer.rng = np.random.default_rng(np.random.SeedSequence([*seg_seed, 3]))
        return rng

    def _open_env(self, scn: Scenario) -> LoopTrackEnv:
        """The training env on one scenario (episodes cut at ``episode_s``)."""
        e = LoopTrackEnv(scn, random_start=self.cfg.random_start, reuse_sumo=self.cfg.reuse_sumo)
        if self.cfg.episode_s > 0:
            e.scenario = e.scenario.with_overrides(duration_s=min(self.cfg.episode_s, e.scenario.duration_s))
        return e

    def _env_for(self, episode: int) -> LoopTrackEnv:
        """The env of an episode's drawn track: the running one when the track is the same."""
        scn = self.sets.sampler.draw(episode)
        if scn.name != self.env_track:
            self.env.close()
            self.env, self.env_track = self._open_env(scn), scn.name
        return self.env

    def _reset_episode(self, in_window: bool = True) -> None:
        """Start training episode ``self.episode`` (its env seed from the run's seed)."""
        t0 = time.perf_counter()
        self.obs, _info = self._env_for(self.episode).reset(seed=episode_seed(self.cfg.seed, self.episode))
        self.explore.reset()
        dt = time.perf_counter() - t0
        self.t_env += dt
        if in_window:
            self.win.env += dt
        self.ep_ret, self.ep_len, self.ep_t0 = 0.0, 0, self.wall()

    def _end_episode(self, terminated: bool, info: dict[str, Any]) -> None:
        self.rows.append(self._row("episode", self.wall(), {
            "episode": self.episode, "track": self.env_track, "return": self.ep_ret, "length": self.ep_len,
            "laps": float(info["laps"]), "progress_m": float(info["progress_m"]),
            "termination": info["termination"] if terminated else "time_limit",
            "offroad": bool(info["offroad"]), "episode_wall_s": self.wall() - self.ep_t0}))
        self.episode += 1

    # ------------------------------------------------------------------------------------------ evaluations
    def _evaluate_track(self) -> None:
        """One greedy episode on ``cfg.track``; the best keeps clean laps first, then return."""
        cfg = self.cfg
        e = evaluate(self.learner, cfg.track, seed=cfg.seed, duration_s=cfg.eval_duration_s)
        w = self.wall()
        if e["clean_lap"] and self.first_clean is None:
            self.first_clean = (w, self.step)
        self.last_eval = e
        self.rows.append(self._row("eval", w, e))
        if not self.best_eval or eval_score(e) > eval_score(self.best_eval):
            self._keep_best({**e, "step": self.step, "wall_s": w})

    def _evaluate_sets(self) -> None:
        """Across tracks: some training tracks and the held-out set; the best keeps held-out completion first."""
        cfg = self.cfg
        e: dict[str, Any] = {}
        for name, scns in self.sets.eval_sets(cfg).items():
            per_track, agg = evaluate_set(self.learner, cfg, scns, name, cfg.seed)
            w = self.wall()
            self.rows.extend(self._row("eval", w, r) for r in per_track)
            self.rows.append(self._row("eval_set", w, agg))
            e.update({f"{name}_{k}": v for k, v in agg.items() if k != "set"})
        w = self.wall()
        key = "heldout" if self.sets.heldout else "train"
        if self.first_clean is None and e[f"{key}_completion"] >= 0.9:
            self.first_clean = (w, self.step)
        self.last_eval = {**e, "step": self.step, "wall_s": w}
        if not self.best_eval or set_score(e) > set_score(self.best_eval):
            self._keep_best(self.last_eval)

    def _keep_best(self, e: dict[str, Any]) -> None:
        self.best_eval = e
        save_checkpoint(self.best_path, self.learner, self._metadata())

    # ------------------------------------------------------------------------------------------ records
    def wall(self) -> float:
        """Wall time of the run [s], earlier segments included."""
        return self.wall_offset + time.perf_counter() - self.t_start

    def _row(self, kind: str, wall_s: float, fields: dict[str, Any]) -> dict[str, Any]:
        return {"kind": kind, "step": self.step, "wall_s": wall_s, "updates": self.learner.updates, **fields}

    def _log_window(self, bar: tqdm) -> None:
        now = time.perf_counter()
        row = self._row("window", self.wall(), {**self.win.row(now), "eps": self.explore.eps(self.step)})
        self.rows.append(row)
        bar.set_postfix_str(
            f"Q {row['q_mean']:.2f} ups {row['updates_per_s']:.0f} ep {self.episode} "
            f"laps {self.last_eval.get('eval_laps', float('nan')):.2f}", refresh=False)
        self.win = Window(now)

    def _progress(self) -> dict[str, Any]:
        """The run's progress, saved with each checkpoint (what a resume continues from)."""
        fc = self.first_clean
        return {"wall_s": self.wall(), "episodes": self.episode, "updates": self.learner.updates,
                "first_clean_lap_wall_s": fc[0] if fc else None, "first_clean_lap_step": fc[1] if fc else None,
                "best_eval": self.best_eval, "last_eval": self.last_eval,
                "env_time_s": self.t_env, "learn_time_s": self.t_learn}

    def _metadata(self) -> CheckpointMetadata:
        return metadata(self.cfg, self.learner, self.step, self._progress())

    def _result(self) -> TrainResult:
        """The run's result, also written to ``summary.json`` with the config and the code version."""
        seg_wall = time.perf_counter() - self.t_start
        fc, out = self.first_clean, self.out
        result = TrainResult(
            steps=self.step, updates=self.learner.updates, wall_s=self.wall(), checkpoint=out / FINAL_NAME,
            best_checkpoint=self.best_path if self.best_path.exists() else None, log_path=self.log_path,
            first_clean_lap_wall_s=fc[0] if fc else None, first_clean_lap_step=fc[1] if fc else None,
            updates_per_s=(self.learner.updates / self.t_learn) if self.t_learn else float("nan"),
            env_share=self.t_env / seg_wall if seg_wall else float("nan"),
            learn_share=self.t_learn / seg_wall if seg_wall else float("nan"),
            last_eval=self.last_eval, best_eval=self.best_eval,
        )
        write_json_atomic({**dataclasses.asdict(result), "config": self.cfg.to_dict(), "code_version": code_version(),
                           "segment_wall_s": seg_wall, "resumed_from": str(self.resume) if self.resume else None},
                          out / SUMMARY_NAME)
        return result


def train(cfg: TrainConfig, out: Path, resume: Path | None = None) -> TrainResult:
    """Train for ``cfg.steps`` env steps in total (a resume continues the count); write into ``out``.

    ``out`` receives ``checkpoint.pt`` (learner, latest), ``final.pt`` (learner at the end), ``best.pt``
    (best greedy evaluation), ``log.parquet`` and ``summary.json``.
    """
    return Trainer(cfg, out, resume).learn()
