"""The compiled arithmetic of ``cosim/_step.c`` offered to code above the world (controllers, policies).

Each function returns None when the extension is not built (a source checkout without ``pip install``) or
declines the input; the caller then runs its Python reference, which gives the same bits.
"""

from __future__ import annotations

import numpy as np

try:  # built by pip install from cosim/_step.c
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

COMPILED: bool = _step is not None
"""Whether the compiled step arithmetic is available in this process."""


def apf_sums(d: np.ndarray, sin_phi: np.ndarray, cos_phi: np.ndarray, range_m: float, floor_m: float,
             neg_eta: float) -> tuple[float, float, int, int] | None:
    """The APF sector sums ``(sum sin(phi_i) d_i^-eta, sum cos(phi_i) d_i^-eta, n in range, n invalid)``.

    ``d``: the 36 sector distances [m] (contiguous float64); readings at or beyond ``range_m`` do not count,
    distances below ``floor_m`` [m] are raised to it; ``neg_eta`` = -eta.
    """
    if _step is None:
        return None
    return _step.apf_sums(d, sin_phi, cos_phi, range_m, floor_m, neg_eta)


def all_finite(a: np.ndarray) -> bool | None:
    """Whether every entry of the float32/float64 array ``a`` is finite (no temporaries)."""
    return _step.all_finite(a) if _step is not None else None


__all__ = ["COMPILED", "all_finite", "apf_sums"]
