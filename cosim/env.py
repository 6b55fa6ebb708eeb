"""``cosim/LoopTrack-v0``: a thin gymnasium layer over :class:`cosim.world.World`.

Registered on ``import cosim`` (entry point ``cosim.env:LoopTrackEnv``)::

    import gymnasium as gym, cosim
    env = gym.make("cosim/LoopTrack-v0", scenario="oval_traffic30",
                   config={"reward": {"collision": 5.0}, "episode": {"duration_s": 60}})

* observation: the TORCS sensors normalised as gym_torcs does (``cosim.observation``); the 36 opponent
  sectors are appended when ``observation.opponents`` is on, which by default it is whenever the scenario has
  other vehicles (an agent trained in traffic must see it; on an empty track the paper's 29 entries stay);
* action: Box([-1, 1]^2) = (steer, accel), steer +1 = full left, accel < 0 brakes; out-of-range actions are
  clipped (``info["action_clipped"]``), NaN/inf ones are flagged (``info["invalid_action"]``) and applied as 0
  or rejected (``action.on_invalid``);
* reward: :func:`cosim.rules.reward` with the configured weights; default the paper's
  ``speedX cos(angle) / 150`` (speedX in km/h);
* terminated: :func:`cosim.rules.end_reasons` (off the road, backwards, a collision, no progress after the
  warm-up); truncated: the episode length (default the scenario's time limit);
* ``info``: speed [m/s], crashed, offroad, collisions (cumulative this episode), lap_completed, laps,
  progress_m, rewards (each term, unweighted), invalid_action, action_clipped, the raw TORCS sensors;
* ``render_mode="rgb_array"``: a top-down view; ``config["gui"]``: sumo-gui over TraCI.

Configuration, in highway-env's manner: a dict (or :class:`EnvConfig`), validated (unknown keys rejected,
one line on error: ``config: FIELD: reason``); :meth:`LoopTrackEnv.default_config` lists the defaults.

libsumo holds one simulation per process: the first env takes it, further envs in the same process each get
their own SUMO over TraCI (``cosim.session``), so ``SyncVectorEnv`` works; ``AsyncVectorEnv`` /
``SubprocVecEnv`` (one process per env) are faster.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model

from cosim import rules
from cosim.control import Requirements
from cosim.observation import gym_torcs_sensors, observation_layout, observation_vector
from cosim.scenario import Scenario, ScenarioError, load_scenario, validation_to_error
from cosim.sensors import Sensor
from cosim.tracks import load_track
from cosim.world import Snapshot, World

OBS_BOUND = 10.0  # normalised observations are clipped to [-10, 10] (in range they are within about [-1, 3])
RESET_OPTIONS = ("start_s_m", "lateral_offset_m", "speed_mps", "scenario")


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _weights_model() -> type[_Frozen]:
    """A pydantic model of the fields of :class:`cosim.rules.RewardWeights`: finite floats, same defaults."""
    spec: dict[str, Any] = {
        f.name: (float, Field(default=f.default, allow_inf_nan=False, description=f.metadata.get("doc")))
        for f in dataclasses.fields(rules.RewardWeights)
    }
    return create_model("RewardConfig", __base__=_Frozen, **spec)


class RewardConfig(_weights_model()):  # type: ignore[misc]  # fields built from rules.RewardWeights
    """Weights of the reward terms, validated: the fields of :class:`cosim.rules.RewardWeights`; the default
    is the paper's reward."""

    def weights(self) -> rules.RewardWeights:
        return rules.RewardWeights(**self.model_dump())


class ObservationConfig(_Frozen):
    opponents: bool | None = Field(default=None, description="append the 36 opponent sectors; None = when "
                                   "the scenario has other vehicles")
    focus: bool = Field(default=False, description="append the 5 focus rays")


class ActionConfig(_Frozen):
    clip: bool = Field(default=True, description="clip actions to [-1, 1] (False: out of range is an error)")
    on_invalid: Literal["zero", "raise"] = Field(default="zero", description="a NaN/inf action: applied as 0 "
                                                 "and flagged in info, or ValueError")


class EpisodeConfig(_Frozen):
    duration_s: float | None = Field(default=None, gt=0, allow_inf_nan=False,
                                     description="episode length [s]; None = the scenario's duration_s")
    warmup_s: float = Field(default=5.0, ge=0, allow_inf_nan=False, description="no-progress end only after this [s]")
    terminate_on_collision: bool = True
    terminate_on_offroad: bool = Field(default=True, description="end when |trackPos| > 1 (else only beyond 3)")
    no_progress_kmh: float | None = Field(default=5.0, ge=0, allow_inf_nan=False,
                                          description="end below this speed along the track [km/h]; None = never")
    random_start: bool = Field(default=False, description="start each episode at a uniformly drawn arc length")
    reuse_sumo: bool = Field(default=True, description="on an empty track restart episodes in the running SUMO")


