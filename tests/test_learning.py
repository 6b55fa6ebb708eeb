"""DDPG learning tests (marker ``learning``; run with ``pytest -m learning``) and checks of the shipped policy.

* :func:`test_short_training_beats_untrained`: trains for a short budget; fails for a learner that does not
  learn (see its docstring);
* :func:`test_shipped_policy_laps_oval`: the shipped policy's lap criteria on ``oval_empty``;
* :func:`test_log_has_figure4_columns` and :func:`test_resume_continues_steps_and_log`: the training log
  and resuming;
* :func:`test_training_is_deterministic`: a config and seed fix the log and the weights (with the learner's
  subnormal flushing, the default);
* :func:`test_restart_in_place_matches_full_reset`: the SUMO-restart-free episode reset used in training.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from agents.ddpg import DDPG, load_checkpoint, load_learner
from agents.train import LOG_NAME, TrainConfig, train
from cosim.env import LoopTrackEnv
from cosim.observation import observation_layout

pytestmark = pytest.mark.learning

SPEED_LIMIT_OVAL = 25.0  # [m/s], oval_empty's speed limit

EVAL_SEEDS = (101, 202, 303, 404)


def _greedy_returns(policy, seeds=EVAL_SEEDS, episode_s: float = 40.0) -> list[float]:  # noqa: ANN001
    """Greedy returns from random starts on the oval (episodes cut at ``episode_s``)."""
    env = LoopTrackEnv("oval_empty", random_start=True)
    env.scenario = env.scenario.with_overrides(duration_s=episode_s)
    out = []
    try:
        for sd in seeds:
            obs, _ = env.reset(seed=sd)
            ret = 0.0
            while True:
                obs, r, term, trunc, _ = env.step(policy(obs))
                ret += r
                if term or trunc:
                    break
            out.append(ret)
    finally:
        env.close()
    return out


def _small_cfg(steps: int, **kw) -> TrainConfig:  # noqa: ANN003
    base = dict(track="oval_empty", steps=steps, seed=0, random_steps=500, learning_starts=300,
                eps_decay_steps=max(steps, 1), eval_every=0, log_every=200, checkpoint_every=0, progress=False,
                episode_s=30.0, ddpg={"tau": 0.01})
    base.update(kw)
    return TrainConfig(**base)


def test_short_training_beats_untrained(tmp_path: Path) -> None:
    """Budget: 15000 env steps (14000 updates) on the oval from random starts, with the shipped recipe (5000
    exploration steps, tau 0.01, noise decaying over 50000 steps) and a greedy evaluation every 2500 steps,
    the best kept as ``best.pt`` (what ``cosim train`` does).

    The untrained actor (same seed, so the same initial weights) coasts with near-zero steer and accel; the
    run's best policy must earn a mean greedy return (4 random starts, none of them the evaluations' start,
    40 s episodes) at least 2x the untrained one's and at least 15 more, i.e. it keeps the car on the road
    and drives faster for longer. A learner whose actor never updates (``critic_warmup_updates`` = 1e9)
    keeps the untrained actor and fails.

    ``best.pt``, not the last policy: at 15000 steps DDPG's last policy is not yet stable.
    """
    cfg = _small_cfg(15000, random_steps=5000, learning_starts=1000, eps_decay_steps=50_000, episode_s=60.0,
                     eval_every=2500)
    untrained = DDPG(cfg.ddpg_config())
    base = float(np.mean(_greedy_returns(untrained.act)))
    res = train(cfg, tmp_path / "run")
    assert res.best_checkpoint is not None
    policy, _meta = load_checkpoint(res.best_checkpoint)
    trained = float(np.mean(_greedy_returns(lambda o: policy(o))))
    print(f"untrained mean return {base:.2f}, trained (best.pt of step {res.best_eval['step']}) {trained:.2f}")
    assert trained >= 2.0 * base and trained >= base + 15.0, (base, trained)


def test_shipped_policy_laps_oval() -> None:
    """Three laps of oval_empty without leaving the road at >= 60% of the speed limit (15 m/s)."""
    from cosim.runner import run_episode

    s = run_episode("oval_empty", "ddpg", seed=0).summary
    assert s["laps"] >= 3.0, s
    assert s["offroad_events"] == 0, s
    assert s["speed_mean_mps"] >= 0.6 * SPEED_LIMIT_OVAL, s


def test_log_has_figure4_columns(tmp_path: Path) -> None:
    res = train(_small_cfg(800, random_steps=300, learning_starts=200, eval_every=400), tmp_path / "run")
    log = pd.read_parquet(res.log_path)
    assert set(log["kind"]) >= {"episode", "window", "eval"}
    win = log[log["kind"] == "window"]
    for col in ("step", "wall_s", "updates", "q_mean", "critic_loss", "actor_loss", "updates_per_s",
                "env_steps_per_s", "env_share", "learn_share"):
        assert col in win.columns, col
    assert win["q_mean"].notna().any()
    ep = log[log["kind"] == "episode"]
    for col in ("return", "length", "laps", "termination", "offroad", "wall_s"):
        assert col in ep.columns, col
    ev = log[log["kind"] == "eval"]
    assert {"eval_laps", "clean_lap", "eval_speed_mean_mps"} <= set(ev.columns)
    _actor, meta = load_checkpoint(res.checkpoint)
    assert meta.obs_layout == observation_layout()
    assert meta.steps == 800 and meta.training_track == "oval_empty" and meta.code_version
    assert meta.obs_normalisation["track"] == 200.0 and meta.hyperparameters["gamma"] == 0.99
    assert meta.extra["train_config"]["exact_subnormals"] is False  # the arithmetic is recorded


@pytest.mark.parametrize("flag", [[], ["--exact-subnormals"]])
def test_cli_exact_subnormals_flag(flag: list[str]) -> None:
    from agents.train import _train_config
    from cosim.cli import build_parser

    argv = ["train", "--out", "unused", *flag]
    cfg = _train_config(build_parser(argv).parse_args(argv), {})
    assert cfg.exact_subnormals is bool(flag)


def test_resume_continues_steps_and_log(tmp_path: Path) -> None:
    first = train(_small_cfg(600, random_steps=300, learning_starts=200), tmp_path / "a")
    learner, meta = load_learner(first.checkpoint)
    assert meta.steps == 600
    updates_before = learner.updates
    second = train(_small_cfg(1200, random_steps=300, learning_starts=200), tmp_path / "b",
                   resume=first.checkpoint)
    assert second.steps == 1200
    assert second.updates > updates_before
    log = pd.read_parquet(tmp_path / "b" / LOG_NAME)
    win = log[log["kind"] == "window"]
    assert win["step"].min() <= 600 < win["step"].max() == 1200
    assert win["step"].is_monotonic_increasing
    _l2, meta2 = load_learner(second.checkpoint)
    assert meta2.steps == 1200 and meta2.extra["wall_s"] >= meta.extra["wall_s"]


WALL_CLOCK_COLUMNS = ("wall_s", "episode_wall_s", "updates_per_s", "env_steps_per_s", "learn_updates_per_s",
                      "env_share", "learn_share")


def assert_same_learner(a: Path, b: Path) -> None:
    """The learners of two checkpoints are equal bit for bit: networks, targets, Adam states, update count."""
    la, _ = load_learner(a)
    lb, _ = load_learner(b)
    assert la.updates == lb.updates
    for net in ("actor", "critic", "actor_target", "critic_target"):
        for (name, pa), pb in zip(getattr(la, net).state_dict().items(), getattr(lb, net).state_dict().values(),
                                  strict=True):
            assert torch.equal(pa, pb), (net, name)
    for opt in ("actor_opt", "critic_opt"):
        sa, sb = getattr(la, opt).state_dict()["state"], getattr(lb, opt).state_dict()["state"]
        assert sa.keys() == sb.keys()
        for k in sa:
            for key in ("exp_avg", "exp_avg_sq", "step"):
                assert torch.equal(sa[k][key], sb[k][key]), (opt, k, key)


def training_rows(log_path: Path) -> pd.DataFrame:
    """A training log's episode and window rows without the wall-clock columns (what evaluation must not change)."""
    log = pd.read_parquet(log_path)
    log = log[log["kind"].isin(["episode", "window"])].drop(columns=list(WALL_CLOCK_COLUMNS), errors="ignore")
    return log.dropna(axis=1, how="all").reset_index(drop=True)


