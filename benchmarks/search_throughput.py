"""Search throughput: `cosim search` (runs/s) against a plain batch of the same runs, in one run.

    python -m benchmarks.search_throughput [--scenario ncap_ccrb] [--controller tracking] [--budget 40]
                                           [--workers 2] [--round-size 8] [--repeats 1] [--csv out.csv]

The search (random sampler, so the optimizer's own cost is the smallest part) runs ``budget`` trials in rounds
of ``round_size``, each round a :func:`cosim.batch.run_batch` call (its worker processes start per round).
The baseline runs the very trial scenarios the search wrote in one :func:`run_batch` call with the same
workers. Repeats alternate the two; medians are reported with the machine's load.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

import pandas as pd

from cosim.batch import make_jobs, run_batch
from cosim.search import SearchConfig, run_search


def measure(scenario: str, controller: str, budget: int, workers: int, round_size: int, root: Path) -> dict:
    t0 = time.perf_counter()
    trials = run_search(SearchConfig(scenario, controller, budget, root / "search", sampler="random",
                                     workers=workers, round_size=round_size, progress=False))
    search_s = time.perf_counter() - t0
    files = sorted(str(p) for p in (root / "search" / "trials").glob("t*.toml"))
    jobs = make_jobs(files, [controller], [0])
    t1 = time.perf_counter()
    summary = run_batch(jobs, root / "batch", workers=workers, progress=False)
    batch_s = time.perf_counter() - t1
    assert len(trials) == len(summary) == budget
    return {"runs": budget, "search_s": search_s, "batch_s": batch_s, "search_runs_per_s": budget / search_s,
            "batch_runs_per_s": budget / batch_s, "ratio": batch_s / search_s}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="ncap_ccrb")
    ap.add_argument("--controller", default="tracking")
    ap.add_argument("--budget", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--round-size", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--csv", type=Path, default=None)
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    rows = []
    for r in range(args.repeats):
        with tempfile.TemporaryDirectory(prefix="search-bench-") as tmp:
            rows.append(measure(args.scenario, args.controller, args.budget, args.workers, args.round_size,
                                Path(tmp)))
            print(f"repeat {r}: {rows[-1]}")
    df = pd.DataFrame(rows)
    print(f"CPUs: {os.cpu_count()} ({platform.processor() or platform.machine()}), 1-min load average before: "
          f"{load0:.2f}, after: {os.getloadavg()[0]:.2f}; {args.scenario} x {args.controller}, "
          f"{args.budget} runs, {args.workers} workers, rounds of {args.round_size}")
    med = {c: statistics.median(df[c]) for c in df.columns}
    print(f"search: {med['search_runs_per_s']:.2f} runs/s ({med['search_s']:.1f} s); plain batch of the same "
          f"runs: {med['batch_runs_per_s']:.2f} runs/s ({med['batch_s']:.1f} s); search = "
          f"{med['ratio']:.2f} x the batch's throughput")
    if args.csv:
        df.to_csv(args.csv, index=False)


if __name__ == "__main__":
    main()
