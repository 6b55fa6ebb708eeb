"""The whole benchmark suite in one command: co-simulation speed, controller latency, learner speed, batches, profile.

    .venv/bin/python -m benchmarks.run_all [--quick | --goals] [--only cosim,latency,ddpg,batch,profile]
                                           [--ddpg-before REV] [--csv benchmarks/results.csv]

Every speed figure is a ratio against a baseline measured in the same run, the repeats of the figure and its
baseline interleaved and the median taken; the machine and its load average at the start and end come with
them (:mod:`benchmarks.common`). ``--quick`` and ``--goals`` run fewer steps and repeats; the suite's wall
time is a ``machine`` row (past figures: RECORDS.md). One module per section, in :mod:`benchmarks.sections`:

1. ``cosim``: co-simulation steps/s against bare libsumo and over TraCI (:mod:`~benchmarks.sections.cosim_steps`).
2. ``latency``: the fusion controller's decision time per call, pinned (:mod:`~benchmarks.sections.latency`).
3. ``ddpg``: the DDPG learner's updates/s, untrained and after real training (:mod:`~benchmarks.sections.ddpg`).
4. ``batch``: batch throughput with 1 and 2 workers, runs and traffic, beside the machine's own 2-vs-1 ceiling
   (:mod:`~benchmarks.sections.batch`).
5. ``profile``: where a co-simulation step's time goes (:mod:`~benchmarks.sections.step_profile`).

They run in the order cosim, latency, batch, ddpg, profile: torch is imported first by ``ddpg``, so the
batches start their workers as a plain ``cosim batch`` does (forked: see :mod:`cosim.batch`).

The CSV has one row per figure: section, item, value, unit, baseline (name), baseline_value, ratio, goal, met.
"""

from __future__ import annotations

import argparse
import gc
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, cast

from benchmarks.common import (
    CONTROLLER,
    FULL,
    GOALS,
    PROFILE_VEHICLES,
    QUICK,
    Results,
    Settings,
    print_table,
    summary_rows,
)
from benchmarks.sections.batch import section_batch
from benchmarks.sections.cosim_steps import section_cosim
from benchmarks.sections.ddpg import section_ddpg
from benchmarks.sections.latency import section_latency
from benchmarks.sections.machine import describe_end, describe_machine
from benchmarks.sections.step_profile import section_profile

Section = tuple[str, str, Callable[[Results, Settings, dict[str, Any], argparse.Namespace], object]]


def _step_us(cosim: Any) -> float | None:
    """Microseconds of a co-sim step at the profile's vehicle count, from section ``cosim``'s output."""
    return 1e6 / cosim[PROFILE_VEHICLES]["cosim"] if cosim else None


SECTIONS: tuple[Section, ...] = (
    # (key, title, run(results, settings, earlier sections' outputs by key, arguments)), in running order
    ("cosim", "1. co-simulation steps/s vs bare libsumo and vs TraCI",
     lambda res, cfg, out, a: section_cosim(res, cfg)),
    ("latency", "2. fusion controller decision time per step (one core)",
     lambda res, cfg, out, a: section_latency(res, cfg, _step_us(out.get("cosim")))),
    ("batch", "4. batch throughput: workers, runs, traffic", lambda res, cfg, out, a: section_batch(res, cfg)),
    ("ddpg", "3. DDPG learner updates/s vs a plain torch loop and the arithmetic floor",
     lambda res, cfg, out, a: section_ddpg(res, cfg, a.ddpg_before)),
    ("profile", f"5. per-step profile of the co-simulation loop ({CONTROLLER}, {PROFILE_VEHICLES} vehicles)",
     lambda res, cfg, out, a: section_profile(res, cfg, cast("float | None", out.get("latency")))),
)
SECTION_KEYS = ("cosim", "latency", "ddpg", "batch", "profile")


def parse_args(argv: list[str] | None) -> tuple[argparse.Namespace, set[str]]:
    """The arguments and the set of sections to run."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the ~2 minute version (fewer steps and repeats)")
    ap.add_argument("--goals", action="store_true", help="only what the goals need (see GOALS), fewer repeats")
    ap.add_argument("--csv", type=Path, default=None, help="write every figure to this CSV file")
    ap.add_argument("--ddpg-before", default=None, metavar="REV",
                    help="also time the DDPG learner of git revision REV, interleaved (before/after a change)")
    ap.add_argument("--only", default=",".join(SECTION_KEYS), help="comma-separated sections to run (default: all)")
    a = ap.parse_args(argv)
    only = {s.strip() for s in a.only.split(",") if s.strip()}
    unknown = only - set(SECTION_KEYS)
    if unknown:
        ap.error(f"unknown sections {sorted(unknown)}")
    return a, only


def run_sections(res: Results, cfg: Settings, a: argparse.Namespace, only: set[str]) -> None:
    """The selected sections in order, each one's table printed with its wall time."""
    from cosim.tracks import load_track

    load_track("oval")  # build the net before timing anything
    outputs: dict[str, Any] = {}
    for key, title, run in SECTIONS:
        if key not in only:
            continue
        t0 = time.perf_counter()
        gc.collect()
        outputs[key] = run(res, cfg, outputs, a)
        print_table(res.frame(key), f"{title}  [{time.perf_counter() - t0:.0f} s]")


def main(argv: list[str] | None = None) -> int:
    a, only = parse_args(argv)
    cfg = GOALS if a.goals else QUICK if a.quick else FULL
    res = Results()
    t_all = time.perf_counter()
    describe_machine(res)
    print_table(res.frame("machine"), "machine")
    run_sections(res, cfg, a, only)
    describe_end(res, t_all, a.quick)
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
