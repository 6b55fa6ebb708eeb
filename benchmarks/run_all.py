"""The whole benchmark suite in one command: co-simulation speed, controller latency, learner speed, batches, profile.

    .venv/bin/python -m benchmarks.run_all [--quick] [--csv benchmarks/results.csv]

Full run: under 10 minutes on a 2-core machine; ``--quick``: about 2 minutes (fewer steps and repeats).
Every speed figure is a ratio against a baseline measured in the same run, the repeats of the figure and its
baseline interleaved and the median taken (shared machines are noisy: only ratios within one run count; the
load average at the start and end is reported with the machine). Sections:

1. ``cosim``: co-simulation steps/s with the ``fusion`` controller and 0, 10, 30, 60 background vehicles
   against bare libsumo stepping of the same traffic (goal at 30 vehicles: >= 0.5), and the same loop over
   TraCI (:mod:`benchmarks.cosim_speed`).
2. ``latency``: ``FusionController.act`` per call on sensor snapshots recorded in a 30-vehicle run, median and
   99th percentile (goal: median < 100 us, on one core), with the DDPG term (observation + actor forward),
   the APF, path tracking and ``fuse`` apart.
3. ``ddpg``: ``DDPG().update()`` per second at the paper's sizes (batch 64, 400-300) against a plain torch
   loop of the same networks and losses, and against the arithmetic floor (matmul FLOPs of one update /
   torch.mm FLOP/s measured here); then the learner after a segment of real training with exact subnormal
   arithmetic, timed with and without flushing subnormals, against a fresh learner (:mod:`benchmarks.train_speed`).
4. ``batch``: batch wall time with 1 and 2 workers (:mod:`benchmarks.batch_throughput`), and how a batch's
   cost grows with its number of runs and with the background traffic; beside it the machine's own 2-vs-1
   ceiling (the same runs, bare SUMO and a tight loop in 1 and 2 plain processes:
   :mod:`benchmarks.machine_ceiling`).
5. ``profile``: where one co-simulation step's time goes (fusion, 30 vehicles): the real World, each of its
   named stages timed by its ``on_stage`` hook, and the runner's parts (controller, row, end checks).

Sections run in the order cosim, latency, batch, ddpg, profile: torch is imported first by ``ddpg``, so the
batches start their workers as a plain ``cosim batch`` does (forked: see :mod:`cosim.batch`).
``--ddpg-before REV`` also times the learner of git revision REV in the same run (before/after a change).

The CSV has one row per figure: section, item, value, unit, baseline (name), baseline_value, ratio, goal, met.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import io
import math
import os
import platform
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import numpy as np
import pandas as pd

# --------------------------------------------------------------------------------------------- settings


@dataclass(frozen=True)
class Settings:
    vehicles: tuple[int, ...] = (0, 10, 30, 60)
    cosim_steps: int = 2000  # steps per co-simulation speed run (bare, libsumo and TraCI alike)
    cosim_repeats: int = 4
    latency_steps: int = 3000  # recorded sensor snapshots
    latency_repeats: int = 7
    ddpg_updates: int = 200  # updates per timed block
    ddpg_repeats: int = 5
    ddpg_train_steps: int = 5000  # env steps of real training (exact subnormals) before the trained learner is timed
    batch_runs: tuple[int, ...] = (2, 4, 8)
    batch_vehicles: tuple[int, ...] = (0, 30, 60)
    batch_duration_s: float = 60.0
    batch_repeats: int = 4
    profile_steps: int = 3000
    profile_repeats: int = 3


FULL = Settings()
QUICK = Settings(cosim_steps=600, cosim_repeats=2, latency_steps=1500, latency_repeats=3, ddpg_updates=100,
                 ddpg_repeats=3, ddpg_train_steps=3000, batch_runs=(2, 4), batch_duration_s=30.0, batch_repeats=2,
                 profile_steps=1500, profile_repeats=2)
GOALS = Settings(vehicles=(0, 30), cosim_steps=600, cosim_repeats=3, latency_steps=1500, latency_repeats=3,
                 ddpg_updates=100, ddpg_repeats=3, ddpg_train_steps=4000, batch_runs=(2, 8), batch_vehicles=(30,), batch_duration_s=60.0,
                 batch_repeats=3, profile_steps=1500, profile_repeats=2)
"""The issue's goal figures only (30 vehicles; 2 and 8 runs of 60 s): what the README's table reports."""
CONTROLLER = "fusion"
PROFILE_VEHICLES = 30


class Results:
    """Collects the figures (one CSV row each) and prints each section's table."""

    def __init__(self) -> None:
        self.rows: list[dict[str, object]] = []

    def add(self, section: str, item: str, value: object, unit: str = "", baseline: str = "",
            baseline_value: float | None = None, ratio: float | None = None, goal: str = "",
            met: bool | None = None, note: str = "", headline: bool = False) -> None:
        self.rows.append({"section": section, "item": item, "value": value, "unit": unit, "baseline": baseline,
                          "baseline_value": baseline_value, "ratio": ratio, "goal": goal,
                          "met": "" if met is None else ("yes" if met else "NO"), "note": note,
                          "headline": headline or bool(goal)})

    def frame(self, section: str | None = None) -> pd.DataFrame:
        df = pd.DataFrame(self.rows)
        return df if section is None else df[df["section"] == section]


def _fmt(v: object) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    if isinstance(v, float):
        a = abs(v)
        if a == 0:
            return "0"
        if a >= 1000:
            return f"{v:,.0f}"
        if a >= 100:
            return f"{v:.0f}"
        if a >= 10:
            return f"{v:.1f}"
        if a >= 0.01:
            return f"{v:.3f}"
        return f"{v:.2e}"
    return str(v)


