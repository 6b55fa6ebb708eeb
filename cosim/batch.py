"""Batch runs: every (scenario, controller, seed) of a sweep in worker processes, crash-isolated and resumable.

libsumo holds one simulation per process, so runs execute in worker processes: a small pool of our own
(``spawn`` context, one pipe per worker) that the main process supervises. Each worker runs one job at a
time and writes the run's result itself (``out/runs/<scenario>__<controller>__s<seed>/``: trace, collisions,
and ``summary.parquet`` last, each written atomically), so an interrupted batch keeps every finished run.

Failure isolation: a run that raises is reported by its worker; a worker that dies (SIGKILL, segfault,
``os._exit``) is seen through its process sentinel; a run past the per-run timeout gets its worker killed.
In each case the run is recorded as ``status = "failed"`` with the reason in ``error`` (a summary.parquet
with NaN metrics), a fresh worker replaces the lost one, and the batch goes on. ``status = "error"`` is
different: the run itself finished but SUMO failed inside it (see :func:`cosim.runner.run_episode`).

``resume=True`` skips runs whose summary.parquet exists with a status other than ``failed`` (failed runs are
infrastructure failures and are tried again). At the end ``out/summary.parquet`` is the concatenation of the
per-run summaries of the batch's jobs, one row per job.

The Ray backend runs the same jobs as Ray tasks (``pip install -e .[ray]``): on a local instance or a
cluster (``ray_address``); the task returns the result and the driver writes it, so the output folder only
needs to exist on the driver's machine (the ``cosim`` package must be installed on every node).

Fault injection (for tests and drills): a job's ``fault`` field, or the environment variable
``COSIM_BATCH_FAULT="PATTERN=FAULT[;PATTERN=FAULT...]"`` (PATTERN an fnmatch pattern on the run id, read in
the worker), makes the worker do FAULT before the run: ``kill`` (SIGKILL itself), ``segfault`` (a real
invalid memory read), ``exit`` (``os._exit(3)``), ``hang`` (sleep forever) or ``raise`` (RuntimeError).
"""

from __future__ import annotations

import argparse
import contextlib
import fnmatch
import multiprocessing as mp
import multiprocessing.connection as mpc
import os
import signal
import sys
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from agents.registry import ControllerSource, controller_source
from cosim.metrics import SUMMARY_COLUMNS
from cosim.runner import OutputError, check_writable

FAULT_ENV = "COSIM_BATCH_FAULT"
FAULTS = ("kill", "segfault", "exit", "hang", "raise")
DEFAULT_TIMEOUT_S = 900.0
DEFAULT_MAX_TASKS_PER_CHILD = 50


class BackendUnavailable(RuntimeError):
    """The requested backend cannot be used here (e.g. Ray is not installed)."""


class _ResultWriteError(OSError):
    """Raised in a worker when writing a finished run's result fails (reported apart from run failures)."""




@dataclass(frozen=True)
class Job:
    """One run of a batch. ``name`` is the scenario's name (the run id uses it); ``scenario`` how to load it."""

    scenario: str
    controller: str
    seed: int
    duration_s: float | None = None
    policy_path: str | None = None
    name: str = ""
    fault: str | None = None  # fault-injection hook, one of FAULTS (see the module docstring)
    controller_source: ControllerSource | None = None  # imported by the worker so `controller` resolves there

    @property
    def scenario_name(self) -> str:
        if self.name:
            return self.name
        p = Path(self.scenario)
        return p.stem if p.suffix == ".toml" else self.scenario

    @property
    def run_id(self) -> str:
        return f"{self.scenario_name}__{self.controller}__s{self.seed}"


def run_dir(out_dir: Path | str, job: Job) -> Path:
    return Path(out_dir) / "runs" / job.run_id


