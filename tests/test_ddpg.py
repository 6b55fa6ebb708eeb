"""DDPG: shapes, bounds, soft update, TD target / critic loss by hand, numpy inference, checkpoints, the
flushing of subnormal floats in updates."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from agents.ddpg import (
    DDPG,
    Actor,
    ActorInference,
    Batch,
    CheckpointError,
    CheckpointMetadata,
    Critic,
    DDPGConfig,
    DDPGController,
    OrnsteinUhlenbeckNoise,
    ReplayBuffer,
    actor_loss,
    count_subnormal,
    critic_loss,
    flushed_subnormals,
    load_checkpoint,
    load_learner,
    save_checkpoint,
    soft_update,
    subnormals_flushed,
    td_target,
)
from cosim.control import Controller
from cosim.sensors import TorcsSensors, empty_opponents

LAYOUT = tuple(f"x{i}" for i in range(29))


def small() -> DDPGConfig:
    return DDPGConfig(obs_dim=5, hidden=(16, 8), batch_size=8, learning_starts=8, buffer_size=50, seed=3)


def meta(layout: tuple[str, ...] = LAYOUT) -> CheckpointMetadata:
    return CheckpointMetadata(obs_layout=layout, obs_normalisation={n: 1.0 for n in layout},
                              training_track="oval", seed=1, steps=123)


def test_paper_defaults() -> None:
    c = DDPGConfig()
    assert c.hidden == (400, 300) and c.actor_lr == 1e-4 and c.critic_lr == 1e-3
    assert c.critic_weight_decay == 0.01 and c.gamma == 0.99 and c.batch_size == 64
    assert c.tau == 0.001 and c.buffer_size == 100_000 and c.ou_theta == 0.15 and c.ou_sigma == 0.2
    assert DDPGConfig.from_dict(c.to_dict()) == c


def test_shapes_and_tanh_bounds() -> None:
    torch.manual_seed(0)
    actor, critic = Actor(29), Critic(29)
    obs = torch.randn(7, 29) * 1e4
    a = actor(obs)
    assert a.shape == (7, 2) and bool((a.abs() <= 1.0).all())
    assert critic(obs, a).shape == (7,)
    assert critic.fc2.in_features == 400 + 2  # the action joins at the second layer


def test_soft_update_maths() -> None:
    src, tgt = nn_pair()
    before = [p.clone() for p in tgt.parameters()]
    soft_update(tgt, src, 0.001)
    for b, s, t in zip(before, src.parameters(), tgt.parameters(), strict=True):
        assert torch.allclose(t, 0.001 * s + 0.999 * b, atol=1e-7)
    soft_update(tgt, src, 1.0)
    assert all(torch.equal(s, t) for s, t in zip(src.parameters(), tgt.parameters(), strict=True))


def nn_pair() -> tuple[Actor, Actor]:
    torch.manual_seed(1)
    return Actor(5, hidden=(16, 8)), Actor(5, hidden=(16, 8))


def constant_critic(value: float) -> Critic:
    c = Critic(5, hidden=(16, 8))
    with torch.no_grad():
        for p in c.parameters():
            p.zero_()
        c.q.bias.fill_(value)
    return c


def test_td_target_and_critic_loss_by_hand() -> None:
    # Q' == 2 everywhere, Q == 1 everywhere; r = [1, 0.5], done = [0, 1], gamma 0.99:
    # y = [1 + 0.99*2, 0.5] = [2.98, 0.5]; loss = ((1-2.98)^2 + (1-0.5)^2)/2 = (3.9204 + 0.25)/2 = 2.0852
    actor_t = Actor(5, hidden=(16, 8))
    obs = torch.randn(2, 5)
    r, done = torch.tensor([1.0, 0.5]), torch.tensor([0.0, 1.0])
    y = td_target(constant_critic(2.0), actor_t, r, obs, done, 0.99)
    assert torch.allclose(y, torch.tensor([2.98, 0.5]))
    loss, q = critic_loss(constant_critic(1.0), constant_critic(2.0), actor_t, obs, torch.zeros(2, 2), r, obs,
                          done, 0.99)
    assert float(loss.detach()) == pytest.approx(2.0852, abs=1e-6)
    assert torch.allclose(q, torch.ones(2))


def test_critic_loss_matches_explicit_formula() -> None:
    torch.manual_seed(2)
    critic, critic_t, actor_t = Critic(5, hidden=(16, 8)), Critic(5, hidden=(16, 8)), Actor(5, hidden=(16, 8))
    s, a, s2 = torch.randn(4, 5), torch.rand(4, 2) * 2 - 1, torch.randn(4, 5)
    r, d = torch.rand(4), torch.tensor([0.0, 1.0, 0.0, 1.0])
    with torch.no_grad():
        y = r + 0.9 * (1 - d) * critic_t(s2, actor_t(s2))
        expected = ((critic(s, a) - y) ** 2).mean()
    loss, _ = critic_loss(critic, critic_t, actor_t, s, a, r, s2, d, 0.9)
    assert float(loss.detach()) == pytest.approx(float(expected), rel=1e-6)
    expected_actor = -float(critic(s, actor_t(s)).mean().detach())
    assert float(actor_loss(actor_t, critic, s).detach()) == pytest.approx(expected_actor, rel=1e-6)


def test_actor_inference_matches_torch() -> None:
    torch.manual_seed(4)
    actor = Actor(29)
    with torch.no_grad():  # make the output layer non-trivial so tanh is exercised
        actor.mu.weight.normal_(0.0, 0.1)
    inf = ActorInference.from_actor(actor)
    obs = np.random.default_rng(0).standard_normal((16, 29)).astype(np.float32)
    with torch.no_grad():
        ref = actor(torch.from_numpy(obs)).numpy()
    np.testing.assert_allclose(inf.batch(obs), ref, atol=1e-5)
    for i in range(16):
        np.testing.assert_allclose(inf(obs[i]), ref[i], atol=1e-5)


def test_live_inference_follows_training() -> None:
    learner = DDPG(small())
    obs = np.ones(5, dtype=np.float32)
    frozen = learner.inference()
    with torch.no_grad():
        learner.actor.mu.bias.add_(0.5)
    with torch.no_grad():
        ref = learner.actor(torch.from_numpy(obs)).numpy()
    np.testing.assert_allclose(learner.act(obs), ref, atol=1e-6)
    assert not np.allclose(frozen(obs), ref)


def test_replay_buffer_ring_and_seeded_sampling() -> None:
    buf = ReplayBuffer(3, 2, 1, seed=7)
    for i in range(5):
        buf.add(np.full(2, i), np.array([i]), float(i), np.full(2, i + 1), i == 4)
    assert len(buf) == 3
    assert sorted(buf.reward.tolist()) == [2.0, 3.0, 4.0]
    b1 = buf.sample(10)
    b2 = ReplayBuffer(3, 2, 1, seed=7)
    for i in range(5):
        b2.add(np.full(2, i), np.array([i]), float(i), np.full(2, i + 1), i == 4)
    np.testing.assert_array_equal(b1.reward, b2.sample(10).reward)
    assert set(b1.reward.tolist()) <= {2.0, 3.0, 4.0}
    with pytest.raises(ValueError, match="empty"):
        ReplayBuffer(3, 2, 1).sample(1)


def test_ou_noise() -> None:
    n = OrnsteinUhlenbeckNoise(2, theta=0.15, sigma=0.0, mu=0.0)
    n.state = np.array([1.0, -2.0])
    np.testing.assert_allclose(n.sample(), [0.85, -1.7])  # x + 0.15*(0 - x)
    a = OrnsteinUhlenbeckNoise(2, seed=5)
    b = OrnsteinUhlenbeckNoise(2, seed=5)
    np.testing.assert_array_equal([a.sample() for _ in range(3)], [b.sample() for _ in range(3)])


def test_act_with_noise_in_bounds() -> None:
    learner = DDPG(small())
    for _ in range(50):
        a = learner.act(np.random.default_rng(0).standard_normal(5), noise=True)
        assert a.shape == (2,) and np.all(np.abs(a) <= 1.0)


def test_update_reduces_critic_loss_on_fixed_batch() -> None:
    cfg = DDPGConfig(seed=0)
    learner = DDPG(cfg)
    rng = np.random.default_rng(0)
    obs = rng.standard_normal((64, 29)).astype(np.float32)
    batch = Batch(obs, rng.uniform(-1, 1, (64, 2)).astype(np.float32), (obs[:, 0] > 0).astype(np.float32) * 2,
                  rng.standard_normal((64, 29)).astype(np.float32), np.zeros(64, np.float32))
    losses = [learner.update(batch)["critic_loss"] for _ in range(200)]
    assert np.mean(losses[-10:]) < 0.2 * losses[0]
    out = learner.update(batch)
    assert set(out) == {"critic_loss", "actor_loss", "q_mean"} and learner.updates == 201


def test_update_from_buffer() -> None:
    learner = DDPG(small())
    rng = np.random.default_rng(1)
    assert not learner.ready()
    for _ in range(10):
        learner.observe(rng.standard_normal(5), rng.uniform(-1, 1, 2), 1.0, rng.standard_normal(5), False)
    assert learner.ready()
    assert np.isfinite(learner.update()["critic_loss"])


def test_flushed_subnormals_is_scoped() -> None:
    """Inside the block float32 arithmetic flushes subnormals; the thread's previous mode comes back after."""
    x = torch.full((4,), 1e-38)
    assert not subnormals_flushed() and count_subnormal(x * 0.01) == 4
    with flushed_subnormals():
        assert subnormals_flushed() and count_subnormal(x * 0.01) == 0
        with flushed_subnormals():
            pass
        assert subnormals_flushed()  # an inner block restores the outer block's mode
    assert not subnormals_flushed() and count_subnormal(x * 0.01) == 4
    threads = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        with flushed_subnormals():
            assert torch.get_num_threads() == 1  # no torch worker thread runs (or starts) in the flushed mode
        assert torch.get_num_threads() == 2
    finally:
        torch.set_num_threads(threads)
    with flushed_subnormals(False):
        assert not subnormals_flushed()
    torch.set_flush_denormal(True)  # a caller's own setting survives the block
    try:
        with flushed_subnormals():
            pass
        assert subnormals_flushed()
    finally:
        torch.set_flush_denormal(False)
    with pytest.raises(RuntimeError), flushed_subnormals():
        raise RuntimeError("restored on errors too")
    assert not subnormals_flushed()


