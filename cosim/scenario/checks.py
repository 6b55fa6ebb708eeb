"""Scenario checks that need the loaded track: a start within the loop and on the road, lanes that exist
and allow the vehicle classes, named cars clear of the ego, background traffic that fits on the loop.

Units: metres; lane 0 is the rightmost lane.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

from cosim.scenario.errors import ScenarioError
from cosim.scenario.schema import Scenario, TrafficSpec
from cosim.vclasses import background_types, named_type, start_spacing_m

if TYPE_CHECKING:
    from cosim.geometry import Track


def check_against_track(scn: Scenario, track: Track, vehicle_length_m: float, vehicle_width_m: float) -> None:
    """Checks that need the loaded track: start within the loop, lanes that exist, no overlap with the ego."""
    src = scn.source or scn.name
    _check_loop(scn, track, vehicle_length_m, src)
    if scn.ego.start_s_m >= track.length:
        raise ScenarioError(
            src, "ego.start_s_m", f"{scn.ego.start_s_m} m is beyond the loop (length {track.length:.1f} m)"
        )
    start_w = track.width_at(scn.ego.start_s_m)
    if abs(scn.ego.lateral_offset_m) >= start_w / 2:
        raise ScenarioError(
            src, "ego.lateral_offset_m", f"{scn.ego.lateral_offset_m} m is off the {start_w:.1f} m road"
        )
    classes = [("ego.vclass", ego_vclass(scn, track)), ("traffic.vclass", traffic_vclass(scn, track))]
    classes += [(f"traffic.classes[{k}].vclass", c.vclass) for k, c in enumerate(scn.traffic.classes)]
    classes += [(f"vehicles[{k}].vclass", v.vclass) for k, v in enumerate(scn.vehicles) if v.vclass]
    for field, vclass in classes:
        blocked = track.edges_forbidding(vclass)
        if blocked:
            lanes = [ln for ln in track.lanes_forbidding(vclass) if ln.rsplit("_", 1)[0] in blocked]
            raise ScenarioError(src, field, f"vehicle class {vclass!r} may not use lanes {', '.join(lanes)} "
                                "(no lane of their edge allows it): choose a class the net allows")
    ego_lane = track.lane_at(scn.ego.lateral_offset_m, scn.ego.start_s_m)
    edge, _ = track.edge_at(scn.ego.start_s_m)
    vc = ego_vclass(scn, track)
    if f"{edge}_{ego_lane}" in track.lanes_forbidding(vc):
        raise ScenarioError(src, "ego.lateral_offset_m", f"the ego starts on lane {edge}_{ego_lane}, which forbids "
                            f"vehicle class {vc!r}")
    if scn.traffic.lane_weights is not None and len(scn.traffic.lane_weights) != track.lanes:
        raise ScenarioError(
            src, "traffic.lane_weights", f"has {len(scn.traffic.lane_weights)} entries, track has {track.lanes} lanes"
        )
    for k, v in enumerate(scn.vehicles):
        if v.lane >= track.lanes:
            raise ScenarioError(src, f"vehicles[{k}].lane", f"lane {v.lane} does not exist (track has {track.lanes})")
        if abs(v.ahead_m) >= track.length / 2:
            raise ScenarioError(src, f"vehicles[{k}].ahead_m", f"{v.ahead_m} m is more than half the loop")
        lane_y = track.lane_offset(v.lane, (scn.ego.start_s_m + v.ahead_m) % track.length) + v.lateral_offset_m
        if abs(v.lateral_offset_m) > track.lane_width / 2:
            raise ScenarioError(src, f"vehicles[{k}].lateral_offset_m",
                                f"{v.lateral_offset_m} m leaves its {track.lane_width:.2f} m lane")
        body = named_type(scn, track, k)  # its own size: a bus 10 m ahead is on top of the ego, a car not
        if (abs(v.ahead_m) < 0.5 * (vehicle_length_m + body.length)
                and abs(lane_y - scn.ego.lateral_offset_m) < 0.5 * (vehicle_width_m + body.width)):
            raise ScenarioError(src, f"vehicles[{k}]", f"{v.id!r} is placed on top of the ego")
    _check_traffic_fits(scn, track, src)
    from cosim.road import friction_map

    friction_map(scn, track)  # stretches on the loop, the net's lane friction readable
    for k, ev in enumerate(scn.events):
        if ev.lane is not None and ev.lane >= track.lanes:
            raise ScenarioError(src, f"events[{k}].lane", f"lane {ev.lane} does not exist (track has {track.lanes})")


MIN_LOOP_LENGTH_M = 40.0  # shortest loop a scenario may drive [m]; and at least MIN_LOOP_EGO_LENGTHS ego lengths
MIN_LOOP_EGO_LENGTHS = 5


def _check_loop(scn: Scenario, track: Track, vehicle_length_m: float, src: str) -> None:
    """A loop a car can drive: long enough for the ego, and no lane on it with a speed limit of 0."""
    shortest = max(MIN_LOOP_LENGTH_M, MIN_LOOP_EGO_LENGTHS * vehicle_length_m)
    field = "loop_edges" if scn.loop_edges is not None else "track"
    if track.length < shortest:
        raise ScenarioError(src, field, f"the loop is {track.length:.1f} m long, shorter than {shortest:g} m "
                            f"(at least {MIN_LOOP_LENGTH_M:g} m and {MIN_LOOP_EGO_LENGTHS} ego lengths)")
    stopped = sorted({p.edge for p in track.pieces if not p.internal and not p.speed > 0})
    stopped += [ln for ln in _stopped_lanes(scn, {p.edge for p in track.pieces}) if ln.rsplit("_", 1)[0] not in stopped]
    if stopped:
        raise ScenarioError(src, "track", f"lane speed 0 on {', '.join(stopped[:5])}: no vehicle moves there "
                            "(give every lane of the loop a speed > 0 m/s)")


def _stopped_lanes(scn: Scenario, edges: set[str]) -> list[str]:
    """The loop's lanes of a user net whose ``speed`` is not > 0 (the track keeps one speed per edge)."""
    import os

    if not (isinstance(scn.track, str) and scn.track.endswith(".net.xml")):
        return []
    try:
        stamp = os.stat(scn.track).st_mtime_ns
    except OSError:
        return []
    return [ln for ln in _net_stopped_lanes(scn.track, stamp) if ln.rsplit("_", 1)[0] in edges]