def make_jobs(
    scenarios: Iterable[str],
    controllers: Iterable[str],
    seeds: Iterable[int],
    *,
    duration_s: float | None = None,
    policy_path: str | None = None,
    validate: bool = True,
) -> list[Job]:
    """Every scenario x controller x seed (scenario-major order), validated before anything runs.

    Raises ScenarioError/TrackError for a bad scenario and SuiteError for an unknown controller.
    """
    from cosim.scenario import load_scenario
    from cosim.suites import check_controllers
    from cosim.tracks import load_track

    scenarios, controllers, seeds = list(scenarios), list(controllers), list(seeds)
    names: dict[str, str] = {}
    if validate:
        check_controllers(controllers, source="--controllers")
        for s in scenarios:
            scn = load_scenario(s)
            load_track(scn.track, scn.loop_edges)  # builds the net once here, not in every worker at once
            names[s] = scn.name
    sources = {c: controller_source(c) for c in controllers}  # controllers registered outside the package
    jobs: list[Job] = []
    for s in scenarios:
        for c in controllers:
            for seed in seeds:
                jobs.append(Job(s, c, int(seed), duration_s, policy_path, names.get(s, ""),
                                controller_source=sources[c]))
    return dedupe(jobs)


def dedupe(jobs: Iterable[Job]) -> list[Job]:
    seen: dict[str, Job] = {}
    for j in jobs:
        seen.setdefault(j.run_id, j)
    return list(seen.values())


# ----------------------------------------------------------------------------------------------- worker side

_TIMES: dict[str, float] = {}
_TIMERS_INSTALLED = False


def _install_timers() -> None:
    """Time SumoSession.start/close in this process (for the per-run overhead breakdown)."""
    global _TIMERS_INSTALLED
    if _TIMERS_INSTALLED:
        return
    from cosim.session import SumoSession

    def timed(fn: Callable[..., Any], key: str) -> Callable[..., Any]:
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            t = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                _TIMES[key] = _TIMES.get(key, 0.0) + time.perf_counter() - t

        wrapper.__wrapped__ = fn  # type: ignore[attr-defined]
        return wrapper

    SumoSession.start = timed(SumoSession.start, "sumo_start_s")  # type: ignore[method-assign]
    SumoSession.close = timed(SumoSession.close, "sumo_close_s")  # type: ignore[method-assign]
    _TIMERS_INSTALLED = True


def job_fault(job: Job) -> str | None:
    """The fault to inject for ``job``: its ``fault`` field, else a match in $COSIM_BATCH_FAULT."""
    if job.fault:
        return job.fault
    spec = os.environ.get(FAULT_ENV, "")
    for item in filter(None, (s.strip() for s in spec.split(";"))):
        pattern, _, fault = item.partition("=")
        if fnmatch.fnmatchcase(job.run_id, pattern.strip()):
            return fault.strip()
    return None


def _inject(fault: str) -> None:
    if fault == "kill":
        os.kill(os.getpid(), signal.SIGKILL)
    elif fault == "segfault":
        import ctypes

        ctypes.string_at(0)  # a real invalid read: the process dies of SIGSEGV
    elif fault == "exit":
        os._exit(3)
    elif fault == "hang":
        while True:
            time.sleep(3600)
    elif fault == "raise":
        raise RuntimeError("injected fault (fault-injection hook)")
    else:
        raise ValueError(f"unknown fault {fault!r}; known: {', '.join(FAULTS)}")


