"""One run of a batch in a worker: its inputs loaded (from this disk or from the job's shipped contents), the
episode driven, its files written; the errors that mean the run itself is refused."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pandas as pd

from cosim.batch.job import Job, scenario_identity
from cosim.batch.store import error_summary, run_dir


class ResultWriteError(OSError):
    """Raised in a worker when writing a finished run's result fails (reported apart from run failures)."""


def deterministic_errors() -> tuple[type[BaseException], ...]:
    """Exceptions that mean the run itself is refused (rerunning gives the same): recorded as ``error``."""
    from cosim.control import CheckpointError
    from cosim.registry import ControllerError
    from cosim.scenario import ScenarioError
    from cosim.session import SumoError
    from cosim.tracks import TrackError

    types: list[type[BaseException]] = [ScenarioError, TrackError, CheckpointError, SumoError, ControllerError]
    try:
        import libsumo

        types.append(libsumo.TraCIException)
    except ImportError:  # pragma: no cover - libsumo is a dependency
        pass
    return tuple(types)


class InputChanged(ValueError):
    """A scenario file changed between the batch's start and the run."""


_TIMES: dict[str, float] = {}


_TIMERS_INSTALLED = False


def install_timers() -> None:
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


def _load_inputs(job: Job, workdir: Path) -> tuple[Any, str | None]:
    """The job's scenario (and policy path), from its carried contents or from its paths."""
    from cosim.scenario import load_scenario

    if job.controller_source is not None:
        job.controller_source.load()
    if job.inputs is None:
        scn = load_scenario(job.scenario, seed=job.seed)  # the run seed samples the distributions
        if job.scenario_sha256:
            now = scenario_identity(job.scenario)["scenario_sha256"]
            if now != job.scenario_sha256:
                raise InputChanged(f"{job.scenario_file}: (file): changed since the batch started; rerun it")
        return scn, job.policy_path
    inp = job.inputs
    src = workdir / "scenario.toml"
    src.write_bytes(inp.scenario_text)
    track_dir = workdir / "net"
    if inp.net is not None:
        track_dir.mkdir(exist_ok=True)
        (track_dir / inp.net[0]).write_bytes(inp.net[1])
    from cosim.variation import VARIANT_SEP, split_variant

    ref = str(src) + (VARIANT_SEP + job.scenario.rpartition(VARIANT_SEP)[2] if split_variant(job.scenario)[1] else "")
    scn = load_scenario(ref, seed=job.seed)
    overrides: dict[str, object] = {"name": inp.scenario_name, "source": job.scenario_file}
    if inp.net is not None:
        overrides["track"] = str(track_dir / inp.net[0])
    policy = None
    if inp.policy is not None:
        policy = str(workdir / ("policy.npz" if str(job.policy_path).endswith(".npz") else "policy.pt"))
        Path(policy).write_bytes(inp.policy)
        if inp.policy_sidecar is not None:  # used only if its hash matches the checkpoint's bytes
            (workdir / "policy.npz").write_bytes(inp.policy_sidecar)
    return scn.with_overrides(**overrides), policy


def execute_job(job: Job, out_dir: Path | str | None) -> tuple[dict[str, object], dict[str, float], Any]:
    """Run one job in this process: (summary, timings, result). Writes the result when ``out_dir`` is given.

    The summary row carries the job's identity columns. A deterministic refusal (see
    :func:`deterministic_errors`) is returned as an ``error`` run, not raised.
    """
    import tempfile

    from cosim.batch.faults import fault_for, inject
    from cosim.runner import EpisodeResult, collisions_frame, run_episode, write_result

    install_timers()
    _TIMES.clear()
    fault = fault_for(job.run_id, job.fault)
    if fault:
        inject(fault)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="cosim-job-") as tmp:
        try:
            scn, policy = _load_inputs(job, Path(tmp))
            t1 = time.perf_counter()
            res = run_episode(scn, job.controller, job.seed, duration_s=job.duration_s, policy_path=policy)
        except (*deterministic_errors(), InputChanged) as exc:  # type: ignore[misc]
            t1 = time.perf_counter()
            summary = error_summary(job, " ".join(f"{type(exc).__name__}: {exc}".split()), t1 - t0)
            res = EpisodeResult(pd.DataFrame(), summary, collisions_frame([]))
    res.summary.update(scenario=job.name, **job.identity())
    t2 = time.perf_counter()
    if out_dir is not None:
        try:
            write_result(res, run_dir(out_dir, job))
        except OSError as exc:
            raise ResultWriteError(exc.errno, f"writing {run_dir(out_dir, job)} failed: {exc}") from None
    t3 = time.perf_counter()
    start, close = _TIMES.get("sumo_start_s", 0.0), _TIMES.get("sumo_close_s", 0.0)
    timings = {
        "load_s": t1 - t0, "episode_s": t2 - t1, "sumo_start_s": start, "sumo_close_s": close,
        "stepping_s": (t2 - t1) - start - close, "write_s": t3 - t2, "job_s": t3 - t0,
    }
    return res.summary, timings, res
