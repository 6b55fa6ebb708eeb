"""SUMO co-simulation world: tracks, ego dynamics, sensors, collisions, episode and batch runners.

The world model (session, geometry, dynamics, sensors, collisions) never imports gymnasium;
``cosim.env`` is a thin gymnasium layer over it.
"""

__version__ = "0.1.0"