def execute_job(job: Job, out_dir: Path | str | None) -> tuple[dict[str, object], dict[str, float], Any]:
    """Run one job in this process: (summary, timings, result). Writes the result when ``out_dir`` is given."""
    from cosim.runner import run_episode, write_result
    from cosim.scenario import load_scenario

    _install_timers()
    _TIMES.clear()
    fault = job_fault(job)
    if fault:
        _inject(fault)
    t0 = time.perf_counter()
    if job.controller_source is not None:
        job.controller_source.load()
    scn = load_scenario(job.scenario, seed=job.seed)  # the run seed samples the distributions
    t1 = time.perf_counter()
    res = run_episode(scn, job.controller, job.seed, duration_s=job.duration_s, policy_path=job.policy_path)
    t2 = time.perf_counter()
    if out_dir is not None:
        try:
            write_result(res, run_dir(out_dir, job))
        except OSError as exc:
            raise _ResultWriteError(exc.errno, f"writing {run_dir(out_dir, job)} failed: {exc}") from None
    t3 = time.perf_counter()
    start, close = _TIMES.get("sumo_start_s", 0.0), _TIMES.get("sumo_close_s", 0.0)
    timings = {
        "load_s": t1 - t0, "episode_s": t2 - t1, "sumo_start_s": start, "sumo_close_s": close,
        "stepping_s": (t2 - t1) - start - close, "write_s": t3 - t2, "job_s": t3 - t0,
    }
    return res.summary, timings, res


def _worker_main(conn: mpc.Connection, out_dir: str) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the supervisor decides when workers stop
    t0 = time.perf_counter()
    import cosim.runner  # noqa: F401  (the heavy imports, once per worker)
    from agents.registry import controller_names

    controller_names()
    _install_timers()
    conn.send(("ready", os.getpid(), time.perf_counter() - t0))
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return  # the supervisor is gone
        if job is None:
            return
        try:
            summary, timings, _ = execute_job(job, out_dir)
            msg: tuple[Any, ...] = ("done", summary, timings)
        except _ResultWriteError as exc:
            msg = ("write_error", str(exc.strerror), "")
        except BaseException as exc:  # noqa: BLE001 - everything a run raises is that run's failure
            msg = ("error", f"{type(exc).__name__}: {exc}", traceback.format_exc())
        try:
            conn.send(msg)
        except (BrokenPipeError, OSError):
            return


# ----------------------------------------------------------------------------------------------- results


def failed_summary(job: Job, reason: str, wall_time_s: float = float("nan")) -> dict[str, object]:
    """A summary row for a run that did not finish: NaN metrics, status ``failed``, the reason in ``error``."""
    row: dict[str, object] = {c: float("nan") for c in SUMMARY_COLUMNS}
    row.update(
        scenario=job.scenario_name, controller=job.controller, seed=int(job.seed), status="failed",
        steps=0, wall_time_s=float(wall_time_s), error=reason,
    )
    return row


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


def finished_status(out_dir: Path, job: Job) -> str | None:
    """The status of a run already in ``out_dir`` (None when it has no readable summary)."""
    p = run_dir(out_dir, job) / "summary.parquet"
    if not p.is_file():
        return None
    try:
        return str(pd.read_parquet(p, columns=["status"])["status"].iloc[0])
    except Exception:  # noqa: BLE001 - an unreadable summary counts as not finished
        return None


def collect_summary(out_dir: Path, jobs: Sequence[Job]) -> pd.DataFrame:
    """One row per job from its per-run summary (jobs without one are left out)."""
    frames = []
    for j in jobs:
        p = run_dir(out_dir, j) / "summary.parquet"
        if p.is_file():
            frames.append(pd.read_parquet(p))
    if not frames:
        return pd.DataFrame(columns=list(SUMMARY_COLUMNS))
    frames = [f.dropna(axis=1, how="all") if len(frames) > 1 else f for f in frames]
    df = pd.concat(frames, ignore_index=True)
    cols = [c for c in SUMMARY_COLUMNS if c in df.columns] + [c for c in df.columns if c not in SUMMARY_COLUMNS]
    df = df.reindex(columns=list(dict.fromkeys([*SUMMARY_COLUMNS, *cols])))
    return df.drop_duplicates(subset=["scenario", "controller", "seed"], keep="last").reset_index(drop=True)


def _signal_reason(exitcode: int | None) -> str:
    if exitcode is None:
        return "worker process died"
    if exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return f"worker process killed by {name}"
    return f"worker process exited with code {exitcode}"


# ----------------------------------------------------------------------------------------------- local pool


