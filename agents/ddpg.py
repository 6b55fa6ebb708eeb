"""DDPG (Lillicrap et al. 2015) for the driving policy delta_l, tau_l; readable top to bottom.

Paper setting (and the authors' ddpg.py / networks.py): actor and critic MLPs with hidden layers 400 and 300,
tanh actor output (2 actions: steer, accel, both in [-1, 1]), actor lr 1e-4, critic lr 1e-3 with L2 weight
decay 0.01, discount gamma 0.99, minibatch 64, soft target update tau 0.001, replay buffer 1e5, Ornstein-
Uhlenbeck exploration noise (theta 0.15, sigma 0.2: the DDPG paper's values; the authors' gym_torcs fork
uses per-action OU parameters, not reported in the paper).

Equations, by function name:

* :func:`td_target` -- ``y = r + gamma * (1 - done) * Q'(s', mu'(s'))`` (``done`` = true termination only;
  a time-limit truncation must be stored with done = 0 so the target still bootstraps).
* :func:`critic_loss` -- ``L(omega^Q) = mean_batch (Q(s, a) - y)**2`` (paper, critic update).
* :func:`actor_loss` -- ``L(theta^mu) = -mean_batch Q(s, mu(s))``; its gradient is the deterministic policy
  gradient ``E[grad_a Q(s, a)|_{a=mu(s)} grad_theta mu(s)]`` (paper, eq. for grad J).
* :func:`soft_update` -- ``theta' <- tau * theta + (1 - tau) * theta'`` (targets of actor and critic).
* :class:`OrnsteinUhlenbeckNoise` -- ``x <- x + theta * (mu - x) * dt + sigma * sqrt(dt) * N(0, 1)``.

Architecture: the critic takes the action at its *second* layer, as in the DDPG paper
(``h1 = relu(W1 s)``, ``h2 = relu(W2 [h1, a])``, ``Q = W3 h2``). Hidden layers use PyTorch's default init
(uniform +-1/sqrt(fan_in), the DDPG paper's), final layers uniform +-3e-3.

:class:`~agents.inference.ActorInference` is a numpy forward pass of the actor for per-step control, in a
module of its own that never imports torch (workers drive with it). Checkpoints (:func:`save_checkpoint` /
:func:`load_checkpoint`) are a plain dict of state_dicts + metadata written with ``torch.save`` atomically
and read with ``weights_only=True``; every mismatch raises :class:`CheckpointError` naming the file and what differs.
Each save also writes the actor's numpy sidecar ``NAME.npz`` (:func:`agents.inference.write_sidecar`).

Subnormal floats (:func:`flushed_subnormals`): weight decay leaves the weights that get no gradient at a few
units of the smallest float32 subnormal instead of 0, and matmuls reading subnormals run on the CPU's slow
path. :meth:`DDPG.update` therefore runs with flush-to-zero and denormals-are-zero by default
(``flush_subnormals``); ``flush_subnormals=False`` is the exact IEEE path the shipped ``ddpg_oval.pt`` was
trained with. (The figures are in the benchmark records.)
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import math
import os
import sys
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import torch
from torch import nn

from agents.inference import ActorInference, CheckpointError, CheckpointMetadata, write_sidecar
from agents.inference import DDPGController as DDPGController  # torch-free (agents.inference), re-exported
from cosim.io import write_atomic

CHECKPOINT_FORMAT = 1
MAX_LAYER = 4096  # widest layer (and observation) a config or checkpoint may ask for
MAX_BUFFER = 10_000_000  # largest replay buffer [transitions]
MAX_CHECKPOINT_BYTES = 1 << 30  # largest checkpoint file read (a learner with its replay buffer is ~30 MB)
ACTION_NAMES: tuple[str, ...] = ("steer", "accel")


def set_num_threads(n: int) -> None:
    """Set torch's intra-op CPU threads (1 is usually fastest for these small networks)."""
    torch.set_num_threads(int(n))


_TINY = sys.float_info.min  # smallest normal double; a variable, so that the probe below is not constant-folded


