"""What the benchmarks share: the timing helpers and the baseline of bare SUMO stepping.

Every speed figure is a ratio against a baseline measured in the same run, their repeats interleaved and the
median taken. Only the standard library is imported at module level: the plain processes of
:mod:`benchmarks.machine_ceiling` import this module when they start, inside the timed wall.
"""

from __future__ import annotations

import resource
import time
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

T = TypeVar("T")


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
