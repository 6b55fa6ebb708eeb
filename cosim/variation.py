"""Parameter distributions in scenario files: sampled per seed, checked over their whole range, frozen.

Any numeric field of ``[ego]`` (``[ego.vehicle]`` too), ``[traffic]``, ``[[vehicles]]``, ``[[events]]`` and a
generated track (``track = { generated = { min_radius_m = { uniform = [10, 20] } } }``, paths
``track.generated.KEY``) may be a distribution instead of a value::

    speed_mps = { uniform = [10.0, 20.0] }                 # uniform on [a, b] (ints: every integer in it)
    ahead_m = { normal = [40.0, 5.0], clip = [25, 60] }    # normal(mean, sd), clipped to [lo, hi]
    lane = { choice = [0, 1, 2] }                          # one of the values, equally likely
    target_speed_mps = { same_as = "ego.speed_mps" }       # tied to another field's (drawn) value

A field is named by its **path**: ``ego.speed_mps``, ``traffic.count``, ``vehicles.<id>.speed_mps`` (named
vehicles by id), ``events.<index>.when_gap_m``, ``ego.vehicle.mu``. For a run with seed ``n`` each field is
drawn from its own random stream, ``numpy.random.SeedSequence([n, hash(path)])``, so adding or removing a
field never changes the values drawn for the others, and the same seed gives the same values in any process.
Integer fields (``lane``, ``count``) get integers: ``uniform`` draws every integer of [a, b] with equal
probability, ``normal`` rounds.

The **nominal** scenario (no seed: ``load_scenario(path)``, the regression goldens, ``cosim scenarios``) takes
each distribution's centre: the midpoint of a uniform, the (clipped) mean of a normal, the **first** entry of
a choice (write the nominal value first).

:func:`check_ranges` validates the extremes of every distribution (both ends of a uniform and of a clip,
every choice), one field at a time with the others at their nominal value, each against the track. A normal
without ``clip`` is unbounded: it is checked over mean +- 4 sd (99.99 % of its draws), and a rarer draw that
is invalid fails that run's load with the field named.
"""

from __future__ import annotations

import copy
import hashlib
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, cast, get_args, get_origin

import numpy as np

from cosim.scenario import (
    EgoSpec,
    EventSpec,
    NamedVehicle,
    ScenarioError,
    TrafficSpec,
)

if TYPE_CHECKING:
    from cosim.geometry import Track
    from cosim.scenario import Scenario

KINDS = ("uniform", "normal", "choice")
SECTIONS = ("ego", "traffic", "vehicles", "events", "track")
UNCLIPPED_NORMAL_SD = 4.0  # an unclipped normal is checked (and searched) over mean +- this many sd [-]
Value = float | int

_MODELS: dict[str, type] = {"ego": EgoSpec, "traffic": TrafficSpec, "vehicles": NamedVehicle, "events": EventSpec}


