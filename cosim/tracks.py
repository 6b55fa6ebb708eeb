"""Bundled looped tracks: build their SUMO nets with netconvert (cached) and load them as :class:`Track`.

Sources live in ``sumo_scenarios/tracks/<name>/<name>.nod.xml`` / ``.edg.xml`` (optional ``.con.xml`` and
``.tll.xml``, the traffic-light programs; nodes of ``type="traffic_light"`` get netconvert's default program,
and no option here adds or removes lights).
A bundled track's net is built into the cache folder (``<cache>/tracks/<name>/<name>.net.xml``,
:func:`cosim.paths.cache_dir`), a track folder of the user's into its own ``build/``; either is rebuilt only
when the sources, the netconvert options or SUMO's version change (sha256 recorded next to the net).
"""

from __future__ import annotations

import functools
import hashlib
import subprocess
from pathlib import Path

import numpy as np
import sumolib

from cosim import paths
from cosim.geometry import Piece, Track, mean_axis
from cosim.io import atomic_path, write_atomic
from cosim.loops import NoCircuitError, find_circuit
from cosim.paths import TRACKS_DIR
from cosim.trackgen import GeneratedTrack

NETCONVERT_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization", "true",  # keep the source coordinates [m]
    "--no-turnarounds", "true",
)


class TrackError(ValueError):
    """A track cannot be built or loaded; the message names the file and what is wrong."""


def bundled_tracks() -> list[str]:
    """Names of the bundled tracks (folders with ``<name>.nod.xml`` and ``<name>.edg.xml``)."""
    return sorted(d.name for d in TRACKS_DIR.iterdir()
                  if (d / f"{d.name}.nod.xml").is_file() and (d / f"{d.name}.edg.xml").is_file())


def _source_dir(name_or_dir: str | Path) -> Path:
    """The folder holding a track's plain XML sources (a bundled name or a folder path)."""
    p = Path(name_or_dir)
    if p.is_dir():
        return p.resolve()
    if (TRACKS_DIR / str(name_or_dir)).is_dir():
        return TRACKS_DIR / str(name_or_dir)
    raise TrackError(f"unknown track {str(name_or_dir)!r}: not a folder and not one of {bundled_tracks()}")


def _sources(src: Path) -> list[Path]:
    """The source files of a track folder, nodes and edges required, connections and signal programs optional."""
    name = src.name
    files = [src / f"{name}.nod.xml", src / f"{name}.edg.xml"]
    for f in files:
        if not f.is_file():
            raise TrackError(f"track {name!r}: missing source file {f}")
    optional = [src / f"{name}.con.xml", src / f"{name}.tll.xml"]  # connections, traffic-light programs
    return files + [f for f in optional if f.is_file()]


