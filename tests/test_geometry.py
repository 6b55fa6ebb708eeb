"""Track geometry and bundled track nets, checked on real SUMO nets built with netconvert (no mocks)."""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import sumolib
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.geometry import Track
from cosim.tracks import TRACKS_DIR, TrackError, build_net, bundled_tracks, load_track

TRACKS = ["oval", "roadcourse", "narrow"]
EXPECTED = {  # name: (lanes, width [m], min length [m], max length [m])
    "oval": (3, 9.99, 1150.0, 1250.0),
    "roadcourse": (3, 9.99, 1500.0, 2000.0),
    "narrow": (2, 6.0, 800.0, 1000.0),
}
HYP = settings(max_examples=150, deadline=None)


def xml_axis_length(name: str) -> float:
    """Sum of the edge shape lengths [m] written in the track's .edg.xml."""
    text = (TRACKS_DIR / name / f"{name}.edg.xml").read_text()
    total = 0.0
    for shape in re.findall(r'shape="([^"]+)"', text):
        pts = [tuple(map(float, p.split(","))) for p in shape.split()]
        total += sum(math.dist(a, b) for a, b in zip(pts[:-1], pts[1:], strict=True))
    return total


@pytest.fixture(scope="module", params=TRACKS)
def track(request: pytest.FixtureRequest) -> Track:
    return load_track(request.param)


def test_bundled_tracks_listed() -> None:
    assert set(TRACKS) <= set(bundled_tracks())


def test_net_builds_and_loop_closes(track: Track) -> None:
    net = sumolib.net.readNet(str(track.net_file), withInternal=True)
    assert track.net_file.is_file() and track.net_file.name == f"{track.name}.net.xml"
    for a, b in zip(track.edges, track.edges[1:] + track.edges[:1], strict=True):
        edge = net.getEdge(a)
        conns = [c for to, cs in edge.getOutgoing().items() if to.getID() == b for c in cs]
        # every lane i continues on lane i of the next edge
        assert sorted((c.getFromLane().getIndex(), c.getToLane().getIndex()) for c in conns) == [
            (i, i) for i in range(len(edge.getLanes()))
        ]


def test_figures_match_the_xml(track: Track) -> None:
    lanes, width, lo, hi = EXPECTED[track.name]
    assert track.lanes == lanes
    assert track.width == pytest.approx(width, abs=1e-6)
    assert track.lane_width == pytest.approx(width / lanes)
    assert lo <= track.length <= hi
    assert track.length == pytest.approx(xml_axis_length(track.name), rel=2e-3)
    spacing = np.diff(track.s_nodes)
    assert spacing.max() < 1.1 and spacing.min() > 0.9
    assert track.centre.shape == (len(track.s_nodes), 2)
    assert 0 < track.speed_limit <= track.max_speed_limit


def test_speed_limits() -> None:
    oval, rc, narrow = (load_track(n) for n in TRACKS)
    assert oval.speed_limit == pytest.approx(25.0) and oval.max_speed_limit == pytest.approx(25.0)
    assert narrow.speed_limit == pytest.approx(20.0)
    assert rc.max_speed_limit == pytest.approx(27.0)
    limits = [rc.speed_limit_at(s) for s in np.arange(0.0, rc.length, 2.0)]
    assert min(limits) == pytest.approx(13.0)
    assert rc.speed_limit_at(10.0) == pytest.approx(27.0)  # main straight
    assert 13.0 < rc.speed_limit < 27.0


@HYP
@given(st.data())
def test_centreline_points_have_zero_offset(data: st.DataObject) -> None:
    for name in TRACKS:
        tr = load_track(name)
        s = data.draw(st.floats(0.0, tr.length, exclude_max=True))
        x, y, h = tr.pose_at(s)
        for hint in (None, s + 3.0):
            p = tr.project(x, y, h, s_hint=hint)
            assert abs(p.e) < 1e-6
            assert abs(tr.delta_s(s, p.s)) < 1e-6
            assert abs(p.heading_error) < 1e-9
            assert 0.0 <= p.s < tr.length


@HYP
@given(st.data())
def test_left_normal_offset_gives_e(data: st.DataObject) -> None:
    for name in TRACKS:
        tr = load_track(name)
        s = data.draw(st.floats(0.0, tr.length, exclude_max=True))
        d = data.draw(st.floats(-0.499 * tr.width, 0.499 * tr.width))
        x0, y0, h = tr.pose_at(s)
        x, y = x0 - d * math.sin(h), y0 + d * math.cos(h)  # left normal of the heading
        p = tr.project(x, y, h, s_hint=s - 2.0)
        assert p.e == pytest.approx(d, abs=2e-3)
        assert abs(tr.delta_s(s, p.s)) < 0.15  # polyline frame vs exact normal
        assert abs(p.heading_error) < 0.03


