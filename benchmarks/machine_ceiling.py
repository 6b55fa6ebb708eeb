"""The machine's own 2-vs-1 ceiling: the same work in 1 and in 2 plain processes, none of the batch machinery.

    python -m benchmarks.machine_ceiling [--runs 8] [--duration 60] [--controller fusion] [--repeat 3]

A batch's 2-vs-1 speed-up can be no better than what two independent processes get on this machine. Three
workloads, each split into a fixed share per process (``items[i::procs]``, no supervisor, no pipes):

- ``runs``: the batch's own runs (:func:`cosim.batch.execute.execute_job`, result files written), the ceiling
  for the batch itself;
- ``sumo``: bare libsumo stepping of the same traffic (SUMO alone, the ego driven by SUMO);
- ``loop``: a tight pure-Python integer loop: almost no memory traffic, so it shows what the cores give when
  caches and memory are not the limit (a VM whose two vCPUs share a physical core, or a clock that drops
  when both cores work, shows here too).

Processes start as the batch's workers do (:func:`cosim.batch.local.pool_context`). For each workload:
wall seconds with 1 and with 2 processes, their ratio (the speed-up), and CPU seconds per unit of work (a
run, a bare run, a loop chunk) with 1 and 2 processes: how much more a unit costs when both cores work.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from benchmarks.common import bare_sumo_seconds, children_cpu_s, interleaved

WORKLOADS = ("runs", "sumo", "loop")
LOOP_CHUNK = 1_000_000
"""Iterations of one unit of the ``loop`` workload (its CPU time per chunk: benchmarks/RECORDS.md)."""


def foreign_cpu_clock() -> tuple[float, float]:
    """(CPU seconds the whole machine has been busy, CPU seconds of this process and its waited-for children).

    The difference of two readings' differences is what other processes took in between (Linux
    ``/proc/stat``; NaN elsewhere): on a shared machine, the figures measured while it was large are the
    other processes' as much as ours.
    """
    own = sum(getattr(resource.getrusage(who), f) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
              for f in ("ru_utime", "ru_stime"))
    try:
        with open("/proc/stat") as f:
            ticks = [int(x) for x in f.readline().split()[1:]]
    except (OSError, ValueError):
        return float("nan"), own
    busy = sum(ticks[:8]) - ticks[3] - ticks[4]  # all but idle and iowait (guest time is inside user)
    return busy / os.sysconf("SC_CLK_TCK"), own


def spin(n: int) -> int:
    """A tight integer loop (a linear congruential generator): the interpreter's few KB of hot code and data."""
    x = 1
    for _ in range(n):
        x = (x * 1103515245 + 12345) & 0x7FFFFFFF
    return x


def bare_run(scenario: str, seed: int, steps: int) -> None:
    """``steps`` bare SUMO steps of ``scenario`` (same net and traffic as its run, the ego driven by SUMO)."""
    from cosim.scenario import load_scenario

    bare_sumo_seconds(load_scenario(scenario, seed=seed), steps, seed)


def _work(kind: str, items: Sequence[Any], out_dir: str) -> None:
    """One plain process's share of a workload (module level: a forkserver child imports it)."""
    if kind == "runs":
        from cosim.batch.execute import execute_job

        for job in items:
            execute_job(job, out_dir)
    elif kind == "sumo":
        for scenario, seed, steps in items:
            bare_run(scenario, seed, steps)
    else:
        for n in items:
            spin(n)


def in_processes(kind: str, items: Sequence[Any], procs: int, out_dir: Path) -> dict[str, float]:
    """Run ``items`` of workload ``kind`` in ``procs`` plain processes (share ``items[i::procs]`` each).

    Returns the wall seconds from the first start to the last exit and the processes' CPU seconds (user +
    system, from ``RUSAGE_CHILDREN``), also per item.
    """
    from cosim.batch.local import pool_context

    ctx = pool_context()
    cpu0 = children_cpu_s()
    t0 = time.perf_counter()
    ps = [ctx.Process(target=_work, args=(kind, list(items[i::procs]), str(out_dir / f"p{i}")))
          for i in range(procs)]
    for p in ps:
        p.start()
    for p in ps:
        p.join()
    wall = time.perf_counter() - t0
    cpu = children_cpu_s() - cpu0
    bad = [p.exitcode for p in ps if p.exitcode != 0]
    if bad:
        raise RuntimeError(f"{kind}: a plain process exited with {bad[0]}")
    return figures(wall, cpu, len(items))


