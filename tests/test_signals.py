"""Traffic lights and loops through city grids on real SUMO nets (netgenerate / netconvert, libsumo).

* ``sumo_scenarios/user_nets/city_grid.net.xml`` (``city_grid.netgcfg``): a 3 x 3 grid of two-way streets,
  a static signal program at every junction, four of them shifted by half a cycle; its scenario
  ``city_grid_signals`` starts the ego about 100 m before a junction (A1) whose light is red for its first 45 s.
* grids built here with netgenerate: one with long dead-end streets (where a loop that may U-turn goes out
  and back along one of them), one whose corners are too tight for the ego.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumolib

from cosim.control import Requirements
from cosim.loops import DEFAULT_MIN_RADIUS_M, drivable, is_reverse, passage
from cosim.paths import DATA_DIR
from cosim.runner import run_episode
from cosim.scenario import load_scenario
from cosim.signals import AMBER, GREEN, RED, SIGNAL_AHEAD, classify, signal_plan
from cosim.tracks import load_track
from cosim.world import World

GRID = DATA_DIR / "user_nets" / "city_grid.net.xml"
SCENARIO = "city_grid_signals"


def _netgenerate(out: Path, *options: str) -> Path:
    subprocess.run([sumolib.checkBinary("netgenerate"), "--grid", "--offset.disable-normalization", "true",
                    *options, "-o", str(out)], check=True, capture_output=True)
    return out


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cosim.cli", *args], capture_output=True, text=True, timeout=300)


def _assert_circuit(net_file: Path, edges: tuple[str, ...]) -> None:
    """No U-turn, every junction passed once, every passage drivable by the default ego."""
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    es = [net.getEdge(e) for e in edges]
    nodes = [e.getToNode().getID() for e in es]
    assert len(set(nodes)) == len(nodes), f"a junction is passed twice: {nodes}"
    for a, b in zip(es, es[1:] + es[:1], strict=True):
        assert b in a.getOutgoing(), f"{a.getID()} does not lead to {b.getID()}"
        assert not is_reverse(a, b), f"U-turn {a.getID()} -> {b.getID()}"
        assert drivable(passage(net, a, b), DEFAULT_MIN_RADIUS_M), f"{a.getID()} -> {b.getID()} is too tight"


# ------------------------------------------------------------------------------------------ loops
def test_city_grid_loop_is_the_perimeter_circuit() -> None:
    track = load_track(str(GRID))
    _assert_circuit(GRID, track.edges)
    # the 3 x 3 grid (bipartite, 9 junctions) has no circuit through all junctions; the longest pass 8 of them,
    # and of those the perimeter has the fewest turns (4)
    assert len(track.edges) == 8
    assert set(track.edges) == {"A0A1", "A1A2", "A2B2", "B2C2", "C2C1", "C1C0", "C0B0", "B0A0"}


def test_long_dead_end_streets_do_not_make_a_shuttle(tmp_path: Path) -> None:
    """Streets of 700 m leading out of the grid to a dead end: out and back along one (1400 m, two U-turns)
    is longer than any block circuit; the loop found goes around the grid instead."""
    net = _netgenerate(tmp_path / "long.net.xml", "--grid.number", "3", "--grid.length", "150",
                       "--grid.attach-length", "700", "--default.junctions.radius", "10")
    track = load_track(str(net))
    _assert_circuit(net, track.edges)
    assert not any("left" in e or "right" in e or "top" in e or "bottom" in e for e in track.edges)
    assert len(track.edges) == 8


def test_bigger_grid_circuit_passes_each_junction_once(tmp_path: Path) -> None:
    net = _netgenerate(tmp_path / "g4.net.xml", "--grid.number", "4", "--grid.length", "100",
                       "--grid.attach-length", "50", "--default.junctions.radius", "10")
    track = load_track(str(net))
    _assert_circuit(net, track.edges)
    assert len(track.edges) == 16  # a 4 x 4 grid has circuits through all 16 junctions: the longest is one


def test_tight_corners_are_left_out(tmp_path: Path) -> None:
    """netgenerate's default corners: right turns of R 1.6 m (out-in-out line 5.7 m) are tighter than the
    ego's 6.8 m, left turns of R 4.9 m (line 9.0 m) are not: the loop goes round the grid turning left."""
    net_file = _netgenerate(tmp_path / "tight.net.xml", "--grid.number", "3", "--grid.length", "150")
    track = load_track(str(net_file))
    _assert_circuit(net_file, track.edges)
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    es = [net.getEdge(e) for e in track.edges]
    turns = [passage(net, a, b).turn_rad for a, b in zip(es, es[1:] + es[:1], strict=True)]
    assert sum(t > 1.0 for t in turns) == 4 and not any(t < -0.1 for t in turns)  # 4 left turns, no right turn


