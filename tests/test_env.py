"""The gymnasium env over the real world: API checks, reward, ends, rendering, config, one simulation per process."""

from __future__ import annotations

import math
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cosim  # noqa: F401 - registers cosim/LoopTrack-v0
from cosim.env import LoopTrackEnv
from cosim.observation import observation_layout
from cosim.scenario import ScenarioError, load_scenario


def _straight_ahead(info: dict) -> np.ndarray:
    return np.array([3.18 * info["angle"] - 2.0 * info["trackPos"], 0.3], dtype=np.float32)


def test_check_env_with_render_check_passes_and_env_stays_usable() -> None:
    env = gym.make("cosim/LoopTrack-v0", scenario="oval_empty", render_mode="rgb_array")
    try:
        check_env(env.unwrapped)  # the render check makes (and closes) a second env from the spec
        obs, info = env.reset(seed=3)
        for _ in range(5):
            obs, _, terminated, _, info = env.step(_straight_ahead(info))
            assert not terminated
        assert env.unwrapped.world.session.running
        assert info["time"] == pytest.approx(0.5)
    finally:
        env.close()


def test_import_cosim_registers_without_loading_the_env() -> None:
    code = ("import sys, cosim, cosim.world; import gymnasium as gym; "
            "assert 'cosim/LoopTrack-v0' in gym.registry; "
            "assert gym.registry['cosim/LoopTrack-v0'].entry_point == 'cosim.env:LoopTrackEnv'; "
            "assert 'cosim.env' not in sys.modules, 'cosim.env loaded'; "
            "assert 'torch' not in sys.modules, 'torch loaded'; "
            "env = gym.make('cosim/LoopTrack-v0'); env.reset(seed=0); env.close(); print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and out.stdout.strip().endswith("ok"), out.stderr


def test_reward_matches_a_hand_computation_from_the_world_state() -> None:
    """The paper's reward speedX cos(angle) / 150, recomputed from the ego's state and the track, not from info."""
    env = LoopTrackEnv("oval_empty")
    try:
        env.reset(seed=0)
        world = env.world
        assert world is not None
        for accel in (0.5, 0.5, 1.0, -0.3):
            _, reward, terminated, _, info = env.step(np.array([0.05, accel], dtype=np.float32))
            st = world.state
            assert st is not None
            heading_error = world.track.project(st.x, st.y, st.yaw).heading_error
            expected = (st.vx * 3.6) * math.cos(heading_error) / 150.0  # vx [m/s] -> km/h
            assert reward == pytest.approx(expected, rel=1e-9, abs=1e-12)
            assert 0.05 < reward < 2.0 and not terminated
        assert info["speed"] == pytest.approx(math.hypot(st.vx, st.vy))
    finally:
        env.close()


def test_configured_collision_penalty_is_paid_once_on_the_collision_step() -> None:
    scn = load_scenario("ext_stopped_vehicle")
    env = LoopTrackEnv(scn, config={"reward": {"collision": 5.0, "lateral": 0.1},
                                    "episode": {"terminate_on_collision": False}})
    try:
        _, info = env.reset(seed=0)
        assert env.opponents  # traffic in the scenario: the opponent sectors are on by default
        crashed_steps = []
        started = 0  # collision events the world's monitor has opened so far
        for _ in range(150):
            _, reward, terminated, truncated, info = env.step(np.array([-2.0 * info["trackPos"], 1.0]))
            world = env.world
            assert world is not None and world.state is not None
            st = world.state
            p = world.track.project(st.x, st.y, st.yaw)
            track_pos = p.e / (0.5 * world.track.width_at(p.s))
            now = len(world.monitor.collisions) + len(world.monitor._open)
            new_collision, started = now > started, now
            expected = st.vx * 3.6 * math.cos(p.heading_error) / 150.0 - 0.1 * abs(track_pos) \
                - (5.0 if new_collision else 0.0)
            assert reward == pytest.approx(expected, rel=1e-9, abs=1e-9)
            if info["crashed"]:
                crashed_steps.append(info["time"])
            if terminated or truncated:
                break
        assert len(crashed_steps) == 1 and info["collisions"] == 1 and started == 1
    finally:
        env.close()


def test_nan_action_is_flagged_and_out_of_range_clipped() -> None:
    env = LoopTrackEnv("oval_empty")
    try:
        env.reset(seed=0)
        _, _, _, _, info = env.step(np.array([np.nan, 0.2]))
        assert info["invalid_action"] and not info["action_clipped"]
        _, _, _, _, info = env.step(np.array([0.0, 7.0]))
        assert info["action_clipped"] and not info["invalid_action"]
        assert env.world is not None and env.world.snapshot is not None and env.world.snapshot.accel == 1.0
    finally:
        env.close()
    strict = LoopTrackEnv("oval_empty", config={"action": {"on_invalid": "raise", "clip": False}})
    try:
        strict.reset(seed=0)
        with pytest.raises(ValueError, match="non-finite"):
            strict.step(np.array([np.nan, 0.0]))
        with pytest.raises(ValueError, match="outside"):
            strict.step(np.array([0.0, 2.0]))
    finally:
        strict.close()


def test_config_error_is_one_line() -> None:
    with pytest.raises(ScenarioError) as err:
        LoopTrackEnv("oval_empty", config={"reward": {"colision": 1.0}})
    assert str(err.value) == "config: reward.colision: unknown key"
    with pytest.raises(ScenarioError, match=r"^config: episode.duration_s: "):
        LoopTrackEnv("oval_empty", config={"episode": {"duration_s": -1}})
    defaults = LoopTrackEnv.default_config()
    assert defaults["reward"] == {"progress": 1.0, "speed": 0.0, "lateral": 0.0, "collision": 0.0, "offroad": 0.0}
    assert defaults["observation"]["opponents"] is None and defaults["gui"] is False


def test_reward_config_is_built_from_the_rules_weights() -> None:
    """One list of reward terms: the env's reward config has exactly the fields and defaults of
    :class:`cosim.rules.RewardWeights`, and gives those weights."""
    import dataclasses

    from cosim import rules
    from cosim.env import EnvConfig, RewardConfig

    weights = {f.name: f.default for f in dataclasses.fields(rules.RewardWeights)}
    assert RewardConfig().model_dump() == weights
    assert EnvConfig().weights() == rules.PAPER_REWARD
    assert EnvConfig.model_validate({"reward": {"lateral": 0.5}}).weights() == rules.RewardWeights(lateral=0.5)


def test_reset_options_set_the_start_and_warn_on_unknown_keys() -> None:
    env = LoopTrackEnv("oval_empty")
    try:
        env.reset(seed=0, options={"start_s_m": 300.0})
        assert env._snap is not None and env._snap.proj.s == pytest.approx(300.0 + 1.0, abs=1.0)
        env.reset(seed=0, options={"speed_mps": 20.0, "lateral_offset_m": 1.0})
        assert env._snap.ego.speed == pytest.approx(20.0, abs=0.5) and env._snap.proj.e == pytest.approx(1.0, abs=0.1)
        with pytest.warns(UserWarning, match="unknown option"):
            env.reset(seed=0, options={"start": 5.0})
        env.reset(seed=0, options={"scenario": {"traffic": {"count": 5}}})
        assert env.world is not None and not env.world.alone
    finally:
        env.close()


def test_registered_env_spaces_and_info() -> None:
    env = gym.make("cosim/LoopTrack-v0", scenario="oval_empty")
    try:
        obs, info = env.reset(seed=0)
        assert obs.shape == (len(observation_layout()),) == (29,)  # empty track: no opponent sectors
        assert env.action_space.shape == (2,)
        obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.5], dtype=np.float32))
        assert not terminated and not truncated
        for key in ("speed", "crashed", "offroad", "collisions", "lap_completed", "rewards", "invalid_action",
                    "angle", "trackPos", "speedX", "track", "wheelSpinVel", "rpm", "laps", "progress_m"):
            assert key in info
        assert set(info["rewards"]) == {"progress", "speed", "lateral", "collision", "offroad"}
        assert info["track"].shape == (19,)
    finally:
        env.close()


