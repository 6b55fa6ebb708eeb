"""The job model of a batch: one (scenario, controller, seed) run, its identity, its folder and its files.

A run's folder is ``out/runs/<run_id>/`` with ``run_id = <name>-<hash>__<controller>__s<seed>``: ``name`` the
scenario's validated name, ``hash`` 8 hex digits of the sha256 of the scenario file's resolved path and
content, so two scenarios (the same stem in two folders, or a file that changed) never share a folder, and
no name can reach outside ``out`` (names are ``[A-Za-z0-9_.-]``, see :data:`cosim.scenario.NAME_PATTERN`).

A run's identity (:meth:`Job.identity`: run id, scenario content hash, duration, controller, policy hash,
seed, project version) is written into its ``summary.parquet``; ``--resume`` keeps a finished run only when
its identity matches the job and its files are complete (:func:`kept_run_problem`).

Status of a run: ``ok`` / ``lost`` (the episode ended), ``error`` (deterministic: SUMO or the scenario
refused the run; rerunning gives the same, so ``--resume`` keeps it), ``failed`` (infrastructure: a worker
crash, a timeout, an exception of ours; ``--resume`` tries it again).
"""

from __future__ import annotations

import dataclasses
import hashlib
import re
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import pandas as pd

from cosim import __version__, plugins
from cosim.io import sha256_file
from cosim.metrics import SUMMARY_COLUMNS
from cosim.registry import ControllerSource, controller_source
from cosim.runner import OutputError

IDENTITY_COLUMNS: tuple[str, ...] = (
    "run_id", "scenario_file", "scenario_sha256", "duration_s", "policy_sha256", "cosim_version",
)  # with controller and seed (already summary columns), what a run's result depends on
RUN_FILES = ("trace.parquet", "collisions.parquet", "summary.parquet")


def slug(text: str, max_len: int = 60) -> str:
    """``text`` with every character but ``[A-Za-z0-9_.-]`` replaced by '_' (no leading '.'): a safe file name."""
    s = re.sub(r"[^A-Za-z0-9_.-]", "_", text)[:max_len].lstrip(".")
    return s or "_"


@dataclass(frozen=True)
class JobInputs:
    """The contents a run reads (so a worker on another machine needs no shared filesystem).

    ``net`` is (file name, bytes) of a user net (None for a bundled track, which every install has);
    ``policy`` the checkpoint's bytes (None for the shipped policy), ``policy_sidecar`` its numpy sidecar's
    (:mod:`agents.inference`; None without one), so that the worker drives without importing torch.
    """

    scenario_name: str
    scenario_text: bytes
    net: tuple[str, bytes] | None = None
    policy: bytes | None = None
    policy_sidecar: bytes | None = None


