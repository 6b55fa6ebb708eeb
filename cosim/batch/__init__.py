"""Batch runs: every (scenario, controller, seed) of a sweep in worker processes, crash-isolated and resumable.

The pieces: a run and its identity (:mod:`cosim.batch.job`), planning the jobs (:mod:`cosim.batch.plan`),
one run in a worker (:mod:`cosim.batch.execute`), the run folders (:mod:`cosim.batch.store`), the local process pool
(:mod:`cosim.batch.local`), the Ray backend (:mod:`cosim.batch.raybackend`) behind the small
:class:`~cosim.batch.backend.Backend` protocol, fault injection (:mod:`cosim.batch.faults`) and the output
folder's lock (:mod:`cosim.batch.lock`). This module runs a batch and holds the ``cosim batch`` command.

Each run's result goes to ``out/runs/<run_id>/`` (see :mod:`cosim.batch.job` for the run id and the run's
identity). A run that crashes, hangs past the timeout or raises is recorded ``failed`` (NaN metrics, the
reason in ``error``) and the batch goes on; a run SUMO or the scenario refuses is ``error`` (deterministic).

``resume=True`` keeps a finished run only when its identity matches the job (scenario content, duration,
controller, policy, seed, project version) and its files are complete; everything else is rerun, and the
batch says how many and why. At the end ``out/summary.parquet`` is the concatenation of the per-run
summaries of the batch's jobs, one row per job. One batch at a time writes an output folder (a lock).
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from cosim import cliargs, plugins
from cosim.batch.backend import BACKENDS, Backend, BackendOptions, BackendUnavailable, make_backend
from cosim.batch.execute import execute_job
from cosim.batch.faults import FAULT_ENV, FAULTS, fault_for
from cosim.batch.job import IDENTITY_COLUMNS, Job, JobInputs
from cosim.batch.local import LocalBackend
from cosim.batch.lock import FolderLocked, locked_folder
from cosim.batch.plan import dedupe, make_jobs
from cosim.batch.raybackend import RayBackend
from cosim.batch.store import (
    collect_summary,
    error_summary,
    failed_summary,
    kept_run_problem,
    run_dir,
    write_failed,
)
from cosim.io import atomic_path
from cosim.runner import OutputError, check_writable

DEFAULT_TIMEOUT_S = 900.0
DEFAULT_MAX_TASKS_PER_CHILD = 50


def job_fault(job: Job) -> str | None:
    """The fault to inject for ``job``: its ``fault`` field, else a match in $COSIM_BATCH_FAULT."""
    return fault_for(job.run_id, job.fault)


def run_batch(
    jobs: Sequence[Job],
    out_dir: Path | str,
    workers: int | None = None,
    backend: str = "local",
    ray_address: str | None = None,
    timeout_s: float | None = DEFAULT_TIMEOUT_S,
    resume: bool = False,
    progress: bool = True,
    max_tasks_per_child: int | None = DEFAULT_MAX_TASKS_PER_CHILD,
    note_strays: bool = True,
) -> pd.DataFrame:
    """Run every job (crash-isolated, in worker processes) and return the batch's summary, one row per job.

    Each run's result goes to ``out_dir/runs/<run_id>/`` as it finishes; failed runs get a summary with
    status ``failed`` and the reason. ``out_dir/summary.parquet`` is written at the end (also after an
    interrupt, with the runs finished so far). ``summary.attrs["timings"]`` holds the per-run timing
    breakdown of the runs executed by this call (also written to ``out_dir/timings.csv``). ``note_strays``:
    with ``resume``, say which run folders of ``out_dir`` belong to none of ``jobs`` (a search's rounds share
    one folder, so it turns this off).
    """
    runner = make_backend(backend, BackendOptions(workers, ray_address, max_tasks_per_child))
    out = Path(out_dir).absolute()  # pyarrow reads a relative "exp:1/..." as a URL
    check_writable(out)
    with locked_folder(out):
        return _run_locked(jobs, out, runner, timeout_s, resume, progress, note_strays)


def resume_plan(out: Path, jobs: Sequence[Job]) -> tuple[list[Job], dict[str, list[str]]]:
    """The jobs a resumed batch must run, and why (reason -> run ids) for those it found but cannot keep."""
    todo: list[Job] = []
    why: dict[str, list[str]] = {}
    for j in jobs:
        problem = kept_run_problem(out, j)
        if problem is None:
            continue
        todo.append(j)
        if problem != "not finished":
            why.setdefault(problem.split(" (")[0], []).append(j.run_id)
    return todo, why


def _run_locked(jobs: Sequence[Job], out: Path, runner: Backend, timeout_s: float | None, resume: bool,
                progress: bool, note_strays: bool = True) -> pd.DataFrame:
    jobs = dedupe(jobs)
    todo = _resumed(out, jobs, note_strays) if resume else list(jobs)
    if not resume and note_strays:
        _note_other_batches(out, jobs)
    n_failed = 0
    timing_rows: list[dict[str, object]] = []

    from tqdm import tqdm

    bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), desc="runs", unit="run", disable=not progress,
               dynamic_ncols=True, file=sys.stderr)
    bar.set_postfix(failed=0)

    fresh: dict[str, dict[str, object]] = {}  # the summaries the workers wrote, as they sent them

    def on_done(job: Job, summary: dict[str, object], timings: dict[str, float]) -> None:
        nonlocal n_failed
        timing_rows.append({"run_id": job.run_id, **timings})
        fresh[job.run_id] = summary
        if summary.get("status") in ("error", "invalid"):
            n_failed += 1
            if progress:
                bar.write(f"{summary.get('status')}: {job.run_id}: {summary.get('error')}", file=sys.stderr)
        bar.update(1)
        bar.set_postfix(failed=n_failed)

    def on_failed(job: Job, reason: str, wall: float) -> None:
        nonlocal n_failed
        write_failed(out, job, reason, wall)
        n_failed += 1
        bar.update(1)
        bar.set_postfix(failed=n_failed)
        if progress:
            bar.write(f"failed: {job.run_id}: {reason}", file=sys.stderr)

    old_term = None
    if hasattr(signal, "SIGTERM") and _in_main_thread():
        old_term = signal.signal(signal.SIGTERM, _raise_interrupt)
    stopping = False  # an exception (interrupt, full disk) is on its way out: report it, not a follow-up
    try:
        runner.run(todo, out, timeout_s, on_done, on_failed)
    except BaseException:
        stopping = True
        raise
    finally:
        if old_term is not None:
            signal.signal(signal.SIGTERM, old_term)
        bar.close()
        from cosim.runner import write_parquet_atomic

        summary = collect_summary(out, jobs, fresh)
        timings = pd.DataFrame(timing_rows)
        try:
            write_parquet_atomic(summary, out / "summary.parquet")
            if len(timings):
                with atomic_path(out / "timings.csv") as tmp:
                    timings.to_csv(tmp, index=False)
        except OSError as exc:
            # the per-run results are intact; only the concatenation is missing (--resume rebuilds it)
            if not stopping:
                raise OutputError(f"writing {out / 'summary.parquet'} failed: {exc}") from None
    summary.attrs["timings"] = timings
    return summary


def _stray_runs(out: Path, jobs: Sequence[Job]) -> list[str]:
    known = {j.run_id for j in jobs}
    return sorted(d.name for d in (out / "runs").glob("*") if d.is_dir() and d.name not in known)


def _note_other_batches(out: Path, jobs: Sequence[Job]) -> None:
    """A batch into a folder that holds another batch's runs says that they stay out of its summary."""
    strays = _stray_runs(out, jobs)
    if strays:
        print(f"batch: {len(strays)} run folder(s) in {out / 'runs'} are of another batch (other seeds, "
              f"controllers or scenarios) and are left out of this summary and report: {', '.join(strays[:3])}"
              f"{', ...' if len(strays) > 3 else ''}; give each batch its own --out to keep both",
              file=sys.stderr)