class _Worker:
    def __init__(self, ctx: Any, out_dir: Path, idx: int) -> None:
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_worker_main, args=(child, str(out_dir)), name=f"cosim-batch-{idx}",
                                daemon=True)
        self.t_spawn = time.perf_counter()
        self.proc.start()
        child.close()
        self.ready = False
        self.start_s = float("nan")
        self.job: Job | None = None
        self.t_job = 0.0
        self.tasks = 0
        self.first_job = True

    @property
    def alive(self) -> bool:
        return self.proc.exitcode is None

    def dispatch(self, job: Job) -> None:
        self.job, self.t_job = job, time.perf_counter()
        self.conn.send(job)

    def kill(self) -> None:
        with contextlib.suppress(Exception):
            self.proc.kill()
        self.proc.join(5)
        with contextlib.suppress(Exception):
            self.conn.close()

    def retire(self) -> None:
        with contextlib.suppress(Exception):
            self.conn.send(None)
        self.proc.join(5)
        if self.proc.exitcode is None:
            self.kill()
        with contextlib.suppress(Exception):
            self.conn.close()


OnDone = Callable[[Job, dict[str, object], dict[str, float]], None]
OnFailed = Callable[[Job, str, float], None]


def _run_local(jobs: Sequence[Job], out_dir: Path, workers: int, timeout_s: float | None,
               max_tasks_per_child: int | None, on_done: OnDone, on_failed: OnFailed) -> None:
    ctx = mp.get_context("spawn")
    pending = deque(jobs)
    pool: list[_Worker] = []
    counter = 0

    def spawn() -> _Worker:
        nonlocal counter
        counter += 1
        return _Worker(ctx, out_dir, counter)

    try:
        pool = [spawn() for _ in range(min(workers, len(pending)))]
        while pending or any(w.job is not None for w in pool):
            for w in pool:
                if w.job is None and pending and w.alive:
                    w.dispatch(pending.popleft())
            waitables: list[Any] = [w.conn for w in pool] + [w.proc.sentinel for w in pool]
            mpc.wait(waitables, timeout=0.2)
            now = time.perf_counter()
            for i, w in enumerate(pool):
                replace_it = False
                while True:
                    try:
                        if not w.conn.poll():
                            break
                        msg = w.conn.recv()
                    except (EOFError, OSError):
                        break
                    if msg[0] == "ready":
                        w.ready, w.start_s = True, now - w.t_spawn
                        if w.job is not None:
                            w.t_job = now  # the timeout counts from when the worker could start the run
                    elif msg[0] == "write_error":
                        raise OutputError(msg[1])
                    elif msg[0] in ("done", "error") and w.job is not None:
                        job, wall = w.job, now - w.t_job
                        w.job, w.tasks = None, w.tasks + 1
                        if msg[0] == "done":
                            timings = dict(msg[2])
                            timings["process_start_s"] = w.start_s if w.first_job else 0.0
                            timings["roundtrip_s"] = wall
                            on_done(job, msg[1], timings)
                        else:
                            on_failed(job, f"raised {msg[1]}", wall)
                        w.first_job = False
                if not w.alive:
                    w.proc.join(1)
                    if w.job is not None:
                        on_failed(w.job, _signal_reason(w.proc.exitcode), now - w.t_job)
                        w.job = None
                    replace_it = True
                elif w.job is not None and timeout_s is not None and w.ready and now - w.t_job > timeout_s:
                    job = w.job
                    w.job = None
                    w.kill()
                    on_failed(job, f"timed out after {timeout_s:g} s (worker killed)", now - w.t_job)
                    replace_it = True
                elif w.job is None and max_tasks_per_child and w.tasks >= max_tasks_per_child:
                    w.retire()
                    replace_it = True
                if replace_it:
                    with contextlib.suppress(Exception):
                        w.conn.close()
                    idle = sum(x.job is None and x.alive for j, x in enumerate(pool) if j != i)
                    if len(pending) > idle:
                        pool[i] = spawn()  # else the dead worker is dropped below
            pool = [w for w in pool if w.alive or w.job is not None]
            if pending and not pool:
                pool = [spawn()]
    finally:
        # idle workers have written everything they finished: stopping them is safe and fast (no interpreter
        # shutdown to wait for); busy ones (an interrupt) lose only their unfinished run
        for w in pool:
            with contextlib.suppress(Exception):
                w.proc.terminate()
        for w in pool:
            w.proc.join(2)
            if w.proc.exitcode is None:
                w.kill()
            with contextlib.suppress(Exception):
                w.conn.close()
            if w.job is not None:
                remove_partial(out_dir, w.job)  # a worker stopped mid-write leaves its temporary file


