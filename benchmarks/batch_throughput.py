"""Batch throughput: the same runs with 2 workers against 1 worker, and the per-run overhead outside SUMO.

    python -m benchmarks.batch_throughput [--runs 8] [--duration 60] [--controller tracking] [--csv out.csv]

Each batch starts its own worker processes, so the wall time includes process start. Beside each batch, the
same runs in 1 or 2 plain processes (a fixed share each, no supervisor: :mod:`benchmarks.machine_ceiling`)
give the machine's ceiling for the 2-vs-1 ratio in the same run. The overhead
breakdown comes from the workers' own timings (``timings.csv`` of each batch): process start (spawn +
imports, once per worker, spread over its runs), scenario load, SUMO start (``SumoSession.start``: libsumo
start + inserting the traffic), SUMO close, writing the result files, and the supervisor round trip (pipe,
pickling) beyond the worker's job time.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import pandas as pd

from benchmarks.common import children_cpu_s, interleaved
from benchmarks.machine_ceiling import in_processes
from cosim.batch import make_jobs, run_batch


def measure(workers: int, runs: int, duration: float, controller: str, scenario: str, root: Path,
            ok_status: tuple[str, ...] = ("ok",)) -> dict:
    """One batch of ``runs`` seeds; ``ok_status``: run statuses accepted (e.g. ``("ok", "lost")``)."""
    jobs = make_jobs([scenario], [controller], range(runs), duration_s=duration)
    cpu0 = children_cpu_s()
    t0 = time.perf_counter()
    summary = run_batch(jobs, root / f"w{workers}", workers=workers, progress=False, timeout_s=None)
    wall = time.perf_counter() - t0
    cpu = children_cpu_s() - cpu0  # the workers (joined by run_batch)
    assert summary["status"].isin(ok_status).all(), summary[["seed", "status", "error"]]
    t = summary.attrs["timings"]
    n = len(t)
    per_run = {
        "process_start_s": t["process_start_s"].sum() / n,
        "load_s": t["load_s"].mean(),
        "sumo_start_s": t["sumo_start_s"].mean(),
        "sumo_close_s": t["sumo_close_s"].mean(),
        "write_s": t["write_s"].mean(),
        "ipc_s": (t["roundtrip_s"] - t["job_s"]).clip(lower=0).mean(),
    }
    overhead = sum(per_run.values())
    return {
        "workers": workers, "runs": n, "lost_runs": int((summary["status"] == "lost").sum()),
        "steps_total": int(summary["steps"].sum()), "wall_s": wall, "runs_per_min": 60 * n / wall,
        "stepping_s_per_run": t["stepping_s"].mean(), **per_run, "overhead_s_per_run": overhead,
        "overhead_share": overhead / (overhead + t["stepping_s"].mean()),
        # how busy the pool kept its workers: worker job time / (workers x wall); 1 = no idle worker time
        "worker_busy_share": float(t["job_s"].sum() / (workers * wall)),
        "sim_steps_per_s_per_worker": float(summary["steps"].mean() / t["stepping_s"].mean()),
        # CPU the workers got: on a machine shared with other work, fewer cores than workers
        "worker_cpu_s": cpu, "worker_cores_used": cpu / wall, "worker_cpu_s_per_run": cpu / n,
    }


def sumo_start_vs_load(scenario: str = "oval_traffic30", repeats: int = 10) -> tuple[float, float]:
    """Seconds (medians) to start SUMO on ``scenario`` and close it, against ``libsumo.load`` of the same
    command into a running simulation (what keeping SUMO between runs would do), each with its first step."""
    import statistics

    import libsumo

    from cosim.scenario import load_scenario
    from cosim.session import SumoSession
    from cosim.tracks import load_track

    scn = load_scenario(scenario)
    session = SumoSession(scn, load_track(scn.track, scn.loop_edges), 0, 4.5, 1.8)
    with tempfile.TemporaryDirectory(prefix="cosim-bench-") as tmp:
        cmd = session._command(session._write_routes(Path(tmp)))
        fresh, loaded = [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            libsumo.start(cmd)
            libsumo.simulationStep()
            libsumo.close()
            fresh.append(time.perf_counter() - t0)
        libsumo.start(cmd)
        try:
            for _ in range(repeats):
                t0 = time.perf_counter()
                libsumo.load(cmd[1:])
                libsumo.simulationStep()
                loaded.append(time.perf_counter() - t0)
        finally:
            libsumo.close()
    return statistics.median(fresh), statistics.median(loaded)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--controller", default="tracking")
    ap.add_argument("--scenario", default="oval_traffic30")
    ap.add_argument("--repeat", type=int, default=3, help="interleaved repetitions; the fastest of each is kept")
    ap.add_argument("--csv", type=Path, default=None)
    args = ap.parse_args()
    make_jobs([args.scenario], [args.controller], [0])  # build the track's net before timing anything
    load_before = os.getloadavg()[0]
    rows = []
    plain: dict[int, list[float]] = {1: [], 2: []}  # the same runs in plain processes: the machine's ceiling
    jobs = make_jobs([args.scenario], [args.controller], range(args.runs), duration_s=args.duration)
    for rep in range(args.repeat):  # interleaved, so a load change on a shared machine hits both settings
        for w in interleaved((1, 2), rep):
            with tempfile.TemporaryDirectory(prefix="cosim-bench-") as tmp:
                rows.append(measure(w, args.runs, args.duration, args.controller, args.scenario, Path(tmp)))
                plain[w].append(in_processes("runs", jobs, w, Path(tmp) / "plain")["wall_s"])
    all_rows = pd.DataFrame(rows)
    df = all_rows.loc[all_rows.groupby("workers")["wall_s"].idxmin()].set_index("workers")
    print(f"CPUs: {os.cpu_count()}, 1-min load average before: {load_before:.2f}, after: {os.getloadavg()[0]:.2f}"
          " (other processes on the machine take CPU from the workers)")
    print("wall times [s]: " + ", ".join(f"{int(r.workers)}w {r.wall_s:.2f}" for r in all_rows.itertuples()))
    ratio = df.loc[1, "wall_s"] / df.loc[2, "wall_s"]
    with pd.option_context("display.float_format", "{:.3f}".format, "display.width", 200):
        print(f"{args.runs} runs of {args.scenario} with {args.controller}, {args.duration:g} s each")
        print(df.T.to_string())
    print(f"throughput 2 workers / 1 worker: {ratio:.2f}x (goal >= 1.8x)")
    ceiling = min(plain[1]) / min(plain[2])
    print(f"the same runs in 1 / 2 plain processes (no supervisor; benchmarks.machine_ceiling): {ceiling:.2f}x;"
          f" the batch gets {ratio / ceiling:.3f} of it")
    if args.csv:
        df.assign(speedup_2_vs_1=ratio).to_csv(args.csv)
        print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
