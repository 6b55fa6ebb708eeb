"""Training across tracks: the set a run draws from, the draws themselves, the held-out evaluation, and a
short learning test (marker ``learning``) in which the completion rate on held-out tracks rises."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pandas as pd
import pytest
import torch

from agents.ddpg import load_checkpoint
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


def test_expert_laps_unseen_track_near_the_friction_limit() -> None:
    """The privileged expert that teaches the multi-track policy: a clean lap of a held-out track at >= 75 %
    of its friction-limited lap speed."""
    from agents.imitation import Expert, expert_action
    from cosim.dynamics import VehicleParams
    from cosim.env import LoopTrackEnv

    scn = parse_track_set(f"gen:{HELDOUT_SEED0 + 1}")[0]
    env = LoopTrackEnv(scn)
    try:
        env.reset(seed=0)
        assert env.world is not None
        expert = Expert(env.world.track, VehicleParams())
        speeds, info = [], {"laps": 0.0}
        while info["laps"] < 1.0:
            _o, _r, term, trunc, info = env.step(expert_action(env, expert))
            speeds.append(info["speedX"] / 3.6)
            assert not term and not trunc, info["termination"]
    finally:
        env.close()
    from agents.train import _friction_speed

    assert sum(speeds) / len(speeds) >= 0.75 * _friction_speed(scn)


EASY = {"length_m": (500.0, 650.0), "corners": (4, 5), "min_radius_m": (40.0, 60.0), "max_radius_m": (70.0, 90.0),
        "min_straight_m": (20.0, 40.0), "right_turn_share": 0.0, "lanes": 3, "lane_width_m": 3.5}


@pytest.mark.learning
def test_heldout_completion_rises(tmp_path: Path) -> None:
    """Budget: DAgger (agents.imitation, the method of ddpg_multitrack.pt), 2 rounds of 150 steps on each of
    30 generated tracks of an easy family (R >= 40 m, 3 lanes). The untrained actor
    completes no lap on the 3 held-out tracks of that family; afterwards it must complete at least one.
    Like every learning test this CAN fail on a bad draw; it asserts a rise, not a level."""
    from agents.ddpg import ActorInference
    from agents.imitation import dagger, new_actor

    heldout = f"gen:{HELDOUT_SEED0}-{HELDOUT_SEED0 + 2}"
    cfg = TrainConfig(tracks="gen:0-29", heldout=heldout, eval_laps=1.0, family=EASY)
    _rows, before = evaluate_set(ActorInference.from_actor(new_actor(0)), cfg, parse_track_set(heldout, family=EASY),
                                 "heldout", 0)
    dagger("gen:0-29", heldout, tmp_path / "run", rounds=1, steps_per_track=150, seed=0, epochs=8,
           eval_train_tracks=1, family=EASY)
    log = pd.read_parquet(tmp_path / "run" / "log.parquet")
    after = log[(log["kind"] == "eval_set") & (log["set"] == "heldout")]
    print("held-out completion before", before["completion"], "after each round", list(after["completion"]))
    assert before["completion"] == 0.0
    assert after["completion"].iloc[-1] > before["completion"]


def test_lap_metrics_first_lap_before_offroad() -> None:
    from analysis.unseen_tracks import lap_metrics

    t = pd.DataFrame({"time": [0.1, 0.2, 0.3, 0.4, 0.5], "speed": [10.0, 12.0, 14.0, 30.0, 30.0],
                      "laps": [0.3, 0.6, 1.0, 1.1, 1.2], "offroad": [False, False, False, True, False],
                      "e": [0.0, 1.0, -1.0, 5.0, 5.0]})
    m = lap_metrics(t)
    assert m["clean_lap"] and m["speed_mps"] == pytest.approx(12.0) and m["lat_dev_mean_m"] == pytest.approx(2 / 3)
    assert m["lap_time_s"] == pytest.approx(0.3)
    t2 = t.assign(offroad=[False, True, False, False, False])
    m2 = lap_metrics(t2)
    assert not m2["clean_lap"] and m2["speed_mps"] == pytest.approx(10.0)


def test_mirrored_observation_is_the_mirrored_drive() -> None:
    """DAgger's mirror augmentation (agents.imitation.mirrored) against the real sensors: on the oval's
    straight, the car started 0.6 m right of the axis and steering right sees the mirror image of the car
    started 0.6 m left steering left (angle, trackPos, speedY, range finders, wheel spins)."""
    import numpy as np

    from agents.imitation import mirrored
    from cosim.env import LoopTrackEnv

    def drive(offset: float, steer: float) -> np.ndarray:
        env = LoopTrackEnv("oval_empty")
        try:
            obs, _ = env.reset(seed=0, options={"start_s_m": 40.0, "lateral_offset_m": offset, "speed_mps": 15.0})
            rows = [obs]
            for _ in range(15):
                obs, *_rest = env.step(np.array([steer, 0.3], np.float32))
                rows.append(obs)
        finally:
            env.close()
        return np.asarray(rows)

    left, right = drive(0.6, 0.1), drive(-0.6, -0.1)
    assert abs(left[-1, 20]) > 0.05 and abs(left[-1, 0]) > 0.001  # off the axis, turned: a real test
    mo, ma = mirrored(left, np.tile(np.array([0.1, 0.3], np.float32), (len(left), 1)))
    np.testing.assert_allclose(mo, right, atol=2e-3)
    np.testing.assert_allclose(ma[:, 0], -0.1, rtol=1e-6)
    back, _ = mirrored(mo, ma)
    np.testing.assert_allclose(back, left, atol=1e-6)


def test_fine_tune_starts_from_the_given_actor(tmp_path: Path) -> None:
    """``init_actor`` loads the actor and its target; during ``critic_warmup_updates`` only the critic learns,
    so a run that is all warm-up ends with the given actor and target unchanged, and one with fewer warm-up
    updates than updates does not."""
    import numpy as np

    from agents.ddpg import load_learner

    init = "agents/policies/ddpg_multitrack.pt"
    base = dict(tracks="gen:0-1", eval_train_tracks=1, steps=300, seed=0, random_steps=0, learning_starts=100,
                eval_every=0, eval_laps=0.2, log_every=100, checkpoint_every=0, progress=False, episode_s=8.0,
                init_actor=init, eps_start=0.1, eps_end=0.1)
    given, _ = load_checkpoint(init)
    frozen, _ = load_learner(train(TrainConfig(**base, critic_warmup_updates=10**6), tmp_path / "a").checkpoint)
    moved, _ = load_learner(train(TrainConfig(**base, critic_warmup_updates=100), tmp_path / "b").checkpoint)
    assert frozen.updates == moved.updates > 150
    obs = np.random.default_rng(0).normal(0.0, 0.3, (16, 29)).astype(np.float32)
    want = np.array([given(o) for o in obs])
    for learner, same in ((frozen, True), (moved, False)):
        for net in (learner.actor, learner.actor_target):
            got = net(torch.from_numpy(obs)).detach().numpy()
            assert np.allclose(got, want, atol=1e-5) is same
