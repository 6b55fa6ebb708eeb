"""The hooks through which packages above the world (``agents``, ``analysis``, yours) plug into it.

The world and its orchestration never import a controller, a trainer or a report. Instead, every installed
package may declare an entry point of the group ``cosim.plugins``::

    [project.entry-points."cosim.plugins"]
    my_pkg = "my_pkg.plugin:register"

Its callable runs once per process, the first time the world looks something up (a controller name, a
command, the report writer, the policy files), and registers what it provides:

- controllers and presets, with :func:`cosim.registry.register`;
- command-line subcommands, with :func:`add_command` (imported only when that command runs);
- the batch report writer, with :func:`set_report_writer`;
- the policy files a controller drives with, with :func:`set_policy_files`.

The project's own ``agents`` and ``analysis`` register this way (``agents.plugin``, ``analysis.plugin``).
"""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable
from dataclasses import dataclass
from importlib.metadata import entry_points
from pathlib import Path
from typing import Protocol

ENTRY_POINT_GROUP = "cosim.plugins"


class ReportWriter(Protocol):
    """Writes ``report.md`` (and its figures) for a results folder; returns the report's path."""

    def __call__(self, out_dir: str | Path) -> Path: ...


@dataclass(frozen=True, slots=True)
class Command:
    """A subcommand of ``cosim``: ``adder`` (``module:function``) adds its parser to the subparsers.

    The module is imported only when the command line names the command, so that a heavy import (torch for
    ``train``) stays out of every other command and out of a batch's workers.
    """

    name: str
    help: str
    adder: str

    def add(self, sub: argparse._SubParsersAction) -> None:
        module, _, attr = self.adder.partition(":")
        add: Callable[[argparse._SubParsersAction], None] = getattr(importlib.import_module(module), attr)
        add(sub)


@dataclass(frozen=True, slots=True)
class PolicyFiles:
    """Where policy files are: the default checkpoint, and the files that travel with a checkpoint."""

    default: Path
    companions: Callable[[Path], list[Path]]
    """The files besides the checkpoint a run reads (e.g. its numpy sidecar); missing ones are skipped."""


_COMMANDS: dict[str, Command] = {}
_STATE: dict[str, object] = {}
_LOADED: list[str] = []


def load() -> list[str]:
    """Run every ``cosim.plugins`` entry point once in this process; returns the modules they came from."""
    if _STATE.get("loaded") or _STATE.get("loading"):  # loading: a plugin's register() looked something up
        return list(_LOADED)
    _STATE["loading"] = True
    try:
        for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
            register: Callable[[], None] = ep.load()
            register()
            if ep.module not in _LOADED:
                _LOADED.append(ep.module)
        _STATE["loaded"] = True  # not when a plugin raised (a wrong preset file): the next lookup says so again
    finally:
        _STATE["loading"] = False
    return list(_LOADED)


def add_command(name: str, help: str, adder: str) -> None:
    """Register the subcommand ``cosim NAME`` (``adder``: ``module:function`` taking the subparsers)."""
    _COMMANDS[name] = Command(name, help, adder)


def commands() -> list[Command]:
    """The registered subcommands, in registration order."""
    load()
    return list(_COMMANDS.values())


def set_report_writer(writer: ReportWriter) -> None:
    """Register the function that writes a results folder's ``report.md``."""
    _STATE["report_writer"] = writer


def report_writer() -> ReportWriter | None:
    """The registered report writer; None when no plugin provides one (results are still written)."""
    load()
    writer = _STATE.get("report_writer")
    return writer if callable(writer) else None  # type: ignore[return-value]


def set_policy_files(files: PolicyFiles) -> None:
    """Register where the default policy is and which files travel with a checkpoint."""
    _STATE["policy_files"] = files


def policy_files() -> PolicyFiles | None:
    """The registered policy files; None when no plugin provides a policy."""
    load()
    files = _STATE.get("policy_files")
    return files if isinstance(files, PolicyFiles) else None


__all__ = ["ENTRY_POINT_GROUP", "Command", "PolicyFiles", "ReportWriter", "add_command", "commands", "load",
           "policy_files", "report_writer", "set_policy_files", "set_report_writer"]
