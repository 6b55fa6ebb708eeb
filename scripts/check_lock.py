"""Check requirements-lock.txt against pyproject.toml, and optionally against the installed environment.

Usage: ``python scripts/check_lock.py [--lock FILE] [--pyproject FILE] [--installed]``. Exit status 1 with one
line per problem when

- a requirement of ``pyproject.toml`` (its dependencies, every extra, every dependency group and the build
  system's requires) has no exact ``==`` pin in the lock, or a pin outside the requirement's range, or a pin
  disagrees with ``scripts/lock-constraints.txt`` (the lock is stale: refresh it with
  ``bash scripts/lock.sh``);
- with ``--installed``: a distribution installed in this interpreter's environment is not pinned in the lock,
  or is pinned at another version (the environment did not come from the lock). A local version label
  (torch's ``+cpu``) is the same release as the pin without it.

The lock may pin one package several times under exclusive markers (a universal lock forks by Python
version); every pin of a package must satisfy each range that names it.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from collections import defaultdict
from importlib import metadata
from pathlib import Path

from packaging.requirements import InvalidRequirement, Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parent.parent
REFRESH = "bash scripts/lock.sh"


def read_lock(path: Path) -> dict[str, list[Requirement]]:
    """The lock's pins by canonical name; raises ValueError naming the line that is not an exact pin."""
    pins: dict[str, list[Requirement]] = defaultdict(list)
    for n, raw in enumerate(path.read_text().splitlines(), 1):
        line = raw.split("#", 1)[0].strip().rstrip("\\").strip()
        if not line:
            continue
        try:
            req = Requirement(line)
        except InvalidRequirement as exc:
            raise ValueError(f"{path}:{n}: not a requirement: {line!r} ({exc})") from None
        specs = list(req.specifier)
        if len(specs) != 1 or specs[0].operator != "==" or "*" in specs[0].version:
            raise ValueError(f"{path}:{n}: {line!r} is not an exact pin (NAME==VERSION)")
        pins[canonicalize_name(req.name)].append(req)
    return dict(pins)


def project_requirements(pyproject: Path) -> list[tuple[str, Requirement]]:
    """Every requirement the project states, each with where it is stated (``pyproject.toml, dependencies``,
    ``pyproject.toml, extra test``, ``..., group build``, ``..., build-system``)."""
    data = tomllib.loads(pyproject.read_text())
    project = data.get("project", {})
    out = [("dependencies", Requirement(r)) for r in project.get("dependencies", [])]
    for extra, reqs in project.get("optional-dependencies", {}).items():
        out += [(f"extra {extra}", Requirement(r)) for r in reqs]
    for group, reqs in data.get("dependency-groups", {}).items():
        out += [(f"group {group}", Requirement(r)) for r in reqs if isinstance(r, str)]
    out += [("build-system", Requirement(r)) for r in data.get("build-system", {}).get("requires", [])]
    return [(f"{pyproject.name}, {where}", req) for where, req in out]


def constraint_requirements(path: Path) -> list[tuple[str, Requirement]]:
    """The lock's own choices (``scripts/lock-constraints.txt``), each with its file name as where."""
    lines = (ln.split("#", 1)[0].strip() for ln in path.read_text().splitlines())
    return [(path.name, Requirement(ln)) for ln in lines if ln]


def _version(req: Requirement) -> Version:
    return Version(next(iter(req.specifier)).version)


def project_name(pyproject: Path) -> str:
    return canonicalize_name(tomllib.loads(pyproject.read_text())["project"]["name"])


def check_pyproject(pins: dict[str, list[Requirement]], pyproject: Path, lock: Path,
                    constraints: Path | None = None) -> list[str]:
    """Problems between the project's requirements (and the lock's constraints) and the lock's pins."""
    problems = []
    own = project_name(pyproject)
    reqs = project_requirements(pyproject) + (constraint_requirements(constraints) if constraints else [])
    for where, req in reqs:
        name = canonicalize_name(req.name)
        if name == own:
            continue  # an extra naming the project itself
        if name not in pins:
            problems.append(f"{req.name} ({where}: {req}) is not pinned in {lock.name}")
            continue
        for pin in pins[name]:
            if not req.specifier.contains(_version(pin), prereleases=True):
                problems.append(f"{lock.name} pins {pin} outside the range of {where}: {req}")
    return problems


def check_installed(pins: dict[str, list[Requirement]], lock: Path, project: str) -> list[str]:
    """Problems between the distributions installed in this environment and the lock's pins."""
    problems = []
    seen: set[str] = set()
    for dist in metadata.distributions():
        name = canonicalize_name(dist.metadata["Name"])
        if name in seen or name == project:
            continue
        seen.add(name)
        installed = Version(dist.version)
        applicable = [p for p in pins.get(name, []) if p.marker is None or p.marker.evaluate()]
        if not applicable:
            problems.append(f"{dist.metadata['Name']} {dist.version} is installed but not pinned in {lock.name}")
        elif all(_version(p) != Version(installed.public) for p in applicable):
            want = " or ".join(str(_version(p)) for p in applicable)
            problems.append(f"{dist.metadata['Name']} {dist.version} is installed, {lock.name} pins {want}")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lock", type=Path, default=ROOT / "requirements-lock.txt")
    parser.add_argument("--pyproject", type=Path, default=ROOT / "pyproject.toml")
    parser.add_argument("--constraints", type=Path, default=ROOT / "scripts" / "lock-constraints.txt")
    parser.add_argument("--installed", action="store_true",
                        help="also check the distributions installed in this interpreter's environment")
    args = parser.parse_args(argv)
    try:
        pins = read_lock(args.lock)
    except (OSError, ValueError) as exc:
        print(f"check_lock: {exc}", file=sys.stderr)
        return 1
    problems = check_pyproject(pins, args.pyproject, args.lock, args.constraints)
    if args.installed:
        problems += check_installed(pins, args.lock, project_name(args.pyproject))
    for p in problems:
        print(f"check_lock: {p}", file=sys.stderr)
    if problems:
        print(f"check_lock: {len(problems)} problem(s); refresh the lock with `{REFRESH}`, then install from it "
              "with `bash scripts/setup.sh`", file=sys.stderr)
        return 1
    n = sum(len(v) for v in pins.values())
    print(f"check_lock: {args.lock.name} ({n} pins) agrees with {args.pyproject.name} and {args.constraints.name}"
          + (" and with this environment" if args.installed else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
