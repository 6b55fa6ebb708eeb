"""The job model of a batch: one (scenario, controller, seed) run, its identity, its folder and its files.

A run's folder is ``out/runs/<run_id>/`` with ``run_id = <name>-<hash>__<controller>__s<seed>``: ``name`` the
scenario's validated name, ``hash`` 8 hex digits of the sha256 of the scenario file's resolved path and
content, so two scenarios (the same stem in two folders, or a file that changed) never share a folder, and
no name can reach outside ``out`` (see :func:`id_part`: a name or controller longer than 60 characters or
with characters other than ``[A-Za-z0-9_.-]`` is cut and carries a digest of its full text, so two
controllers that agree in their first 60 characters never share a folder).

A run's identity (:meth:`Job.identity`: run id, scenario content hash, duration, controller, policy hash,
seed, project version) is written into its ``summary.parquet``; ``--resume`` keeps a finished run only when
its identity matches the job and its files are complete (:func:`kept_run_problem`).

Status of a run: ``ok`` / ``lost`` (the episode ended), ``error`` (deterministic: SUMO or the scenario
refused the run, or the controller's factory failed; rerunning gives the same, so ``--resume`` keeps it),
``invalid`` (the controller returned a NaN or infinite command, or no Command: the run stopped at that step,
``error`` says which and when; kept by ``--resume``, left out of the aggregates, and the batch exits 1),
``failed`` (infrastructure: a worker crash, a timeout, an exception of ours; ``--resume`` tries it again).
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from cosim import __version__, plugins
from cosim.io import sha256_file
from cosim.registry import ControllerSource

IDENTITY_COLUMNS: tuple[str, ...] = (
    "run_id", "scenario_file", "scenario_sha256", "duration_s", "policy_sha256", "cosim_version",
)  # with controller and seed (already summary columns), what a run's result depends on


def slug(text: str, max_len: int = 60) -> str:
    """``text`` with every character but ``[A-Za-z0-9_.-]`` replaced by '_' (no leading '.'): a safe file name."""
    s = re.sub(r"[^A-Za-z0-9_.-]", "_", text)[:max_len].lstrip(".")
    return s or "_"


def id_part(text: str) -> str:
    """``text`` as a part of a run id that no other text shares: itself when it is a safe file name of at
    most 60 characters (the run ids of earlier versions), else its slug cut to 47 characters, '~' and 12 hex
    digits of the sha256 of the full text ('~' never occurs in a name kept as it is)."""
    if slug(text) == text:
        return text
    return f"{slug(text, 47)}~{hashlib.sha256(text.encode()).hexdigest()[:12]}"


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
        return f"{id_part(self.name)}{h}__{id_part(self.controller)}__s{int(self.seed)}"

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


def job_fields() -> list[str]:
    """The Job dataclass's field names (for tests and plugins that build jobs)."""
    return [f.name for f in fields(Job)]
