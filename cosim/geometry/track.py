"""The track: a looped SUMO road's axis with its frame, lanes and borders, built from the net's shapes.

Units: metres, radians, m/s. :class:`Track` is assembled from :class:`~cosim.geometry.frame.TrackFrame`
(projection, poses along s), :class:`~cosim.geometry.lanes.LaneTopology` (edges, lanes, speed limits) and
:class:`~cosim.geometry.rays.RangeFinders` (borders, range finders). Build one with
:func:`cosim.tracks.load_track` (it builds and validates the net).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from cosim.geometry.frame import frame_arrays, resample_axis
from cosim.geometry.lanes import LaneTopology, Piece, scale_pieces
from cosim.geometry.rays import RangeFinders


class Track(LaneTopology, RangeFinders):
    """Closed road axis of a looped SUMO track with a fast curvilinear frame (:mod:`cosim.geometry.frame`).

    Attributes: name; net_file (Path); edges (loop order, normal edges only); length [m]; width [m] (road
    width = sum of lane widths, the narrowest edge of the loop; :meth:`width_at` gives the local width);
    lanes (the fewest lanes of any edge; :meth:`lanes_at` gives the local count); lane_width [m]; centre (N,2) [m];
    s_nodes (N,) [m]; heading (N,) [rad]; curvature (N,) [1/m]; pieces (edge stretches along s);
    speed_limit [m/s] (length-weighted mean of the edge speeds); max_speed_limit [m/s].
    """

    def __init__(self, name: str, net_file: Path, edges: tuple[str, ...], axis: np.ndarray,
                 piece_specs: list[tuple[float, str, bool, float, tuple[float, ...]]] | list[Piece],
                 lanes: int, width: float, widths: np.ndarray | None = None) -> None:
        """Build from a raw closed axis polyline (first vertex not repeated) and piece boundaries.

        ``piece_specs``: :class:`Piece` objects whose s0 is the raw arc length at the piece start [m] (or
        tuples (s0, edge id, internal?, speed [m/s], lane lengths)); ``widths``: the road width [m] at each
        raw axis vertex (None: ``width`` everywhere).
        """
        centre, node_width, raw_len = resample_axis(axis, width, widths)
        frame = frame_arrays(centre)
        self.name = name
        self.net_file = Path(net_file)
        self.edges = tuple(edges)
        self.lanes = int(lanes)
        self.width = float(width)
        self.lane_width = self.width / self.lanes
        self._init_frame(centre, node_width, frame)
        self._init_lanes(scale_pieces(piece_specs, raw_len, frame.length))
        self._build_borders()

    def __setattr__(self, key: str, value: Any) -> None:
        """Attributes are set once in ``__init__`` (the track is shared between episodes)."""
        if key in self.__dict__:
            raise AttributeError(f"Track.{key} is read-only")
        object.__setattr__(self, key, value)

    def __repr__(self) -> str:
        return (f"Track({self.name!r}, length={self.length:.1f} m, width={self.width:.2f} m, "
                f"lanes={self.lanes}, edges={len(self.edges)})")
