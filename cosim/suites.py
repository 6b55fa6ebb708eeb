"""Batch suites: TOML files in ``sumo_scenarios/suites/`` naming scenarios, controllers and seeds.

A suite file::

    description = "the paper's four scenes"     # optional
    scenarios = ["paper_a_empty_curve", "paper_b_far_opponent"]
    controllers = ["fusion", "tracking"]
    seeds = "0-9"                                 # or [0, 3, 5], or "0,3,5-7", or 4
    duration_s = 30.0                             # optional: overrides every scenario's duration

    [sweep]                                       # optional: a grid over scenario fields
    "vehicles.slow.speed_mps" = [0, 5, 10]        # one variant per point (cartesian product of the keys)

A sweep turns each scenario into one variant per grid point, named ``SCENARIO@path=value,...``; the swept
values appear in the summary as ``param.<path>`` columns, so reports group by them.

Scenario and controller names are checked when the suite is loaded (a missing scenario file, an unknown
controller, an unknown key or a wrong type raise :class:`SuiteError`, one line "file: field: reason").
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from cosim.paths import SCENARIO_DIR, SUITE_DIR
from cosim.scenario import ScenarioError, load_scenario, read_toml

SUITE_KEYS = ("description", "scenarios", "controllers", "seeds", "duration_s", "sweep")


class SuiteError(ScenarioError):
    """A suite file (or a ``--seeds`` / ``--controllers`` argument) is wrong: "file: field: reason".

    A subclass of :class:`~cosim.scenario.ScenarioError` and so of ``ValueError``; the CLI prints it as one
    line and exits with status 2.
    """


@dataclass(frozen=True)
class Suite:
    """A validated suite: what to run (every scenario x controller x seed)."""

    name: str
    scenarios: tuple[str, ...]
    controllers: tuple[str, ...]
    seeds: tuple[int, ...]
    duration_s: float | None = None
    description: str = ""
    source: str = ""
    sweep: tuple[tuple[str, tuple[float | int, ...]], ...] = ()  # (field path, grid values) per swept key

    @property
    def n_runs(self) -> int:
        return len(self.scenarios) * len(self.controllers) * len(self.seeds)


MAX_SEEDS = 10_000  # seeds in one batch: beyond that a sweep is a mistake (each run takes seconds to minutes)
MAX_SEED = 2**31 - 1  # SUMO's --seed is a C int
MAX_SWEEP_POINTS = 10_000  # grid points of one suite's [sweep] (the product of its lists' lengths)
MAX_RUNS = 100_000  # runs of one batch (scenarios x grid points x controllers x seeds), counted before expanding
SWEEP_KEY = re.compile(r"[A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)+")  # a field path: no '=', ',', '@' or spaces


def check_run_count(n_runs: int, *, source: str, field: str) -> None:
    """SuiteError when a batch would have more than :data:`MAX_RUNS` runs (counted, never expanded)."""
    if n_runs > MAX_RUNS:
        raise SuiteError(source, field, f"{n_runs} runs, more than {MAX_RUNS}; split the batch")


def parse_seeds(spec: str | int | Sequence[int], *, source: str = "--seeds", field: str = "seeds") -> list[int]:
    """Seeds from ``"0-19"``, ``"0,3,5-7"``, an int or a list of ints (order kept, duplicates dropped).

    At most :data:`MAX_SEEDS` seeds, each in [0, 2**31 - 1]; a range is checked before it is expanded, so
    ``0-2147483647`` is refused at once instead of filling memory.
    """
    out: dict[int, None] = {}

    def bad(reason: str) -> SuiteError:
        return SuiteError(source, field, reason)

    def add(v: int) -> None:
        if v < 0 or v > MAX_SEED:
            raise bad(f"seed {v} out of range [0, {MAX_SEED}]")
        out[v] = None
        if len(out) > MAX_SEEDS:
            raise bad(f"more than {MAX_SEEDS} seeds (in {str(spec)[:60]!r}); split the sweep into batches")

    if isinstance(spec, bool):
        raise bad(f"expected a seed range like '0-19' or a list of seeds (got {spec!r})")
    if isinstance(spec, int):
        add(spec)
    elif isinstance(spec, str):
        text = spec.strip()
        if not text:
            raise bad("empty seed list")
        for part in text.split(","):
            part = part.strip()
            lo_s, sep, hi_s = part.partition("-")
            try:
                lo, hi = (int(lo_s), int(hi_s)) if sep else (int(part), int(part))
            except ValueError:
                raise bad(f"{part[:40]!r} is not a seed or a range like 0-19 (in {spec[:60]!r})") from None
            if hi < lo:
                raise bad(f"range {part!r} ends before it starts")
            for v in (lo, hi):
                if v < 0 or v > MAX_SEED:
                    raise bad(f"seed {v} out of range [0, {MAX_SEED}]")
            if hi - lo + 1 > MAX_SEEDS:
                raise bad(f"range {part!r} has {hi - lo + 1} seeds, more than {MAX_SEEDS}; split the sweep")
            for v in range(lo, hi + 1):
                add(v)
    elif isinstance(spec, Sequence):
        if not spec:
            raise bad("empty seed list")
        for i, item in enumerate(spec):
            if isinstance(item, bool) or not isinstance(item, int):
                raise SuiteError(source, f"{field}[{i}]", f"expected an integer seed (got {item!r})")
            add(item)
    else:
        raise bad(f"expected a seed range like '0-19' or a list of seeds (got {spec!r})")
    return list(out)


def parse_names(spec: str, *, source: str = "--controllers", field: str = "controllers") -> list[str]:
    """``"a,b"`` -> ``["a", "b"]`` (blank entries rejected)."""
    names = [s.strip() for s in spec.split(",")]
    if not spec.strip() or any(not n for n in names):
        raise SuiteError(source, field, f"expected a comma-separated list of names (got {spec!r})")
    return list(dict.fromkeys(names))


def check_controllers(names: Iterable[str], *, source: str, field: str = "controllers", data: bool = False) -> None:
    """Every name must resolve; ``data``: the names were read from a file, which may name only registered
    controllers, presets and entry points (nothing is imported: see :func:`cosim.registry.check_data_name`)."""
    from cosim.registry import UnknownController, resolve

    for i, name in enumerate(names):
        if data:
            _check_data_controller(name, source, f"{field}[{i}]")
            continue
        try:
            resolve(name)  # a registered name, an entry point or package.module:factory
        except UnknownController as exc:
            raise SuiteError(source, f"{field}[{i}]", str(exc)) from None


def _check_data_controller(name: str, source: str, field: str) -> None:
    from cosim.registry import UnknownController, check_data_name

    try:
        check_data_name(name)
    except UnknownController as exc:
        raise SuiteError(source, field, str(exc)) from None


def check_scenarios(names: Iterable[str], *, source: str, field: str = "scenarios") -> None:
    """Every scenario must exist and load (a broken scenario file raises its own ScenarioError)."""
    from cosim.variation import split_variant

    for i, name in enumerate(names):
        p = Path(split_variant(name)[0])
        path = p if (p.suffix == ".toml" or p.exists()) else SCENARIO_DIR / f"{p}.toml"
        if not path.is_file():
            raise SuiteError(source, f"{field}[{i}]", f"unknown scenario {name!r} (no file {path})")
        load_scenario(path)


def suite_path(name_or_path: str | Path) -> Path:
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists():
        return p
    return SUITE_DIR / f"{name_or_path}.toml"


def is_suite(name_or_path: str | Path) -> bool:
    """True for a bundled suite name or a .toml file with a ``scenarios`` list (else it is a scenario)."""
    p = suite_path(name_or_path)
    if p.is_dir():
        return any(p.glob("*.toml"))  # a folder of scenarios (e.g. `cosim search`'s found/)
    if not p.is_file():
        return False
    if p.resolve().parent == SUITE_DIR.resolve():
        return True
    try:
        return "scenarios" in read_toml(p)
    except ScenarioError:
        return False


def _str_list(data: dict, key: str, src: str) -> list[str]:
    v = data[key]
    if not isinstance(v, list) or not v:
        raise SuiteError(src, key, f"expected a non-empty list of names (got {v!r})")
    for i, item in enumerate(v):
        if not isinstance(item, str) or not item.strip():
            raise SuiteError(src, f"{key}[{i}]", f"expected a name (got {item!r})")
    if len(set(v)) != len(v):
        dup = next(x for x in v if v.count(x) > 1)
        raise SuiteError(src, key, f"{dup!r} is listed twice")
    return list(v)


def load_suite(name_or_path: str | Path, *, check_names: bool = True) -> Suite:
    """Load and validate a suite (a bundled name like ``paper`` or a path to a .toml file)."""
    path = suite_path(name_or_path)
    src = str(path)
    if path.is_dir():
        return folder_suite(path, check_names=check_names)
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in SUITE_DIR.glob("*.toml")))
        raise SuiteError(src, "(file)", f"no such suite (bundled suites: {known})")
    try:
        data = read_toml(path)
    except ScenarioError as exc:
        raise SuiteError(exc.file, exc.field, exc.reason) from None
    for key in data:
        if key not in SUITE_KEYS:
            raise SuiteError(src, key, f"unknown key (allowed: {', '.join(SUITE_KEYS)})")
    for key in ("scenarios", "controllers", "seeds"):
        if key not in data:
            raise SuiteError(src, key, "missing")
    desc = data.get("description", "")
    if not isinstance(desc, str):
        raise SuiteError(src, "description", f"expected a string (got {desc!r})")
    scenarios = _str_list(data, "scenarios", src)
    controllers = _str_list(data, "controllers", src)
    seeds = parse_seeds(data["seeds"], source=src, field="seeds")
    dur = data.get("duration_s")
    if dur is not None:
        if isinstance(dur, bool) or not isinstance(dur, int | float) or not math.isfinite(dur) or dur <= 0:
            raise SuiteError(src, "duration_s", f"expected a positive number of seconds (got {dur!r})")
        dur = float(dur)
    # relative scenario paths in a suite are taken relative to the suite file
    scenarios = [
        str((path.parent / s).resolve()) if s.endswith(".toml") and not Path(s).is_absolute() else s
        for s in scenarios
    ]
    check_controllers(controllers, source=src, data=True)  # always: a data file never chooses code
    sweep = _sweep(data.get("sweep"), src)
    if sweep:
        scenarios = expand_sweep(scenarios, sweep, source=src, n_seeds=len(seeds) * len(controllers))
    if check_names:
        check_scenarios(scenarios, source=src)
    return Suite(path.stem, tuple(scenarios), tuple(controllers), tuple(seeds), dur, desc, src, sweep)


def _sweep(spec: object, src: str) -> tuple[tuple[str, tuple[float | int, ...]], ...]:
    if spec is None:
        return ()
    if not isinstance(spec, dict) or not spec:
        raise SuiteError(src, "sweep", f"expected a table of field path = [values] (got {spec!r})")
    out = []
    for key, vals in spec.items():
        if not SWEEP_KEY.fullmatch(str(key)):
            raise SuiteError(src, f"sweep.{key}", "a sweep key is one field path like vehicles.ID.speed_mps "
                             "(letters, digits, '_', '-' and dots; no '=', ',', '@' or spaces)")
        if not isinstance(vals, list) or not vals or not all(
                isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in vals):
            raise SuiteError(src, f"sweep.{key}", f"expected a non-empty list of numbers (got {vals!r})")
        out.append((str(key), tuple(vals)))
    return tuple(out)


def expand_sweep(scenarios: Sequence[str], sweep: Sequence[tuple[str, Sequence[float | int]]], *,
                 source: str = "(sweep)", n_seeds: int = 1) -> list[str]:
    """One scenario reference per scenario and grid point (the cartesian product of the swept keys).

    The grid is counted before it is expanded: more than :data:`MAX_SWEEP_POINTS` points, or more than
    :data:`MAX_RUNS` runs with ``n_seeds`` runs per point (controllers x seeds), raise SuiteError."""
    import itertools

    from cosim.variation import variant_ref

    points = math.prod(len(v) for _, v in sweep)
    if points > MAX_SWEEP_POINTS:
        raise SuiteError(source, "sweep", f"{points} grid points, more than {MAX_SWEEP_POINTS}; sweep fewer "
                         "values or split the sweep into suites")
    check_run_count(len(scenarios) * points * max(n_seeds, 1), source=source, field="sweep")
    keys = [k for k, _ in sweep]
    return [variant_ref(s, dict(zip(keys, point, strict=True)))
            for s in scenarios for point in itertools.product(*(v for _, v in sweep))]


def folder_suite(folder: Path, *, check_names: bool = True) -> Suite:
    """A folder of scenario files as a suite: every ``*.toml``, the controllers their ``[bounds]`` name
    (what `cosim search` writes into found/), the seeds the files state."""
    files = sorted(folder.glob("*.toml"))
    controllers: list[str] = []
    seeds: list[int] = []
    for f in files:
        scn = load_scenario(f)
        for c in scn.bounds:  # the bounds' keys choose the controllers: data, so never code
            _check_data_controller(c, str(f), f"bounds.{c}")
        controllers += [c for c in scn.bounds if c not in controllers]
        seeds += [scn.seed] if scn.seed not in seeds else []
    if not controllers:
        raise SuiteError(folder, "controllers", "no scenario in the folder names a controller in [bounds.NAME]; "
                         "give --controllers")
    return Suite(folder.name, tuple(str(f) for f in files), tuple(controllers), tuple(sorted(seeds)),
                 source=str(folder))
