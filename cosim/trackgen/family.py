"""The family of generated tracks that training and the ``unseen_tracks`` suite draw from, by seed."""

from __future__ import annotations

import numpy as np

from cosim.trackgen.layout import generate
from cosim.trackgen.spec import GENERATOR_VERSION, TrackGenError, TrackGenSpec

Range = tuple[float, float]
FAMILY_DEFAULT: dict[str, float | Range] = {
    "length_m": (700.0, 1600.0),
    "corners": (4, 11),
    "min_radius_m": (10.0, 30.0),
    "max_radius_m": (40.0, 120.0),
    "min_straight_m": (10.0, 40.0),
    "right_turn_share": (0.0, 0.4),
    "lanes": (1, 3),
    "lane_width_m": (3.0, 3.75),
    "speed_mps": (20.0, 30.0),
}
"""The family of tracks training and the ``unseen_tracks`` suite draw from: per parameter of
:class:`TrackGenSpec`, a value or a ``(low, high)`` range drawn uniformly (integers inclusive)."""
_INT_FIELDS = ("corners", "lanes", "seed")


def family_spec(seed: int, family: dict[str, float | Range] | None = None) -> TrackGenSpec:
    """The track of a family with this seed: each ranged parameter drawn from the seed, then validated.

    A draw whose parameters cannot give a valid loop (:class:`TrackGenError`) or contradict each other
    is drawn again from the same seeded stream, so every seed gives one valid track.
    """
    fam = FAMILY_DEFAULT if family is None else {**FAMILY_DEFAULT, **family}
    unknown = sorted(set(fam) - set(TrackGenSpec.model_fields) - {"seed"})
    if unknown:
        raise ValueError(f"unknown track parameters {unknown} (known: {', '.join(TrackGenSpec.model_fields)})")
    rng = np.random.default_rng(np.random.SeedSequence([GENERATOR_VERSION, 1, int(seed)]))
    last: Exception | None = None
    for _ in range(50):
        values: dict[str, float | int] = {}
        for key in sorted(fam):
            v = fam[key]
            if isinstance(v, tuple | list):
                lo, hi = float(v[0]), float(v[1])
                values[key] = int(rng.integers(int(lo), int(hi) + 1)) if key in _INT_FIELDS else float(
                    rng.uniform(lo, hi))
            else:
                values[key] = v
        try:
            spec = TrackGenSpec.model_validate({**values, "seed": int(seed)})
            generate(spec)
            return spec
        except (ValueError, TrackGenError) as exc:  # pydantic's ValidationError is a ValueError
            last = exc
    raise TrackGenError(f"family seed {seed}: no valid track in 50 draws ({last})")