@HYP
@given(st.data())
def test_pose_project_round_trip(data: st.DataObject) -> None:
    for name in TRACKS:
        tr = load_track(name)
        s = data.draw(st.floats(0.0, tr.length, exclude_max=True))
        e = data.draw(st.floats(-0.6 * tr.width, 0.6 * tr.width))
        yaw = data.draw(st.floats(-math.pi, math.pi))
        x, y, h = tr.pose_at(s, e)
        for hint in (None, s + 4.0, s - 4.0):
            p = tr.project(x, y, yaw, s_hint=hint)
            assert p.e == pytest.approx(e, abs=1e-6)
            assert abs(tr.delta_s(s, p.s)) < 1e-6
            assert abs(math.remainder(p.heading_error - (h - yaw), 2 * math.pi)) < 1e-6
            assert -math.pi <= p.heading_error < math.pi
        assert np.allclose(tr.pose_at(p.s, p.e)[:2], (x, y), atol=1e-6)


def test_arc_length_grows_along_the_loop(track: Track) -> None:
    ss = []
    hint = None
    for s in np.arange(0.3, 2 * track.length, 0.7):
        x, y, h = track.pose_at(s, 0.25 * track.width)
        p = track.project(x, y, h, s_hint=hint)
        hint = p.s
        ss.append(p.s)
    steps = np.diff(ss)
    assert np.sum(steps < 0) == 1  # from lap 1 into lap 2: one wrap
    assert np.all(steps[steps > 0] < 1.0)


def test_heading_error_sign(track: Track) -> None:
    x, y, h = track.pose_at(50.0)
    assert track.project(x, y, h - 0.2).heading_error == pytest.approx(0.2, abs=1e-9)
    assert track.project(x, y, h + math.pi).heading_error == pytest.approx(-math.pi, abs=1e-9)


def test_curvature_sign_and_magnitude() -> None:
    oval = load_track("oval")
    s_mid_curve = 286.0 + 0.5 * math.pi * 100.0 * 0.5  # 45 deg into the first curve
    assert oval.curvature_at(s_mid_curve) == pytest.approx(1 / 100.0, rel=0.05)
    assert oval.project(*oval.pose_at(s_mid_curve)).curvature == pytest.approx(1 / 100.0, rel=0.05)
    assert abs(oval.curvature_at(140.0)) < 1e-6
    assert np.all(oval.curvature > -1e-6)  # counter-clockwise: only left turns
    turn = np.sum(oval.curvature * np.diff(np.append(oval.s_nodes, oval.length)))
    assert turn == pytest.approx(2 * math.pi, rel=0.01)
    rc = load_track("roadcourse")
    assert 1 / rc.curvature.max() == pytest.approx(22.0, rel=0.1)  # hairpin
    assert rc.curvature.min() < -1 / 60.0  # right-hand bends exist
    narrow = load_track("narrow")
    assert 1 / narrow.curvature.max() == pytest.approx(30.0, rel=0.1)


def test_range_finders_on_oval_straight() -> None:
    oval = load_track("oval")
    angles = (-90, -45, 0, 45, 90)
    x, y, h = oval.pose_at(100.0)
    r = oval.range_finders(x, y, h, angles, s_hint=100.0)
    half = oval.width / 2
    assert r[0] == pytest.approx(half, abs=1e-6) and r[4] == pytest.approx(half, abs=1e-6)
    assert r[1] == pytest.approx(half * math.sqrt(2), abs=1e-6)
    assert r[2] > 150.0
    assert np.array_equal(r, oval.range_finders(x, y, h, angles))  # same without hint
    # shifted 2 m to the left: the left ray shortens
    x2, y2, _ = oval.pose_at(100.0, 2.0)
    r2 = oval.range_finders(x2, y2, h, angles, max_range=50.0)
    assert r2[0] == pytest.approx(half - 2.0, abs=1e-6) and r2[4] == pytest.approx(half + 2.0, abs=1e-6)
    assert r2[2] == 50.0


def test_range_finders_inside_curves_stay_within_road(track: Track) -> None:
    rng = np.random.default_rng(3)
    angles = np.linspace(-90, 90, 19)
    for s in rng.uniform(0, track.length, 50):
        x, y, h = track.pose_at(s, rng.uniform(-0.45, 0.45) * track.width)
        r = track.range_finders(x, y, h, angles, s_hint=s)
        assert np.all(r > 0) and np.all(r <= 200.0)
        assert min(r[0], r[-1]) <= track.width  # a side ray always meets a border nearby
        for ang, dist in zip(angles, r, strict=True):  # the hit point lies on a border
            if dist < 200.0:
                phi = h - math.radians(ang)
                p = track.project(x + dist * math.cos(phi), y + dist * math.sin(phi))
                assert abs(abs(p.e) - track.width / 2) < 0.05


def test_range_finders_off_road(track: Track) -> None:
    x, y, h = track.pose_at(30.0, 0.5 * track.width + 0.3)
    r = track.range_finders(x, y, h, list(range(-90, 91, 10)))
    assert r.shape == (19,) and np.all(r == -1.0)


