"""Vehicle classes and their sizes as SUMO has them: the default vehicle type SUMO builds for each vClass.

SUMO gives every vehicle class its own default type (``passenger`` 5 x 1.8 m, ``truck`` 7.1 x 2.4 m,
``bus`` 12 x 2.5 m, ``motorcycle`` 2.2 x 0.9 m, ...; SUMOVTypeParameter's class defaults). Rather than a copy
of that table, :func:`sumo_class_sizes` asks the installed SUMO: it loads one ``<vType vClass=...>`` per class
(no length or width given) into a short SUMO run over TraCI and reads back each type's length, width and
minimum gap. The answer is cached per process and class set (it does not depend on the net).

Sizes are body length (bumper to bumper) and width [m]; SUMO's position of a vehicle is its front bumper.
"""

from __future__ import annotations

import functools
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import sumolib

if TYPE_CHECKING:
    from cosim.geometry import Track
    from cosim.scenario import Scenario

MAX_LENGTH_M = 60.0  # longest body a scenario may set [m] (a long articulated bus is 25 m, a road train 53 m)
MAX_WIDTH_M = 5.0  # widest body a scenario may set [m] (wide loads are about 4.5 m)
LEGACY_SIZE_M = (4.5, 1.8)  # the project's car when no class is named: length, width [m] (the paper's)


@dataclass(frozen=True, slots=True)
class ClassSize:
    """SUMO's default type for one vehicle class: ``length``, ``width``, ``min_gap`` [m]."""

    length: float
    width: float
    min_gap: float


def known_vclasses() -> tuple[str, ...]:
    """The vehicle class names SUMO accepts (deprecated ones left out), sorted."""
    from sumolib.net.lane import SUMO_VEHICLE_CLASSES, SUMO_VEHICLE_CLASSES_DEPRECATED

    return tuple(sorted(set(SUMO_VEHICLE_CLASSES) - set(SUMO_VEHICLE_CLASSES_DEPRECATED)))


_EMPTY_NET = """<net version="1.20" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,0.00" origBoundary="0.00,0.00,100.00,0.00"
   projParameter="!"/>
  <edge id="e" from="a" to="b" priority="1">
    <lane id="e_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
  </edge>
  <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
  <junction id="b" type="dead_end" x="100.00" y="0.00" incLanes="e_0" intLanes="" shape="100.00,-3.20 100.00,0.00"/>
</net>
"""


@functools.lru_cache(maxsize=16)
def sumo_class_sizes(vclasses: tuple[str, ...]) -> dict[str, ClassSize]:
    """SUMO's default length, width and minimum gap [m] for each class, read from the installed SUMO.

    Runs ``sumo`` once (a separate process over TraCI, so a libsumo simulation of this process is left
    alone) on a one-edge net with one vType per class. Unknown classes raise ValueError.
    """
    import traci

    bad = sorted(set(vclasses) - set(known_vclasses()))
    if bad:
        raise ValueError(f"{bad[0]!r} is not a SUMO vehicle class")
    with tempfile.TemporaryDirectory(prefix="cosim-vclass-") as tmp:
        net, routes = Path(tmp) / "one.net.xml", Path(tmp) / "types.rou.xml"
        net.write_text(_EMPTY_NET)
        types = "\n".join(f'  <vType id="t{k}" vClass="{vc}"/>' for k, vc in enumerate(vclasses))
        routes.write_text(f"<routes>\n{types}\n</routes>\n")
        cmd = [sumolib.checkBinary("sumo"), "-n", str(net), "-r", str(routes), "--no-step-log", "true",
               "--no-warnings", "true", "--duration-log.disable", "true", "--end", "1"]
        from cosim.session import _labels, _traci_connection  # the session's TraCI start (free port, retries)

        conn = _traci_connection(traci, cmd, f"cosim-vclass-{os.getpid()}-{next(_labels)}")
        try:
            vt = conn.vehicletype
            out = {vc: ClassSize(vt.getLength(f"t{k}"), vt.getWidth(f"t{k}"), vt.getMinGap(f"t{k}"))
                   for k, vc in enumerate(vclasses)}
        finally:
            conn.close()
    return out


def class_size(vclass: str) -> ClassSize:
    """SUMO's default size of one class (:func:`sumo_class_sizes` for that class alone, cached)."""
    return sumo_class_sizes((vclass,))[vclass]


# ------------------------------------------------------------------------------------------ a scenario's types
@dataclass(frozen=True, slots=True)
class VehicleType:
    """One SUMO vType the session writes: ``id``, ``vclass``, body ``length`` and ``width`` [m]."""

    id: str
    vclass: str
    length: float
    width: float


def _sized(type_id: str, vclass: str, named: bool, length: float | None, width: float | None) -> VehicleType:
    """A type of class ``vclass``: the given size, else SUMO's for the class when the class was named, else
    the project's 4.5 x 1.8 m car (so scenarios that name no class keep the size they always had)."""
    if named and (length is None or width is None):
        size = class_size(vclass)
        default = (size.length, size.width)
    else:
        default = LEGACY_SIZE_M
    return VehicleType(type_id, vclass, default[0] if length is None else length,
                       default[1] if width is None else width)


def background_types(scn: Scenario, track: Track) -> tuple[tuple[VehicleType, float], ...]:
    """The background traffic's types with their shares: ``[traffic] classes``, else one type ``bg``."""
    from cosim.scenario import traffic_vclass

    tr = scn.traffic
    if not tr.classes:
        return ((_sized("bg", traffic_vclass(scn, track), tr.vclass is not None, None, None), 1.0),)
    sumo_class_sizes(tuple(c.vclass for c in tr.classes))  # one SUMO run for all of them
    return tuple((_sized(f"bg_{c.vclass}", c.vclass, True, c.length_m, c.width_m), c.share) for c in tr.classes)


def named_type(scn: Scenario, track: Track, k: int) -> VehicleType:
    """The type of named vehicle ``k``: the shared ``named`` type unless it has a class or size of its own."""
    from cosim.scenario import traffic_vclass

    v = scn.vehicles[k]
    if v.vclass is None and v.length_m is None and v.width_m is None:
        return _sized("named", traffic_vclass(scn, track), scn.traffic.vclass is not None, None, None)
    vclass = v.vclass or traffic_vclass(scn, track)
    return _sized(f"named_{v.id}", vclass, v.vclass is not None or scn.traffic.vclass is not None,
                  v.length_m, v.width_m)


def class_counts(shares: tuple[float, ...], n: int) -> list[int]:
    """``n`` vehicles split by ``shares`` (largest remainders get the leftovers; ties to the first)."""
    raw = [s * n for s in shares]
    counts = [int(r) for r in raw]
    for i in sorted(range(len(raw)), key=lambda i: (counts[i] - raw[i], i))[: n - sum(counts)]:
        counts[i] += 1
    return counts


def start_spacing_m(types: tuple[tuple[VehicleType, float], ...], floor_m: float) -> float:
    """Closest start spacing of background cars on one lane [m]: ``floor_m``, or more for long bodies
    (the longest body plus SUMO's minimum gap and 1 m)."""
    longest = max((t.length + class_size(t.vclass).min_gap + 1.0 for t, _ in types
                   if t.length > LEGACY_SIZE_M[0]), default=0.0)
    return max(floor_m, longest)