# ----------------------------------------------------------------------------------------------- ray


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise BackendUnavailable(
            "the Ray backend needs the 'ray' package: pip install -e '.[ray]' (or pip install 'ray[default]')"
        ) from None
    return ray


def _ray_task(job: Job) -> dict[str, Any]:
    summary, timings, res = execute_job(job, None)
    return {"summary": summary, "timings": timings, "trace": res.trace, "collisions": res.collisions}


def _run_ray(jobs: Sequence[Job], out_dir: Path, workers: int | None, address: str | None,
             timeout_s: float | None, on_done: OnDone, on_failed: OnFailed) -> None:
    import logging

    from cosim.runner import EpisodeResult, write_result

    ray = _import_ray()
    started_here = False
    if not ray.is_initialized():
        t0 = time.perf_counter()
        kwargs: dict[str, Any] = {"address": address, "include_dashboard": False, "logging_level": logging.WARNING}
        if address is None and workers:
            kwargs["num_cpus"] = workers
        ray.init(**kwargs)
        started_here = True
        startup = time.perf_counter() - t0
    else:
        startup = 0.0
    try:
        cpus = int(ray.cluster_resources().get("CPU", 1))
        cap = max(1, min(workers or cpus, cpus) if address is None else (workers or cpus))
        task = ray.remote(num_cpus=1, max_retries=0)(_ray_task)
        pending = deque(jobs)
        inflight: dict[Any, tuple[Job, float]] = {}
        first = True
        while pending or inflight:
            while pending and len(inflight) < cap:
                j = pending.popleft()
                inflight[task.remote(j)] = (j, time.perf_counter())
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=0.2)
            now = time.perf_counter()
            for ref in ready:
                job, t_sub = inflight.pop(ref)
                try:
                    out = ray.get(ref)
                except Exception as exc:  # noqa: BLE001 - task errors, worker crashes, cancellations
                    lines = [ln for ln in str(exc).strip().splitlines() if ln.strip()]
                    on_failed(job, f"{type(exc).__name__}: {lines[-1] if lines else exc}", now - t_sub)
                    continue
                t_w = time.perf_counter()
                try:
                    write_result(EpisodeResult(out["trace"], out["summary"], out["collisions"]), run_dir(out_dir, job))
                except OSError as exc:
                    raise OutputError(f"writing {run_dir(out_dir, job)} failed: {exc}") from None
                timings = dict(out["timings"])
                timings["write_s"] = time.perf_counter() - t_w
                timings["process_start_s"] = startup if first else 0.0
                timings["roundtrip_s"] = now - t_sub
                first = False
                on_done(job, out["summary"], timings)
            if timeout_s is not None:
                for ref, (job, t_sub) in list(inflight.items()):
                    if now - t_sub > timeout_s:
                        ray.cancel(ref, force=True)
                        del inflight[ref]
                        on_failed(job, f"timed out after {timeout_s:g} s (task cancelled)", now - t_sub)
    finally:
        if started_here:
            ray.shutdown()