@pytest.mark.parametrize("flush", [True, False])
def test_update_and_subnormal_weights(flush: bool) -> None:
    """The mechanism of the slowdown: critic weights that read a dead ReLU unit get no gradient from the loss,
    only the L2 decay, and stay subnormal under exact arithmetic; a flushing update leaves none. Either
    way the thread's mode is unchanged after the update."""
    learner = DDPG(small(), num_threads=2, flush_subnormals=flush)
    rng = np.random.default_rng(0)
    for _ in range(10):
        learner.observe(rng.standard_normal(5), rng.uniform(-1, 1, 2), 1.0, rng.standard_normal(5), False)
    with torch.no_grad():
        learner.critic.fc1.weight[3].zero_()
        learner.critic.fc1.bias[3] = -1.0  # unit 3 of the first layer never fires
        learner.critic.fc2.weight[:, 3] = 3 * 1.4e-45  # the weights reading it: 3 units of the smallest subnormal
    assert count_subnormal(learner.critic.fc2.weight) == 8
    learner.update()
    assert not subnormals_flushed() and torch.get_num_threads() == 2
    left = sum(count_subnormal(p) for p in learner.critic.parameters())
    assert (left == 0) if flush else (left == 8), left


def test_checkpoint_round_trip(tmp_path: Path) -> None:
    learner = DDPG(DDPGConfig(seed=5))
    with torch.no_grad():
        learner.actor.mu.weight.normal_(0.0, 0.1)
    path = save_checkpoint(tmp_path / "ckpt" / "policy.pt", learner, meta())
    assert not [p for p in path.parent.iterdir() if p.name.endswith(".tmp")]
    policy, m = load_checkpoint(path, expected_obs_layout=LAYOUT)
    obs = np.random.default_rng(3).standard_normal((8, 29)).astype(np.float32)
    np.testing.assert_allclose(policy.batch(obs), learner.inference().batch(obs), atol=1e-7)
    assert m.obs_layout == LAYOUT and m.training_track == "oval" and m.steps == 123
    assert m.hyperparameters["hidden"] == [400, 300] and m.obs_normalisation["x0"] == 1.0
    actor, _ = load_checkpoint(path, as_inference=False)
    assert isinstance(actor, Actor)
    resumed, _ = load_learner(path)
    for a, b in zip(resumed.critic.parameters(), learner.critic.parameters(), strict=True):
        assert torch.equal(a, b)


