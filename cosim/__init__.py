"""SUMO co-simulation world: tracks, ego dynamics, sensors, collisions, episode and batch runners.

The world model (session, geometry, dynamics, sensors, collisions) never imports gymnasium's env layer;
``cosim.env`` is a thin gymnasium layer over it. ``import cosim`` registers ``cosim/LoopTrack-v0`` with
gymnasium by its entry-point string (``cosim.env:LoopTrackEnv``), so the env module (and torch, SUMO) is
loaded only when the env is made; without gymnasium installed nothing is registered.

``cosim`` never imports ``agents`` or ``analysis``: the controller contract (:mod:`cosim.control`) and the
registry (:mod:`cosim.registry`) live here, and the layers above register through :mod:`cosim.plugins`.
"""

__version__ = "0.1.0"

ENV_ID = "cosim/LoopTrack-v0"
ENV_ENTRY_POINT = "cosim.env:LoopTrackEnv"


def _register() -> None:
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:  # gymnasium is optional for the world model
        return
    if ENV_ID not in registry:
        register(id=ENV_ID, entry_point=ENV_ENTRY_POINT)


_register()
