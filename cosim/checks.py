"""Field checks for the frozen parameter dataclasses, with one message format.

``check_numbers(self, names, ...)`` in a ``__post_init__`` raises ``ValueError("Cls.field must be a finite
number > 0, got -1.0")`` for the first named field that is not a finite real number in the stated range
(booleans are refused: ``True`` is not a gain). Cross-field rules (``lf < wheelbase``) stay with their class.
"""

from __future__ import annotations

import math
from collections.abc import Iterable


def _range_text(lo: float, hi: float, lo_open: bool, hi_open: bool) -> str:
    if lo == -math.inf and hi == math.inf:
        return ""
    if hi == math.inf:
        return f" {'>' if lo_open else '>='} {lo:g}"
    if lo == -math.inf:
        return f" {'<' if hi_open else '<='} {hi:g}"
    return f" in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"


def check_numbers(obj: object, names: Iterable[str], lo: float = -math.inf, hi: float = math.inf, *,
                  lo_open: bool = False, hi_open: bool = False) -> None:
    """Each field of ``obj`` in ``names`` must be a finite int or float within [lo, hi] (ends open on request)."""
    for name in names:
        v = getattr(obj, name)
        ok = isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
        if ok:
            ok = (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)
        if not ok:
            raise ValueError(f"{type(obj).__name__}.{name} must be a finite number"
                             f"{_range_text(lo, hi, lo_open, hi_open)}, got {v!r}")