def test_actor_only_checkpoint(tmp_path: Path) -> None:
    actor = Actor(5, hidden=(16, 8))
    path = save_checkpoint(tmp_path / "a.pt", actor, meta(tuple("abcde")))
    policy, m = load_checkpoint(path)
    assert m.hyperparameters["hidden"] == [16, 8]
    with pytest.raises(CheckpointError, match="only an actor"):
        load_learner(path)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match=r"nope\.pt: no such checkpoint file"):
        load_checkpoint(tmp_path / "nope.pt")


def test_truncated_file(tmp_path: Path) -> None:
    path = save_checkpoint(tmp_path / "p.pt", Actor(29), meta())
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError, match=r"p\.pt: cannot read checkpoint \(truncated or corrupt"):
        load_checkpoint(path)


def test_wrong_obs_layout_names(tmp_path: Path) -> None:
    path = save_checkpoint(tmp_path / "p.pt", Actor(29), meta())
    expected = ("angle",) + LAYOUT[1:]
    with pytest.raises(CheckpointError, match=r"layout differs.*only in checkpoint \['x0'\].*only expected \['angle'\]"):
        load_checkpoint(path, expected_obs_layout=expected)
    swapped = (LAYOUT[1], LAYOUT[0]) + LAYOUT[2:]
    with pytest.raises(CheckpointError, match=r"0: 'x0' != 'x1'"):
        load_checkpoint(path, expected_obs_layout=swapped)


