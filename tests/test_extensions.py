"""Extension points: a controller, a sensor and a metric of the user's own, without editing the package.

Everything on real SUMO: a controller defined here (outside the package) runs through ``cosim batch`` with 2
worker processes and through the Ray backend; the README's own examples run as written; a checkpoint whose
observation expects the focus rays gets them; a sensor added here changes the observation layout.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from agents.controllers import load_policy, tracking_for
from agents.ddpg import Actor, CheckpointMetadata, save_checkpoint
from analysis.report import write_report
from cosim.batch import make_jobs, run_batch
from cosim.control import NOTHING_EXTRA, Command, Requirements
from cosim.metrics import _METRICS, Metric, register_metric
from cosim.observation import BASE_SENSORS, gym_torcs_sensors, observation_layout, sensors_for_layout
from cosim.registry import (
    ControllerContext,
    UnknownController,
    controller_names,
    controller_source,
    make_controller,
    register,
)
from cosim.results import load
from cosim.runner import controller_context, run_episode
from cosim.scenario import load_scenario
from cosim.sensors import FOCUS, FOCUS_ANGLES_DEG, OPPONENTS, SENSOR_RANGE_M, Frame, TorcsSensors
from cosim.world import STAGES, World

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
SCN = "paper_c_close_opponent"
DUR = 4.0  # [s] per run: enough steps to meet the opponent's sectors, short for the shared machine
CAP = 0.2  # the test controller's throttle cap (tracking ramps its throttle by 0.01 per step)


def readme_example(name: str) -> str:
    """The python block that follows ``<!-- example: NAME -->`` in the README."""
    m = re.search(rf"<!-- example: {re.escape(name)} -->\s*```python\n(.*?)```", README.read_text(), re.S)
    assert m, f"README has no example {name}"
    return m.group(1)


# --------------------------------------------------------------------------------------- a registered controller
class CautiousTracking:
    """Path tracking whose throttle is capped at CAP: a controller defined outside the package."""

    name = "test_cautious_tracking"
    requirements = NOTHING_EXTRA

    def __init__(self, ctx: ControllerContext) -> None:
        assert ctx.track is not None and ctx.track.length > 0  # the context carries the loaded loop
        self.inner = tracking_for(ctx)

    def reset(self, seed: int | None = None) -> None:
        self.inner.reset(seed)

    def act(self, sensors: TorcsSensors) -> Command:
        cmd = self.inner.act(sensors)
        return Command(cmd.steer, min(cmd.accel, CAP), {**cmd.components, "capped": float(cmd.accel > CAP)})


@register("test_cautious_tracking", "path tracking with a throttle cap (defined in tests/test_extensions.py)")
def make_cautious(ctx: ControllerContext) -> CautiousTracking:
    return CautiousTracking(ctx)


def test_a_controller_registered_outside_the_package_runs_in_batch_workers_and_on_ray(tmp_path: Path,
                                                                                     ray_batch: Callable[..., pd.DataFrame]) -> None:
    src = controller_source("test_cautious_tracking")
    assert src is not None and src.module.endswith("test_extensions")  # what the workers import
    assert controller_source("fusion") is None  # built-ins need nothing
    jobs = make_jobs([SCN], ["test_cautious_tracking", "tracking"], [0, 1], duration_s=DUR)
    local = run_batch(jobs, tmp_path / "local", workers=2, progress=False, timeout_s=300)
    assert set(local["status"]) == {"ok"}, local[["controller", "status", "error"]]
    res = load(tmp_path / "local")  # run folders are named by run id (name + content hash)
    trace = res.trace(SCN, "test_cautious_tracking", 0)
    assert trace["accel"].max() <= CAP and trace["capped"].max() == 1.0  # its own term, in the trace
    plain = res.trace(SCN, "tracking", 0)
    assert plain["accel"].max() > CAP  # so the cap did something

    ray = ray_batch(jobs[:2], tmp_path / "ray", workers=1, timeout_s=300)
    assert set(ray["status"]) == {"ok"}, ray[["controller", "status", "error"]]
    key = ["controller", "seed"]
    a = local[local["controller"] == "test_cautious_tracking"].sort_values(key).reset_index(drop=True)
    b = ray.sort_values(key).reset_index(drop=True)
    for col in ("distance_m", "lat_dev_mean_m", "collisions", "speed_mean_mps"):
        assert a[col].tolist() == b[col].tolist(), col  # the same runs, deterministic


def test_readme_safety_filter_runs_in_a_cosim_batch(tmp_path: Path) -> None:
    """The README's example file, as written, through the command line with 2 workers."""
    (tmp_path / "safety_filter.py").write_text(readme_example("safety_filter.py"))
    out = tmp_path / "out"
    # the console script's view: the current folder is not on sys.path (the registry searches it itself)
    code = "import sys; sys.path.pop(0); from cosim.cli import main; sys.exit(main())"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    cmd = [sys.executable, "-c", code, "batch", "ext_slow_lead", "--controllers", "fusion,safety_filter:SafetyFilter",
           "--seeds", "0", "--workers", "2", "--duration", "20", "--out", str(out), "--no-report", "--no-progress"]
    proc = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    summary = pd.read_parquet(out / "summary.parquet")
    assert set(summary["status"]) == {"ok"} and len(summary) == 2, summary[["controller", "status", "error"]]
    trace = load(out).trace("ext_slow_lead", "safety_filter:SafetyFilter", 0)
    assert "filter_brake" in trace and "delta_l" in trace  # the filter's term and the fusion's terms


