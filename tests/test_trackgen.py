"""Procedural tracks: every generated loop is valid (no self-overlap of the road, radii and length as
stated), the same spec gives the same net byte for byte, and scenarios and the CLI reach the generator."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np
import pytest

from cosim.cli import main
from cosim.dynamics import VehicleParams
from cosim.scenario import ScenarioError, load_scenario
from cosim.trackgen import (
    FAMILY_DEFAULT,
    TrackGenError,
    TrackGenSpec,
    build,
    check_layout,
    family_spec,
    friction_lap_speed,
    friction_speed_profile,
    generate,
)
from cosim.tracks import load_track


def _segments_cross(p: np.ndarray, q: np.ndarray) -> bool:
    """True when two closed polylines (or one with itself, non-adjacent segments) have crossing segments."""
    a0, a1 = p, np.roll(p, -1, axis=0)
    b0, b1 = q, np.roll(q, -1, axis=0)

    def orient(o: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])

    A0, A1 = a0[:, None], a1[:, None]
    B0, B1 = b0[None, :], b1[None, :]
    d1, d2 = orient(A0, A1, B0), orient(A0, A1, B1)
    d3, d4 = orient(B0, B1, A0), orient(B0, B1, A1)
    cross = (d1 * d2 < 0) & (d3 * d4 < 0)
    if p is q:
        n = len(p)
        i, j = np.indices((n, n))
        cross &= np.minimum((i - j) % n, (j - i) % n) > 1
    return bool(cross.any())


FAMILY_SEEDS = range(0, 12)


@pytest.mark.parametrize("seed", FAMILY_SEEDS)
def test_family_tracks_are_valid_as_stated(seed: int) -> None:
    spec = family_spec(seed)
    lay = generate(spec)
    # the layout: length as asked, the tightest corner exactly min_radius_m, every radius within range
    assert lay.length_m == pytest.approx(spec.length_m, rel=1e-9)
    radii = [c.radius_m for c in lay.corners]
    assert min(radii) == pytest.approx(spec.min_radius_m)
    assert max(radii) <= spec.max_radius_m + 1e-9
    assert len(lay.corners) == spec.corners
    assert min(lay.straights_m) >= spec.min_straight_m - 1e-6
    assert sum(c.turn_rad for c in lay.corners) == pytest.approx(2 * math.pi)  # one counter-clockwise loop
    # the built SUMO net, as the co-simulation sees it
    track = load_track(build(spec))
    assert track.length == pytest.approx(spec.length_m, rel=0.02)
    assert track.width == pytest.approx(spec.width_m, abs=0.01 * spec.lanes)  # SUMO keeps lane widths in cm
    assert track.lanes == spec.lanes
    r_min = 1.0 / float(np.abs(track.curvature).max())
    assert r_min == pytest.approx(spec.min_radius_m, rel=0.25)  # the axis curvature is smoothed over ~6 m
    # the road with its width: neither border crosses itself or the other one, and two stretches of road
    # that are not neighbours along the loop keep the stated clearance between their borders
    left, right = track.border_polylines()
    assert not _segments_cross(left, left)
    assert not _segments_cross(right, right)
    assert not _segments_cross(left, right)
    gap = check_layout(track.centre, spec.width_m, spec.clearance_m, math.pi * spec.min_radius_m)
    assert gap >= spec.width_m + spec.clearance_m - 0.5


def test_check_layout_catches_a_road_that_comes_back_on_itself() -> None:
    # a thin rectangle 8 m tall: its long sides are 8 m apart, too close for a 7 m road with 4 m clearance
    xs = np.arange(0.0, 200.0, 1.0)
    top = np.column_stack((xs[::-1], np.full_like(xs, 8.0)))
    bottom = np.column_stack((xs, np.zeros_like(xs)))
    ring = np.vstack((bottom, top))
    assert check_layout(ring, 7.0, 4.0, math.pi * 10.0) == pytest.approx(8.0, abs=0.01)
    # a wide one is fine
    ring2 = ring * np.array((1.0, 10.0))
    assert check_layout(ring2, 7.0, 4.0, math.pi * 10.0) >= 11.0


def test_same_spec_same_net_byte_for_byte(tmp_path: Path) -> None:
    spec = TrackGenSpec(seed=7, min_radius_m=12.0, corners=9, length_m=1100.0)
    a = build(spec, root=tmp_path / "a").read_bytes()
    b = build(spec, root=tmp_path / "b").read_bytes()
    assert hashlib.sha256(a).hexdigest() == hashlib.sha256(b).hexdigest()
    assert b"generated on" not in a
    other = build(TrackGenSpec(seed=8, min_radius_m=12.0, corners=9, length_m=1100.0), root=tmp_path / "c")
    assert other.read_bytes() != a
    assert family_spec(3) == family_spec(3)
    assert family_spec(3) != family_spec(4)


def test_tight_corners_down_to_10_m() -> None:
    spec = TrackGenSpec(seed=1, min_radius_m=10.0, max_radius_m=12.0, corners=6, length_m=800.0, lanes=2)
    lay = generate(spec)
    assert all(10.0 <= c.radius_m <= 12.0 for c in lay.corners)


def test_impossible_specs_are_refused() -> None:
    with pytest.raises(ValueError, match="min_radius_m"):
        TrackGenSpec(min_radius_m=8.0)  # below 10 m
    with pytest.raises(ValueError, match="max_radius_m"):
        TrackGenSpec(min_radius_m=30.0, max_radius_m=20.0)
    with pytest.raises(ValueError, match="unknown|extra"):
        TrackGenSpec.model_validate({"seed": 1, "corner": 5})
    with pytest.raises(TrackGenError, match="no valid loop"):
        generate(TrackGenSpec(seed=0, length_m=200.0, corners=30, min_radius_m=60.0, max_radius_m=80.0))


def test_scenario_reaches_the_generator(tmp_path: Path) -> None:
    f = tmp_path / "gen.toml"
    f.write_text('track = { generated = { seed = 7, min_radius_m = 15.0, lanes = 3 } }\nduration_s = 5.0\n'
                 "[traffic]\ncount = 0\n")
    scn = load_scenario(f)
    track = load_track(scn.track, scn.loop_edges)
    assert track.lanes == 3
    assert str(scn.track).startswith("gen_s7_")
    assert scn.with_overrides(seed=1).track == scn.track
    bad = tmp_path / "bad.toml"
    bad.write_text('track = { generated = { seed = 7, min_radius_m = 5.0 } }\n')
    with pytest.raises(ScenarioError, match=r"track.*min_radius_m"):
        load_scenario(bad)


def test_cli_generate_writes_net_and_picture(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "gen"
    assert main(["tracks", "generate", "--seed", "5", "--min-radius", "12", "--corners", "7", "--out", str(out)]) == 0
    nets = list(out.glob("*.net.xml"))
    pngs = list(out.glob("*.png"))
    assert len(nets) == 1 and len(pngs) == 1
    assert pngs[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert load_track(nets[0]).length == pytest.approx(1000.0, rel=0.02)
    assert main(["tracks", "generate", "--seed", "5", "--min-radius", "3", "--out", str(out)]) == 2
    assert "min_radius_m" in capsys.readouterr().err


def test_friction_limited_speed() -> None:
    # a circle of radius 50 m at mu 1: sqrt(mu g R) everywhere
    k = np.full(314, 1 / 50.0)
    v = friction_speed_profile(k, 1.0, 1.0, 100.0)
    assert v == pytest.approx(np.full(314, math.sqrt(9.81 * 50.0)))
    # a straight of 100 m between two standstills (kappa huge at the ends): v = sqrt(2 a d) at the middle
    k = np.zeros(100)
    k[0] = 1e9
    v = friction_speed_profile(k, 1.0, 1.0, 1000.0)
    assert v[50] == pytest.approx(math.sqrt(2 * 9.81 * 50.0), rel=0.01)
    oval = load_track("oval")
    v1 = friction_lap_speed(oval)
    assert math.sqrt(9.81 * 100.0) < v1 < 60.0  # faster than its R 100 m corners allow, below top speed
    assert friction_lap_speed(oval, VehicleParams(mu=0.5)) < v1
    assert friction_lap_speed(oval, speed_cap_mps=25.0) == pytest.approx(25.0)  # R 100 m allows 31 m/s


def test_family_keys_are_spec_fields() -> None:
    assert set(FAMILY_DEFAULT) <= set(TrackGenSpec.model_fields)
    with pytest.raises(ValueError, match="unknown track parameters"):
        family_spec(0, {"radius": (1, 2)})


def test_track_parameters_as_distributions(tmp_path: Path) -> None:
    f = tmp_path / "var.toml"
    f.write_text('track = { generated = { seed = 7, min_radius_m = { uniform = [10.0, 20.0] }, '
                 'corners = { choice = [6, 8] } } }\nduration_s = 5.0\n[traffic]\ncount = 0\n')
    nominal = load_scenario(f)
    assert nominal.track.generated.min_radius_m == 15.0 and nominal.track.generated.corners == 6  # type: ignore[union-attr]
    drawn = [load_scenario(f, seed=k).track for k in range(6)]
    radii = [t.generated.min_radius_m for t in drawn]  # type: ignore[union-attr]
    assert all(10.0 <= r <= 20.0 for r in radii) and len(set(radii)) == 6
    assert {t.generated.corners for t in drawn} <= {6, 8}  # type: ignore[union-attr]
    assert load_scenario(f, seed=3).track == drawn[3]
