"""Results stay where they belong and stay true, through the real command line.

Run folders derived from validated names and a hash (two scenarios of one stem never share one), ``--out``
with ':' end to end, the output folder's lock, ``--resume`` rerunning what changed or is incomplete (and
saying so), deterministic refusals recorded as ``error``, and Ray jobs that carry their inputs.
"""

from __future__ import annotations

import dataclasses
import fcntl
import json
import os
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from cosim.batch import make_jobs, run_batch, run_dir
from cosim.batch.job import job_inputs
from cosim.batch.lock import LOCK_NAME
from cosim.results import load

ROOT = Path(__file__).resolve().parent.parent
NET = ROOT / "tests" / "bad_inputs" / "nets" / "square.net.xml"
QUIET = ("--no-report", "--no-progress", "--workers", "1")


def _cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cosim.cli", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=600, check=False)


def _scenario(path: Path, duration: float = 2.0, extra: str = "") -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f'track = "oval"\nduration_s = {duration}\n[traffic]\ncount = 0\n{extra}')
    return path


def test_two_scenarios_of_one_stem_both_run_and_stay_apart(tmp_path: Path) -> None:
    a = _scenario(tmp_path / "a" / "same.toml", 2.0)
    b = _scenario(tmp_path / "b" / "same.toml", 3.0)
    out = tmp_path / "out"
    res = _cli("batch", str(a), str(b), "--controllers", "tracking", "--out", str(out), "--no-progress",
               "--workers", "1")
    assert res.returncode == 0, res.stderr
    s = pd.read_parquet(out / "summary.parquet")
    assert len(s) == 2 and s["scenario"].nunique() == 2 and s["run_id"].nunique() == 2
    assert sorted(s["duration_s"]) == [2.0, 3.0] and sorted(s["steps"]) == [20, 30]
    assert (out / "report.md").is_file()
    r = load(out)
    for _, row in s.iterrows():
        assert len(r.trace(row["scenario"], "tracking", 0)) == row["steps"]
    assert {d.name for d in (out / "runs").iterdir()} == set(s["run_id"])


