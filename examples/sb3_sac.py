"""Train Stable-Baselines3's SAC (or TD3) on ``cosim/LoopTrack-v0`` with ``SubprocVecEnv`` for a short budget.

One SUMO per process: each env of the ``SubprocVecEnv`` runs in its own process with its own libsumo. The
reward is the configured one: the paper's speed along the track plus a collision penalty (and a small
off-road penalty), in traffic, with the opponent sectors in the observation.

    pip install -e ".[sb3]"
    python examples/sb3_sac.py --steps 6000 --envs 2            # a few minutes on 2 cores
    python examples/sb3_sac.py --algo td3 --scenario oval_traffic30 --collision-penalty 10

It prints the mean return of the deterministic policy over ``--eval-episodes`` episodes before and after
training, and the training throughput (environment steps per second, all envs together).
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import gymnasium as gym
import numpy as np

import cosim  # noqa: F401 - registers cosim/LoopTrack-v0


def make_env(scenario: str, config: dict[str, Any], seed: int):  # noqa: ANN201 - a factory for SubprocVecEnv
    def _thunk() -> gym.Env:
        from stable_baselines3.common.monitor import Monitor

        env = gym.make("cosim/LoopTrack-v0", scenario=scenario, config=config)
        env.reset(seed=seed)
        return Monitor(env)

    return _thunk


def mean_return(model: Any, scenario: str, config: dict[str, Any], episodes: int, seed: int) -> tuple[float, float]:
    """(mean return, mean episode length [steps]) of the deterministic policy, one env in this process."""
    env = gym.make("cosim/LoopTrack-v0", scenario=scenario, config=config)
    returns, lengths = [], []
    try:
        for k in range(episodes):
            obs, _ = env.reset(seed=seed + 1000 + k)
            done, ret, n = False, 0.0, 0
            while not done:
                action, _ = model.predict(obs, deterministic=True)
                obs, r, terminated, truncated, _ = env.step(action)
                ret, n, done = ret + float(r), n + 1, terminated or truncated
            returns.append(ret)
            lengths.append(n)
    finally:
        env.close()
    return float(np.mean(returns)), float(np.mean(lengths))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--algo", choices=["sac", "td3"], default="sac")
    ap.add_argument("--scenario", default="oval_traffic30")
    ap.add_argument("--steps", type=int, default=6000, help="environment steps, all envs together")
    ap.add_argument("--envs", type=int, default=2, help="SubprocVecEnv workers (one SUMO each)")
    ap.add_argument("--episode-s", type=float, default=30.0, help="episode length [s]")
    ap.add_argument("--collision-penalty", type=float, default=5.0, help="reward weight of a collision")
    ap.add_argument("--eval-episodes", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    import torch
    from stable_baselines3 import SAC, TD3
    from stable_baselines3.common.vec_env import SubprocVecEnv

    torch.set_num_threads(1)
    config = {"reward": {"progress": 1.0, "collision": args.collision_penalty, "offroad": 1.0},
              "episode": {"duration_s": args.episode_s}}
    venv = SubprocVecEnv([make_env(args.scenario, config, args.seed + i) for i in range(args.envs)])
    algo = {"sac": SAC, "td3": TD3}[args.algo]
    model = algo("MlpPolicy", venv, seed=args.seed, learning_starts=500, batch_size=128, train_freq=1,
                 gradient_steps=1, policy_kwargs={"net_arch": [128, 128]}, verbose=0, device="cpu")
    before = mean_return(model, args.scenario, config, args.eval_episodes, args.seed)
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.steps)
    wall = time.perf_counter() - t0
    venv.close()
    after = mean_return(model, args.scenario, config, args.eval_episodes, args.seed)
    print(f"{args.algo.upper()} on {args.scenario}, {args.envs} SubprocVecEnv workers, {args.steps} steps, "
          f"collision penalty {args.collision_penalty}")
    print(f"return before: {before[0]:.2f} (mean length {before[1]:.0f} steps); "
          f"after: {after[0]:.2f} (mean length {after[1]:.0f} steps)")
    print(f"training: {wall:.0f} s, {args.steps / wall:.0f} env steps/s (learning included)")


if __name__ == "__main__":
    main()