def test_opponents_are_appended_in_traffic() -> None:
    scn = load_scenario("paper_c_close_opponent").with_overrides(
        vehicles=[{"id": "opponent", "ahead_m": 20.0, "lane": 1, "speed_mps": 15.0}]
    )
    env = LoopTrackEnv(scn)
    try:
        obs, _ = env.reset(seed=0)
        assert obs.shape == (29 + 36,)
        opp = obs[29:] * 200.0
        assert opp[18] == pytest.approx(20.0, abs=2.0)  # the opponent 20 m straight ahead
    finally:
        env.close()
    assert LoopTrackEnv(scn, config={"observation": {"opponents": False}}).observation_space.shape == (29,)


def test_leaving_the_road_terminates() -> None:
    env = LoopTrackEnv("oval_empty")
    try:
        env.reset(seed=0)
        for _ in range(300):
            _, _, terminated, truncated, info = env.step(np.array([1.0, 0.6], dtype=np.float32))
            if terminated:
                break
        assert terminated and not truncated
        assert "offroad" in info["termination"]
    finally:
        env.close()


def test_time_limit_truncates_not_terminates() -> None:
    env = LoopTrackEnv("oval_empty", config={"episode": {"duration_s": 3.0}})
    try:
        obs, info = env.reset(seed=1)
        done = False
        steps = 0
        while not done:
            obs, _, terminated, truncated, info = env.step(_straight_ahead(info))
            done = terminated or truncated
            steps += 1
        assert truncated and not terminated
        assert steps == 30  # 3 s at 0.1 s per step
    finally:
        env.close()