@dataclass(frozen=True)
class Job:
    """One run of a batch. ``scenario`` says how to load it (a bundled name or a path).

    The identity fields (``name``, ``scenario_sha256``, ``run_hash``, ``duration_s``, ``policy_sha256``) are
    filled from the files when the job is created (:func:`make_jobs`, or ``Job(...)`` directly).
    """

    scenario: str
    controller: str
    seed: int
    duration_s: float | None = None
    policy_path: str | None = None
    name: str = ""
    fault: str | None = None  # fault-injection hook, one of cosim.batch.faults.FAULTS
    scenario_sha256: str = ""  # of the scenario file and its user net (what the run reads)
    run_hash: str = ""  # of the scenario's resolved path and content (the run id's hash)
    scenario_file: str = ""
    policy_sha256: str = ""
    controller_source: ControllerSource | None = None  # imported by the worker so `controller` resolves there
    inputs: JobInputs | None = field(default=None, compare=False, repr=False)  # for workers without our disk

    def __post_init__(self) -> None:
        if not self.scenario_sha256:
            try:
                ident = scenario_identity(self.scenario)
            except Exception:  # noqa: BLE001 - a job of a missing scenario still has a run id; the run fails
                ident = {"name": self.name or slug(Path(self.scenario).stem), "scenario_sha256": "",
                         "run_hash": "", "scenario_file": self.scenario, "duration_s": None}
            for k in ("name", "scenario_sha256", "run_hash", "scenario_file"):
                if not getattr(self, k):
                    object.__setattr__(self, k, ident[k])
            if self.duration_s is None and ident["duration_s"] is not None:
                object.__setattr__(self, "duration_s", float(ident["duration_s"]))
        if not self.policy_sha256:
            object.__setattr__(self, "policy_sha256", policy_identity(self.policy_path))

    @property
    def scenario_name(self) -> str:
        return self.name

    @property
    def run_id(self) -> str:
        h = f"-{self.run_hash[:8]}" if self.run_hash and not self.name.endswith(self.run_hash[:8]) else ""
        return f"{slug(self.name)}{h}__{slug(self.controller)}__s{int(self.seed)}"

    def identity(self) -> dict[str, object]:
        """What the run's result depends on, as written into its summary row."""
        return {
            "run_id": self.run_id, "scenario_file": self.scenario_file, "scenario_sha256": self.scenario_sha256,
            "duration_s": float(self.duration_s) if self.duration_s is not None else float("nan"),
            "policy_sha256": self.policy_sha256, "cosim_version": __version__,
            "controller": self.controller, "seed": int(self.seed),
        }


def scenario_files(scenario: str) -> tuple[Path, Path | None]:
    """(resolved scenario file, resolved user net or None) of a scenario name or path."""
    from cosim.scenario import load_scenario, resolve_scenario_path
    from cosim.variation import split_variant

    path = resolve_scenario_path(split_variant(scenario)[0]).resolve()
    scn = load_scenario(path)
    net = Path(scn.track) if isinstance(scn.track, str) and scn.track.endswith(".net.xml") else None
    return path, net


def scenario_identity(scenario: str) -> dict[str, Any]:
    """name, content hash, run hash (path + content), file and duration of a scenario."""
    from cosim.scenario import load_scenario
    from cosim.variation import VARIANT_SEP, split_variant

    path, net = scenario_files(scenario)
    scn = load_scenario(scenario)
    variant = str(scenario).rpartition(VARIANT_SEP)[2] if split_variant(scenario)[1] else ""
    content = hashlib.sha256(path.read_bytes())
    if net is not None:
        content.update(b"\0net\0" + net.read_bytes())
    digest = content.hexdigest()
    run_hash = hashlib.sha256(f"{path}\0{variant}\0{digest}".encode()).hexdigest()
    return {"name": scn.name, "scenario_sha256": digest, "run_hash": run_hash, "scenario_file": str(path),
            "duration_s": scn.duration_s}


def policy_identity(policy_path: str | None) -> str:
    """sha256 of the checkpoint a run may read (the plugins' default policy when none is given); '' if
    unreadable or none."""
    files = plugins.policy_files()
    p = Path(policy_path) if policy_path else files.default if files is not None else None
    try:
        return sha256_file(p) if p is not None else ""
    except OSError:
        return ""