@dataclass(frozen=True)
class Distribution:
    """One varied field: its path, kind and arguments, and whether the field takes integers."""

    path: str
    kind: Literal["uniform", "normal", "choice"]
    args: tuple[Value, ...]
    clip: tuple[float, float] | None = None
    integer: bool = False

    @property
    def nominal(self) -> Value:
        """The centre: uniform midpoint, clipped normal mean, first choice."""
        if self.kind == "choice":
            return self.args[0]
        if self.kind == "uniform":
            c = 0.5 * (float(self.args[0]) + float(self.args[1]))
        else:
            c = float(self.args[0])
            if self.clip is not None:
                c = min(max(c, self.clip[0]), self.clip[1])
        return _as_int(c) if self.integer else c

    @property
    def bounds(self) -> tuple[float, float]:
        """The range a draw can take (an unclipped normal: mean +- 4 sd)."""
        if self.kind == "uniform":
            return float(self.args[0]), float(self.args[1])
        if self.kind == "normal":
            if self.clip is not None:
                return self.clip
            m, sd = float(self.args[0]), float(self.args[1])
            return m - UNCLIPPED_NORMAL_SD * sd, m + UNCLIPPED_NORMAL_SD * sd
        vals = [float(v) for v in self.args]
        return min(vals), max(vals)

    def extremes(self) -> list[Value]:
        """The values :func:`check_ranges` validates: both ends of the range, or every choice."""
        if self.kind == "choice":
            return list(self.args)
        lo, hi = self.bounds
        if self.integer:
            return [math.ceil(lo), math.floor(hi)]
        return [lo, hi]

    def sample(self, seed: int) -> Value:
        """The value for a run with ``seed``, from this field's own stream."""
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), _path_key(self.path)]))
        if self.kind == "choice":
            return self.args[int(rng.integers(len(self.args)))]
        if self.kind == "uniform":
            lo, hi = float(self.args[0]), float(self.args[1])
            if self.integer:
                return int(rng.integers(math.ceil(lo), math.floor(hi) + 1))
            return float(rng.uniform(lo, hi))
        v = float(rng.normal(float(self.args[0]), float(self.args[1])))
        if self.clip is not None:
            v = min(max(v, self.clip[0]), self.clip[1])
        return _as_int(v) if self.integer else v


def _as_int(v: float) -> int:
    return int(math.floor(v + 0.5))


def _path_key(path: str) -> int:
    """A stable 64-bit key of a field path (Python's hash() is salted per process)."""
    return int.from_bytes(hashlib.sha256(path.encode()).digest()[:8], "little")


def _is_distribution(v: object) -> bool:
    return isinstance(v, dict) and bool(set(v) & set(KINDS))


def _integer_field(section: str, key: str) -> bool:
    """True when the scenario model declares ``key`` of ``section`` as an integer (not a float)."""
    if section == "track.generated":
        from cosim.trackgen import TrackGenSpec

        model: Any = TrackGenSpec
    else:
        model = _MODELS.get(section)
    fields = getattr(model, "model_fields", {})
    if key not in fields:
        return False

    def types(t: Any) -> set[Any]:
        args = get_args(t)
        if get_origin(t) is None and not args:
            return {t} if isinstance(t, type) else set()
        out: set[Any] = set()
        for a in args:
            out |= types(a)
        return out

    ts = types(fields[key].annotation)
    return int in ts and float not in ts


def _number(v: object) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _parse(src: str, path: str, spec: dict, integer: bool) -> Distribution:
    kinds = [k for k in KINDS if k in spec]
    extra = set(spec) - {*KINDS, "clip"}
    if len(kinds) != 1 or extra:
        raise ScenarioError(src, path, "a distribution is one of { uniform = [a, b] }, { normal = [mean, sd], "
                            f"clip = [lo, hi] }}, {{ choice = [v1, v2, ...] }} (got {spec!r})")
    kind = kinds[0]
    args = spec[kind]
    if not isinstance(args, list) or not all(_number(a) for a in args):
        raise ScenarioError(src, path, f"{kind}: expected a list of finite numbers (got {args!r})")
    clip = spec.get("clip")
    if clip is not None and kind != "normal":
        raise ScenarioError(src, path, f"clip applies to a normal, not to {kind}")
    if kind == "uniform":
        if len(args) != 2 or args[0] > args[1]:
            raise ScenarioError(src, path, f"uniform needs [a, b] with a <= b (got {args!r})")
        if integer and math.ceil(args[0]) > math.floor(args[1]):
            raise ScenarioError(src, path, f"uniform {args!r} holds no integer for this integer field")
    elif kind == "normal":
        if len(args) != 2 or args[1] < 0:
            raise ScenarioError(src, path, f"normal needs [mean, sd] with sd >= 0 (got {args!r})")
        if clip is not None:
            if not isinstance(clip, list) or len(clip) != 2 or not all(_number(c) for c in clip) or clip[0] > clip[1]:
                raise ScenarioError(src, path, f"clip needs [lo, hi] with lo <= hi (got {clip!r})")
            clip = (float(clip[0]), float(clip[1]))
    else:
        if not args:
            raise ScenarioError(src, path, "choice needs at least one value")
        if integer and not all(isinstance(a, int) for a in args):
            raise ScenarioError(src, path, f"choice for an integer field needs integers (got {args!r})")
    return Distribution(path, cast("Literal['uniform', 'normal', 'choice']", kind), tuple(args), clip, integer)


