"""Report of a batch on generated tracks (e.g. the ``unseen_tracks`` suite): lap completion, speed in m/s and
as a share of the friction limit, off-road events and lateral deviation, per controller.

    cosim batch unseen_tracks --workers 1 --out runs/unseen
    python -m analysis.unseen_tracks runs/unseen          # writes runs/unseen/unseen_report.md, unseen_runs.csv

Per run (from its trace), over the **first lap** when the run completes one, else over the run up to its
first off-road step (or the whole run):

* ``clean_lap``: a whole lap driven before the first off-road step;
* ``speed_mps``: mean speed; ``speed_share``: that over the track's friction-limited lap speed
  (:func:`cosim.trackgen.friction_lap_speed`: the point-mass speed profile of the axis curvature with the
  ego's friction coefficient and drive / brake limits, not capped by speed limits);
* ``offroad_events``: off-road events of the whole run (from the summary);
* ``lat_dev_mean_m``: mean |lateral deviation from the axis|.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, cast

import numpy as np
import pandas as pd

from cosim.io import atomic_path, write_atomic
from cosim.results import load
from cosim.suites import load_suite


def lap_metrics(trace: pd.DataFrame) -> dict[str, float | bool]:
    """First-lap (or up-to-the-first-off-road) metrics of one trace (see the module docstring)."""
    if trace.empty:
        return {"clean_lap": False, "lap_time_s": float("nan"), "speed_mps": float("nan"),
                "lat_dev_mean_m": float("nan")}
    off = np.flatnonzero(trace["offroad"].to_numpy(bool))
    lap = np.flatnonzero(trace["laps"].to_numpy(float) >= 1.0)
    first_off = int(off[0]) if len(off) else len(trace)
    clean = bool(len(lap)) and int(lap[0]) < first_off
    end = int(lap[0]) + 1 if clean else max(first_off, 1)
    part = trace.iloc[:end]
    t0 = float(trace["time"].iloc[0]) - float(trace["time"].diff().median() if len(trace) > 1 else 0.0)
    return {"clean_lap": clean, "lap_time_s": float(part["time"].iloc[-1]) - t0 if clean else float("nan"),
            "speed_mps": float(part["speed"].mean()), "lat_dev_mean_m": float(part["e"].abs().mean())}


def _friction_speeds(scenario_files: dict[str, str]) -> dict[str, float]:
    from cosim.dynamics import VehicleParams
    from cosim.scenario import load_scenario
    from cosim.trackgen import friction_lap_speed
    from cosim.tracks import load_track

    out = {}
    for name, f in scenario_files.items():
        scn = load_scenario(f)
        params = VehicleParams(**cast("dict[str, Any]", scn.ego.vehicle))
        out[name] = friction_lap_speed(load_track(scn.track, scn.loop_edges), params)
    return out


def run_table(dir: Path | str, suite: str = "unseen_tracks") -> pd.DataFrame:
    """One row per run of the batch in ``dir`` whose scenario is in ``suite``."""
    res = load(dir)
    files = {Path(s).stem: s for s in load_suite(suite, check_names=False).scenarios}
    vf = _friction_speeds(files)
    rows = []
    for r in res.summary.itertuples(index=False):
        if r.scenario not in files:
            continue
        base = {"scenario": r.scenario, "controller": r.controller, "seed": r.seed, "status": r.status,
                "offroad_events": r.offroad_events, "friction_speed_mps": vf[r.scenario]}
        try:
            m = lap_metrics(res.trace(r.scenario, r.controller, int(r.seed)))
        except (OSError, KeyError, ValueError):
            m = lap_metrics(pd.DataFrame())
        rows.append({**base, **m, "speed_share": m["speed_mps"] / vf[r.scenario]})
    return pd.DataFrame(rows)


def controller_table(runs: pd.DataFrame, goal_share: float = 0.8) -> pd.DataFrame:
    """Per controller: tracks, clean laps (share), speed, share of the friction limit (mean, lowest, tracks
    at or above ``goal_share``), off-road events per run, mean |lateral deviation|."""
    out = []
    for ctrl, g in runs.groupby("controller", sort=False):
        ok = g[g["status"] != "failed"]
        out.append({
            "controller": ctrl, "tracks": len(g), "failed_runs": int((g["status"] == "failed").sum()),
            "clean_lap_share": float(ok["clean_lap"].mean()) if len(ok) else float("nan"),
            "speed_mps": float(ok["speed_mps"].mean()),
            "speed_share_mean": float(ok["speed_share"].mean()),
            "speed_share_min": float(ok["speed_share"].min()),
            f"tracks_clean_and_share_ge_{goal_share:g}": int((ok["clean_lap"] & (ok["speed_share"] >= goal_share)).sum()),
            "offroad_per_run": float(ok["offroad_events"].mean()),
            "lat_dev_mean_m": float(ok["lat_dev_mean_m"].mean()),
        })
    return pd.DataFrame(out)


def markdown_table(df: pd.DataFrame) -> str:
    """A plain Markdown table, floats with 3 significant decimals."""
    def fmt(v: object) -> str:
        return f"{v:.3f}" if isinstance(v, float) else str(v)

    lines = ["| " + " | ".join(map(str, df.columns)) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join(lines)


def write_report(dir: Path | str, suite: str = "unseen_tracks") -> Path:
    """Write ``unseen_runs.csv`` and ``unseen_report.md`` into the batch folder; returns the report."""
    dir = Path(dir)
    runs = run_table(dir, suite)
    with atomic_path(dir / "unseen_runs.csv") as tmp:
        runs.to_csv(tmp, index=False)
    table = controller_table(runs)
    md = [f"# {suite}: {runs['scenario'].nunique()} generated tracks", "",
          "Over the first lap (or up to the first off-road step). Speed share: mean speed / the track's "
          "friction-limited lap speed (cosim.trackgen.friction_lap_speed).", "",
          markdown_table(table), ""]
    return write_atomic(dir / "unseen_report.md", "\n".join(md))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m analysis.unseen_tracks", description=__doc__.splitlines()[0])
    p.add_argument("dir", type=Path, help="batch output folder")
    p.add_argument("--suite", default="unseen_tracks")
    args = p.parse_args(argv)
    path = write_report(args.dir, args.suite)
    print(path.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
