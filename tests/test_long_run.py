"""Long runs on real SUMO: no memory growth over 100,000 dense-traffic steps or 200 SUMO restarts.

Each measurement runs in a fresh Python subprocess (nothing else loaded or cached in it) that reports its
resident set size (psutil) as JSON. Slow tier: ``pytest -m slow tests/test_long_run.py``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

pytestmark = pytest.mark.slow

MAX_GROWTH = 0.05  # RSS may grow at most 5 % after warm-up

_COMMON = """
import gc, json, sys, time
import psutil
from cosim.control import NOTHING_EXTRA
from cosim.registry import make_controller
from cosim.runner import controller_context
from cosim.scenario import Scenario
from cosim.world import World

proc = psutil.Process()
def rss():
    gc.collect()
    return proc.memory_info().rss

scn = Scenario.model_validate({
    "name": "long_dense", "track": "oval", "duration_s": 1.0e5,  # 1e6 steps: within the cap of 2e6 a run
    "traffic": {"count": 45, "speed_factor": 0.7},
    "ego": {"start_s_m": 100.0, "speed_mps": 12.0},
})
ctrl = make_controller("tracking", controller_context(scn))
world = World(scn, seed=0, requirements=NOTHING_EXTRA)
"""

_STEPS = _COMMON + """
N, WARM = int(sys.argv[1]), int(sys.argv[2])
samples = []
t0 = time.perf_counter()
snap = world.reset()
ctrl.reset(0)
lost = 0
for k in range(1, N + 1):
    cmd = ctrl.act(snap.sensors)
    snap = world.step(cmd.steer, cmd.accel)
    if abs(snap.sensors.track_pos) > 3.0:
        lost += 1
    if k == WARM or k % 10000 == 0:
        samples.append((k, rss()))
world.close()
print(json.dumps({"samples": samples, "wall_s": time.perf_counter() - t0, "laps": snap.laps,
                  "lost_steps": lost, "neighbours": len(snap.neighbours), "time_s": snap.time,
                  "collisions": len(world.monitor.collisions)}))
"""

_EPISODES = _COMMON + """
N, WARM, STEPS = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
samples = []
t0 = time.perf_counter()
total = 0
for ep in range(1, N + 1):
    snap = world.reset()  # restarts SUMO
    ctrl.reset(ep)
    for _ in range(STEPS):
        cmd = ctrl.act(snap.sensors)
        snap = world.step(cmd.steer, cmd.accel)
        total += 1
    if ep == WARM or ep % 20 == 0:
        samples.append((ep, rss()))
world.close()
print(json.dumps({"samples": samples, "wall_s": time.perf_counter() - t0, "steps": total,
                  "last_time_s": snap.time}))
"""


def _run(code: str, *args: int) -> dict:
    res = subprocess.run([sys.executable, "-c", textwrap.dedent(code), *map(str, args)], capture_output=True, text=True,
                         timeout=3600, check=False)
    assert res.returncode == 0, res.stderr[-3000:]
    out = json.loads(res.stdout.strip().splitlines()[-1])
    print(json.dumps(out))  # shown with -s: the figures for the report
    return out


def _growth(samples: list[list[int]], warm: int) -> tuple[int, int, float]:
    base = next(r for k, r in samples if k == warm)
    end = samples[-1][1]
    return base, end, (end - base) / base


def test_100k_dense_steps_do_not_grow_memory() -> None:
    n, warm = 100_000, 10_000
    out = _run(_STEPS, n, warm)
    assert out["samples"][-1][0] == n
    assert 0.1 * n - 1e-6 <= out["time_s"] <= 0.1 * n + 0.5  # every step advanced SUMO
    assert out["laps"] > 10  # the ego really drove (not parked) through the traffic
    assert out["lost_steps"] == 0
    base, end, growth = _growth(out["samples"], warm)
    assert growth <= MAX_GROWTH, f"RSS grew {growth:.1%} from {base / 2**20:.1f} MiB to {end / 2**20:.1f} MiB"


def test_200_episodes_with_sumo_restarts_do_not_grow_memory() -> None:
    n, warm, steps = 200, 20, 50
    out = _run(_EPISODES, n, warm, steps)
    assert out["steps"] == n * steps
    assert 0.1 * steps - 1e-6 <= out["last_time_s"] <= 0.1 * steps + 0.5  # reset really restarted SUMO
    base, end, growth = _growth(out["samples"], warm)
    assert growth <= MAX_GROWTH, f"RSS grew {growth:.1%} from {base / 2**20:.1f} MiB to {end / 2**20:.1f} MiB"
