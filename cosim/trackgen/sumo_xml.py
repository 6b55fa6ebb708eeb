"""A layout as plain SUMO XML: nodes and edges with shapes, straights and corners in driving order.

Edges use ``spreadType="center"``, so an edge's shape is the road axis (corners and straights join
tangentially); coordinates [m] are written with fixed formatting, so the same layout gives the same text.
"""

from __future__ import annotations

import json
import math

import numpy as np

from cosim.trackgen.layout import Layout, _arc_points
from cosim.trackgen.spec import GENERATOR_VERSION

ARC_STEP_M = 2.0  # largest spacing of the shape points on an arc [m]


def _fmt(points: np.ndarray) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in points)


def plain_xml(lay: Layout) -> tuple[str, str]:
    """(nodes, edges) plain SUMO XML of a layout: edges alternate straight / corner, driving order.

    The loop starts in the middle of the longest straight (edge ``start``), the rest of that straight is
    the last edge (``finish``).
    """
    spec = lay.spec
    n = len(lay.corners)
    straights = lay.straights_m
    first = int(np.argmax(straights))  # the straight after corner `first` is split in two
    order = [(first + 1 + k) % n for k in range(n)]  # corners in driving order from the start line
    c0 = lay.corners[first]
    c1 = lay.corners[order[0]]
    mid = ((c0.end[0] + c1.start[0]) / 2.0, (c0.end[1] + c1.start[1]) / 2.0)
    pieces: list[tuple[str, str, np.ndarray]] = []  # (edge id, kind, shape)
    pieces.append(("start", "straight", np.array([mid, c1.start])))
    for k, ci in enumerate(order):
        c = lay.corners[ci]
        pieces.append((f"c{k}", f"corner R {c.radius_m:.1f} m, {math.degrees(c.turn_rad):+.0f} deg",
                       _arc_points(c, ARC_STEP_M)))
        nxt = lay.corners[order[k + 1]] if k + 1 < n else None
        if nxt is not None:
            pieces.append((f"s{k}", "straight", np.array([c.end, nxt.start])))
        else:
            pieces.append(("finish", "straight", np.array([c.end, mid])))
    nodes = [f"n{k}" for k in range(len(pieces))]
    head = (f"<!-- generated track {spec.name}: cosim.trackgen v{GENERATOR_VERSION}, "
            f"{json.dumps(spec.model_dump(), sort_keys=True)} -->\n")
    nod = ['<?xml version="1.0" encoding="UTF-8"?>', head.rstrip(), "<nodes>"]
    for k, (_eid, _kind, shape) in enumerate(pieces):
        x, y = shape[0]
        nod.append(f'    <node id="{nodes[k]}" x="{x:.3f}" y="{y:.3f}" type="priority"/>')
    nod.append("</nodes>")
    edg = ['<?xml version="1.0" encoding="UTF-8"?>', head.rstrip(), "<edges>"]
    for k, (eid, kind, shape) in enumerate(pieces):
        length = float(np.sum(np.hypot(*np.diff(shape, axis=0).T)))
        edg.append(f"    <!-- {eid}: {kind}, {length:.1f} m -->")
        edg.append(f'    <edge id="{eid}" from="{nodes[k]}" to="{nodes[(k + 1) % len(pieces)]}" '
                   f'numLanes="{spec.lanes}" width="{spec.lane_width_m:.3f}" speed="{spec.speed_mps:.3f}" '
                   f'spreadType="center" priority="1" shape="{_fmt(shape)}"/>')
    edg.append("</edges>")
    return "\n".join(nod) + "\n", "\n".join(edg) + "\n"
