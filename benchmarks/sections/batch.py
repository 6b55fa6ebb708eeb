"""Section ``batch``: batch wall time with 1 and 2 workers, and how it grows with its runs and the traffic.

The batches are :mod:`benchmarks.batch_throughput`'s. Beside them, interleaved in the same run, the machine's
own 2-vs-1 ceiling: the same runs, bare SUMO and a tight loop in 1 and 2 plain processes
(:mod:`benchmarks.machine_ceiling`), and the CPU other processes took meanwhile.
"""

from __future__ import annotations

import os
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from benchmarks.common import CONTROLLER, PROFILE_VEHICLES, Results, Settings, interleaved, median

Config = tuple[int, int, int]
"""(workers, runs, background vehicles) of one batch."""


@dataclass
class BatchSamples:
    """Every batch's and plain-process workload's measurements over the repeats."""

    walls: dict[Config, list[float]]
    info: dict[Config, list[dict]]
    ceiling: dict[tuple[str, int], list[dict[str, float]]]  # (workload, processes): in_processes figures
    ceiling_steps: int  # bare SUMO steps per run of the ceiling's ``sumo`` workload
    foreign_cpu_s: float  # CPU seconds other processes took during the batches
    section_s: float  # wall seconds of the timed part


def batch_scenarios(tmp: Path, cfg: Settings) -> dict[int, str]:
    """Scenario files of the 30-vehicle oval with each vehicle count, their nets built (not timed)."""
    from cosim.batch import make_jobs
    from cosim.scenario import SCENARIO_DIR

    base = (SCENARIO_DIR / "oval_traffic30.toml").read_text()
    assert "count = 30" in base
    scn = {}
    for v in sorted(set(cfg.batch_vehicles) | {PROFILE_VEHICLES}):
        p = tmp / f"bench_oval_v{v}.toml"
        p.write_text(base.replace("count = 30", f"count = {v}"))
        scn[v] = str(p)
        make_jobs([scn[v]], [CONTROLLER], [0])  # build the net before timing anything
    return scn


def batch_configs(cfg: Settings, most: int, mid: int) -> list[Config]:
    """Every batch of the section once: 1 and 2 workers, each run count, each vehicle count."""
    configs = [(1, most, PROFILE_VEHICLES), (2, most, PROFILE_VEHICLES)]
    configs += [(2, r, PROFILE_VEHICLES) for r in cfg.batch_runs]
    configs += [(2, mid, v) for v in cfg.batch_vehicles]
    return list(dict.fromkeys(configs))


def sample_batches(cfg: Settings, configs: list[Config], most: int) -> BatchSamples:
    """The batches and the ceiling's workloads, interleaved over the repeats (order alternating)."""
    from benchmarks.batch_throughput import measure
    from benchmarks.machine_ceiling import WORKLOADS, foreign_cpu_clock, in_processes, workload_items
    from cosim.batch import make_jobs
    from cosim.scenario import load_scenario

    with tempfile.TemporaryDirectory(prefix="cosim-bench-all-") as tmpd:
        tmp = Path(tmpd)
        scn = batch_scenarios(tmp, cfg)
        walls: dict[Config, list[float]] = {c: [] for c in configs}
        info: dict[Config, list[dict]] = {c: [] for c in configs}
        ceiling_jobs = make_jobs([scn[PROFILE_VEHICLES]], [CONTROLLER], range(most), duration_s=cfg.batch_duration_s)
        steps = round(cfg.batch_duration_s / load_scenario(scn[PROFILE_VEHICLES]).step_length_s)
        ceiling: dict[tuple[str, int], list[dict[str, float]]] = {}
        k = 0
        busy0, own0 = foreign_cpu_clock()
        t_section = time.perf_counter()
        for rep in range(cfg.batch_repeats):
            for c in interleaved(configs, rep):
                w, r, v = c
                # a run whose ego leaves the road ends early ("lost"): accepted, counted in the table
                m = measure(w, r, cfg.batch_duration_s, CONTROLLER, scn[v], tmp / f"b{k}", ok_status=("ok", "lost"))
                k += 1
                walls[c].append(m["wall_s"])
                info[c].append(m)
            for kind in WORKLOADS:
                for procs in interleaved((1, 2), rep):
                    items = workload_items(kind, ceiling_jobs, steps)
                    ceiling.setdefault((kind, procs), []).append(in_processes(kind, items, procs, tmp / f"c{k}"))
                    k += 1
        busy1, own1 = foreign_cpu_clock()
        section_s = time.perf_counter() - t_section
    return BatchSamples(walls, info, ceiling, steps, (busy1 - busy0) - (own1 - own0), section_s)


