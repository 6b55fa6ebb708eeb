"""The DDPG learner's speed after a segment of real training, with and without flushing subnormal floats.

    .venv/bin/python -m benchmarks.train_speed [--train-steps 5000] [--updates 200] [--repeats 3]

Random minibatches (``benchmarks.run_all`` section ``ddpg``) never make subnormals; real training does: the
critic's L2 weight decay through Adam leaves the weights reading dead ReLU units at subnormal values
(:mod:`agents.ddpg`). So this benchmark

1. trains with :func:`agents.train.train` on ``oval_empty`` (the shipped recipe, 1 thread) for
   ``train_steps`` env steps with exact subnormal arithmetic (``exact_subnormals``), the path where the
   slowdown happens, and counts the subnormal weights and Adam moments at the end;
2. fills the resumed learner's replay buffer with transitions its own actor drives (OU noise, random
   starts), and copies it three ways: ``exact`` (the trained state, exact arithmetic), ``flushed`` (the same
   state, :func:`agents.ddpg.flushed_subnormals`) and ``fresh`` (a newly initialised learner, exact
   arithmetic: no subnormals yet, what an update costs before the slowdown);
3. times blocks of ``updates`` updates of the three, interleaved over ``repeats``, and reports the medians
   and their ratios (flushed / exact: the fix; exact / fresh: the slowdown; flushed / fresh: what is left).

The training segment's own log gives the updates/s in windows of 500 env steps, reported too.
"""

from __future__ import annotations

import argparse
import copy
import tempfile
import time
from pathlib import Path
from statistics import median
from typing import Any

import pandas as pd
import torch

from agents.ddpg import DDPG, count_subnormal, load_learner
from agents.train import FINAL_NAME, LOG_NAME, TrainConfig, train
from benchmarks.common import calls_per_s
from cosim.env import LoopTrackEnv
from cosim.observation import observation_layout


def recipe(steps: int, exact: bool, seed: int = 0) -> TrainConfig:
    """The shipped policy's recipe (agents/policies/ddpg_oval.md), shortened to ``steps``, no evaluations."""
    return TrainConfig(track="oval_empty", steps=steps, seed=seed, random_steps=min(5000, steps),
                       eps_decay_steps=50_000, eval_every=0, log_every=500, checkpoint_every=0, progress=False, ddpg={"tau": 0.01},
                       exact_subnormals=exact)


def subnormal_counts(learner: DDPG) -> dict[str, int]:
    """Subnormal entries of the weights and Adam moments of the actor and the critic."""
    n = count_subnormal
    out = {}
    for name, net, opt in (("actor", learner.actor, learner.actor_opt), ("critic", learner.critic, learner.critic_opt)):
        out[f"{name}_weights"] = sum(n(p) for p in net.parameters())
        out[f"{name}_exp_avg"] = sum(n(s["exp_avg"]) for s in opt.state.values())
        out[f"{name}_exp_avg_sq"] = sum(n(s["exp_avg_sq"]) for s in opt.state.values())
    out["critic_fc2_weights_total"] = learner.critic.fc2.weight.numel()
    out["critic_fc2_weights"] = n(learner.critic.fc2.weight)
    return out


def fill_buffer(learner: DDPG, n: int, seed: int = 0) -> None:
    """``n`` transitions driven by the learner's actor with its OU noise, from random starts on the oval."""
    env = LoopTrackEnv("oval_empty", random_start=True)
    env.scenario = env.scenario.with_overrides(duration_s=60.0)
    try:
        obs, _ = env.reset(seed=seed)
        for i in range(n):
            action = learner.act(obs, noise=True)
            nxt, r, term, trunc, _ = env.step(action)
            learner.observe(obs, action, r, nxt, term)
            obs = nxt
            if term or trunc:
                obs, _ = env.reset(seed=seed + i + 1)
    finally:
        env.close()


def measure(train_steps: int = 5000, updates: int = 200, repeats: int = 3, seed: int = 0,
            out: Path | None = None) -> dict[str, Any]:
    """Train ``train_steps`` with exact arithmetic, then time exact / flushed / fresh updates (see the module)."""
    threads = torch.get_num_threads()
    try:
        with tempfile.TemporaryDirectory(prefix="cosim-train-speed-") as tmpd:
            run = Path(out) if out is not None else Path(tmpd)
            t0 = time.perf_counter()
            res = train(recipe(train_steps, exact=True, seed=seed), run)
            train_wall = time.perf_counter() - t0
            log = pd.read_parquet(run / LOG_NAME)
            exact, _meta = load_learner(run / FINAL_NAME, expected_obs_layout=observation_layout(), num_threads=1,
                                        flush_subnormals=False)
        counts = subnormal_counts(exact)
        fill_buffer(exact, 3000, seed=seed)
        flushed = copy.deepcopy(exact)
        flushed.flush_subnormals = True
        fresh = DDPG(exact.config, num_threads=1, flush_subnormals=False)
        fresh.buffer = copy.deepcopy(exact.buffer)
        rates: dict[str, list[float]] = {"exact": [], "flushed": [], "fresh": []}
        learners = {"exact": exact, "flushed": flushed, "fresh": fresh}
        for lr in learners.values():
            calls_per_s(lr.update, 10)
        for _ in range(repeats):
            for name, lr in learners.items():
                rates[name].append(calls_per_s(lr.update, updates))
    finally:
        torch.set_num_threads(threads)
    med = {k: median(v) for k, v in rates.items()}
    win = log[log["kind"] == "window"]
    return {"train_steps": train_steps, "train_updates": res.updates, "train_wall_s": train_wall,
            "updates": updates, "repeats": repeats, "ups": med, "ups_all": rates, "subnormals": counts,
            "windows": win[["step", "updates", "learn_updates_per_s"]].to_dict("records"),
            "flushed_over_exact": med["flushed"] / med["exact"], "exact_over_fresh": med["exact"] / med["fresh"],
            "flushed_over_fresh": med["flushed"] / med["fresh"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--train-steps", type=int, default=5000, help="env steps of exact training first")
    ap.add_argument("--updates", type=int, default=200, help="updates per timed block")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    m = measure(a.train_steps, a.updates, a.repeats, a.seed)
    print(f"exact training, {m['train_steps']} env steps / {m['train_updates']} updates: {m['train_wall_s']:.0f} s")
    print("updates/s in the training log's windows (time inside update()):")
    for w in m["windows"]:
        print(f"  step {w['step']:6d}  updates {w['updates']:6d}  {w['learn_updates_per_s']:7.1f}")
    s = m["subnormals"]
    print(f"subnormal at the end: critic fc2 weights {s['critic_fc2_weights']} of {s['critic_fc2_weights_total']}; "
          + ", ".join(f"{k} {v}" for k, v in s.items() if not k.startswith("critic_fc2")))
    u = m["ups"]
    print(f"updates/s after it (medians of {m['repeats']} interleaved blocks of {m['updates']}): "
          f"exact {u['exact']:.1f}, flushed {u['flushed']:.1f}, fresh learner {u['fresh']:.1f}")
    print(f"flushed / exact {m['flushed_over_exact']:.2f} x; exact / fresh {m['exact_over_fresh']:.3f} x; "
          f"flushed / fresh {m['flushed_over_fresh']:.2f} x")


if __name__ == "__main__":
    main()
