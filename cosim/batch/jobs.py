"""The former home of the batch's job model; it now lives in four modules, re-exported here for one release:
:mod:`cosim.batch.job` (a run and its identity), :mod:`cosim.batch.plan` (building the jobs),
:mod:`cosim.batch.execute` (one run in a worker) and :mod:`cosim.batch.store` (the run folders)."""

from cosim.batch.execute import (
    InputChanged,
    ResultWriteError,
    deterministic_errors,
    execute_job,
    install_timers,
)
from cosim.batch.job import (
    IDENTITY_COLUMNS,
    Job,
    JobInputs,
    job_fields,
    job_inputs,
    policy_identity,
    scenario_files,
    scenario_identity,
    slug,
)
from cosim.batch.plan import check_policy, dedupe, make_jobs
from cosim.batch.store import (
    RUN_FILES,
    collect_summary,
    error_summary,
    failed_summary,
    kept_run_problem,
    read_parquet,
    remove_partial,
    run_dir,
    write_failed,
)

__all__ = ["IDENTITY_COLUMNS", "RUN_FILES", "InputChanged", "Job", "JobInputs", "ResultWriteError", "check_policy",
           "collect_summary", "dedupe", "deterministic_errors", "error_summary", "execute_job", "failed_summary",
           "install_timers", "job_fields", "job_inputs", "kept_run_problem", "make_jobs", "policy_identity",
           "read_parquet", "remove_partial", "run_dir", "scenario_files", "scenario_identity", "slug",
           "write_failed"]
