"""Moved to :mod:`cosim.registry` (the registry lives with the world; the built-ins register through
:mod:`agents.plugin`); this path re-exports it for one release and warns."""

import warnings

from cosim.registry import (
    ENTRY_POINT_GROUP,
    ControllerContext,
    ControllerSource,
    Factory,
    PresetError,
    SumoDriver,
    UnknownController,
    controller_names,
    controller_source,
    describe,
    make_controller,
    register,
    resolve,
)

warnings.warn("agents.registry moved to cosim.registry; import from there", DeprecationWarning, stacklevel=2)

__all__ = ["ENTRY_POINT_GROUP", "ControllerContext", "ControllerSource", "Factory", "PresetError", "SumoDriver",
           "UnknownController", "controller_names", "controller_source", "describe", "make_controller", "register",
           "resolve"]
