"""Section ``ddpg``: ``DDPG().update()`` per second at the paper's sizes (batch 64, 400-300, one thread).

Against a plain torch loop of the same networks and losses, and against the arithmetic floor (matmul FLOPs
of one update / torch.mm FLOP/s measured here); optionally against the learner of another git revision. Then
the learner after a segment of real training with exact subnormal arithmetic, timed with and without
flushing subnormals, against a fresh learner (:mod:`benchmarks.train_speed`).
"""

from __future__ import annotations

import math
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.common import Results, Settings, calls_per_s, median

REPLAY_SIZE = 5000
"""Random transitions every learner is fed before it is timed."""


def update_flops(obs: int, act: int, h: tuple[int, int], batch: int, freeze_critic: bool = True) -> float:
    """Matmul FLOPs (2 per multiply-add) of one DDPG update; biases and elementwise work (~1 %) left out.

    Linear(i, o) on a batch B: forward 2*B*i*o; backward 2*B*i*o for the input gradient plus as much for the
    weight gradient. Target: mu'(s') and Q'(s', .) forward. Critic step: Q forward, backward with weight
    gradients everywhere and input gradients down to layer 2 (the observation needs none). Actor step: mu and
    Q forward, Q backward for input gradients only (critic frozen; with ``freeze_critic=False`` as in a plain
    loop, its weight gradients too), mu backward like the critic's.
    """
    def f(i: int, o: int) -> float:
        return 2.0 * batch * i * o

    a1, a2, a3 = f(obs, h[0]), f(h[0], h[1]), f(h[1], act)
    c1, c2, c3 = f(obs, h[0]), f(h[0] + act, h[1]), f(h[1], 1)
    fa, fc = a1 + a2 + a3, c1 + c2 + c3
    target = fa + fc
    critic = fc + 2 * (c3 + c2) + c1
    actor = fa + fc + (c3 + c2) + 2 * (a3 + a2) + a1
    if not freeze_critic:
        actor += c1 + c2 + c3
    return target + critic + actor


class PlainLoop:
    """The same networks, losses and optimiser (Adam, torch defaults) as DDPG.update, written plainly."""

    def __init__(self, cfg: Any, data: dict[str, np.ndarray]) -> None:
        import torch

        from agents.ddpg import Actor, Critic

        torch.manual_seed(cfg.seed)
        h = cfg.hidden
        self.actor, self.critic = Actor(cfg.obs_dim, cfg.action_dim, h), Critic(cfg.obs_dim, cfg.action_dim, h)
        self.actor_t, self.critic_t = Actor(cfg.obs_dim, cfg.action_dim, h), Critic(cfg.obs_dim, cfg.action_dim, h)
        self.actor_t.load_state_dict(self.actor.state_dict())
        self.critic_t.load_state_dict(self.critic.state_dict())
        self.aopt = torch.optim.Adam(self.actor.parameters(), lr=cfg.actor_lr)
        self.copt = torch.optim.Adam(self.critic.parameters(), lr=cfg.critic_lr, weight_decay=cfg.critic_weight_decay)
        self.cfg = cfg
        self.t = {k: torch.from_numpy(v) for k, v in data.items()}
        self.gen = torch.Generator().manual_seed(1)

    def update(self) -> None:
        import torch

        cfg, t = self.cfg, self.t
        idx = torch.randint(0, t["obs"].shape[0], (cfg.batch_size,), generator=self.gen)
        o, a, r, o2, d = t["obs"][idx], t["action"][idx], t["reward"][idx], t["next_obs"][idx], t["done"][idx]
        with torch.no_grad():
            y = r + cfg.gamma * (1.0 - d) * self.critic_t(o2, self.actor_t(o2))
        c_loss = ((self.critic(o, a) - y) ** 2).mean()
        self.copt.zero_grad()
        c_loss.backward()
        self.copt.step()
        a_loss = -self.critic(o, self.actor(o)).mean()
        self.aopt.zero_grad()
        a_loss.backward()
        self.aopt.step()
        with torch.no_grad():
            for tgt, src in ((self.critic_t, self.critic), (self.actor_t, self.actor)):
                for tp, sp in zip(tgt.parameters(), src.parameters(), strict=True):
                    tp.mul_(1.0 - cfg.tau).add_(sp, alpha=cfg.tau)


