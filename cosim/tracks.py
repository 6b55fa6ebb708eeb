"""Bundled looped tracks: build their SUMO nets with netconvert (cached) and load them as :class:`Track`.

Sources live in ``sumo_scenarios/tracks/<name>/<name>.nod.xml`` / ``.edg.xml`` (optional ``.con.xml``);
the net is built into ``sumo_scenarios/tracks/<name>/build/<name>.net.xml`` (gitignored) and rebuilt only
when the sources or the netconvert options change (sha256 recorded next to the net).
"""

from __future__ import annotations

import functools
import hashlib
import os
import subprocess
import tempfile
from pathlib import Path

import sumolib

from cosim.geometry import Track, mean_axis
from cosim.trackgen import GeneratedTrack

TRACKS_DIR = Path(__file__).resolve().parent.parent / "sumo_scenarios" / "tracks"
NETCONVERT_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization", "true",  # keep the source coordinates [m]
    "--no-turnarounds", "true",
)
_MAX_CYCLE_EXPANSIONS = 200_000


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
    """The source files of a track folder, nodes and edges required, connections optional."""
    name = src.name
    files = [src / f"{name}.nod.xml", src / f"{name}.edg.xml"]
    for f in files:
        if not f.is_file():
            raise TrackError(f"track {name!r}: missing source file {f}")
    con = src / f"{name}.con.xml"
    return files + ([con] if con.is_file() else [])


def _digest(files: list[Path]) -> str:
    """sha256 over the sources' names and contents, the netconvert options and the SUMO version."""
    h = hashlib.sha256()
    for f in files:
        h.update(f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    h.update("\0".join(NETCONVERT_OPTIONS).encode())
    h.update(str(getattr(sumolib, "__version__", "")).encode())
    return h.hexdigest()


def _write_atomic(path: Path, data: bytes) -> None:
    """Write bytes to ``path`` via a temporary file in the same folder and os.replace."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def build_net(name_or_dir: str | Path) -> Path:
    """Path of the built ``<name>.net.xml`` of a track, running netconvert only when the sources changed.

    Raises TrackError with the source folder and netconvert's stderr when netconvert fails.
    """
    src = _source_dir(name_or_dir)
    files = _sources(src)
    digest = _digest(files)
    build = src / "build"
    net = build / f"{src.name}.net.xml"
    stamp = build / f"{src.name}.net.xml.sha256"
    if net.is_file() and stamp.is_file() and stamp.read_text().strip() == digest:
        return net
    build.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=build, prefix=f".{src.name}.", suffix=".net.xml")
    os.close(fd)
    cmd = [sumolib.checkBinary("netconvert"), "-n", str(files[0]), "-e", str(files[1])]
    if len(files) > 2:
        cmd += ["-x", str(files[2])]
    cmd += ["-o", tmp, *NETCONVERT_OPTIONS]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)
        if res.returncode != 0 or not Path(tmp).is_file() or Path(tmp).stat().st_size == 0:
            errors = "\n".join(ln for ln in res.stderr.splitlines() if "SUMO_HOME" not in ln)
            raise TrackError(f"netconvert failed for track {src.name!r} ({files[1]}), "
                             f"exit code {res.returncode}:\n{errors.strip()}")
        os.replace(tmp, net)
    finally:
        Path(tmp).unlink(missing_ok=True)
    _write_atomic(stamp, digest.encode())
    return net


def _normal_edges(net: sumolib.net.Net) -> list[sumolib.net.edge.Edge]:
    """The net's non-internal edges, in file order."""
    return [e for e in net.getEdges() if e.getFunction() != "internal"]


def _successors(edge: sumolib.net.edge.Edge) -> list[str]:
    """Ids of the normal edges that ``edge`` connects to."""
    return [e.getID() for e in edge.getOutgoing() if e.getFunction() != "internal"]


def find_loop(net: sumolib.net.Net, net_file: Path | str = "") -> list[str]:
    """Longest simple directed cycle of normal edges (by length), starting at its first edge in file order."""
    edges = _normal_edges(net)
    order = {e.getID(): k for k, e in enumerate(edges)}
    succ = {e.getID(): _successors(e) for e in edges}
    length = {e.getID(): e.getLength() for e in edges}
    best: tuple[float, list[str]] = (0.0, [])
    expansions = 0
    for start in order:  # cycles whose smallest-order edge is `start`
        stack = [(start, [start], length[start])]
        while stack:
            cur, path, total = stack.pop()
            expansions += 1
            if expansions > _MAX_CYCLE_EXPANSIONS:
                raise TrackError(f"net {Path(net_file).name}: too many cycles to search; give the loop's edges")
            for nxt in succ[cur]:
                if nxt == start:
                    if total > best[0]:
                        best = (total, path)
                elif order[nxt] > order[start] and nxt not in path:
                    stack.append((nxt, [*path, nxt], total + length[nxt]))
    if not best[1]:
        raise TrackError(f"net {Path(net_file).name}: no closed loop of edges found")
    return best[1]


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


def _track_from_net(net: sumolib.net.Net, net_file: Path, edges: list[str], name: str) -> Track:
    """Assemble the closed road axis (edges + junction lanes) of a validated loop and build the Track."""
    import numpy as np

    parts: list[np.ndarray] = []
    specs: list[tuple[float, str, bool, float, tuple[float, ...]]] = []
    s_raw = 0.0
    last: np.ndarray | None = None

    def add(points: np.ndarray, edge: str, internal: bool, speed: float, lane_lengths: tuple[float, ...]) -> None:
        nonlocal s_raw, last
        if last is not None and np.hypot(*(points[0] - last)) < 1e-6:
            points = points[1:]
        if len(points) == 0:
            return
        start = last if last is not None else points[0]
        seq = np.vstack((start[None, :], points))
        specs.append((s_raw, edge, internal, speed, lane_lengths))
        s_raw += float(np.sum(np.hypot(*np.diff(seq, axis=0).T)))
        parts.append(points)
        last = points[-1]

    widths, lane_counts = [], []
    for k, eid in enumerate(edges):
        edge = net.getEdge(eid)
        lanes = edge.getLanes()
        widths.append(sum(ln.getWidth() for ln in lanes))
        lane_counts.append(len(lanes))
        add(mean_axis([ln.getShape() for ln in lanes]), eid, False, edge.getSpeed(),
            tuple(ln.getLength() for ln in lanes))
        nxt = edges[(k + 1) % len(edges)]
        conns = [c for to, cs in edge.getOutgoing().items() if to.getID() == nxt for c in cs]
        vias = [c.getViaLaneID() for c in conns if c.getViaLaneID()]
        if vias:
            shapes = [_lane_chain(net, v, nxt) for v in vias]
            speed = min(net.getLane(v).getSpeed() for v in vias)
            nxt_lanes = net.getEdge(nxt).getLanes()
            add(mean_axis(shapes), nxt, True, speed, tuple(0.0 for _ in nxt_lanes))
    axis = np.vstack(parts)
    if np.hypot(*(axis[-1] - axis[0])) < 1e-6:
        axis = axis[:-1]
    return Track(name, net_file, tuple(edges), axis, specs, min(lane_counts), min(widths))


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
        from cosim.trackgen import build

        name_or_net_path = build(name_or_net_path.generated)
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
