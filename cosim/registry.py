"""Where controllers are found: a name -> a factory, in every process that runs an episode.

A controller name resolves, in this order, to

1. a factory registered with :func:`register`: ``sumo`` (here), the built-ins (registered by the ``agents``
   plugin, see :mod:`cosim.plugins`), and any module of yours that calls ``register`` when imported;
2. an entry point of the group ``cosim.controllers`` of an installed package
   (``[project.entry-points."cosim.controllers"] my_filter = "my_pkg.filters:make"``);
3. a ``package.module:factory`` string (``factory`` may be dotted, e.g. ``Class.build``); the current folder
   is searched too when the module is not found on the path. Such a string imports code, so it is a choice
   of the user's own: a command-line argument (``--controller``/``--controllers``) or a Python call, never a
   data file. Names read from suites, scenario ``[bounds.NAME]`` keys or anything else read from TOML are
   checked with :func:`check_data_name` (a registered name, a preset or an entry point only), and the command
   line turns on :func:`restrict_imports`, after which only the strings it allowed import anything.

Every factory takes a :class:`ControllerContext` (what the world knows: the track, its speed limit, the
step, the scenario's cruise speed) and returns an object following :class:`cosim.control.Controller`.
Batch workers and Ray tasks are other processes: :func:`controller_source` names what such a process must
import for a name registered outside the package to resolve there (the batch's jobs carry it).
"""

from __future__ import annotations

import importlib
import os
import re
import runpy
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points
from pathlib import Path
from typing import TYPE_CHECKING

from cosim import plugins
from cosim.control import Command, Controller, Requirements
from cosim.sensors import TorcsSensors

if TYPE_CHECKING:
    from cosim.dynamics import VehicleParams
    from cosim.geometry import Track

ENTRY_POINT_GROUP = "cosim.controllers"


class PresetError(ValueError):
    """A controller preset file is wrong; the message names the file and the field. (Here, not beside the
    presets, so that the CLI can name it even when a preset breaks the plugin that registers the presets.)"""


@dataclass(frozen=True, slots=True)
class ControllerContext:
    """What a controller may know of the world before it starts (units in the names).

    ``track``: the loaded loop (curvature, speed limits, widths ahead), None when built without a scenario.
    """

    speed_limit_mps: float
    target_speed_mps: float
    step_length_s: float
    policy_path: str | None = None
    track: Track | None = None
    vehicle: VehicleParams | None = None
    """The ego's vehicle parameters (friction ``mu``, size); None = the defaults."""
    scenario_target_speed_mps: float | None = None
    """The ego's cruise speed as the scenario states it (``ego.target_speed_mps``, e.g. an NCAP test speed)
    [m/s]; None when the scenario states none (``target_speed_mps`` is then the runner's default)."""


Factory = Callable[[ControllerContext], Controller]
_REGISTRY: dict[str, tuple[Factory, str]] = {}
NAME_RULE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,99}")
"""A name a user gives a new controller (a preset, ``cosim tune --name``): it names files and folders."""


def check_new_name(name: str, replaceable: Iterable[str] = ()) -> str | None:
    """Why ``name`` cannot name a new controller (a preset), or None: it must match :data:`NAME_RULE` and
    must not be a controller registered already, unless it is one of ``replaceable`` (the presets): the
    built-ins (``fusion``, ``sumo``, ...) cannot be shadowed."""
    if not NAME_RULE.fullmatch(name):
        return (f"{name[:80]!r} is not a controller name (1-100 of letters, digits, '_', '.', '-'; first a letter "
                "or digit; no '/' or '..')")
    if name in _REGISTRY and name not in set(replaceable):
        return f"{name!r} is a built-in controller; a preset cannot replace it (choose another name)"
    return None


class ControllerError(TypeError):
    """A controller's factory raised, or built something that is not a :class:`cosim.control.Controller`:
    the same on every run (a batch records it as ``error``; the CLI prints one line)."""


