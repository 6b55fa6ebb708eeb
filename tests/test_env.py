"""The gymnasium env over the real world: API checks, reward, ends, rendering."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cosim.env  # noqa: F401 - registers cosim/LoopTrack-v0
from cosim.env import LoopTrackEnv
from cosim.observation import observation_layout


def test_check_env_passes() -> None:
    env = LoopTrackEnv("oval_empty")
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_registered_env_spaces_reward_and_info() -> None:
    env = gym.make("cosim/LoopTrack-v0", scenario="oval_empty")
    try:
        obs, info = env.reset(seed=0)
        assert obs.shape == (len(observation_layout()),) == (29,)
        assert env.action_space.shape == (2,)
        obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.5], dtype=np.float32))
        # reward = speedX * cos(angle) / 150 with speedX in km/h
        assert reward == pytest.approx(info["speedX"] * np.cos(info["angle"]) / 150.0)
        assert 0.0 < reward < 2.0
        assert not terminated and not truncated
        for key in ("angle", "trackPos", "speedX", "track", "wheelSpinVel", "rpm", "laps", "progress_m"):
            assert key in info
        assert info["track"].shape == (19,)
    finally:
        env.close()


def test_opponents_are_appended_on_request() -> None:
    scn = cosim.env.load_scenario("paper_c_close_opponent").with_overrides(
        vehicles=[{"id": "opponent", "ahead_m": 20.0, "lane": 1, "speed_mps": 15.0}]
    )
    env = LoopTrackEnv(scn, opponents=True)
    try:
        obs, _ = env.reset(seed=0)
        assert obs.shape == (29 + 36,)
        opp = obs[29:] * 200.0
        assert opp[18] == pytest.approx(20.0, abs=2.0)  # the opponent 20 m straight ahead
    finally:
        env.close()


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
    env = LoopTrackEnv(cosim.env.load_scenario("oval_empty").with_overrides(duration_s=3.0))
    try:
        obs, info = env.reset(seed=1)
        done = False
        steps = 0
        while not done:
            s = info
            steer = 3.18 * s["angle"] - 2.0 * s["trackPos"]
            obs, _, terminated, truncated, info = env.step(np.array([steer, 0.3], dtype=np.float32))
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
