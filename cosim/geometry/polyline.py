"""Polylines in the plane: arc length, even resampling, the mean of parallel lane shapes, simplification.

Units: metres. A polyline is an (N, 2) array of vertices; "closed" means the first vertex is not repeated
at the end unless said otherwise.
"""

from __future__ import annotations

import math

import numpy as np


def _polyline_length(p: np.ndarray) -> np.ndarray:
    """Cumulative arc length [m] at each vertex of an open polyline (N,2)."""
    d = np.hypot(np.diff(p[:, 0]), np.diff(p[:, 1]))
    return np.concatenate(([0.0], np.cumsum(d)))


def _resample_open(p: np.ndarray, n: int) -> np.ndarray:
    """Resample an open polyline to n vertices evenly spaced in arc length (end points kept)."""
    c = _polyline_length(p)
    if c[-1] <= 0.0:
        return np.repeat(p[:1], n, axis=0)
    t = np.linspace(0.0, c[-1], n)
    return np.column_stack((np.interp(t, c, p[:, 0]), np.interp(t, c, p[:, 1])))


def mean_axis(shapes: list[list[tuple[float, float]]]) -> np.ndarray:
    """Road axis (N,2) [m] as the vertex-wise mean of parallel lane shapes (resampled when counts differ)."""
    arrs = [np.asarray(s, dtype=float) for s in shapes]
    if len({len(a) for a in arrs}) != 1:
        n = max(len(a) for a in arrs)
        arrs = [_resample_open(a, n) for a in arrs]
    return np.mean(arrs, axis=0)


def _simplify(points: np.ndarray, tol: float, max_gap: int) -> list[int]:
    """Douglas-Peucker on an open polyline: kept vertex indices, at most ``max_gap`` vertices apart."""
    keep = {0, len(points) - 1}
    stack = [(0, len(points) - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        a, b = points[i], points[j]
        ab = b - a
        nrm = math.hypot(ab[0], ab[1])
        mid = points[i + 1:j] - a
        if nrm > 0.0:
            dist = np.abs(ab[0] * mid[:, 1] - ab[1] * mid[:, 0]) / nrm
        else:
            dist = np.hypot(mid[:, 0], mid[:, 1])
        k = int(np.argmax(dist))
        if dist[k] > tol or j - i > max_gap:
            m = i + 1 + k if dist[k] > tol else (i + j) // 2
            keep.add(m)
            stack.extend(((i, m), (m, j)))
    return sorted(keep)
