"""Policy inference without torch: the actor's numpy forward pass and its weights sidecar (``.npz``).

torch is for training. A checkpoint ``NAME.pt`` (written by :func:`agents.ddpg.save_checkpoint`, so by
``cosim train``) gets a sidecar ``NAME.npz`` beside it, written at the same time (or later by
``cosim export-policy NAME.pt``). It holds the actor's six arrays ``w1 b1 w2 b2 w3 b3`` (float32, torch's
``(out, in)`` layout), the checkpoint's metadata as JSON, and the SHA-256 of the checkpoint file it was
exported from. :func:`load_actor` reads the sidecar when its hash matches the checkpoint, so a batch worker
or ``cosim run`` never imports torch; without a sidecar, or with a stale or damaged one, it falls back to
reading the checkpoint with torch (same weights, a slower start). The forward pass is the same float32
arithmetic either way, so actions are identical to the torch actor's up to float32 rounding (about 1e-7;
tested against ``Actor.forward`` at 1e-6).
"""

from __future__ import annotations

import dataclasses
import io
import json
import os
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cosim import __version__ as CODE_VERSION
from cosim import kernels
from cosim.control import DEFAULT_REQUIREMENTS, CheckpointError, Command, Requirements
from cosim.io import sha256_file, write_atomic
from cosim.sensors import TorcsSensors

SIDECAR_FORMAT = 1
SIDECAR_SUFFIX = ".npz"
MAX_SIDECAR_BYTES = 1 << 28  # largest sidecar read [bytes] (a 4096-4096 actor is ~70 MB)
_ARRAYS = ("w1", "b1", "w2", "b2", "w3", "b3")


@dataclass(frozen=True)
class CheckpointMetadata:
    """What a policy was trained on: the observation layout and scaling it expects, and how it was trained."""

    obs_layout: tuple[str, ...]
    obs_normalisation: dict[str, float] = field(default_factory=dict)
    hyperparameters: dict[str, Any] = field(default_factory=dict)
    training_track: str = ""
    seed: int = 0
    steps: int = 0
    code_version: str = CODE_VERSION
    created: str = field(default_factory=lambda: time.strftime("%Y-%m-%dT%H:%M:%S%z"))
    extra: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "obs_layout", tuple(str(n) for n in self.obs_layout))

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["obs_layout"] = list(self.obs_layout)
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> CheckpointMetadata:
        known = {f.name for f in dataclasses.fields(cls)}
        return cls(**{k: v for k, v in d.items() if k in known})


class ActorInference:
    """Numpy forward pass of the DDPG actor: ``tanh(W3 relu(W2 relu(W1 x + b1) + b2) + b3)`` (float32).

    ``from_actor(actor, copy=False)`` shares memory with the torch parameters (always up to date while the
    learner trains in place); the default copies. Preallocated buffers: a few microseconds per call.
    """

    def __init__(self, w1: np.ndarray, b1: np.ndarray, w2: np.ndarray, b2: np.ndarray, w3: np.ndarray,
                 b3: np.ndarray) -> None:
        # w_k are (out, in) as in torch; x @ w.T uses BLAS on the transposed view without copying.
        self.w1t, self.w2t, self.w3t = w1.T, w2.T, w3.T
        self.b1, self.b2, self.b3 = b1, b2, b3
        self.obs_dim = w1.shape[1]
        self.action_dim = w3.shape[0]
        self._x = np.zeros(self.obs_dim, dtype=np.float32)
        self._h1 = np.zeros(w1.shape[0], dtype=np.float32)
        self._h2 = np.zeros(w2.shape[0], dtype=np.float32)
        self._out = np.zeros(self.action_dim, dtype=np.float32)

    @classmethod
    def from_actor(cls, actor: Any, copy: bool = True) -> ActorInference:
        """From an :class:`agents.ddpg.Actor` (its ``fc1``, ``fc2``, ``mu`` layers; torch stays its module's)."""
        def arr(t: Any) -> np.ndarray:
            a = t.detach().cpu().numpy()
            return np.array(a, dtype=np.float32, copy=True) if copy else a

        return cls(arr(actor.fc1.weight), arr(actor.fc1.bias), arr(actor.fc2.weight), arr(actor.fc2.bias),
                   arr(actor.mu.weight), arr(actor.mu.bias))

    def arrays(self) -> dict[str, np.ndarray]:
        """The six weight arrays by sidecar name, weights in torch's (out, in) layout."""
        return {"w1": self.w1t.T, "b1": self.b1, "w2": self.w2t.T, "b2": self.b2, "w3": self.w3t.T, "b3": self.b3}

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """One observation (obs_dim,) -> action (action_dim,) float32 in [-1, 1] (a fresh array)."""
        x = self._x
        x[:] = obs
        h1 = np.dot(x, self.w1t, out=self._h1)
        h1 += self.b1
        np.maximum(h1, 0.0, out=h1)
        h2 = np.dot(h1, self.w2t, out=self._h2)
        h2 += self.b2
        np.maximum(h2, 0.0, out=h2)
        out = np.dot(h2, self.w3t, out=self._out)
        out += self.b3
        return np.tanh(out)

    def batch(self, obs: np.ndarray) -> np.ndarray:
        """(N, obs_dim) -> (N, action_dim)."""
        x = np.asarray(obs, dtype=np.float32)
        h = np.maximum(x @ self.w1t + self.b1, 0.0)
        h = np.maximum(h @ self.w2t + self.b2, 0.0)
        return np.tanh(h @ self.w3t + self.b3)


