"""Scenario files: a validated, frozen description of one co-simulation episode.

A scenario is a TOML file in ``sumo_scenarios/scenarios/``. Every field has a unit in its name or its
description; unknown keys and wrong types are rejected with the file, the field and the reason
(:class:`ScenarioError`). See the README's "Scenario format" section for a complete example.

Modules: :mod:`~cosim.scenario.schema` (the fields), :mod:`~cosim.scenario.sumo_options` (the SUMO options
a scenario may add), :mod:`~cosim.scenario.errors` (one-line errors), :mod:`~cosim.scenario.load` (files to
:class:`Scenario`), :mod:`~cosim.scenario.checks` (geometry that needs the track: an ego start beyond the
loop, a lane that does not exist, a vehicle placed on top of the ego; :func:`check_against_track` once the
track is loaded) and :mod:`~cosim.scenario.bounds` (the runs of a batch against ``[bounds]``:
:func:`check_bounds`).
"""

from cosim.paths import SCENARIO_DIR
from cosim.scenario.bounds import BOUND_METRICS, batch_bound_violations, bound_violations, check_bounds
from cosim.scenario.checks import (
    MIN_BACKGROUND_SPACING_M,
    background_lane_counts,
    check_against_track,
    ego_vclass,
    traffic_vclass,
)
from cosim.scenario.errors import ScenarioError, validation_to_error
from cosim.scenario.load import (
    MAX_TOML_BYTES,
    default_name,
    load_scenario,
    raw_scenario,
    read_toml,
    resolve_path,
    resolve_scenario_path,
)
from cosim.scenario.schema import (
    MAX_DURATION_S,
    MAX_SPEED_MPS,
    NAME_PATTERN,
    Bounds,
    ClassShare,
    EgoSpec,
    EventSpec,
    FiniteFloat,
    FrictionStretch,
    NamedVehicle,
    NonNegFloat,
    PosFloat,
    RoadSpec,
    Scenario,
    Speed,
    SumoSpec,
    Time,
    TrafficSpec,
    VehicleOverrides,
)
from cosim.scenario.sumo_options import SUMO_ALLOWED_OPTIONS, SUMO_OPTION_BOUNDS, check_sumo_options

__all__ = [
    "BOUND_METRICS", "MAX_DURATION_S", "MAX_SPEED_MPS", "MAX_TOML_BYTES", "MIN_BACKGROUND_SPACING_M",
    "NAME_PATTERN", "SCENARIO_DIR", "SUMO_ALLOWED_OPTIONS", "SUMO_OPTION_BOUNDS",
    "Bounds", "ClassShare", "EgoSpec", "EventSpec", "FiniteFloat", "FrictionStretch", "NamedVehicle", "NonNegFloat",
    "PosFloat", "RoadSpec", "Scenario",
    "ScenarioError", "Speed", "SumoSpec", "Time", "TrafficSpec", "VehicleOverrides",
    "background_lane_counts", "batch_bound_violations", "bound_violations", "check_against_track", "check_bounds", "check_sumo_options",
    "default_name", "ego_vclass", "load_scenario", "raw_scenario", "read_toml", "resolve_path",
    "resolve_scenario_path", "traffic_vclass", "validation_to_error",
]
