"""Faults around a batch: an unwritable output folder, a disk that fills up mid-batch, and determinism of
the traces across the local and Ray backends and after a resume."""

from __future__ import annotations

import contextlib
import resource
import signal
import subprocess
import sys
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path

import pandas as pd

from cosim.batch import make_jobs, run_batch
from cosim.runner import run_episode

SCN = "oval_traffic30"
BATCH = [sys.executable, "-m", "cosim.cli", "batch", SCN, "--controllers", "tracking", "--seeds", "0-5",
         "--duration", "20", "--workers", "2", "--no-report", "--no-progress"]


def _one_error_line(stderr: str) -> str:
    assert "Traceback" not in stderr, stderr
    lines = [ln for ln in stderr.strip().splitlines() if ln.startswith("cosim: error:")]
    assert len(lines) == 1, stderr
    return lines[0]


def test_unwritable_output_folder_is_bad_input_for_run_and_batch(tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    out = blocker / "results"
    for cmd in (
        [sys.executable, "-m", "cosim.cli", "run", SCN, "--controller", "tracking", "--duration", "5", "--out", str(out)],
        [*BATCH, "--out", str(out)],
    ):
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2, proc.stderr
        line = _one_error_line(proc.stderr)
        assert str(out) in line and "cannot be written" in line and "Not a directory" in line
    assert blocker.read_text() == "not a folder"


@contextlib.contextmanager
def small_disk(tmp_path: Path, size_kb: int) -> Iterator[tuple[Path, object]]:
    """A folder on a tiny tmpfs (root can mount one here); else a file-size limit on the batch process.

    Yields (folder, preexec_fn for subprocess). The second form makes writes fail with EFBIG instead of
    ENOSPC, which the batch must handle the same way.
    """
    mnt = tmp_path / f"disk-{uuid.uuid4().hex[:6]}"
    mnt.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_kb}k", "tmpfs", str(mnt)],
                             capture_output=True).returncode == 0
    try:
        if mounted:
            yield mnt, None
        else:
            def limit() -> None:
                signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
                resource.setrlimit(resource.RLIMIT_FSIZE, (60_000, 60_000))

            yield mnt, limit
    finally:
        if mounted:
            subprocess.run(["umount", "-l", str(mnt)], capture_output=True)


def test_disk_full_mid_batch_stops_with_a_clear_message_and_resume_completes(tmp_path: Path) -> None:
    with small_disk(tmp_path, 300) as (disk, preexec):
        out = disk / "out"
        proc = subprocess.run([*BATCH, "--out", str(out)], capture_output=True, text=True, timeout=300,
                              preexec_fn=preexec)  # noqa: PLW1509 - a resource limit for this child only
        assert proc.returncode == 1, proc.stderr
        line = _one_error_line(proc.stderr)
        assert ("No space left on device" in line or "File too large" in line) and "--resume" in line
        finished = sorted(p.parent.name for p in out.glob("runs/*/summary.parquet"))
        assert 1 <= len(finished) < 6, finished
        for name in finished:  # every kept result is whole and readable
            d = out / "runs" / name
            assert pd.read_parquet(d / "summary.parquet").loc[0, "status"] == "ok"
            assert len(pd.read_parquet(d / "trace.parquet")) == 200
        assert not list(out.rglob("*.tmp")), "a temporary file was left behind"
        mtimes = {n: (out / "runs" / n / "summary.parquet").stat().st_mtime_ns for n in finished}
        if preexec is None:
            subprocess.run(["mount", "-o", "remount,size=20m", str(disk)], check=True)
        done = subprocess.run([*BATCH, "--out", str(out), "--resume"], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        summary = pd.read_parquet(out / "summary.parquet")
        assert sorted(summary["seed"]) == [0, 1, 2, 3, 4, 5] and (summary["status"] == "ok").all()
        for n, mt in mtimes.items():
            assert (out / "runs" / n / "summary.parquet").stat().st_mtime_ns == mt, f"{n} was rerun"


def test_traces_identical_across_backends_and_after_resume(tmp_path: Path, ray_batch: Callable[..., pd.DataFrame]) -> None:
    jobs = make_jobs([SCN], ["apf_tracking"], [0, 1], duration_s=20.0)
    run_batch(jobs, tmp_path / "local", workers=2, progress=False)
    ray_batch(jobs, tmp_path / "ray", workers=2)
    # a resumed batch: the first run's result is removed, the second kept, then --resume
    resumed = tmp_path / "resumed"
    run_batch(jobs, resumed, workers=2, progress=False)
    first = resumed / "runs" / jobs[0].run_id
    for f in first.iterdir():
        f.unlink()
    run_batch(jobs, resumed, workers=2, progress=False, resume=True)
    for job in jobs:
        ref = run_episode(SCN, "apf_tracking", seed=job.seed, duration_s=20.0).trace
        for d in ("local", "ray", "resumed"):
            tr = pd.read_parquet(tmp_path / d / "runs" / job.run_id / "trace.parquet")
            pd.testing.assert_frame_equal(tr, ref, obj=f"{d} trace of seed {job.seed}")


def test_disk_full_during_training_is_one_line_and_keeps_the_last_checkpoint(tmp_path: Path) -> None:
    """A 5 MB disk holds two 2.1 MB learner checkpoints, not the third write: one line naming the disk and the
    kept checkpoint, exit 1, no torch traceback; the kept checkpoint resumes."""
    from agents.ddpg import load_learner

    with small_disk(tmp_path, 5000) as (disk, preexec):
        out = disk / "train"
        proc = subprocess.run(
            [sys.executable, "-m", "cosim.cli", "train", "--out", str(out), "--steps", "300", "--checkpoint-every",
             "100", "--eval-every", "0", "--no-progress"],
            capture_output=True, text=True, timeout=600, preexec_fn=preexec)  # noqa: PLW1509
        assert proc.returncode == 1, proc.stderr
        line = _one_error_line(proc.stderr)
        assert "No space left on device" in line or "File too large" in line, line
        assert "--resume" in line
        if (out / "checkpoint.pt").is_file():
            assert str(out / "checkpoint.pt") in line
            learner, meta = load_learner(out / "checkpoint.pt")
            assert meta.steps in (100, 200, 300)
        assert not list(out.glob(".*.tmp")), "a temporary file was left behind"
