"""A privileged expert and DAgger (Ross, Gordon, Bagnell 2011) for the DDPG actor: a fast start across tracks.

The expert knows the track (its curvature ahead and the friction-limited speed profile); the actor sees
only the policy's observation (angle, 19 range finders, trackPos, speeds, rpm, wheel spin). The actor,
the paper's 400-300 MLP with a tanh output (:class:`agents.ddpg.Actor`), regresses the expert's action on
states visited by the expert (round 0) and then by the actor itself (DAgger rounds: the actor drives, the
expert labels). This is a deviation from the paper's pure DDPG, used for ``ddpg_multitrack.pt`` because
DDPG alone did not learn to drive unseen tracks in the compute budget (see the policy's record).

Expert (:func:`expert_action`), at arc length s, lateral offset e [m], heading error psi [rad] (track
heading - yaw), speed v [m/s]:

1. steer: ``delta = atan(L kappa(s + v t_p)) + g_us K_us v^2 kappa + psi + atan(-k_e e / (1 + v))`` (curvature
   feed-forward on the wheelbase L plus the linear understeer gradient ``K_us = m / L (l_r / C_f - l_f / C_r)``,
   Stanley's heading and cross-track terms, Hoffmann et al. 2007), command ``delta / max_steer``;
2. speed: the target is ``margin * v_f(s + v t_s)`` with ``v_f`` the friction-limited profile
   (:func:`cosim.trackgen.friction_speed_profile`), accel command ``k_v (v_target - v)`` clipped to [-1, 1],
   a throttle (not a brake) scaled by ``cap(v) (1 - throttle_steer_cut |steer|)`` (traction control; the cap
   rises from ``throttle_max`` to 1 between ``throttle_full_mps`` and twice it).

DAgger adds the left-right mirror image of every sample (:func:`mirrored`) and may start episodes at random
speeds and lateral offsets (:func:`collect_mixed`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import numpy as np
import torch

from agents.ddpg import Actor, DDPGConfig
from cosim.dynamics import VehicleParams
from cosim.env import LoopTrackEnv
from cosim.geometry import Track
from cosim.runner import write_parquet_atomic
from cosim.scenario import Scenario
from cosim.trackgen import friction_speed_profile, vehicle_limits


@dataclass(frozen=True)
class ExpertParams:
    """Gains of the privileged expert (units in the names)."""

    margin: float = 0.93
    """Target speed as a share of the friction-limited profile [-]."""
    k_e: float = 1.0
    """Stanley cross-track gain [1/s]."""
    preview_steer_s: float = 0.15
    """Curvature preview for the feed-forward steer [s]."""
    preview_speed_s: float = 0.5
    """Speed-profile preview [s] (the actuators and the drivetrain lag)."""
    k_v: float = 0.5
    """Accel command per m/s of speed error [1/(m/s)]."""
    throttle_max: float = 0.7
    """Largest throttle command [-] (the rear axle's traction limit is reached below full throttle)."""
    throttle_steer_cut: float = 0.8
    """Throttle reduction per unit of |steer| [-]."""
    throttle_full_mps: float = 15.0
    """Above this speed the throttle cap rises linearly from ``throttle_max`` to 1 at twice it [m/s]
    (in the higher gears the drive force no longer exceeds the rear axle's traction; 0: ``throttle_max``)."""
    understeer_gain: float = 1.0
    """Weight of the understeer feed-forward ``K_us v^2 kappa`` added to the kinematic steer [-] (0: off)."""


class Expert:
    """The privileged expert of one track (profile precomputed)."""

    def __init__(self, track: Track, params: VehicleParams, cfg: ExpertParams = ExpertParams()) -> None:
        self.track, self.p, self.cfg = track, params, cfg
        accel, brake = vehicle_limits(params)
        self.ds = track.length / len(track.s_nodes)
        self.v_profile = friction_speed_profile(track.curvature, self.ds, params.mu, math.inf, accel, brake)
        lr = params.wheelbase - params.lf
        self.k_us = params.mass / params.wheelbase * (lr / params.cornering_stiffness_front
                                                      - params.lf / params.cornering_stiffness_rear)
        """Linear understeer gradient ``K_us = m / L (l_r / C_f - l_f / C_r)`` [rad / (m/s^2)]."""

    def profile_min(self, s: float, ahead_m: float) -> float:
        """Lowest friction-limited speed over ``[s, s + ahead_m]`` [m/s]."""
        i0 = int((s % self.track.length) / self.ds)
        idx = np.arange(i0, i0 + max(1, int(ahead_m / self.ds))) % len(self.v_profile)
        return float(self.v_profile[idx].min())

    def action(self, s: float, e: float, psi: float, v: float) -> np.ndarray:
        c, p, tr = self.cfg, self.p, self.track
        kappa = tr.curvature_at(s + v * c.preview_steer_s)
        ff = math.atan(p.wheelbase * kappa) + c.understeer_gain * self.k_us * v * v * kappa
        delta = ff + psi + math.atan(-c.k_e * e / (1.0 + v))
        steer = max(-1.0, min(1.0, delta / p.max_steer))
        i = int(((s + v * c.preview_speed_s) % tr.length) / self.ds) % len(self.v_profile)
        v_target = c.margin * float(self.v_profile[i])
        accel = max(-1.0, min(1.0, c.k_v * (v_target - v)))
        if accel > 0.0:  # rear-wheel drive: full throttle while steering spins the car (power oversteer)
            cap = c.throttle_max
            if c.throttle_full_mps > 0.0:
                cap += (1.0 - cap) * min(1.0, max(0.0, v / c.throttle_full_mps - 1.0))
            accel *= cap * (1.0 - c.throttle_steer_cut * abs(steer))
        return np.array([steer, accel], dtype=np.float32)


def expert_action(env: LoopTrackEnv, expert: Expert) -> np.ndarray:
    """The expert's action in the env's current state."""
    assert env.world is not None and env.world.snapshot is not None
    snap = env.world.snapshot
    return expert.action(snap.proj.s, snap.proj.e, snap.proj.heading_error, snap.ego.vx)


def fit(actor: Actor, obs: np.ndarray, act: np.ndarray, epochs: int = 10, batch: int = 256, lr: float = 1e-3,
        seed: int = 0) -> float:
    """Regress the actor's tanh output on the expert's actions (mean squared error); returns the last loss."""
    g = torch.Generator().manual_seed(seed)
    x = torch.from_numpy(obs)
    y = torch.from_numpy(np.clip(act, -0.98, 0.98))
    opt = torch.optim.Adam(actor.parameters(), lr=lr)
    loss = torch.tensor(0.0)
    for _ in range(epochs):
        perm = torch.randperm(len(x), generator=g)
        for k in range(0, len(x), batch):
            idx = perm[k:k + batch]
            loss = torch.mean((actor(x[idx]) - y[idx]) ** 2)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
    return float(loss.detach())


def new_actor(seed: int = 0) -> Actor:
    cfg = DDPGConfig(seed=seed)
    torch.manual_seed(seed)
    return Actor(cfg.obs_dim, cfg.action_dim, cfg.hidden, cfg.final_init)


# --------------------------------------------------------------------------------------------- DAgger
def dagger(tracks: str, heldout: str, out: Path, rounds: int = 3, steps_per_track: int = 250, seed: int = 0,
           epochs: int = 10, eval_train_tracks: int = 5, expert: ExpertParams = ExpertParams(),
           family: dict[str, Any] | None = None, mirror: bool = True, start_speed: float = 0.0,
           start_offset_m: float = 0.0) -> Path:
    """Round 0: the expert drives, the actor fits its actions; round i >= 1: each step the actor drives with
    probability ``1 - 0.5**i`` (else the expert), the expert labels every state, the actor refits on all data
    so far (``family``: the generated-track family of ``gen:`` items; ``mirror``: with every row's mirror
    image, :func:`mirrored`; ``start_speed``, ``start_offset_m``: random starts, :func:`collect_mixed`).
    After each round the actor is evaluated (one greedy lap, :func:`agents.train.evaluate_set`) on the
    held-out tracks and the first training tracks. Writes ``out/round{i}.pt``, ``out/best.pt`` (the round
    with the best held-out completion, then lowest held-out speed share), ``out/final.pt`` (the last round),
    ``out/log.parquet`` (``eval`` / ``eval_set`` / ``round`` rows) and returns the path of ``best.pt``."""
    import time

    import pandas as pd

    from agents.ddpg import ActorInference, save_checkpoint
    from agents.track_sets import parse_track_set
    from agents.train import TrainConfig

    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(1)
    train_scns = parse_track_set(tracks, family=family, training=True)
    held = parse_track_set(heldout, family=family) if heldout else []
    cfg = TrainConfig(tracks=tracks, heldout=heldout, eval_laps=1.0, family=dict(family or {}))
    actor = new_actor(seed)
    obs_all: list[np.ndarray] = []
    act_all: list[np.ndarray] = []
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    best: tuple[float, float] | None = None
    for rnd in range(rounds + 1):
        beta = 0.5**rnd  # probability that the expert drives a step
        student = ActorInference.from_actor(actor)

        def mixed(o: np.ndarray, _s: ActorInference = student, _b: float = beta) -> np.ndarray | None:
            return None if rng.random() < _b else _s(o)

        obs, act, stats = collect_mixed(train_scns, mixed, steps_per_track, seed + 1000 * rnd, expert=expert,
                                        start_speed=start_speed, start_offset_m=start_offset_m)
        obs_all.append(obs)
        act_all.append(act)
        if mirror:
            mo, ma = mirrored(obs, act)
            obs_all.append(mo)
            act_all.append(ma)
        x, y = np.concatenate(obs_all), np.concatenate(act_all)
        loss = fit(actor, x, y, epochs=epochs, seed=seed + rnd)
        step = len(x)
        e = _evaluate_round(ActorInference.from_actor(actor), cfg, (("train", train_scns[:eval_train_tracks]),
                                                                     ("heldout", held)), seed, rnd, step, t0, rows)
        rows.append({"kind": "round", "step": step, "wall_s": time.perf_counter() - t0, "round": rnd, "beta": beta,
                     "samples": step, "fit_loss": loss, **stats, **e})
        print(f"round {rnd}: beta {beta:.3f} samples {step} loss {loss:.4f} {stats} {e} "
              f"wall {time.perf_counter() - t0:.0f} s", flush=True)
        write_parquet_atomic(pd.DataFrame(rows), out / "log.parquet")
        meta = _checkpoint_metadata(tracks, seed, step, {
            "method": "dagger", "round": rnd, "rounds": rounds, "steps_per_track": steps_per_track,
            "epochs": epochs, "heldout": heldout, "expert": expert.__dict__, "mirror": mirror,
            "start_speed": start_speed, "start_offset_m": start_offset_m, "family": dict(family or {}),
            "last_eval": e, "wall_s": time.perf_counter() - t0})
        save_checkpoint(out / f"round{rnd}.pt", actor, meta)
        key = "heldout" if held else "train"
        score = (e.get(f"{key}_completion", 0.0), e.get(f"{key}_speed_share_min", 0.0))
        if best is None or score > best:
            best = score
            save_checkpoint(out / "best.pt", actor, meta)
            print(f"  best so far: round {rnd} {score}", flush=True)
    save_checkpoint(out / "final.pt", actor, meta)
    return out / "best.pt"


def _evaluate_round(policy: Any, cfg: Any, sets: tuple[tuple[str, list[Scenario]], ...], seed: int, rnd: int,
                    step: int, t0: float, rows: list[dict[str, Any]]) -> dict[str, Any]:
    """One greedy lap on each track of each named set (:func:`agents.train.evaluate_set`); the per-track and
    per-set rows go to ``rows``; returns the sets' completion and speed shares (``train_completion``, ...)."""
    import time

    from agents.train import evaluate_set

    e: dict[str, Any] = {}
    for name, scns in sets:
        if not scns:
            continue
        per, agg = evaluate_set(policy, cfg, scns, name, seed)
        w = time.perf_counter() - t0
        rows.extend({"kind": "eval", "step": step, "wall_s": w, "round": rnd, **r} for r in per)
        rows.append({"kind": "eval_set", "step": step, "wall_s": w, "round": rnd, **agg})
        e[f"{name}_completion"], e[f"{name}_speed_share"] = agg["completion"], agg["speed_share"]
        e[f"{name}_speed_share_min"] = agg["speed_share_min"]
    return e


def _checkpoint_metadata(tracks: str, seed: int, step: int, extra: dict[str, Any]) -> Any:
    """The metadata of a DAgger checkpoint: the observation layout, the DDPG defaults and ``extra``."""
    from agents.ddpg import CheckpointMetadata
    from agents.train import code_version
    from cosim.observation import normalisation, observation_layout

    return CheckpointMetadata(
        obs_layout=observation_layout(), obs_normalisation=normalisation(),
        hyperparameters=DDPGConfig(seed=seed).to_dict(), training_track=tracks, seed=seed, steps=step,
        code_version=code_version(), extra=extra)


def collect_mixed(scenarios: list[Scenario], policy: Any, steps_per_track: int, seed: int,
                  episode_s: float = 60.0, expert: ExpertParams = ExpertParams(), start_speed: float = 0.0,
                  start_offset_m: float = 0.0) -> tuple[np.ndarray, np.ndarray, dict[str, float]]:
    """Drive ``steps_per_track`` steps on each scenario from random starts; ``policy(obs)`` gives the action,
    or None for "the expert drives this step"; the expert labels every state. Returns (observations, expert
    actions, stats).

    ``start_speed`` > 0: each episode starts at a speed drawn uniformly in ``[start_speed, 1]`` x the
    friction-limited profile's lowest speed over the next 50 m (else the scenario's speed);
    ``start_offset_m``: and a lateral offset drawn uniformly in ``[-start_offset_m, start_offset_m]`` [m].
    """
    from cosim.tracks import load_track

    obs_l, act_l = [], []
    episodes = offroad = 0
    rng = np.random.default_rng(seed)
    for scn in scenarios:
        env = LoopTrackEnv(scn, random_start=True)
        env.scenario = env.scenario.with_overrides(duration_s=min(episode_s, scn.duration_s))
        teacher = Expert(load_track(scn.track, scn.loop_edges), VehicleParams(**cast("dict[str, Any]", scn.ego.vehicle)),
                         expert)
        try:
            n = 0
            while n < steps_per_track:
                options: dict[str, float] = {}
                if start_speed > 0.0 or start_offset_m > 0.0:
                    s0 = float(rng.uniform(0.0, teacher.track.length))
                    options["start_s_m"] = s0
                    if start_speed > 0.0:
                        options["speed_mps"] = float(rng.uniform(start_speed, 1.0)) * teacher.profile_min(s0, 50.0)
                    if start_offset_m > 0.0:
                        options["lateral_offset_m"] = float(rng.uniform(-start_offset_m, start_offset_m))
                obs, _ = env.reset(seed=int(rng.integers(2**31 - 1)), options=options or None)
                episodes += 1
                while n < steps_per_track:
                    label = expert_action(env, teacher)
                    obs_l.append(obs)
                    act_l.append(label)
                    a = policy(obs)
                    obs, _r, term, trunc, info = env.step(label if a is None else a)
                    n += 1
                    if term or trunc:
                        offroad += int(bool(info["offroad"]))
                        break
        finally:
            env.close()
    return np.asarray(obs_l, np.float32), np.asarray(act_l, np.float32), {"episodes": episodes, "offroad": offroad}


def mirrored(obs: np.ndarray, act: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The left-right mirror images of (observation, action) rows (:func:`cosim.observation.observation_layout`):
    angle, trackPos, speedY and steer change sign, the range finders reverse, left and right wheels swap.
    The car and the road are symmetric, so a mirrored state with the mirrored expert label is another
    correct demonstration (a right-hand corner taught by a left-hand one)."""
    from cosim.observation import observation_layout

    names = list(observation_layout())
    n_rays = sum(n.startswith("track_") for n in names)
    swap = {**{f"track_{i}": f"track_{n_rays - 1 - i}" for i in range(n_rays)},
            "wheelSpinVel_0": "wheelSpinVel_1", "wheelSpinVel_1": "wheelSpinVel_0",
            "wheelSpinVel_2": "wheelSpinVel_3", "wheelSpinVel_3": "wheelSpinVel_2"}
    perm = [names.index(swap.get(n, n)) for n in names]
    sign = np.array([-1.0 if n in ("angle", "trackPos", "speedY") else 1.0 for n in names], np.float32)
    return obs[:, perm] * sign, act * np.array([-1.0, 1.0], np.float32)


def main(argv: list[str] | None = None) -> int:
    import argparse
    import json

    p = argparse.ArgumentParser(prog="python -m agents.imitation", description=__doc__.splitlines()[0])
    p.add_argument("--tracks", default="gen:0-99")
    p.add_argument("--heldout", default="gen:100000-100009")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--steps-per-track", type=int, default=250)
    p.add_argument("--epochs", type=int, default=10)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--margin", type=float, default=ExpertParams().margin,
                   help="expert's target speed as a share of the friction-limited profile")
    p.add_argument("--no-mirror", action="store_true", help="do not add the mirror image of every sample")
    p.add_argument("--start-speed", type=float, default=0.0,
                   help="random start speeds: uniform in [this, 1] x the profile's speed ahead (0: the scenario's)")
    p.add_argument("--start-offset", type=float, default=0.0, help="random lateral start offsets up to this [m]")
    p.add_argument("--family", type=json.loads, default=None,
                   help="generated-track family overrides as JSON, e.g. '{\"min_radius_m\": [10, 20]}'")
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    print(dagger(a.tracks, a.heldout, a.out, a.rounds, a.steps_per_track, a.seed, a.epochs,
                 expert=ExpertParams(margin=a.margin), family=a.family, mirror=not a.no_mirror,
                 start_speed=a.start_speed, start_offset_m=a.start_offset))
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
