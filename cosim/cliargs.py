"""Argument types of the ``cosim`` command line: each refuses a bad value with one line, before any work.

``argparse`` calls them on the raw string; an :class:`argparse.ArgumentTypeError` becomes
``cosim: error: argument --NAME: reason`` and exit status 2 (see :class:`CliParser`).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from typing import NoReturn

MAX_SEED = 2**31 - 1  # SUMO's --seed is a C int
MAX_DURATION_S = 1e7  # longest episode accepted [s] (115 days; SUMO's clock ends near 9.2e12 s)


class CliParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line, ``cosim: error: ...``, and exit status 2 (no usage dump)."""

    def error(self, message: str) -> NoReturn:
        print(f"cosim: error: {' '.join(message.split())} (see {self.prog} --help)", file=sys.stderr)
        sys.exit(2)


def _number(text: str, kind: type[int] | type[float]) -> float:
    try:
        v = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {'an integer' if kind is int else 'a number'} (got {text!r})") from None
    if isinstance(v, float) and not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite (got {text!r})")
    return v


def _bounded(text: str, kind: type[int] | type[float], lo: float, hi: float | None = None,
             lo_open: bool = False) -> float:
    """``text`` as ``kind``, refused unless ``lo <= v <= hi`` (``lo < v`` when ``lo_open``; no upper bound when
    ``hi`` is None)."""
    v = _number(text, kind)
    if (v <= lo if lo_open else v < lo) or (hi is not None and v > hi):
        def fmt(x: float) -> str:
            return str(x) if isinstance(x, int) else f"{x:g}"
        rule = (f"in {'(' if lo_open else '['}{fmt(lo)}, {fmt(hi)}]" if hi is not None
                else f"{'>' if lo_open else '>='} {fmt(lo)}")
        raise argparse.ArgumentTypeError(f"must be {rule} (got {text!r})")
    return v


def positive_float(text: str) -> float:
    """A finite number > 0."""
    return float(_bounded(text, float, 0.0, lo_open=True))


def nonneg_float(text: str) -> float:
    """A finite number >= 0."""
    return float(_bounded(text, float, 0.0))


def unit_float(text: str) -> float:
    """A number in [0, 1] (a probability, a noise scale)."""
    return float(_bounded(text, float, 0.0, 1.0))


def duration(text: str) -> float:
    """An episode duration [s]: > 0 and at most :data:`MAX_DURATION_S`."""
    v = positive_float(text)
    if v > MAX_DURATION_S:
        raise argparse.ArgumentTypeError(f"must be at most {MAX_DURATION_S:g} s (got {text!r})")
    return v


MAX_TIMEOUT_S = 1e8  # longest wall-clock limit of a run [s] (3 years; 0 = none)


def timeout(text: str) -> float:
    """A per-run wall-clock limit [s]: in [0, :data:`MAX_TIMEOUT_S`], 0 = none."""
    return float(_bounded(text, float, 0.0, MAX_TIMEOUT_S))


def positive_int(text: str) -> int:
    """An integer >= 1."""
    return int(_bounded(text, int, 1))


def nonneg_int(text: str) -> int:
    """An integer >= 0."""
    return int(_bounded(text, int, 0))


def count(most: int) -> Callable[[str], int]:
    """An argument type: an integer in [1, ``most``] (a budget, a number of trials)."""
    def parse(text: str) -> int:
        return int(_bounded(text, int, 1, most))

    parse.__name__ = "count"
    return parse


def seed(text: str) -> int:
    """A SUMO / traffic seed in [0, 2**31 - 1]."""
    return int(_bounded(text, int, 0, MAX_SEED))


def threads(text: str) -> int:
    """A thread or worker count in [1, 256]."""
    return int(_bounded(text, int, 1, 256))
