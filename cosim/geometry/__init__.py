"""Track geometry of a looped SUMO road: curvilinear frame, projection, lane topology and TORCS-style range finders.

Units: metres, radians, m/s. Yaw/heading use the math convention (0 = +x axis, counter-clockwise positive).
Arc length ``s`` runs along the road axis in the driving direction, in ``[0, length)``; the lateral offset
``e`` is positive to the LEFT of the axis (TORCS ``trackPos = e / (width / 2)``). The road borders are the
polylines ``e = +-width_at(s)/2`` of the frame: the width [m] and the lane count may change along the loop
(2 lanes feeding 1), and ``trackPos``, the range finders and the off-road test use the local width.

Modules: :mod:`~cosim.geometry.polyline` (arc length, resampling, simplification),
:mod:`~cosim.geometry.frame` (the frame and projection), :mod:`~cosim.geometry.lanes` (edges and lanes
along s), :mod:`~cosim.geometry.rays` (borders and range finders), :mod:`~cosim.geometry.track` (the
:class:`Track` that joins them). Build a :class:`Track` with :func:`cosim.tracks.load_track`.
"""

from cosim.geometry.frame import (
    CURVATURE_SMOOTHING_M,
    RESAMPLE_SPACING_M,
    TWO_PI,
    FrameArrays,
    Projection,
    TrackFrame,
    frame_arrays,
    resample_axis,
    wrap_angle,
)
from cosim.geometry.lanes import LaneTopology, Piece, scale_pieces
from cosim.geometry.polyline import mean_axis
from cosim.geometry.rays import BORDER_MAX_SEGMENT_M, BORDER_TOLERANCE_M, RangeFinders
from cosim.geometry.track import Track

__all__ = [
    "BORDER_MAX_SEGMENT_M", "BORDER_TOLERANCE_M", "CURVATURE_SMOOTHING_M", "RESAMPLE_SPACING_M", "TWO_PI",
    "FrameArrays", "LaneTopology", "Piece", "Projection", "RangeFinders", "Track", "TrackFrame",
    "frame_arrays", "mean_axis", "resample_axis", "scale_pieces", "wrap_angle",
]