# --------------------------------------------------------------------------------------------- sidecar
def sidecar_path(checkpoint: str | os.PathLike[str]) -> Path:
    """Where the numpy sidecar of a checkpoint lives: ``NAME.pt`` -> ``NAME.npz`` (same folder)."""
    return Path(checkpoint).with_suffix(SIDECAR_SUFFIX)


def write_sidecar(checkpoint: str | os.PathLike[str], policy: ActorInference, metadata: CheckpointMetadata) -> Path:
    """Write ``NAME.npz`` beside the (already written) checkpoint ``NAME.pt``, atomically; returns its path."""
    ckpt = Path(checkpoint)
    out = sidecar_path(ckpt)
    header = {"format": SIDECAR_FORMAT, "checkpoint_sha256": sha256_file(ckpt), "checkpoint_name": ckpt.name,
              "metadata": metadata.to_dict()}
    arrays: dict[str, Any] = {k: np.ascontiguousarray(v, dtype=np.float32) for k, v in policy.arrays().items()}
    buf = io.BytesIO()  # np.savez does not close its zip on a failed write (a traceback at exit)
    np.savez(buf, header=np.array(json.dumps(header, sort_keys=True)), **arrays)
    return write_atomic(out, buf.getvalue())


def read_sidecar(path: str | os.PathLike[str],
                 checkpoint: str | os.PathLike[str] | None = None) -> tuple[ActorInference, CheckpointMetadata]:
    """The policy and metadata of a sidecar; with ``checkpoint``, only if it was exported from that file.

    Raises :class:`CheckpointError` naming the file for a missing, damaged or stale sidecar (hash of the
    checkpoint differs), arrays of inconsistent shapes, or non-finite weights.
    """
    p = Path(path)
    if not p.is_file():
        raise CheckpointError(f"{p}: no such policy file")
    size = p.stat().st_size
    if size > MAX_SIDECAR_BYTES:
        raise CheckpointError(f"{p}: {size} bytes, more than the {MAX_SIDECAR_BYTES} a policy sidecar may have")
    try:
        with np.load(p, allow_pickle=False) as z:
            missing = [k for k in ("header", *_ARRAYS) if k not in z.files]
            if missing:
                raise CheckpointError(f"{p}: policy sidecar is missing arrays {missing}")
            header = json.loads(str(z["header"][()]))
            arrays = {k: np.asarray(z[k]) for k in _ARRAYS}
    except CheckpointError:
        raise
    except Exception as exc:  # zipfile / numpy / json errors on a damaged file
        raise CheckpointError(f"{p}: cannot read policy sidecar (truncated or corrupt file?): {exc}") from None
    if not isinstance(header, dict) or header.get("format") != SIDECAR_FORMAT:
        raise CheckpointError(f"{p}: policy sidecar format {header.get('format') if isinstance(header, dict) else header!r}, "
                              f"this code reads {SIDECAR_FORMAT}")
    if checkpoint is not None:
        digest = sha256_file(checkpoint)
        if header.get("checkpoint_sha256") != digest:
            raise CheckpointError(f"{p}: stale policy sidecar: exported from another version of {Path(checkpoint).name} "
                                  "(run `cosim export-policy` on it)")
    try:
        meta = CheckpointMetadata.from_dict(header["metadata"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{p}: invalid metadata in policy sidecar: {exc}") from None
    _check_arrays(p, arrays, len(meta.obs_layout))
    a = {k: v.astype(np.float32, copy=False) for k, v in arrays.items()}
    return ActorInference(a["w1"], a["b1"], a["w2"], a["b2"], a["w3"], a["b3"]), meta


def _check_arrays(p: Path, a: Mapping[str, np.ndarray], obs_dim: int) -> None:
    w1, b1, w2, b2, w3, b3 = (a[k] for k in _ARRAYS)
    ok = (w1.ndim == w2.ndim == w3.ndim == 2 and b1.ndim == b2.ndim == b3.ndim == 1
          and w1.shape == (b1.shape[0], obs_dim) and w2.shape == (b2.shape[0], w1.shape[0])
          and w3.shape == (b3.shape[0], w2.shape[0]))
    if not ok:
        shapes = {k: tuple(v.shape) for k, v in a.items()}
        raise CheckpointError(f"{p}: policy sidecar arrays do not chain for {obs_dim} inputs: {shapes}")
    for k, v in a.items():
        if v.dtype.kind != "f" or not bool(np.isfinite(v).all()):
            raise CheckpointError(f"{p}: policy sidecar array {k!r} is not finite floating point")


def load_actor(path: str | os.PathLike[str]) -> tuple[ActorInference, CheckpointMetadata]:
    """The numpy policy of a checkpoint (``.pt``) or of a sidecar given directly (``.npz``).

    A ``.pt`` is read from its sidecar when the sidecar matches it (no torch); otherwise from the checkpoint
    itself with torch (:func:`agents.ddpg.load_checkpoint`).
    """
    p = Path(path)
    if p.suffix == SIDECAR_SUFFIX:
        return read_sidecar(p)
    side = sidecar_path(p)
    if side.is_file() and p.is_file():
        try:
            return read_sidecar(side, checkpoint=p)
        except CheckpointError:
            pass  # stale or damaged: the checkpoint itself is the truth
    from agents.ddpg import load_checkpoint  # torch, only without a usable sidecar

    policy, meta = load_checkpoint(p)
    assert isinstance(policy, ActorInference)
    return policy, meta


def export_policy(checkpoint: str | os.PathLike[str]) -> Path:
    """Write (or refresh) the sidecar of a checkpoint from the checkpoint itself (needs torch)."""
    from agents.ddpg import load_checkpoint

    policy, meta = load_checkpoint(checkpoint)
    assert isinstance(policy, ActorInference)
    return write_sidecar(checkpoint, policy, meta)


# --------------------------------------------------------------------------------------------- controller
class DDPGController:
    """The DDPG policy as a :class:`~agents.base.Controller`: ``obs_fn(sensors)`` -> actor -> (delta_l, tau_l).

    ``obs_fn`` builds the normalised observation vector in the checkpoint's layout (e.g.
    ``lambda s: cosim.observation.observation_vector(s, sensors)``), and ``requirements`` lists the sensors
    it reads (default: the 19 range finders). Non-finite observation entries are replaced by 0 and flagged
    ``invalid_obs``.
    """

    name = "ddpg"

    def __init__(self, policy: ActorInference | Callable[[np.ndarray], np.ndarray],
                 obs_fn: Callable[[TorcsSensors], np.ndarray],
                 requirements: Requirements = DEFAULT_REQUIREMENTS) -> None:
        self.policy = policy
        self.obs_fn = obs_fn
        self.requirements = requirements

    @classmethod
    def from_checkpoint(cls, path: str | os.PathLike[str], obs_fn: Callable[[TorcsSensors], np.ndarray],
                        expected_obs_layout: tuple[str, ...] | None = None) -> DDPGController:
        policy, meta = load_actor(path)
        if expected_obs_layout is not None and tuple(expected_obs_layout) != meta.obs_layout:
            raise CheckpointError(f"{path}: observation layout differs from the expected one "
                                  f"({len(meta.obs_layout)} vs {len(expected_obs_layout)} entries)")
        return cls(policy, obs_fn)

    def reset(self, seed: int | None = None) -> None:
        """Deterministic policy: nothing to reset."""

    def act(self, sensors: TorcsSensors) -> Command:
        obs = np.asarray(self.obs_fn(sensors), dtype=np.float32)
        finite = kernels.all_finite(obs)  # compiled: same answer, no temporaries; None: numpy's
        invalid = not (finite if finite is not None else bool(np.isfinite(obs).all()))
        if invalid:
            obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
        a = self.policy(obs)
        delta_l, tau_l = float(a[0]), float(a[1])
        return Command(steer=delta_l, accel=tau_l,
                       components={"delta_l": delta_l, "tau_l": tau_l, "invalid_obs": 1.0 if invalid else 0.0})


# --------------------------------------------------------------------------------------------- CLI
def cmd_export(args: Any) -> int:
    for name in args.checkpoints:
        out = export_policy(name)
        print(f"wrote {out}")
    return 0


def add_export_command(sub: Any) -> None:
    """Register ``cosim export-policy CHECKPOINT...`` on the CLI's subparsers."""
    p = sub.add_parser("export-policy", help="write the numpy sidecar (NAME.npz) of DDPG checkpoints (NAME.pt), "
                                             "so runs and batch workers drive without torch")
    p.add_argument("checkpoints", nargs="+", help="checkpoint files (.pt)")
    p.set_defaults(func=cmd_export)