def count_subnormal(t: torch.Tensor) -> int:
    """Entries of ``t`` that are subnormal in its dtype (non-zero and below the smallest normal magnitude)."""
    a = t.detach().abs()
    return int(((a > 0) & (a < torch.finfo(t.dtype).tiny)).sum())


def subnormals_flushed() -> bool:
    """Whether this thread's CPU floating-point mode flushes subnormals to 0 (probed: tiny * 0.5 == 0)."""
    return _TINY * 0.5 == 0.0


@contextlib.contextmanager
def flushed_subnormals(on: bool = True) -> Iterator[None]:
    """Within the block, float arithmetic treats subnormal inputs as 0 and flushes subnormal results to 0
    (x86 FTZ + DAZ, ``torch.set_flush_denormal``), and torch runs on the calling thread alone; after it, the
    thread's previous mode and torch's thread count are restored.

    The mode is per thread: torch's intra-op worker threads would keep theirs, and a worker started inside
    the block would inherit it for good, so the block sets ``torch.set_num_threads(1)`` (for the 400-300
    networks and batch 64 of this project one thread is the fastest anyway). ``on`` False: a no-op (the
    exact IEEE arithmetic).
    """
    if not on:
        yield
        return
    before, threads = subnormals_flushed(), torch.get_num_threads()
    if threads != 1:
        torch.set_num_threads(1)
    torch.set_flush_denormal(True)
    try:
        yield
    finally:
        torch.set_flush_denormal(before)
        if threads != 1:
            torch.set_num_threads(threads)


