"""The small protocol a batch backend follows: run jobs, report each as done or failed."""

from __future__ import annotations

from collections.abc import Callable, Sequence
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
