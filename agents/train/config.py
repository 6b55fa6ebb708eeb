"""What a training run depends on: :class:`TrainConfig` (with the seed, it fixes the run)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from agents.ddpg import DDPGConfig
from cosim.rules import RewardShaping


@dataclass(frozen=True)
class TrainConfig:
    """Everything a training run depends on (with the seed, it fixes the run)."""

    track: str = "oval_empty"
    """Training scenario (an empty-track scenario name or .toml path)."""
    steps: int = 100_000
    """Total env steps (control steps of the scenario's step length, 0.1 s) to train for."""
    seed: int = 0
    """Seeds torch, numpy, the replay buffer, the OU noise and every env reset."""
    random_start: bool = True
    """Start each training episode at a uniformly random position along the loop (deviation, for speed)."""
    episode_s: float = 60.0
    """Cut training episodes after this many simulated seconds (truncation, bootstrapped); 0 = the scenario's
    duration (deviation, for speed)."""
    random_steps: int = 3_000
    """Initial steps of pure exploration (OU + throttle bias, actor unused)."""
    learning_starts: int = 1_000
    """Transitions in the buffer before the first update (also after a resume: the buffer is not saved)."""
    updates_per_step: float = 1.0
    """Learner updates per env step (the paper: 1); fractional values accumulate."""
    throttle_bias: float = 0.4
    """Mean added to the accel exploration noise (scaled by eps like the noise)."""
    brake_prob: float = 0.02
    """Per step, probability to start a brake block (the bias becomes -throttle_bias)."""
    brake_block: int = 10
    """Length of a brake block in steps."""
    eps_start: float = 1.0
    """Exploration noise scale at the start."""
    eps_end: float = 0.1
    """Exploration noise scale after ``eps_decay_steps``."""
    eps_decay_steps: int = 60_000
    """Steps over which the noise scale decays linearly."""
    eval_every: int = 5_000
    """Env steps between greedy evaluations (0 = only at the end)."""
    eval_duration_s: float = 0.0
    """Simulated length of an evaluation episode; 0 = the scenario's duration."""
    log_every: int = 1_000
    """Env steps per logged update window."""
    checkpoint_every: int = 10_000
    """Env steps between learner checkpoints (always one at the end)."""
    reuse_sumo: bool = True
    """Restart episodes inside the running SUMO simulation on empty tracks (:meth:`cosim.world.World.restart_episode`)."""
    num_threads: int = 1
    """torch intra-op threads; learner updates that flush subnormals (the default) run on one thread whatever
    this says (:func:`agents.ddpg.flushed_subnormals`)."""
    exact_subnormals: bool = False
    """Learner updates with exact IEEE subnormal arithmetic (the path ``ddpg_oval.pt`` was trained with, much
    slower); False: subnormals flushed to 0, the same method on another seeded, deterministic float path."""
    progress: bool = True
    """Show a tqdm progress bar."""
    ddpg: dict[str, Any] = dataclasses.field(default_factory=dict)
    """Overrides of :class:`agents.ddpg.DDPGConfig` (empty = the paper's hyperparameters)."""
    # -- training across tracks (agents.track_sets); all empty = the single track above
    tracks: str = ""
    """Training set, e.g. ``gen:0-499,oval_empty``: each episode draws one of them (empty = ``track`` alone)."""
    heldout: str = ""
    """Held-out set evaluated every ``eval_every`` steps, e.g. ``gen:100000-100019`` (empty = none)."""
    eval_train_tracks: int = 5
    """With a training set: also evaluate on its first this many tracks (the completion rate beside the
    held-out one)."""
    family: dict[str, Any] = dataclasses.field(default_factory=dict)
    """Overrides of the generated-track family (:data:`cosim.trackgen.FAMILY_DEFAULT`) for ``gen:`` items."""
    eval_laps: float = 0.0
    """Stop a greedy evaluation after this many laps (0 = drive the evaluation's whole duration)."""
    max_wall_s: float = 0.0
    """Stop training (at an episode's end) once this much wall time has passed, evaluations included
    (0 = no limit; ``steps`` still bounds the run)."""
    # -- reward shaping (deviation; all 0 = the paper's reward): the weights of cosim.rules.RewardShaping
    side_weight: float = 0.0
    """:attr:`cosim.rules.RewardShaping.side`: subtract ``side_weight * speedX*|sin(angle)|/150``."""
    track_pos_weight: float = 0.0
    """:attr:`cosim.rules.RewardShaping.track_pos`: subtract ``track_pos_weight * speedX*|trackPos|/150``."""
    terminal_penalty: float = 0.0
    """:attr:`cosim.rules.RewardShaping.terminal`: subtract this once when an episode ends off the road or
    facing backwards."""
    # -- fine-tuning a given actor (e.g. the DAgger policy); empty / 0 = the paper's random initialisation
    init_actor: str = ""
    """Checkpoint whose actor initialises the actor and its target (not with ``--resume``)."""
    critic_warmup_updates: int = 0
    """The first this many learner updates train the critic only (the actor and its target stay as given)."""

    def __post_init__(self) -> None:
        if self.steps < 0:
            raise ValueError(f"TrainConfig.steps must be >= 0, got {self.steps}")
        if self.updates_per_step < 0:
            raise ValueError(f"TrainConfig.updates_per_step must be >= 0, got {self.updates_per_step}")
        DDPGConfig.from_dict(self.ddpg)  # fails early on unknown keys
        if self.eval_laps < 0:
            raise ValueError(f"TrainConfig.eval_laps must be >= 0, got {self.eval_laps}")
        if self.critic_warmup_updates < 0:
            raise ValueError(f"TrainConfig.critic_warmup_updates must be >= 0, got {self.critic_warmup_updates}")

    def ddpg_config(self) -> DDPGConfig:
        d = {"seed": self.seed, "learning_starts": self.learning_starts, **self.ddpg}
        return DDPGConfig.from_dict(d)

    def shaping(self) -> RewardShaping:
        """The reward shaping of this run (:class:`cosim.rules.RewardShaping`; all 0 = the paper's reward)."""
        return RewardShaping(side=self.side_weight, track_pos=self.track_pos_weight, terminal=self.terminal_penalty)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)
