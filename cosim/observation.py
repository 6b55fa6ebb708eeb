"""The policy's observation vector: TORCS sensors laid out and normalised as gym_torcs does.

gym_torcs scales: angle / pi, track / 200, trackPos as is, speedX/Y/Z / 300, wheelSpinVel / 100,
rpm / 10000, focus / 200, opponents / 200. The layout (names in order) travels with every checkpoint so that
a policy never silently meets a different observation.
"""

from __future__ import annotations

import math

import numpy as np

from cosim.sensors import FOCUS_ANGLES_DEG, N_SECTORS, TRACK_ANGLES_DEG, TorcsSensors

BASE_LAYOUT: tuple[str, ...] = (
    "angle",
    *(f"track_{i}" for i in range(len(TRACK_ANGLES_DEG))),
    "trackPos",
    "speedX",
    "speedY",
    "speedZ",
    *(f"wheelSpinVel_{i}" for i in range(4)),
    "rpm",
)
FOCUS_LAYOUT: tuple[str, ...] = tuple(f"focus_{i}" for i in range(len(FOCUS_ANGLES_DEG)))
OPPONENT_LAYOUT: tuple[str, ...] = tuple(f"opponents_{i}" for i in range(N_SECTORS))

SCALES: dict[str, float] = {
    "angle": math.pi,
    "track": 200.0,
    "trackPos": 1.0,
    "speed": 300.0,
    "wheelSpinVel": 100.0,
    "rpm": 10000.0,
    "focus": 200.0,
    "opponents": 200.0,
}


def observation_layout(focus: bool = False, opponents: bool = False) -> tuple[str, ...]:
    """Names of the observation entries, in order (29 by default; +5 focus; +36 opponents)."""
    return BASE_LAYOUT + (FOCUS_LAYOUT if focus else ()) + (OPPONENT_LAYOUT if opponents else ())


def observation_vector(s: TorcsSensors, focus: bool = False, opponents: bool = False) -> np.ndarray:
    """The normalised observation (float32) for ``observation_layout(focus, opponents)``."""
    parts = [
        np.array([s.angle / SCALES["angle"]]),
        s.track / SCALES["track"],
        np.array([s.track_pos, s.speed_x / 300.0, s.speed_y / 300.0, s.speed_z / 300.0]),
        s.wheel_spin_vel / SCALES["wheelSpinVel"],
        np.array([s.rpm / SCALES["rpm"]]),
    ]
    if focus:
        f = s.focus if s.focus is not None else np.full(len(FOCUS_ANGLES_DEG), -1.0)
        parts.append(f / SCALES["focus"])
    if opponents:
        parts.append(s.opponents / SCALES["opponents"])
    return np.concatenate(parts).astype(np.float32)


def layout_flags(layout: tuple[str, ...]) -> tuple[bool, bool]:
    """(focus, opponents) of a known layout; ValueError naming the first entry that differs otherwise."""
    focus, opponents = "focus_0" in layout, "opponents_0" in layout
    expected = observation_layout(focus, opponents)
    if tuple(layout) != expected:
        diff = next((f"{a!r} != {b!r}" for a, b in zip(layout, expected, strict=False) if a != b), "length")
        raise ValueError(f"unknown observation layout ({len(layout)} entries; first difference: {diff})")
    return focus, opponents


def normalisation() -> dict[str, float]:
    """The scale of each observation group (stored in checkpoints)."""
    return dict(SCALES)
