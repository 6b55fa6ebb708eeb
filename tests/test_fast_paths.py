"""The compiled range finders (cosim/_rays.c) give the numpy implementation's distances, to 1e-9 m.

Both evaluate the same expressions per border segment; they differ only in how the two-term dot products
round (BLAS against a plain loop, no FMA contraction), a few ulps of a distance under 200 m.
"""

from __future__ import annotations

import numpy as np
import pytest

from cosim.geometry import rays
from cosim.sensors import FOCUS_ANGLES_DEG, TRACK_ANGLES_DEG
from cosim.tracks import load_track

TOL_M = 1e-9


def test_the_extension_is_built() -> None:
    assert rays._rays is not None, "cosim._rays not built: pip install -e . compiles it"


@pytest.mark.parametrize("name", ["oval", "roadcourse", "narrow"])
def test_compiled_rays_equal_numpy_rays(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    track = load_track(name)
    rng = np.random.default_rng(7)
    s = rng.uniform(0.0, track.length, 400)
    e = rng.uniform(-0.6, 0.6, 400) * track.width  # on the road, beside it (reads -1) and at the borders
    dyaw = rng.normal(0.0, 0.6, 400)
    poses = [track.pose_at(float(si), float(ei)) for si, ei in zip(s, e, strict=True)]
    cases = [(x, y, h + d, angles, rng_m, hint)
             for (x, y, h), d, si in zip(poses, dyaw, s, strict=True)
             for angles, rng_m, hint in ((TRACK_ANGLES_DEG, 200.0, float(si)), (FOCUS_ANGLES_DEG, 200.0, None),
                                         (TRACK_ANGLES_DEG, 35.0, float(si)))]
    fast = [track.range_finders(x, y, yaw, a, r, s_hint=h) for x, y, yaw, a, r, h in cases]
    monkeypatch.setattr(rays, "_rays", None)
    slow = [track.range_finders(x, y, yaw, a, r, s_hint=h) for x, y, yaw, a, r, h in cases]
    for f, sl in zip(fast, slow, strict=True):
        assert f.shape == sl.shape and f.dtype == sl.dtype
        np.testing.assert_allclose(f, sl, rtol=0.0, atol=TOL_M)
    hits = np.concatenate(fast)
    assert (hits == -1.0).any() and ((hits > 0) & (hits < 200.0)).mean() > 0.5  # off road, hits, misses