# --------------------------------------------------------------------------------------------- config
@dataclass(frozen=True)
class DDPGConfig:
    """Hyperparameters; defaults are the paper's (see the module docstring)."""

    obs_dim: int = 29
    action_dim: int = 2
    hidden: tuple[int, int] = (400, 300)
    actor_lr: float = 1e-4
    critic_lr: float = 1e-3
    critic_weight_decay: float = 0.01
    gamma: float = 0.99
    batch_size: int = 64
    tau: float = 0.001
    buffer_size: int = 100_000
    ou_theta: float = 0.15
    ou_sigma: float = 0.2
    ou_mu: float = 0.0
    ou_dt: float = 1.0
    final_init: float = 3e-3
    learning_starts: int = 1_000
    seed: int = 0

    def __post_init__(self) -> None:
        if isinstance(self.hidden, str | bytes) or not isinstance(self.hidden, Sequence):
            raise ValueError(f"DDPGConfig.hidden must be two positive sizes, got {self.hidden!r}")
        object.__setattr__(self, "hidden", tuple(int(h) for h in self.hidden))
        if len(self.hidden) != 2 or min(self.hidden) < 1 or max(self.hidden) > MAX_LAYER:
            raise ValueError(f"DDPGConfig.hidden must be two sizes in [1, {MAX_LAYER}], got {self.hidden!r}")
        for name, cap in (("obs_dim", MAX_LAYER), ("action_dim", 64), ("batch_size", 65_536),
                          ("buffer_size", MAX_BUFFER)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= cap:
                raise ValueError(f"DDPGConfig.{name} must be an integer in [1, {cap}], got {v!r}")
        for name in ("actor_lr", "critic_lr", "critic_weight_decay", "ou_theta", "ou_sigma", "ou_dt", "final_init"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v < 0:
                raise ValueError(f"DDPGConfig.{name} must be a finite number >= 0, got {v!r}")
        if isinstance(self.learning_starts, bool) or not isinstance(self.learning_starts, int) or self.learning_starts < 0:
            raise ValueError(f"DDPGConfig.learning_starts must be an integer >= 0, got {self.learning_starts!r}")
        if not 0.0 <= self.gamma <= 1.0:
            raise ValueError(f"DDPGConfig.gamma must be in [0, 1], got {self.gamma!r}")
        if not 0.0 < self.tau <= 1.0:
            raise ValueError(f"DDPGConfig.tau must be in (0, 1], got {self.tau!r}")

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["hidden"] = list(self.hidden)
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> DDPGConfig:
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"unknown DDPGConfig keys: {unknown}")
        return cls(**dict(d))


# --------------------------------------------------------------------------------------------- networks
class Actor(nn.Module):
    """mu(s): obs -> 400 relu -> 300 relu -> action_dim tanh (steer, accel in [-1, 1])."""

    def __init__(self, obs_dim: int, action_dim: int = 2, hidden: tuple[int, int] = (400, 300),
                 final_init: float = 3e-3) -> None:
        super().__init__()
        self.fc1 = nn.Linear(obs_dim, hidden[0])
        self.fc2 = nn.Linear(hidden[0], hidden[1])
        self.mu = nn.Linear(hidden[1], action_dim)
        nn.init.uniform_(self.mu.weight, -final_init, final_init)
        nn.init.uniform_(self.mu.bias, -final_init, final_init)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        h = torch.relu(self.fc1(obs))
        h = torch.relu(self.fc2(h))
        return torch.tanh(self.mu(h))


class Critic(nn.Module):
    """Q(s, a): obs -> 400 relu; [h1, a] -> 300 relu -> 1 (action joins at the second layer, DDPG paper)."""

    def __init__(self, obs_dim: int, action_dim: int = 2, hidden: tuple[int, int] = (400, 300),
                 final_init: float = 3e-3) -> None:
        super().__init__()
        self.fc1 = nn.Linear(obs_dim, hidden[0])
        self.fc2 = nn.Linear(hidden[0] + action_dim, hidden[1])
        self.q = nn.Linear(hidden[1], 1)
        nn.init.uniform_(self.q.weight, -final_init, final_init)
        nn.init.uniform_(self.q.bias, -final_init, final_init)

    def forward(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        h = torch.relu(self.fc1(obs))
        h = torch.relu(self.fc2(torch.cat([h, action], dim=-1)))
        return self.q(h).squeeze(-1)


# --------------------------------------------------------------------------------------------- replay
class Batch(NamedTuple):
    obs: np.ndarray  # (B, obs_dim) float32
    action: np.ndarray  # (B, action_dim) float32
    reward: np.ndarray  # (B,) float32
    next_obs: np.ndarray  # (B, obs_dim) float32
    done: np.ndarray  # (B,) float32, 1.0 = true termination


class ReplayBuffer:
    """Fixed-capacity numpy ring buffer of transitions with seeded uniform sampling."""

    def __init__(self, capacity: int, obs_dim: int, action_dim: int, seed: int | None = 0) -> None:
        self.capacity = int(capacity)
        self.obs = np.zeros((self.capacity, obs_dim), dtype=np.float32)
        self.action = np.zeros((self.capacity, action_dim), dtype=np.float32)
        self.reward = np.zeros(self.capacity, dtype=np.float32)
        self.next_obs = np.zeros((self.capacity, obs_dim), dtype=np.float32)
        self.done = np.zeros(self.capacity, dtype=np.float32)
        self._next = 0
        self._size = 0
        self.rng = np.random.default_rng(seed)

    def __len__(self) -> int:
        return self._size

    def add(self, obs: np.ndarray, action: np.ndarray, reward: float, next_obs: np.ndarray,
            done: bool | float) -> None:
        i = self._next
        self.obs[i] = obs
        self.action[i] = action
        self.reward[i] = reward
        self.next_obs[i] = next_obs
        self.done[i] = float(done)
        self._next = (i + 1) % self.capacity
        self._size = min(self._size + 1, self.capacity)

    def sample(self, batch_size: int) -> Batch:
        if self._size == 0:
            raise ValueError("cannot sample from an empty replay buffer")
        idx = self.rng.integers(0, self._size, size=batch_size)
        return Batch(self.obs[idx], self.action[idx], self.reward[idx], self.next_obs[idx], self.done[idx])


# --------------------------------------------------------------------------------------------- noise
class OrnsteinUhlenbeckNoise:
    """Ornstein-Uhlenbeck process ``x <- x + theta*(mu - x)*dt + sigma*sqrt(dt)*N(0, 1)`` per action."""

    def __init__(self, size: int, theta: float = 0.15, sigma: float = 0.2, mu: float = 0.0, dt: float = 1.0,
                 seed: int | None = 0) -> None:
        self.size, self.theta, self.sigma, self.mu, self.dt = size, theta, sigma, mu, dt
        self.rng = np.random.default_rng(seed)
        self.state = np.full(size, mu, dtype=float)

    def reset(self, seed: int | None = None) -> None:
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.state = np.full(self.size, self.mu, dtype=float)

    def sample(self) -> np.ndarray:
        dx = self.theta * (self.mu - self.state) * self.dt + self.sigma * math.sqrt(self.dt) * self.rng.standard_normal(
            self.size
        )
        self.state = self.state + dx
        return self.state.copy()


# --------------------------------------------------------------------------------------------- losses
def soft_update(target: nn.Module, source: nn.Module, tau: float) -> None:
    """Polyak averaging ``theta' <- tau * theta + (1 - tau) * theta'`` for every parameter."""
    with torch.no_grad():
        for tp, sp in zip(target.parameters(), source.parameters(), strict=True):
            tp.mul_(1.0 - tau).add_(sp, alpha=tau)


def td_target(critic_target: Critic, actor_target: Actor, reward: torch.Tensor, next_obs: torch.Tensor,
              done: torch.Tensor, gamma: float) -> torch.Tensor:
    """``y = r + gamma * (1 - done) * Q'(s', mu'(s'))`` (no gradient)."""
    with torch.no_grad():
        return reward + gamma * (1.0 - done) * critic_target(next_obs, actor_target(next_obs))


def critic_loss(critic: Critic, critic_target: Critic, actor_target: Actor, obs: torch.Tensor,
                action: torch.Tensor, reward: torch.Tensor, next_obs: torch.Tensor, done: torch.Tensor,
                gamma: float) -> tuple[torch.Tensor, torch.Tensor]:
    """``mean (Q(s, a) - y)**2`` with y from :func:`td_target`; returns (loss, Q(s, a))."""
    y = td_target(critic_target, actor_target, reward, next_obs, done, gamma)
    q = critic(obs, action)
    return torch.mean((q - y) ** 2), q


def actor_loss(actor: Actor, critic: Critic, obs: torch.Tensor) -> torch.Tensor:
    """``-mean Q(s, mu(s))`` (minimising it ascends the deterministic policy gradient)."""
    return -critic(obs, actor(obs)).mean()


# --------------------------------------------------------------------------------------------- learner
class DDPG:
    """The DDPG learner: networks, targets, optimisers, replay buffer and OU noise."""

    def __init__(self, config: DDPGConfig | None = None, num_threads: int | None = None,
                 flush_subnormals: bool = True) -> None:
        self.config = cfg = config or DDPGConfig()
        self.flush_subnormals = flush_subnormals
        """Run :meth:`update` in :func:`flushed_subnormals` (False: exact IEEE subnormals, much slower after
        a few thousand updates; how ``ddpg_oval.pt`` was trained)."""
        if num_threads is not None:
            set_num_threads(num_threads)
        torch.manual_seed(cfg.seed)
        self.actor = Actor(cfg.obs_dim, cfg.action_dim, cfg.hidden, cfg.final_init)
        self.critic = Critic(cfg.obs_dim, cfg.action_dim, cfg.hidden, cfg.final_init)
        self.actor_target = Actor(cfg.obs_dim, cfg.action_dim, cfg.hidden, cfg.final_init)
        self.critic_target = Critic(cfg.obs_dim, cfg.action_dim, cfg.hidden, cfg.final_init)
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic_target.load_state_dict(self.critic.state_dict())
        for p in (*self.actor_target.parameters(), *self.critic_target.parameters()):
            p.requires_grad_(False)
        # fused Adam: one kernel per step, the same maths
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=cfg.actor_lr, fused=True)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=cfg.critic_lr,
                                           weight_decay=cfg.critic_weight_decay, fused=True)
        self.buffer = ReplayBuffer(cfg.buffer_size, cfg.obs_dim, cfg.action_dim, seed=cfg.seed)
        self.noise = OrnsteinUhlenbeckNoise(cfg.action_dim, cfg.ou_theta, cfg.ou_sigma, cfg.ou_mu, cfg.ou_dt,
                                            seed=cfg.seed + 1)
        self.policy = ActorInference.from_actor(self.actor, copy=False)  # live view of the actor's weights
        self.updates = 0

    def act(self, obs: np.ndarray, noise: bool = False) -> np.ndarray:
        """mu(s) (+ OU noise when exploring), clipped to [-1, 1]; float32 (action_dim,)."""
        a = self.policy(obs)
        if noise:
            a = a + self.noise.sample().astype(np.float32)
        return np.clip(a, -1.0, 1.0)

    def observe(self, obs: np.ndarray, action: np.ndarray, reward: float, next_obs: np.ndarray,
                terminated: bool) -> None:
        """Store a transition; ``terminated`` is a true end (off track, backwards), not a time limit."""
        self.buffer.add(obs, action, reward, next_obs, terminated)

    def ready(self) -> bool:
        return len(self.buffer) >= max(self.config.learning_starts, self.config.batch_size)

    def update(self, batch: Batch | None = None, train_actor: bool = True) -> dict[str, float]:
        """One critic and one actor gradient step, then soft target updates; returns the losses and mean Q.

        ``train_actor`` False: the critic's step and target update only (warming a critic up under a given
        actor; the actor loss is still reported). Runs in :func:`flushed_subnormals` unless
        ``flush_subnormals`` is False."""
        with flushed_subnormals(self.flush_subnormals):
            return self._update(batch, train_actor)

    def _update(self, batch: Batch | None, train_actor: bool) -> dict[str, float]:
        cfg = self.config
        b = batch if batch is not None else self.buffer.sample(cfg.batch_size)
        obs, action = torch.from_numpy(np.asarray(b.obs, np.float32)), torch.from_numpy(np.asarray(b.action, np.float32))
        reward, done = torch.from_numpy(np.asarray(b.reward, np.float32)), torch.from_numpy(np.asarray(b.done, np.float32))
        next_obs = torch.from_numpy(np.asarray(b.next_obs, np.float32))

        c_loss, q = critic_loss(self.critic, self.critic_target, self.actor_target, obs, action, reward,
                                next_obs, done, cfg.gamma)
        self.critic_opt.zero_grad(set_to_none=True)
        c_loss.backward()
        self.critic_opt.step()

        for p in self.critic.parameters():
            p.requires_grad_(False)
        a_loss = actor_loss(self.actor, self.critic, obs)
        if train_actor:
            self.actor_opt.zero_grad(set_to_none=True)
            a_loss.backward()
            self.actor_opt.step()
        for p in self.critic.parameters():
            p.requires_grad_(True)

        soft_update(self.critic_target, self.critic, cfg.tau)
        if train_actor:
            soft_update(self.actor_target, self.actor, cfg.tau)
        self.updates += 1
        return {"critic_loss": float(c_loss.detach()), "actor_loss": float(a_loss.detach()),
                "q_mean": float(q.detach().mean())}

    def inference(self) -> ActorInference:
        """A frozen numpy copy of the current actor."""
        return ActorInference.from_actor(self.actor, copy=True)