def test_out_with_a_colon_works_end_to_end_with_resume(tmp_path: Path) -> None:
    scn = _scenario(tmp_path / "s.toml")
    args = ("batch", str(scn), "--controllers", "tracking", "--out", "exp:1", "--no-progress", "--workers", "1")
    first = _cli(*args, cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    assert (tmp_path / "exp:1" / "report.md").is_file()
    again = _cli(*args, "--resume", cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert "rerunning" not in again.stderr
    assert len(load(tmp_path / "exp:1").summary) == 1


def test_a_second_batch_on_the_same_folder_is_refused_naming_the_holder(tmp_path: Path) -> None:
    scn = _scenario(tmp_path / "s.toml")
    out = tmp_path / "out"
    out.mkdir()
    lock = out / LOCK_NAME
    holder = {"pid": 4242, "host": "elsewhere", "started": "2026-01-01T00:00:00"}
    with open(lock, "w") as f:  # hold the lock as a running batch does
        f.write(json.dumps(holder))
        f.flush()
        fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        res = _cli("batch", str(scn), "--controllers", "tracking", "--out", str(out), *QUIET)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert lines[-1].startswith("cosim: error: ") and "Traceback" not in res.stderr
    assert "another batch" in lines[-1] and "pid 4242 on elsewhere" in lines[-1]
    assert not (out / "runs").exists()
    # the holder is gone now (its flock went with it): a stale label does not block the next batch
    res = _cli("batch", str(scn), "--controllers", "tracking", "--out", str(out), *QUIET)
    assert res.returncode == 0, res.stderr
    assert len(pd.read_parquet(out / "summary.parquet")) == 1


def test_resume_reruns_what_changed_or_is_incomplete_and_says_so(tmp_path: Path) -> None:
    scn = _scenario(tmp_path / "s.toml")
    out = tmp_path / "out"
    base = ("batch", str(scn), "--controllers", "tracking", "--seeds", "0-3", "--out", str(out), *QUIET)
    assert _cli(*base).returncode == 0
    jobs = make_jobs([str(scn)], ["tracking"], [0, 1, 2, 3])
    d = [run_dir(out, j) for j in jobs]
    # damage: a truncated trace, a deleted collision table, another run's summary copied over
    (d[0] / "trace.parquet").write_bytes((d[0] / "trace.parquet").read_bytes()[:200])
    (d[1] / "collisions.parquet").unlink()
    shutil.copy(d[3] / "summary.parquet", d[2] / "summary.parquet")
    kept = (d[3] / "summary.parquet").stat().st_mtime_ns
    res = _cli(*base, "--resume")
    assert res.returncode == 0, res.stderr
    assert "trace.parquet unreadable" in res.stderr and "collisions.parquet missing" in res.stderr
    assert "run_id changed" in res.stderr
    s = pd.read_parquet(out / "summary.parquet")
    assert sorted(s["seed"]) == [0, 1, 2, 3] and (s["status"] == "ok").all()
    assert (d[3] / "summary.parquet").stat().st_mtime_ns == kept  # the intact run was kept
    # another duration: every run is redone, and the summary never mixes the two
    res = _cli(*base, "--resume", "--duration", "1")
    assert res.returncode == 0, res.stderr
    assert "rerunning 4 run(s): duration_s changed" in res.stderr
    s = pd.read_parquet(out / "summary.parquet")
    assert len(s) == 4 and (s["steps"] == 10).all() and (s["duration_s"] == 1.0).all()
    # a changed scenario file is a new run folder; the old ones are named and left out
    _scenario(scn, 2.0, extra="speed_factor = 0.5\n")
    res = _cli(*base, "--resume", "--duration", "1")
    assert res.returncode == 0, res.stderr
    assert "4 run folder(s)" in res.stderr and "belong to other inputs" in res.stderr
    s = pd.read_parquet(out / "summary.parquet")
    assert len(s) == 4 and s["scenario_sha256"].nunique() == 1


def test_identity_is_recorded_with_each_run(tmp_path: Path) -> None:
    scn = _scenario(tmp_path / "s.toml")
    jobs = make_jobs([str(scn)], ["tracking"], [5])
    s = run_batch(jobs, tmp_path / "out", workers=1, progress=False)
    row = s.iloc[0]
    import hashlib

    from cosim import __version__

    assert row["scenario_sha256"] == hashlib.sha256(scn.read_bytes()).hexdigest()
    assert row["duration_s"] == 2.0 and row["seed"] == 5 and row["controller"] == "tracking"
    assert row["cosim_version"] == __version__ and len(row["policy_sha256"]) == 64
    assert row["run_id"] == jobs[0].run_id and row["run_id"].startswith("s-")


def test_a_scenario_changed_mid_batch_is_an_error_run_and_resume_keeps_it(tmp_path: Path) -> None:
    """A deterministic refusal is ``error`` (kept by --resume), not a retryable ``failed``."""
    scn = _scenario(tmp_path / "s.toml")
    jobs = make_jobs([str(scn)], ["tracking"], [0])
    _scenario(scn, 3.0)  # the file changes after the batch validated and hashed it
    out = tmp_path / "out"
    s = run_batch(jobs, out, workers=1, progress=False)
    assert s.loc[0, "status"] == "error" and "changed since the batch started" in s.loc[0, "error"]
    mt = (run_dir(out, jobs[0]) / "summary.parquet").stat().st_mtime_ns
    s = run_batch(jobs, out, workers=1, progress=False, resume=True)
    assert s.loc[0, "status"] == "error"
    assert (run_dir(out, jobs[0]) / "summary.parquet").stat().st_mtime_ns == mt


def test_ray_jobs_carry_their_inputs(tmp_path: Path, ray_batch: Callable[..., pd.DataFrame]) -> None:
    """A Ray worker needs no shared filesystem: the scenario folder (with its user net) is gone when the
    tasks run, and the traces equal a local run's."""
    folder = tmp_path / "user"
    folder.mkdir()
    shutil.copy(NET, folder / "square.net.xml")
    scn = folder / "sq.toml"
    scn.write_text('track = "square.net.xml"\nloop_edges = ["e", "n", "w", "s"]\nduration_s = 2.0\n[ego]\n'
                   'start_s_m = 50.0\n[traffic]\ncount = 3\n')
    jobs = make_jobs([str(scn)], ["tracking"], [0, 1])
    run_batch(jobs, tmp_path / "local", workers=1, progress=False)
    # the driver reads the contents; then the files vanish, as on a worker node without a shared filesystem
    carried = [dataclasses.replace(j, inputs=job_inputs(j)) for j in jobs]
    os.rename(folder, tmp_path / "moved")
    s = ray_batch(carried, tmp_path / "ray", workers=2)
    assert (s["status"] == "ok").all(), s["error"].tolist()
    for j in jobs:
        a = pd.read_parquet(run_dir(tmp_path / "local", j) / "trace.parquet")
        b = pd.read_parquet(run_dir(tmp_path / "ray", j) / "trace.parquet")
        pd.testing.assert_frame_equal(a, b)


def test_the_batch_states_which_runs_break_their_scenarios_bounds(tmp_path: Path) -> None:
    """A scenario's [bounds] are the project's verdict, not only the regression suite's: the batch says which
    runs break them and report.md lists them; runs of controllers the bounds do not name are not judged."""
    scn = _scenario(tmp_path / "bounded.toml", 3.0,
                    "[bounds.sumo]\nmin_distance_m = 1e6\nmax_collisions = 0\n[bounds.tracking]\nmax_collisions = 0\n")
    out = tmp_path / "out"
    res = _cli("batch", str(scn), "--controllers", "sumo,tracking,idm_stanley", "--seeds", "0-1", "--out", str(out),
               "--no-progress", "--workers", "1")
    assert res.returncode == 0, res.stderr  # a verdict, not a failure of the batch
    lines = [ln.strip() for ln in res.stderr.splitlines() if "breaks the bound" in ln]
    assert len(lines) == 2 and all(ln.startswith("bounded: sumo seed ") and "distance_m" in ln for ln in lines), lines
    assert "bounds: 2 broken" in res.stderr
    report = (out / "report.md").read_text()
    assert "## Broken scenario bounds" in report and report.count("breaks the bound 1000000.0") == 2
    ok = _cli("batch", str(_scenario(tmp_path / "kept.toml", 3.0, "[bounds.sumo]\nmax_collisions = 0\n")),
              "--controllers", "sumo", "--seeds", "0", "--out", str(tmp_path / "out2"), *QUIET)
    assert ok.returncode == 0 and "breaks the bound" not in ok.stderr, ok.stderr