class EnvConfig(_Frozen):
    """The env's configuration (see :meth:`LoopTrackEnv.default_config`)."""

    reward: RewardConfig = Field(default_factory=RewardConfig)
    observation: ObservationConfig = Field(default_factory=ObservationConfig)
    action: ActionConfig = Field(default_factory=ActionConfig)
    episode: EpisodeConfig = Field(default_factory=EpisodeConfig)
    gui: bool = Field(default=False, description="watch in sumo-gui (TraCI)")

    def weights(self) -> rules.RewardWeights:
        return self.reward.weights()

    def end_rule(self) -> rules.EpisodeEnd:
        ep = self.episode
        return rules.EpisodeEnd(
            offroad_track_pos=1.0 if ep.terminate_on_offroad else rules.EVALUATION_END.offroad_track_pos,
            backwards_s=0.0, on_collision=ep.terminate_on_collision, no_progress_kmh=ep.no_progress_kmh,
            warmup_s=ep.warmup_s,
        )


def make_config(config: EnvConfig | dict[str, Any] | None, **legacy: Any) -> EnvConfig:
    """Validate a config dict (one-line :class:`ScenarioError` ``config: FIELD: reason``) and merge the
    keyword arguments of earlier versions (``opponents``, ``focus``, ``random_start``, ``warmup_s``,
    ``terminate_on_collision``, ``reuse_sumo``) into it."""
    data = config.model_dump() if isinstance(config, EnvConfig) else dict(config or {})
    groups = {"opponents": "observation", "focus": "observation", "random_start": "episode",
              "warmup_s": "episode", "terminate_on_collision": "episode", "reuse_sumo": "episode"}
    for key, value in legacy.items():
        if value is not None:
            group = dict(data.get(groups[key]) or {})
            group[key] = value
            data[groups[key]] = group
    try:
        return EnvConfig.model_validate(data)
    except ValidationError as exc:
        raise validation_to_error("config", exc) from None


