"""A scenario and a seed fix the result: identical traces across separate processes and in process."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd

from cosim.runner import run_episode

VOLATILE = ["wall_time_s"]


def _cli_run(out: Path, seed: int) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", "oval_traffic30", "--controller", "apf_tracking",
         "--seed", str(seed), "--duration", "40", "--out", str(out)],
        capture_output=True, text=True, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr


def test_identical_traces_across_separate_processes(tmp_path: Path) -> None:
    _cli_run(tmp_path / "a", 7)
    _cli_run(tmp_path / "b", 7)
    a = pd.read_parquet(tmp_path / "a" / "trace.parquet")
    b = pd.read_parquet(tmp_path / "b" / "trace.parquet")
    assert len(a) == 400 and a["n_neighbours"].max() > 0
    pd.testing.assert_frame_equal(a, b)
    sa = pd.read_parquet(tmp_path / "a" / "summary.parquet").drop(columns=VOLATILE)
    sb = pd.read_parquet(tmp_path / "b" / "summary.parquet").drop(columns=VOLATILE)
    pd.testing.assert_frame_equal(sa, sb)
    # and the same in this process, after other simulations ran here
    c = run_episode("oval_traffic30", "apf_tracking", seed=7, duration_s=40.0)
    pd.testing.assert_frame_equal(a, c.trace)


def test_the_traci_api_gives_the_libsumo_trace() -> None:
    """The --gui path drives SUMO through TraCI; without a screen, the same API runs plain sumo."""
    a = run_episode("oval_traffic30", "apf_tracking", seed=2, duration_s=15.0)
    b = run_episode("oval_traffic30", "apf_tracking", seed=2, duration_s=15.0, sumo_api="traci")
    pd.testing.assert_frame_equal(a.trace, b.trace)
