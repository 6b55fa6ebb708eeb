"""The local backend: a small process pool of our own with crash isolation (one pipe per worker).

libsumo holds one simulation per process, so every run executes in a worker process that the main process
supervises. Each worker runs one job at a time and writes the run's result itself (trace, collisions and
``summary.parquet`` last, each atomically), so an interrupted batch keeps every finished run.

A run that raises is reported by its worker; a worker that dies (SIGKILL, segfault, ``os._exit``) is seen
through its process sentinel; a run past the per-run timeout gets its worker killed. In each case the run
is reported failed (``on_failed``), a fresh worker replaces the lost one, and the batch goes on.
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import multiprocessing as mp
import multiprocessing.connection as mpc
import os
import signal
import sys
import time
import traceback
from collections import deque
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cosim.batch.backend import OnDone, OnFailed
from cosim.batch.execute import ResultWriteError, execute_job, install_timers
from cosim.batch.job import Job
from cosim.batch.store import remove_partial
from cosim.runner import OutputError


def _worker_main(conn: mpc.Connection) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the supervisor decides when workers stop
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # a forked worker has the supervisor's handler: not ours
    t0 = time.perf_counter()
    for name in PRELOAD:  # the heavy imports and the plugins, once per worker (none when forked)
        importlib.import_module(name)
    install_timers()
    # what exists now (inherited when forked) is never garbage: keep the collector off it, so it neither
    # scans it on every full collection nor touches (and so copies) the pages shared with the supervisor
    gc.freeze()
    conn.send(("ready", os.getpid(), time.perf_counter() - t0))
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return  # the supervisor is gone
        if job is None:
            return
        job, out_dir = job  # (Job, output folder): a kept worker serves batches of several folders
        try:
            summary, timings, _ = execute_job(job, out_dir)
            msg: tuple[Any, ...] = ("done", summary, timings)
        except ResultWriteError as exc:
            msg = ("write_error", str(exc.strerror), "")
        except BaseException as exc:  # noqa: BLE001 - everything a run raises is that run's failure
            msg = ("error", f"{type(exc).__name__}: {exc}", traceback.format_exc())
        try:
            conn.send(msg)
        except (BrokenPipeError, OSError):
            return


START_METHOD_ENV = "COSIM_START_METHOD"
PRELOAD = ["cosim.batch.preload", "cosim.batch.execute", "pyarrow.parquet"]
"""What every worker imports before its first run (once, in the supervisor, when workers fork; in the
forkserver otherwise): the run's code with the plugins (:mod:`cosim.batch.preload`), and pyarrow's Parquet
writer, which pandas imports lazily."""


def start_method() -> str:
    """How worker processes start: ``fork`` where it is safe, else ``forkserver`` (else ``spawn``).

    ``fork`` copies this process, so a worker has every module this process already imported (pandas,
    libsumo, the controllers: about 1 s of CPU each worker would spend importing) and is ready in
    milliseconds. It is used on Linux when this process has not imported torch (whose thread pools do not
    survive a fork) and holds no running SUMO simulation. Otherwise ``forkserver``: a fresh server process
    imports :data:`PRELOAD` once and forks the workers from it. ``COSIM_START_METHOD`` (fork, forkserver,
    spawn) overrides the choice. Results do not depend on it (tested).
    """
    forced = os.environ.get(START_METHOD_ENV, "").strip()
    methods = mp.get_all_start_methods()
    if forced:
        if forced not in methods:
            raise ValueError(f"{START_METHOD_ENV}={forced!r}: one of {', '.join(methods)}")
        return forced
    from cosim.session import libsumo_in_use

    if "fork" in methods and sys.platform.startswith("linux") and "torch" not in sys.modules and not libsumo_in_use():
        return "fork"
    return "forkserver" if "forkserver" in methods else "spawn"


def pool_context() -> Any:
    """The multiprocessing context the pool starts its workers with (see :func:`start_method`)."""
    method = start_method()
    ctx = mp.get_context(method)
    if method == "forkserver":
        ctx.set_forkserver_preload(PRELOAD)
    elif method == "fork":
        for name in PRELOAD:  # imported here once, instead of in every worker
            importlib.import_module(name)
    return ctx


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
    def __init__(self, ctx: Any, idx: int) -> None:
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_worker_main, args=(child,), name=f"cosim-batch-{idx}", daemon=True)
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

    def dispatch(self, job: Job, out_dir: Path) -> None:
        self.job, self.t_job = job, time.perf_counter()
        self.conn.send((job, str(out_dir)))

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


class KeptWorkers:
    """Idle workers handed from one :func:`run_local` call to the next (see :func:`kept_workers`)."""

    def __init__(self) -> None:
        self.idle: list[_Worker] = []
        self.started = 0  # worker processes started while this was active (the reuse is tested by it)

    def take(self, n: int) -> list[_Worker]:
        """Up to ``n`` live idle workers."""
        out: list[_Worker] = []
        while self.idle and len(out) < n:
            w = self.idle.pop()
            if w.alive and w.job is None:
                out.append(w)
            else:
                w.kill()
        return out

    def close(self) -> None:
        for w in self.idle:
            w.retire()
        self.idle = []


_kept: KeptWorkers | None = None


@contextlib.contextmanager
def kept_workers() -> Iterator[KeptWorkers]:
    """Within this block, the local backend's workers outlive each batch: the next batch (of any folder) takes
    the idle ones instead of starting processes. ``cosim search`` runs its rounds so. Results do not change:
    a worker runs each job from its own inputs, as a fresh one would (tested)."""
    global _kept
    prev, _kept = _kept, KeptWorkers()
    try:
        yield _kept
    finally:
        kept, _kept = _kept, prev
        kept.close()


class _Pool:
    """The worker processes of one :func:`run_local`: dispatch, the workers' messages, deaths, timeouts."""

    def __init__(self, out_dir: Path, timeout_s: float | None, max_tasks_per_child: int | None,
                 on_done: OnDone, on_failed: OnFailed) -> None:
        self.ctx, self.out_dir, self.kept = pool_context(), out_dir, _kept
        self.timeout_s, self.max_tasks = timeout_s, max_tasks_per_child
        self.on_done, self.on_failed = on_done, on_failed
        self.workers: list[_Worker] = []
        self.counter = 0

    def spawn(self) -> _Worker:
        self.counter += 1
        if self.kept is not None:
            self.kept.started += 1
        return _Worker(self.ctx, self.counter)

    def start(self, n: int) -> None:
        """``n`` workers: idle kept ones first, new ones for the rest."""
        self.workers = self.kept.take(n) if self.kept is not None else []
        self.workers += [self.spawn() for _ in range(n - len(self.workers))]

    def dispatch(self, pending: deque[Job]) -> None:
        for w in self.workers:
            if w.job is None and pending and w.alive:
                w.dispatch(pending.popleft(), self.out_dir)

    def wait(self) -> None:
        mpc.wait([w.conn for w in self.workers] + [w.proc.sentinel for w in self.workers], timeout=0.2)

    def receive(self, w: _Worker, now: float) -> None:
        """Handle every message ``w`` has sent: ready, a run done or raised, a failed result write."""
        while True:
            try:
                if not w.conn.poll():
                    return
                msg = w.conn.recv()
            except (EOFError, OSError):
                return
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
                    self.on_done(job, msg[1], timings)
                else:
                    self.on_failed(job, f"raised {msg[1]}", wall)
                w.first_job = False

    def needs_replacing(self, w: _Worker, now: float) -> bool:
        """Whether ``w`` is gone: dead (its run failed), past the timeout (killed) or retired after its tasks."""
        if not w.alive:
            w.proc.join(1)
            if w.job is not None:
                self.on_failed(w.job, _signal_reason(w.proc.exitcode), now - w.t_job)
                w.job = None
            return True
        if w.job is not None and self.timeout_s is not None and w.ready and now - w.t_job > self.timeout_s:
            job = w.job
            w.job = None
            w.kill()
            self.on_failed(job, f"timed out after {self.timeout_s:g} s (worker killed)", now - w.t_job)
            return True
        if w.job is None and self.max_tasks and w.tasks >= self.max_tasks:
            w.retire()
            return True
        return False

    def step(self, pending: deque[Job]) -> None:
        """Dispatch, wait up to 0.2 s, then handle every worker's messages and replace the ones gone."""
        self.dispatch(pending)
        self.wait()
        now = time.perf_counter()
        pool = self.workers
        for i, w in enumerate(pool):
            self.receive(w, now)
            if self.needs_replacing(w, now):
                with contextlib.suppress(Exception):
                    w.conn.close()
                idle = sum(x.job is None and x.alive for j, x in enumerate(pool) if j != i)
                if len(pending) > idle:
                    pool[i] = self.spawn()  # else the dead worker is dropped below
        self.workers = [w for w in pool if w.alive or w.job is not None]
        if pending and not self.workers:
            self.workers = [self.spawn()]

    def busy(self) -> bool:
        return any(w.job is not None for w in self.workers)

    def stop(self, finished: bool) -> None:
        """Keep the idle workers for the next batch (when kept and ``finished``); stop the others."""
        pool = self.workers
        if finished and self.kept is not None:  # every job is done: the idle workers wait for the next batch
            self.kept.idle += [w for w in pool if w.alive and w.job is None]
            pool = [w for w in pool if w not in self.kept.idle]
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
                remove_partial(self.out_dir, w.job)  # a worker stopped mid-write leaves its temporary file


def run_local(jobs: Sequence[Job], out_dir: Path, workers: int, timeout_s: float | None,
              max_tasks_per_child: int | None, on_done: OnDone, on_failed: OnFailed) -> None:
    """Run ``jobs`` in ``workers`` crash-isolated processes; each worker writes its run's files."""
    pending = deque(jobs)
    pool = _Pool(out_dir, timeout_s, max_tasks_per_child, on_done, on_failed)
    finished = False
    try:
        pool.start(min(workers, len(pending)))
        while pending or pool.busy():
            pool.step(pending)
        finished = True
    finally:
        pool.stop(finished)


@dataclass(frozen=True)
class LocalBackend:
    """Worker processes on this machine (the default)."""

    workers: int
    max_tasks_per_child: int | None = None
    name: str = "local"

    def run(self, jobs: Sequence[Job], out_dir: Path, timeout_s: float | None, on_done: OnDone,
            on_failed: OnFailed) -> None:
        run_local(jobs, out_dir, self.workers, timeout_s, self.max_tasks_per_child, on_done, on_failed)
