"""The scenario schema: a validated, frozen description of one co-simulation episode.

Every field has a unit in its name or its description (metres, seconds, m/s, m/s^2); unknown keys and
wrong types are rejected (pydantic; :func:`cosim.scenario.errors.validation_to_error` turns the error into
one line). See the README's "Scenario format" section for a complete example.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, cast

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cosim.scenario.errors import _loc, _reason
from cosim.scenario.sumo_options import check_sumo_options
from cosim.trackgen import GeneratedTrack

MAX_DURATION_S = 1e7  # longest episode or event time accepted [s] (115 days; SUMO's clock ends near 9.2e12 s)
MAX_SPEED_MPS = 100.0  # fastest speed a scenario may ask for [m/s] (360 km/h)
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.@=,+-]{0,199}$"  # names name folders: no '/', no leading '.'
MAX_STEPS = 2_000_000  # steps of one episode (duration_s / step_length_s): its trace is kept in memory
MAX_VEHICLE_SIZE_M = {"length": 30.0, "width": 4.0}  # the largest ego a scenario may state [m] (a road train)


PosFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
Speed = Annotated[float, Field(ge=0, le=MAX_SPEED_MPS, allow_inf_nan=False)]
Time = Annotated[float, Field(ge=0, le=MAX_DURATION_S, allow_inf_nan=False)]


def _check_vclass(v: str | None) -> str | None:
    """A SUMO vehicle class name (``passenger``, ``vip``, ...), or None for "taken from the net"."""
    if v is None:
        return v
    from sumolib.net.lane import SUMO_VEHICLE_CLASSES, SUMO_VEHICLE_CLASSES_DEPRECATED

    known = sorted(set(SUMO_VEHICLE_CLASSES) - set(SUMO_VEHICLE_CLASSES_DEPRECATED))
    if v not in known:
        raise ValueError(f"{v!r} is not a SUMO vehicle class (one of {', '.join(known)})")
    return v


BodyLength = Annotated[float, Field(gt=0, le=60.0, allow_inf_nan=False)]  # cosim.vclasses.MAX_LENGTH_M [m]
BodyWidth = Annotated[float, Field(gt=0, le=5.0, allow_inf_nan=False)]  # cosim.vclasses.MAX_WIDTH_M [m]


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False, validate_default=True)


class VehicleOverrides(_Frozen):
    """Overrides of the ego's :class:`cosim.dynamics.VehicleParams` (same field names and units)."""

    model_config = ConfigDict(extra="allow", frozen=True)


class EgoSpec(_Frozen):
    start_s_m: NonNegFloat = Field(default=0.0, description="ego start: arc length along the loop [m]")
    lateral_offset_m: FiniteFloat = Field(default=0.0, description="ego start: offset from the axis, + left [m]")
    speed_mps: Speed = Field(default=10.0, description="ego start speed [m/s]")
    target_speed_mps: Annotated[float, Field(gt=0, le=MAX_SPEED_MPS, allow_inf_nan=False)] | None = Field(
        default=None, description="cruise speed for the path-tracking speed rule [m/s]; default 0.8 x speed limit"
    )
    vehicle: dict[str, float] = Field(default_factory=dict, description="VehicleParams overrides")
    model: str = Field(default="single_track",
                       description="ego vehicle model: single_track (tyres, drivetrain) or kinematic_bicycle")
    vclass: str | None = Field(
        default=None, description="SUMO vehicle class of the ego; None = one the loop's lanes allow (passenger if they do)"
    )

    _vclass = field_validator("vclass")(classmethod(lambda cls, v: _check_vclass(v)))

    @field_validator("model")
    @classmethod
    def _known_model(cls, v: str) -> str:
        from cosim.dynamics import VEHICLE_MODELS

        if v not in VEHICLE_MODELS:
            raise ValueError(f"unknown vehicle model {v!r} (known: {', '.join(VEHICLE_MODELS)})")
        return v

    @field_validator("vehicle")
    @classmethod
    def _vehicle_params(cls, v: dict[str, float]) -> dict[str, float]:
        """Unknown parameter names and values VehicleParams rejects are scenario errors, not tracebacks."""
        import dataclasses

        from cosim.dynamics import VehicleParams

        known = [f.name for f in dataclasses.fields(VehicleParams)]
        for key, value in v.items():
            if key not in known:
                raise ValueError(f"unknown vehicle parameter {key!r} (known: {', '.join(known)})")
            if not math.isfinite(value):
                raise ValueError(f"{key} must be finite (got {value!r})")
            if key in MAX_VEHICLE_SIZE_M and not 0 < value <= MAX_VEHICLE_SIZE_M[key]:
                raise ValueError(f"{key} must be in (0, {MAX_VEHICLE_SIZE_M[key]:g}] m (got {value!r})")
        try:
            VehicleParams(**cast("dict[str, Any]", v))  # names checked above, values by VehicleParams
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{str(exc).removeprefix('VehicleParams.')} (got {v})") from None
        return v