def learner_at(rev: str) -> Any:
    """The ``DDPG`` class of ``agents/ddpg.py`` at git revision ``rev`` (its imports resolve in this tree)."""
    import importlib.util
    import subprocess

    src = subprocess.run(["git", "show", f"{rev}:agents/ddpg.py"], capture_output=True, text=True, check=True,
                         cwd=Path(__file__).resolve().parents[2]).stdout
    path = Path(tempfile.mkdtemp(prefix="cosim-ddpg-")) / "ddpg_before.py"
    path.write_text(src)
    spec = importlib.util.spec_from_file_location("ddpg_before", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["ddpg_before"] = module
    spec.loader.exec_module(module)
    return module.DDPG


def random_transitions(dcfg: Any, n: int) -> dict[str, np.ndarray]:
    """``n`` random transitions (seed 0) of the learner's sizes."""
    rng = np.random.default_rng(0)
    return {
        "obs": rng.standard_normal((n, dcfg.obs_dim)).astype(np.float32),
        "action": rng.uniform(-1, 1, (n, dcfg.action_dim)).astype(np.float32),
        "reward": rng.standard_normal(n).astype(np.float32),
        "next_obs": rng.standard_normal((n, dcfg.obs_dim)).astype(np.float32),
        "done": (rng.random(n) < 0.01).astype(np.float32),
    }


def observe_all(learner: Any, data: dict[str, np.ndarray]) -> None:
    """Feed ``data``'s transitions to ``learner``'s replay buffer, in order."""
    for i in range(len(data["obs"])):
        learner.observe(data["obs"][i], data["action"][i], float(data["reward"][i]), data["next_obs"][i],
                        bool(data["done"][i]))


def mm_rate(m: int, k: int, n: int, calls: int) -> float:
    """FLOP/s of ``calls`` torch.mm calls of an (m, k) by (k, n) product into a preallocated output."""
    import torch

    a, b = torch.randn(m, k), torch.randn(k, n)
    c = torch.empty(m, n)
    torch.mm(a, b, out=c)
    t0 = time.perf_counter()
    for _ in range(calls):
        torch.mm(a, b, out=c)
    return 2.0 * m * k * n * calls / (time.perf_counter() - t0)


@dataclass
class UpdateRates:
    """Updates/s of the learner, the plain loop and the learner of before, and torch.mm FLOP/s, per repeat."""

    learner: list[float] = field(default_factory=list)
    plain: list[float] = field(default_factory=list)
    before: list[float] = field(default_factory=list)
    mm_small: list[float] = field(default_factory=list)
    mm_big: list[float] = field(default_factory=list)


def sample_updates(dcfg: Any, cfg: Settings, before_rev: str | None) -> UpdateRates:
    """The learners fed the same transitions, timed interleaved in blocks of ``cfg.ddpg_updates`` updates on
    one thread (training's setting, agents.train: num_threads = 1; the thread count restored after)."""
    import torch

    from agents.ddpg import DDPG

    threads_before = torch.get_num_threads()
    torch.set_num_threads(1)
    rates = UpdateRates()
    try:
        learner = DDPG(dcfg)
        data = random_transitions(dcfg, REPLAY_SIZE)
        observe_all(learner, data)
        plain = PlainLoop(dcfg, data)
        before = None
        if before_rev:  # the learner as it was at another revision, fed the same transitions
            before = learner_at(before_rev)(dcfg)
            observe_all(before, data)
        k = cfg.ddpg_updates
        calls_per_s(learner.update, 20)
        calls_per_s(plain.update, 20)
        if before is not None:
            calls_per_s(before.update, 20)
        for _ in range(cfg.ddpg_repeats):
            rates.learner.append(calls_per_s(learner.update, k))
            rates.plain.append(calls_per_s(plain.update, k))
            if before is not None:
                rates.before.append(calls_per_s(before.update, k))
            # matmul FLOP/s of this CPU (1 thread): the update's dominant shape and a large square one
            rates.mm_small.append(mm_rate(dcfg.batch_size, dcfg.hidden[0], dcfg.hidden[1], 300))
            rates.mm_big.append(mm_rate(1024, 1024, 1024, 4))
    finally:
        torch.set_num_threads(threads_before)
    return rates


def section_ddpg(res: Results, cfg: Settings, before_rev: str | None = None) -> None:
    """The section's rows (the untrained learner's, then the trained learner's)."""
    from agents.ddpg import DDPGConfig

    dcfg = DDPGConfig()
    rates = sample_updates(dcfg, cfg, before_rev)
    ul, up, rs, rb = median(rates.learner), median(rates.plain), median(rates.mm_small), median(rates.mm_big)
    flops = update_flops(dcfg.obs_dim, dcfg.action_dim, dcfg.hidden, dcfg.batch_size)
    flops_plain = update_flops(dcfg.obs_dim, dcfg.action_dim, dcfg.hidden, dcfg.batch_size, freeze_critic=False)
    floor_small, floor_big = rs / flops, rb / flops  # updates/s if only the matmuls cost time
    res.add("ddpg", "DDPG().update() (batch 64, 400-300, 1 thread)", ul, "updates/s", "plain torch loop", up,
            ul / up, ">= 1 (no slower)", ul / up >= 1.0, note="plain: Adam defaults, critic not frozen")
    if rates.before:
        ub = median(rates.before)
        res.add("ddpg", f"DDPG().update() now vs at {before_rev} (same run, interleaved)", ul, "updates/s",
                f"learner at {before_rev}", ub, ul / ub, ">= 1 (no slower)", ul / ub >= 0.95,
                note="met within 5 % (timing noise on a shared machine)")
    res.add("ddpg", "matmul FLOPs of one update (learner / plain loop)", f"{flops / 1e6:.1f} / {flops_plain / 1e6:.1f}",
            "MFLOP")
    res.add("ddpg", "torch.mm 64x400 @ 400x300 (1 thread)", rs / 1e9, "GFLOP/s", "torch.mm 1024^3", rb / 1e9, rs / rb)
    res.add("ddpg", "arithmetic floor (update FLOPs / torch.mm 64x400x300 rate)", floor_small, "updates/s",
            "learner", ul, ul / floor_small, note="ratio = share of the floor the learner reaches", headline=True)
    res.add("ddpg", "arithmetic floor (update FLOPs / torch.mm 1024^3 rate)", floor_big, "updates/s", "learner", ul,
            ul / floor_big, note="ratio = share of the floor the learner reaches")
    res.add("ddpg", "learner achieved FLOP/s", ul * flops / 1e9, "GFLOP/s", "torch.mm 1024^3", rb / 1e9,
            ul * flops / rb)
    res.add("ddpg", "updates per block / repeats", f"{cfg.ddpg_updates} / {cfg.ddpg_repeats}")
    section_ddpg_trained(res, cfg)


def section_ddpg_trained(res: Results, cfg: Settings) -> None:
    """The learner after real training (exact subnormals), with and without flushing them, vs a fresh one."""
    from benchmarks.train_speed import measure

    m = measure(cfg.ddpg_train_steps, cfg.ddpg_updates, cfg.ddpg_repeats)
    u, s, n = m["ups"], m["subnormals"], f"{m['train_steps']} env steps ({m['train_updates']} updates)"
    res.add("ddpg", f"learner after {n} of real training, exact subnormals", u["exact"], "updates/s",
            "fresh learner, same replay data", u["fresh"], m["exact_over_fresh"],
            note="the slowdown on subnormal floats (agents.ddpg)")
    res.add("ddpg", "the same state, updates flushing subnormals (default)", u["flushed"], "updates/s",
            "exact subnormals", u["exact"], m["flushed_over_exact"], headline=True)
    res.add("ddpg", "flushed learner after training vs a fresh learner", u["flushed"], "updates/s",
            "fresh learner", u["fresh"], m["flushed_over_fresh"], ">= 0.9 (no slowdown)",
            m["flushed_over_fresh"] >= 0.9,
            note="within 10 % (timing noise on a shared machine)")
    res.add("ddpg", "subnormal critic fc2 weights after that training (exact)",
            f"{s['critic_fc2_weights']} of {s['critic_fc2_weights_total']}",
            note=f"critic Adam exp_avg {s['critic_exp_avg']}, actor exp_avg {s['actor_exp_avg']}, "
                 f"actor weights {s['actor_weights']}")
    windows = [w["learn_updates_per_s"] for w in m["windows"] if math.isfinite(w["learn_updates_per_s"])]
    res.add("ddpg", "that training segment (exact subnormals)", m["train_wall_s"], "s",
            note="updates/s in its 500-step windows: " + " ".join(f"{w:.0f}" for w in windows))