def _digest(files: list[Path]) -> str:
    """sha256 over the sources' names and contents, the netconvert options and the SUMO version."""
    h = hashlib.sha256()
    for f in files:
        h.update(f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    h.update("\0".join(NETCONVERT_OPTIONS).encode())
    h.update(str(getattr(sumolib, "__version__", "")).encode())
    return h.hexdigest()


def build_net(name_or_dir: str | Path) -> Path:
    """Path of the built ``<name>.net.xml`` of a track, running netconvert only when the sources changed.

    Raises TrackError with the source folder and netconvert's stderr when netconvert fails.
    """
    src = _source_dir(name_or_dir)
    files = _sources(src)
    digest = _digest(files)
    build = paths.cache_dir() / "tracks" / src.name if paths.is_bundled(src) else src / "build"
    net = build / f"{src.name}.net.xml"
    stamp = build / f"{src.name}.net.xml.sha256"
    if net.is_file() and stamp.is_file() and stamp.read_text().strip() == digest:
        return net
    cmd = [sumolib.checkBinary("netconvert"), "-n", str(files[0]), "-e", str(files[1])]
    for f in files[2:]:  # the signal programs of a .tll.xml are the track's, as netconvert -i reads them
        cmd += ["-x" if f.name.endswith(".con.xml") else "-i", str(f)]
    with atomic_path(net) as tmp:
        res = subprocess.run([*cmd, "-o", str(tmp), *NETCONVERT_OPTIONS], capture_output=True, text=True,
                             timeout=300, check=False)
        if res.returncode != 0 or tmp.stat().st_size == 0:
            errors = "\n".join(ln for ln in res.stderr.splitlines() if "SUMO_HOME" not in ln)
            raise TrackError(f"netconvert failed for track {src.name!r} ({files[1]}), "
                             f"exit code {res.returncode}:\n{errors.strip()}")
    write_atomic(stamp, digest)
    return net


def _normal_edges(net: sumolib.net.Net) -> list[sumolib.net.edge.Edge]:
    """The net's non-internal edges, in file order."""
    return [e for e in net.getEdges() if e.getFunction() != "internal"]


def _successors(edge: sumolib.net.edge.Edge) -> list[str]:
    """Ids of the normal edges that ``edge`` connects to."""
    return [e.getID() for e in edge.getOutgoing() if e.getFunction() != "internal"]


def find_loop(net: sumolib.net.Net, net_file: Path | str = "") -> list[str]:
    """The automatic loop of a net: the longest circuit without U-turns or turns tighter than the default
    ego can drive, passing each junction once (:func:`cosim.loops.find_circuit`, which documents the rules
    and the tie-break), starting at its first edge in file order."""
    try:
        return find_circuit(net)
    except NoCircuitError as exc:
        raise TrackError(f"net {Path(net_file).name}: {exc}") from None


def _check_loop(net: sumolib.net.Net, net_file: Path, edges: list[str]) -> None:
    """Raise TrackError unless ``edges`` are normal edges of the net that form a closed loop in order."""
    if not edges:
        raise TrackError(f"net {net_file.name}: the loop needs at least one edge")
    for eid in edges:
        if not net.hasEdge(eid) or net.getEdge(eid).getFunction() == "internal":
            raise TrackError(f"net {net_file.name}: no normal edge {eid!r}")
    for a, b in zip(edges, [*edges[1:], edges[0]], strict=True):
        if b not in _successors(net.getEdge(a)):
            raise TrackError(f"net {net_file.name}: edge {a!r} does not lead to {b!r} (the loop must be closed)")


def _lane_chain(net: sumolib.net.Net, via: str, target: str) -> list[tuple[float, float]]:
    """Shape of a junction passage: the via lane and any further internal lanes up to edge ``target``."""
    shape: list[tuple[float, float]] = []
    lane_id = via
    for _ in range(8):
        lane = net.getLane(lane_id)
        shape.extend(lane.getShape())
        nxt = [c.getViaLaneID() for c in lane.getOutgoing()
               if c.getTo().getID() == target and c.getViaLaneID()]
        if not nxt:
            break
        lane_id = nxt[0]
    return shape


JUMP_TOLERANCE_M = 0.05  # a gap between consecutive stretches of the axis (or of the width) above this is blended
MAX_LATERAL_SLOPE = 0.375  # the blend moves the axis at most this far sideways per metre of arc [m/m]
DENSIFY_SPACING_M = 0.5  # spacing of the axis vertices where a jump is blended [m]


def _smoothstep(u: np.ndarray) -> np.ndarray:
    return u * u * (3.0 - 2.0 * u)


def _densify(points: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """An open polyline and a value per vertex resampled to at most ``DENSIFY_SPACING_M`` apart."""
    c = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))))
    if len(points) < 2 or c[-1] <= 0.0:
        return points, values
    t = np.linspace(0.0, c[-1], max(2, int(np.ceil(c[-1] / DENSIFY_SPACING_M)) + 1))
    xy = np.column_stack((np.interp(t, c, points[:, 0]), np.interp(t, c, points[:, 1])))
    return xy, np.interp(t, c, values)


