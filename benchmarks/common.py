"""What the benchmarks share: the suite's settings, its table of figures, and the timing helpers.

Every speed figure is a ratio against a baseline measured in the same run, their repeats interleaved and the
median taken. Only the standard library is imported at module level: the plain processes of
:mod:`benchmarks.machine_ceiling` import this module when they start, inside the timed wall.
"""

from __future__ import annotations

import math
import os
import resource
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeVar

if TYPE_CHECKING:
    import pandas as pd

T = TypeVar("T")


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
        import pandas as pd

        df = pd.DataFrame(self.rows)
        return df if section is None else df[df["section"] == section]


def summary_rows(res: Results) -> pd.DataFrame:
    """The headline rows (those with a goal or marked so): the suite's closing table."""
    df = res.frame()
    return df[df["headline"]]


def fmt(v: object) -> str:
    """A table cell: floats to three significant figures or so, NaN and None empty."""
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
    """``df``'s non-empty columns as an aligned text table under ``== title``."""
    cols = ["item", "value", "unit", "baseline", "baseline_value", "ratio", "goal", "met", "note"]
    cols = [c for c in cols if c in df and df[c].map(lambda v: fmt(v) != "").any()]
    cells = [[fmt(v) for v in row] for row in df[cols].itertuples(index=False)]
    widths = [max(len(c), *(len(r[i]) for r in cells)) if cells else len(c) for i, c in enumerate(cols)]
    print(f"\n== {title}")
    print("  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True)).rstrip())
    for r in cells:
        print("  ".join((v.ljust(w) if cols[i] in ("item", "baseline", "goal", "note") else v.rjust(w))
                        for i, (v, w) in enumerate(zip(r, widths, strict=True))).rstrip())
    sys.stdout.flush()


def median(xs: list[float]) -> float:
    return float(statistics.median(xs))


def load_average() -> str:
    """The 1, 5 and 15 minute load averages as ``a / b / c``."""
    return " / ".join(f"{x:.2f}" for x in os.getloadavg())


def interleaved(items: Sequence[T], rep: int) -> Sequence[T]:
    """``items`` in order on even repeats and reversed on odd ones: a load change hits every item alike."""
    return items if rep % 2 == 0 else items[::-1]


def calls_per_s(fn: Callable[[], Any], k: int) -> float:
    """Calls per second of ``fn`` over ``k`` calls."""
    t0 = time.perf_counter()
    for _ in range(k):
        fn()
    return k / (time.perf_counter() - t0)


def children_cpu_s() -> float:
    """CPU seconds (user + system) of this process's waited-for children; differences time a batch's workers."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def bare_sumo_seconds(scn: Any, steps: int, seed: int = 0) -> float:
    """Seconds of ``steps`` steps of SUMO alone on scenario ``scn``: its net and traffic, the ego a SUMO car
    (4.5 x 1.8 m) driven by SUMO; start and close not timed. The baseline of the co-simulation's speed."""
    from cosim.session import SumoSession
    from cosim.tracks import load_track

    session = SumoSession(scn, load_track(scn.track, scn.loop_edges), seed, 4.5, 1.8, ego_by_sumo=True)
    session.start()
    try:
        step = session.ts.simulationStep
        t0 = time.perf_counter()
        for _ in range(steps):
            step()
        return time.perf_counter() - t0
    finally:
        session.close()