def test_unknown_or_broken_controller_names_say_why() -> None:
    ctx = ControllerContext(25.0, 20.0, 0.1)
    with pytest.raises(UnknownController, match="unknown controller 'nope'"):
        make_controller("nope", ctx)
    with pytest.raises(UnknownController, match="cannot import 'no_such_module_xyz'"):
        make_controller("no_such_module_xyz:make", ctx)
    with pytest.raises(UnknownController, match="has no attribute 'missing'"):
        make_controller("agents.controllers:missing", ctx)
    # module:factory resolves the same factory as the registry name
    assert type(make_controller("agents.controllers:make_tracking", ctx)) is type(make_controller("tracking", ctx))


def test_an_entry_point_controller_is_found_in_this_process_and_in_batch_workers(tmp_path: Path,
                                                                                monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "ext_ep_plugin.py").write_text(textwrap.dedent("""
        from agents.controllers import tracking_for

        def make(ctx):
            c = tracking_for(ctx)
            c.name = "ep_tracking"
            return c
    """))
    dist = tmp_path / "ext_ep_plugin-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: ext-ep-plugin\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text("[cosim.controllers]\nep_tracking = ext_ep_plugin:make\n")
    monkeypatch.syspath_prepend(str(tmp_path))  # as if pip-installed; spawned workers inherit sys.path
    assert "ep_tracking" in controller_names()
    assert make_controller("ep_tracking", controller_context(load_scenario(SCN))).name == "ep_tracking"
    summary = run_batch(make_jobs([SCN], ["ep_tracking"], [0], duration_s=DUR), tmp_path / "out", workers=1,
                        progress=False, timeout_s=300)
    assert summary["status"].tolist() == ["ok"], summary["error"].tolist()


# --------------------------------------------------------------------------------------- requirements
def test_a_checkpoint_expecting_focus_rays_gets_them(tmp_path: Path) -> None:
    sensors = gym_torcs_sensors(focus=True)
    layout = observation_layout(sensors)
    assert len(layout) == 34 and layout[29:] == tuple(f"focus_{i}" for i in range(5))
    path = save_checkpoint(tmp_path / "focus.pt", Actor(len(layout)), CheckpointMetadata(obs_layout=layout))
    ctrl = load_policy(path)
    assert FOCUS in ctrl.requirements.sensors and ctrl.requirements.policy_path == str(path)
    scn = load_scenario(SCN)
    world = World(scn, seed=0, requirements=ctrl.requirements)
    try:
        snap = world.reset()
        for _ in range(5):
            cmd = ctrl.act(snap.sensors)
            snap = world.step(cmd.steer, cmd.accel)
        st = snap.ego
        expected = world.track.range_finders(st.x, st.y, st.yaw, FOCUS_ANGLES_DEG, SENSOR_RANGE_M, s_hint=snap.proj.s)
        obs = ctrl.obs_fn(snap.sensors)
    finally:
        world.close()
    assert snap.sensors.focus is not None
    np.testing.assert_allclose(obs[29:34], (expected / SENSOR_RANGE_M).astype(np.float32))
    assert (obs[29:34] > 0).all()  # real rays, not the old -1 placeholder
    assert ctrl.act(snap.sensors).components["invalid_obs"] == 0.0


def test_the_world_measures_what_the_requirements_name() -> None:
    scn = load_scenario(SCN)
    bare = World(scn, seed=0, requirements=NOTHING_EXTRA)
    try:
        s = bare.reset().sensors
    finally:
        bare.close()
    assert np.isnan(s.track).all() and s.focus is None and not s.readings  # nothing asked, nothing measured
    full = World(scn, seed=0, requirements=Requirements().with_sensors(FOCUS))
    try:
        s2 = full.reset().sensors
    finally:
        full.close()
    assert np.isfinite(s2.track).all() and s2.focus is not None and np.isfinite(s2.focus).all()
    assert s.angle == s2.angle and (s.opponents == s2.opponents).all()  # the fields every step has