def test_layout_length_checked_on_save(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="3 names but the actor takes 29"):
        save_checkpoint(tmp_path / "p.pt", Actor(29), meta(("a", "b", "c")))


def test_wrong_hidden_sizes(tmp_path: Path) -> None:
    path = save_checkpoint(tmp_path / "p.pt", Actor(29), meta())
    payload = torch.load(path, weights_only=True)
    payload["config"]["hidden"] = [64, 64]
    torch.save(payload, path)
    with pytest.raises(CheckpointError, match=r"actor tensor 'fc1.weight' has shape \(400, 29\).*hidden=\(64, 64\).*\(64, 29\)"):
        load_checkpoint(path)


def test_missing_keys(tmp_path: Path) -> None:
    path = save_checkpoint(tmp_path / "p.pt", Actor(29), meta())
    payload = torch.load(path, weights_only=True)
    del payload["actor"]
    torch.save(payload, path)
    with pytest.raises(CheckpointError, match=r"missing keys \['actor'\]"):
        load_checkpoint(path)
    torch.save({"x": torch.zeros(1)}, path)
    with pytest.raises(CheckpointError, match="missing keys"):
        load_checkpoint(path)


def test_checkpoint_error_is_value_error() -> None:
    assert issubclass(CheckpointError, ValueError)


def test_config_validation() -> None:
    with pytest.raises(ValueError, match="tau"):
        DDPGConfig(tau=0.0)
    with pytest.raises(ValueError, match="hidden"):
        dataclasses.replace(DDPGConfig(), hidden=(400,))


def test_ddpg_controller() -> None:
    actor = Actor(3, hidden=(8, 4))
    policy = ActorInference.from_actor(actor)

    def obs_fn(s: TorcsSensors) -> np.ndarray:
        return np.array([s.angle, s.track_pos, s.speed_x / 200.0])

    ctl = DDPGController(policy, obs_fn)
    assert isinstance(ctl, Controller) and ctl.name == "ddpg" and ctl.requirements.sumo_drives is False
    s = TorcsSensors(angle=0.1, track_pos=np.nan, track=np.full(19, 200.0), opponents=empty_opponents(),
                     speed_x=50.0, speed_y=0.0, speed_z=0.0, rpm=3000.0, wheel_spin_vel=np.zeros(4), gear=2)
    cmd = ctl.act(s)
    ref = policy(np.array([0.1, 0.0, 0.25], dtype=np.float32))
    assert cmd.steer == pytest.approx(float(ref[0])) and cmd.components["tau_l"] == pytest.approx(float(ref[1]))
    assert cmd.components["invalid_obs"] == 1.0