def _slots(data: dict) -> Iterator[tuple[str, str, str, Any, Any]]:
    """(path, section, key, container, index) of every leaf in the varied sections."""
    for section in SECTIONS:
        block = data.get(section)
        if section == "track":  # a generated track's parameters: track = { generated = { seed = 7, ... } }
            gen = block.get("generated") if isinstance(block, dict) else None
            if isinstance(gen, dict):
                for key in gen:
                    yield f"track.generated.{key}", "track.generated", key, gen, key
        elif section in ("ego", "traffic") and isinstance(block, dict):
            for key, v in block.items():
                if key == "vehicle" and isinstance(v, dict) and not _is_distribution(v):
                    for pk in v:
                        yield f"ego.vehicle.{pk}", "ego.vehicle", pk, v, pk
                elif isinstance(v, list) and key != "classes":  # traffic.classes: tables, not numbers
                    for i in range(len(v)):
                        yield f"{section}.{key}.{i}", section, key, v, i
                else:
                    yield f"{section}.{key}", section, key, block, key
        elif section in ("vehicles", "events") and isinstance(block, list):
            for i, item in enumerate(block):
                if not isinstance(item, dict):
                    continue
                name = str(item["id"]) if section == "vehicles" and isinstance(item.get("id"), str) else str(i)
                for key in item:
                    yield f"{section}.{name}.{key}", section, key, item, key


def find_distributions(data: dict, src: str = "") -> list[Distribution]:
    """Every distribution in a raw scenario dict (validated; an error names the field's path).

    A distribution outside the varied sections (e.g. ``duration_s``) is an error.
    """
    for key, v in data.items():
        if key not in SECTIONS and _is_distribution(v):
            raise ScenarioError(src, key, f"distributions are allowed in {', '.join(SECTIONS)}, not here")
    out: list[Distribution] = []
    for path, section, key, container, idx in _slots(data):
        v = container[idx]
        if isinstance(v, dict) and not _is_link(v):  # a table where a number goes: a distribution
            out.append(_parse(src, path, v, _integer_field(section, key)))
    return out


def _is_link(v: object) -> bool:
    return isinstance(v, dict) and set(v) == {"same_as"}


def _set(data: dict, values: dict[str, Value]) -> dict:
    """A deep copy of ``data`` with the fields at ``values``' paths replaced, then every
    ``{ same_as = "PATH" }`` replaced by the value now at PATH (a field tied to another, e.g. the ego's
    cruise speed to its start speed)."""
    new = copy.deepcopy(data)
    for path, _, _, container, idx in _slots(new):
        if path in values:
            container[idx] = values[path]
    leaves = {path: container[idx] for path, _, _, container, idx in _slots(new)}
    for path, _, _, container, idx in _slots(new):
        v = container[idx]
        if _is_link(v):
            target = leaves.get(str(v["same_as"]))
            if target is None or _is_link(target) or _is_distribution(target):
                raise ScenarioError(str(data.get("source", "")), path,
                                    f"same_as {v['same_as']!r} names no plain field of the scenario")
            container[idx] = target
    return new


VARIANT_SEP = "@"  # "scenario@path=value,path=value": a scenario with fields set (a sweep's grid point)