# --------------------------------------------------------------------------------------- a sensor of one's own
def test_a_sensor_added_here_changes_the_observation_layout() -> None:
    ns: dict[str, object] = {}
    exec(compile(readme_example("gap_sensor.py"), "README gap_sensor.py", "exec"), ns)  # noqa: S102
    env, gap_cls = ns["env"], ns["GapAhead"]
    assert env.layout == (*observation_layout(), "gapAhead")  # type: ignore[attr-defined]
    assert env.observation_space.shape == (30,)  # type: ignore[attr-defined]
    try:
        obs, _ = env.reset(seed=0)  # type: ignore[attr-defined]
        for _ in range(10):
            obs, *_ = env.step(np.array([0.0, 0.3], dtype=np.float32))  # type: ignore[attr-defined]
        snap = env.world.snapshot  # type: ignore[attr-defined]
    finally:
        env.close()  # type: ignore[attr-defined]
    gap = min(snap.contact.nearest_gap_m, 200.0)
    assert snap.sensors.readings["gap_ahead"][0] == gap < 200.0  # the close opponent is in range
    assert obs[-1] == pytest.approx(gap / 200.0)
    # a checkpoint's layout that names it resolves back to the same sensors, given the sensor
    assert sensors_for_layout(env.layout, extra=(gap_cls(),))[-1].name == "gap_ahead"  # type: ignore[attr-defined, operator]
    with pytest.raises(ValueError, match="entry 29 'gapAhead'"):
        sensors_for_layout(env.layout)  # type: ignore[attr-defined]


def test_the_world_step_reports_every_named_stage() -> None:
    seen: dict[str, int] = {}
    world = World(load_scenario(SCN), seed=0, on_stage=lambda name, dt: seen.__setitem__(name, seen.get(name, 0) + 1))
    try:
        world.reset()
        for _ in range(3):
            world.step(0.0, 0.2)
    finally:
        world.close()
    before_observe = ["dynamics", "move", "sumo_step", "events"]
    assert sorted(seen) == sorted(STAGES)
    assert list(seen) == [s for s in STAGES if s not in before_observe] + before_observe  # reset observes first
    assert seen["rays"] == 4 and seen["dynamics"] == 3  # reset observes once, each step once


def test_frame_and_base_sensors_agree_with_the_fields() -> None:
    """Each built-in sensor's ``measure`` gives what its field holds (one definition of each reading)."""
    world = World(load_scenario(SCN), seed=0)
    try:
        world.reset()
        snap = world.step(0.1, 0.5)
        frame = Frame(snap.time, snap.ego, snap.proj, world.track, snap.neighbours, snap.contact)
    finally:
        world.close()
    for sensor in (*BASE_SENSORS, OPPONENTS):
        scale = getattr(sensor, "scale", SENSOR_RANGE_M)  # the ray sensors scale by their range
        np.testing.assert_allclose(sensor.encode(snap.sensors), sensor.measure(frame) / scale)


# --------------------------------------------------------------------------------------- a metric of one's own
@pytest.fixture
def steer_metric():  # noqa: ANN201 - yields the registered Metric
    m = register_metric(Metric("steer_abs_mean", "mean |steer command| [-]", lambda t: float(t["steer"].abs().mean()),
                               report="comfort"))
    yield m
    _METRICS.pop(m.name)  # registered for this test only (the golden test checks every registered metric)


def test_a_metric_added_in_one_place_appears_in_summary_aggregates_and_report(tmp_path: Path, steer_metric) -> None:
    for seed in (0, 1):
        run_episode(SCN, "tracking", seed, out=tmp_path / "runs" / f"{SCN}__tracking__s{seed}", duration_s=DUR)
    res = load(tmp_path)
    runs = res.summary.sort_values("seed")
    traces = [res.trace(SCN, "tracking", s) for s in (0, 1)]
    assert runs["steer_abs_mean"].tolist() == [float(t["steer"].abs().mean()) for t in traces]  # the summary
    row = res.by_scenario.iloc[0]
    assert row["steer_abs_mean_mean"] == pytest.approx(runs["steer_abs_mean"].mean())  # the aggregates
    assert "steer_abs_mean_ci95" in res.by_scenario
    report = write_report(tmp_path).read_text()
    assert "Comfort" in report and "steer_abs_mean" in report  # the report, in its own table
