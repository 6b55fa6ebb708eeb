"""A run's files: the learner (new, fine-tuned from an actor, or resumed from a checkpoint with its log),
checkpoint metadata, and atomic writes of the log and the summary."""

from __future__ import annotations

import json
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import torch

from agents.ddpg import DDPG, CheckpointMetadata, load_checkpoint, load_learner
from agents.train.config import TrainConfig
from cosim import __version__ as COSIM_VERSION
from cosim.io import write_atomic
from cosim.observation import normalisation, observation_layout

LOG_NAME = "log.parquet"
CKPT_NAME = "checkpoint.pt"
BEST_NAME = "best.pt"
FINAL_NAME = "final.pt"
SUMMARY_NAME = "summary.json"


def code_version() -> str:
    """``cosim.__version__`` plus the git commit (and ``-dirty``) when run from a git checkout."""
    root = Path(__file__).resolve().parents[2]
    if not (root / ".git").exists():  # an installed package (a venv inside a checkout is not the checkout)
        return COSIM_VERSION
    try:
        commit = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=root, capture_output=True,
                                text=True, timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, timeout=5, check=True).stdout.strip()
        return f"{COSIM_VERSION}+g{commit}{'-dirty' if dirty else ''}"
    except (OSError, subprocess.SubprocessError):
        return COSIM_VERSION


def metadata(cfg: TrainConfig, learner: DDPG, step: int, extra: dict[str, Any]) -> CheckpointMetadata:
    """The metadata saved with a learner checkpoint at env step ``step`` (``extra``: the run's progress)."""
    return CheckpointMetadata(
        obs_layout=observation_layout(), obs_normalisation=normalisation(),
        hyperparameters=learner.config.to_dict(), training_track=cfg.tracks or cfg.track, seed=cfg.seed, steps=step,
        code_version=code_version(), extra={"train_config": cfg.to_dict(), **extra},
    )


@dataclass
class Start:
    """Where a run segment starts: its learner and, after a resume, the progress saved with the checkpoint."""

    learner: DDPG
    step: int = 0
    wall_offset: float = 0.0
    episode: int = 0
    first_clean: tuple[float, int] | None = None  # (wall time [s], step) of the first clean evaluation
    best_eval: dict[str, Any] = field(default_factory=dict)
    rows: list[dict[str, Any]] = field(default_factory=list)  # the log so far


def new_start(cfg: TrainConfig) -> Start:
    """A fresh learner; with ``init_actor``, its actor and actor target loaded from that checkpoint."""
    learner = DDPG(cfg.ddpg_config(), num_threads=cfg.num_threads, flush_subnormals=not cfg.exact_subnormals)
    if cfg.init_actor:
        init, _meta = load_checkpoint(cfg.init_actor, expected_obs_layout=observation_layout(), as_inference=False)
        assert isinstance(init, torch.nn.Module)
        learner.actor.load_state_dict(init.state_dict())
        learner.actor_target.load_state_dict(init.state_dict())
    return Start(learner)


def resumed_start(cfg: TrainConfig, resume: Path, out: Path) -> Start:
    """The learner of checkpoint ``resume`` and the progress saved with it; the log is read from beside the
    checkpoint, else from ``out``, up to the checkpoint's step."""
    learner, meta = load_learner(resume, expected_obs_layout=observation_layout(), num_threads=cfg.num_threads,
                                 flush_subnormals=not cfg.exact_subnormals)
    start = Start(learner, step=int(meta.steps))
    ex = meta.extra or {}
    start.wall_offset = float(ex.get("wall_s", 0.0))
    start.episode = int(ex.get("episodes", 0))
    if ex.get("first_clean_lap_wall_s") is not None:
        start.first_clean = (float(ex["first_clean_lap_wall_s"]), int(ex["first_clean_lap_step"]))
    start.best_eval = dict(ex.get("best_eval") or {})
    for log_path in (Path(resume).parent / LOG_NAME, out / LOG_NAME):
        if log_path.is_file():
            prev = pd.read_parquet(log_path)
            start.rows = prev[prev["step"] <= start.step].to_dict("records")
            break
    return start


def write_json_atomic(obj: Any, path: Path) -> None:
    """``obj`` as indented JSON (non-JSON values as their str), written atomically."""
    write_atomic(path, json.dumps(obj, indent=2, default=str))
