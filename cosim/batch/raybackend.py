"""The Ray backend: the same jobs as Ray tasks, on a local Ray instance or a cluster (``pip install -e .[ray]``).

Each task gets the job with the contents it reads (:class:`cosim.batch.job.JobInputs`: the scenario file,
a user net, a policy file; put into Ray's object store once per scenario), so a worker node needs the
``cosim`` package but not the driver's files. The task returns the result and the driver writes it: the
output folder only needs to exist on the driver's machine.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cosim.batch.backend import BackendUnavailable, OnDone, OnFailed
from cosim.batch.execute import execute_job
from cosim.batch.job import Job, JobInputs, job_inputs
from cosim.batch.store import run_dir
from cosim.runner import OutputError


def import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise BackendUnavailable(
            "the Ray backend needs the 'ray' package: pip install -e '.[ray]' (or pip install 'ray[default]')"
        ) from None
    return ray


def _ray_task(job: Job, inputs: JobInputs) -> dict[str, Any]:
    summary, timings, res = execute_job(dataclasses.replace(job, inputs=inputs), None)
    return {"summary": summary, "timings": timings, "trace": res.trace, "collisions": res.collisions}


@dataclass(frozen=True)
class RayBackend:
    """Ray tasks, one CPU each; ``address`` None starts a local Ray instance with ``workers`` CPUs."""

    workers: int | None = None
    address: str | None = None
    name: str = "ray"

    def run(self, jobs: Sequence[Job], out_dir: Path, timeout_s: float | None, on_done: OnDone,
            on_failed: OnFailed) -> None:
        from cosim.runner import EpisodeResult, write_result

        ray = import_ray()
        started_here = False
        startup = 0.0
        if not ray.is_initialized():
            t0 = time.perf_counter()
            kwargs: dict[str, Any] = {"address": self.address, "include_dashboard": False,
                                      "logging_level": logging.WARNING}
            if self.address is None and self.workers:
                kwargs["num_cpus"] = self.workers
            ray.init(**kwargs)
            started_here = True
            startup = time.perf_counter() - t0
        try:
            cpus = int(ray.cluster_resources().get("CPU", 1))
            w = self.workers
            cap = max(1, min(w or cpus, cpus) if self.address is None else (w or cpus))
            task = ray.remote(num_cpus=1, max_retries=0)(_ray_task)
            refs: dict[tuple[str, str | None], Any] = {}  # (scenario, policy) -> its contents in the object store

            def inputs_ref(job: Job) -> Any:
                key = (job.scenario, job.policy_path)
                if key not in refs:
                    # contents read here (the driver's disk), or already carried by the job
                    refs[key] = ray.put(job.inputs if job.inputs is not None else job_inputs(job))
                return refs[key]

            pending = deque(jobs)
            inflight: dict[Any, tuple[Job, float]] = {}
            first = True
            while pending or inflight:
                while pending and len(inflight) < cap:
                    j = pending.popleft()
                    inflight[task.remote(dataclasses.replace(j, inputs=None), inputs_ref(j))] = (j, time.perf_counter())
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
                    d = run_dir(out_dir, job)
                    try:
                        write_result(EpisodeResult(out["trace"], out["summary"], out["collisions"]), d)
                    except OSError as exc:
                        raise OutputError(f"writing {d} failed: {exc}") from None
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
