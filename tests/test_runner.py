"""Episodes on real SUMO: laps with path tracking, SUMO's driver in traffic, determinism, the CLI."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from cosim.metrics import SUMMARY_COLUMNS
from cosim.runner import run_episode
from cosim.tracks import bundled_tracks


@pytest.mark.parametrize("track", bundled_tracks())
def test_tracking_drives_three_laps_of_each_track_without_leaving_the_road(track: str) -> None:
    res = run_episode(f"{track}_empty", "tracking", seed=0)
    s = res.summary
    assert s["status"] == "ok"
    assert s["laps"] >= 3.0, s
    assert s["offroad_events"] == 0
    assert s["collisions"] == 0
    assert s["lat_dev_max_m"] < 0.5 * 9.99


def test_sumo_driver_drives_five_minutes_among_30_cars_without_collision() -> None:
    res = run_episode("oval_traffic30", "sumo", seed=0)
    s = res.summary
    assert s["sim_time_s"] >= 299.0
    assert s["collisions"] == 0
    assert res.trace["n_neighbours"].max() >= 5


def test_tracking_in_traffic_counts_its_collisions() -> None:
    """Path tracking has no collision avoidance: collisions happen and every one is an event with a partner."""
    totals = []
    for seed in (0, 1, 2):
        res = run_episode("oval_traffic30", "tracking", seed=seed)
        assert res.summary["collisions"] == len(res.collisions)
        assert res.trace["collision"].sum() == len(res.collisions)
        if len(res.collisions):
            assert res.collisions["partner"].str.startswith("bg").all()
            assert (res.collisions["steps"] >= 1).all()
        totals.append(res.summary["collisions"])
    assert sum(totals) >= 1, totals


def test_same_scenario_and_seed_give_an_identical_trace() -> None:
    a = run_episode("oval_traffic30", "tracking", seed=3, duration_s=60.0)
    b = run_episode("oval_traffic30", "tracking", seed=3, duration_s=60.0)
    pd.testing.assert_frame_equal(a.trace, b.trace)
    c = run_episode("oval_traffic30", "tracking", seed=4, duration_s=60.0)
    assert not a.trace["nearest_gap_m"].equals(c.trace["nearest_gap_m"])  # another seed, other traffic


def test_run_writes_trace_and_summary_parquet(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", "oval_traffic30", "--controller", "tracking", "--seed", "1",
         "--duration", "20", "--out", str(out)],
        capture_output=True, text=True, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    summary = pd.read_parquet(out / "summary.parquet")
    assert list(summary.columns[: len(SUMMARY_COLUMNS)]) == list(SUMMARY_COLUMNS)
    assert summary.loc[0, "scenario"] == "oval_traffic30" and summary.loc[0, "seed"] == 1
    trace = pd.read_parquet(out / "trace.parquet")
    for col in ("time", "x", "y", "speed", "s", "e", "heading_error", "steer", "accel", "nearest_gap_m",
                "ttc_s", "collision", "offroad", "delta_p", "tau_p"):
        assert col in trace.columns
    assert len(trace) == 200
    assert "lat_dev_rms_m" in proc.stdout


def test_cli_bad_scenario_exits_2_with_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('track = "oval"\nduration_s = -5\n')
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "run", str(bad), "--controller", "tracking"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    line = proc.stderr.strip()
    assert "bad.toml" in line and "duration_s" in line and "greater than 0" in line
    assert len(line.splitlines()) == 1