def test_training_is_deterministic(tmp_path: Path) -> None:
    """Two runs of one config and seed: the same log rows (but the wall-clock columns) and the same learner
    (networks, targets, Adam states), bit for bit."""
    cfg = _small_cfg(1500, random_steps=300, learning_starts=200, eval_every=750)
    a, b = train(cfg, tmp_path / "a"), train(cfg, tmp_path / "b")
    logs = [pd.read_parquet(r.log_path).drop(columns=list(WALL_CLOCK_COLUMNS), errors="ignore") for r in (a, b)]
    assert len(logs[0]) > 10 and (logs[0]["kind"] == "eval").sum() == 2
    pd.testing.assert_frame_equal(logs[0], logs[1])
    assert load_learner(a.checkpoint)[0].updates == 1301
    assert_same_learner(a.checkpoint, b.checkpoint)


def test_evaluation_leaves_training_unchanged(tmp_path: Path) -> None:
    """One seed, evaluated never, every 200 or every 700 steps: the same training rows (episodes, update
    windows) and the same final learner, bit for bit. Evaluations run in their own SUMO while the training
    env's simulation and episode go on untouched.

    Brake blocks are frequent here (``brake_prob`` 0.2) so that many episodes end by no progress right at the
    5 s warm-up, where the episode clock (SUMO time, in floats) decides the episode's length by its last bit:
    an evaluation that disturbed the training SUMO would change the run.
    """
    runs = {e: train(_small_cfg(1500, random_steps=700, learning_starts=300, brake_prob=0.2, eval_every=e,
                                eval_duration_s=5.0), tmp_path / f"every{e}")
            for e in (0, 200, 700)}
    ref = training_rows(runs[0].log_path)
    assert (ref["kind"] == "episode").sum() > 50 and (ref["termination"] == "no_progress").sum() >= 5
    for e in (200, 700):
        log = pd.read_parquet(runs[e].log_path)
        assert (log["kind"] == "eval").sum() == 1500 // e + (1500 % e > 0), e  # the last one at the end
        pd.testing.assert_frame_equal(training_rows(runs[e].log_path), ref)
        assert_same_learner(runs[e].checkpoint, runs[0].checkpoint)