class ClassShare(_Frozen):
    """One vehicle class of the background traffic: its SUMO vClass, its share of the cars and its size.

    ``length_m`` / ``width_m`` unset: SUMO's default type for that class (cosim.vclasses.sumo_class_sizes).
    """

    vclass: str = Field(description="SUMO vehicle class (passenger, truck, bus, motorcycle, ...)")
    share: Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)] = Field(
        description="share of the background cars of this class (the shares sum to 1)")
    length_m: BodyLength | None = Field(default=None, description="body length [m]; None = SUMO's for the class")
    width_m: BodyWidth | None = Field(default=None, description="body width [m]; None = SUMO's for the class")

    _vclass = field_validator("vclass")(classmethod(lambda cls, v: _check_vclass(v)))


class TrafficSpec(_Frozen):
    count: Annotated[int, Field(ge=0, le=2000)] | None = Field(
        default=None, description="number of background vehicles (or give density_per_km)"
    )
    density_per_km: Annotated[float, Field(ge=0, le=1000, allow_inf_nan=False)] | None = Field(
        default=None, description="background vehicles per km of loop (at most 1000: one per metre)"
    )
    speed_factor: Annotated[float, Field(gt=0, le=5, allow_inf_nan=False)] = Field(
        default=0.85, description="mean desired speed / speed limit [-]"
    )
    speed_dev: Annotated[float, Field(ge=0, le=5, allow_inf_nan=False)] = Field(
        default=0.1, description="std. dev. of the speed factor [-]"
    )
    sigma: Annotated[float, Field(ge=0, le=1)] = Field(default=0.5, description="Krauss driver imperfection [-]")
    lane_weights: list[Annotated[float, Field(ge=0, le=1e6, allow_inf_nan=False)]] | None = Field(
        default=None, description="relative share of vehicles per lane index (0 = rightmost); default uniform"
    )
    clear_ahead_m: NonNegFloat = Field(default=40.0, description="no background car within this gap ahead of the ego at start [m]")
    clear_behind_m: NonNegFloat = Field(default=20.0, description="no background car within this gap behind the ego at start [m]")
    lane_change: bool = Field(default=True, description="background cars may change lanes")
    vclass: str | None = Field(
        default=None, description="SUMO vehicle class of the background and named cars; None = as the ego's"
    )

    classes: list[ClassShare] = Field(
        default_factory=list, description="mix of vehicle classes with shares; empty = all of class vclass"
    )

    _vclass = field_validator("vclass")(classmethod(lambda cls, v: _check_vclass(v)))

    @field_validator("classes")
    @classmethod
    def _shares(cls, v: list[ClassShare]) -> list[ClassShare]:
        total = sum(c.share for c in v)
        if v and abs(total - 1.0) > 1e-6:
            raise ValueError(f"the shares sum to {total:g}, not 1")
        names = [c.vclass for c in v]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"class {dup[0]!r} is listed twice")
        return v

    @model_validator(mode="after")
    def _count_or_density(self) -> TrafficSpec:
        if self.count is not None and self.density_per_km is not None:
            raise ValueError("give either count or density_per_km, not both")
        if self.lane_weights is not None and (not self.lane_weights or sum(self.lane_weights) <= 0):
            raise ValueError("lane_weights must have a positive sum")
        if self.classes and self.vclass is not None:
            raise ValueError("give either vclass or classes, not both")
        return self

    def vehicle_count(self, loop_length_m: float) -> int:
        """Number of background vehicles on a loop of the given length [m]."""
        if self.count is not None:
            return self.count
        if self.density_per_km is not None:
            return int(round(self.density_per_km * loop_length_m / 1000.0))
        return 0


