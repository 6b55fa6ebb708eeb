"""Where the bundled data lie and where derived files go.

The bundled tracks, scenarios and suites are package data (:mod:`sumo_scenarios`) and are only read: an
installed package may sit in a folder the user cannot write. Nets built from them and generated tracks go to
the cache folder, ``$COSIM_CACHE_DIR`` when set, else the user's cache folder (``~/.cache/cosim`` on Linux,
by platformdirs' rules elsewhere). Every file there is keyed by a digest of its inputs, so it can be deleted.
"""

from __future__ import annotations

import os
from pathlib import Path

import platformdirs

import sumo_scenarios

DATA_DIR = sumo_scenarios.ROOT
SCENARIO_DIR = DATA_DIR / "scenarios"
SUITE_DIR = DATA_DIR / "suites"
TRACKS_DIR = DATA_DIR / "tracks"
CACHE_ENV = "COSIM_CACHE_DIR"


def cache_dir() -> Path:
    """The folder for derived files: ``$COSIM_CACHE_DIR``, else the user's cache folder for ``cosim``."""
    env = os.environ.get(CACHE_ENV)
    return Path(env).expanduser() if env else Path(platformdirs.user_cache_dir("cosim", appauthor=False))


def is_bundled(path: Path) -> bool:
    """Whether ``path`` lies inside the bundled data (which are never written)."""
    return path.resolve().is_relative_to(DATA_DIR)
