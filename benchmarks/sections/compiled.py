"""Switches for before/after figures: the step with the Python versions of its compiled parts.

``cosim/_rays.c`` (the range finders' inner loop) and ``cosim/_step.c`` (the step's plain-float arithmetic)
each have a Python fallback in the modules that call them; these switch a module back to it for a block.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any


def rays_compiled() -> bool:
    """Whether the range finders use the compiled loop (``cosim/_rays.c`` built)."""
    from cosim.geometry import rays as geometry  # the range finders' module (its _rays)

    return geometry._rays is not None


@contextlib.contextmanager
def numpy_rays() -> Iterator[None]:
    """The range finders' numpy version for the block (the compiled loop restored after it)."""
    from cosim.geometry import rays as geometry  # the range finders' module (its _rays)

    g: Any = geometry
    compiled = g._rays
    g._rays = None
    try:
        yield
    finally:
        g._rays = compiled


def step_users() -> list[Any]:
    """The modules that call the compiled step arithmetic (cosim/_step.c); empty when it is not built."""
    from cosim import collisions, dynamics, kernels, observation, sensors, session, world
    from cosim.geometry import frame as geometry  # the projection walk's module (its _step, _new_projection)

    mods = [dynamics, collisions, sensors, world, geometry, session, observation, kernels]
    return mods if all(getattr(m, "_step", None) is not None for m in mods) else []


@contextlib.contextmanager
def without_compiled_step(mods: list[Any]) -> Iterator[None]:
    """The Python versions of the step arithmetic (each module's fallback) and the records' own classes, for
    a before/after figure."""
    saved = [dict(vars(m)) for m in mods]
    for m in mods:
        m._step = None
        for name, fn in list(vars(m).items()):
            if name.startswith("_new_") and hasattr(fn, "record_class"):
                setattr(m, name, fn.record_class)
    try:
        yield
    finally:
        for m, old in zip(mods, saved, strict=True):
            for name, value in old.items():
                if name == "_step" or name.startswith("_new_"):
                    setattr(m, name, value)