def test_street_without_circuit_is_one_line_exit_2(tmp_path: Path) -> None:
    """One two-way street between two junctions: the only closed loop is out and back (two U-turns)."""
    net = _netgenerate(tmp_path / "street.net.xml", "--grid.x-number", "2", "--grid.y-number", "1",
                       "--grid.length", "200")
    scn = tmp_path / "street.toml"
    scn.write_text(f'track = "{net}"\nduration_s = 10.0\n')
    res = _cli("check", str(scn))
    assert res.returncode == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"cosim: error: {scn}: track: net street.net.xml: no circuit")
    assert "loop_edges" in lines[0]
    show = _cli("tracks", "show", str(net), "--out", str(tmp_path / "x.png"))
    assert show.returncode == 2 and "no circuit" in show.stderr and len(show.stderr.strip().splitlines()) == 1


def test_tracks_show_draws_the_loop(tmp_path: Path) -> None:
    out = tmp_path / "grid.png"
    res = _cli("tracks", "show", str(GRID), "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert "loop of 8 edges" in res.stdout and "8 signalised stop lines" in res.stdout
    assert '"A0A1", "A1A2"' in res.stdout  # the loop_edges line a user can paste
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ------------------------------------------------------------------------------------------ signals
def test_stop_lines_are_the_ends_of_the_loop_edges() -> None:
    track = load_track(str(GRID))
    plan = signal_plan(track)
    assert [st.edge for st in plan.stops] == list(track.edges)  # every junction of the loop is signalised
    for st in plan.stops:
        x, y, _ = track.pose_at(st.s_m)
        end = sumolib.net.readNet(str(GRID)).getEdge(st.edge).getLanes()[0].getShape()[-1]
        assert np.hypot(x - end[0], y - end[1]) < 2.0  # the lane's end (the axis is the lane's centre here)


def test_sensor_reads_sumo_state_and_switch_time() -> None:
    """The reading equals what libsumo says of the stop line ahead, step by step, for 50 s of the program."""
    import libsumo

    world = World(load_scenario(SCENARIO), requirements=Requirements(sensors=(SIGNAL_AHEAD,)))
    try:
        snap = world.reset()
        seen = set()
        stop = world.signal_plan.stops[0]
        for _ in range(500):
            snap = world.step(0.0, -1.0)  # brake to a stop before A1 and watch its light
            d, code, t_switch = snap.sensors.readings[SIGNAL_AHEAD.name]
            state = libsumo.trafficlight.getRedYellowGreenState(stop.tls)
            assert int(code) == classify(state[stop.links[0][1]])
            assert t_switch == pytest.approx(libsumo.trafficlight.getNextSwitch(stop.tls)
                                             - libsumo.simulation.getTime())
            front = snap.proj.s + 0.5 * world.params.length
            assert d == pytest.approx(stop.s_m - front, abs=1e-6)
            seen.add(int(code))
        assert seen == {RED, GREEN}  # the half-offset light A1: red until 45 s, then green (amber at 87 s)
    finally:
        world.close()


@pytest.fixture(scope="module")
def grid_runs() -> dict[str, tuple[dict[str, object], pd.DataFrame]]:
    out = {}
    for ctrl in ("fusion", "fusion_safe", "idm_stanley", "sumo"):
        res = run_episode(SCENARIO, ctrl, duration_s=30.0)
        out[ctrl] = (res.summary, res.trace)
    return out


def test_fusion_runs_the_red_light_and_it_is_counted(grid_runs: dict) -> None:
    summary, trace = grid_runs["fusion"]
    assert summary["red_light_violations"] == 1
    row = trace[trace["red_light_violation"]]
    stop = signal_plan(load_track(str(GRID))).stops[0]
    assert float(row["time"].iloc[0]) < 45.0  # A1 is red until 45 s
    assert float(row["s"].iloc[0]) + 2.25 == pytest.approx(stop.s_m, abs=2.0)  # its front at the stop line


@pytest.mark.parametrize("ctrl", ["fusion_safe", "idm_stanley", "sumo"])
def test_signal_aware_controllers_stop_at_the_red_light(grid_runs: dict, ctrl: str) -> None:
    summary, trace = grid_runs[ctrl]
    assert summary["red_light_violations"] == 0
    stop = signal_plan(load_track(str(GRID))).stops[0]
    front = trace["s"] + 2.25
    waiting = trace[(trace["speed"] < 0.1) & (front < stop.s_m) & (front > stop.s_m - 8.0)]
    assert len(waiting) >= 100, "it did not wait at the red light for 10 s"
    assert float(trace["progress_m"].iloc[-1]) < stop.s_m - 15.0  # still there at 30 s (red until 45 s)


def test_net_with_unreadable_signals_is_one_line_exit_2(tmp_path: Path) -> None:
    """A tlLogic whose phases give fewer signals than the loop's connections use: `cosim check` names the
    scenario, the field and the light, in one line, exit 2 (SUMO itself would fail only when it loads)."""
    text = GRID.read_text()
    broken = text.replace('<phase duration="42" state="GGggrrrrGGggrrrr"/>', '<phase duration="42" state="GGgg"/>', 1)
    assert broken != text
    net = tmp_path / "broken.net.xml"
    net.write_text(broken)
    scn = tmp_path / "broken.toml"
    scn.write_text(f'track = "{net}"\nduration_s = 10.0\n')
    res = _cli("check", str(scn))
    assert res.returncode == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"cosim: error: {scn}: track: net broken.net.xml: tlLogic")
    assert "phase 0" in lines[0]
    run = _cli("run", str(scn), "--controller", "idm_stanley")  # before SUMO starts, the same line
    assert run.returncode == 2 and run.stderr.strip() == lines[0]