# --------------------------------------------------------------------------------------------- checkpoints
_REQUIRED_KEYS = ("format", "kind", "metadata", "config", "actor")


def save_checkpoint(path: str | os.PathLike[str], learner_or_actor: DDPG | Actor,
                    metadata: CheckpointMetadata) -> Path:
    """Write the actor (and, for a learner, critic, targets and optimisers) plus metadata, atomically.

    ``metadata.hyperparameters`` is filled from the learner's config when empty. The layout must have
    ``obs_dim`` names.
    """
    path = Path(path)
    if isinstance(learner_or_actor, DDPG):
        cfg = learner_or_actor.config
        actor = learner_or_actor.actor
    elif isinstance(learner_or_actor, Actor):
        actor = learner_or_actor
        hidden = (actor.fc1.out_features, actor.fc2.out_features)
        base = DDPGConfig.from_dict(metadata.hyperparameters) if metadata.hyperparameters else DDPGConfig()
        cfg = dataclasses.replace(base, obs_dim=actor.fc1.in_features, action_dim=actor.mu.out_features,
                                  hidden=hidden)
    else:
        raise TypeError(f"save_checkpoint needs a DDPG learner or an Actor, got {type(learner_or_actor).__name__}")
    if len(metadata.obs_layout) != cfg.obs_dim:
        raise CheckpointError(
            f"{path}: obs_layout has {len(metadata.obs_layout)} names but the actor takes {cfg.obs_dim} inputs"
        )
    meta = dataclasses.replace(metadata, hyperparameters=cfg.to_dict())
    payload: dict[str, Any] = {
        "format": CHECKPOINT_FORMAT,
        "kind": "learner" if isinstance(learner_or_actor, DDPG) else "actor",
        "metadata": meta.to_dict(),
        "config": cfg.to_dict(),
        "actor": actor.state_dict(),
    }
    if isinstance(learner_or_actor, DDPG):
        payload.update(
            critic=learner_or_actor.critic.state_dict(),
            actor_target=learner_or_actor.actor_target.state_dict(),
            critic_target=learner_or_actor.critic_target.state_dict(),
            actor_opt=learner_or_actor.actor_opt.state_dict(),
            critic_opt=learner_or_actor.critic_opt.state_dict(),
            updates=learner_or_actor.updates,
        )
    buf = io.BytesIO()
    torch.save(payload, buf)  # in memory first: a full disk is then a plain OSError (ENOSPC), not torch's own
    write_atomic(path, buf.getvalue())
    write_sidecar(path, ActorInference.from_actor(actor), meta)  # inference without torch
    return path