def test_restart_in_place_matches_full_reset() -> None:
    """An env that reuses the running SUMO on an empty track gives what a full SUMO restart gives."""
    reused = LoopTrackEnv("oval_empty", random_start=True)
    fresh = LoopTrackEnv("oval_empty", random_start=True, reuse_sumo=False)
    try:
        reused.reset(seed=0)
        for _ in range(20):
            reused.step(np.array([0.1, 0.5]))
        o1, _ = reused.reset(seed=123)  # restarts in place
        t1 = [reused.step(np.array([0.05, 0.3]))[0] for _ in range(20)]
        o2, _ = fresh.reset(seed=123)
        t2 = [fresh.step(np.array([0.05, 0.3]))[0] for _ in range(20)]
    finally:
        reused.close()
        fresh.close()
    np.testing.assert_array_equal(o1, o2)
    np.testing.assert_array_equal(np.array(t1), np.array(t2))


def test_evaluation_across_tracks_leaves_training_unchanged(tmp_path: Path) -> None:
    """The same with a training set and a held-out set (``run_set_eval``, laps cut at ``eval_laps``), over a
    resume: 800 steps, then resumed to 1500, evaluated never or every 150 steps. Before the fix the runs
    parted at episode 9 (step 434, one step shorter after the evaluation at step 300)."""
    def run(eval_every: int) -> Path:
        kw = dict(tracks="oval_empty", heldout="gen:100000", eval_train_tracks=1, eval_laps=0.2, random_steps=700,
                  learning_starts=300, brake_prob=0.2, eps_decay_steps=1500, eval_every=eval_every)
        first = train(_small_cfg(800, **kw), tmp_path / f"every{eval_every}a")
        return train(_small_cfg(1500, **kw), tmp_path / f"every{eval_every}", resume=first.checkpoint).checkpoint

    plain, evaluated = run(0), run(150)
    log = pd.read_parquet(evaluated.parent / LOG_NAME)
    assert set(log.loc[log["kind"] == "eval_set", "set"]) == {"train", "heldout"}
    assert (log["kind"] == "eval_set").sum() == 2 * (9 + 2)  # steps 150-1350, and each segment's end (800, 1500)
    pd.testing.assert_frame_equal(training_rows(evaluated.parent / LOG_NAME), training_rows(plain.parent / LOG_NAME))
    assert_same_learner(evaluated, plain)
