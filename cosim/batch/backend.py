"""Where a batch's runs execute: the small protocol a backend follows (run jobs, report each as done or
failed) and the named backends (:data:`BACKENDS`)."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from cosim.batch.job import Job

OnDone = Callable[[Job, dict[str, object], dict[str, float]], None]
"""Called with (job, summary row, timings [s]) once a run's files are written."""
OnFailed = Callable[[Job, str, float], None]
"""Called with (job, reason, wall time [s]) for a run that did not finish (crash, timeout, exception)."""


class BackendUnavailable(RuntimeError):
    """The requested backend cannot be used here (e.g. Ray is not installed)."""


class Backend(Protocol):
    """Where runs execute. ``run`` returns when every job was reported through ``on_done`` or ``on_failed``."""

    @property
    def name(self) -> str: ...

    def run(self, jobs: Sequence[Job], out_dir: Path, timeout_s: float | None, on_done: OnDone,
            on_failed: OnFailed) -> None: ...


@dataclass(frozen=True, slots=True)
class BackendOptions:
    """What a backend is built from: ``workers`` (None: the CPU count, or the Ray cluster's), the Ray
    ``address`` (None: a local instance) and how many runs a local worker serves before it is replaced."""

    workers: int | None = None
    address: str | None = None
    max_tasks_per_child: int | None = None


def _local(o: BackendOptions) -> Backend:
    from cosim.batch.local import LocalBackend

    return LocalBackend(o.workers or os.cpu_count() or 1, o.max_tasks_per_child)


def _ray(o: BackendOptions) -> Backend:
    from cosim.batch.raybackend import RayBackend, import_ray

    import_ray()  # BackendUnavailable without the ray package, before anything runs
    return RayBackend(o.workers, o.address)


BACKENDS: dict[str, Callable[[BackendOptions], Backend]] = {"local": _local, "ray": _ray}
"""Where a batch's runs can execute, by name (``cosim batch --backend NAME``)."""


def make_backend(name: str, options: BackendOptions) -> Backend:
    """The backend ``name`` (see :data:`BACKENDS`); ValueError for an unknown name."""
    if name not in BACKENDS:
        raise ValueError(f"unknown backend {name!r}; known: {', '.join(BACKENDS)}")
    return BACKENDS[name](options)
