"""Moved to :mod:`cosim.control` (the controller contract lives with the world); this path re-exports it for
one release and warns."""

import warnings

from cosim.control import DEFAULT_REQUIREMENTS, NOTHING_EXTRA, Command, Controller, Requirements

warnings.warn("agents.base moved to cosim.control; import from there", DeprecationWarning, stacklevel=2)

__all__ = ["DEFAULT_REQUIREMENTS", "NOTHING_EXTRA", "Command", "Controller", "Requirements"]