class LoopTrackEnv(gym.Env[np.ndarray, np.ndarray]):
    """Drive the ego round a looped SUMO track. See the module docstring for spaces, reward, ends and config."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        scenario: Scenario | str | Path = "oval_empty",
        *,
        config: EnvConfig | dict[str, Any] | None = None,
        render_mode: str | None = None,
        opponents: bool | None = None,
        focus: bool | None = None,
        random_start: bool | None = None,
        warmup_s: float | None = None,
        terminate_on_collision: bool | None = None,
        reuse_sumo: bool | None = None,
        sensors: Sequence[Sensor] | None = None,
    ) -> None:
        self.config = make_config(config, opponents=opponents, focus=focus, random_start=random_start,
                                  warmup_s=warmup_s, terminate_on_collision=terminate_on_collision,
                                  reuse_sumo=reuse_sumo)
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        if self.config.episode.duration_s is not None:
            self.scenario = self.scenario.with_overrides(duration_s=self.config.episode.duration_s)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r} not supported (only 'rgb_array')")
        self.render_mode = render_mode
        obs_cfg = self.config.observation
        self.focus = obs_cfg.focus
        self.opponents = obs_cfg.opponents if obs_cfg.opponents is not None else self._has_traffic(self.scenario)
        self.random_start = self.config.episode.random_start
        self.reuse_sumo = self.config.episode.reuse_sumo
        self.weights = self.config.weights()
        # the observation's sensors: ``sensors`` when given, else the authors' set (+ focus, + opponents)
        self.sensors = tuple(sensors) if sensors is not None else gym_torcs_sensors(self.focus, self.opponents)
        self.layout = observation_layout(self.sensors)
        self.observation_space = gym.spaces.Box(-OBS_BOUND, OBS_BOUND, shape=(len(self.layout),), dtype=np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.world: World | None = None
        self._snap: Snapshot | None = None
        self._renderer: Any = None
        self._end = rules.EndTracker(self.config.end_rule(), self.scenario.step_length_s)
        self._collisions = 0

    @staticmethod
    def default_config() -> dict[str, Any]:
        """The configuration's defaults as a dict (highway-env's ``default_config``)."""
        return EnvConfig().model_dump()

    @staticmethod
    def _has_traffic(scn: Scenario) -> bool:
        length = load_track(scn.track, scn.loop_edges).length
        return bool(scn.vehicles) or scn.traffic.vehicle_count(length) > 0

    # ------------------------------------------------------------------------------------------ episodes
    def _episode_scenario(self, options: dict[str, Any] | None) -> tuple[Scenario, float, bool]:
        """(scenario of this episode, start arc length [m], changed?) from the config and reset options."""
        scn, opts = self.scenario, dict(options or {})
        unknown = sorted(set(opts) - set(RESET_OPTIONS))
        if unknown:
            warnings.warn(f"reset(options=...): ignored unknown option(s) {unknown} (known: {list(RESET_OPTIONS)})",
                          stacklevel=3)
        changed = False
        if opts.get("scenario"):
            try:
                scn = scn.model_validate({**scn.model_dump(), **opts["scenario"]})
            except ValidationError as exc:
                raise validation_to_error("reset options: scenario", exc) from None
            changed = True
        ego: dict[str, Any] = {k: opts[k] for k in ("lateral_offset_m", "speed_mps") if k in opts}
        start = float(opts.get("start_s_m", scn.ego.start_s_m))
        if "start_s_m" not in opts and self.random_start:
            start = float(self.np_random.uniform(0.0, load_track(scn.track, scn.loop_edges).length))
        if ego:
            scn = scn.with_overrides(ego={**scn.ego.model_dump(), **ego})
            changed = True
        return scn, start, changed

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        """New episode. On a track with no other vehicle the running simulation is reused
        (:meth:`World.restart_episode`, identical to a restart); otherwise SUMO restarts with the seed.

        ``options``: ``start_s_m`` [m], ``lateral_offset_m`` [m], ``speed_mps`` [m/s] of the ego, or
        ``scenario`` (a dict of scenario fields, e.g. ``{"traffic": {"count": 10}}``) for this episode; any
        other key is ignored with a warning.
        """
        super().reset(seed=seed)
        sumo_seed = int(seed) if seed is not None else int(self.np_random.integers(0, 2**31 - 1))
        scn, start, changed = self._episode_scenario(options)
        if self.world is not None and self.world.alone and self.reuse_sumo and not changed:
            self._snap = self.world.restart_episode(start)
        else:
            if self.world is not None:
                self.world.close()
            if start != scn.ego.start_s_m:
                scn = scn.with_overrides(ego={**scn.ego.model_dump(), "start_s_m": start})
            self.world = World(scn, seed=sumo_seed, requirements=Requirements(sensors=self.sensors),
                               gui=self.config.gui,
                               sumo_api="traci" if self.config.gui else "libsumo")
            self._snap = self.world.reset()
        self._end.reset()
        self._collisions = 0
        return self._obs(self._snap), self._info(self._snap)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        if self.world is None or self._snap is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(action, dtype=np.float64).reshape(2)
        invalid = not bool(np.isfinite(a).all())
        if invalid and self.config.action.on_invalid == "raise":
            raise ValueError(f"non-finite action {a.tolist()}")
        a = np.where(np.isfinite(a), a, 0.0)
        clipped = bool((np.abs(a) > 1.0).any())
        if clipped and not self.config.action.clip:
            raise ValueError(f"action {a.tolist()} outside [-1, 1] (config action.clip is off)")
        a = np.clip(a, -1.0, 1.0)
        laps_before = math.floor(self._snap.laps)
        snap = self.world.step(float(a[0]), float(a[1]))
        self._snap = snap
        terms = rules.reward_terms(snap)
        reward = rules.reward(terms, self.weights)
        reasons = self._end.update(snap)
        self._collisions += int(snap.new_collision)
        terminated = bool(reasons)
        truncated = not terminated and snap.time >= self.scenario.duration_s - 1e-9
        info = self._info(snap, terms)
        info.update(termination=",".join(reasons), invalid_action=invalid, action_clipped=clipped,
                    lap_completed=math.floor(snap.laps) > laps_before)
        return self._obs(snap), float(reward), terminated, truncated, info

    def _obs(self, snap: Snapshot) -> np.ndarray:
        obs = observation_vector(snap.sensors, self.sensors)
        return np.clip(np.nan_to_num(obs, nan=0.0, posinf=OBS_BOUND, neginf=-OBS_BOUND), -OBS_BOUND, OBS_BOUND)

    def _info(self, snap: Snapshot, terms: dict[str, float] | None = None) -> dict[str, Any]:
        s = snap.sensors
        return {
            "time": snap.time,
            "speed": snap.ego.speed,
            "crashed": snap.new_collision,
            "collision": snap.new_collision,
            "collisions": self._collisions,
            "offroad": snap.offroad,
            "lap_completed": False,
            "laps": snap.laps,
            "progress_m": snap.progress_m,
            "rewards": terms if terms is not None else rules.reward_terms(snap),
            "invalid_action": snap.invalid_input,
            "action_clipped": False,
            "angle": s.angle,
            "trackPos": s.track_pos,
            "speedX": s.speed_x,
            "speedY": s.speed_y,
            "rpm": s.rpm,
            "gear": s.gear,
            "track": s.track.copy(),
            "opponents": s.opponents.copy(),
            "wheelSpinVel": s.wheel_spin_vel.copy(),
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
    """Register ``cosim/LoopTrack-v0`` with gymnasium (idempotent; ``import cosim`` does it)."""
    import cosim

    cosim._register()
__all__ = ["LoopTrackEnv", "EnvConfig", "ScenarioError", "make_config", "register_env"]
