"""Scenario errors: one line naming the file, the field and the reason, also for pydantic's errors."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from pydantic import ValidationError
    from pydantic_core import ErrorDetails


class ScenarioError(ValueError):
    """A scenario (or suite) file is wrong: the message names the file, the field and the reason."""

    def __init__(self, file: str | Path, field: str, reason: str) -> None:
        self.file, self.field, self.reason = str(file), field, reason
        super().__init__(f"{file}: {field}: {reason}")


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
