"""Generated tracks on disk: plain XML sources written once, built with netconvert into the cache.

A track goes to ``<cache>/generated/<name>/`` (:func:`generated_dir`, under :func:`cosim.paths.cache_dir`),
built like the bundled tracks (:mod:`cosim.tracks`). netconvert's header comment (its date and the paths it
was given) is dropped, so the same spec gives the same net file byte for byte.
"""

from __future__ import annotations

import re
from pathlib import Path

from cosim.io import write_atomic
from cosim.paths import cache_dir
from cosim.trackgen.layout import generate
from cosim.trackgen.spec import TrackGenSpec
from cosim.trackgen.sumo_xml import plain_xml


def _write_if_changed(path: Path, text: str) -> None:
    data = text.encode()
    if path.is_file() and path.read_bytes() == data:
        return
    write_atomic(path, data)


_HEADER = re.compile(rb"<!-- generated on .*?-->\s*", re.DOTALL)


def generated_dir() -> Path:
    """Cache of generated tracks: ``<name>/<name>.{nod,edg}.xml`` and ``<name>/build/<name>.net.xml``."""
    return cache_dir() / "generated"


def write_sources(spec: TrackGenSpec, root: Path | None = None) -> Path:
    """Write ``<root>/<name>/<name>.{nod,edg}.xml`` for a spec (unchanged files are not touched)."""
    folder = (root or generated_dir()) / spec.name
    folder.mkdir(parents=True, exist_ok=True)
    nod, edg = plain_xml(generate(spec))
    _write_if_changed(folder / f"{spec.name}.nod.xml", nod)
    _write_if_changed(folder / f"{spec.name}.edg.xml", edg)
    return folder


_BUILT: dict[tuple[TrackGenSpec, Path | None], Path] = {}


def build(spec: TrackGenSpec, root: Path | None = None) -> Path:
    """The built ``.net.xml`` of a generated track (generated, written and netconverted once, then cached
    on disk and, per process, in memory)."""
    from cosim.tracks import build_net

    hit = _BUILT.get((spec, root))
    if hit is not None and hit.is_file():
        return hit
    net = build_net(write_sources(spec, root))
    data = net.read_bytes()
    stripped = _HEADER.sub(b"", data, count=1)
    if stripped != data:  # netconvert's header holds the date and the paths: drop it (byte-for-byte nets)
        stamp = net.with_name(net.name + ".sha256")
        digest = stamp.read_bytes()
        _write_if_changed(net, stripped.decode())
        write_atomic(stamp, digest)  # the sources did not change: keep the cache valid
    _BUILT[(spec, root)] = net
    return net