def _read_payload(path: Path) -> dict[str, Any]:
    if path.is_dir():
        raise CheckpointError(f"{path}: is a directory, not a checkpoint file")
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    size = path.stat().st_size
    if size > MAX_CHECKPOINT_BYTES:
        raise CheckpointError(f"{path}: {size} bytes, more than the {MAX_CHECKPOINT_BYTES} a checkpoint may have")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises RuntimeError, EOFError, UnpicklingError, ... on damage
        raise CheckpointError(f"{path}: cannot read checkpoint (truncated or corrupt file?): {exc}") from exc
    if not isinstance(payload, dict):
        raise CheckpointError(f"{path}: not a checkpoint of this project (top level is {type(payload).__name__})")
    missing = [k for k in _REQUIRED_KEYS if k not in payload]
    if missing:
        raise CheckpointError(f"{path}: checkpoint is missing keys {missing}")
    if payload["format"] != CHECKPOINT_FORMAT:
        raise CheckpointError(f"{path}: checkpoint format {payload['format']!r}, this code reads {CHECKPOINT_FORMAT}")
    return payload


def expected_shapes(cfg: DDPGConfig, what: str) -> dict[str, tuple[int, ...]]:
    """The tensor shapes of the actor or critic (``what``) a config implies, without building the network."""
    o, a, (h1, h2) = cfg.obs_dim, cfg.action_dim, cfg.hidden
    if what.startswith("actor"):
        layers = {"fc1": (h1, o), "fc2": (h2, h1), "mu": (a, h2)}
    else:
        layers = {"fc1": (h1, o), "fc2": (h2, h1 + a), "q": (1, h2)}
    shapes: dict[str, tuple[int, ...]] = {}
    for name, (n_out, n_in) in layers.items():
        shapes[f"{name}.weight"], shapes[f"{name}.bias"] = (n_out, n_in), (n_out,)
    return shapes