def test_delta_s_and_edge_at(track: Track) -> None:
    L = track.length
    assert track.delta_s(L - 1.0, 2.0) == pytest.approx(3.0)
    assert track.delta_s(2.0, L - 1.0) == pytest.approx(-3.0)
    assert track.delta_s(0.0, L / 2) == pytest.approx(L / 2)
    assert track.edge_at(0.5) == (track.edges[0], pytest.approx(0.5))
    seen = [track.edge_at(s)[0] for s in np.arange(0.0, L, 1.0)]
    assert list(dict.fromkeys(seen)) == list(track.edges)
    left, right = track.border_polylines()
    assert left.shape == right.shape == track.centre.shape
    assert np.allclose(np.hypot(*(left - right).T), track.width)


def test_build_cache_and_rebuild(tmp_path: Path) -> None:
    src = tmp_path / "oval"
    shutil.copytree(TRACKS_DIR / "oval", src, ignore=shutil.ignore_patterns("build"))
    net = build_net(src)
    assert net == src / "build" / "oval.net.xml" and net.is_file()
    st1 = net.stat()
    assert build_net(src) == net
    st2 = net.stat()
    assert (st2.st_ino, st2.st_mtime_ns) == (st1.st_ino, st1.st_mtime_ns)  # not rebuilt
    edg = src / "oval.edg.xml"
    edg.write_text(edg.read_text().replace('speed="25"', 'speed="24"'))
    build_net(src)
    st3 = net.stat()
    assert (st3.st_ino, st3.st_mtime_ns) != (st1.st_ino, st1.st_mtime_ns)
    assert load_track(str(net)).speed_limit == pytest.approx(24.0)
    assert not list((src / "build").glob("*.tmp")) and not list((src / "build").glob(".oval.*"))


def test_netconvert_failure_is_reported(tmp_path: Path) -> None:
    src = tmp_path / "broken"
    src.mkdir()
    (src / "broken.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/></nodes>\n')
    (src / "broken.edg.xml").write_text('<edges><edge id="x" from="a" to="nowhere"/></edges>\n')
    with pytest.raises(TrackError, match="broken") as err:
        build_net(src)
    assert "nowhere" in str(err.value)  # netconvert's own message is included
    with pytest.raises(TrackError, match="unknown track"):
        build_net("no_such_track")


def test_open_loop_is_rejected() -> None:
    net = build_net("oval")
    with pytest.raises(TrackError) as err:
        load_track(str(net), edges=["e0", "e1", "e3", "e4", "e5"])
    msg = str(err.value)
    assert "oval.net.xml" in msg and "'e1'" in msg and "'e3'" in msg and "closed" in msg
    with pytest.raises(TrackError, match="'e9'"):
        load_track(str(net), edges=["e0", "e9"])
    with pytest.raises(TrackError, match="no such file"):
        load_track("/nonexistent/x.net.xml")


def test_auto_loop_discovery_matches(track: Track) -> None:
    user = load_track(str(track.net_file))
    assert user.edges == track.edges == tuple(f"e{k}" for k in range(len(track.edges)))
    explicit = load_track(str(track.net_file), edges=list(track.edges))
    assert explicit.length == pytest.approx(track.length)
    assert load_track(track.name) is track  # cached


def test_lane_positions_match_sumo(track: Track, tmp_path: Path) -> None:
    """SUMO drives every lane of the loop: no teleports, and lane positions agree with the frame."""
    import libsumo

    route = track.edges[1:] + track.edges[:1]  # start away from the first junction
    rou = tmp_path / "loop.rou.xml"
    rou.write_text(f'<routes><route id="loop" edges="{" ".join(route)}" repeat="5"/></routes>\n')
    s_start = track.pieces[[p.edge for p in track.pieces].index(route[0])].s0 + 30.0
    libsumo.start([sumolib.checkBinary("sumo"), "-n", str(track.net_file), "-r", str(rou),
                   "--no-step-log", "true", "--no-warnings", "true", "--step-length", "0.5"])
    try:
        ids = []
        for lane in range(track.lanes):
            edge, idx, pos = track.lane_position(s_start, lane)
            assert edge == route[0]
            vid = f"v{lane}"
            libsumo.vehicle.add(vid, "loop", departLane=str(idx), departPos=f"{pos:.3f}", departSpeed="0")
            ids.append(vid)
        libsumo.simulationStep()
        for lane, vid in enumerate(ids):
            x, y = libsumo.vehicle.getPosition(vid)
            ex, ey, _ = track.pose_at(s_start, track.lane_offset(lane))
            assert math.hypot(x - ex, y - ey) < 0.5
            assert track.lane_at(track.project(x, y).e) == lane
        teleports = 0
        for _ in range(300):
            libsumo.simulationStep()
            teleports += libsumo.simulation.getStartingTeleportNumber()
        assert teleports == 0
        assert sorted(libsumo.vehicle.getIDList()) == ids
        for vid in ids:
            assert libsumo.vehicle.getDistance(vid) > 0.8 * track.length
            assert libsumo.vehicle.getRoadID(vid) in track.edges or libsumo.vehicle.getRoadID(vid).startswith(":")
    finally:
        libsumo.close()