class NamedVehicle(_Frozen):
    id: Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")]
    ahead_m: FiniteFloat = Field(description="gap along the loop from the ego, negative = behind [m]")
    lane: Annotated[int, Field(ge=0)] = Field(default=1, description="lane index, 0 = rightmost")
    lateral_offset_m: FiniteFloat = Field(
        default=0.0, description="offset from the lane centre, + left [m] (needs the sublane model)"
    )
    speed_mps: Speed = Field(default=10.0, description="initial and desired speed [m/s]")
    keep_speed: bool = Field(default=True, description="hold speed_mps as its maximum (a slow or stopped car)")
    lane_change: bool = Field(default=False, description="may change lanes on its own")
    vclass: str | None = Field(default=None, description="SUMO vehicle class; None = the traffic's vclass")
    length_m: BodyLength | None = Field(
        default=None, description="body length [m]; None = SUMO's for its class (4.5 m when no class is named)")
    width_m: BodyWidth | None = Field(
        default=None, description="body width [m]; None = SUMO's for its class (1.8 m when no class is named)")

    _vclass = field_validator("vclass")(classmethod(lambda cls, v: _check_vclass(v)))

    @field_validator("id")
    @classmethod
    def _not_reserved(cls, v: str) -> str:
        import re

        if v == "ego" or re.fullmatch(r"bg[0-9]+", v):  # cosim.session.EGO_ID and its bg<k> ids
            raise ValueError(f"{v!r} is reserved (the ego is 'ego', the background cars are bg0, bg1, ...)")
        return v


class EventSpec(_Frozen):
    vehicle: str = Field(description="id of a named vehicle")
    action: Literal["change_lane", "set_speed", "stop", "brake"] = Field(
        description="change_lane (to lane), set_speed (to speed_mps within SUMO's limits), stop (brake to 0), "
        "brake (to speed_mps, default 0, at decel_mps2)"
    )
    at_s: Time | None = Field(default=None, description="simulation time that triggers the event [s]")
    when_gap_m: NonNegFloat | None = Field(
        default=None, description="trigger when the vehicle is at most this far ahead of the ego along the loop [m]"
    )
    lane: Annotated[int, Field(ge=0)] | None = Field(default=None, description="target lane for change_lane")
    speed_mps: Speed | None = Field(default=None, description="target speed for set_speed [m/s]")
    duration_s: Time = Field(default=2.0, description="time a change_lane holds the target lane [s]")
    decel_mps2: Annotated[float, Field(gt=0, le=12.0, allow_inf_nan=False)] | None = Field(
        default=None, description="deceleration of a brake event [m/s^2] (at most 12)"
    )

    @model_validator(mode="after")
    def _trigger_and_args(self) -> EventSpec:
        if (self.at_s is None) == (self.when_gap_m is None):
            raise ValueError("give exactly one trigger: at_s or when_gap_m")
        if self.action == "change_lane" and self.lane is None:
            raise ValueError("change_lane needs lane")
        if self.action == "set_speed" and self.speed_mps is None:
            raise ValueError("set_speed needs speed_mps")
        if (self.action == "brake") != (self.decel_mps2 is not None):
            raise ValueError("decel_mps2 goes with action brake, and brake needs it")
        return self



MAX_MU = 2.0  # highest road friction accepted [-] (racing slicks on dry asphalt reach about 1.7)