def print_table(df: pd.DataFrame, title: str) -> None:
    cols = ["item", "value", "unit", "baseline", "baseline_value", "ratio", "goal", "met", "note"]
    cols = [c for c in cols if c in df and df[c].map(lambda v: _fmt(v) != "").any()]
    cells = [[_fmt(v) for v in row] for row in df[cols].itertuples(index=False)]
    widths = [max(len(c), *(len(r[i]) for r in cells)) if cells else len(c) for i, c in enumerate(cols)]
    print(f"\n== {title}")
    print("  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True)).rstrip())
    for r in cells:
        print("  ".join((v.ljust(w) if cols[i] in ("item", "baseline", "goal", "note") else v.rjust(w))
                        for i, (v, w) in enumerate(zip(r, widths, strict=True))).rstrip())
    sys.stdout.flush()


def median(xs: list[float]) -> float:
    return float(statistics.median(xs))


# --------------------------------------------------------------------------------------------- machine
def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def describe_machine(res: Results) -> None:
    from importlib.metadata import version

    import libsumo

    la = os.getloadavg()
    res.add("machine", "cpu_model", cpu_model())
    res.add("machine", "cores (os.cpu_count)", float(os.cpu_count() or 0))
    res.add("machine", "cores usable (affinity)", float(len(os.sched_getaffinity(0))))
    res.add("machine", "load average at start (1/5/15 min)", " / ".join(f"{x:.2f}" for x in la))
    res.add("machine", "python", platform.python_version())
    sumo = libsumo.getVersion()
    res.add("machine", "sumo (libsumo)", sumo[1] if isinstance(sumo, tuple) else str(sumo))
    res.add("machine", "torch", version("torch") + " (not imported before section ddpg: batch workers may fork)")
    res.add("machine", "numpy", np.__version__)
    res.add("machine", "platform", platform.platform())


# --------------------------------------------------------------------------------------------- 1. co-sim
def section_cosim(res: Results, cfg: Settings) -> dict[int, dict[str, float]]:
    from benchmarks.cosim_speed import bare_steps_per_s, bench_scenario, cosim_steps_per_s
    from cosim.geometry import rays as geometry  # the range finders' module (its _rays)

    steps = cfg.cosim_steps
    runs: dict[int, dict[str, list[float]]] = {n: {"bare": [], "cosim": [], "traci": [], "numpy_rays": [],
                                                   "python_step": []} for n in cfg.vehicles}
    scns = {n: bench_scenario(n, steps) for n in cfg.vehicles}
    compiled = geometry._rays
    step_users = _step_users()
    for _ in range(cfg.cosim_repeats):  # interleaved: a load change hits the figure and its baseline alike
        for n in cfg.vehicles:
            r = runs[n]
            r["bare"].append(bare_steps_per_s(scns[n], steps))
            r["cosim"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER))
            if compiled is not None and n == PROFILE_VEHICLES:  # before cosim/_rays.c: the numpy range finders
                geometry._rays = None
                try:
                    r["numpy_rays"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER))
                finally:
                    geometry._rays = compiled
            if step_users and n == PROFILE_VEHICLES:  # before cosim/_step.c: the Python step arithmetic
                with without_compiled_step(step_users):
                    r["python_step"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER))
            with contextlib.redirect_stdout(io.StringIO()):  # TraCI's "Retrying in 1 seconds" while connecting
                r["traci"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER, backend="traci"))
    out = {}
    for n in cfg.vehicles:
        b, c, t = (median(runs[n][k]) for k in ("bare", "cosim", "traci"))
        out[n] = {"bare": b, "cosim": c, "traci": t}
        goal = n == PROFILE_VEHICLES
        res.add("cosim", f"{n} veh: co-sim (fusion, libsumo)", c, "steps/s", "bare libsumo, same traffic", b,
                c / b, ">= 0.5" if goal else "", (c / b >= 0.5) if goal else None, headline=True)
        if runs[n]["python_step"]:
            u = median(runs[n]["python_step"])
            res.add("cosim", f"{n} veh: co-sim with the Python step arithmetic and records (before cosim/_step.c)", u,
                    "steps/s", "bare libsumo, same traffic", b, u / b,
                    note=f"the compiled step makes the step {c / u:.2f}x faster", headline=True)
        if runs[n]["numpy_rays"]:
            u = median(runs[n]["numpy_rays"])
            res.add("cosim", f"{n} veh: co-sim with the numpy range finders (before the C loop)", u, "steps/s",
                    "bare libsumo, same traffic", b, u / b, note=f"the compiled rays make the step {c / u:.2f}x faster",
                    headline=True)
        res.add("cosim", f"{n} veh: co-sim over TraCI (the same loop)", t, "steps/s", "co-sim over libsumo", c,
                t / c, note=f"libsumo is {c / t:.1f}x faster", headline=n == PROFILE_VEHICLES)
    res.add("cosim", "steps per run / repeats (median)", f"{steps} / {cfg.cosim_repeats}")
    return out


def _step_users() -> list[Any]:
    """The modules that call the compiled step arithmetic (cosim/_step.c); empty when it is not built."""
    from agents import apf, inference
    from cosim import collisions, dynamics, observation, sensors, session, world
    from cosim.geometry import frame as geometry  # the projection walk's module (its _step, _new_projection)

    mods = [dynamics, collisions, sensors, world, geometry, session, observation, apf, inference]
    return mods if all(getattr(m, "_step", None) is not None for m in mods) else []


