"""Scenario files: a validated, frozen description of one co-simulation episode.

A scenario is a TOML file in ``sumo_scenarios/scenarios/``. Every field has a unit in its name or its
description; unknown keys and wrong types are rejected with the file, the field and the reason
(:class:`ScenarioError`). See the README's "Scenario format" section for a complete example.

Geometry that needs the track (an ego start beyond the loop, a lane that does not exist, a vehicle placed
on top of the ego) is checked by :func:`check_against_track` once the track is loaded.
"""

from __future__ import annotations

import errno
import math
import stat
import tomllib
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal, cast

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cosim.paths import SCENARIO_DIR
from cosim.trackgen import GeneratedTrack

if TYPE_CHECKING:
    from pydantic_core import ErrorDetails

    from cosim.geometry import Track


MAX_DURATION_S = 1e7  # longest episode or event time accepted [s] (115 days; SUMO's clock ends near 9.2e12 s)
MAX_TOML_BYTES = 4_000_000  # largest scenario or suite file read [bytes]
MAX_SPEED_MPS = 100.0  # fastest speed a scenario may ask for [m/s] (360 km/h)
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.@=,+-]{0,199}$"  # names name folders: no '/', no leading '.'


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


class ScenarioError(ValueError):
    """A scenario (or suite) file is wrong: the message names the file, the field and the reason."""

    def __init__(self, file: str | Path, field: str, reason: str) -> None:
        self.file, self.field, self.reason = str(file), field, reason
        super().__init__(f"{file}: {field}: {reason}")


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
        try:
            VehicleParams(**cast("dict[str, Any]", v))  # names checked above, values by VehicleParams
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{str(exc).removeprefix('VehicleParams.')} (got {v})") from None
        return v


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

    _vclass = field_validator("vclass")(classmethod(lambda cls, v: _check_vclass(v)))

    @model_validator(mode="after")
    def _count_or_density(self) -> TrafficSpec:
        if self.count is not None and self.density_per_km is not None:
            raise ValueError("give either count or density_per_km, not both")
        if self.lane_weights is not None and (not self.lane_weights or sum(self.lane_weights) <= 0):
            raise ValueError("lane_weights must have a positive sum")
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


# SUMO options a scenario may add (``sumo.extra_options``): simulation behaviour only. Nothing that reads or
# writes a file (outputs, logs, configurations, additional files), nothing the session sets itself (net,
# routes, step length, seed, collision handling) and nothing that changes the simulation kind (mesosim).
SUMO_ALLOWED_OPTIONS: frozenset[str] = frozenset({
    "--default.action-step-length", "--default.carfollowmodel", "--default.speeddev", "--default.emergencydecel",
    "--lanechange.duration", "--lanechange.overtake-right",
    "--time-to-impatience", "--max-depart-delay", "--eager-insert", "--sloppy-insert", "--random-depart-offset",
    "--ignore-junction-blocker", "--step-method.ballistic", "--extrapolate-departpos", "--collision.mingap-factor",
    "--collision.stoptime", "--emergencydecel.warning-threshold", "--tls.all-off", "--routing-algorithm",
    "--weights.random-factor", "--scale", "--threads", "--lateral-resolution", "--ignore-route-errors",
})
_SUMO_VALUE = r"^-?[A-Za-z0-9_.+]+$"  # option values are numbers, booleans or keywords: no paths, no lists


def _check_sumo_int(i: int, value: str) -> None:
    """SUMO reads integer option values as 32-bit ints: a larger one stops SUMO at start (ValueError)."""
    if value.lstrip("+-").isdigit() and abs(int(value)) > 2**31 - 1:
        raise ValueError(f"[{i}]: value {value!r} is beyond SUMO's integer range (|value| <= 2147483647)")