def job_inputs(job: Job) -> JobInputs:
    """The contents ``job`` reads, for a worker that cannot rely on this machine's paths."""
    path, net = scenario_files(job.scenario)
    files = plugins.policy_files()
    sides = files.companions(Path(job.policy_path)) if job.policy_path and files is not None else []
    side = next((p for p in sides if p.is_file()), None)
    return JobInputs(
        job.name, path.read_bytes(), (net.name, net.read_bytes()) if net is not None else None,
        Path(job.policy_path).read_bytes() if job.policy_path else None,
        side.read_bytes() if side is not None else None,
    )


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

    Raises ScenarioError/TrackError for a bad scenario, SuiteError for an unknown controller and
    CheckpointError for a policy the controllers cannot load.
    """
    from cosim.scenario import load_scenario
    from cosim.suites import check_controllers
    from cosim.tracks import load_track

    scenarios, controllers, seeds = list(scenarios), list(controllers), list(seeds)
    idents: dict[str, dict[str, Any]] = {}
    if validate:
        check_controllers(controllers, source="--controllers")
        for s in scenarios:
            scn = load_scenario(s)
            load_track(scn.track, scn.loop_edges)  # builds the net once here, not in every worker at once
        if scenarios:
            check_policy(scenarios[0], controllers, policy_path)
    for s in dict.fromkeys(scenarios):
        try:
            idents[s] = scenario_identity(s)
        except Exception:  # noqa: BLE001 - without validation a broken scenario becomes a failed run
            if validate:
                raise
    pol = policy_identity(policy_path)
    sources = {c: controller_source(c) for c in controllers}  # controllers registered outside the package
    jobs: list[Job] = []
    for s in scenarios:
        ident = idents.get(s)
        extra: dict[str, Any] = {}
        if ident is not None:
            extra = {k: ident[k] for k in ("name", "scenario_sha256", "run_hash", "scenario_file")}
        dur = duration_s if duration_s is not None else (ident or {}).get("duration_s")
        for c in controllers:
            for seed in seeds:
                jobs.append(Job(s, c, int(seed), dur, policy_path, policy_sha256=pol,
                                controller_source=sources[c], **extra))
    return dedupe(jobs)


def check_policy(scenario: str, controllers: Sequence[str], policy_path: str | None) -> None:
    """Build each controller once with the batch's policy: a checkpoint they cannot use fails here, not per run."""
    from cosim.registry import make_controller
    from cosim.runner import controller_context
    from cosim.scenario import load_scenario

    if policy_path is None:
        return
    ctx = controller_context(load_scenario(scenario), policy_path)
    for c in controllers:
        make_controller(c, ctx)


def dedupe(jobs: Iterable[Job]) -> list[Job]:
    """One job per run id, and one scenario per name: two different scenario files of the same name (the
    same stem in two folders) get their hash appended to the name (``same-1a2b3c4d``), so the summary,
    the aggregates and the report keep them apart."""
    seen: dict[str, Job] = {}
    for j in jobs:
        seen.setdefault(j.run_id, j)
    out = list(seen.values())
    hashes: dict[str, set[str]] = {}
    for j in out:
        hashes.setdefault(j.name, set()).add(j.run_hash)
    return [dataclasses.replace(j, name=f"{j.name}-{j.run_hash[:8]}") if len(hashes[j.name]) > 1 and j.run_hash
            else j for j in out]


# ----------------------------------------------------------------------------------------------- a run


class ResultWriteError(OSError):
    """Raised in a worker when writing a finished run's result fails (reported apart from run failures)."""


def deterministic_errors() -> tuple[type[BaseException], ...]:
    """Exceptions that mean the run itself is refused (rerunning gives the same): recorded as ``error``."""
    from cosim.control import CheckpointError
    from cosim.scenario import ScenarioError
    from cosim.session import SumoError
    from cosim.tracks import TrackError

    types: list[type[BaseException]] = [ScenarioError, TrackError, CheckpointError, SumoError]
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
    from cosim.runner import EpisodeResult, run_episode, write_result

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
            res = EpisodeResult(pd.DataFrame(), summary, pd.DataFrame(
                columns=["partner", "time_s", "steps", "rel_speed_mps", "sumo_confirmed"]))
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


# ----------------------------------------------------------------------------------------------- run files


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
    """Read a Parquet file by an open handle: a folder name with ':' (``exp:1``) is a path, not a URL."""
    with open(path, "rb") as f:
        return pd.read_parquet(f, columns=columns)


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

    The frame is built once from the rows (each without its missing values): column by column the dtypes
    of concatenating one frame per row, which took about 5 ms a run (tested against it).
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


def job_fields() -> list[str]:
    """The Job dataclass's field names (for tests and plugins that build jobs)."""
    return [f.name for f in fields(Job)]
