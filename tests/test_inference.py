"""Policy inference without torch: the numpy sidecar of a checkpoint, and runs that never import torch.

Tolerance: the sidecar holds the checkpoint's float32 weights bit for bit, so its actions equal exactly those
of the numpy forward pass the runs used before (``load_checkpoint`` -> ``ActorInference``). Against torch's
``Actor.forward`` they differ by float32 summation order only: below 1e-5 (about 6e-6 measured over 400-wide
sums on inputs in [-1.5, 1.5]).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from agents.controllers import DEFAULT_POLICY, load_policy
from agents.ddpg import DDPG, DDPGConfig, load_checkpoint, save_checkpoint
from agents.inference import (
    ActorInference,
    CheckpointError,
    CheckpointMetadata,
    load_actor,
    read_sidecar,
    sidecar_path,
)
from cosim.observation import observation_layout

TOL = 1e-5  # numpy vs torch float32 forward pass (summation order)
REPO = Path(__file__).resolve().parents[1]


def _obs(n: int, dim: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-1.5, 1.5, (n, dim)).astype(np.float32)


def test_shipped_sidecar_is_current_and_matches_the_torch_actor() -> None:
    policy, meta = read_sidecar(sidecar_path(DEFAULT_POLICY), checkpoint=DEFAULT_POLICY)  # raises when stale
    actor, meta_pt = load_checkpoint(DEFAULT_POLICY, as_inference=False)
    assert meta.obs_layout == meta_pt.obs_layout
    x = _obs(2000, policy.obs_dim)
    with torch.no_grad():
        want = actor(torch.from_numpy(x)).numpy()
    got = np.stack([policy(o) for o in x])
    assert np.abs(got - want).max() <= TOL
    assert np.abs(policy.batch(x) - want).max() <= TOL


def test_every_shipped_policy_has_a_current_sidecar() -> None:
    """A shipped checkpoint without its sidecar would make every run with it import torch."""
    shipped = sorted(DEFAULT_POLICY.parent.glob("*.pt"))
    assert DEFAULT_POLICY in shipped
    for pt in shipped:  # `cosim export-policy agents/policies/NAME.pt` writes a missing or stale one
        read_sidecar(sidecar_path(pt), checkpoint=pt)


def _learner_checkpoint(path: Path, seed: int) -> DDPG:
    learner = DDPG(DDPGConfig(seed=seed))
    save_checkpoint(path, learner, CheckpointMetadata(obs_layout=observation_layout()))
    return learner


def test_save_writes_the_sidecar_with_the_same_weights(tmp_path: Path) -> None:
    learner = _learner_checkpoint(tmp_path / "p.pt", seed=3)
    assert sidecar_path(tmp_path / "p.pt") == tmp_path / "p.npz"
    policy, meta = read_sidecar(tmp_path / "p.npz", checkpoint=tmp_path / "p.pt")
    assert meta.obs_layout == observation_layout()
    for k, v in policy.arrays().items():
        assert np.array_equal(v, ActorInference.from_actor(learner.actor).arrays()[k])  # bit for bit
    x = _obs(50, policy.obs_dim, seed=1)
    with torch.no_grad():
        want = learner.actor(torch.from_numpy(x)).numpy()
    assert np.abs(policy.batch(x) - want).max() <= TOL


def test_stale_or_damaged_sidecar_falls_back_to_the_checkpoint(tmp_path: Path) -> None:
    _learner_checkpoint(tmp_path / "old.pt", seed=1)
    learner = _learner_checkpoint(tmp_path / "p.pt", seed=2)
    want = ActorInference.from_actor(learner.actor)
    x = _obs(20, want.obs_dim, seed=2)
    shutil.copy(tmp_path / "old.npz", tmp_path / "p.npz")  # a sidecar of another checkpoint
    with pytest.raises(CheckpointError, match="stale"):
        read_sidecar(tmp_path / "p.npz", checkpoint=tmp_path / "p.pt")
    policy, _ = load_actor(tmp_path / "p.pt")
    assert np.array_equal(policy.batch(x), want.batch(x))
    (tmp_path / "p.npz").write_bytes((tmp_path / "old.npz").read_bytes()[:1000])  # truncated
    with pytest.raises(CheckpointError, match="cannot read policy sidecar"):
        read_sidecar(tmp_path / "p.npz")
    policy, _ = load_actor(tmp_path / "p.pt")
    assert np.array_equal(policy.batch(x), want.batch(x))


def test_sidecar_with_bad_arrays_is_refused(tmp_path: Path) -> None:
    _learner_checkpoint(tmp_path / "p.pt", seed=0)
    with np.load(tmp_path / "p.npz") as z:
        arrays = {k: z[k] for k in z.files}
    arrays["w2"] = arrays["w2"][:, :10]
    np.savez(tmp_path / "bad.npz", **arrays)
    with pytest.raises(CheckpointError, match="do not chain"):
        read_sidecar(tmp_path / "bad.npz")
    arrays = {k: z for k, z in arrays.items()}
    with np.load(tmp_path / "p.npz") as z:
        arrays = {k: z[k].copy() for k in z.files}
    arrays["b1"][3] = np.nan
    np.savez(tmp_path / "nan.npz", **arrays)
    with pytest.raises(CheckpointError, match="not finite"):
        read_sidecar(tmp_path / "nan.npz")


def test_export_policy_command_writes_the_sidecar(tmp_path: Path) -> None:
    _learner_checkpoint(tmp_path / "p.pt", seed=4)
    (tmp_path / "p.npz").unlink()
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "export-policy", str(tmp_path / "p.pt")],
                          capture_output=True, text=True, timeout=300, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    read_sidecar(tmp_path / "p.npz", checkpoint=tmp_path / "p.pt")
    bad = subprocess.run([sys.executable, "-m", "cosim.cli", "export-policy", str(tmp_path / "none.pt")],
                         capture_output=True, text=True, timeout=300, cwd=REPO)
    assert bad.returncode == 2 and bad.stderr.startswith("cosim: error:") and "Traceback" not in bad.stderr


def test_fusion_policy_from_the_sidecar_acts_like_the_checkpoint() -> None:
    """load_policy (the controllers' path) reads the sidecar; the torch-read checkpoint gives the same action."""
    ctrl = load_policy()
    torch_policy, _ = load_checkpoint(DEFAULT_POLICY)
    x = _obs(200, ctrl.policy.obs_dim, seed=5)  # type: ignore[union-attr]
    assert np.abs(ctrl.policy.batch(x) - torch_policy.batch(x)).max() == 0.0  # type: ignore[union-attr]


_NO_TORCH_RUN = textwrap.dedent("""
    import sys
    from cosim.cli import main
    rc = main(["run", "oval_traffic30", "--controller", "fusion", "--duration", "5", "--out", sys.argv[1]])
    assert rc == 0, rc
    assert "torch" not in sys.modules, "a fusion run imported torch"
    print("no torch")
""")


def test_a_fusion_run_never_imports_torch(tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, "-c", _NO_TORCH_RUN, str(tmp_path)], capture_output=True, text=True,
                          timeout=300, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert "no torch" in proc.stdout
    trace = pd.read_parquet(tmp_path / "trace.parquet")
    assert len(trace) == 50 and trace["delta_l"].abs().max() > 0  # the policy drove
