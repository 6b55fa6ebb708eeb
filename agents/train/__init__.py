"""Train the DDPG driving policy on empty looped tracks (``cosim train``).

The learner (:mod:`agents.ddpg`) keeps the paper's hyperparameters (400-300 MLPs, actor lr 1e-4, critic lr
1e-3 with L2 0.01, gamma 0.99, batch 64, tau 0.001, buffer 1e5, OU theta 0.15 sigma 0.2). One module per role:

* :mod:`~agents.train.config` -- :class:`TrainConfig`, everything a run depends on;
* :mod:`~agents.train.exploration` -- ``eps * (OU + throttle bias)`` and the per-episode env seeds;
* :mod:`~agents.train.tracks` -- the training set drawn per episode and the sets evaluated;
* :mod:`~agents.train.evaluation` -- greedy episodes (no noise) and how evaluations rank;
* :mod:`~agents.train.checkpoints` -- the learner at the start (new, fine-tuned or resumed) and the run's files;
* :mod:`~agents.train.trainer` -- :class:`Trainer`: ``learn()`` loops ``collect()`` (one env step, the
  transition stored; a time-limit truncation with done = 0), ``update()`` (``updates_per_step`` learner
  updates, once the buffer holds ``learning_starts``), ``evaluate()`` every ``eval_every`` steps (its own
  SUMO; a seed gives the same training however often it evaluates; the best is kept as ``best.pt``) and
  ``checkpoint()`` every ``checkpoint_every`` steps and at the end; :func:`train` runs it;
* :mod:`~agents.train.cli` -- the ``cosim train`` subcommand.

Deviations from the paper, for training speed on a small CPU, each a :class:`TrainConfig` field that can be
switched off: ``random_start`` (episodes start anywhere on the loop), ``episode_s`` (episodes cut, bootstrapped),
``random_steps`` (pure exploration before the actor acts), ``throttle_bias`` / ``brake_prob`` (exploration
biased to the throttle with random brake blocks, as in gym_torcs DDPG examples), ``eps_start`` -> ``eps_end``
(the noise scale decays linearly), ``updates_per_step`` (the paper: 1), and the reward shaping
(:class:`cosim.rules.RewardShaping`, off by default). Learner updates flush subnormal floats to 0 by default
(:func:`agents.ddpg.flushed_subnormals`); ``exact_subnormals`` is the exact path ``ddpg_oval.pt`` was trained with.

The log (``log.parquet``) has rows of kind ``episode`` (return, length, laps, termination, ...), ``window``
(every ``log_every`` steps: mean Q of the sampled batches, the paper's Figure 4 "average Q", losses, rates and
the shares of wall time in env and learner), ``eval`` and, across tracks, ``eval_set``.
"""

from agents.train.checkpoints import BEST_NAME, CKPT_NAME, FINAL_NAME, LOG_NAME, SUMMARY_NAME, code_version
from agents.train.cli import _train_config as _train_config
from agents.train.cli import add_train_command, cmd_train
from agents.train.config import TrainConfig
from agents.train.evaluation import _friction_speed as _friction_speed
from agents.train.evaluation import evaluate, evaluate_set
from agents.train.exploration import Exploration
from agents.train.tracks import TrackSets
from agents.train.trainer import Trainer, TrainResult, shaped_reward, train

__all__ = [
    "BEST_NAME", "CKPT_NAME", "FINAL_NAME", "LOG_NAME", "SUMMARY_NAME", "Exploration", "TrackSets", "TrainConfig",
    "TrainResult", "Trainer", "add_train_command", "cmd_train", "code_version", "evaluate", "evaluate_set",
    "shaped_reward", "train",
]
