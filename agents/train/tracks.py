"""The tracks of a run: the training set (one scenario drawn per episode) and the sets evaluated during it."""

from __future__ import annotations

from dataclasses import dataclass

from agents.track_sets import TrackSampler, parse_track_set
from agents.train.config import TrainConfig
from cosim.scenario import Scenario, ScenarioError, load_scenario


@dataclass
class TrackSets:
    """The training set (one scenario drawn per episode), and what is evaluated during training."""

    train: list[Scenario]
    heldout: list[Scenario]
    sampler: TrackSampler
    multi: bool  # a set rather than the single ``cfg.track``

    @classmethod
    def from_config(cls, cfg: TrainConfig) -> TrackSets:
        family = dict(cfg.family) or None
        if cfg.tracks:
            train = parse_track_set(cfg.tracks, family=family, source="--tracks", training=True)
        else:
            train = [load_scenario(cfg.track)]
        heldout = parse_track_set(cfg.heldout, family=family, source="--heldout") if cfg.heldout else []
        clash = {str(s.track) for s in train} & {str(s.track) for s in heldout}
        if clash:
            raise ScenarioError("--heldout", "heldout", f"tracks also in the training set: {sorted(clash)[:3]}")
        return cls(train, heldout, TrackSampler(train, cfg.seed), bool(cfg.tracks or cfg.heldout))

    def eval_sets(self, cfg: TrainConfig) -> dict[str, list[Scenario]]:
        """Name -> scenarios evaluated every ``eval_every`` steps: some training tracks and the held-out set."""
        sets = {"train": self.train[: max(cfg.eval_train_tracks, 1)]}
        if self.heldout:
            sets["heldout"] = self.heldout
        return sets
