"""Batch results for notebooks: the summary, the per-(scenario, controller) aggregates, each run's trace.

    from cosim import results
    r = results.load("runs/paper")
    r.by_scenario[["scenario", "controller", "collisions_per_run_mean", "collisions_per_run_ci95"]]
    tr = r.trace("paper_c_close_opponent", "fusion", 0)
    all_fusion = r.traces(controller="fusion")          # every fusion run's trace, one frame
    all_fusion.groupby(["scenario", "seed"])["speed"].mean()
    tr.attrs["units"]["speed"]                          # 'm/s' (see TRACE_UNITS)

Every trace carries its run keys (``scenario``, ``controller``, ``seed`` columns) and the unit of each column
(``DataFrame.attrs["units"]``, from :data:`TRACE_UNITS`).

Aggregates are over seeds, per (scenario, controller), over the runs that finished (status other than
``failed``, and other than ``invalid``: a run stopped at a controller's non-finite command). Each aggregated metric of the registry (:mod:`cosim.metrics`) has ``<metric>_mean`` and ``<metric>_ci95``: the half-width of the 95% confidence
interval of the mean from Student's t distribution (``scipy.stats.t``, n-1 degrees of freedom, the sample
standard deviation); NaN with fewer than two runs. The share of runs with a collision uses the same t
interval on the 0/1 indicator (for small n a Wilson interval would be tighter near 0 and 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from cosim.metrics import aggregated
from cosim.scenario import ScenarioError

TRACE_UNITS: dict[str, str] = {
    "time": "s", "x": "m", "y": "m", "yaw": "rad", "speed": "m/s", "vx": "m/s", "vy": "m/s", "s": "m",
    "e": "m", "heading_error": "rad", "track_pos": "-", "progress_m": "m", "laps": "-", "steer": "-",
    "accel": "-", "gear": "-", "rpm": "1/min", "nearest_gap_m": "m", "nearest_id": "", "ttc_s": "s",
    "n_neighbours": "-", "contact": "", "collision": "bool", "offroad": "bool", "invalid_input": "bool",
    "events": "", "reward": "-", "scenario": "", "controller": "", "seed": "",
    "delta_l": "-", "tau_l": "-", "delta_f": "-", "tau_f": "-", "delta_p": "-", "tau_p": "-",
    "alpha": "-", "beta": "-", "lam": "-",
}
"""Unit of each trace column ("-" dimensionless, "" a label); controllers may add further columns."""
RUN_KEYS = ("scenario", "controller", "seed")


def _t_quantile(n: int) -> float:
    from scipy import stats

    return float(stats.t.ppf(0.975, n - 1))


def mean_ci95(values: pd.Series | np.ndarray) -> tuple[float, float, int]:
    """(mean, 95% half-width by Student's t, n) over the finite values."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    n = len(v)
    if n == 0:
        return float("nan"), float("nan"), 0
    m = float(v.mean())
    if n < 2:
        return m, float("nan"), n
    sd = float(v.std(ddof=1))
    if sd <= 1e-12 * max(1.0, abs(m)):  # identical runs: round-off, not spread
        return m, 0.0, n
    return m, _t_quantile(n) * sd / math.sqrt(n), n


def per_run_metrics(summary: pd.DataFrame) -> pd.DataFrame:
    """The per-run values that are aggregated (one row per summary row, a column per aggregated metric)."""
    def values(m: Any) -> pd.Series:
        try:
            return m.run_values(summary)
        except KeyError:  # a column no run has (e.g. every run refused before it started): no values
            return pd.Series(np.nan, index=summary.index)

    return pd.DataFrame({m.name: values(m) for m in aggregated()}, index=summary.index)


def aggregate(summary: pd.DataFrame) -> pd.DataFrame:
    """Per (scenario, controller): runs, failed runs, error runs, and each metric's mean and 95% CI over seeds.

    ``min_gap_m`` and ``min_ttc_s`` are averaged over the runs where they are defined (a run that never had
    a vehicle closing in has no TTC); ``*_n`` columns are not kept, except ``min_ttc_s_runs``.
    """
    names = [m.name for m in aggregated()]  # the metrics registry (cosim.metrics)
    cols = ["scenario", "controller", "runs", "failed_runs", "error_runs", "invalid_runs", "seeds"]
    for m in names:
        cols += [f"{m}_mean", f"{m}_ci95"]
    cols.append("min_ttc_s_runs")
    if summary is None or len(summary) == 0:
        return pd.DataFrame(columns=cols)
    rows = []
    per_run = per_run_metrics(summary)
    for (scn, ctrl), g in summary.groupby(["scenario", "controller"], sort=False):
        done = g["status"] != "failed"
        valid = done & (g["status"] != "invalid")  # a run stopped at a non-finite command measures nothing
        pr = per_run.loc[g.index[valid.to_numpy()]]
        row: dict[str, object] = {
            "scenario": scn, "controller": ctrl, "runs": len(g), "failed_runs": int((~done).sum()),
            "error_runs": int((g["status"] == "error").sum()), "invalid_runs": int((g["status"] == "invalid").sum()),
            "seeds": int(g["seed"].nunique()),
        }
        for m in names:
            mean, ci, n = mean_ci95(pr[m])
            row[f"{m}_mean"], row[f"{m}_ci95"] = mean, ci
            if m == "min_ttc_s":
                row["min_ttc_s_runs"] = n
        rows.append(row)
    return pd.DataFrame(rows, columns=cols)


MAX_PARQUET_ROWS = 50_000_000  # rows of one result file the reader accepts (a 1e7 s run at 0.2 s steps)
MAX_PARQUET_BYTES = 2**30  # its uncompressed size by the file's metadata [bytes]: a decompression bomb is refused


class ResultsError(ScenarioError):
    """A result file of a batch folder cannot be read: "file: (file): reason" (the CLI prints one line)."""


def _read_parquet(path: Path, columns: list[str] | None = None) -> pd.DataFrame:
    """Read a result file by an open handle (a folder named like ``exp:1`` is a path, not a URL), after
    checking it: a regular file, not a symlink, whose metadata states at most :data:`MAX_PARQUET_ROWS` rows
    and :data:`MAX_PARQUET_BYTES` uncompressed bytes; anything unreadable raises :class:`ResultsError`."""
    import pyarrow.parquet as pq

    def bad(reason: str) -> ResultsError:
        return ResultsError(path, "(file)", f"{reason}; rerun that run (cosim batch --resume reruns it) or remove it")

    if path.is_symlink():
        raise bad("is a symlink; a batch folder's result files are its own")
    try:
        with open(path, "rb") as f:
            meta = pq.ParquetFile(f).metadata
            rows = int(meta.num_rows)
            stated = sum(meta.row_group(i).column(j).total_uncompressed_size
                         for i in range(meta.num_row_groups) for j in range(meta.num_columns))
            size = max(stated, rows * max(meta.num_columns, 1) * 8)  # decoded: at least 8 bytes a cell
            if rows > MAX_PARQUET_ROWS or size > MAX_PARQUET_BYTES:
                raise bad(f"holds {rows} rows, {size / 2**20:.0f} MiB uncompressed: more than the reader's bound "
                          f"({MAX_PARQUET_ROWS} rows, {MAX_PARQUET_BYTES / 2**20:.0f} MiB)")
            f.seek(0)
            return pd.read_parquet(f, columns=columns)
    except ResultsError:
        raise
    except (OSError, ValueError, TypeError, KeyError, IndexError, MemoryError) as exc:
        raise bad(f"is not a readable Parquet file (corrupt or truncated: {' '.join(str(exc).split())[:160]})") from None


def run_path(dir: Path | str, scenario: str, controller: str, seed: int,
             summary: pd.DataFrame | None = None, scenario_file: str | None = None) -> Path:
    """The folder of one run of a batch: found by its ``run_id`` in the batch's summary.

    Two scenarios of the same name (the same stem in two folders) are told apart by ``scenario_file``;
    without it such a lookup is ambiguous and raises ValueError. Batches written before run ids had a hash
    (``runs/<scenario>__<controller>__s<seed>``) are found too.
    """
    d = Path(dir)
    if summary is None:
        summary = read_summary(d)
    if "run_id" in summary.columns:
        m = summary[(summary["scenario"] == scenario) & (summary["controller"] == controller)
                    & (summary["seed"] == int(seed))]
        if scenario_file is not None and "scenario_file" in m.columns:
            m = m[m["scenario_file"] == str(Path(scenario_file).resolve())]
        ids = [str(i) for i in m["run_id"].dropna().unique()]
        if len(ids) > 1:
            files = ", ".join(str(f) for f in m["scenario_file"].unique())
            raise ValueError(f"{d}: {len(ids)} runs of scenario {scenario!r} ({files}): pass scenario_file=")
        if ids:
            return d / "runs" / ids[0]
    return d / "runs" / f"{scenario}__{controller}__s{int(seed)}"


def read_summary(dir: Path | str) -> pd.DataFrame:
    """``DIR/summary.parquet``, or the per-run summaries when the batch did not get to write it."""
    d = Path(dir)
    if (d / "summary.parquet").is_file() or (d / "summary.parquet").is_symlink():
        return _unique_runs(_read_parquet(d / "summary.parquet"))
    frames = [_read_parquet(p) for p in sorted((d / "runs").glob("*/summary.parquet"))]
    if not frames:
        raise FileNotFoundError(f"{d}: no batch results (summary.parquet or runs/*/summary.parquet)")
    return _unique_runs(pd.concat(frames, ignore_index=True))


def _unique_runs(summary: pd.DataFrame) -> pd.DataFrame:
    """One row per run (the last of a run that appears twice, e.g. a summary concatenated by hand), with
    the run keys every aggregate needs; a summary without them raises ResultsError."""
    missing = [c for c in (*RUN_KEYS, "status") if c not in summary.columns]
    if missing:
        raise ResultsError("summary.parquet", "(columns)", f"not a batch summary: no {', '.join(missing)}")
    key = ["run_id"] if "run_id" in summary.columns else [*RUN_KEYS, *(
        ["scenario_file"] if "scenario_file" in summary.columns else [])]
    return summary.drop_duplicates(subset=key, keep="last").reset_index(drop=True)


@dataclass(frozen=True)
class Results:
    """A batch folder loaded: ``summary`` (one row per run), ``by_scenario`` (aggregates), traces on demand."""

    dir: Path
    summary: pd.DataFrame = field(repr=False)
    by_scenario: pd.DataFrame = field(repr=False)

    def run_dir(self, scenario: str, controller: str, seed: int, scenario_file: str | None = None) -> Path:
        """The folder of one run (see :func:`run_path`)."""
        return run_path(self.dir, scenario, controller, seed, self.summary, scenario_file)

    def trace(self, scenario: str, controller: str, seed: int, scenario_file: str | None = None) -> pd.DataFrame:
        """The per-step trace of one run (FileNotFoundError for a failed run, which has none)."""
        p = self.run_dir(scenario, controller, seed, scenario_file) / "trace.parquet"
        if not p.is_file():
            raise FileNotFoundError(f"{p}: no trace for {scenario}/{controller}/seed {seed}")
        tr = _read_parquet(p)
        for key, value in zip(RUN_KEYS, (scenario, controller, int(seed)), strict=True):
            tr.insert(RUN_KEYS.index(key), key, value)
        tr.attrs["units"] = {c: TRACE_UNITS.get(c, "") for c in tr.columns}
        return tr

    def traces(self, scenario: str | None = None, controller: str | None = None,
               seeds: list[int] | None = None) -> pd.DataFrame:
        """The traces of every run with a trace that matches, concatenated (run keys in the first columns)."""
        runs = self.runs(scenario, controller)
        if seeds is not None:
            runs = runs[runs["seed"].isin(list(seeds))]
        frames = []
        for scn, ctrl, seed in runs[list(RUN_KEYS)].itertuples(index=False):
            if (self.run_dir(scn, ctrl, seed) / "trace.parquet").is_file():
                frames.append(self.trace(scn, ctrl, seed))
        if not frames:
            return pd.DataFrame(columns=list(RUN_KEYS))
        out = pd.concat(frames, ignore_index=True)
        out.attrs["units"] = {c: TRACE_UNITS.get(c, "") for c in out.columns}
        return out

    def collisions(self, scenario: str, controller: str, seed: int,
                   scenario_file: str | None = None) -> pd.DataFrame:
        p = self.run_dir(scenario, controller, seed, scenario_file) / "collisions.parquet"
        if not p.is_file():
            raise FileNotFoundError(f"{p}: no collision table for {scenario}/{controller}/seed {seed}")
        return _read_parquet(p)

    def runs(self, scenario: str | None = None, controller: str | None = None) -> pd.DataFrame:
        s = self.summary
        if scenario is not None:
            s = s[s["scenario"] == scenario]
        if controller is not None:
            s = s[s["controller"] == controller]
        return s


def load(dir: Path | str, *, write_csv: bool = False) -> Results:
    """Load a batch folder; ``write_csv`` also writes ``DIR/by_scenario.csv``."""
    d = Path(dir).absolute()  # an absolute path: pyarrow never reads "exp:1/..." as a URL
    summary = read_summary(d)
    by = aggregate(summary)
    if write_csv:
        write_by_scenario(by, d)
    return Results(d, summary, by)


def write_by_scenario(by: pd.DataFrame, dir: Path | str) -> Path:
    from cosim.io import atomic_path

    path = Path(dir) / "by_scenario.csv"
    with atomic_path(path) as tmp:
        by.to_csv(tmp, index=False)
    return path
