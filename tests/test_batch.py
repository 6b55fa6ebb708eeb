"""Batch runs on real SUMO: one row per run, crash/hang isolation, kill-and-resume, Ray = local, suites, report."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cosim.batch import Job, make_jobs, run_batch, run_dir
from cosim.metrics import SUMMARY_COLUMNS
from cosim.results import aggregate, load
from cosim.suites import SUITE_DIR, SuiteError, load_suite, parse_seeds

SCN = "oval_traffic30"
DUR = 20.0


def _normal_jobs() -> list[Job]:
    return make_jobs([SCN], ["tracking", "sumo"], [0, 1], duration_s=DUR)


@pytest.fixture(scope="module")
def batch(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, pd.DataFrame, list[Job]]:
    """4 normal runs + a worker that SIGKILLs itself, one that segfaults, one that hangs, one that raises."""
    out = tmp_path_factory.mktemp("batch")
    base = Job(SCN, "tracking", 0, DUR, name=SCN)
    faulty = [
        Job(SCN, "tracking", 7, DUR, name=SCN, fault="kill"),
        Job(SCN, "tracking", 8, DUR, name=SCN, fault="hang"),
        Job(SCN, "tracking", 9, DUR, name=SCN, fault="segfault"),
        Job(SCN, "sumo", 9, DUR, name=SCN, fault="raise"),
    ]
    jobs = [base, *faulty[:2], *_normal_jobs()[1:], *faulty[2:]]
    summary = run_batch(jobs, out, workers=2, timeout_s=8.0, progress=False)
    return out, summary, jobs


def test_batch_gives_one_row_per_run_equal_to_a_direct_run(batch: tuple[Path, pd.DataFrame, list[Job]]) -> None:
    from cosim.runner import run_episode

    out, summary, jobs = batch
    assert len(summary) == len(jobs) == 8
    assert not summary.duplicated(["scenario", "controller", "seed"]).any()
    assert set(SUMMARY_COLUMNS) <= set(summary.columns)
    disk = pd.read_parquet(out / "summary.parquet")
    pd.testing.assert_frame_equal(disk, summary)
    # the summary was built from the rows the workers sent: reading every run's file back gives the same
    from cosim.batch import collect_summary

    pd.testing.assert_frame_equal(collect_summary(out, jobs), summary)
    ok = summary[summary["seed"].isin([0, 1])]
    assert len(ok) == 4 and (ok["status"] == "ok").all(), ok[["controller", "seed", "status", "error"]]
    for j in _normal_jobs():
        assert (run_dir(out, j) / "trace.parquet").is_file()
    direct = run_episode(SCN, "tracking", 1, duration_s=DUR).summary
    row = summary[(summary["controller"] == "tracking") & (summary["seed"] == 1)].iloc[0]
    for col in ("collisions", "offroad_events", "steps", "lat_dev_mean_m", "lat_dev_max_m", "min_gap_m",
                "distance_m"):
        assert row[col] == direct[col], col
    trace = pd.read_parquet(run_dir(out, Job(SCN, "tracking", 1, DUR, name=SCN)) / "trace.parquet")
    assert len(trace) == direct["steps"]


def _one_frame_per_row(rows: list[pd.DataFrame]) -> pd.DataFrame:
    """How the batch summary was built before (one frame per run, concatenated): the reference."""
    from cosim.batch.job import IDENTITY_COLUMNS

    cols0 = [*SUMMARY_COLUMNS, *IDENTITY_COLUMNS]
    df = pd.concat([f.dropna(axis=1, how="all") for f in rows], ignore_index=True)
    cols = [c for c in cols0 if c in df.columns] + [c for c in df.columns if c not in cols0]
    return df.reindex(columns=list(dict.fromkeys([*cols0, *cols]))).reset_index(drop=True)


def test_summary_is_the_concatenation_of_the_runs_rows(batch: tuple[Path, pd.DataFrame, list[Job]]) -> None:
    """The summary (built at once from the rows) is the frame of concatenating one frame per run (ok, error
    and failed runs), also with columns that only some runs have, of every kind."""
    from cosim.batch import collect_summary

    out, summary, jobs = batch
    frames = [pd.read_parquet(run_dir(out, j) / "summary.parquet") for j in jobs]
    pd.testing.assert_frame_equal(summary, _one_frame_per_row(frames), check_exact=True)
    rows = {j.run_id: f.iloc[0].to_dict() for j, f in zip(jobs, frames, strict=True)}
    extra = [{"x_int": 3}, {"x_bool": True, "x_str": "a"}, {"x_int": 4, "x_float": 0.5}, {"x_none": None},
             {"x_str": None, "x_bool": False}, {}, {"x_int": 5, "x_str": "b"}, {"x_float": float("nan")}]
    for row, more in zip(rows.values(), extra, strict=True):
        row.update(more)
    reference = _one_frame_per_row([pd.DataFrame([r]) for r in rows.values()])
    pd.testing.assert_frame_equal(collect_summary(out, jobs, rows), reference, check_exact=True)
    assert reference["x_int"].dtype == "float64" and reference["x_bool"].dtype == object  # the cases are real


def test_crashing_hanging_and_raising_runs_are_failed_and_the_others_finish(
    batch: tuple[Path, pd.DataFrame, list[Job]],
) -> None:
    out, summary, _ = batch
    by = {(r.controller, r.seed): r for r in summary.itertuples()}
    reasons = {
        ("tracking", 7): "SIGKILL", ("tracking", 8): "timed out after 8 s",
        ("tracking", 9): "SIGSEGV", ("sumo", 9): "RuntimeError: injected fault",
    }
    for key, text in reasons.items():
        r = by[key]
        assert r.status == "failed", key
        assert text in r.error, (key, r.error)
        assert np.isnan(r.lat_dev_mean_m)
        assert not (run_dir(out, Job(SCN, key[0], key[1])) / "trace.parquet").exists()
    agg = aggregate(summary)
    tr = agg[agg["controller"] == "tracking"].iloc[0]
    assert tr["runs"] == 5 and tr["failed_runs"] == 3 and tr["seeds"] == 5


def test_fault_hook_from_the_environment_and_results_loader(
    batch: tuple[Path, pd.DataFrame, list[Job]], monkeypatch: pytest.MonkeyPatch,
) -> None:
    from cosim.batch import job_fault

    monkeypatch.setenv("COSIM_BATCH_FAULT", "*__sumo__s3=kill; oval*__tracking__s4=hang")
    assert job_fault(Job(SCN, "sumo", 3)) == "kill"
    assert job_fault(Job(SCN, "tracking", 4)) == "hang"
    assert job_fault(Job(SCN, "tracking", 3)) is None
    out, summary, _ = batch
    res = load(out)
    assert len(res.summary) == len(summary)
    tr = res.trace(SCN, "sumo", 0)
    assert {"time", "x", "y", "e", "collision"} <= set(tr.columns)
    with pytest.raises(FileNotFoundError):
        res.trace(SCN, "tracking", 7)  # a failed run has no trace
    row = res.by_scenario[res.by_scenario["controller"] == "sumo"].iloc[0]
    assert row["runs"] == 3 and row["failed_runs"] == 1
    assert np.isfinite(row["lat_dev_mean_m_mean"]) and np.isfinite(row["lat_dev_mean_m_ci95"])
    assert "collisions_per_run_mean" in res.by_scenario and "collisions_per_run_ci95" in res.by_scenario


def test_report_writes_markdown_and_plots(batch: tuple[Path, pd.DataFrame, list[Job]]) -> None:
    out, _, _ = batch
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "report", str(out)], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    md = (out / "report.md").read_text()
    assert f"## {SCN}" in md and "plots/comparison.png" in md and "Failed runs" in md
    for png in ("comparison.png", f"traj_{SCN}.png"):
        p = out / "plots" / png
        assert p.is_file() and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "by_scenario.csv").is_file()
    assert len(pd.read_csv(out / "by_scenario.csv")) == 2


def test_report_plots_the_fusion_decomposition(tmp_path: Path) -> None:
    from analysis.report import write_report

    run_batch(make_jobs([SCN], ["fusion"], [0], duration_s=10.0), tmp_path, workers=1, progress=False)
    write_report(tmp_path)
    assert (tmp_path / "plots" / f"fusion_{SCN}.png").is_file()


def _summary_mtimes(out: Path) -> dict[str, tuple[int, int]]:
    res = {}
    for d in (out / "runs").iterdir():
        if (d / "summary.parquet").is_file():
            res[d.name] = ((d / "summary.parquet").stat().st_mtime_ns, (d / "trace.parquet").stat().st_mtime_ns)
    return res


N_KILLED = 12  # runs of the killed batch: enough that it cannot finish before the test sees two and kills it


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_killed_batch_resumes_without_rerunning_or_losing_runs(tmp_path: Path, sig: signal.Signals) -> None:
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "cosim.cli", "batch", SCN, "--controllers", "tracking", "--seeds", f"0-{N_KILLED - 1}",
           "--duration", "60", "--workers", "2", "--out", str(out), "--no-report", "--no-progress"]
    # as from a terminal: SIGINT not ignored, even when this test runs in the background (`cmd &` in a
    # non-interactive shell ignores SIGINT, and an ignored signal stays ignored across exec)
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    finally:
        signal.signal(signal.SIGINT, old)
    deadline = time.monotonic() + 90
    try:
        while time.monotonic() < deadline:
            if len(list(out.glob("runs/*/summary.parquet"))) >= 2:
                break
            time.sleep(0.05)
        else:
            pytest.fail("no runs finished in time")
    finally:
        os.killpg(proc.pid, sig)
        _, err = proc.communicate(timeout=30)
    time.sleep(0.5)
    before = _summary_mtimes(out)
    assert 2 <= len(before) < N_KILLED, (f"exit {proc.returncode}, SIGINT in this process: "
                                         f"{signal.getsignal(signal.SIGINT)}, stderr: {err.decode()[-2000:]}")
    done = subprocess.run([*cmd, "--resume"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    after = _summary_mtimes(out)
    assert len(after) == N_KILLED
    for name, mt in before.items():
        assert after[name] == mt, f"{name} was rerun"
    summary = pd.read_parquet(out / "summary.parquet")
    assert len(summary) == N_KILLED and sorted(summary["seed"]) == list(range(N_KILLED))
    assert (summary["status"] == "ok").all()
    rerun = set(pd.read_csv(out / "timings.csv")["run_id"])
    assert rerun == {Job(SCN, "tracking", s).run_id for s in range(N_KILLED)} - set(before)


def test_ray_backend_gives_the_local_summary(batch: tuple[Path, pd.DataFrame, list[Job]], tmp_path: Path,
                                              ray_batch: Callable[..., pd.DataFrame]) -> None:
    _, local, _ = batch
    jobs = [*_normal_jobs(), Job(SCN, "tracking", 7, DUR, name=SCN, fault="kill")]
    ray_summary = ray_batch(jobs, tmp_path, workers=2, timeout_s=60)
    assert len(ray_summary) == 5
    failed = ray_summary[ray_summary["seed"] == 7].iloc[0]
    assert failed["status"] == "failed" and failed["error"], failed["error"]
    key = ["scenario", "controller", "seed"]
    a = ray_summary[ray_summary["seed"].isin([0, 1])].sort_values(key).reset_index(drop=True)
    b = local[local["seed"].isin([0, 1])].sort_values(key).reset_index(drop=True)
    cols = [c for c in a.columns if c != "wall_time_s"]
    pd.testing.assert_frame_equal(a[cols], b[cols], check_dtype=False)
    assert (run_dir(tmp_path, Job(SCN, "sumo", 1)) / "trace.parquet").is_file()


# ----------------------------------------------------------------------------------------------- suites


def test_parse_seeds() -> None:
    assert parse_seeds("0-19") == list(range(20))
    assert parse_seeds("0,3,5-7") == [0, 3, 5, 6, 7]
    assert parse_seeds([4, 2, 4]) == [4, 2]
    assert parse_seeds(3) == [3]
    for bad in ("", "a", "5-2", "1,,2", "-3", True, [1, "x"], [1.5]):
        with pytest.raises(SuiteError):
            parse_seeds(bad)  # type: ignore[arg-type]


def test_bundled_suites() -> None:
    smoke = load_suite("smoke")
    assert smoke.scenarios == ("oval_traffic30",) and smoke.controllers == ("tracking", "sumo")
    assert smoke.seeds == (0, 1) and smoke.duration_s == 30.0 and smoke.n_runs == 4
    paper = load_suite(SUITE_DIR / "paper_nominal.toml", check_names=False)  # the fixed Figure 5 scenes
    assert paper.scenarios == ("paper_a_empty_curve", "paper_b_far_opponent", "paper_c_close_opponent",
                               "paper_d_curve_two_opponents")
    varied = load_suite(SUITE_DIR / "paper.toml", check_names=False)  # the same scenes with ranges
    assert varied.scenarios == tuple(f"{s}_varied" for s in paper.scenarios)
    assert paper.controllers == ("fusion", "ddpg", "apf_tracking", "tracking", "sumo")
    assert paper.seeds == tuple(range(10))


@pytest.mark.parametrize(
    ("text", "field", "reason"),
    [
        ('scenarios = ["oval_empty"]\ncontrollers = ["tracking"]\nseeds = "0-1"\nworkers = 3\n', "workers",
         "unknown key"),
        ('scenarios = "oval_empty"\ncontrollers = ["tracking"]\nseeds = "0-1"\n', "scenarios", "list"),
        ('scenarios = ["oval_empty"]\ncontrollers = ["tracking"]\nseeds = "zero"\n', "seeds", "not a seed"),
        ('scenarios = ["oval_empty"]\ncontrollers = ["tracking"]\n', "seeds", "missing"),
        ('scenarios = ["no_such_scn"]\ncontrollers = ["tracking"]\nseeds = 0\n', "scenarios[0]",
         "unknown scenario"),
        ('scenarios = ["oval_empty"]\ncontrollers = ["tracking", "nope"]\nseeds = 0\n', "controllers[1]",
         "unknown controller"),
        ('scenarios = ["oval_empty"]\ncontrollers = ["tracking"]\nseeds = 0\nduration_s = -1\n', "duration_s",
         "positive"),
        ('scenarios = ["oval_empty"\n', "(syntax)", "broken TOML"),
    ],
)
def test_suite_errors_name_file_field_and_reason(tmp_path: Path, text: str, field: str, reason: str) -> None:
    p = tmp_path / "mine.toml"
    p.write_text(text)
    with pytest.raises(SuiteError) as info:
        load_suite(p)
    err = info.value
    assert isinstance(err, ValueError)
    assert err.file == str(p) and err.field == field and reason in err.reason, str(err)
    assert "\n" not in str(err) and str(err).startswith(f"{p}: {field}: ")


def test_small_suite_of_our_own_and_cli_errors(tmp_path: Path) -> None:
    from cosim.batch import resolve_targets

    p = tmp_path / "mine.toml"
    p.write_text('scenarios = ["oval_empty", "narrow_empty"]\ncontrollers = ["tracking"]\nseeds = "2-3"\n'
                 "duration_s = 5\n")
    jobs, name = resolve_targets([str(p)], None, None, None)
    assert name == "mine" and [(j.name, j.controller, j.seed) for j in jobs] == [
        ("oval_empty", "tracking", 2), ("oval_empty", "tracking", 3), ("narrow_empty", "tracking", 2),
        ("narrow_empty", "tracking", 3)]
    assert all(j.run_id == f"{j.name}-{j.run_hash[:8]}__tracking__s{j.seed}" for j in jobs)
    assert all(j.duration_s == 5.0 for j in jobs)
    jobs, _ = resolve_targets([str(p), "oval_traffic30"], "sumo", "1", 7.0)
    assert jobs[-1].run_id.startswith("oval_traffic30-") and jobs[-1].run_id.endswith("__sumo__s1")
    assert len(jobs) == 3
    for args in (["nosuch_thing", "--controllers", "tracking"], ["smoke", "--seeds", "3-1"],
                 ["smoke", "--controllers", "tracking,bogus"], ["oval_empty"]):
        proc = subprocess.run([sys.executable, "-m", "cosim.cli", "batch", *args, "--out", str(tmp_path / "x")],
                              capture_output=True, text=True, timeout=60)
        assert proc.returncode == 2, (args, proc.stderr)
        assert proc.stderr.startswith("cosim: error: ") and len(proc.stderr.strip().splitlines()) == 1, proc.stderr


def test_kept_workers_serve_several_batches_with_the_results_of_fresh_ones(tmp_path: Path) -> None:
    """Within ``kept_workers()`` the second batch (another folder) reuses the first one's processes, and every
    run's summary and trace equal those of a batch with fresh workers."""
    from cosim.batch.local import kept_workers

    a = make_jobs([SCN], ["tracking"], [0, 1], duration_s=8.0)
    b = make_jobs([SCN], ["fusion", "tracking"], [2], duration_s=8.0)
    with kept_workers() as kept:
        ka = run_batch(a, tmp_path / "ka", workers=2, progress=False)
        kb = run_batch(b, tmp_path / "kb", workers=2, progress=False)
        assert kept.started == 2 and len(kept.idle) == 2  # started once, idle between batches
        pids = {w.proc.pid for w in kept.idle}
    assert all(pid not in {p.pid for p in __import__("multiprocessing").active_children()} for pid in pids)
    fa = run_batch(a, tmp_path / "fa", workers=2, progress=False)
    fb = run_batch(b, tmp_path / "fb", workers=2, progress=False)
    drop = ["wall_time_s"]
    for kept_s, fresh_s, jobs, kd, fd in ((ka, fa, a, "ka", "fa"), (kb, fb, b, "kb", "fb")):
        pd.testing.assert_frame_equal(kept_s.drop(columns=drop), fresh_s.drop(columns=drop))
        for j in jobs:
            pd.testing.assert_frame_equal(pd.read_parquet(run_dir(tmp_path / kd, j) / "trace.parquet"),
                                          pd.read_parquet(run_dir(tmp_path / fd, j) / "trace.parquet"))
