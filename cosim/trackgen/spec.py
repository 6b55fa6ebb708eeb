"""A generated track's parameters (:class:`TrackGenSpec`, all with units), its scenario form and its error.

Lengths in metres, speeds in m/s, angles in radians. The spec fixes the layout: the same spec gives the same
loop and the same net file (:mod:`cosim.trackgen.layout`, :mod:`cosim.trackgen.netconvert`).
"""

from __future__ import annotations

import hashlib
import json
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, model_validator

GENERATOR_VERSION = 1  # part of the cache key: bump when the construction changes


class TrackGenSpec(BaseModel):
    """Parameters of a generated loop (all lengths in metres, speeds in m/s); unknown keys are rejected."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: Annotated[int, Field(ge=0)] = Field(default=0, description="generator seed: fixes the layout")
    length_m: Annotated[float, Field(ge=200.0, le=20_000.0)] = Field(default=1000.0, description="loop length [m]")
    corners: Annotated[int, Field(ge=3, le=40)] = Field(default=8, description="number of corners")
    min_radius_m: Annotated[float, Field(ge=10.0, le=2000.0)] = Field(
        default=15.0, description="radius of the tightest corner [m] (down to 10 m)")
    max_radius_m: Annotated[float, Field(ge=10.0, le=5000.0)] = Field(
        default=80.0, description="largest corner radius [m]")
    min_straight_m: Annotated[float, Field(ge=0.0, le=2000.0)] = Field(
        default=15.0, description="shortest straight between two corners [m]")
    right_turn_share: Annotated[float, Field(ge=0.0, le=0.5)] = Field(
        default=0.25, description="share of polygon vertices pulled inwards (right-hand corners) [-]")
    lanes: Annotated[int, Field(ge=1, le=6)] = Field(default=2, description="number of lanes")
    lane_width_m: Annotated[float, Field(ge=2.5, le=5.0)] = Field(default=3.5, description="lane width [m]")
    speed_mps: Annotated[float, Field(gt=0.0, le=100.0)] = Field(default=25.0, description="speed limit [m/s]")
    clearance_m: Annotated[float, Field(ge=0.0, le=100.0)] = Field(
        default=4.0, description="least gap between the borders of two non-adjacent stretches of road [m]")

    @model_validator(mode="after")
    def _consistent(self) -> TrackGenSpec:
        if self.max_radius_m < self.min_radius_m:
            raise ValueError(f"max_radius_m: {self.max_radius_m} is below min_radius_m {self.min_radius_m}")
        half = 0.5 * self.width_m
        if self.min_radius_m <= half + 1.0:
            raise ValueError(f"min_radius_m: {self.min_radius_m} m is too tight for a {self.width_m:.1f} m "
                             f"road (needs more than half the width + 1 m, {half + 1.0:.1f} m)")
        return self

    @property
    def width_m(self) -> float:
        """Road width [m] (lanes x lane width)."""
        return self.lanes * self.lane_width_m

    def key(self) -> str:
        """Short hash of every parameter and the generator version (part of the track's name)."""
        blob = json.dumps({"v": GENERATOR_VERSION, **self.model_dump()}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:10]

    @property
    def name(self) -> str:
        """Track name, e.g. ``gen_s7_3fa9c01b2e``: the seed and the hash of the parameters."""
        return f"gen_s{self.seed}_{self.key()}"


class GeneratedTrack(BaseModel):
    """A scenario's ``track = { generated = { ... } }``: a track built by this module."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    generated: TrackGenSpec

    def __str__(self) -> str:
        return self.generated.name


class TrackGenError(ValueError):
    """No valid layout could be drawn for a spec (the parameters contradict each other)."""