def add_worker_rows(res: Results, cfg: Settings, s: BatchSamples, wl: dict[Config, float], most: int) -> None:
    """1 against 2 workers on the largest batch: wall, the per-core estimate, and each one's breakdown."""
    one, two = wl[(1, most, PROFILE_VEHICLES)], wl[(2, most, PROFILE_VEHICLES)]
    dur = f"{cfg.batch_duration_s:g} s runs, {CONTROLLER}"
    res.add("batch", f"1 worker: {most} runs x {PROFILE_VEHICLES} veh ({dur})", one, "s wall")
    res.add("batch", f"2 workers: {most} runs x {PROFILE_VEHICLES} veh", two, "s wall", "1 worker", one,
            one / two, ">= 1.8 (speed-up)", one / two >= 1.8, note="ratio = speed-up of 2 workers")
    cores = {w: median([m["worker_cores_used"] for m in s.info[(w, most, PROFILE_VEHICLES)]]) for w in (1, 2)}
    cpu1, cpu2 = one * cores[1], two * cores[2]  # worker CPU seconds of the whole batch
    res.add("batch", "  2 vs 1 worker with a core each (estimate: 2 x worker CPU 1 w / worker CPU 2 w)",
            2.0 * cpu1 / cpu2, "", "", None, None, headline=True,
            note="the wall speed-up where each worker has a core of its own; the supervisor's serial part aside")
    for c in ((1, most, PROFILE_VEHICLES), (2, most, PROFILE_VEHICLES)):
        ms = s.info[c]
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


def add_ceiling_rows(res: Results, s: BatchSamples, most: int) -> None:
    """The machine's 2-vs-1 ceiling per workload, the other processes' CPU, and the batch against the ceiling."""
    from benchmarks.machine_ceiling import summarize

    names = {"runs": f"the same {most} runs (execute_job) in plain processes",
             "sumo": f"bare SUMO stepping of the same traffic ({most} x {s.ceiling_steps} steps)",
             "loop": f"tight Python loop ({most} chunks, little memory traffic)"}
    for kind, cr in summarize(s.ceiling).items():
        res.add("batch", f"ceiling: {names[kind]}, 2 vs 1 processes", cr["speedup"], "x", "", None, None,
                headline=True, note=f"wall {cr['wall_1_s']:.3f} s (1) / {cr['wall_2_s']:.3f} s (2); "
                f"cores {cr['cores_1']:.2f} / {cr['cores_2']:.2f}")
        res.add("batch", f"  {kind}: CPU per item, 2 processes vs 1", cr["cpu_per_item_2_s"], "s", "1 process",
                cr["cpu_per_item_1_s"], cr["cpu_inflation"], headline=True,
                note="> 1: an item costs more CPU when both cores work")
    b1, b2 = s.walls[(1, most, PROFILE_VEHICLES)], s.walls[(2, most, PROFILE_VEHICLES)]
    p1, p2 = ([m["wall_s"] for m in s.ceiling[("runs", n)]] for n in (1, 2))
    paired = [(x1 / x2) / (y1 / y2) for x1, x2, y1, y2 in zip(b1, b2, p1, p2, strict=True)]
    cores_time = (os.cpu_count() or 1) * s.section_s
    res.add("batch", "CPU other processes took during these batches", s.foreign_cpu_s, "CPU s", "the cores' time",
            cores_time, s.foreign_cpu_s / cores_time, headline=True,
            note="from /proc/stat: well above 0, the 2-vs-1 figures are the other processes' as much as ours")
    res.add("batch", "batch 2-vs-1 speed-up / the same runs' 2-vs-1 in plain processes", median(paired), "", "",
            None, None, headline=True, note="median over the repeats of each repeat's pair of ratios; 1 = the batch "
            "machinery costs nothing, the rest is the machine: " + ", ".join(f"{x:.3f}" for x in paired))


def add_runs_rows(res: Results, cfg: Settings, wl: dict[Config, float]) -> None:
    """2-worker wall time against the number of runs, and the marginal and fixed cost of a batch."""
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


def add_traffic_rows(res: Results, cfg: Settings, s: BatchSamples, wl: dict[Config, float], mid: int) -> None:
    """2-worker wall time against the background traffic, and the simulation speed per worker."""
    v0 = min(cfg.batch_vehicles)
    base_v = wl[(2, mid, v0)]
    for v in cfg.batch_vehicles:
        ms = s.info[(2, mid, v)]
        wv = wl[(2, mid, v)]
        lost = max(m["lost_runs"] for m in ms)
        steps_v = median([m["steps_total"] for m in ms])
        res.add("batch", f"2 workers: {mid} runs x {v} veh", wv, "s wall", f"{v0} veh", base_v, wv / base_v,
                headline=v != v0, note=f"{steps_v:.0f} steps simulated" + (f", {lost} run(s) lost" if lost else ""))
        res.add("batch", f"  {v} veh: sim steps/s per worker", median([m["sim_steps_per_s_per_worker"] for m in ms]),
                "steps/s")


def section_batch(res: Results, cfg: Settings) -> None:
    """The section's rows, then what keeping SUMO between runs would save (timed after the batches)."""
    from benchmarks.batch_throughput import sumo_start_vs_load

    most = max(cfg.batch_runs)
    mid = sorted(cfg.batch_runs)[len(cfg.batch_runs) // 2] if len(cfg.batch_runs) > 2 else most
    s = sample_batches(cfg, batch_configs(cfg, most, mid), most)
    wl = {c: median(x) for c, x in s.walls.items()}
    add_worker_rows(res, cfg, s, wl, most)
    add_ceiling_rows(res, s, most)
    add_runs_rows(res, cfg, wl)
    add_traffic_rows(res, cfg, s, wl, mid)
    fresh, loaded = sumo_start_vs_load()
    res.add("batch", "SUMO kept between runs: libsumo.load + first step", loaded * 1e3, "ms",
            "start + first step + close", fresh * 1e3, loaded / fresh, headline=True,
            note="what a worker keeping SUMO would save per run")
    res.add("batch", "repeats (median)", str(cfg.batch_repeats))
