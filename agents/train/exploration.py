"""Exploration during training: the paper's OU noise plus a throttle bias with random brake blocks, and the
per-episode env seeds."""

from __future__ import annotations

import numpy as np

from agents.ddpg import DDPGConfig, OrnsteinUhlenbeckNoise
from agents.train.config import TrainConfig


def episode_seed(seed: int, episode: int) -> int:
    """The env reset seed of training episode ``episode`` of a run seeded with ``seed``."""
    return (int(seed) * 1_000_003 + int(episode) * 7_919 + 17) % (2**31 - 1)


class Exploration:
    """``eps * (OU noise + bias)``: the paper's OU process plus a throttle bias with random brake blocks.

    The bias on the accel action is ``+throttle_bias``; with probability ``brake_prob`` per step it flips to
    ``-throttle_bias`` for ``brake_block`` steps (so the critic sees braking too). ``eps`` decays linearly from
    ``eps_start`` to ``eps_end`` over ``eps_decay_steps``.
    """

    def __init__(self, cfg: TrainConfig, ddpg_cfg: DDPGConfig, rng: np.random.Generator) -> None:
        self.cfg = cfg
        self.rng = rng
        self.ou = OrnsteinUhlenbeckNoise(ddpg_cfg.action_dim, ddpg_cfg.ou_theta, ddpg_cfg.ou_sigma,
                                         ddpg_cfg.ou_mu, ddpg_cfg.ou_dt, seed=int(rng.integers(2**31 - 1)))
        self.brake_left = 0

    def reset(self) -> None:
        self.ou.reset()
        self.brake_left = 0

    def eps(self, step: int) -> float:
        c = self.cfg
        if c.eps_decay_steps <= 0:
            return c.eps_end
        frac = min(1.0, step / c.eps_decay_steps)
        return c.eps_start + frac * (c.eps_end - c.eps_start)

    def sample(self, step: int) -> np.ndarray:
        n = self.ou.sample()
        if self.brake_left > 0:
            self.brake_left -= 1
            bias = -self.cfg.throttle_bias
        else:
            if self.rng.random() < self.cfg.brake_prob:
                self.brake_left = self.cfg.brake_block
            bias = self.cfg.throttle_bias
        n[1] += bias
        return (self.eps(step) * n).astype(np.float32)
