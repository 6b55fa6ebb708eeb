"""``cosim train``: the subcommand's options (:func:`add_train_command`) and what it runs (:func:`cmd_train`)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from agents.train.checkpoints import CKPT_NAME
from agents.train.config import TrainConfig
from agents.train.trainer import TrainResult, train
from cosim import cliargs
from cosim.scenario import ScenarioError


def cmd_train(args: argparse.Namespace) -> int:
    """``cosim train``: bad arguments are one line and exit 2 before anything runs; a full disk or a folder
    that cannot be written mid-run is one line and exit 1, with the last checkpoint kept."""
    from agents.ddpg import CheckpointError
    from cosim.runner import check_writable

    try:
        ddpg_over = json.loads(args.ddpg) if args.ddpg else {}
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"--ddpg: not JSON ({exc.msg} at character {exc.pos})") from None
    if not isinstance(ddpg_over, dict):
        raise CheckpointError(f"--ddpg: expected a JSON object like '{{\"batch_size\": 64}}' (got {args.ddpg!r})")
    try:
        cfg = _train_config(args, ddpg_over)
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"cosim train: {exc}") from None
    check_writable(Path(args.out))
    try:
        res = train(cfg, Path(args.out), resume=Path(args.resume) if args.resume else None)
    except OSError as exc:
        kept = Path(args.out) / CKPT_NAME
        print(f"cosim: error: writing to {args.out} failed: {exc.strerror or exc}; the last checkpoint is "
              f"{kept if kept.is_file() else 'not written yet'} (free space, then --resume {kept})", file=sys.stderr)
        return 1
    return _report(res)


def _train_config(args: argparse.Namespace, ddpg_over: dict[str, Any]) -> TrainConfig:
    return TrainConfig(
        track=args.track, steps=args.steps, seed=args.seed, random_start=not args.fixed_start,
        episode_s=args.episode_s, random_steps=args.random_steps, learning_starts=args.learning_starts,
        updates_per_step=args.updates_per_step, throttle_bias=args.throttle_bias, brake_prob=args.brake_prob,
        eps_start=args.eps_start, eps_end=args.eps_end, eps_decay_steps=args.eps_decay_steps,
        eval_every=args.eval_every, log_every=args.log_every, checkpoint_every=args.checkpoint_every,
        num_threads=args.num_threads, exact_subnormals=args.exact_subnormals, reuse_sumo=not args.slow_reset,
        progress=not args.no_progress, ddpg=ddpg_over,
        **_multitrack_args(args),
    )


def _report(res: TrainResult) -> int:
    fc = f"{res.first_clean_lap_wall_s:.0f} s (step {res.first_clean_lap_step})" if res.first_clean_lap_wall_s \
        is not None else "never"
    print(f"steps {res.steps}  updates {res.updates}  wall {res.wall_s:.0f} s  updates/s {res.updates_per_s:.0f}  "
          f"env share {res.env_share:.1%}  learn share {res.learn_share:.1%}  first clean lap {fc}")
    print(f"last eval: {res.last_eval}")
    print(f"best eval: {res.best_eval}")
    print(f"wrote {res.checkpoint}, {res.best_checkpoint}, {res.log_path}")
    return 0


def _multitrack_args(args: argparse.Namespace) -> dict[str, Any]:
    """The TrainConfig fields of training across tracks and of reward shaping, from the CLI."""
    family = json.loads(args.family) if args.family else {}
    if not isinstance(family, dict):
        raise ScenarioError("--family", "family", f"expected a JSON object (got {args.family!r})")
    return {"tracks": args.tracks, "heldout": args.heldout, "eval_train_tracks": args.eval_train_tracks,
            "family": {k: tuple(v) if isinstance(v, list) else v for k, v in family.items()},
            "eval_laps": args.eval_laps, "max_wall_s": args.max_wall_s, "side_weight": args.side_weight,
            "track_pos_weight": args.track_pos_weight, "terminal_penalty": args.terminal_penalty,
            "init_actor": str(args.init_actor or ""), "critic_warmup_updates": args.critic_warmup}


def _add_multitrack_options(p: argparse.ArgumentParser, d: TrainConfig) -> None:
    g = p.add_argument_group("training across tracks and reward shaping")
    g.add_argument("--tracks", default=d.tracks,
                   help="training set drawn per episode, e.g. gen:0-499,oval_empty (see agents.track_sets)")
    g.add_argument("--heldout", default=d.heldout, help="held-out set evaluated during training, e.g. gen:100000-100019")
    g.add_argument("--eval-train-tracks", type=int, default=d.eval_train_tracks,
                   help="training tracks evaluated beside the held-out set (default %(default)s)")
    g.add_argument("--family", default="", help='generated-track family overrides, JSON, e.g. \'{"min_radius_m": [10, 20]}\'')
    g.add_argument("--eval-laps", type=float, default=d.eval_laps, help="stop evaluations after this many laps")
    g.add_argument("--max-wall-s", type=float, default=d.max_wall_s,
                   help="stop training after this much wall time [s], evaluations included (0 = no limit)")
    g.add_argument("--side-weight", type=float, default=d.side_weight)
    g.add_argument("--track-pos-weight", type=float, default=d.track_pos_weight)
    g.add_argument("--terminal-penalty", type=float, default=d.terminal_penalty)
    g.add_argument("--init-actor", type=Path, default=None,
                   help="fine-tune: initialise the actor (and its target) from this checkpoint, e.g. the DAgger policy")
    g.add_argument("--critic-warmup", type=cliargs.nonneg_int, default=d.critic_warmup_updates,
                   help="fine-tune: the first this many updates train the critic only (default %(default)s)")


def add_train_command(sub: argparse._SubParsersAction) -> None:
    """Register ``cosim train`` on the CLI's subparsers."""
    d = TrainConfig()
    p = sub.add_parser("train", help="train the DDPG policy on an empty looped track")
    p.add_argument("--track", default=d.track, help="training scenario (default %(default)s)")
    p.add_argument("--steps", type=cliargs.nonneg_int, default=d.steps, help="total env steps (default %(default)s)")
    p.add_argument("--seed", type=cliargs.seed, default=d.seed)
    p.add_argument("--out", type=Path, required=True, help="output folder (checkpoints, log.parquet)")
    p.add_argument("--resume", type=Path, default=None, help="learner checkpoint to continue from")
    p.add_argument("--fixed-start", action="store_true", help="always start at the scenario's start")
    p.add_argument("--episode-s", type=cliargs.nonneg_float, default=d.episode_s, help="training episode cut [s], 0 = scenario's")
    p.add_argument("--random-steps", type=cliargs.nonneg_int, default=d.random_steps)
    p.add_argument("--learning-starts", type=cliargs.nonneg_int, default=d.learning_starts)
    p.add_argument("--updates-per-step", type=cliargs.nonneg_float, default=d.updates_per_step)
    p.add_argument("--throttle-bias", type=cliargs.unit_float, default=d.throttle_bias)
    p.add_argument("--brake-prob", type=cliargs.unit_float, default=d.brake_prob)
    p.add_argument("--eps-start", type=cliargs.nonneg_float, default=d.eps_start)
    p.add_argument("--eps-end", type=cliargs.nonneg_float, default=d.eps_end)
    p.add_argument("--eps-decay-steps", type=cliargs.nonneg_int, default=d.eps_decay_steps)
    p.add_argument("--eval-every", type=cliargs.nonneg_int, default=d.eval_every)
    p.add_argument("--log-every", type=cliargs.positive_int, default=d.log_every)
    p.add_argument("--checkpoint-every", type=cliargs.nonneg_int, default=d.checkpoint_every)
    p.add_argument("--num-threads", type=cliargs.threads, default=d.num_threads)
    p.add_argument("--exact-subnormals", action="store_true",
                   help="exact IEEE subnormal floats in the learner updates (how ddpg_oval.pt was trained; "
                        "10-20x slower after a few thousand updates); default: flushed to 0")
    p.add_argument("--slow-reset", action="store_true", help="restart SUMO at every episode")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--ddpg", default="", help='JSON overrides of DDPGConfig, e.g. \'{"batch_size": 64}\'')
    _add_multitrack_options(p, d)
    p.set_defaults(func=cmd_train)
