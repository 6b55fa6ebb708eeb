"""The episode runner: one scenario, one controller, one seed -> a per-step trace and a one-row summary.

Every controller goes through :func:`run_episode` (the same world, the same monitor). The trace keeps each
controller's named components (e.g. ``delta_l``, ``tau_f``) so a user can see which term drove each action.
Results are written atomically (``trace.parquet`` and ``summary.parquet`` in the output folder).
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import pandas as pd
from libsumo import TraCIException

from cosim import rules
from cosim.avoidability import AvoidabilityMonitor
from cosim.collisions import CollisionEvent, collision_columns, collisions_by_vclass
from cosim.control import command_problem
from cosim.dynamics import VehicleParams
from cosim.io import atomic_path
from cosim.metrics import summarize
from cosim.registry import ControllerContext, make_controller
from cosim.scenario import Scenario, load_scenario
from cosim.session import SumoError
from cosim.tracks import load_track
from cosim.variation import param_columns
from cosim.world import Snapshot, World

RUN_END = rules.EVALUATION_END  # a run ends when the ego is lost: |trackPos| > 3 or 3 s facing backwards
LOST_TRACK_POS = RUN_END.offroad_track_pos
BACKWARDS_S = RUN_END.backwards_s


@dataclass(frozen=True)
class EpisodeResult:
    """What one run gives: the per-step trace and the summary row (a dict of the summary columns)."""

    trace: pd.DataFrame
    summary: dict[str, object]
    collisions: pd.DataFrame


def _row(snap: Snapshot, components: dict[str, float]) -> dict[str, object]:
    st, c = snap.ego, snap.contact
    row: dict[str, object] = {
        "time": snap.time, "x": st.x, "y": st.y, "yaw": st.yaw, "speed": st.speed, "vx": st.vx, "vy": st.vy,
        "s": snap.proj.s, "e": snap.proj.e, "heading_error": snap.proj.heading_error,
        "track_pos": snap.sensors.track_pos, "progress_m": snap.progress_m, "laps": snap.laps,
        "steer": snap.steer, "accel": snap.accel, "gear": st.gear, "rpm": st.rpm,
        "nearest_gap_m": c.nearest_gap_m, "nearest_id": c.nearest_id,
        "ttc_s": c.ttc_s if math.isfinite(c.ttc_s) else 1e9,
        "n_neighbours": len(snap.neighbours), "contact": ",".join(c.partners),
        "collision": snap.new_collision, "offroad": snap.offroad, "invalid_input": snap.invalid_input,
        "events": ";".join(snap.fired_events),
        "red_light_violation": snap.red_light_violation,
        "reward": rules.paper_reward(snap.sensors.speed_x, snap.sensors.angle),
    }
    row.update(components)
    # the world's flag (a non-finite command) and the controller's (a non-finite input) both count
    row["invalid_input"] = snap.invalid_input or bool(components.get("invalid_input", 0.0))
    return row


class OutputError(OSError):
    """Results cannot be written (unwritable folder, full disk); nothing already finished is lost."""


def check_writable(out: Path) -> None:
    """Create ``out`` and write a probe file in it, or raise :class:`OutputError` saying why not."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / f".write-probe-{os.getpid()}"
        probe.write_bytes(b"ok")
        probe.unlink()
    except OSError as exc:
        raise OutputError(f"{out}: results cannot be written there: {exc.strerror or exc}") from None


def check_output_file(path: Path) -> None:
    """OutputError unless ``path`` may be replaced by a regular file: a folder, a device (``/dev/full``), a
    pipe or a socket is never replaced by an atomic write."""
    import stat

    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return
    except OSError as exc:
        raise OutputError(f"{path}: cannot be written: {exc.strerror or exc}") from None
    if stat.S_ISDIR(mode):
        raise OutputError(f"{path}: is a directory; give a file name (e.g. {path / 'frozen.toml'})")
    if not stat.S_ISREG(mode):
        raise OutputError(f"{path}: is not a regular file (a device, pipe or socket); give a file name")


def write_parquet_atomic(df: pd.DataFrame, path: Path) -> None:
    """Write a DataFrame to Parquet via a temporary file and ``os.replace`` (no half-written files)."""
    with atomic_path(path) as tmp:
        df.to_parquet(tmp, index=False)


def controller_context(scn: Scenario, policy_path: str | None = None) -> ControllerContext:
    """What a controller is told of the scenario: the track, its speed limit and the cruise speed [m/s]."""
    tr = load_track(scn.track, scn.loop_edges)
    target = scn.ego.target_speed_mps or 0.8 * tr.speed_limit
    vehicle = VehicleParams(**cast("dict[str, Any]", scn.ego.vehicle))
    return ControllerContext(tr.speed_limit, target, scn.step_length_s, policy_path, track=tr, vehicle=vehicle,
                             scenario_target_speed_mps=scn.ego.target_speed_mps)


