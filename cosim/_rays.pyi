"""Type stub of the compiled range finders (cosim/_rays.c)."""

import numpy as np

def cast(window: np.ndarray, x: float, y: float, yaw: float, angles: np.ndarray, max_range: float) -> list[float]: ...
