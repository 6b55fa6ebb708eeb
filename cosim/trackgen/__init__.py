"""Procedural tracks: closed loops of straights and circular corners, written as plain SUMO XML.

A generated track is fixed by a :class:`TrackGenSpec` (a seed and a handful of parameters, all with units:
lengths in metres, speeds in m/s). Modules, in the order a track is made:

- :mod:`~cosim.trackgen.spec`: the parameters, their scenario form :class:`GeneratedTrack`, :class:`TrackGenError`;
- :mod:`~cosim.trackgen.layout`: the seeded draw of a valid loop (polygon, fillets of radius
  ``[min_radius_m, max_radius_m]``, scaled to ``length_m``, no self-overlap), :func:`generate`;
- :mod:`~cosim.trackgen.sumo_xml`: the layout as plain SUMO nodes and edges, :func:`plain_xml`;
- :mod:`~cosim.trackgen.netconvert`: sources and net in the cache (:func:`generated_dir`), :func:`build`;
- :mod:`~cosim.trackgen.friction`: the friction-limited speed profile and lap speed of a track;
- :mod:`~cosim.trackgen.family`: the family training draws tracks from (:data:`FAMILY_DEFAULT`);
- :mod:`~cosim.trackgen.png` and :mod:`~cosim.trackgen.cli`: a picture, and ``cosim tracks generate``.

In a scenario: ``track = { generated = { seed = 7, min_radius_m = 15.0 } }`` (:class:`GeneratedTrack`).
"""

from cosim.trackgen.cli import add_tracks_command, cmd_tracks_generate
from cosim.trackgen.family import FAMILY_DEFAULT, Range, family_spec
from cosim.trackgen.friction import GRAVITY, friction_lap_speed, friction_speed_profile, vehicle_limits
from cosim.trackgen.layout import CHECK_STEP_M, MAX_ATTEMPTS, Corner, Layout, check_layout, generate
from cosim.trackgen.netconvert import build, generated_dir, write_sources
from cosim.trackgen.png import track_picture
from cosim.trackgen.spec import GENERATOR_VERSION, GeneratedTrack, TrackGenError, TrackGenSpec
from cosim.trackgen.sumo_xml import ARC_STEP_M, plain_xml

__all__ = [
    "ARC_STEP_M", "CHECK_STEP_M", "FAMILY_DEFAULT", "GENERATOR_VERSION", "GRAVITY", "MAX_ATTEMPTS",
    "Corner", "GeneratedTrack", "Layout", "Range", "TrackGenError", "TrackGenSpec",
    "add_tracks_command", "build", "check_layout", "cmd_tracks_generate", "family_spec", "friction_lap_speed",
    "friction_speed_profile", "generate", "generated_dir", "plain_xml", "track_picture", "vehicle_limits",
    "write_sources",
]