def figures(wall: float, cpu: float, items: int) -> dict[str, float]:
    """One sample: wall and CPU seconds of the processes, CPU per item, and the cores they got."""
    return {"wall_s": wall, "cpu_s": cpu, "cpu_s_per_item": cpu / items, "cores_used": cpu / wall}


def workload_items(kind: str, jobs: Sequence[Any], steps_per_run: int) -> list[Any]:
    """The items of workload ``kind`` matching a batch of ``jobs`` (a bare run or a loop chunk per job)."""
    if kind == "runs":
        return list(jobs)
    if kind == "sumo":
        return [(j.scenario, j.seed, steps_per_run) for j in jobs]
    return [LOOP_CHUNK] * len(jobs)


def summarize(samples: dict[tuple[str, int], list[dict[str, float]]]) -> dict[str, dict[str, float]]:
    """Per workload: median wall and CPU per item with 1 and 2 processes, and the 2-vs-1 speed-up."""
    out: dict[str, dict[str, float]] = {}
    for kind in WORKLOADS:
        if (kind, 1) not in samples:
            continue
        one, two = samples[(kind, 1)], samples[(kind, 2)]
        w1 = statistics.median(m["wall_s"] for m in one)
        w2 = statistics.median(m["wall_s"] for m in two)
        c1 = statistics.median(m["cpu_s_per_item"] for m in one)
        c2 = statistics.median(m["cpu_s_per_item"] for m in two)
        out[kind] = {"wall_1_s": w1, "wall_2_s": w2, "speedup": w1 / w2, "cpu_per_item_1_s": c1,
                     "cpu_per_item_2_s": c2, "cpu_inflation": c2 / c1,
                     "cores_1": statistics.median(m["cores_used"] for m in one),
                     "cores_2": statistics.median(m["cores_used"] for m in two)}
    return out


def main() -> None:
    from cosim.batch import make_jobs, run_batch
    from cosim.scenario import load_scenario

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--controller", default="fusion")
    ap.add_argument("--scenario", default="oval_traffic30")
    ap.add_argument("--repeat", type=int, default=3, help="interleaved repetitions (medians)")
    ap.add_argument("--workloads", default="batch," + ",".join(WORKLOADS),
                    help="comma-separated: batch (run_batch itself), runs, sumo, loop")
    args = ap.parse_args()
    jobs = make_jobs([args.scenario], [args.controller], range(args.runs), duration_s=args.duration)
    steps = round(args.duration / load_scenario(args.scenario).step_length_s)
    kinds = args.workloads.split(",")
    print(f"load average before: {os.getloadavg()}")
    samples: dict[tuple[str, int], list[dict[str, float]]] = {}
    busy0, own0, t_all = *foreign_cpu_clock(), time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="cosim-ceiling-") as tmpd:
        k = 0
        for rep in range(args.repeat):
            for kind in kinds:
                for procs in interleaved((1, 2), rep):
                    k += 1
                    if kind == "batch":
                        cpu0 = children_cpu_s()
                        t0 = time.perf_counter()
                        run_batch(jobs, Path(tmpd) / f"b{k}", workers=procs, progress=False, timeout_s=None)
                        wall = time.perf_counter() - t0
                        m = figures(wall, children_cpu_s() - cpu0, len(jobs))
                    else:
                        m = in_processes(kind, workload_items(kind, jobs, steps), procs, Path(tmpd) / f"r{k}")
                    samples.setdefault((kind, procs), []).append(m)
                    print(f"{kind:6s} {procs} proc: wall {m['wall_s']:.3f} s, CPU/item {m['cpu_s_per_item']:.4f} s,"
                          f" cores {m['cores_used']:.2f}", flush=True)
    busy1, own1 = foreign_cpu_clock()
    print(f"load average after: {os.getloadavg()}; other processes took {(busy1 - busy0) - (own1 - own0):.2f} CPU s"
          f" of the {(os.cpu_count() or 1) * (time.perf_counter() - t_all):.1f} the cores had")
    res = summarize(samples)
    if "batch" in kinds:
        one, two = samples[("batch", 1)], samples[("batch", 2)]
        w1, w2 = statistics.median(m["wall_s"] for m in one), statistics.median(m["wall_s"] for m in two)
        print(f"batch: 2 vs 1 workers {w1 / w2:.3f}x")
    for kind, r in res.items():
        print(f"{kind}: 2 vs 1 processes {r['speedup']:.3f}x; CPU per item {r['cpu_per_item_1_s']:.4f} s (1) vs "
              f"{r['cpu_per_item_2_s']:.4f} s (2): x{r['cpu_inflation']:.3f}")


if __name__ == "__main__":
    main()