@functools.lru_cache(maxsize=32)
def _net_stopped_lanes(net: str, stamp: int) -> tuple[str, ...]:
    """Every normal lane of ``net`` with a speed that is not > 0 (read once per file version)."""
    import xml.etree.ElementTree as ET

    try:
        lanes = ET.parse(net).getroot().iter("lane")
    except (ET.ParseError, OSError):
        return ()  # the net loader reports a broken net
    out = []
    for el in lanes:
        if el.get("id", ":").startswith(":"):
            continue  # junction-internal lanes
        try:
            ok = float(el.get("speed", "1")) > 0
        except ValueError:
            ok = False
        if not ok:
            out.append(str(el.get("id")))
    return tuple(out)


MIN_BACKGROUND_SPACING_M = 8.0  # closest start spacing of background cars on one lane (cosim.session) [m]


def background_lane_counts(traffic: TrafficSpec, n: int, lanes: int) -> list[int]:
    """Background cars per lane: ``n`` split by ``lane_weights`` (largest remainders get the leftovers).

    The same split :class:`cosim.session.SumoSession` uses to place them.
    """
    import numpy as np

    weights = np.asarray(traffic.lane_weights if traffic.lane_weights else [1.0] * lanes, dtype=float)
    counts = np.floor(weights / weights.sum() * n).astype(int)
    for i in np.argsort(-(weights / weights.sum() * n - counts))[: n - counts.sum()]:
        counts[i] += 1
    return [int(c) for c in counts]


def _check_traffic_fits(scn: Scenario, track: Track, src: str) -> None:
    """The background cars must fit on the loop with the ego's clear gaps (otherwise SUMO cannot start)."""
    tr = scn.traffic
    n = tr.vehicle_count(track.length)
    if n == 0:
        return
    free = track.length - tr.clear_ahead_m - tr.clear_behind_m
    field = "traffic.count" if tr.count is not None else "traffic.density_per_km"
    if free <= 0:
        raise ScenarioError(
            src, "traffic", f"clear_ahead_m + clear_behind_m = {tr.clear_ahead_m + tr.clear_behind_m} m "
            f"leave no room on the {track.length:.0f} m loop"
        )
    least = start_spacing_m(background_types(scn, track), MIN_BACKGROUND_SPACING_M)
    for lane, m in enumerate(background_lane_counts(tr, n, track.lanes)):
        if m and free / m < least:
            fit = int(free // least)
            raise ScenarioError(
                src, field, f"{n} vehicles do not fit on the {track.length:.0f} m loop (lane {lane} would "
                f"need {m} cars {free / m:.1f} m apart, min {least:g} m: at most {fit} per lane)"
            )


def ego_vclass(scn: Scenario, track: Track) -> str:
    """The ego's SUMO vehicle class: the scenario's ``ego.vclass``, else one the loop allows."""
    return scn.ego.vclass or track.default_vclass()


def traffic_vclass(scn: Scenario, track: Track) -> str:
    """The background and named cars' SUMO vehicle class: ``traffic.vclass``, else the ego's."""
    return scn.traffic.vclass or ego_vclass(scn, track)