def blend_jumps(parts: list[np.ndarray], widths: list[np.ndarray]) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Make a closed chain of axis stretches (and the road width along them) continuous.

    Where one stretch ends ``d`` [m] beside the start of the next (a lane count that changes: SUMO's lane
    shapes, and so their mean, move sideways at the node), or the width jumps by ``dw`` [m], both sides are
    moved towards each other with a smoothstep over a window of half-length ``T = max(|d|, |dw|/2) * 1.5 /
    (2 MAX_LATERAL_SLOPE)`` (at least 1 m) centred on the junction: the axis moves at most
    ``MAX_LATERAL_SLOPE`` m sideways per metre of arc, and a border that was continuous (the left border of
    a right lane that ends) stays continuous. Chains without jumps are returned unchanged.
    """
    k = len(parts)
    gaps = [parts[(j + 1) % k][0] - parts[j][-1] for j in range(k)]
    wgaps = [float(widths[(j + 1) % k][0] - widths[j][-1]) for j in range(k)]
    if all(np.hypot(*g) <= JUMP_TOLERANCE_M and abs(w) <= JUMP_TOLERANCE_M for g, w in zip(gaps, wgaps, strict=True)):
        return parts, widths
    dense = [_densify(p, w) for p, w in zip(parts, widths, strict=True)]
    pts = [d[0].copy() for d in dense]
    wds = [d[1].copy() for d in dense]
    # arc position of every vertex on the closed chain (both ends of a gap at the same position)
    arcs, pos = [], 0.0
    for p in pts:
        c = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))))
        arcs.append(pos + c)
        pos += c[-1]
    total = pos
    for j in range(k):
        d, dw = gaps[j], wgaps[j]
        size = max(float(np.hypot(*d)), 0.5 * abs(dw))
        if size <= JUMP_TOLERANCE_M:
            continue
        half = max(1.5 * size / (2.0 * MAX_LATERAL_SLOPE), 1.0)
        boundary = arcs[j][-1]
        for m in range(k):
            rel = (arcs[m] - boundary + 0.5 * total) % total - 0.5 * total  # signed arc distance [m]
            r = _smoothstep(np.clip((rel + half) / (2.0 * half), 0.0, 1.0))
            after = rel >= 0.0 if m == (j + 1) % k else rel > 0.0  # the next stretch starts at rel >= 0
            shift = np.where(after, r - 1.0, r)  # before the junction: +r d, after it: -(1 - r) d
            inside = np.abs(rel) < half
            pts[m][inside] += shift[inside, None] * d
            wds[m][inside] += shift[inside] * dw
    return pts, wds


def _track_from_net(net: sumolib.net.Net, net_file: Path, edges: list[str], name: str) -> Track:
    """Assemble the closed road axis (edges + junction lanes) of a validated loop and build the Track.

    Each stretch carries its width [m] per vertex (an edge: the sum of its lane widths; a junction: blended
    linearly from the edge before to the edge after), its lanes' widths and vehicle-class permissions.
    Jumps between stretches (lane counts that change) are blended by :func:`blend_jumps`.
    """
    raw: list[tuple[np.ndarray, np.ndarray, Piece]] = []

    def lane_info(edge: sumolib.net.edge.Edge) -> tuple[tuple[float, ...], tuple[frozenset[str], ...]]:
        lanes = edge.getLanes()
        return (tuple(ln.getWidth() for ln in lanes),
                tuple(frozenset(getattr(ln, "_allowed", ()) or ()) for ln in lanes))

    widths, lane_counts = [], []
    for k, eid in enumerate(edges):
        edge = net.getEdge(eid)
        lanes = edge.getLanes()
        lw, allowed = lane_info(edge)
        w = sum(lw)
        widths.append(w)
        lane_counts.append(len(lanes))
        axis = mean_axis([ln.getShape() for ln in lanes])
        raw.append((axis, np.full(len(axis), w),
                    Piece(0.0, 0.0, eid, False, edge.getSpeed(), tuple(ln.getLength() for ln in lanes), lw, allowed)))
        nxt = edges[(k + 1) % len(edges)]
        conns = [c for to, cs in edge.getOutgoing().items() if to.getID() == nxt for c in cs]
        vias = [c.getViaLaneID() for c in conns if c.getViaLaneID()]
        if vias:
            nxt_edge = net.getEdge(nxt)
            shapes = [_lane_chain(net, v, nxt) for v in vias]
            speed = min(net.getLane(v).getSpeed() for v in vias)
            via_axis = mean_axis(shapes)
            w_next = sum(ln.getWidth() for ln in nxt_edge.getLanes())
            c = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(via_axis, axis=0).T))))
            frac = c / c[-1] if c[-1] > 0 else np.zeros(len(c))
            nlw, nallowed = lane_info(nxt_edge)
            raw.append((via_axis, w + frac * (w_next - w),
                        Piece(0.0, 0.0, nxt, True, speed, tuple(0.0 for _ in nxt_edge.getLanes()), nlw, nallowed)))
    parts, part_widths = blend_jumps([r[0] for r in raw], [r[1] for r in raw])
    pts_out: list[np.ndarray] = []
    w_out: list[np.ndarray] = []
    specs: list[Piece] = []
    s_raw = 0.0
    last: np.ndarray | None = None
    for points, wv, piece in zip(parts, part_widths, (r[2] for r in raw), strict=True):
        if last is not None and np.hypot(*(points[0] - last)) < 1e-6:
            points, wv = points[1:], wv[1:]
        if len(points) == 0:
            continue
        start = last if last is not None else points[0]
        seq = np.vstack((start[None, :], points))
        specs.append(Piece(s_raw, s_raw, piece.edge, piece.internal, piece.speed, piece.lane_lengths,
                           piece.lane_widths, piece.allowed))
        s_raw += float(np.sum(np.hypot(*np.diff(seq, axis=0).T)))
        pts_out.append(points)
        w_out.append(wv)
        last = points[-1]
    axis = np.vstack(pts_out)
    wall = np.concatenate(w_out)
    if np.hypot(*(axis[-1] - axis[0])) < 1e-6:
        axis, wall = axis[:-1], wall[:-1]
    uniform = bool(np.all(wall == wall[0]))
    return Track(name, net_file, tuple(edges), axis, specs, min(lane_counts), min(widths),
                 None if uniform else wall)


@functools.lru_cache(maxsize=32)
def _load(net_file: str, edges: tuple[str, ...] | None, mtime_ns: int, name: str) -> Track:
    """Read a net and build its Track (cached per file, loop and modification time)."""
    path = Path(net_file)
    try:
        net = sumolib.net.readNet(net_file, withInternal=True)
    except Exception as exc:  # sumolib raises bare SAX / OSError on broken files
        raise TrackError(f"net {path.name}: cannot be read ({exc})") from exc
    if edges is None:
        loop = find_loop(net, path)
    else:
        loop = list(edges)
        _check_loop(net, path, loop)
    return _track_from_net(net, path, loop, name)


def load_track(name_or_net_path: str | Path | GeneratedTrack, edges: list[str] | None = None) -> Track:
    """Load a bundled track by name (building its net if needed), a user net by a path ending in .net.xml,
    or a generated track (:class:`cosim.trackgen.GeneratedTrack`, generated and built once, then cached).

    ``edges`` is the loop in driving order; None finds the longest closed loop automatically.
    """
    if isinstance(name_or_net_path, GeneratedTrack):
        from cosim.trackgen import TrackGenError, build

        try:
            name_or_net_path = build(name_or_net_path.generated)
        except TrackGenError as exc:
            raise TrackError(f"generated track {name_or_net_path}: {exc}") from None
    text = str(name_or_net_path)
    if text.endswith(".net.xml"):
        path = Path(text).resolve()
        if not path.is_file():
            raise TrackError(f"net {path}: no such file")
        name = path.name[: -len(".net.xml")]
    else:
        path = build_net(name_or_net_path)
        name = path.name[: -len(".net.xml")]
    key = tuple(edges) if edges is not None else None
    return _load(str(path), key, path.stat().st_mtime_ns, name)
