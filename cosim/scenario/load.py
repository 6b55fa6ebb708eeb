"""Loading scenario files: names and paths resolved, TOML read safely, distributions sampled, validated.

A scenario is a TOML file in ``sumo_scenarios/scenarios/`` (or anywhere, by path); every failure is a
:class:`~cosim.scenario.errors.ScenarioError` naming the file, the field and the reason.
"""

from __future__ import annotations

import errno
import stat
import tomllib
from pathlib import Path

from pydantic import ValidationError

from cosim.paths import SCENARIO_DIR
from cosim.scenario.errors import ScenarioError, validation_to_error
from cosim.scenario.schema import Scenario

MAX_TOML_BYTES = 4_000_000  # largest scenario or suite file read [bytes]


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
        scn = Scenario.model_validate(data)
    except ValidationError as exc:
        err = validation_to_error(path, exc)
        if seed is not None and data.get("params"):
            raise ScenarioError(path, err.field, f"{err.reason} (drawn for seed {seed})") from None
        raise err from None
    check_event_times(scn, path)
    return scn


def check_event_times(scn: Scenario, path: Path | str) -> None:
    """An event of the file timed after the file's own end would never fire: a mistake, refused. (A shorter
    ``--duration`` given for one run is the user's choice and is not checked.)"""
    for k, ev in enumerate(scn.events):
        if ev.at_s is not None and ev.at_s > scn.duration_s:
            raise ScenarioError(path, f"events[{k}].at_s", f"{ev.at_s:g} s is after the scenario's end "
                                f"(duration_s = {scn.duration_s:g} s): the event would never fire")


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