class FrictionStretch(_Frozen):
    """A stretch of the loop with its own road friction (a wet patch): by arc length or by SUMO edge ids.

    ``from_s_m`` > ``to_s_m`` crosses the loop's start. ``mu`` is the road's friction coefficient, SUMO's
    lane ``friction`` (1 = dry asphalt); the ego's tyre-road friction is ``[ego.vehicle] mu`` times it.
    """

    from_s_m: NonNegFloat | None = Field(default=None, description="start of the stretch: arc length [m]")
    to_s_m: NonNegFloat | None = Field(default=None, description="end of the stretch: arc length [m]")
    edges: list[Annotated[str, Field(min_length=1)]] | None = Field(
        default=None, description="SUMO edge ids of the loop the stretch covers (instead of from_s_m/to_s_m)")
    mu: Annotated[float, Field(gt=0, le=MAX_MU, allow_inf_nan=False)] = Field(
        description="road friction coefficient [-] (1 dry, about 0.5-0.7 wet, 0.1-0.3 snow or ice)")

    @model_validator(mode="after")
    def _where(self) -> FrictionStretch:
        by_s = self.from_s_m is not None or self.to_s_m is not None
        if by_s == (self.edges is not None):
            raise ValueError("give either from_s_m and to_s_m or edges")
        if by_s and (self.from_s_m is None or self.to_s_m is None):
            raise ValueError("give both from_s_m and to_s_m")
        if self.from_s_m is not None and self.from_s_m == self.to_s_m:
            raise ValueError("from_s_m equals to_s_m: the stretch is empty")
        if self.edges is not None and not self.edges:
            raise ValueError("edges is empty")
        return self


class RoadSpec(_Frozen):
    """The road surface: friction stretches on top of the net's own lane ``friction`` (1 where unset)."""

    friction: list[FrictionStretch] = Field(
        default_factory=list, description="stretches with their own mu; a later stretch wins where they overlap")


class SumoSpec(_Frozen):
    lateral_resolution_m: Annotated[float, Field(ge=0, le=100, allow_inf_nan=False)] = Field(
        default=0.0, description="sublane model resolution [m]; 0 = off (about 3x slower when on)"
    )
    extra_options: list[str] = Field(
        default_factory=list,
        description="further sumo options, as [\"--name\", \"value\", ...]: only SUMO_ALLOWED_OPTIONS",
    )

    @field_validator("extra_options")
    @classmethod
    def _allowed(cls, v: list[str]) -> list[str]:
        return check_sumo_options(v)


class Bounds(_Frozen):
    """What the regression suite asserts for one controller in this scenario, per run and seed."""

    max_collisions: Annotated[int, Field(ge=0)] | None = Field(default=None, description="collision events")
    max_offroad_events: Annotated[int, Field(ge=0)] | None = Field(default=None, description="off-road events")
    max_lat_dev_m: PosFloat | None = Field(default=None, description="largest |lateral deviation| [m]")
    min_distance_m: NonNegFloat | None = Field(default=None, description="distance driven at least [m]")