@contextlib.contextmanager
def without_compiled_step(mods: list[Any]):
    """The Python versions of the step arithmetic (each module's fallback) and the records' own classes, for
    a before/after figure."""
    saved = [dict(vars(m)) for m in mods]
    for m in mods:
        m._step = None
        for name, fn in list(vars(m).items()):
            if name.startswith("_new_") and hasattr(fn, "record_class"):
                setattr(m, name, fn.record_class)
    try:
        yield
    finally:
        for m, old in zip(mods, saved, strict=True):
            for name, value in old.items():
                if name == "_step" or name.startswith("_new_"):
                    setattr(m, name, value)


# --------------------------------------------------------------------------------------------- 2. latency
def record_sensors(steps: int, vehicles: int) -> list:
    """TORCS sensor snapshots of a real fusion run with ``vehicles`` background cars."""
    from agents.registry import make_controller
    from benchmarks.cosim_speed import bench_scenario
    from cosim.runner import controller_context
    from cosim.world import World

    scn = bench_scenario(vehicles, steps)
    ctrl = make_controller(CONTROLLER, controller_context(scn))
    world = World(scn, seed=0)
    out = []
    try:
        snap = world.reset()
        ctrl.reset(0)
        for _ in range(steps):
            out.append(snap.sensors)
            cmd = ctrl.act(snap.sensors)
            snap = world.step(cmd.steer, cmd.accel)
    finally:
        world.close()
    return out


def _per_call_ns(fn, args: list) -> np.ndarray:
    pc = time.perf_counter_ns
    out = np.empty(len(args), dtype=np.int64)
    for i, a in enumerate(args):
        t0 = pc()
        fn(a)
        out[i] = pc() - t0
    return out


def section_latency(res: Results, cfg: Settings, step_us_30: float | None) -> float:
    from agents.apf import apf_paper
    from agents.controllers import tracking_for
    from agents.fusion import fuse
    from agents.registry import make_controller
    from benchmarks.cosim_speed import bench_scenario
    from cosim.runner import controller_context

    sensors = record_sensors(cfg.latency_steps, PROFILE_VEHICLES)
    ctx = controller_context(bench_scenario(PROFILE_VEHICLES, cfg.latency_steps))
    fusion: Any = make_controller(CONTROLLER, ctx)  # a FusionController
    policy = fusion.policy  # DDPGController: obs_fn + ActorInference
    actor = policy.policy
    tracking = tracking_for(ctx)
    obs = [np.nan_to_num(np.asarray(policy.obs_fn(s), dtype=np.float32), nan=0.0, posinf=0.0, neginf=0.0)
           for s in sensors]
    fusion.reset(0)
    terms = []
    for s in sensors:  # the six terms fuse() gets in the fused run
        c = fusion.act(s).components
        terms.append((c["delta_l"], c["tau_l"], c["delta_f"], c["tau_f"], c["delta_p"], c["tau_p"]))

    def run_fusion(xs):
        fusion.reset(0)
        return _per_call_ns(fusion.act, xs)

    def run_tracking(xs):
        tracking.reset(0)
        return _per_call_ns(tracking.act, xs)

    w = fusion.weights
    parts = {
        "FusionController.act (total)": (run_fusion, sensors),
        "  DDPG term: DDPGController.act": (lambda xs: _per_call_ns(policy.act, xs), sensors),
        "    observation vector (obs_fn)": (lambda xs: _per_call_ns(policy.obs_fn, xs), sensors),
        "    actor forward (ActorInference)": (lambda xs: _per_call_ns(actor, xs), obs),
        "  APF (apf_paper, 36 sectors)": (lambda xs: _per_call_ns(lambda s: apf_paper(s.opponents), xs), sensors),
        "  path tracking (PathTrackingController.act)": (run_tracking, sensors),
        "  fuse()": (lambda xs: _per_call_ns(lambda t: fuse(t[0], t[1], t[2], t[3], t[4], t[5], w), xs), terms),
        "timer + call overhead (empty lambda)": (lambda xs: _per_call_ns(lambda _s: None, xs), sensors),
    }
    # one core: pin this process to one CPU for the timing (restored afterwards)
    old_aff = os.sched_getaffinity(0)
    cpu = max(old_aff)
    os.sched_setaffinity(0, {cpu})
    med: dict[str, list[float]] = {k: [] for k in parts}
    p99: dict[str, list[float]] = {k: [] for k in parts}
    try:
        for fn, xs in parts.values():  # warm-up
            fn(xs[:200])
        for _ in range(cfg.latency_repeats):
            for name, (fn, xs) in parts.items():
                ns = fn(xs)
                med[name].append(float(np.median(ns)) / 1e3)
                p99[name].append(float(np.percentile(ns, 99)) / 1e3)
    finally:
        os.sched_setaffinity(0, old_aff)
    total = median(med["FusionController.act (total)"])
    for name in parts:
        m, q = median(med[name]), median(p99[name])
        if name.startswith("FusionController"):
            res.add("latency", f"{name}: median", m, "us", "goal 100 us", 100.0, m / 100.0, "< 100 us", m < 100.0)
            res.add("latency", f"{name}: p99", q, "us", "median", m, q / m, headline=True)
            if step_us_30:
                res.add("latency", f"{name}: share of a co-sim step ({PROFILE_VEHICLES} veh)", m, "us",
                        "co-sim step (section 1)", step_us_30, m / step_us_30)
        else:
            res.add("latency", f"{name}: median", m, "us", "FusionController.act", total, m / total,
                    headline="overhead" not in name and "obs_fn" not in name)
            res.add("latency", f"{name}: p99", q, "us")
    glue = total - sum(median(med[k]) for k in ("  DDPG term: DDPGController.act", "  APF (apf_paper, 36 sectors)",
                                                "  path tracking (PathTrackingController.act)", "  fuse()"))
    res.add("latency", "  glue + colder caches (total - the four terms timed alone)", glue, "us",
            "FusionController.act", total, glue / total,
            note="dict copies, Command, observe_applied; each term alone runs with warm caches")
    return total
    res.add("latency", "snapshots / repeats / pinned CPU", f"{len(sensors)} / {cfg.latency_repeats} / cpu {cpu}")