def split_variant(ref: str | Path) -> tuple[str, dict[str, Value]]:
    """``"ext_slow_lead@vehicles.slow.speed_mps=5"`` -> (``"ext_slow_lead"``, {path: 5}); a plain name -> {}."""
    text = str(ref)
    base, sep, spec = text.rpartition(VARIANT_SEP)
    if not sep or "=" not in spec:
        return text, {}
    import tomllib

    out: dict[str, Value] = {}
    for item in spec.split(","):
        key, _, val = item.partition("=")
        try:
            out[key.strip()] = tomllib.loads(f"v = {val.strip()}")["v"]
        except tomllib.TOMLDecodeError:
            raise ScenarioError(text, key.strip(), f"{val!r} is not a number") from None
    return base, out


def variant_ref(scenario: str, values: dict[str, Value]) -> str:
    """The scenario reference of one sweep point (see :func:`split_variant`)."""
    return scenario + VARIANT_SEP + ",".join(f"{k}={v!r}" for k, v in values.items())


def set_fields(data: dict, values: dict[str, Value], src: str) -> dict:
    """A deep copy of ``data`` with each path set (a value or distribution replaced, or the key added).

    An unknown section, vehicle id or event index is an error naming the path.
    """
    new = copy.deepcopy(data)
    for path, v in values.items():
        parts = path.split(".")
        if parts[0] == "vehicles" and len(parts) > 3:  # a vehicle id may hold dots: the key is the last part
            parts = [parts[0], ".".join(parts[1:-1]), parts[-1]]
        section = parts[0]
        if section in ("ego", "traffic") and len(parts) in (2, 3):
            block = new.setdefault(section, {})
            if len(parts) == 3:
                if parts[:2] != ["ego", "vehicle"]:
                    raise ScenarioError(src, path, "unknown field path")
                block = block.setdefault("vehicle", {})
            block[parts[-1]] = v
        elif parts[:2] == ["track", "generated"] and len(parts) == 3 and isinstance(new.get("track"), dict):
            new["track"].setdefault("generated", {})[parts[2]] = v
        elif section in ("vehicles", "events") and len(parts) == 3:
            items = new.get(section, [])
            if section == "vehicles":
                match = [it for it in items if isinstance(it, dict) and it.get("id") == parts[1]]
            else:
                match = [items[int(parts[1])]] if parts[1].isdigit() and int(parts[1]) < len(items) else []
            if not match:
                raise ScenarioError(src, path, f"no {section[:-1]} {parts[1]!r} in the scenario")
            match[0][parts[2]] = v
        else:
            raise ScenarioError(src, path, "a field path is ego.KEY, ego.vehicle.KEY, traffic.KEY, "
                                "vehicles.ID.KEY or events.INDEX.KEY")
    return new


def nominal_values(dists: list[Distribution]) -> dict[str, Value]:
    return {d.path: d.nominal for d in dists}


def sample_values(dists: list[Distribution], seed: int) -> dict[str, Value]:
    """The values for a run with ``seed`` (each field from its own stream)."""
    return {d.path: d.sample(seed) for d in dists}


def apply_values(data: dict, dists: list[Distribution], values: dict[str, Value]) -> dict:
    """The raw scenario dict with every distribution replaced: by ``values`` where given, else its centre."""
    full = nominal_values(dists)
    full.update(values)
    return _set(data, full)


def check_ranges(data: dict, dists: list[Distribution], build: Any) -> None:
    """Validate each distribution's extremes, one field at a time, with ``build(raw_dict, field_path)``.

    ``build`` validates a concrete raw dict (model and track checks) and raises :class:`ScenarioError`; the
    error is re-raised naming the varied field and the value that broke it.
    """
    nominal = nominal_values(dists)
    for d in dists:
        for v in d.extremes():
            try:
                build(_set(data, {**nominal, d.path: v}))
            except ScenarioError as exc:
                raise ScenarioError(exc.file, d.path, f"the range allows {v!r}, which is invalid: "
                                    f"{exc.field}: {exc.reason}") from None


