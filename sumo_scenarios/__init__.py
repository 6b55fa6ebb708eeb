"""The bundled data, read-only: looped tracks (plain XML sources), scenarios, suites and user nets.

Installed as package data beside ``cosim``; derived files (built nets, generated tracks) go to the cache
folder (:func:`cosim.paths.cache_dir`), never here.
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parent