def test_render_rgb_array_top_down() -> None:
    env = LoopTrackEnv("paper_c_close_opponent", render_mode="rgb_array")
    try:
        env.reset(seed=0)
        frame = env.render()
        assert frame is not None and frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
        red = (frame[..., 0] > 200) & (frame[..., 1] < 80) & (frame[..., 2] < 80)
        assert red.sum() > 20  # the ego is drawn in red
    finally:
        env.close()


# ------------------------------------------------------------------------------------------ one simulation per process
def _rollout(env: gym.Env, seed: int, steps: int) -> np.ndarray:
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        obs, *_ = env.step(np.array([0.0, 0.4], dtype=np.float32))
        out.append(obs)
    return np.stack(out)


SUBPROCESS_ROLLOUT = """
import sys, numpy as np, gymnasium as gym, cosim
env = gym.make("cosim/LoopTrack-v0", scenario="oval_traffic30")
obs, _ = env.reset(seed=int(sys.argv[1])); out = [obs]
for _ in range(20):
    obs, *_ = env.step(np.array([0.0, 0.4], dtype=np.float32)); out.append(obs)
np.save(sys.argv[2], np.stack(out)); env.close()
"""


def test_two_envs_in_one_process_do_not_share_a_simulation(tmp_path) -> None:
    """Each env gets its own SUMO (the second over TraCI); each matches the same env run alone in a process."""
    alone = []
    for seed in (0, 1):
        path = tmp_path / f"alone{seed}.npy"
        subprocess.run([sys.executable, "-c", SUBPROCESS_ROLLOUT, str(seed), str(path)], check=True, timeout=300)
        alone.append(np.load(path))
    vec = gym.vector.SyncVectorEnv([lambda: gym.make("cosim/LoopTrack-v0", scenario="oval_traffic30")] * 2)
    try:
        obs, _ = vec.reset(seed=[0, 1])
        rows = [obs]
        for _ in range(20):
            obs, *_ = vec.step(np.tile(np.array([0.0, 0.4], dtype=np.float32), (2, 1)))
            rows.append(obs)
        together = np.stack(rows)  # (steps, env, obs)
        apis = [e.unwrapped.world.session.sumo_api for e in vec.envs]
    finally:
        vec.close()
    assert apis == ["libsumo", "traci"]
    np.testing.assert_array_equal(together[:, 0], alone[0])
    np.testing.assert_array_equal(together[:, 1], alone[1])
    assert not np.array_equal(alone[0], alone[1])


def test_closing_one_env_leaves_the_other_running() -> None:
    a = LoopTrackEnv("oval_traffic30")
    b = LoopTrackEnv("oval_traffic30")
    try:
        a.reset(seed=0)
        b.reset(seed=0)
        a.close()
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            _, _, _, _, info = b.step(np.array([0.0, 0.3]))
        assert info["time"] == pytest.approx(0.1)
        c = LoopTrackEnv("oval_traffic30")  # libsumo is free again: the next env takes it
        c.reset(seed=0)
        assert c.world is not None and c.world.session.sumo_api == "libsumo"
        c.close()
    finally:
        a.close()
        b.close()
