"""The machine the figures were measured on: CPU, cores, load average at the start and end, versions."""

from __future__ import annotations

import os
import platform
import time
from pathlib import Path

from benchmarks.common import Results, load_average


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
    import numpy as np

    start_load = load_average()
    res.add("machine", "cpu_model", cpu_model())
    res.add("machine", "cores (os.cpu_count)", float(os.cpu_count() or 0))
    res.add("machine", "cores usable (affinity)", float(len(os.sched_getaffinity(0))))
    res.add("machine", "load average at start (1/5/15 min)", start_load)
    res.add("machine", "python", platform.python_version())
    sumo = libsumo.getVersion()
    res.add("machine", "sumo (libsumo)", sumo[1] if isinstance(sumo, tuple) else str(sumo))
    res.add("machine", "torch", version("torch") + " (not imported before section ddpg: batch workers may fork)")
    res.add("machine", "numpy", np.__version__)
    res.add("machine", "platform", platform.platform())


def describe_end(res: Results, t_start: float, quick: bool) -> None:
    """The load average at the end and the suite's wall time since ``t_start`` (``time.perf_counter``)."""
    res.add("machine", "load average at end (1/5/15 min)", load_average())
    res.add("machine", "suite wall time", time.perf_counter() - t_start, "s", "", None, None,
            "< 600 s" if not quick else "~120 s")
