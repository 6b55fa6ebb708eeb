"""The lock (requirements-lock.txt) agrees with pyproject.toml and with the venv the tests run in, and its
check (scripts/check_lock.py) fails when it does not."""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest
import tomli_w
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parent.parent
LOCK = ROOT / "requirements-lock.txt"
PYPROJECT = ROOT / "pyproject.toml"
CHECK = ROOT / "scripts" / "check_lock.py"


def check(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(CHECK), *map(str, args)], capture_output=True, text=True,
                          timeout=120, check=False)


def direct_names() -> set[str]:
    data = tomllib.loads(PYPROJECT.read_text())
    reqs = data["project"]["dependencies"] + [r for rs in data["project"]["optional-dependencies"].values()
                                              for r in rs]
    return {canonicalize_name(Requirement(r).name) for r in reqs}


def without_pin(name: str, tmp_path: Path) -> Path:
    """A copy of the lock without ``name``'s pin lines (and their ``# via`` comments)."""
    out, skip = [], False
    for line in LOCK.read_text().splitlines():
        if line and not line[0].isspace():
            skip = canonicalize_name(re.split(r"[=;\s\[]", line, maxsplit=1)[0]) == name
        if not skip:
            out.append(line)
    assert len(out) < len(LOCK.read_text().splitlines()), f"{name} is not in the lock"
    path = tmp_path / "requirements-lock.txt"
    path.write_text("\n".join(out) + "\n")
    return path


def test_lock_agrees_with_pyproject_and_this_venv() -> None:
    res = check("--installed")
    assert res.returncode == 0, res.stderr
    assert "agrees with pyproject.toml and lock-constraints.txt and with this environment" in res.stdout


@pytest.mark.parametrize("kind", ["direct", "transitive"])
def test_check_fails_when_a_pin_is_removed(kind: str, tmp_path: Path) -> None:
    installed = {canonicalize_name(d.metadata["Name"]) for d in metadata.distributions()}
    lock_names = [canonicalize_name(m[1]) for m in re.finditer(r"^([A-Za-z0-9_.\-]+)==", LOCK.read_text(), re.M)]
    if kind == "direct":
        name = "numpy"
    else:  # installed here only because a dependency needs it
        name = next(n for n in lock_names if n in installed and n not in direct_names() and n != "pip")
    res = check("--lock", without_pin(name, tmp_path), "--installed")
    assert res.returncode == 1
    assert re.search(rf"\b{re.escape(name)}\b.*not pinned", res.stderr, re.I), res.stderr
    if kind == "transitive":  # a dependency's dependency is seen only in the environment
        assert check("--lock", tmp_path / "requirements-lock.txt").returncode == 0


def requirement(name: str) -> str:
    """pyproject.toml's requirement of ``name`` (its dependencies)."""
    deps = tomllib.loads(PYPROJECT.read_text())["project"]["dependencies"]
    return next(r for r in deps if canonicalize_name(Requirement(r).name) == name)


def test_check_fails_when_pyproject_moves_past_the_lock(tmp_path: Path) -> None:
    data = tomllib.loads(PYPROJECT.read_text())
    deps = data["project"]["dependencies"]
    deps[deps.index(requirement("numpy"))] = "numpy>=99"
    deps.append("requests-toolbelt>=1")
    (tmp_path / "pyproject.toml").write_text(tomli_w.dumps(data))
    res = check("--pyproject", tmp_path / "pyproject.toml")
    assert res.returncode == 1
    assert "outside the range of pyproject.toml, dependencies: numpy>=99" in res.stderr, res.stderr
    assert "requests-toolbelt (pyproject.toml, dependencies: requests-toolbelt>=1) is not pinned" in res.stderr


def test_check_fails_when_the_lock_leaves_its_constraints(tmp_path: Path) -> None:
    (tmp_path / "lock-constraints.txt").write_text("torch==2.14.1  # another release\n")
    res = check("--constraints", tmp_path / "lock-constraints.txt")
    assert res.returncode == 1
    assert "pins torch==2.13.0 outside the range of lock-constraints.txt: torch==2.14.1" in res.stderr, res.stderr


def test_check_fails_on_a_version_other_than_the_pin(tmp_path: Path) -> None:
    assert not Requirement(requirement("pandas")).specifier.contains("2.0.0")
    lock = re.sub(r"^pandas==\S+", "pandas==2.0.0", LOCK.read_text(), count=1, flags=re.M)
    (tmp_path / "requirements-lock.txt").write_text(lock)
    res = check("--lock", tmp_path / "requirements-lock.txt", "--installed")
    assert res.returncode == 1
    assert f"pandas {metadata.version('pandas')} is installed, requirements-lock.txt pins 2.0.0" in res.stderr
    assert f"pins pandas==2.0.0 outside the range of pyproject.toml, dependencies: {requirement('pandas')}" \
        in res.stderr


def test_check_refuses_a_line_that_is_not_a_pin(tmp_path: Path) -> None:
    (tmp_path / "requirements-lock.txt").write_text(LOCK.read_text() + "scipy>=1\n")
    res = check("--lock", tmp_path / "requirements-lock.txt")
    assert res.returncode == 1
    assert "'scipy>=1' is not an exact pin" in res.stderr
