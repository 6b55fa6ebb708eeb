"""Section ``latency``: ``FusionController.act`` per call on sensor snapshots recorded in a 30-vehicle run.

Median and 99th percentile on one pinned core (goal: median < 100 us), with the DDPG term (observation +
actor forward), the APF, path tracking and ``fuse`` timed apart on the same snapshots.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from benchmarks.common import CONTROLLER, PROFILE_VEHICLES, Results, Settings, median

TOTAL = "FusionController.act (total)"
TERMS = ("  DDPG term: DDPGController.act", "  APF (apf_paper, 36 sectors)",
         "  path tracking (PathTrackingController.act)", "  fuse()")
"""The four terms of the fused decision, timed alone (their sum against the total gives the glue)."""

Parts = dict[str, tuple[Callable[[list], np.ndarray], list]]


def record_sensors(steps: int, vehicles: int) -> list:
    """TORCS sensor snapshots of a real fusion run with ``vehicles`` background cars."""
    from benchmarks.cosim_speed import bench_scenario
    from cosim.registry import make_controller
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


def timed_parts(sensors: list, steps: int) -> Parts:
    """Each timed part: a function timing every call over its inputs, and those inputs (snapshots or the
    actor's observations or fuse's six terms, all from ``sensors``)."""
    from agents.apf import apf_paper
    from agents.controllers import tracking_for
    from agents.fusion import fuse
    from benchmarks.cosim_speed import bench_scenario
    from cosim.registry import make_controller
    from cosim.runner import controller_context

    ctx = controller_context(bench_scenario(PROFILE_VEHICLES, steps))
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
    return {
        TOTAL: (run_fusion, sensors),
        TERMS[0]: (lambda xs: _per_call_ns(policy.act, xs), sensors),
        "    observation vector (obs_fn)": (lambda xs: _per_call_ns(policy.obs_fn, xs), sensors),
        "    actor forward (ActorInference)": (lambda xs: _per_call_ns(actor, xs), obs),
        TERMS[1]: (lambda xs: _per_call_ns(lambda s: apf_paper(s.opponents), xs), sensors),
        TERMS[2]: (run_tracking, sensors),
        TERMS[3]: (lambda xs: _per_call_ns(lambda t: fuse(t[0], t[1], t[2], t[3], t[4], t[5], w), xs), terms),
        "timer + call overhead (empty lambda)": (lambda xs: _per_call_ns(lambda _s: None, xs), sensors),
    }


def time_on_one_core(parts: Parts, repeats: int) -> tuple[dict[str, list[float]], dict[str, list[float]], int]:
    """Median and p99 microseconds per call of every part over the repeats, with this process pinned to one
    CPU (its affinity restored afterwards); and that CPU."""
    old_aff = os.sched_getaffinity(0)
    cpu = max(old_aff)
    os.sched_setaffinity(0, {cpu})
    med: dict[str, list[float]] = {k: [] for k in parts}
    p99: dict[str, list[float]] = {k: [] for k in parts}
    try:
        for fn, xs in parts.values():  # warm-up
            fn(xs[:200])
        for _ in range(repeats):
            for name, (fn, xs) in parts.items():
                ns = fn(xs)
                med[name].append(float(np.median(ns)) / 1e3)
                p99[name].append(float(np.percentile(ns, 99)) / 1e3)
    finally:
        os.sched_setaffinity(0, old_aff)
    return med, p99, cpu


def add_latency_rows(res: Results, med: dict[str, list[float]], p99: dict[str, list[float]],
                     step_us_30: float | None) -> float:
    """The rows of every part and of the glue; returns the total's median (us)."""
    total = median(med[TOTAL])
    for name in med:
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
    glue = total - sum(median(med[k]) for k in TERMS)
    res.add("latency", "  glue + colder caches (total - the four terms timed alone)", glue, "us",
            "FusionController.act", total, glue / total,
            note="dict copies, Command, observe_applied; each term alone runs with warm caches")
    return total


def section_latency(res: Results, cfg: Settings, step_us_30: float | None) -> float:
    """The section's rows; ``step_us_30``: a co-sim step at 30 vehicles (section ``cosim``) if measured.
    Returns the fusion controller's median microseconds per call."""
    sensors = record_sensors(cfg.latency_steps, PROFILE_VEHICLES)
    parts = timed_parts(sensors, cfg.latency_steps)
    med, p99, cpu = time_on_one_core(parts, cfg.latency_repeats)
    total = add_latency_rows(res, med, p99, step_us_30)
    return total
    res.add("latency", "snapshots / repeats / pinned CPU", f"{len(sensors)} / {cfg.latency_repeats} / cpu {cpu}")