class UnknownController(KeyError):
    """A controller name that no registry entry, entry point or ``module:factory`` string resolves."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else "unknown controller"


@dataclass(frozen=True, slots=True)
class ControllerSource:
    """What another process imports so that a controller name resolves there.

    ``module``: a module name to import (it registers the controller); or, when empty, ``path`` is a script
    file to execute (a controller registered in the ``__main__`` of a script). ``path``: the folder the module
    was imported from (put on ``sys.path`` first), or the script.
    """

    module: str
    path: str
    spec: str = ""
    """The command line's ``module:factory`` string this source makes resolvable (allowed in the worker)."""

    def load(self) -> None:
        """Import the module (or run the script) in this process, once."""
        if self.spec and _ALLOWED_SPECS is not None:
            _ALLOWED_SPECS.add(self.spec)
        if not self.module:
            if self.path not in _RUN_SCRIPTS:
                runpy.run_path(self.path, run_name="__cosim_controllers__")
                _RUN_SCRIPTS.add(self.path)
            return
        if self.path and self.path not in sys.path:
            sys.path.insert(0, self.path)
        importlib.import_module(self.module)


_RUN_SCRIPTS: set[str] = set()
_ALLOWED_SPECS: set[str] | None = None  # None: any module:factory imports (the Python API); else only these
DATA_NAME_RULE = ("a data file may name only a registered controller, a preset or an installed entry point; "
                  "package.module:factory imports code and is a command-line choice (--controller)")


def restrict_imports(allowed: Iterable[str] = ()) -> None:
    """From now on, only the ``module:factory`` strings in ``allowed`` (and those added by later calls, or
    by a job's :class:`ControllerSource`) import code; the command line calls it with its own arguments."""
    global _ALLOWED_SPECS
    if _ALLOWED_SPECS is None:
        _ALLOWED_SPECS = set()
    _ALLOWED_SPECS.update(allowed)


def is_data_name(name: str) -> bool:
    """True when a data file may name ``name``: a registered controller or preset, or an entry point."""
    plugins.load()
    return name in _REGISTRY or name in _entry_points()


def check_data_name(name: str) -> None:
    """UnknownController unless ``name`` is one a data file may name (:func:`is_data_name`); imports nothing."""
    if not is_data_name(name):
        what = f"controller {name!r} imports code" if ":" in name else f"unknown controller {name!r}"
        raise UnknownController(f"{what}: {DATA_NAME_RULE}; known: {', '.join(controller_names())}")


def register(name: str, description: str) -> Callable[[Factory], Factory]:
    """Decorator: register a controller factory under ``name`` (re-registering a name replaces it)."""

    def deco(factory: Factory) -> Factory:
        _REGISTRY[name] = (factory, description)
        return factory

    return deco


def _entry_points() -> dict[str, EntryPoint]:
    return {ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)}


def controller_names() -> list[str]:
    """Registered controller names (registration order), then the installed entry points' names."""
    plugins.load()
    return list(_REGISTRY) + [n for n in _entry_points() if n not in _REGISTRY]


def describe() -> dict[str, str]:
    """Every known controller name with its one-line description."""
    plugins.load()
    out = {k: d for k, (_, d) in _REGISTRY.items()}
    for n, ep in _entry_points().items():
        out.setdefault(n, f"entry point {ep.value}")
    return out


def resolve(name: str) -> Factory:
    """The factory of ``name`` (registry, then entry points, then ``module:factory``); UnknownController if none."""
    plugins.load()
    if name in _REGISTRY:
        return _REGISTRY[name][0]
    eps = _entry_points()
    if name in eps:
        factory: Factory = eps[name].load()
        return factory
    if ":" in name:
        if _ALLOWED_SPECS is not None and name not in _ALLOWED_SPECS:
            raise UnknownController(f"controller {name!r} was not given on the command line: {DATA_NAME_RULE}")
        return _import_factory(name)
    hint = "" if len(_REGISTRY) > 1 else (" (no controller plugin is installed: `pip install -e .` registers "
                                          "the built-ins through the cosim.plugins entry point)")
    raise UnknownController(f"unknown controller {name!r}; known: {', '.join(controller_names())}; or give "
                            f"package.module:factory{hint}")