# --------------------------------------------------------------------------------------------- 3. DDPG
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
                         cwd=Path(__file__).resolve().parents[1]).stdout
    path = Path(tempfile.mkdtemp(prefix="cosim-ddpg-")) / "ddpg_before.py"
    path.write_text(src)
    spec = importlib.util.spec_from_file_location("ddpg_before", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["ddpg_before"] = module
    spec.loader.exec_module(module)
    return module.DDPG


def section_ddpg(res: Results, cfg: Settings, before_rev: str | None = None) -> None:
    import torch

    from agents.ddpg import DDPG, DDPGConfig
    from benchmarks.train_speed import calls_per_s

    threads_before = torch.get_num_threads()
    torch.set_num_threads(1)  # training's setting (agents.train: num_threads = 1)
    try:
        dcfg = DDPGConfig()
        learner = DDPG(dcfg)
        rng = np.random.default_rng(0)
        n = 5000
        data: dict[str, np.ndarray] = {
            "obs": rng.standard_normal((n, dcfg.obs_dim)).astype(np.float32),
            "action": rng.uniform(-1, 1, (n, dcfg.action_dim)).astype(np.float32),
            "reward": rng.standard_normal(n).astype(np.float32),
            "next_obs": rng.standard_normal((n, dcfg.obs_dim)).astype(np.float32),
            "done": (rng.random(n) < 0.01).astype(np.float32),
        }
        for i in range(n):
            learner.observe(data["obs"][i], data["action"][i], float(data["reward"][i]), data["next_obs"][i],
                            bool(data["done"][i]))
        plain = PlainLoop(dcfg, data)
        before = None
        if before_rev:  # the learner as it was at another revision, fed the same transitions
            before = learner_at(before_rev)(dcfg)
            for i in range(n):
                before.observe(data["obs"][i], data["action"][i], float(data["reward"][i]), data["next_obs"][i],
                               bool(data["done"][i]))

        # matmul FLOP/s of this CPU (1 thread): the update's dominant shape and a large square one
        def mm_rate(m: int, k: int, nn: int, calls: int) -> float:
            a, b = torch.randn(m, k), torch.randn(k, nn)
            c = torch.empty(m, nn)
            torch.mm(a, b, out=c)
            t0 = time.perf_counter()
            for _ in range(calls):
                torch.mm(a, b, out=c)
            return 2.0 * m * k * nn * calls / (time.perf_counter() - t0)

        k = cfg.ddpg_updates
        calls_per_s(learner.update, 20)
        calls_per_s(plain.update, 20)
        if before is not None:
            calls_per_s(before.update, 20)
        ups_l, ups_p, ups_b, mm_small, mm_big = [], [], [], [], []
        for _ in range(cfg.ddpg_repeats):
            ups_l.append(calls_per_s(learner.update, k))
            ups_p.append(calls_per_s(plain.update, k))
            if before is not None:
                ups_b.append(calls_per_s(before.update, k))
            mm_small.append(mm_rate(dcfg.batch_size, dcfg.hidden[0], dcfg.hidden[1], 300))
            mm_big.append(mm_rate(1024, 1024, 1024, 4))
    finally:
        torch.set_num_threads(threads_before)
    ul, up, rs, rb = median(ups_l), median(ups_p), median(mm_small), median(mm_big)
    flops = update_flops(dcfg.obs_dim, dcfg.action_dim, dcfg.hidden, dcfg.batch_size)
    flops_plain = update_flops(dcfg.obs_dim, dcfg.action_dim, dcfg.hidden, dcfg.batch_size, freeze_critic=False)
    floor_small, floor_big = rs / flops, rb / flops  # updates/s if only the matmuls cost time
    res.add("ddpg", "DDPG().update() (batch 64, 400-300, 1 thread)", ul, "updates/s", "plain torch loop", up,
            ul / up, ">= 1 (no slower)", ul / up >= 1.0, note="plain: Adam defaults, critic not frozen")
    if ups_b:
        ub = median(ups_b)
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
    res.add("ddpg", "updates per block / repeats", f"{k} / {cfg.ddpg_repeats}")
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


# --------------------------------------------------------------------------------------------- 4. batch
def section_batch(res: Results, cfg: Settings) -> None:
    from benchmarks.batch_throughput import measure
    from benchmarks.machine_ceiling import (
        WORKLOADS,
        foreign_cpu_clock,
        in_processes,
        summarize,
        workload_items,
    )
    from cosim.batch import make_jobs
    from cosim.scenario import SCENARIO_DIR, load_scenario

    base = (SCENARIO_DIR / "oval_traffic30.toml").read_text()
    assert "count = 30" in base
    most = max(cfg.batch_runs)
    mid = sorted(cfg.batch_runs)[len(cfg.batch_runs) // 2] if len(cfg.batch_runs) > 2 else most
    with tempfile.TemporaryDirectory(prefix="cosim-bench-all-") as tmpd:
        tmp = Path(tmpd)
        scn = {}
        for v in sorted(set(cfg.batch_vehicles) | {PROFILE_VEHICLES}):
            p = tmp / f"bench_oval_v{v}.toml"
            p.write_text(base.replace("count = 30", f"count = {v}"))
            scn[v] = str(p)
            make_jobs([scn[v]], [CONTROLLER], [0])  # build the net before timing anything
        # (workers, runs, vehicles) of every batch, run interleaved over the repeats
        configs = [(1, most, PROFILE_VEHICLES), (2, most, PROFILE_VEHICLES)]
        configs += [(2, r, PROFILE_VEHICLES) for r in cfg.batch_runs]
        configs += [(2, mid, v) for v in cfg.batch_vehicles]
        configs = list(dict.fromkeys(configs))
        walls: dict[tuple[int, int, int], list[float]] = {c: [] for c in configs}
        info: dict[tuple[int, int, int], list[dict]] = {c: [] for c in configs}
        # the machine's ceiling in the same run: the same runs, bare SUMO and a tight loop in 1 and 2 plain
        # processes (benchmarks.machine_ceiling), interleaved with the batches
        ceiling_jobs = make_jobs([scn[PROFILE_VEHICLES]], [CONTROLLER], range(most), duration_s=cfg.batch_duration_s)
        steps = round(cfg.batch_duration_s / load_scenario(scn[PROFILE_VEHICLES]).step_length_s)
        ceiling: dict[tuple[str, int], list[dict[str, float]]] = {}
        k = 0
        busy0, own0 = foreign_cpu_clock()
        t_section = time.perf_counter()
        for rep in range(cfg.batch_repeats):
            for c in (configs if rep % 2 == 0 else configs[::-1]):  # alternate the order over the repeats
                w, r, v = c
                # a run whose ego leaves the road ends early ("lost"): accepted, counted in the table
                m = measure(w, r, cfg.batch_duration_s, CONTROLLER, scn[v], tmp / f"b{k}", ok_status=("ok", "lost"))
                k += 1
                walls[c].append(m["wall_s"])
                info[c].append(m)
            for kind in WORKLOADS:
                for procs in ((1, 2) if rep % 2 == 0 else (2, 1)):
                    items = workload_items(kind, ceiling_jobs, steps)
                    ceiling.setdefault((kind, procs), []).append(in_processes(kind, items, procs, tmp / f"c{k}"))
                    k += 1
        busy1, own1 = foreign_cpu_clock()
        section_s = time.perf_counter() - t_section
    wl = {c: median(x) for c, x in walls.items()}
    one, two = wl[(1, most, PROFILE_VEHICLES)], wl[(2, most, PROFILE_VEHICLES)]
    dur = f"{cfg.batch_duration_s:g} s runs, {CONTROLLER}"
    res.add("batch", f"1 worker: {most} runs x {PROFILE_VEHICLES} veh ({dur})", one, "s wall")
    res.add("batch", f"2 workers: {most} runs x {PROFILE_VEHICLES} veh", two, "s wall", "1 worker", one,
            one / two, ">= 1.8 (speed-up)", one / two >= 1.8, note="ratio = speed-up of 2 workers")
    cores = {w: median([m["worker_cores_used"] for m in info[(w, most, PROFILE_VEHICLES)]]) for w in (1, 2)}
    cpu1, cpu2 = one * cores[1], two * cores[2]  # worker CPU seconds of the whole batch
    res.add("batch", "  2 vs 1 worker with a core each (estimate: 2 x worker CPU 1 w / worker CPU 2 w)",
            2.0 * cpu1 / cpu2, "", "", None, None, headline=True,
            note="the wall speed-up where each worker has a core of its own; the supervisor's serial part aside")
    for c in ((1, most, PROFILE_VEHICLES), (2, most, PROFILE_VEHICLES)):
        ms = info[c]
        res.add("batch", f"  {c[0]} worker(s): process start per run", median([m["process_start_s"] for m in ms]),
                "s", "stepping per run", median([m["stepping_s_per_run"] for m in ms]),
                median([m["process_start_s"] / m["stepping_s_per_run"] for m in ms]))
        res.add("batch", f"  {c[0]} worker(s): busy share of the workers", median([m["worker_busy_share"] for m in ms]),
                "", "", None, None)
        res.add("batch", f"  {c[0]} worker(s): cores the workers got (CPU s / wall s)",
                median([m["worker_cores_used"] for m in ms]), "cores", "workers", float(c[0]),
                median([m["worker_cores_used"] for m in ms]) / c[0], headline=True,
                note="below the workers: other processes held the cores")
        res.add("batch", f"  {c[0]} worker(s): worker CPU per run", median([m["worker_cpu_s_per_run"] for m in ms]),
                "s", headline=True)
    ceil = summarize(ceiling)
    names = {"runs": f"the same {most} runs (execute_job) in plain processes",
             "sumo": f"bare SUMO stepping of the same traffic ({most} x {steps} steps)",
             "loop": f"tight Python loop ({most} chunks, little memory traffic)"}
    for kind, cr in ceil.items():
        res.add("batch", f"ceiling: {names[kind]}, 2 vs 1 processes", cr["speedup"], "x", "", None, None,
                headline=True, note=f"wall {cr['wall_1_s']:.3f} s (1) / {cr['wall_2_s']:.3f} s (2); "
                f"cores {cr['cores_1']:.2f} / {cr['cores_2']:.2f}")
        res.add("batch", f"  {kind}: CPU per item, 2 processes vs 1", cr["cpu_per_item_2_s"], "s", "1 process",
                cr["cpu_per_item_1_s"], cr["cpu_inflation"], headline=True,
                note="> 1: an item costs more CPU when both cores work")
    b1, b2 = walls[(1, most, PROFILE_VEHICLES)], walls[(2, most, PROFILE_VEHICLES)]
    p1, p2 = ([m["wall_s"] for m in ceiling[("runs", n)]] for n in (1, 2))
    paired = [(x1 / x2) / (y1 / y2) for x1, x2, y1, y2 in zip(b1, b2, p1, p2, strict=True)]
    foreign = (busy1 - busy0) - (own1 - own0)
    res.add("batch", "CPU other processes took during these batches", foreign, "CPU s", "the cores' time",
            (os.cpu_count() or 1) * section_s, foreign / ((os.cpu_count() or 1) * section_s), headline=True,
            note="from /proc/stat: well above 0, the 2-vs-1 figures are the other processes' as much as ours")
    res.add("batch", "batch 2-vs-1 speed-up / the same runs' 2-vs-1 in plain processes", median(paired), "", "",
            None, None, headline=True, note="median over the repeats of each repeat's pair of ratios; 1 = the batch "
            "machinery costs nothing, the rest is the machine: " + ", ".join(f"{x:.3f}" for x in paired))
    r0 = min(cfg.batch_runs)
    base_wall = wl[(2, r0, PROFILE_VEHICLES)]
    for r in cfg.batch_runs:
        wr = wl[(2, r, PROFILE_VEHICLES)]
        res.add("batch", f"2 workers: {r} runs x {PROFILE_VEHICLES} veh", wr, "s wall", f"{r0} runs", base_wall,
                wr / base_wall, note=f"{r / r0:g}x the runs", headline=r != r0)
    if len(cfg.batch_runs) > 1:
        r1 = max(cfg.batch_runs)
        marginal = (wl[(2, r1, PROFILE_VEHICLES)] - base_wall) / (r1 - r0)
        fixed = base_wall - r0 * marginal
        res.add("batch", "  marginal cost of one more run (2 workers)", marginal, "s", f"{r0}-run batch / {r0}",
                base_wall / r0, marginal / (base_wall / r0))
        res.add("batch", "  fixed cost of a batch (extrapolated to 0 runs)", fixed, "s", f"{r0}-run batch", base_wall,
                fixed / base_wall, headline=True)
    v0 = min(cfg.batch_vehicles)
    base_v = wl[(2, mid, v0)]
    for v in cfg.batch_vehicles:
        wv = wl[(2, mid, v)]
        lost = max(m["lost_runs"] for m in info[(2, mid, v)])
        steps_v = median([m["steps_total"] for m in info[(2, mid, v)]])
        res.add("batch", f"2 workers: {mid} runs x {v} veh", wv, "s wall", f"{v0} veh", base_v, wv / base_v,
                headline=v != v0, note=f"{steps_v:.0f} steps simulated" + (f", {lost} run(s) lost" if lost else ""))
        steps = median([m["sim_steps_per_s_per_worker"] for m in info[(2, mid, v)]])
        res.add("batch", f"  {v} veh: sim steps/s per worker", steps, "steps/s")
    from benchmarks.batch_throughput import sumo_start_vs_load

    fresh, loaded = sumo_start_vs_load()
    res.add("batch", "SUMO kept between runs: libsumo.load + first step", loaded * 1e3, "ms",
            "start + first step + close", fresh * 1e3, loaded / fresh, headline=True,
            note="what a worker keeping SUMO would save per run")
    res.add("batch", "repeats (median)", str(cfg.batch_repeats))


# --------------------------------------------------------------------------------------------- 5. profile
PROFILE_PARTS = (
    # (key, label, category): the World's named stages (cosim.world.STAGES) and the runner's own parts
    ("controller", "controller (FusionController.act)", "controller"),
    ("dynamics", "ego dynamics (single-track step)", "ego dynamics"),
    ("move", "moveToXY + setPreviousSpeed", "SUMO"),
    ("sumo_step", "SUMO step (simulationStep)", "SUMO"),
    ("events", "scripted events check", "Python overhead"),
    ("neighbours", "neighbour read (context subscription)", "SUMO"),
    ("projection", "track projection (project + delta_s)", "sensors"),
    ("contacts", "collision checks (check_contacts)", "collisions"),
    ("rays", "range finders (19 rays)", "sensors"),
    ("sectors", "opponent sectors (36)", "sensors"),
    ("sensors", "sensor assembly (TorcsSensors + nearby lists)", "Python overhead"),
    ("monitor", "event monitor (monitor.update, SUMO collision list)", "collisions"),
    ("snapshot", "Snapshot build", "Python overhead"),
    ("row", "runner row building (_row)", "Python overhead"),
    ("runner", "runner end checks (backwards / lost)", "Python overhead"),
    ("frame", "trace DataFrame (amortised per step)", "Python overhead"),
)


def profiled_run(steps: int, seed: int = 0, record: list | None = None,
                 record_sensors: list | None = None) -> tuple[dict[str, float], float, list]:
    """The runner's loop around the real :class:`cosim.world.World`, its stages timed by the world's own hook.

    Like :func:`cosim.runner.run_episode`, the episode ends early when the ego is lost (off the road or
    backwards); the controller, the row and the end checks are timed here. Returns (seconds per part summed
    over the steps, wall seconds of the loop, the trace rows).
    """
    from agents.registry import make_controller
    from benchmarks.cosim_speed import bench_scenario
    from cosim.runner import BACKWARDS_S, LOST_TRACK_POS, _row, controller_context
    from cosim.world import STAGES, World

    scn = bench_scenario(PROFILE_VEHICLES, steps)
    ctrl = make_controller(CONTROLLER, controller_context(scn))
    acc = dict.fromkeys((k for k, _, _ in PROFILE_PARTS), 0.0)
    assert set(STAGES) <= set(acc), "a World stage without a profile label"
    timing = False

    def on_stage(stage: str, seconds: float) -> None:
        if timing:
            acc[stage] += seconds

    world = World(scn, seed=seed, requirements=ctrl.requirements, on_stage=on_stage)
    pc = time.perf_counter
    rows: list[dict[str, object]] = []
    try:
        snap = world.reset()
        ctrl.reset(seed)
        timing = True
        backwards = 0.0
        t_start = pc()
        for _ in range(steps):
            t0 = pc()
            cmd = ctrl.act(snap.sensors)
            acc["controller"] += pc() - t0
            snap = world.step(cmd.steer, cmd.accel)
            t1 = pc()
            rows.append(_row(snap, cmd.components))
            t2 = pc()
            backwards = backwards + scn.step_length_s if math.cos(snap.sensors.angle) < 0 else 0.0
            lost = abs(snap.sensors.track_pos) > LOST_TRACK_POS or backwards >= BACKWARDS_S
            t3 = pc()
            acc["row"] += t2 - t1
            acc["runner"] += t3 - t2
            if record is not None:
                st = snap.ego
                record.append((st.x, st.y, st.yaw, st.speed))
            if record_sensors is not None:
                record_sensors.append(snap.sensors)
            if lost:
                break
        t0 = pc()
        pd.DataFrame(rows)
        acc["frame"] = pc() - t0
        wall = pc() - t_start
    finally:
        world.close()
    return acc, wall, rows


def moved_ego_sumo_only(track_poses: list[tuple[float, float, float, float]], seed: int = 0,
                        sensors: list | None = None) -> float:
    """Seconds per step of SUMO alone with the ego placed along a recorded co-sim path (moveToXY + step).

    With ``sensors`` (the snapshots recorded along that path), each step also reads the neighbours from the
    subscription and runs the controller on the recorded snapshot: the least a co-simulation step can do (SUMO
    must place the ego, the ego must see its neighbours, the controller must decide), with no world around it.
    """
    from agents.registry import make_controller
    from benchmarks.cosim_speed import bench_scenario
    from cosim.runner import controller_context
    from cosim.session import SumoSession
    from cosim.tracks import load_track
    from cosim.world import World

    scn = bench_scenario(PROFILE_VEHICLES, len(track_poses))
    w = World(scn, seed=seed)  # for the ego's size and the same first step as the co-sim
    session = SumoSession(scn, load_track(scn.track, scn.loop_edges), seed, w.params.length, w.params.width)
    ctrl = make_controller(CONTROLLER, controller_context(scn)) if sensors is not None else None
    session.start()
    try:
        move, step = session.move_ego, session.step
        x, y, yaw, v = track_poses[0]
        move(x, y, yaw, v)
        step()
        if ctrl is None:
            t0 = time.perf_counter()
            for x, y, yaw, v in track_poses:
                move(x, y, yaw, v)
                step()
            return (time.perf_counter() - t0) / len(track_poses)
        assert sensors is not None and len(sensors) == len(track_poses)
        ctrl.reset(seed)
        act, neighbours = ctrl.act, session.neighbours
        t0 = time.perf_counter()
        for (x, y, yaw, v), snap in zip(track_poses, sensors, strict=True):
            act(snap)
            move(x, y, yaw, v)
            step()
            neighbours()
        return (time.perf_counter() - t0) / len(track_poses)
    finally:
        session.close()


def section_profile(res: Results, cfg: Settings, latency_us: float | None) -> None:
    from benchmarks.cosim_speed import bare_steps_per_s, bench_scenario

    # episodes of at most 1000 steps (seeds 0, 1, ...): the fusion sometimes loses the road in long runs
    n_ep = max(1, math.ceil(cfg.profile_steps / 1000))
    ep_steps = math.ceil(cfg.profile_steps / n_ep)
    from cosim.geometry import rays as geometry  # the range finders' module (its _rays)

    compiled = geometry._rays
    rays_np: list[float] = []
    rays_c: list[float] = []
    accs, walls, floors, minimals, bares = [], [], [], [], []  # per repeat: per-step figures
    done = []
    for _ in range(cfg.profile_repeats):  # interleaved with its two SUMO-only baselines
        acc_r = dict.fromkeys((k for k, _, _ in PROFILE_PARTS), 0.0)
        wall_r = floor_r = minimal_r = bare_r = 0.0
        n_r = 0
        for seed in range(n_ep):
            poses: list = []
            snaps: list = []
            acc, wall, rows = profiled_run(ep_steps, seed=seed, record=poses, record_sensors=snaps)
            n = len(rows)
            for key in acc_r:
                acc_r[key] += acc[key]
            wall_r += wall
            n_r += n
            floor_r += moved_ego_sumo_only(poses, seed) * n
            minimal_r += moved_ego_sumo_only(poses, seed, sensors=snaps) * n
            bare_r += n / bare_steps_per_s(bench_scenario(PROFILE_VEHICLES, ep_steps), n, seed)
            if compiled is not None:  # the same episode with the numpy range finders (before cosim/_rays.c)
                geometry._rays = None
                try:
                    acc_np, _, rows_np = profiled_run(ep_steps, seed=seed)
                finally:
                    geometry._rays = compiled
                rays_np.append(acc_np["rays"] / len(rows_np))
                rays_c.append(acc["rays"] / n)
        accs.append({k: v / n_r for k, v in acc_r.items()})
        walls.append(wall_r / n_r)
        floors.append(floor_r / n_r)
        minimals.append(minimal_r / n_r)
        bares.append(bare_r / n_r)
        done.append(n_r)
    total_us = median(walls) * 1e6
    per = {k: median([a[k] for a in accs]) * 1e6 for k, _, _ in PROFILE_PARTS}
    unattributed = total_us - sum(per.values())
    cats: dict[str, float] = {}
    for key, label, cat in PROFILE_PARTS:
        res.add("profile", f"[{cat}] {label}", per[key], "us/step", "step total", total_us, per[key] / total_us)
        cats[cat] = cats.get(cat, 0.0) + per[key]
    res.add("profile", "[Python overhead] loop glue, timers (unattributed)", unattributed, "us/step", "step total",
            total_us, unattributed / total_us)
    cats["Python overhead"] = cats.get("Python overhead", 0.0) + unattributed
    res.add("profile", "step total (runner loop, instrumented)", total_us, "us/step")
    if rays_np:
        rc, rn = median(rays_c) * 1e6, median(rays_np) * 1e6
        res.add("profile", "range finders: compiled loop (cosim/_rays.c) vs numpy, same episodes", rc, "us/step",
                "numpy range finders", rn, rc / rn, headline=True, note=f"{rn / rc:.1f}x faster")
    for cat in sorted(cats, key=lambda c: -cats[c]):
        res.add("profile", f"by category: {cat}", cats[cat], "us/step", "step total", total_us, cats[cat] / total_us,
                headline=True)
    floor_us, bare_us = median(floors) * 1e6, median(bares) * 1e6
    res.add("profile", "SUMO alone, ego moved along the same path (moveToXY + step)", floor_us, "us/step",
            "step total", total_us, floor_us / total_us, note="what SUMO costs the co-sim, no Python around it")
    res.add("profile", "SUMO alone, ego driven by SUMO (bare)", bare_us, "us/step", "SUMO alone, ego moved",
            floor_us, bare_us / floor_us)
    res.add("profile", "bare step / SUMO alone with the ego moved", floor_us, "us/step", "bare", bare_us,
            bare_us / floor_us, headline=True, note="the ceiling of any loop that moves the ego in SUMO")
    minimal_us = median(minimals) * 1e6
    res.add("profile", "bare step / SUMO + neighbour read + controller on the recorded snapshots, nothing else",
            minimal_us, "us/step", "bare", bare_us, bare_us / minimal_us, ">= 0.5", bare_us / minimal_us >= 0.5,
            headline=True, note="the ceiling of a loop with this controller, with sensors, dynamics, collisions "
            "and records free")
    res.add("profile", "co-sim step / bare step (this section)", total_us, "us/step", "bare", bare_us,
            bare_us / total_us, ">= 0.5", bare_us / total_us >= 0.5, note="ratio = bare / co-sim (runner loop)")
    res.add("profile", "a step at 0.5 x bare speed may take", 2 * bare_us, "us/step", "step total", total_us,
            2 * bare_us / total_us, note="Python budget = this - SUMO alone (ego moved)")
    if latency_us:
        res.add("profile", "controller in the loop vs on recorded snapshots (section 2, pinned)", per["controller"],
                "us/step", "section 2 median", latency_us, per["controller"] / latency_us,
                note="in the loop SUMO's step evicts the actor's 0.5 MB of weights from the caches")
    res.add("profile", "steps (episodes of <= 1000 steps, seeds 0..) / repeats (median)",
            f"{min(done)} ({n_ep} episodes) / {cfg.profile_repeats}")


# --------------------------------------------------------------------------------------------- main
def summary_rows(res: Results) -> pd.DataFrame:
    df = res.frame()
    return df[df["headline"]]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the ~2 minute version (fewer steps and repeats)")
    ap.add_argument("--goals", action="store_true", help="only what the goals need (see GOALS), fewer repeats")
    ap.add_argument("--csv", type=Path, default=None, help="write every figure to this CSV file")
    ap.add_argument("--ddpg-before", default=None, metavar="REV",
                    help="also time the DDPG learner of git revision REV, interleaved (before/after a change)")
    ap.add_argument("--only", default="cosim,latency,ddpg,batch,profile",
                    help="comma-separated sections to run (default: all)")
    a = ap.parse_args(argv)
    cfg = GOALS if a.goals else QUICK if a.quick else FULL
    only = {s.strip() for s in a.only.split(",") if s.strip()}
    unknown = only - {"cosim", "latency", "ddpg", "batch", "profile"}
    if unknown:
        ap.error(f"unknown sections {sorted(unknown)}")
    res = Results()
    t_all = time.perf_counter()
    describe_machine(res)
    print_table(res.frame("machine"), "machine")
    from cosim.tracks import load_track

    load_track("oval")  # build the net before timing anything
    cosim = None
    shared: dict[str, object] = {}
    timings = {}
    sections = [
        ("cosim", "1. co-simulation steps/s vs bare libsumo and vs TraCI", lambda: section_cosim(res, cfg)),
        ("latency", "2. fusion controller decision time per step (one core)",
         lambda: section_latency(res, cfg, 1e6 / cosim[PROFILE_VEHICLES]["cosim"] if cosim else None)),
        ("batch", "4. batch throughput: workers, runs, traffic", lambda: section_batch(res, cfg)),
        ("ddpg", "3. DDPG learner updates/s vs a plain torch loop and the arithmetic floor",
         lambda: section_ddpg(res, cfg, a.ddpg_before)),
        ("profile", f"5. per-step profile of the co-simulation loop ({CONTROLLER}, {PROFILE_VEHICLES} vehicles)",
         lambda: section_profile(res, cfg, cast("float | None", shared.get("latency")))),
    ]
    for key, title, fn in sections:
        if key not in only:
            continue
        t0 = time.perf_counter()
        gc.collect()
        out = fn()
        shared[key] = out
        if key == "cosim":
            cosim = out
        timings[key] = time.perf_counter() - t0
        print_table(res.frame(key), f"{title}  [{timings[key]:.0f} s]")
    la = os.getloadavg()
    res.add("machine", "load average at end (1/5/15 min)", " / ".join(f"{x:.2f}" for x in la))
    res.add("machine", "suite wall time", time.perf_counter() - t_all, "s", "", None, None,
            "< 600 s" if not a.quick else "~120 s")
    summ = summary_rows(res)
    if len(summ):
        print_table(summ, "goals")
    print(f"\nload average at end (1/5/15 min): {res.rows[-2]['value']}; suite wall time "
          f"{res.rows[-1]['value']:.0f} s")
    if a.csv:
        a.csv.parent.mkdir(parents=True, exist_ok=True)
        res.frame().to_csv(a.csv, index=False)
        print(f"wrote {a.csv}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