def _check_state(path: Path, what: str, state: Mapping[str, Any], cfg: DDPGConfig) -> None:
    """Every tensor of ``state`` has the shape the config states (checked before any network is built)."""
    if not isinstance(state, Mapping):
        raise CheckpointError(f"{path}: {what} weights are not a tensor table (got {type(state).__name__})")
    expected = expected_shapes(cfg, what)
    missing = sorted(set(expected) - set(state))
    unexpected = sorted(set(state) - set(expected))
    if missing or unexpected:
        raise CheckpointError(f"{path}: {what} weights: missing {missing}, unexpected {unexpected}")
    for key, shape in expected.items():
        tensor = state[key]
        if not isinstance(tensor, torch.Tensor):
            raise CheckpointError(f"{path}: {what} entry {key!r} is not a tensor")
        got = tuple(tensor.shape)
        if got != shape:
            raise CheckpointError(
                f"{path}: {what} tensor {key!r} has shape {got}, but the config (obs_dim={cfg.obs_dim}, "
                f"action_dim={cfg.action_dim}, hidden={cfg.hidden}) needs {shape}"
            )
        if not tensor.is_floating_point() or not bool(torch.isfinite(tensor).all()):
            raise CheckpointError(f"{path}: {what} tensor {key!r} is not finite floating point")