def test_batch_summary_and_report_show_red_light_violations(tmp_path: Path) -> None:
    """Through `cosim batch` (workers, summaries, report): fusion's violation is in the summary column and
    in both report tables; fusion_safe's 0 too."""
    out = tmp_path / "out"
    res = _cli("batch", SCENARIO, "--controllers", "fusion,fusion_safe", "--duration", "20", "--out", str(out),
               "--no-progress", "--workers", "1")
    assert res.returncode == 0, res.stderr
    s = pd.read_parquet(out / "summary.parquet").set_index("controller")
    assert s.loc["fusion", "red_light_violations"] == 1 and s.loc["fusion_safe", "red_light_violations"] == 0
    report = (out / "report.md").read_text()
    lines = report.splitlines()
    at = next(k for k, ln in enumerate(lines) if "red-light violations" in ln and ln.startswith("|"))
    col = [c.strip() for c in lines[at].strip("|").split("|")].index("red-light violations")
    table = [ln for ln in lines[at + 2:] if ln.startswith("|")][:2]  # the safety section: one row per controller
    rows = {ln.strip("|").split("|")[0].strip(): ln.strip("|").split("|")[col].strip() for ln in table}
    assert rows["fusion"] == "1" and rows["fusion_safe"] == "0", rows
    assert "red_light_violations" in report  # the per-scenario safety table (cosim.metrics registry)


def test_a_track_folders_signal_program_runs_as_written() -> None:
    """tests/nets/signal_square: netconvert -i reads its .tll.xml (red 30 s, green 27 s, amber 3 s for the
    loop's link); the sensor follows that program, not netconvert's default (always green here)."""
    from cosim.scenario import Scenario
    from cosim.tracks import build_net

    net = build_net(Path(__file__).resolve().parent / "nets" / "signal_square")
    scn = Scenario.model_validate({"name": "square", "track": str(net), "duration_s": 70.0,
                                   "ego": {"start_s_m": 150.0, "speed_mps": 0.0}})
    world = World(scn, requirements=Requirements(sensors=(SIGNAL_AHEAD,)))
    try:
        snap = world.reset()
        states = []
        for _ in range(650):
            snap = world.step(0.0, -1.0)  # hold still 40 m before the light
            states.append((round(snap.time, 1), int(snap.sensors.readings[SIGNAL_AHEAD.name][1])))
    finally:
        world.close()
    by_time = dict(states)
    # the program starts one step before the episode's time 0 (the insertion step)
    assert by_time[1.0] == RED and by_time[29.0] == RED and by_time[31.0] == GREEN and by_time[56.0] == GREEN
    assert by_time[58.5] == AMBER and by_time[61.0] == RED