def check_sumo_options(options: list[str]) -> list[str]:
    """Refuse anything but ``--name [value]`` pairs of :data:`SUMO_ALLOWED_OPTIONS` (ValueError saying which)."""
    import re

    expect_option = True
    for i, tok in enumerate(options):
        name, eq, value = tok.partition("=")
        is_option = tok.startswith("-") and not re.fullmatch(r"-?[0-9.]+(e-?[0-9]+)?", tok)
        if is_option:
            if name not in SUMO_ALLOWED_OPTIONS:
                raise ValueError(
                    f"[{i}]: SUMO option {name!r} is not allowed in a scenario (allowed: simulation options "
                    f"{', '.join(sorted(SUMO_ALLOWED_OPTIONS))}; nothing that writes output or configuration)"
                )
            if eq and not re.fullmatch(_SUMO_VALUE, value):
                raise ValueError(f"[{i}]: value {value!r} of {name} must be a number, boolean or keyword")
            if eq:
                _check_sumo_int(i, value)
            expect_option = bool(eq)
        else:
            if expect_option and i == 0:
                raise ValueError(f"[0]: {tok!r} is not an option (expected --name)")
            if expect_option:
                raise ValueError(f"[{i}]: {tok!r} follows a value (expected --name)")
            if not re.fullmatch(_SUMO_VALUE, tok):
                raise ValueError(f"[{i}]: value {tok!r} must be a number, boolean or keyword (no paths or lists)")
            _check_sumo_int(i, tok)
            expect_option = True
    return options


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
        return self

    def with_overrides(self, **changes: object) -> Scenario:
        """A validated copy with top-level fields replaced (e.g. ``seed``, ``duration_s``)."""
        data = self.model_dump()
        data.update(changes)
        return Scenario.model_validate(data)


def _loc(err: ErrorDetails) -> str:
    parts: list[str] = []
    for p in err.get("loc", ()):
        if isinstance(p, int):
            parts[-1:] = [f"{parts[-1]}[{p}]"] if parts else [f"[{p}]"]
        elif p not in ("int", "float", "constrained-int", "constrained-float", "function-after"):
            parts.append(str(p))
    return ".".join(parts) or "(top level)"


def _reason(err: ErrorDetails) -> str:
    msg = str(err.get("msg", "invalid"))
    if err.get("type") == "extra_forbidden":
        return "unknown key"
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    inp = err.get("input")
    if err.get("type") not in ("missing",) and not isinstance(inp, dict | list):
        msg += f" (got {inp!r})"
    return msg


def validation_to_error(file: str | Path, exc: ValidationError) -> ScenarioError:
    """Turn pydantic's error into one line naming the file, the first failing field and the reason."""
    err = exc.errors()[0]
    field, reason = _loc(err), _reason(err)
    if field == "(top level)" and ": " in reason:
        field, reason = reason.split(": ", 1)
    return ScenarioError(file, field, reason)


def resolve_scenario_path(name_or_path: str | Path) -> Path:
    """A path as given, or a bundled scenario by name (``sumo_scenarios/scenarios/<name>.toml``)."""
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists():
        return p
    return SCENARIO_DIR / f"{name_or_path}.toml"