class Scenario(_Frozen):
    """One episode: a track, traffic, named vehicles and events. Frozen once loaded."""

    name: Annotated[str, Field(pattern=NAME_PATTERN)] = Field(
        description="scenario name (default: the file stem): letters, digits and _.@=,+-; at most 200"
    )
    description: str = Field(default="", description="one line: what this scenario tests")
    track: str | GeneratedTrack = Field(
        description="bundled track name, a path to a SUMO .net.xml, or { generated = { seed = 7, ... } } "
        "(cosim.trackgen.TrackGenSpec)"
    )
    loop_edges: list[str] | None = Field(default=None, description="ordered loop edges for a user net; None = find it")
    duration_s: Annotated[float, Field(gt=0, le=MAX_DURATION_S, allow_inf_nan=False)] = Field(
        default=60.0, description="episode time limit [s]"
    )
    step_length_s: Annotated[float, Field(gt=0, le=1.0, allow_inf_nan=False)] = Field(
        default=0.1, description="SUMO and control step [s]"
    )
    seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = Field(default=0, description="default seed (the CLI's --seed overrides it)")
    ego: EgoSpec = Field(default_factory=EgoSpec)
    traffic: TrafficSpec = Field(default_factory=TrafficSpec)
    vehicles: list[NamedVehicle] = Field(default_factory=list)
    events: list[EventSpec] = Field(default_factory=list)
    sumo: SumoSpec = Field(default_factory=SumoSpec)
    road: RoadSpec = Field(default_factory=RoadSpec)
    bounds: dict[str, Bounds] = Field(
        default_factory=dict, description="controller name -> the bounds the regression suite asserts"
    )
    source: str = Field(default="", description="file the scenario was read from (set by the loader)")
    params: dict[str, float | int] = Field(
        default_factory=dict, description="path -> value of each varied field, as sampled (set by the loader)"
    )

    @field_validator("track", mode="before")
    @classmethod
    def _generated_track(cls, v: object) -> object:
        """A table is a generated track: report its own field (e.g. ``generated.min_radius_m``), not the union's."""
        if isinstance(v, str) and not v.strip():
            raise ValueError("is empty: name a bundled track, a .net.xml path or { generated = { ... } }")
        if isinstance(v, str | GeneratedTrack):
            return v
        if not isinstance(v, dict):
            raise ValueError("should be a valid string (a bundled track or a .net.xml path) or a table "
                             "{ generated = { seed = ..., ... } }")
        try:
            return GeneratedTrack.model_validate(v)
        except ValidationError as exc:
            err = exc.errors()[0]
            raise ValueError(f"{_loc(err)}: {_reason(err)}") from None

    @field_validator("bounds")
    @classmethod
    def _bounds_name_no_code(cls, v: dict[str, Bounds]) -> dict[str, Bounds]:
        """A scenario is data: its ``[bounds.NAME]`` may name a controller, never ``module:factory`` code."""
        for name in v:
            if ":" in name or not name.strip():
                raise ValueError(f"{name!r}: a scenario's [bounds.NAME] names a registered controller, a preset "
                                 "or an entry point; package.module:factory imports code and is a command-line "
                                 "choice (--controllers)")
        return v

    @field_validator("loop_edges")
    @classmethod
    def _loop_once(cls, v: list[str] | None) -> list[str] | None:
        """A loop passes each edge once, in driving order: an empty list or an edge named twice is a typo."""
        if v is None:
            return v
        if not v:
            raise ValueError("is empty: list the loop's edges in driving order, or leave loop_edges out")
        dup = next((e for e in v if v.count(e) > 1), None)
        if dup is not None:
            raise ValueError(f"edge {dup!r} is listed twice (a loop passes each edge once)")
        return v

    @field_validator("duration_s")
    @classmethod
    def _finite(cls, v: float) -> float:
        if not math.isfinite(v):
            raise ValueError("must be finite")
        return v

    @field_validator("step_length_s")
    @classmethod
    def _whole_milliseconds(cls, v: float) -> float:
        # SUMO's clock counts milliseconds: it would round any other step and run at another pace than the model
        if v < 0.001 or abs(v * 1000.0 - round(v * 1000.0)) > 1e-6:
            raise ValueError(f"{v} s is not a whole number of milliseconds (SUMO's time resolution, 0.001 s)")
        return v

    @model_validator(mode="after")
    def _cross_checks(self) -> Scenario:
        ids = [v.id for v in self.vehicles]
        dup = {i for i in ids if ids.count(i) > 1}
        if dup:
            raise ValueError(f"vehicles: duplicate id {sorted(dup)[0]!r}")
        for k, v in enumerate(self.vehicles):
            if v.lateral_offset_m != 0.0 and self.sumo.lateral_resolution_m <= 0.0:
                raise ValueError(f"vehicles[{k}].lateral_offset_m: needs the sublane model "
                                 "([sumo] lateral_resolution_m > 0)")
        for k, ev in enumerate(self.events):
            if ev.vehicle not in ids:
                raise ValueError(f"events[{k}].vehicle: {ev.vehicle!r} is not a named vehicle")
        if self.duration_s < self.step_length_s:
            raise ValueError(
                f"duration_s: {self.duration_s} s is shorter than one step ({self.step_length_s} s)"
            )
        if self.duration_s / self.step_length_s > MAX_STEPS:
            raise ValueError(f"duration_s: {self.duration_s:g} s is {self.duration_s / self.step_length_s:.3g} steps "
                             f"of {self.step_length_s} s, more than {MAX_STEPS} (a run's trace is kept in memory); "
                             "shorten it or take a longer step")
        return self

    def with_overrides(self, **changes: object) -> Scenario:
        """A validated copy with top-level fields replaced (e.g. ``seed``, ``duration_s``)."""
        from pydantic import ValidationError

        from cosim.scenario.errors import validation_to_error

        data = self.model_dump()
        data.update(changes)
        try:
            return Scenario.model_validate(data)
        except ValidationError as exc:  # e.g. --duration shorter than one step: one line naming the field
            raise validation_to_error(self.source or self.name, exc) from None