def run_episode(
    scenario: Scenario | str | Path,
    controller: str,
    seed: int | None = None,
    out: Path | str | None = None,
    *,
    sumo_api: str = "libsumo",
    gui: bool = False,
    duration_s: float | None = None,
    policy_path: str | None = None,
) -> EpisodeResult:
    """Drive one episode to its time limit (or until the ego is lost) and summarise it.

    A SUMO failure mid-run does not raise: the run's status becomes ``error`` with the reason, and the
    steps recorded so far are kept. A command that is not finite (NaN, inf) or not a Command ends the run
    with status ``invalid``, the reason and the step in ``error``; a controller whose ``act`` raises ends it
    with status ``error`` (``step N: the controller ... raised ...``). Bad input (scenario, track, controller name) raises before SUMO starts.
    """
    scn, seed = _episode_scenario(scenario, seed, duration_s)
    if out is not None:
        check_writable(Path(out))  # before the run, not after it
    t0 = time.perf_counter()
    ctrl = make_controller(controller, controller_context(scn, policy_path))
    world = World(scn, seed=seed, requirements=ctrl.requirements, sumo_api=sumo_api, gui=gui)
    ctrl.reset(seed)
    avoid = AvoidabilityMonitor(world.track, world.params, scn.step_length_s, friction=world.friction)
    rows: list[dict[str, object]] = []
    status, error = "ok", ""
    n_steps = int(round(scn.duration_s / scn.step_length_s))
    try:
        snap = world.reset()
        end = rules.EndTracker(RUN_END, scn.step_length_s)
        avoid.observe(snap)
        for _ in range(n_steps):
            try:
                cmd = ctrl.act(snap.sensors)
            except Exception as exc:  # noqa: BLE001 - the controller's own failure: recorded, deterministic
                status, error = "error", (f"step {len(rows)}: the controller {controller!r} raised "
                                          f"{type(exc).__name__}: {' '.join(str(exc).split())[:300]}")
                break
            problem = command_problem(cmd)
            if problem is not None:  # never driven on as if fine: the run stops, status invalid
                status, error = "invalid", (f"step {len(rows)} (t = {len(rows) * scn.step_length_s:.3g} s): the "
                                            f"controller {controller!r} returned {problem}")
                break
            snap = world.step(cmd.steer, cmd.accel)
            avoid.observe(snap)
            rows.append(_row(snap, cmd.components))
            if end.update(snap):
                status = "lost"
                break
    except (SumoError, TraCIException) as exc:  # SUMO refused a command mid-run (e.g. a time out of range)
        status, error = "error", " ".join(f"{type(exc).__name__}: {exc}".split())
    finally:
        world.close()
    trace = pd.DataFrame(rows)
    mon = world.monitor
    summary = summarize(
        trace, scenario=scn.name, controller=controller, seed=seed, status=status,
        collisions=len(mon.collisions), offroad_events=len(mon.offroads),
        wall_time_s=time.perf_counter() - t0, sumo_collision_reports=mon.sumo_reports, error=error,
    )
    summary.update(collision_columns(mon.collisions))
    summary["collision_vclasses"] = collisions_by_vclass(mon.collisions)
    summary.update(avoid.columns())
    summary.update(param_columns(scn.params))
    trace.attrs.update(scenario=scn.name, seed=int(seed), params=dict(scn.params))  # Parquet metadata
    result = EpisodeResult(trace, summary, collisions_frame(mon.collisions))
    if out is not None:
        try:
            write_result(result, Path(out))
        except OSError as exc:
            raise OutputError(f"writing the results to {out} failed: {exc}") from None
    return result


def _episode_scenario(scenario: Scenario | str | Path, seed: int | None,
                      duration_s: float | None) -> tuple[Scenario, int]:
    """The scenario of a run and its seed (default: the scenario's), which also samples its distributions."""
    if isinstance(scenario, Scenario):
        scn = scenario
        seed = scn.seed if seed is None else seed
    else:  # the run's seed also samples the scenario's distributions (cosim.variation)
        seed = load_scenario(scenario).seed if seed is None else seed
        scn = load_scenario(scenario, seed=seed)
    if duration_s is not None:
        scn = scn.with_overrides(duration_s=duration_s)
    return scn, int(seed)


COLLISION_COLUMNS: tuple[str, ...] = ("partner", "time_s", "steps", "rel_speed_mps", "contact_type", "sumo_confirmed",
                                      "other_vclass", "other_length_m", "other_width_m")
"""The columns of a run's ``collisions.parquet``: one row per collision event (:class:`CollisionEvent`)."""


def collisions_frame(events: Sequence[CollisionEvent]) -> pd.DataFrame:
    """A run's collision events as the rows of ``collisions.parquet`` (:data:`COLLISION_COLUMNS`)."""
    return pd.DataFrame([{c: getattr(e, c) for c in COLLISION_COLUMNS} for e in events], columns=list(COLLISION_COLUMNS))


def write_result(result: EpisodeResult, out: Path) -> None:
    """``out/trace.parquet``, ``out/collisions.parquet`` and ``out/summary.parquet`` (written last)."""
    write_parquet_atomic(result.trace, out / "trace.parquet")
    write_parquet_atomic(result.collisions, out / "collisions.parquet")
    write_parquet_atomic(pd.DataFrame([result.summary]), out / "summary.parquet")
