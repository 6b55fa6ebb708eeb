"""Batch workers start fast (forked where safe) and drive without torch; the start method changes no result.

Each case runs in a fresh interpreter (this test process may have imported torch, which makes the pool
choose forkserver). A probe controller wraps the fusion and records, at every step, whether torch is loaded
in the process that drives and that process's id.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]

PROBE = textwrap.dedent("""
    import os
    import sys

    from cosim.control import Command
    from agents.controllers import make_fusion


    class Probe:
        name = "probe"

        def __init__(self, inner):
            self.inner, self.requirements = inner, inner.requirements

        def reset(self, seed=None):
            self.inner.reset(seed)

        def act(self, sensors):
            c = self.inner.act(sensors)
            comps = dict(c.components, torch_loaded=float("torch" in sys.modules), pid=float(os.getpid()))
            return Command(c.steer, c.accel, comps)


    def make(ctx):
        return Probe(make_fusion(ctx))
""")

BATCH = textwrap.dedent("""
    import json
    import os
    import sys

    from cosim.batch import make_jobs, run_batch
    from cosim.batch.local import start_method

    out = sys.argv[1]
    jobs = make_jobs(["oval_traffic30"], ["torch_probe:make"], [0, 1, 2], duration_s=8.0)
    method = start_method()
    summary = run_batch(jobs, out, workers=2, progress=False)
    print(json.dumps({"method": method, "parent_torch": "torch" in sys.modules, "pid": os.getpid(),
                      "status": summary["status"].tolist()}))
""")


def _batch(tmp: Path, name: str, method: str | None) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    (tmp / "torch_probe.py").write_text(PROBE)
    env = {k: v for k, v in os.environ.items() if k != "COSIM_START_METHOD"}
    env["PYTHONPATH"] = os.pathsep.join([str(tmp), str(REPO), env.get("PYTHONPATH", "")])
    if method:
        env["COSIM_START_METHOD"] = method
    out = tmp / name
    proc = subprocess.run([sys.executable, "-c", BATCH, str(out)], capture_output=True, text=True, timeout=600,
                          env=env, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr  # workers stop quietly
    info = json.loads(proc.stdout.strip().splitlines()[-1])
    traces = pd.concat([pd.read_parquet(p).assign(run=p.parent.name) for p in sorted(out.glob("runs/*/trace.parquet"))],
                       ignore_index=True)
    summary = pd.read_parquet(out / "summary.parquet")
    return info, traces, summary


def test_workers_fork_drive_without_torch_and_match_spawned_workers(tmp_path: Path) -> None:
    info, traces, summary = _batch(tmp_path, "fork", None)
    assert info["method"] == "fork" and not info["parent_torch"]
    assert info["status"] == ["ok"] * 3 or set(info["status"]) <= {"ok", "lost"}
    assert len(traces) == 3 * 80 and traces["delta_l"].abs().max() > 0  # the policy drove
    assert (traces["torch_loaded"] == 0.0).all(), "a batch worker imported torch"
    assert info["pid"] not in set(traces["pid"].astype(int))  # the runs ran in worker processes
    volatile = ["wall_time_s"]
    for method in ("spawn", "forkserver"):
        info_m, traces_m, summary_m = _batch(tmp_path, method, method)
        assert info_m["method"] == method
        assert (traces_m["torch_loaded"] == 0.0).all()
        pd.testing.assert_frame_equal(traces.drop(columns=["pid"]), traces_m.drop(columns=["pid"]))
        pd.testing.assert_frame_equal(summary.drop(columns=volatile, errors="ignore"),
                                      summary_m.drop(columns=volatile, errors="ignore"))
