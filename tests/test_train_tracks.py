"""Training across tracks: the set a run draws from, the draws themselves, the held-out evaluation, and a
short learning test (marker ``learning``) in which the completion rate on held-out tracks rises."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pandas as pd
import pytest

from agents.ddpg import DDPG, load_checkpoint
from agents.track_sets import HELDOUT_SEED0, UNSEEN_COUNT, UNSEEN_SEED0, TrackSampler, parse_track_set
from agents.train import TrackSets, TrainConfig, evaluate_set, shaped_reward, train
from cosim.scenario import ScenarioError
from cosim.suites import load_suite
from cosim.trackgen import GeneratedTrack


def test_track_set_items() -> None:
    scns = parse_track_set("gen:0-2,oval_empty,roadcourse")
    assert [isinstance(s.track, GeneratedTrack) for s in scns] == [True, True, True, False, False]
    assert [s.track.generated.seed for s in scns[:3]] == [0, 1, 2]  # type: ignore[union-attr]
    assert scns[3].name == "oval_empty" and scns[4].track == "roadcourse"
    assert all(s.traffic.vehicle_count(1000.0) == 0 and not s.vehicles for s in scns)
    assert len(parse_track_set("gen:0-1,5,7-8")) == 5
    with pytest.raises(ScenarioError, match="reserved for evaluation"):
        parse_track_set(f"gen:0,{HELDOUT_SEED0}", training=True)
    with pytest.raises(ScenarioError):
        parse_track_set("no_such_scenario_or_track")


def test_unseen_suite_is_disjoint_from_training_seeds() -> None:
    suite = load_suite("unseen_tracks")
    scns = parse_track_set("unseen_tracks")
    assert len(suite.scenarios) == len(scns) == UNSEEN_COUNT
    seeds = [s.track.generated.seed for s in scns]  # type: ignore[union-attr]
    assert seeds == list(range(UNSEEN_SEED0, UNSEEN_SEED0 + UNSEEN_COUNT))
    # the suite's files hold the family's specs exactly (same names, so the same cached nets)
    assert [s.track for s in scns[:3]] == [s.track for s in parse_track_set(f"gen:{UNSEEN_SEED0}-{UNSEEN_SEED0 + 2}")]


def test_sampler_draws_uniformly_and_reproducibly() -> None:
    scns = parse_track_set("gen:0-3,oval_empty")
    a, b = TrackSampler(scns, seed=3), TrackSampler(scns, seed=3)
    draws = [a.draw(k).name for k in range(2000)]
    assert draws == [b.draw(k).name for k in range(2000)]
    assert draws != [TrackSampler(scns, seed=4).draw(k).name for k in range(2000)]
    counts = Counter(draws)
    assert set(counts) == {s.name for s in scns}
    assert all(330 <= c <= 470 for c in counts.values()), counts  # 400 each expected, +-3.5 sigma


def test_shaped_reward_terms() -> None:
    cfg = TrainConfig(side_weight=1.0, track_pos_weight=0.5, terminal_penalty=2.0)
    info = {"speedX": 150.0, "angle": 0.5, "trackPos": 0.4, "termination": ""}
    import math

    paper = math.cos(0.5)
    assert shaped_reward(TrainConfig(), paper, info, False) == paper
    assert shaped_reward(cfg, paper, info, False) == pytest.approx(paper - math.sin(0.5) - 0.2)
    assert shaped_reward(cfg, paper, {**info, "termination": "offroad"}, True) == pytest.approx(
        paper - math.sin(0.5) - 0.2 - 2.0)


def test_training_draws_tracks_as_stated(tmp_path: Path) -> None:
    cfg = TrainConfig(tracks="gen:0-3", heldout=f"gen:{HELDOUT_SEED0}-{HELDOUT_SEED0 + 1}", eval_train_tracks=2,
                      steps=900, seed=5, random_steps=900, learning_starts=800, eval_every=450, eval_laps=1.0,
                      log_every=300, checkpoint_every=0, progress=False, episode_s=8.0)
    res = train(cfg, tmp_path / "run")
    log = pd.read_parquet(res.log_path)
    sets = TrackSets.from_config(cfg)
    ep = log[log["kind"] == "episode"]
    # every episode ran on the track the sampler draws for its number, all from the training set
    assert list(ep["track"]) == [sets.sampler.draw(int(k)).name for k in ep["episode"]]
    assert set(ep["track"]) <= {s.name for s in sets.train} and ep["track"].nunique() >= 3
    held = {s.name for s in sets.heldout}
    assert not set(ep["track"]) & held
    ev = log[log["kind"] == "eval"]
    assert set(ev.loc[ev["set"] == "heldout", "track"]) == held
    assert set(ev.loc[ev["set"] == "train", "track"]) == {s.name for s in sets.train[:2]}
    agg = log[log["kind"] == "eval_set"]
    assert set(agg["set"]) == {"train", "heldout"}
    for col in ("completion", "speed_share", "offroad_share", "speed_mean_mps"):
        assert agg[col].notna().all(), col
    assert {"heldout_completion", "train_completion"} <= set(res.last_eval)
    _actor, meta = load_checkpoint(res.checkpoint)
    assert meta.training_track == "gen:0-3"
    with pytest.raises(ScenarioError, match="also in the training set"):
        TrackSets.from_config(TrainConfig(tracks="gen:0-3", heldout="gen:2"))


EASY = {"length_m": (500.0, 650.0), "corners": (4, 5), "min_radius_m": (45.0, 60.0), "max_radius_m": (70.0, 90.0),
        "min_straight_m": (20.0, 40.0), "right_turn_share": 0.0, "lanes": 3, "lane_width_m": 3.5, "speed_mps": 25.0}


@pytest.mark.learning
def test_heldout_completion_rises(tmp_path: Path) -> None:
    """Budget: 16000 env steps (about 2-3 min here) on 40 generated tracks of an easy family (R >= 45 m,
    3 lanes), with the shipped recipe's exploration and tau 0.01. The untrained policy completes no lap on
    the 4 held-out tracks of the same family; after training it must complete at least one. Like every
    learning test this CAN fail on a bad draw of the budget; it asserts a rise, not a level."""
    cfg = TrainConfig(tracks="gen:0-39", heldout=f"gen:{HELDOUT_SEED0}-{HELDOUT_SEED0 + 3}", eval_train_tracks=2,
                      family=EASY, steps=16000, seed=0, random_steps=5000, learning_starts=1000,
                      eps_decay_steps=40000, eval_every=8000, eval_laps=1.0, log_every=1000, checkpoint_every=0,
                      progress=False, episode_s=40.0, ddpg={"tau": 0.01})
    sets = TrackSets.from_config(cfg)
    _rows, before = evaluate_set(DDPG(cfg.ddpg_config()).act, cfg, sets.heldout, "heldout", cfg.seed)
    res = train(cfg, tmp_path / "run")
    log = pd.read_parquet(res.log_path)
    after = log[(log["kind"] == "eval_set") & (log["set"] == "heldout")]
    print("held-out completion before", before["completion"], "during training", list(after["completion"]))
    assert before["completion"] == 0.0
    assert after["completion"].max() > before["completion"]
