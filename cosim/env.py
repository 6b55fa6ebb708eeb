"""``cosim/LoopTrack-v0``: a thin gymnasium layer over :class:`cosim.world.World`.

* observation: the TORCS sensors normalised as gym_torcs does (``cosim.observation``); opponents excluded
  by default (``opponents=True`` appends the 36 sectors);
* action: Box([-1, 1]^2) = (steer, accel), steer +1 = full left, accel < 0 brakes;
* reward: ``speedX * cos(angle) / 150`` with speedX in km/h (the paper's speed along the track axis);
* terminated: off the road, facing backwards (cos(angle) < 0), a collision, or less than 5 km/h of
  progress after the warm-up; truncated: the scenario's time limit;
* ``info``: raw sensor values, events, progress and laps;
* ``render_mode="rgb_array"``: a top-down view of the track, the ego (red) and traffic (blue).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from agents.base import Requirements
from cosim.observation import gym_torcs_sensors, observation_layout, observation_vector
from cosim.scenario import Scenario, load_scenario
from cosim.sensors import Sensor
from cosim.tracks import load_track
from cosim.world import Snapshot, World

REWARD_SCALE_KMH = 150.0
NO_PROGRESS_KMH = 5.0
OBS_BOUND = 10.0  # normalised observations are clipped to [-10, 10] (in range they are within about [-1, 3])


class LoopTrackEnv(gym.Env[np.ndarray, np.ndarray]):
    """Drive the ego round a looped SUMO track. See the module docstring for spaces, reward and ends."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        scenario: Scenario | str | Path = "oval_empty",
        *,
        opponents: bool = False,
        focus: bool = False,
        random_start: bool = False,
        warmup_s: float = 5.0,
        terminate_on_collision: bool = True,
        reuse_sumo: bool = True,
        render_mode: str | None = None,
        sensors: Sequence[Sensor] | None = None,
    ) -> None:
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        self.opponents, self.focus, self.random_start = opponents, focus, random_start
        self.warmup_s = warmup_s
        self.terminate_on_collision = terminate_on_collision
        self.reuse_sumo = reuse_sumo
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r} not supported (only 'rgb_array')")
        self.render_mode = render_mode
        # the observation's sensors: ``sensors`` when given, else the authors' set (+ focus, + opponents)
        self.sensors = tuple(sensors) if sensors is not None else gym_torcs_sensors(focus, opponents)
        self.layout = observation_layout(self.sensors)
        self.observation_space = gym.spaces.Box(-OBS_BOUND, OBS_BOUND, shape=(len(self.layout),), dtype=np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.world: World | None = None
        self._snap: Snapshot | None = None
        self._renderer: Any = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        """New episode. On a track with no other vehicle the running simulation is reused
        (:meth:`World.restart_episode`, identical to a restart); otherwise SUMO restarts with the seed."""
        super().reset(seed=seed)
        sumo_seed = int(seed) if seed is not None else int(self.np_random.integers(0, 2**31 - 1))
        scn = self.scenario
        start = scn.ego.start_s_m
        if self.random_start:
            start = float(self.np_random.uniform(0.0, load_track(scn.track, scn.loop_edges).length))
        if self.world is not None and self.world.alone and self.reuse_sumo:
            self._snap = self.world.restart_episode(start)
        else:
            if self.world is not None:
                self.world.close()
            if start != scn.ego.start_s_m:
                scn = scn.with_overrides(ego={**scn.ego.model_dump(), "start_s_m": start})
            self.world = World(scn, seed=sumo_seed, requirements=Requirements(sensors=self.sensors))
            self._snap = self.world.reset()
        return self._obs(self._snap), self._info(self._snap)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        if self.world is None or self._snap is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(action, dtype=np.float64).reshape(2)
        snap = self.world.step(float(a[0]), float(a[1]))
        self._snap = snap
        s = snap.sensors
        along_kmh = s.speed_x * math.cos(s.angle)
        reward = along_kmh / REWARD_SCALE_KMH
        reasons = []
        if snap.offroad:
            reasons.append("offroad")
        if math.cos(s.angle) < 0:
            reasons.append("backwards")
        if snap.new_collision and self.terminate_on_collision:
            reasons.append("collision")
        if snap.time > self.warmup_s and along_kmh < NO_PROGRESS_KMH:
            reasons.append("no_progress")
        terminated = bool(reasons)
        truncated = not terminated and snap.time >= self.scenario.duration_s - 1e-9
        info = self._info(snap)
        info["termination"] = ",".join(reasons)
        return self._obs(snap), float(reward), terminated, truncated, info

    def _obs(self, snap: Snapshot) -> np.ndarray:
        obs = observation_vector(snap.sensors, self.sensors)
        return np.clip(np.nan_to_num(obs, nan=0.0, posinf=OBS_BOUND, neginf=-OBS_BOUND), -OBS_BOUND, OBS_BOUND)

    @staticmethod
    def _info(snap: Snapshot) -> dict[str, Any]:
        s = snap.sensors
        return {
            "time": snap.time,
            "angle": s.angle,
            "trackPos": s.track_pos,
            "speedX": s.speed_x,
            "speedY": s.speed_y,
            "rpm": s.rpm,
            "gear": s.gear,
            "track": s.track.copy(),
            "opponents": s.opponents.copy(),
            "wheelSpinVel": s.wheel_spin_vel.copy(),
            "progress_m": snap.progress_m,
            "laps": snap.laps,
            "collision": snap.new_collision,
            "offroad": snap.offroad,
            "nearest_gap_m": snap.contact.nearest_gap_m,
            "events": snap.fired_events,
        }

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.world is None or self._snap is None:
            return None
        from cosim.render import TopDownRenderer

        if self._renderer is None or self._renderer.track is not self.world.track:
            self._renderer = TopDownRenderer(self.world.track)
        return self._renderer.draw(self._snap, self.world.params.length, self.world.params.width)

    def close(self) -> None:
        if self.world is not None:
            self.world.close()
            self.world = None
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


def register_env() -> None:
    """Register ``cosim/LoopTrack-v0`` with gymnasium (idempotent; done on ``import cosim.env``)."""
    if "cosim/LoopTrack-v0" not in gym.registry:
        gym.register(id="cosim/LoopTrack-v0", entry_point="cosim.env:LoopTrackEnv")


register_env()