def _resumed(out: Path, jobs: list[Job], note_strays: bool) -> list[Job]:
    """The jobs ``--resume`` runs again (saying why), noting run folders that belong to other inputs."""
    todo, why = resume_plan(out, jobs)
    for reason, ids in why.items():
        print(f"resume: rerunning {len(ids)} run(s): {reason}: {', '.join(ids[:3])}"
              f"{', ...' if len(ids) > 3 else ''}", file=sys.stderr)
    strays = _stray_runs(out, jobs) if note_strays else []
    if strays:
        print(f"resume: {len(strays)} run folder(s) in {out / 'runs'} belong to other inputs (a changed "
              "scenario file, other seeds or controllers, or a run id of an older version: names longer than 60 "
              "characters or with other characters than [A-Za-z0-9_.-] now carry a digest, so those runs are "
              f"rerun) and are left out of the summary: {', '.join(strays[:3])}"
              f"{', ...' if len(strays) > 3 else ''}", file=sys.stderr)
    return todo


def _in_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _raise_interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


# ----------------------------------------------------------------------------------------------- CLI


def resolve_targets(
    targets: Sequence[str], controllers: str | None, seeds: str | None, duration_s: float | None,
    policy_path: str | None = None,
) -> tuple[list[Job], str]:
    """Jobs for ``cosim batch`` arguments (suites and/or scenarios) and a default output name."""
    from cosim.suites import SuiteError, is_suite, load_suite, parse_names, parse_seeds

    ctrl_override = parse_names(controllers) if controllers else None
    seed_override = parse_seeds(seeds) if seeds else None
    targets = list(targets) or ["paper"]
    jobs: list[Job] = []
    loose: list[str] = []
    suite_names: list[str] = []
    for t in targets:
        if is_suite(t):
            s = load_suite(t)
            suite_names.append(s.name)
            jobs += make_jobs(s.scenarios, ctrl_override or s.controllers, seed_override or s.seeds,
                              duration_s=duration_s if duration_s is not None else s.duration_s,
                              policy_path=policy_path)
        else:
            loose.append(t)
    if loose:
        if ctrl_override is None:
            raise SuiteError("--controllers", "controllers",
                             f"give --controllers for scenarios named without a suite ({', '.join(loose)})")
        from cosim.suites import check_scenarios

        check_scenarios(loose, source="(command line)", field="scenario")
        jobs += make_jobs(loose, ctrl_override, seed_override or [0], duration_s=duration_s,
                          policy_path=policy_path)
    name = suite_names[0] if len(suite_names) == 1 and not loose else "batch"
    return dedupe(jobs), name


