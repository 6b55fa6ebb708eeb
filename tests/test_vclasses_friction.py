"""Vehicle classes with SUMO's sizes and road friction along the loop, on real SUMO.

* the sizes come from SUMO's own default type per class, and every body the world sees is SUMO's;
* a truck's real length shortens the gap to it and turns a near miss into a collision;
* a motorcycle fits beside the ego where a car does not;
* a wet patch: the dynamics use the friction under the car (larger deviation at the same speed), the
  friction-ahead sensor sees it coming, the net's own lane ``friction`` is read;
* bad input: one line, exit 2, naming the file, the field and the reason.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from cosim.control import Requirements
from cosim.road import FRICTION_AHEAD, friction_map
from cosim.runner import run_episode
from cosim.scenario import Scenario
from cosim.sensors import RANGE_FINDERS
from cosim.session import OTHER_LENGTH_M
from cosim.tracks import load_track
from cosim.vclasses import class_counts, class_size, sumo_class_sizes
from cosim.world import World

ROOT = Path(__file__).resolve().parent.parent


def _scn(**kw: object) -> Scenario:
    base: dict[str, object] = {"name": "t", "track": "oval", "duration_s": 20.0}
    base.update(kw)
    return Scenario.model_validate(base)


# ------------------------------------------------------------------------------------------ classes
def test_class_sizes_are_sumos_and_the_mix_follows_the_shares() -> None:
    sizes = sumo_class_sizes(("passenger", "truck", "bus", "motorcycle"))
    assert sizes["truck"].length > sizes["passenger"].length > sizes["motorcycle"].length
    assert sizes["bus"].width > sizes["passenger"].width > sizes["motorcycle"].width
    scn = _scn(traffic={"count": 20, "classes": [
        {"vclass": "passenger", "share": 0.5}, {"vclass": "truck", "share": 0.3},
        {"vclass": "motorcycle", "share": 0.2, "length_m": 2.5}]})
    w = World(scn, seed=3)
    try:
        w.reset()
        ts = w.session.ts
        got: dict[str, int] = {}
        for vid in ts.vehicle.getIDList():
            if not vid.startswith("bg"):
                continue
            vc = ts.vehicle.getVehicleClass(vid)
            assert w.session.vclass_of[vid] == vc
            want = (2.5, sizes["motorcycle"].width) if vc == "motorcycle" else (sizes[vc].length, sizes[vc].width)
            assert (ts.vehicle.getLength(vid), ts.vehicle.getWidth(vid)) == pytest.approx(want)
            got[vc] = got.get(vc, 0) + 1
        assert got == {"passenger": 10, "truck": 6, "motorcycle": 4}
        nb = w.snapshot.neighbours if w.snapshot else None
        assert nb is not None and len(nb) > 0
        for vid, length in zip(nb.ids, nb.length, strict=True):  # the sensors' bodies are SUMO's
            assert length == pytest.approx(ts.vehicle.getLength(vid))
    finally:
        w.close()


def test_class_counts_split_by_largest_remainder() -> None:
    assert class_counts((0.5, 0.3, 0.2), 7) == [4, 2, 1]
    assert sum(class_counts((0.6, 0.2, 0.1, 0.1), 33)) == 33


def _stop_behind(vclass: str | None, ahead_m: float) -> tuple[float, int, str, float]:
    """The ego brakes fully from 10 m/s towards a stopped named vehicle: (first gap [m], collisions, class, length)."""
    veh: dict[str, object] = {"id": "lead", "ahead_m": ahead_m, "lane": 1, "speed_mps": 0.0}
    if vclass:
        veh["vclass"] = vclass
    scn = _scn(ego={"start_s_m": 30.0, "speed_mps": 10.0}, traffic={"count": 0}, vehicles=[veh])
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        first_gap = snap.contact.gaps[snap.neighbours.ids.index("lead")]
        for _ in range(40):
            snap = w.step(0.0, -1.0)
        w.monitor.finish()
        ev = w.monitor.collisions
        return first_gap, len(ev), ev[0].other_vclass if ev else "", ev[0].other_length_m if ev else math.nan
    finally:
        w.close()


def test_a_trucks_real_length_changes_the_gap_and_the_collision() -> None:
    truck = class_size("truck").length
    # where the ego stops: braking from 10 m/s towards a car far ahead
    far_gap, n, _, _ = _stop_behind(None, 40.0)
    assert n == 0
    scn = _scn(ego={"start_s_m": 30.0, "speed_mps": 10.0}, traffic={"count": 0})
    w = World(scn, seed=0)
    try:
        w.reset()
        for _ in range(40):
            snap = w.step(0.0, -1.0)
        travelled = snap.progress_m
        assert snap.ego.speed < 0.05
    finally:
        w.close()
    # a vehicle centre at A: the ego's front stops 0.6 m short of a car's rear, 0.7 m into a truck's
    ahead = travelled + 0.5 * 4.5 + 0.5 * OTHER_LENGTH_M + 0.6
    assert 0.5 * (truck - OTHER_LENGTH_M) > 0.6 + 0.1
    car_gap, car_hits, _, _ = _stop_behind(None, ahead)
    truck_gap, truck_hits, vclass, length = _stop_behind("truck", ahead)
    assert car_gap - truck_gap == pytest.approx(0.5 * (truck - OTHER_LENGTH_M), abs=0.02)
    assert car_hits == 0 and truck_hits == 1
    assert vclass == "truck" and length == pytest.approx(truck)


def _pass_beside(vclass: str | None) -> tuple[int, float]:
    """The ego coasts at 15 m/s past a stopped vehicle in the next lane pushed 1.6 m towards the ego:
    (collisions, smallest gap to it [m])."""
    veh: dict[str, object] = {"id": "side", "ahead_m": 30.0, "lane": 2, "lateral_offset_m": -1.6, "speed_mps": 0.0}
    if vclass:
        veh["vclass"] = vclass
    scn = _scn(ego={"start_s_m": 20.0, "speed_mps": 15.0}, traffic={"count": 0}, vehicles=[veh],
               sumo={"lateral_resolution_m": 0.4})
    w = World(scn, seed=0)
    try:
        snap = w.reset()
        gaps = []
        for _ in range(40):
            snap = w.step(0.0, 0.0)
            if "side" in snap.neighbours.ids:
                gaps.append(snap.contact.gaps[snap.neighbours.ids.index("side")])
        w.monitor.finish()
        return len(w.monitor.collisions), min(gaps)
    finally:
        w.close()


def test_a_motorcycle_fits_beside_where_a_car_does_not() -> None:
    lane = load_track("oval", None).lane_width
    centres = lane - 1.6  # lateral distance between the two centres [m]
    moto = class_size("motorcycle")
    assert 0.5 * (1.8 + 1.8) > centres > 0.5 * (1.8 + moto.width) + 0.2
    car_hits, car_gap = _pass_beside(None)
    moto_hits, moto_gap = _pass_beside("motorcycle")
    assert car_hits == 1 and car_gap == 0.0
    assert moto_hits == 0
    assert moto_gap == pytest.approx(centres - 0.5 * (1.8 + moto.width), abs=0.05)


def test_the_safety_layer_sees_each_body() -> None:
    """fusion_safe's obstacles carry SUMO's sizes: a bus ahead is 12 m long for it, not 4.5 m."""
    from agents.safety import ego_state, obstacles

    scn = _scn(ego={"start_s_m": 30.0, "speed_mps": 10.0}, traffic={"count": 0},
               vehicles=[{"id": "b", "ahead_m": 40.0, "lane": 1, "speed_mps": 5.0, "vclass": "bus"}])
    w = World(scn, seed=0, requirements=Requirements(sensors=(RANGE_FINDERS,)))
    try:
        snap = w.reset()
        obs = obstacles(snap.sensors, w.track, ego_state(snap.sensors, w.track))
        bus = class_size("bus")
        assert [(o.length, o.width) for o in obs] == [pytest.approx((bus.length, bus.width))]
        assert obs[0].extra_half_length == pytest.approx(0.5 * (bus.length - 4.5))
    finally:
        w.close()


# ------------------------------------------------------------------------------------------ friction
def test_the_friction_map_stretches_wrap_and_edges() -> None:
    track = load_track("oval", None)
    L = track.length
    scn = _scn(road={"friction": [{"from_s_m": 1100.0, "to_s_m": 50.0, "mu": 0.5},
                                  {"edges": ["e2"], "mu": 0.3}, {"from_s_m": 20.0, "to_s_m": 30.0, "mu": 0.9}]})
    fm = friction_map(scn, track)
    e2 = [p for p in track.pieces if p.edge == "e2" and not p.internal][0]
    assert fm.mu_at(1150.0) == 0.5 and fm.mu_at(10.0) == 0.5 and fm.mu_at(25.0) == 0.9 and fm.mu_at(60.0) == 1.0
    assert fm.mu_at(e2.s0 + 1.0) == 0.3 and fm.mu_at(e2.s1 - 1.0) == 0.3 and fm.mu_at(L + 10.0) == 0.5
    assert list(fm.ahead(1090.0, (0.0, 20.0, 200.0))) == [1.0, 0.5, 1.0]


def test_the_nets_own_lane_friction_is_read(tmp_path: Path) -> None:
    track = load_track("oval", None)
    text = Path(track.net_file).read_text()
    text = text.replace('<lane id="e3_0"', '<lane id="e3_0" friction="0.6"', 1)
    assert 'friction="0.6"' in text
    net = tmp_path / "wet.net.xml"
    net.write_text(text)
    scn = _scn(track=str(net), loop_edges=list(track.edges))
    user = load_track(str(net), list(track.edges))
    e3 = [p for p in user.pieces if p.edge == "e3" and not p.internal][0]
    fm = friction_map(scn, user)
    assert fm.mu_at(e3.s0 + 5.0) == 0.6 and fm.mu_at(e3.s0 - 20.0) == 1.0


def _curve(mu: float | None) -> dict[str, float]:
    road = {"friction": [{"from_s_m": 290.0, "to_s_m": 600.0, "mu": mu}]} if mu else {}
    scn = _scn(duration_s=14.0, ego={"start_s_m": 200.0, "speed_mps": 20.0, "target_speed_mps": 20.0},
               traffic={"count": 0}, road=road)
    res = run_episode(scn, "tracking", seed=0)
    t = res.trace
    curve = t[(t["s"] > 300.0) & (t["s"] < 550.0)]
    return {"lat_dev_max": float(res.summary["lat_dev_max_m"]), "vy_max": float(curve["vy"].abs().max()),
            "speed": float(curve["speed"].mean())}


def test_a_wet_patch_in_the_curve_is_felt() -> None:
    """The same controller, speed and curve (R = 100 m at 20 m/s: 4 m/s^2): on mu 0.3 (2.9 m/s^2 of grip)
    the car slides wide; dry it does not."""
    dry, wet = _curve(None), _curve(0.3)
    assert wet["lat_dev_max"] > dry["lat_dev_max"] + 1.0
    assert wet["vy_max"] > 2.0 * dry["vy_max"]


def test_the_world_uses_the_friction_under_the_car_and_the_sensor_sees_it_ahead() -> None:
    scn = _scn(ego={"start_s_m": 100.0, "speed_mps": 10.0}, traffic={"count": 0},
               road={"friction": [{"from_s_m": 150.0, "to_s_m": 160.0, "mu": 0.2}]})
    w = World(scn, seed=0, requirements=Requirements(sensors=(FRICTION_AHEAD,)))
    try:
        snap = w.reset()
        first = snap.sensors.readings["friction_ahead"]
        assert list(first) == [1.0, 1.0, 1.0, 0.2, 1.0, 1.0]  # 0, 10, 25, 50, 100, 150 m ahead of s = 100
        seen = []
        for _ in range(100):
            seen.append((snap.proj.s, w.params_here().mu))  # the step about to be taken, from the car's s
            snap = w.step(0.0, 0.2)
        assert snap.proj.s > 170.0
        assert {mu for s, mu in seen if 150.0 < s < 160.0} == {0.2}
        assert {mu for s, mu in seen if s < 149.0 or s > 161.0} == {1.0}
    finally:
        w.close()


# ------------------------------------------------------------------------------------------ bad input
BAD = [
    ("shares.toml", '[traffic]\ncount = 10\n[[traffic.classes]]\nvclass = "passenger"\nshare = 0.5\n'
     '[[traffic.classes]]\nvclass = "truck"\nshare = 0.3\n', "traffic.classes", "sum to 0.8, not 1"),
    ("unknown.toml", '[traffic]\ncount = 10\n[[traffic.classes]]\nvclass = "tank"\nshare = 1.0\n',
     "traffic.classes[0].vclass", "'tank' is not a SUMO vehicle class"),
    ("zero.toml", '[traffic]\ncount = 10\n[[traffic.classes]]\nvclass = "truck"\nshare = 1.0\nlength_m = 0\n',
     "traffic.classes[0].length_m", "greater than 0"),
    ("long.toml", '[[vehicles]]\nid = "lead"\nahead_m = 30\nvclass = "bus"\nlength_m = 100.0\n',
     "vehicles[0].length_m", "less than or equal to 60"),
    ("outside.toml", '[[road.friction]]\nfrom_s_m = 1000\nto_s_m = 1500\nmu = 0.5\n',
     "road.friction[0].to_s_m", "outside the loop"),
    ("mu0.toml", '[[road.friction]]\nfrom_s_m = 10\nto_s_m = 50\nmu = 0\n', "road.friction[0].mu", "greater than 0"),
    ("mu40.toml", '[[road.friction]]\nfrom_s_m = 10\nto_s_m = 50\nmu = 40\n', "road.friction[0].mu",
     "less than or equal to 2"),
    ("edge.toml", '[[road.friction]]\nedges = ["nope"]\nmu = 0.5\n', "road.friction[0].edges",
     "'nope' is not on the loop"),
]


def test_bad_classes_and_friction_get_one_line_and_exit_2(tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    for name, body, field, reason in BAD:
        f = tmp_path / name
        f.write_text('track = "oval"\n' + body)
        p = subprocess.run([sys.executable, "-m", "cosim", "check", str(f)], capture_output=True, text=True,
                           env=env, cwd=ROOT)
        assert p.returncode == 2, (name, p.stdout, p.stderr)
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"cosim: error: {f}: {field}: "), (name, p.stderr)
        assert reason in lines[0], (name, lines[0])


def test_fusion_safe_plans_for_the_wet_patch_it_senses_ahead() -> None:
    """At 20 m/s into R = 100 m on mu 0.4 (3.9 m/s^2 of grip, 4 needed): fusion_safe reads the friction ahead,
    slows before the patch and stays on the road; on the dry twin it keeps its speed."""
    def run(mu: float | None) -> tuple[dict[str, object], float]:
        road = {"friction": [{"from_s_m": 290.0, "to_s_m": 450.0, "mu": mu}]} if mu else {}
        scn = _scn(duration_s=25.0, ego={"start_s_m": 150.0, "speed_mps": 20.0, "target_speed_mps": 20.0},
                   traffic={"count": 0}, road=road)
        res = run_episode(scn, "fusion_safe", seed=0)
        t = res.trace
        return res.summary, float(t[(t["s"] > 290.0) & (t["s"] < 450.0)]["speed"].mean())

    (dry, v_dry), (wet, v_wet) = run(None), run(0.4)
    assert dry["status"] == "ok" and dry["offroad_events"] == 0
    assert wet["status"] == "ok" and wet["offroad_events"] == 0 and wet["collisions"] == 0
    assert v_wet < v_dry - 1.0
    assert v_wet < math.sqrt(0.4 * 9.81 * 100.0)  # below the wet curve's grip limit


@pytest.mark.parametrize("value", ["0", "-0.5", "wet"])
def test_a_net_with_an_unusable_lane_friction_is_refused_in_one_line(tmp_path: Path, value: str) -> None:
    track = load_track("oval", None)
    net = tmp_path / "bad.net.xml"
    net.write_text(Path(track.net_file).read_text().replace('<lane id="e1_0"', f'<lane id="e1_0" friction="{value}"', 1))
    scn = tmp_path / "s.toml"
    scn.write_text(f'track = "{net}"\nloop_edges = {list(track.edges)!r}\n'.replace("'", '"'))
    p = subprocess.run([sys.executable, "-m", "cosim", "check", str(scn)], capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, cwd=ROOT)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"cosim: error: {net}: lane e1_0 friction: "), p.stderr
    assert "not a road friction" in lines[0]


def test_the_report_breaks_collisions_down_by_class(tmp_path: Path) -> None:
    """The paper's fusion runs into the slow truck and the bus beside it; the run's collisions name their
    classes and sizes, and the batch report counts them per class."""
    from analysis.report import write_report
    from cosim.batch import make_jobs, run_batch

    run_batch(make_jobs(["slow_truck_bus"], ["fusion"], [0], duration_s=20.0), tmp_path, workers=1, progress=False)
    runs = list((tmp_path / "runs").iterdir())
    col = pd.read_parquet(runs[0] / "collisions.parquet")
    assert set(col["other_vclass"]) == {"truck", "bus"}
    for vc, length in zip(col["other_vclass"], col["other_length_m"], strict=True):
        assert length == pytest.approx(class_size(vc).length)
    text = write_report(tmp_path).read_text()
    section = text.split("## Collisions by partner vehicle class")[1].split("##")[0]
    n_bus, n_truck = int((col["other_vclass"] == "bus").sum()), int((col["other_vclass"] == "truck").sum())
    assert "| controller | bus | truck |" in section and f"| fusion | {n_bus} | {n_truck} |" in section


def test_the_ego_has_its_class_and_its_size_in_sumo_and_in_the_contacts() -> None:
    """An ego of class delivery, 6.5 x 2.16 m: SUMO's ego vehicle has that class and body, and the gap to a car
    20 m ahead is 1 m shorter than the default 4.5 m ego's."""
    def gap(ego: dict[str, object]) -> tuple[float, tuple[float, float, str]]:
        scn = _scn(ego={"start_s_m": 30.0, "speed_mps": 5.0, **ego}, traffic={"count": 0},
                   vehicles=[{"id": "car", "ahead_m": 20.0, "lane": 1, "speed_mps": 5.0}])
        w = World(scn, seed=0)
        try:
            snap = w.reset()
            v = w.session.ts.vehicle
            return (snap.contact.gaps[snap.neighbours.ids.index("car")],
                    (v.getLength("ego"), v.getWidth("ego"), v.getVehicleClass("ego")))
        finally:
            w.close()

    g_van, body = gap({"vclass": "delivery", "vehicle": {"length": 6.5, "width": 2.16}})
    g_car, _ = gap({})
    assert body == (pytest.approx(6.5), pytest.approx(2.16), "delivery")
    assert g_car - g_van == pytest.approx(0.5 * (6.5 - 4.5), abs=0.02)