def make_controller(name: str, ctx: ControllerContext) -> Controller:
    """Build the controller ``name`` (see :func:`resolve`); it must follow :class:`cosim.control.Controller`.

    A factory that raises (other than a CheckpointError or PresetError, which name their file) or returns
    something else raises :class:`ControllerError`."""
    from cosim.control import CheckpointError

    factory = resolve(name)
    try:
        ctrl = factory(ctx)
    except (CheckpointError, PresetError, UnknownController):
        raise
    except Exception as exc:  # noqa: BLE001 - the user's factory: any failure is one clear line
        raise ControllerError(f"controller {name!r}: its factory raised {type(exc).__name__}: "
                              f"{' '.join(str(exc).split())[:300]}") from None
    if not isinstance(getattr(ctrl, "requirements", None), Requirements):
        raise ControllerError(f"controller {name!r}: its factory returned {type(ctrl).__name__}, which has no "
                              "`requirements` (a cosim.control.Requirements)")
    if not isinstance(ctrl, Controller) or not all(callable(getattr(ctrl, m, None)) for m in ("reset", "act")):
        raise ControllerError(f"controller {name!r}: its factory returned {type(ctrl).__name__}, which lacks "
                              "name, reset or act")
    return ctrl


def controller_source(name: str) -> ControllerSource | None:
    """What another process must import for ``name`` to resolve there; None when nothing is needed
    (names registered by this package or by a plugin, which every process loads; entry points) or the name
    is unknown."""
    plugins.load()
    spec = ""
    if name in _REGISTRY:
        module = _REGISTRY[name][0].__module__
    elif name in _entry_points():
        return None
    elif ":" in name:
        module, spec = name.partition(":")[0], name
    else:
        return None
    if module.partition(".")[0] in {"cosim", *(m.partition(".")[0] for m in plugins.load())}:
        return ControllerSource(module, "", spec) if spec else None
    mod = sys.modules.get(module)
    file = getattr(mod, "__file__", None)
    if not file:
        return ControllerSource(module, "", spec)
    if module == "__main__":
        return ControllerSource("", str(Path(file).resolve()), spec)
    depth = module.count(".") + (2 if Path(file).name == "__init__.py" else 1)
    return ControllerSource(module, str(Path(file).resolve().parents[depth - 1]), spec)


def _import_factory(spec: str) -> Factory:
    module_name, _, attr = spec.partition(":")
    if not module_name or not attr:
        raise UnknownController(f"controller {spec!r}: expected package.module:factory")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        cwd = os.getcwd()
        if exc.name != module_name.partition(".")[0] or cwd in sys.path:
            raise UnknownController(f"controller {spec!r}: cannot import {module_name!r}: {exc}") from None
        sys.path.append(cwd)  # as uvicorn does for `app:main`: a module in the current folder
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc2:
            raise UnknownController(f"controller {spec!r}: cannot import {module_name!r}: {exc2}") from None
    obj: object = module
    for part in attr.split("."):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise UnknownController(f"controller {spec!r}: {module_name} has no attribute {attr!r}") from None
    if not callable(obj):
        raise UnknownController(f"controller {spec!r}: {attr} is not callable")
    return obj  # a callable: its signature is the factory's contract


class SumoDriver:
    """SUMO's own driver models (Krauss car following, LC2013 lane changing) drive the ego: a human reference."""

    name = "sumo"
    requirements = Requirements(sensors=(), sumo_drives=True)

    def reset(self, seed: int | None = None) -> None:
        return None

    def act(self, sensors: TorcsSensors) -> Command:
        return Command(0.0, 0.0, {})


@register("sumo", "SUMO's own driver models drive the ego (reference human driver model)")
def _sumo(ctx: ControllerContext) -> Controller:
    return SumoDriver()


__all__ = ["ControllerContext", "ControllerError", "ControllerSource", "Factory", "PresetError", "SumoDriver", "UnknownController",
           "check_data_name", "check_new_name", "controller_names", "controller_source", "describe", "is_data_name",
           "make_controller", "register", "resolve", "restrict_imports"]
