"""Co-simulation steps per second against bare libsumo stepping of the same traffic, in one run.

For each background-vehicle count the same scenario is run three ways, interleaved over repeats (these
machines are noisy, so every ratio is against a baseline measured in the same run):

* ``bare``: the same SUMO simulation (same net, traffic, ego as a SUMO car) with ``simulationStep`` only;
* ``cosim``: the full loop: controller, ego dynamics, moveToXY, SUMO step, subscription, sensors, collisions;
* ``traci``: the same full loop through TraCI instead of libsumo (the usual way peers drive SUMO).

Run: ``.venv/bin/python -m benchmarks.cosim_speed [--vehicles 0,10,30,60] [--steps 2000] [--csv out.csv]``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import pandas as pd

from benchmarks.common import bare_sumo_seconds
from cosim.registry import make_controller
from cosim.runner import controller_context
from cosim.scenario import Scenario, load_scenario
from cosim.world import World


def bench_scenario(vehicles: int, steps: int) -> Scenario:
    base = load_scenario("oval_traffic30")
    return base.with_overrides(
        name=f"bench_oval_{vehicles}", traffic={**base.traffic.model_dump(), "count": vehicles},
        duration_s=steps * base.step_length_s + 10.0,
    )


def bare_steps_per_s(scn: Scenario, steps: int, seed: int = 0) -> float:
    """Steps per second of SUMO alone: same net, traffic and ego car (driven by SUMO), nothing else."""
    return steps / bare_sumo_seconds(scn, steps, seed)


def cosim_steps_per_s(scn: Scenario, steps: int, controller: str, sumo_api: str = "libsumo", seed: int = 0) -> float:
    """Steps per second of the full co-simulation loop with ``controller``."""
    ctrl = make_controller(controller, controller_context(scn))
    world = World(scn, seed=seed, requirements=ctrl.requirements, sumo_api=sumo_api)
    try:
        snap = world.reset()
        ctrl.reset(seed)
        t0 = time.perf_counter()
        for _ in range(steps):
            cmd = ctrl.act(snap.sensors)
            snap = world.step(cmd.steer, cmd.accel)
        return steps / (time.perf_counter() - t0)
    finally:
        world.close()


def run(vehicles: list[int], steps: int, repeats: int, controller: str, traci_steps: int) -> pd.DataFrame:
    rows = []
    for n in vehicles:
        scn = bench_scenario(n, steps)
        bare, cosim, traci = [], [], []
        for _ in range(repeats):
            bare.append(bare_steps_per_s(scn, steps))
            cosim.append(cosim_steps_per_s(scn, steps, controller))
            if traci_steps:
                traci.append(cosim_steps_per_s(scn, traci_steps, controller, sumo_api="traci"))
        b, c = statistics.median(bare), statistics.median(cosim)
        t = statistics.median(traci) if traci else float("nan")
        rows.append({
            "vehicles": n, "controller": controller, "bare_libsumo_steps_per_s": round(b),
            "cosim_steps_per_s": round(c), "cosim_over_bare": round(c / b, 3),
            "traci_cosim_steps_per_s": round(t) if traci else None,
            "libsumo_over_traci": round(c / t, 1) if traci else None,
        })
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vehicles", default="30", help="comma-separated background vehicle counts")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--controller", default="fusion")
    ap.add_argument("--traci-steps", type=int, default=500, help="steps for the TraCI loop (0 = skip)")
    ap.add_argument("--csv", type=Path, default=None)
    a = ap.parse_args()
    df = run([int(v) for v in a.vehicles.split(",")], a.steps, a.repeats, a.controller, a.traci_steps)
    print(df.to_string(index=False))
    if a.csv:
        df.to_csv(a.csv, index=False)


if __name__ == "__main__":
    main()