def _check_layout(path: Path, layout: tuple[str, ...], expected: tuple[str, ...] | None, cfg: DDPGConfig) -> None:
    if len(layout) != cfg.obs_dim:
        raise CheckpointError(f"{path}: obs_layout has {len(layout)} names but the actor takes {cfg.obs_dim} inputs")
    if expected is None or tuple(expected) == layout:
        return
    expected = tuple(expected)
    only_ckpt = [n for n in layout if n not in expected]
    only_exp = [n for n in expected if n not in layout]
    moved = [f"{i}: {a!r} != {b!r}" for i, (a, b) in enumerate(zip(layout, expected, strict=False)) if a != b]
    raise CheckpointError(
        f"{path}: observation layout differs from the expected one: only in checkpoint {only_ckpt}, "
        f"only expected {only_exp}, length {len(layout)} vs {len(expected)}, first differing positions "
        f"{moved[:5]}"
    )


def _load_validated(path: str | os.PathLike[str],
                    expected_obs_layout: tuple[str, ...] | None) -> tuple[dict[str, Any], DDPGConfig, CheckpointMetadata]:
    p = Path(path)
    payload = _read_payload(p)
    try:
        cfg = DDPGConfig.from_dict(payload["config"])
        meta = CheckpointMetadata.from_dict(payload["metadata"])
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"{p}: invalid config or metadata: {exc}") from exc
    _check_state(p, "actor", payload["actor"], cfg)
    _check_layout(p, meta.obs_layout, expected_obs_layout, cfg)
    return payload, cfg, meta


def load_checkpoint(path: str | os.PathLike[str], expected_obs_layout: tuple[str, ...] | None = None,
                    as_inference: bool = True) -> tuple[ActorInference | Actor, CheckpointMetadata]:
    """Load a policy: ``(ActorInference, metadata)`` (or the torch ``Actor`` with ``as_inference=False``).

    Raises :class:`CheckpointError` for a missing / truncated / corrupt file, missing keys, tensor shapes not
    matching the stored config, or an ``obs_layout`` different from ``expected_obs_layout``.
    """
    payload, cfg, meta = _load_validated(path, expected_obs_layout)
    actor = Actor(cfg.obs_dim, cfg.action_dim, cfg.hidden, cfg.final_init)
    actor.load_state_dict(payload["actor"])
    actor.eval()
    return (ActorInference.from_actor(actor) if as_inference else actor), meta


def load_learner(path: str | os.PathLike[str], expected_obs_layout: tuple[str, ...] | None = None,
                 num_threads: int | None = None, flush_subnormals: bool = True) -> tuple[DDPG, CheckpointMetadata]:
    """Resume training from a learner checkpoint (the replay buffer is not stored: it starts empty)."""
    payload, cfg, meta = _load_validated(path, expected_obs_layout)
    p = Path(path)
    if payload["kind"] != "learner":
        raise CheckpointError(f"{p}: holds only an actor (kind {payload['kind']!r}); training cannot resume")
    missing = [k for k in ("critic", "actor_target", "critic_target", "actor_opt", "critic_opt") if k not in payload]
    if missing:
        raise CheckpointError(f"{p}: learner checkpoint is missing keys {missing}")
    for what in ("critic", "actor_target", "critic_target"):
        _check_state(p, what, payload[what], cfg)
    learner = DDPG(cfg, num_threads=num_threads, flush_subnormals=flush_subnormals)
    learner.actor.load_state_dict(payload["actor"])
    learner.critic.load_state_dict(payload["critic"])
    learner.actor_target.load_state_dict(payload["actor_target"])
    learner.critic_target.load_state_dict(payload["critic_target"])
    learner.actor_opt.load_state_dict(payload["actor_opt"])
    learner.critic_opt.load_state_dict(payload["critic_opt"])
    learner.updates = int(payload.get("updates", 0))
    return learner, meta
