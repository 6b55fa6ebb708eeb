"""Section ``profile``: where one co-simulation step's time goes (fusion, 30 vehicles).

The runner's loop around the real World, each of its named stages timed by its ``on_stage`` hook, and the
runner's own parts (controller, row, end checks); against SUMO alone with the ego moved along the same path,
with and without the neighbour read and the controller, and against bare SUMO stepping.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import pandas as pd

from benchmarks.common import CONTROLLER, PROFILE_VEHICLES, Results, Settings, median
from benchmarks.sections.compiled import numpy_rays, rays_compiled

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
EPISODE_STEPS = 1000
"""Longest episode profiled (seeds 0, 1, ... make up the steps): the fusion sometimes loses the road in long runs."""


def profiled_run(steps: int, seed: int = 0, record: list | None = None,
                 record_sensors: list | None = None) -> tuple[dict[str, float], float, list]:
    """The runner's loop around the real :class:`cosim.world.World`, its stages timed by the world's own hook.

    Like :func:`cosim.runner.run_episode`, the episode ends early when the ego is lost (off the road or
    backwards); the controller, the row and the end checks are timed here. Returns (seconds per part summed
    over the steps, wall seconds of the loop, the trace rows).
    """
    from benchmarks.cosim_speed import bench_scenario
    from cosim.registry import make_controller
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
    from benchmarks.cosim_speed import bench_scenario
    from cosim.registry import make_controller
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


@dataclass
class ProfileSamples:
    """Per repeat: seconds per step of each part, of the loop, and of its SUMO-only baselines; steps done."""

    accs: list[dict[str, float]] = field(default_factory=list)
    walls: list[float] = field(default_factory=list)
    floors: list[float] = field(default_factory=list)  # SUMO alone, ego moved along the same path
    minimals: list[float] = field(default_factory=list)  # the same + neighbour read + controller
    bares: list[float] = field(default_factory=list)  # SUMO alone, ego driven by SUMO
    done: list[int] = field(default_factory=list)
    rays_c: list[float] = field(default_factory=list)  # per episode: the compiled range finders
    rays_np: list[float] = field(default_factory=list)  # the same episode with the numpy ones


def sample_repeat(s: ProfileSamples, n_ep: int, ep_steps: int) -> None:
    """One repeat: ``n_ep`` episodes, each followed by its SUMO-only baselines on the same path."""
    from benchmarks.cosim_speed import bare_steps_per_s, bench_scenario

    compiled = rays_compiled()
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
        if compiled:  # the same episode with the numpy range finders (before cosim/_rays.c)
            with numpy_rays():
                acc_np, _, rows_np = profiled_run(ep_steps, seed=seed)
            s.rays_np.append(acc_np["rays"] / len(rows_np))
            s.rays_c.append(acc["rays"] / n)
    s.accs.append({k: v / n_r for k, v in acc_r.items()})
    s.walls.append(wall_r / n_r)
    s.floors.append(floor_r / n_r)
    s.minimals.append(minimal_r / n_r)
    s.bares.append(bare_r / n_r)
    s.done.append(n_r)


def add_part_rows(res: Results, s: ProfileSamples) -> tuple[float, dict[str, float]]:
    """Each part's and category's share of the step; returns the step total and each part (us per step)."""
    total_us = median(s.walls) * 1e6
    per = {k: median([a[k] for a in s.accs]) * 1e6 for k, _, _ in PROFILE_PARTS}
    unattributed = total_us - sum(per.values())
    cats: dict[str, float] = {}
    for key, label, cat in PROFILE_PARTS:
        res.add("profile", f"[{cat}] {label}", per[key], "us/step", "step total", total_us, per[key] / total_us)
        cats[cat] = cats.get(cat, 0.0) + per[key]
    res.add("profile", "[Python overhead] loop glue, timers (unattributed)", unattributed, "us/step", "step total",
            total_us, unattributed / total_us)
    cats["Python overhead"] = cats.get("Python overhead", 0.0) + unattributed
    res.add("profile", "step total (runner loop, instrumented)", total_us, "us/step")
    if s.rays_np:
        rc, rn = median(s.rays_c) * 1e6, median(s.rays_np) * 1e6
        res.add("profile", "range finders: compiled loop (cosim/_rays.c) vs numpy, same episodes", rc, "us/step",
                "numpy range finders", rn, rc / rn, headline=True, note=f"{rn / rc:.1f}x faster")
    for cat in sorted(cats, key=lambda c: -cats[c]):
        res.add("profile", f"by category: {cat}", cats[cat], "us/step", "step total", total_us, cats[cat] / total_us,
                headline=True)
    return total_us, per


def add_ceiling_rows(res: Results, s: ProfileSamples, total_us: float) -> None:
    """The step against SUMO alone (ego moved, or driven by SUMO) and the least loop with this controller."""
    floor_us, bare_us = median(s.floors) * 1e6, median(s.bares) * 1e6
    res.add("profile", "SUMO alone, ego moved along the same path (moveToXY + step)", floor_us, "us/step",
            "step total", total_us, floor_us / total_us, note="what SUMO costs the co-sim, no Python around it")
    res.add("profile", "SUMO alone, ego driven by SUMO (bare)", bare_us, "us/step", "SUMO alone, ego moved",
            floor_us, bare_us / floor_us)
    res.add("profile", "bare step / SUMO alone with the ego moved", floor_us, "us/step", "bare", bare_us,
            bare_us / floor_us, headline=True, note="the ceiling of any loop that moves the ego in SUMO")
    minimal_us = median(s.minimals) * 1e6
    res.add("profile", "bare step / SUMO + neighbour read + controller on the recorded snapshots, nothing else",
            minimal_us, "us/step", "bare", bare_us, bare_us / minimal_us, ">= 0.5", bare_us / minimal_us >= 0.5,
            headline=True, note="the ceiling of a loop with this controller, with sensors, dynamics, collisions "
            "and records free")
    res.add("profile", "co-sim step / bare step (this section)", total_us, "us/step", "bare", bare_us,
            bare_us / total_us, ">= 0.5", bare_us / total_us >= 0.5, note="ratio = bare / co-sim (runner loop)")
    res.add("profile", "a step at 0.5 x bare speed may take", 2 * bare_us, "us/step", "step total", total_us,
            2 * bare_us / total_us, note="Python budget = this - SUMO alone (ego moved)")


def section_profile(res: Results, cfg: Settings, latency_us: float | None) -> None:
    """The section's rows; ``latency_us``: the controller's median on recorded snapshots (section ``latency``)."""
    n_ep = max(1, math.ceil(cfg.profile_steps / EPISODE_STEPS))
    ep_steps = math.ceil(cfg.profile_steps / n_ep)
    s = ProfileSamples()
    for _ in range(cfg.profile_repeats):  # interleaved with its two SUMO-only baselines
        sample_repeat(s, n_ep, ep_steps)
    total_us, per = add_part_rows(res, s)
    add_ceiling_rows(res, s, total_us)
    if latency_us:
        res.add("profile", "controller in the loop vs on recorded snapshots (section 2, pinned)", per["controller"],
                "us/step", "section 2 median", latency_us, per["controller"] / latency_us,
                note="in the loop SUMO's step evicts the actor's 0.5 MB of weights from the caches")
    res.add("profile", f"steps (episodes of <= {EPISODE_STEPS} steps, seeds 0..) / repeats (median)",
            f"{min(s.done)} ({n_ep} episodes) / {cfg.profile_repeats}")
