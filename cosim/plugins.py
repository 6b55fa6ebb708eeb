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
from dataclasses import dataclass, field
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


@dataclass(slots=True)
class _Hooks:
    """What the plugins registered in this process."""

    commands: dict[str, Command] = field(default_factory=dict)
    report_writer: ReportWriter | None = None
    policy_files: PolicyFiles | None = None
    loaded: list[str] = field(default_factory=list)
    """The modules of the entry points run so far."""
    done: bool = False
    busy: bool = False


_HOOKS = _Hooks()


def load() -> list[str]:
    """Run every ``cosim.plugins`` entry point once in this process; returns the modules they came from."""
    h = _HOOKS
    if h.done or h.busy:  # busy: a plugin's register() looked something up
        return list(h.loaded)
    h.busy = True
    try:
        for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
            register: Callable[[], None] = ep.load()
            register()
            if ep.module not in h.loaded:
                h.loaded.append(ep.module)
        h.done = True  # not when a plugin raised (a wrong preset file): the next lookup says so again
    finally:
        h.busy = False
    return list(h.loaded)


def add_command(name: str, help: str, adder: str) -> None:
    """Register the subcommand ``cosim NAME`` (``adder``: ``module:function`` taking the subparsers)."""
    _HOOKS.commands[name] = Command(name, help, adder)


def commands() -> list[Command]:
    """The registered subcommands, in registration order."""
    load()
    return list(_HOOKS.commands.values())


def set_report_writer(writer: ReportWriter) -> None:
    """Register the function that writes a results folder's ``report.md``."""
    _HOOKS.report_writer = writer


def report_writer() -> ReportWriter | None:
    """The registered report writer; None when no plugin provides one (results are still written)."""
    load()
    return _HOOKS.report_writer


def set_policy_files(files: PolicyFiles) -> None:
    """Register where the default policy is and which files travel with a checkpoint."""
    _HOOKS.policy_files = files


def policy_files() -> PolicyFiles | None:
    """The registered policy files; None when no plugin provides a policy."""
    load()
    return _HOOKS.policy_files


__all__ = ["ENTRY_POINT_GROUP", "Command", "PolicyFiles", "ReportWriter", "add_command", "commands", "load",
           "policy_files", "report_writer", "set_policy_files", "set_report_writer"]