# ----------------------------------------------------------------------------------------------- entry point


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
) -> pd.DataFrame:
    """Run every job (crash-isolated, in worker processes) and return the batch's summary, one row per job.

    Each run's result goes to ``out_dir/runs/<run_id>/`` as it finishes; failed runs get a summary with
    status ``failed`` and the reason. ``out_dir/summary.parquet`` is written at the end (also after an
    interrupt, with the runs finished so far). ``summary.attrs["timings"]`` holds the per-run timing
    breakdown of the runs executed by this call (also written to ``out_dir/timings.csv``).
    """
    if backend not in ("local", "ray"):
        raise ValueError(f"unknown backend {backend!r}; known: local, ray")
    if backend == "ray":
        _import_ray()
    out = Path(out_dir)
    check_writable(out)
    jobs = dedupe(jobs)
    workers = workers or os.cpu_count() or 1
    todo = [j for j in jobs if not (resume and finished_status(out, j) not in (None, "failed"))]
    n_failed = 0
    timing_rows: list[dict[str, object]] = []

    from tqdm import tqdm

    bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), desc="runs", unit="run", disable=not progress,
               dynamic_ncols=True, file=sys.stderr)
    bar.set_postfix(failed=0)

    def on_done(job: Job, summary: dict[str, object], timings: dict[str, float]) -> None:
        nonlocal n_failed
        timing_rows.append({"run_id": job.run_id, **timings})
        if summary.get("status") == "error":
            n_failed += 1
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
        if backend == "local":
            _run_local(todo, out, workers, timeout_s, max_tasks_per_child, on_done, on_failed)
        else:
            _run_ray(todo, out, workers, ray_address, timeout_s, on_done, on_failed)
    except BaseException:
        stopping = True
        raise
    finally:
        if old_term is not None:
            signal.signal(signal.SIGTERM, old_term)
        bar.close()
        from cosim.runner import write_parquet_atomic

        summary = collect_summary(out, jobs)
        timings = pd.DataFrame(timing_rows)
        try:
            write_parquet_atomic(summary, out / "summary.parquet")
            if len(timings):
                timings.to_csv(out / "timings.csv", index=False)
        except OSError as exc:
            # the per-run results are intact; only the concatenation is missing (--resume rebuilds it)
            if not stopping:
                raise OutputError(f"writing {out / 'summary.parquet'} failed: {exc}") from None
    summary.attrs["timings"] = timings
    return summary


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
    except BackendUnavailable as exc:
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
    if not args.no_report:
        from analysis.report import write_report

        path = write_report(out)
        print(f"wrote {path}")
    bad = int(summary["status"].isin(["failed", "error"]).sum()) if len(summary) else 0
    return 0 if bad == 0 else 1


def cmd_report(args: argparse.Namespace) -> int:
    from analysis.report import write_report

    if not (Path(args.dir) / "summary.parquet").is_file() and not (Path(args.dir) / "runs").is_dir():
        raise FileNotFoundError(f"{args.dir}: no batch results (summary.parquet or runs/) here")
    print(f"wrote {write_report(args.dir)}")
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
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: CPU count)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default: runs/<suite>)")
    p.add_argument("--resume", action="store_true", help="skip runs already finished in the output folder")
    p.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S,
                   help=f"per-run timeout [s] (default {DEFAULT_TIMEOUT_S:g}; 0 = none)")
    p.add_argument("--backend", choices=["local", "ray"], default="local")
    p.add_argument("--address", default=None, help="Ray cluster address (default: a local Ray instance)")
    p.add_argument("--duration", type=float, default=None, help="override every scenario's duration [s]")
    p.add_argument("--policy", default=None, help="DDPG checkpoint for fusion/ddpg (default: the shipped one)")
    p.add_argument("--no-report", action="store_true", help="do not write report.md and plots at the end")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_batch)
    p = sub.add_parser("report", help="rebuild by_scenario.csv, report.md and plots of a batch folder")
    p.add_argument("dir", type=Path)
    p.set_defaults(func=cmd_report)


__all__ = [
    "FAULTS", "FAULT_ENV", "BackendUnavailable", "Job", "add_batch_commands", "collect_summary",
    "execute_job", "failed_summary", "make_jobs", "run_batch", "run_dir",
]