def sampled_data(data: dict, src: str, seed: int | None, fixed: dict[str, Value] | None = None) -> dict:
    """The raw dict with ``fixed`` fields set, then its distributions sampled for ``seed`` (nominal when
    None); ``params`` holds the fixed and the drawn values."""
    if fixed:
        data = set_fields(data, fixed, src)
    dists = find_distributions(data, src)
    values = nominal_values(dists) if seed is None else sample_values(dists, seed)
    out = apply_values(data, dists, values)
    if dists or fixed:
        out["params"] = {**(fixed or {}), **values}
    return out


def distributions_of(name_or_path: str | Path) -> list[Distribution]:
    """The distributions of a scenario file (empty for a plain scenario)."""
    from cosim.scenario import raw_scenario, resolve_scenario_path

    return find_distributions(raw_scenario(name_or_path), str(resolve_scenario_path(name_or_path)))


def check_file(name_or_path: str | Path) -> tuple[Scenario, Track, int]:
    """``cosim check``: the nominal scenario and every extreme of every range, against the track.

    Returns (nominal scenario, track, number of varied fields). Raises :class:`ScenarioError` naming the
    field whose range allows an invalid value.
    """
    from pydantic import ValidationError

    from cosim.dynamics import VehicleParams
    from cosim.scenario import (
        Scenario,
        check_against_track,
        load_scenario,
        raw_scenario,
        resolve_scenario_path,
        validation_to_error,
    )
    from cosim.tracks import load_track

    path = resolve_scenario_path(name_or_path)
    scn = load_scenario(path)
    track = load_track(scn.track, scn.loop_edges)

    def build(raw: dict) -> None:
        try:
            s = Scenario.model_validate(raw)
        except ValidationError as exc:
            raise validation_to_error(path, exc) from None
        p = VehicleParams(**cast("dict[str, Any]", s.ego.vehicle))
        check_against_track(s, track, p.length, p.width)

    build(scn.model_dump())
    data = raw_scenario(path)
    dists = find_distributions(data, str(path))
    check_ranges(data, dists, build)
    return scn, track, len(dists)


def frozen_toml(name_or_path: str | Path, seed: int) -> str:
    """The plain scenario (TOML text) that reproduces the run of ``name_or_path`` with ``seed``.

    Every distribution is replaced by its draw for ``seed``, and ``seed`` becomes the file's default seed,
    so ``cosim run FROZEN`` drives exactly the sampled run. The draws are listed in a comment at the top.
    """
    import tomli_w

    from cosim.scenario import load_scenario, raw_scenario, resolve_scenario_path

    path = resolve_scenario_path(name_or_path)
    scn = load_scenario(path, seed=seed)  # validates the draw
    return scenario_toml(raw_scenario(path), scn.params, seed, f"{path.name} seed {seed}", tomli_w.dumps)


def scenario_toml(raw: dict, values: dict[str, Value], seed: int, origin: str, dumps: Any = None) -> str:
    """TOML text of the raw scenario ``raw`` with its distributions set to ``values`` and ``seed``."""
    if dumps is None:
        import tomli_w

        dumps = tomli_w.dumps
    dists = find_distributions(raw, origin)
    data = apply_values(raw, dists, values)
    for key in ("source", "params"):
        data.pop(key, None)
    data.pop("name", None)
    data["seed"] = int(seed)
    head = [f"# frozen from {origin}: every distribution replaced by its value", *(
        f"#   {k} = {v!r}" for k, v in values.items())]
    order = ["description", "track", "loop_edges", "duration_s", "step_length_s", "seed"]
    top = {k: data[k] for k in order if k in data}
    top.update({k: v for k, v in data.items() if k not in top})
    return "\n".join(head) + "\n" + str(dumps(top))


def param_columns(values: dict[str, Value]) -> dict[str, Value]:
    """Summary-row columns ``param.<path>`` for the sampled values."""
    return {f"param.{k}": v for k, v in values.items()}


__all__ = [
    "KINDS", "SECTIONS", "Distribution", "apply_values", "check_ranges", "find_distributions",
    "nominal_values", "param_columns", "sample_values",
]