def cmd_batch(args: argparse.Namespace) -> int:
    jobs, name = resolve_targets(args.targets, args.controllers, args.seeds, args.duration, args.policy)
    out = args.out or Path("runs") / name
    try:
        check_writable(Path(out))
    except OutputError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    print(f"batch: {len(jobs)} runs -> {out} ({args.backend}, {args.workers or os.cpu_count()} workers)",
          file=sys.stderr)
    try:
        summary = run_batch(jobs, out, workers=args.workers, backend=args.backend, ray_address=args.address,
                            timeout_s=args.timeout if args.timeout and args.timeout > 0 else None,
                            resume=args.resume, progress=not args.no_progress)
    except (BackendUnavailable, FolderLocked) as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    except OutputError as exc:
        kept = len(list(Path(out).glob("runs/*/summary.parquet")))
        print(f"cosim: error: {exc}; the batch stopped, {kept} finished runs are kept in {out}/runs "
              "(free space or fix the folder, then rerun with --resume)", file=sys.stderr)
        return 1
    counts = summary["status"].value_counts().to_dict() if len(summary) else {}
    print(f"wrote {Path(out) / 'summary.parquet'}: {len(summary)} runs, " +
          ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    _print_bounds(summary)
    writer = plugins.report_writer()
    if not args.no_report and writer is not None:
        print(f"wrote {writer(out)}")
    bad = int(summary["status"].isin(["failed", "error", "invalid"]).sum()) if len(summary) else 0
    if len(summary) and (summary["status"] == "invalid").any():
        inv = summary[summary["status"] == "invalid"]
        print(f"batch: {len(inv)} run(s) invalid (a controller returned a non-finite command; the run stopped "
              f"there), e.g. {inv.iloc[0]['run_id']}: {inv.iloc[0]['error']}", file=sys.stderr)
    return 0 if bad == 0 else 1


def _print_bounds(summary: pd.DataFrame, most: int = 10) -> None:
    """The verdict of the scenarios' ``[bounds]`` on the batch's runs (stderr; the exit status is unchanged)."""
    from cosim.scenario import batch_bound_violations

    broken = batch_bound_violations(summary)
    if broken:
        print(f"bounds: {len(broken)} broken (the scenarios' [bounds]):", file=sys.stderr)
        for line in broken[:most]:
            print(f"  {line}", file=sys.stderr)
        if len(broken) > most:
            print(f"  ... and {len(broken) - most} more (report.md lists them all)", file=sys.stderr)


def cmd_report(args: argparse.Namespace) -> int:
    if not (Path(args.dir) / "summary.parquet").is_file() and not (Path(args.dir) / "runs").is_dir():
        raise FileNotFoundError(f"{args.dir}: no batch results (summary.parquet or runs/) here")
    writer = plugins.report_writer()
    if writer is None:
        raise FileNotFoundError(f"{args.dir}: no report writer is installed (the analysis plugin, entry point "
                                "cosim.plugins: analysis)")
    try:
        print(f"wrote {writer(args.dir)}")
    except OSError as exc:  # report.md or by_scenario.csv is a folder, the disk is full, ...
        print(f"cosim: error: {args.dir}: the report cannot be written: {exc.filename or ''}: "
              f"{exc.strerror or exc}", file=sys.stderr)
        return 2
    return 0


def add_batch_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``cosim batch`` and ``cosim report``."""
    p = sub.add_parser(
        "batch", help="run suites/scenarios x controllers x seeds in worker processes (default: the paper suite)",
        description="Run every (scenario, controller, seed) in crash-isolated worker processes. With no "
                    "arguments: the paper suite, written to runs/paper, with its report.",
    )
    p.add_argument("targets", nargs="*", metavar="SUITE|SCENARIO",
                   help="suite names (sumo_scenarios/suites/) or files, and/or scenario names (need --controllers)")
    p.add_argument("--controllers", default=None, help="comma-separated controllers (overrides the suite's)")
    p.add_argument("--seeds", default=None, help="seeds like 0-19 or 0,3,5-7 (overrides the suite's)")
    p.add_argument("--workers", type=cliargs.threads, default=None, help="worker processes (default: CPU count)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default: runs/<suite>)")
    p.add_argument("--resume", action="store_true",
                   help="keep runs already finished in the output folder with the same inputs; rerun the rest")
    p.add_argument("--timeout", type=cliargs.timeout, default=DEFAULT_TIMEOUT_S,
                   help=f"per-run timeout [s] (default {DEFAULT_TIMEOUT_S:g}; 0 = none)")
    p.add_argument("--backend", choices=list(BACKENDS), default="local", help="where the runs execute")
    p.add_argument("--address", default=None, help="Ray cluster address (default: a local Ray instance)")
    p.add_argument("--duration", type=cliargs.duration, default=None, help="override every scenario's duration [s]")
    p.add_argument("--policy", default=None, help="DDPG checkpoint for fusion/ddpg (default: the shipped one)")
    p.add_argument("--no-report", action="store_true", help="do not write report.md and plots at the end")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_batch)
    p = sub.add_parser("report", help="rebuild by_scenario.csv, report.md and plots of a batch folder")
    p.add_argument("dir", type=Path)
    p.set_defaults(func=cmd_report)


__all__ = [
    "DEFAULT_TIMEOUT_S", "FAULTS", "FAULT_ENV", "IDENTITY_COLUMNS", "Backend", "BackendUnavailable",
    "FolderLocked", "Job", "JobInputs", "LocalBackend", "RayBackend", "add_batch_commands", "collect_summary",
    "dedupe", "error_summary", "execute_job", "failed_summary", "job_fault", "make_jobs", "run_batch", "run_dir",
]