def read_toml(path: Path) -> dict:
    """Read a TOML file, turning every failure into a :class:`ScenarioError` naming the file."""
    try:
        st = path.stat()
    except FileNotFoundError:
        raise ScenarioError(path, "(file)", "no such file") from None
    except (OSError, RuntimeError) as exc:  # a symlink loop, a name too long, a permission on a folder
        raise ScenarioError(path, "(file)", f"cannot open: {getattr(exc, 'strerror', None) or exc}") from None
    if stat.S_ISDIR(st.st_mode):
        raise ScenarioError(path, "(file)", "is a directory, not a file")
    if not stat.S_ISREG(st.st_mode):
        raise ScenarioError(path, "(file)", "not a regular file (a device, pipe or socket)")
    if st.st_size > MAX_TOML_BYTES:
        raise ScenarioError(path, "(file)", f"{st.st_size} bytes, more than the {MAX_TOML_BYTES} a scenario "
                            "or suite file may have")
    try:
        text = path.read_bytes()
    except OSError as exc:
        raise ScenarioError(path, "(file)", f"cannot read: {exc.strerror or exc}") from None
    if not text.strip():
        raise ScenarioError(path, "(file)", "the file is empty")
    try:
        return tomllib.loads(text.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ScenarioError(path, "(file)", f"not UTF-8 text: {exc.reason}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(path, "(syntax)", f"broken TOML: {exc}") from None


def default_name(path: Path) -> str:
    """A scenario's name when the file gives none: its stem, with characters a name may not hold as '_'."""
    import re

    slug = re.sub(r"[^A-Za-z0-9_.-]", "_", path.stem)[:100].lstrip("._-")
    return slug or "scenario"


def resolve_path(file: str | Path, field: str, p: Path) -> Path:
    """``p`` made absolute with symlinks resolved; a symlink loop is a :class:`ScenarioError` of ``field``.

    A path that does not exist is returned resolved as far as it goes (the caller says it is missing).
    """
    try:
        return p.resolve(strict=True)
    except FileNotFoundError:
        return p.resolve()
    except (RuntimeError, OSError) as exc:  # a loop: RuntimeError on Python 3.11, OSError ELOOP on 3.13
        loop = isinstance(exc, RuntimeError) or exc.errno == errno.ELOOP
        why = "a symlink loop" if loop else str(exc)
        raise ScenarioError(file, field, f"{p}: cannot resolve the path: {why}") from None


def load_scenario(name_or_path: str | Path, seed: int | None = None) -> Scenario:
    """Load and validate a scenario file; a relative ``track`` path is taken relative to the file.

    Fields given as distributions (:mod:`cosim.variation`) are sampled for ``seed``; without a seed they
    take their nominal value (each distribution's centre).
    """
    from cosim.variation import VARIANT_SEP, sampled_data, split_variant

    base, fixed = split_variant(name_or_path)  # "name@path=value,...": a sweep's grid point
    path = resolve_scenario_path(base)
    data = raw_scenario(path)
    if "params" in data:
        raise ScenarioError(path, "params", "set by the loader from the distributions, not in a file")
    if fixed:
        data["name"] = str(data["name"]) + VARIANT_SEP + str(name_or_path).rpartition(VARIANT_SEP)[2]
    data = sampled_data(data, str(path), seed, fixed)
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        err = validation_to_error(path, exc)
        if seed is not None and data.get("params"):
            raise ScenarioError(path, err.field, f"{err.reason} (drawn for seed {seed})") from None
        raise err from None


def raw_scenario(name_or_path: str | Path) -> dict:
    """The scenario file's TOML as a dict (distributions not yet sampled), ``name``/``track``/``source`` set."""
    path = resolve_scenario_path(name_or_path)
    data = read_toml(path)
    if "track" not in data and {"scenarios", "controllers"} <= set(data):
        raise ScenarioError(path, "track", "missing: this looks like a suite file (scenarios, controllers, "
                            "seeds), which `cosim batch` takes, not a scenario")
    data.setdefault("name", default_name(path))
    track = data.get("track")
    if isinstance(track, str) and track.endswith(".net.xml"):
        net = resolve_path(path, "track", Path(track) if Path(track).is_absolute() else path.parent / track)
        if "," in str(net):
            raise ScenarioError(path, "track", f"{net}: SUMO splits file names at ',': rename the net or its "
                                "folder")
        data["track"] = str(net)
    data["source"] = str(path)
    return data


def check_against_track(scn: Scenario, track: Track, vehicle_length_m: float, vehicle_width_m: float) -> None:
    """Checks that need the loaded track: start within the loop, lanes that exist, no overlap with the ego."""
    src = scn.source or scn.name
    if scn.ego.start_s_m >= track.length:
        raise ScenarioError(
            src, "ego.start_s_m", f"{scn.ego.start_s_m} m is beyond the loop (length {track.length:.1f} m)"
        )
    start_w = track.width_at(scn.ego.start_s_m)
    if abs(scn.ego.lateral_offset_m) >= start_w / 2:
        raise ScenarioError(
            src, "ego.lateral_offset_m", f"{scn.ego.lateral_offset_m} m is off the {start_w:.1f} m road"
        )
    for field, vclass in (("ego.vclass", ego_vclass(scn, track)), ("traffic.vclass", traffic_vclass(scn, track))):
        blocked = track.edges_forbidding(vclass)
        if blocked:
            lanes = [ln for ln in track.lanes_forbidding(vclass) if ln.rsplit("_", 1)[0] in blocked]
            raise ScenarioError(src, field, f"vehicle class {vclass!r} may not use lanes {', '.join(lanes)} "
                                "(no lane of their edge allows it): set [ego] vclass / [traffic] vclass to a class "
                                "the net allows")
    ego_lane = track.lane_at(scn.ego.lateral_offset_m, scn.ego.start_s_m)
    edge, _ = track.edge_at(scn.ego.start_s_m)
    vc = ego_vclass(scn, track)
    if f"{edge}_{ego_lane}" in track.lanes_forbidding(vc):
        raise ScenarioError(src, "ego.lateral_offset_m", f"the ego starts on lane {edge}_{ego_lane}, which forbids "
                            f"vehicle class {vc!r}")
    if scn.traffic.lane_weights is not None and len(scn.traffic.lane_weights) != track.lanes:
        raise ScenarioError(
            src, "traffic.lane_weights", f"has {len(scn.traffic.lane_weights)} entries, track has {track.lanes} lanes"
        )
    for k, v in enumerate(scn.vehicles):
        if v.lane >= track.lanes:
            raise ScenarioError(src, f"vehicles[{k}].lane", f"lane {v.lane} does not exist (track has {track.lanes})")
        if abs(v.ahead_m) >= track.length / 2:
            raise ScenarioError(src, f"vehicles[{k}].ahead_m", f"{v.ahead_m} m is more than half the loop")
        lane_y = track.lane_offset(v.lane, (scn.ego.start_s_m + v.ahead_m) % track.length) + v.lateral_offset_m
        if abs(v.lateral_offset_m) > track.lane_width / 2:
            raise ScenarioError(src, f"vehicles[{k}].lateral_offset_m",
                                f"{v.lateral_offset_m} m leaves its {track.lane_width:.2f} m lane")
        if abs(v.ahead_m) < vehicle_length_m and abs(lane_y - scn.ego.lateral_offset_m) < vehicle_width_m:
            raise ScenarioError(src, f"vehicles[{k}]", f"{v.id!r} is placed on top of the ego")
    _check_traffic_fits(scn, track, src)
    for k, ev in enumerate(scn.events):
        if ev.lane is not None and ev.lane >= track.lanes:
            raise ScenarioError(src, f"events[{k}].lane", f"lane {ev.lane} does not exist (track has {track.lanes})")


MIN_BACKGROUND_SPACING_M = 8.0  # closest start spacing of background cars on one lane (cosim.session) [m]


def background_lane_counts(traffic: TrafficSpec, n: int, lanes: int) -> list[int]:
    """Background cars per lane: ``n`` split by ``lane_weights`` (largest remainders get the leftovers).

    The same split :class:`cosim.session.SumoSession` uses to place them.
    """
    import numpy as np

    weights = np.asarray(traffic.lane_weights if traffic.lane_weights else [1.0] * lanes, dtype=float)
    counts = np.floor(weights / weights.sum() * n).astype(int)
    for i in np.argsort(-(weights / weights.sum() * n - counts))[: n - counts.sum()]:
        counts[i] += 1
    return [int(c) for c in counts]


def _check_traffic_fits(scn: Scenario, track: Track, src: str) -> None:
    """The background cars must fit on the loop with the ego's clear gaps (otherwise SUMO cannot start)."""
    tr = scn.traffic
    n = tr.vehicle_count(track.length)
    if n == 0:
        return
    free = track.length - tr.clear_ahead_m - tr.clear_behind_m
    field = "traffic.count" if tr.count is not None else "traffic.density_per_km"
    if free <= 0:
        raise ScenarioError(
            src, "traffic", f"clear_ahead_m + clear_behind_m = {tr.clear_ahead_m + tr.clear_behind_m} m "
            f"leave no room on the {track.length:.0f} m loop"
        )
    for lane, m in enumerate(background_lane_counts(tr, n, track.lanes)):
        if m and free / m < MIN_BACKGROUND_SPACING_M:
            fit = int(free // MIN_BACKGROUND_SPACING_M)
            raise ScenarioError(
                src, field, f"{n} vehicles do not fit on the {track.length:.0f} m loop (lane {lane} would "
                f"need {m} cars {free / m:.1f} m apart, min {MIN_BACKGROUND_SPACING_M:.0f} m: at most "
                f"{fit} per lane)"
            )


def ego_vclass(scn: Scenario, track: Track) -> str:
    """The ego's SUMO vehicle class: the scenario's ``ego.vclass``, else one the loop allows."""
    return scn.ego.vclass or track.default_vclass()


def traffic_vclass(scn: Scenario, track: Track) -> str:
    """The background and named cars' SUMO vehicle class: ``traffic.vclass``, else the ego's."""
    return scn.traffic.vclass or ego_vclass(scn, track)
