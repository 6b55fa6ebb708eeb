"""Planning a batch: every (scenario, controller, seed) as a :class:`~cosim.batch.job.Job`, validated before
anything runs, one job per run id."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence
from typing import Any

from cosim.batch.job import Job, policy_identity, scenario_identity
from cosim.registry import controller_source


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
    from cosim.suites import check_controllers, check_run_count
    from cosim.tracks import load_track

    scenarios, controllers, seeds = list(scenarios), list(controllers), list(seeds)
    check_run_count(len(scenarios) * len(controllers) * len(seeds), source="(batch)", field="runs")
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
