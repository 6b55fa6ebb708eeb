"""User nets as SUMO users have them (real netconvert, real SUMO): lane permissions and lane counts that change.

The nets are plain XML in tests/nets/<name>/ built with netconvert (``cosim.tracks.build_net``):

* ``vip_loop``: every lane allows only ``vip`` (as the circuit of SUMO's racing game);
* ``lane_ban``: lane 1 of edge e2 only is forbidden to passenger cars;
* ``merge_loop``: 2 lanes of 3.5 m feed 1 lane of 4 m, then 2 lanes of 3 m, then 1 lane of 3.5 m, with SUMO's
  default ``spreadType="right"`` (the lanes' mean axis moves sideways where the count changes).
* ``side_roads``: a rectangle loop with dead-end side roads, built with turnarounds in the test (the loop found
  automatically must not detour down them).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.geometry import Track
from cosim.runner import run_episode
from cosim.scenario import Scenario, ScenarioError, check_against_track
from cosim.tracks import build_net, load_track

NETS = Path(__file__).resolve().parent / "nets"
MAX_LATERAL_JUMP_M_PER_M = 0.5  # the stated tolerance: the axis moves at most this far sideways per metre


def _net(name: str) -> str:
    return str(build_net(NETS / name))


def _scenario(name: str, **kw: object) -> Scenario:
    data: dict[str, object] = {"name": name, "track": _net(name), "duration_s": 20.0}
    data.update(kw)
    return Scenario.model_validate(data)


def lateral_jump_per_metre(track: Track) -> float:
    """Largest sideways step [m] of the resampled (~1 m) axis off the straight continuation of the previous segment."""
    c = track.centre
    seg = np.roll(c, -1, axis=0) - c
    th = np.arctan2(seg[:, 1], seg[:, 0])
    dth = (np.roll(th, -1) - th + np.pi) % (2 * np.pi) - np.pi
    return float(np.max(np.abs(np.sin(dth)) * np.hypot(*np.roll(seg, -1, axis=0).T)))


# ------------------------------------------------------------------------------------------ permissions
def test_vip_only_loop_drives_with_the_class_of_the_net() -> None:
    track = load_track(_net("vip_loop"))
    assert track.default_vclass() == "vip"
    assert track.lanes_forbidding("passenger") == [f"e{k}_{i}" for k in range(4) for i in range(2)]
    scn = _scenario("vip_loop", traffic={"count": 8}, ego={"target_speed_mps": 14.0})
    res = run_episode(scn, "tracking", seed=0)
    assert res.summary["status"] == "ok", res.summary["error"]
    assert res.summary["distance_m"] > 200.0
    assert res.trace["n_neighbours"].max() > 0  # the background cars were inserted and seen


def test_forbidden_class_is_named_by_lane() -> None:
    scn = _scenario("vip_loop", ego={"vclass": "passenger"})
    with pytest.raises(ScenarioError) as err:
        check_against_track(scn, load_track(scn.track), 4.5, 1.8)
    msg = str(err.value)
    assert "ego.vclass" in msg and "'passenger'" in msg and "e0_0" in msg and "e3_1" in msg


def test_unknown_vclass_is_one_line() -> None:
    with pytest.raises(ValueError, match="not a SUMO vehicle class"):
        _scenario("vip_loop", traffic={"vclass": "racecar"})


def test_lane_forbidden_on_one_edge_keeps_passenger_and_sumo_respects_it() -> None:
    track = load_track(_net("lane_ban"))
    assert track.default_vclass() == "passenger"
    assert track.lanes_forbidding("passenger") == ["e2_1"]
    scn = _scenario("lane_ban", duration_s=40.0, traffic={"count": 20, "lane_weights": [1.0, 1.0]},
                    ego={"target_speed_mps": 14.0})
    res = run_episode(scn, "tracking", seed=0)
    assert res.summary["status"] == "ok", res.summary["error"]


def test_cosim_check_names_the_forbidding_lanes(tmp_path: Path) -> None:
    toml = tmp_path / "ban.toml"
    toml.write_text(f'track = "{_net("lane_ban")}"\nduration_s = 10.0\n')
    out = subprocess.run([sys.executable, "-m", "cosim.cli", "check", str(toml)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "e2_1" in out.stdout and "passenger" in out.stdout
    bad = tmp_path / "vip.toml"
    bad.write_text(f'track = "{_net("vip_loop")}"\n[ego]\nvclass = "passenger"\n')
    out = subprocess.run([sys.executable, "-m", "cosim.cli", "check", str(bad)], capture_output=True, text=True)
    assert out.returncode == 2
    assert len(out.stderr.strip().splitlines()) == 1 and "e1_0" in out.stderr and "Traceback" not in out.stderr


# ------------------------------------------------------------------------------------------ lane counts
def test_lane_count_change_gives_a_continuous_axis_and_borders() -> None:
    track = load_track(_net("merge_loop"))
    assert lateral_jump_per_metre(track) < MAX_LATERAL_JUMP_M_PER_M
    for border in track.border_polylines():
        steps = np.hypot(*(np.roll(border, -1, axis=0) - border).T)
        assert steps.max() < 1.0 + MAX_LATERAL_JUMP_M_PER_M + 0.1  # no fold, no gap
    # width and lane count per arc length: 7 m / 2 lanes on e0, 4 m / 1 lane on e1, 6 m / 2 on e2, 3.5 m / 1 on e3
    for edge, width, lanes in (("e0", 7.0, 2), ("e1", 4.0, 1), ("e2", 6.0, 2), ("e3", 3.5, 1)):
        piece = next(p for p in track.pieces if p.edge == edge and not p.internal)
        mid = 0.5 * (piece.s0 + piece.s1)
        assert track.width_at(mid) == pytest.approx(width)
        assert track.lanes_at(mid) == lanes
        assert track.lane_at(0.5 * width - 0.1, mid) == lanes - 1 and track.lane_at(-0.5 * width + 0.1, mid) == 0
        with pytest.raises(ValueError):
            track.lane_offset(lanes, mid)
        # range finders and the off-road test against the local borders
        x, y, h = track.pose_at(mid, 0.0)
        left, right = track.range_finders(x, y, h, (-90.0, 90.0), 200.0, s_hint=mid)
        assert left == pytest.approx(0.5 * width, abs=0.05) and right == pytest.approx(0.5 * width, abs=0.05)
        x, y, h = track.pose_at(mid, 0.5 * width + 0.2)
        assert (track.range_finders(x, y, h, (0.0,), 200.0, s_hint=mid) == -1.0).all()


def test_tracking_drives_three_laps_of_a_lane_count_change_on_the_road() -> None:
    scn = _scenario("merge_loop", duration_s=160.0)
    res = run_episode(scn, "tracking", seed=0)
    s, tr = res.summary, res.trace
    assert s["status"] == "ok"
    assert tr["laps"].max() >= 3.0
    assert s["offroad_events"] == 0 and tr["track_pos"].abs().max() < 1.0


def test_found_loop_never_detours_down_a_dead_end(tmp_path: Path) -> None:
    """Built as SUMO users build nets (netconvert's default turnarounds): the loop found passes each junction once."""
    import sumolib

    src = NETS / "side_roads"
    net = tmp_path / "side_roads.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(src / "side_roads.nod.xml"), "-e",
                    str(src / "side_roads.edg.xml"), "-o", str(net), "--offset.disable-normalization", "true"],
                   check=True, capture_output=True)
    track = load_track(net)
    assert [p.edge for p in track.pieces if not p.internal] == ["ab", "bc", "cd", "da"]
    assert track.length < 1000.0  # 900 m of edges plus the corners, not 1400 m with two U-turns
    assert lateral_jump_per_metre(track) < MAX_LATERAL_JUMP_M_PER_M


# ------------------------------------------------------------------------------------------ results
def test_traces_carry_run_keys_and_units_and_concatenate(tmp_path: Path) -> None:
    from cosim.batch import make_jobs, run_batch
    from cosim.results import load

    run_batch(make_jobs(["oval_empty"], ["tracking"], [0, 1], duration_s=3.0), tmp_path, workers=1, progress=False)
    res = load(tmp_path)
    one = res.trace("oval_empty", "tracking", 1)
    assert list(one.columns[:3]) == ["scenario", "controller", "seed"] and (one["seed"] == 1).all()
    assert one.attrs["units"]["speed"] == "m/s" and one.attrs["units"]["time"] == "s"
    both = res.traces(controller="tracking")
    assert len(both) == 2 * len(one) == 60
    assert both.groupby("seed")["time"].max().tolist() == pytest.approx([3.0, 3.0])
    assert both.attrs["units"]["e"] == "m"
