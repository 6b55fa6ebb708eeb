"""The run store of a batch folder: ``out/runs/<run_id>/`` with the files of :data:`RUN_FILES`; the summaries
of failed runs, what ``--resume`` keeps, and the batch's summary frame read back from the runs."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd

from cosim.batch.job import IDENTITY_COLUMNS, Job
from cosim.metrics import SUMMARY_COLUMNS
from cosim.runner import OutputError

RUN_FILES = ("trace.parquet", "collisions.parquet", "summary.parquet")


def run_dir(out_dir: Path | str, job: Job) -> Path:
    return Path(out_dir) / "runs" / job.run_id


def _empty_summary(job: Job, status: str, reason: str, wall_time_s: float) -> dict[str, object]:
    row: dict[str, object] = {c: float("nan") for c in SUMMARY_COLUMNS}
    row.update(
        scenario=job.scenario_name, controller=job.controller, seed=int(job.seed), status=status,
        steps=0, wall_time_s=float(wall_time_s), error=reason,
    )
    row.update(job.identity())
    return row


def failed_summary(job: Job, reason: str, wall_time_s: float = float("nan")) -> dict[str, object]:
    """A summary row for a run that did not finish: NaN metrics, status ``failed``, the reason in ``error``."""
    return _empty_summary(job, "failed", reason, wall_time_s)


def error_summary(job: Job, reason: str, wall_time_s: float = float("nan")) -> dict[str, object]:
    """A summary row for a run SUMO or the scenario refused (deterministic): status ``error``."""
    return _empty_summary(job, "error", reason, wall_time_s)


def remove_partial(out_dir: Path, job: Job) -> None:
    """Remove the temporary files an interrupted write left in a run's folder (never a finished file)."""
    for tmp in run_dir(out_dir, job).glob(".*.tmp"):
        tmp.unlink(missing_ok=True)


def write_failed(out_dir: Path, job: Job, reason: str, wall_time_s: float) -> dict[str, object]:
    from cosim.runner import write_parquet_atomic

    d = run_dir(out_dir, job)
    for stale in ("trace.parquet", "collisions.parquet"):  # from an earlier attempt of this run
        (d / stale).unlink(missing_ok=True)
    remove_partial(out_dir, job)  # a worker killed mid-write (timeout, crash)
    row = failed_summary(job, reason, wall_time_s)
    try:
        write_parquet_atomic(pd.DataFrame([row]), d / "summary.parquet")
    except OSError as exc:
        raise OutputError(f"writing {d} failed: {exc}") from None
    return row


def read_parquet(path: Path, columns: list[str] | None = None) -> pd.DataFrame:
    """Read a Parquet file by an open handle (a folder name with ':', ``exp:1``, is a path, not a URL),
    bounded as :mod:`cosim.results` reads them (ResultsError for a symlink, a bomb or a damaged file)."""
    from cosim.results import _read_parquet

    return _read_parquet(Path(path), columns)


def _num_rows(path: Path) -> int:
    import pyarrow.parquet as pq

    with open(path, "rb") as f:
        return int(pq.ParquetFile(f).metadata.num_rows)


def kept_run_problem(out_dir: Path, job: Job) -> str | None:
    """Why a finished run in ``out_dir`` cannot be kept by ``--resume`` (None: keep it).

    Not finished (no summary), ``failed``, another identity (inputs changed), or files missing, unreadable
    or shorter than the summary says.
    """
    d = run_dir(out_dir, job)
    p = d / "summary.parquet"
    if not p.is_file():
        return "not finished"
    try:
        row = read_parquet(p).iloc[0].to_dict()
    except Exception:  # noqa: BLE001 - any damage means: run it again
        return "summary unreadable"
    if row.get("status") == "failed":
        return "failed before"
    want = job.identity()
    for key, value in want.items():
        got = row.get(key)
        same = (got == value) or (isinstance(value, float) and isinstance(got, float) and got != got and value != value)
        if not same:
            return f"{key} changed ({got!r} -> {value!r})"
    if row.get("status") == "error" and int(row.get("steps") or 0) == 0:
        return None  # refused before it started: no trace
    for name, expected in (("trace.parquet", row.get("steps")), ("collisions.parquet", row.get("collisions"))):
        try:
            n = _num_rows(d / name)
        except FileNotFoundError:
            return f"{name} missing"
        except Exception:  # noqa: BLE001
            return f"{name} unreadable"
        if expected is not None and expected == expected and n != int(expected):
            return f"{name} has {n} rows, the summary says {int(expected)}"
    return None


def collect_summary(out_dir: Path, jobs: Sequence[Job],
                    fresh: Mapping[str, Mapping[str, object]] | None = None) -> pd.DataFrame:
    """One row per job from its per-run summary (jobs without one, or with another's, are left out).

    ``fresh``: summaries by run id that this process just received from the workers that wrote them; they
    are used as they are instead of reading the files back (the same frame: tested), which keeps the
    batch's serial end short.

    The frame is built once from the rows (each without its missing values), column by column with the
    dtypes that concatenating one frame per row would give (tested against it).
    """
    found: list[Mapping[str, object] | pd.DataFrame] = []  # a row the worker sent, or a summary read back
    fresh = fresh or {}
    for j in jobs:
        row = fresh.get(j.run_id)
        if row is not None:
            found.append(row)
            continue
        p = run_dir(out_dir, j) / "summary.parquet"
        if p.is_file():
            try:
                f = read_parquet(p)
            except Exception:  # noqa: BLE001 - a damaged summary is a run to redo, not the batch's end
                continue
            if "run_id" in f.columns and (f["run_id"] != j.run_id).any():
                continue  # another run's summary copied here
            found.append(f)
    cols0 = [*SUMMARY_COLUMNS, *IDENTITY_COLUMNS]
    if not found:
        return pd.DataFrame(columns=cols0)
    if len(found) == 1:
        df = found[0] if isinstance(found[0], pd.DataFrame) else pd.DataFrame([dict(found[0])])
    else:  # a value missing in a row is a column that row lacks (so the all-missing columns go)
        rows = [r for x in found for r in (x.to_dict("records") if isinstance(x, pd.DataFrame) else [x])]
        df = pd.DataFrame([{k: v for k, v in r.items() if not _missing(v)} for r in rows])
    cols = [c for c in cols0 if c in df.columns] + [c for c in df.columns if c not in cols0]
    df = df.reindex(columns=list(dict.fromkeys([*cols0, *cols])))
    return df.drop_duplicates(subset=["run_id"], keep="last").reset_index(drop=True)


def _missing(value: object) -> bool:
    return bool(pd.api.types.is_scalar(value) and pd.isna(value))