def test_sumo_cars_stop_at_the_red_light() -> None:
    """The background cars are SUMO's: they queue at red on the loop (SUMO's own junction and signal logic)."""
    import libsumo

    world = World(load_scenario("city_grid_signals_traffic"), requirements=Requirements(sensors=(SIGNAL_AHEAD,)))
    try:
        world.reset()
        waiting_at_red = 0
        for _ in range(600):
            world.step(0.0, -1.0)
            for vid in libsumo.vehicle.getIDList():
                if not vid.startswith("bg") or libsumo.vehicle.getSpeed(vid) > 0.1:
                    continue
                nxt = libsumo.vehicle.getNextTLS(vid)
                if nxt and nxt[0][3] in "rR" and nxt[0][2] < 60.0:
                    waiting_at_red += 1
        moved = [libsumo.vehicle.getDistance(v) for v in libsumo.vehicle.getIDList() if v.startswith("bg")]
    finally:
        world.close()
    assert waiting_at_red > 100  # car-steps standing before a red light
    assert max(moved) > 150.0  # and they drive on at green


def test_amber_stops_only_when_the_stop_is_comfortable() -> None:
    """Amber: stop when v^2 / (2 (d - 1 m)) <= 3.0 m/s^2, drive on otherwise; red: always stop; green: never."""
    from agents.signal_stop import AMBER_COMFORT_DECEL_MPS2, STOP_MARGIN_M, must_stop

    v = 12.0
    d_edge = STOP_MARGIN_M + v * v / (2.0 * AMBER_COMFORT_DECEL_MPS2)  # 25 m: exactly 3.0 m/s^2
    assert must_stop(AMBER, d_edge + 0.5, v) and not must_stop(AMBER, d_edge - 0.5, v)
    assert must_stop(RED, 2.0, v) and must_stop(RED, 150.0, v)
    assert not must_stop(GREEN, 5.0, v)
    assert must_stop(AMBER, 3.0, 0.0)  # standing before an amber light: stay
    # 20 m at 12 m/s (4.0 m/s^2 to stop): drive on when it clears the line before red (1.7 s < 2.5 s) ...
    assert not must_stop(AMBER, 19.0, v, 2.5) and not must_stop(AMBER, 19.0, v)
    # ... stop when red comes first (1.7 s > 1.0 s) and 6 m/s^2 suffices, not when it does not (10 m: 8 m/s^2)
    assert must_stop(AMBER, 19.0, v, 1.0) and not must_stop(AMBER, 10.0, v, 0.5)


def test_actuated_programs_are_read_and_obeyed(tmp_path: Path) -> None:
    """The grid rebuilt with actuated programs (as netconvert makes for OSM imports): the sensor follows SUMO's
    state and its estimate of the next switch, and fusion_safe crosses no red light in 90 s."""
    import libsumo

    from cosim.scenario import Scenario

    cfg = DATA_DIR / "user_nets" / "city_grid.netgcfg"
    net = tmp_path / "actuated.net.xml"
    subprocess.run([sumolib.checkBinary("netgenerate"), "-c", str(cfg), "--tls.default-type", "actuated",
                    "-o", str(net)], check=True, capture_output=True)
    assert 'type="actuated"' in net.read_text()
    scn = Scenario.model_validate({"name": "actuated", "track": str(net), "duration_s": 90.0,
                                   "ego": {"start_s_m": 20.0, "speed_mps": 8.0}, "traffic": {"count": 6}})
    world = World(scn, requirements=Requirements(sensors=(SIGNAL_AHEAD,)))
    codes = set()
    try:
        world.reset()
        for _ in range(300):
            snap = world.step(0.0, -1.0)
            d, code, t_switch = snap.sensors.readings[SIGNAL_AHEAD.name]
            front = snap.proj.s + 0.5 * world.params.length
            stop = min(world.signal_plan.stops, key=lambda st: (st.s_m - front) % world.track.length)
            state = libsumo.trafficlight.getRedYellowGreenState(stop.tls)
            assert int(code) == classify(state[stop.links[0][1]])
            assert t_switch == pytest.approx(libsumo.trafficlight.getNextSwitch(stop.tls) - libsumo.simulation.getTime())
            codes.add(int(code))
    finally:
        world.close()
    assert {RED, GREEN} <= codes, codes  # waiting at A1, red at first, the actuated light changes
    res = run_episode(scn, "fusion_safe")
    assert res.summary["status"] == "ok" and res.summary["red_light_violations"] == 0
    assert res.summary["distance_m"] > 200.0  # it drove on at green
