"""The built wheel installs into a clean venv and works there without any file of the checkout.

The wheel is built from the checkout (``pip wheel``, the build tools of this venv), installed with
``--no-deps`` into a new venv, which sees this venv's installed dependencies through a ``.pth`` line (a path
only: the ``.pth`` files there, this checkout's editable install among them, are not run). An audit hook in
the new venv's ``sitecustomize`` logs every file and folder that Python opens, lists or executes, in that
process and in every Python process it starts (the batch workers, netconvert's caller). The checks: the
commands work, the bundled scenarios, tracks, presets and policies come from the installed package, built
nets go to ``COSIM_CACHE_DIR``, and no logged path lies in the checkout outside ``.venv``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

import cosim

ROOT = Path(__file__).resolve().parent.parent
SITECUSTOMIZE = '''
import os, sys

_log = os.environ.get("COSIM_AUDIT_LOG")
if _log:
    _fh = open(_log, "a", buffering=1)
    _events = {"open", "os.listdir", "os.scandir", "os.exec", "os.posix_spawn", "subprocess.Popen", "glob.glob"}

    def _hook(event, args):
        if event in _events and args:
            first = args[0]
            if isinstance(first, (list, tuple)):  # an executable and its arguments
                first = " ".join(map(str, first))
            if isinstance(first, (str, bytes, os.PathLike)):
                _fh.write(f"{event}\\t{os.fsdecode(first)}\\n")

    sys.addaudithook(_hook)
'''


def build_wheel(out: Path, env: dict[str, str] | None = None) -> Path:
    """The wheel, built from a copy of the checkout's sources (no build folder of an earlier build in it)."""
    src = out.parent / "src"
    skip = shutil.ignore_patterns("build", "*.egg-info", "__pycache__", "*.so", ".generated")
    for name in ("cosim", "agents", "analysis", "sumo_scenarios"):
        shutil.copytree(ROOT / name, src / name, ignore=skip)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    res = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                          "-w", str(out), str(src)], capture_output=True, text=True, timeout=600, check=False,
                         env=env)
    assert res.returncode == 0, res.stderr[-3000:]
    (wheel,) = out.glob("sumo_fusion_cosim-*.whl")
    return wheel


def clean_venv(path: Path, wheel: Path) -> Path:
    """A new venv with the wheel installed (no deps); this venv's dependencies visible by a path line."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(path)], check=True, timeout=120)
    py = path / "bin" / "python"
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                               capture_output=True, text=True, check=True).stdout.strip())
    (site / "_deps.pth").write_text(sysconfig.get_path("purelib") + "\n")
    (site / "sitecustomize.py").write_text(SITECUSTOMIZE)
    res = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "-q", "--no-deps",
                          "--no-index", str(wheel)], capture_output=True, text=True, timeout=300, check=False)
    assert res.returncode == 0, res.stderr[-3000:]
    return py


def run(py: Path, args: list[str], cwd: Path, log: Path) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV", "COSIM_"))}
    env.update(COSIM_AUDIT_LOG=str(log), COSIM_CACHE_DIR=str(cwd / "cache"),
               PATH=f"{py.parent}{os.pathsep}{env.get('PATH', '')}")
    exe = [str(py.parent / args[0]), *args[1:]] if args[0] == "cosim" else [str(py), *args]
    return subprocess.run(exe, cwd=cwd, env=env, capture_output=True, text=True, timeout=600, check=False)


def checkout_paths(log: Path) -> list[str]:
    """Logged paths inside the checkout but outside its .venv (the dependencies)."""
    inside = []
    for line in log.read_text().splitlines():
        event, _, path = line.partition("\t")
        for word in path.split():
            p = Path(word)
            if p.is_absolute() and p.resolve().is_relative_to(ROOT) \
                    and not p.resolve().is_relative_to(ROOT / ".venv"):
                inside.append(f"{event} {word}")
    return inside


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    tmp = tmp_path_factory.mktemp("wheel")
    wheel = build_wheel(tmp / "dist")
    return clean_venv(tmp / "venv", wheel), wheel


def test_wheel_holds_the_data_and_the_extensions(installed: tuple[Path, Path]) -> None:
    names = zipfile.ZipFile(installed[1]).namelist()
    for want in ("sumo_scenarios/scenarios/paper_a_empty_curve.toml", "sumo_scenarios/suites/paper.toml",
                 "sumo_scenarios/tracks/oval/oval.edg.xml", "sumo_scenarios/user_nets/tight_corners.net.xml",
                 "sumo_scenarios/scenarios/unseen_tracks/unseen_00.toml", "agents/policies/ddpg_oval.npz",
                 "agents/presets/fusion_safe_tuned.toml", "cosim/__main__.py"):
        assert want in names, want
    assert any(n.startswith("cosim/_step.") and n.endswith(".so") for n in names)
    assert any(n.startswith("cosim/_rays.") and n.endswith(".so") for n in names)
    assert not any("/build/" in n or n.endswith(".sha256") for n in names)  # no built nets of the checkout


def test_installed_wheel_runs_without_the_checkout(installed: tuple[Path, Path], tmp_path: Path) -> None:
    py, _ = installed
    log = tmp_path / "audit.log"
    version = run(py, ["cosim", "--version"], tmp_path, log)
    assert version.returncode == 0, version.stderr
    assert version.stdout.startswith(f"cosim {cosim.__version__} (libsumo ")
    helped = run(py, ["-m", "cosim", "--help"], tmp_path, log)
    assert helped.returncode == 0, helped.stderr
    assert helped.stdout.startswith("usage: cosim ") and "batch" in helped.stdout
    where = run(py, ["-c", "import cosim, cosim._step, cosim._rays, sumo_scenarios, agents.controllers as c;"
                           "print(cosim.__file__, sumo_scenarios.ROOT, c.POLICY_DIR)"], tmp_path, log)
    assert where.returncode == 0, where.stderr
    assert all(Path(p).is_relative_to(py.parent.parent) for p in where.stdout.split())
    listed = run(py, ["cosim", "scenarios"], tmp_path, log)
    assert listed.returncode == 0 and "paper_c_close_opponent" in listed.stdout, listed.stderr
    out = tmp_path / "out"
    ran = run(py, ["cosim", "run", "paper_c_close_opponent", "--controller", "fusion", "--duration", "3",
                   "--out", str(out)], tmp_path, log)
    assert ran.returncode == 0, ran.stderr
    assert {p.name for p in out.iterdir()} >= {"summary.parquet", "trace.parquet"}
    assert list((tmp_path / "cache" / "tracks").glob("*/*.net.xml"))  # built in the cache, not the package
    assert not list((py.parent.parent / "lib").rglob("sumo_scenarios/tracks/*/build"))
    assert checkout_paths(log) == []
    assert any("/sumo_scenarios/scenarios/paper_c_close_opponent.toml" in ln for ln in log.read_text().splitlines())


def test_wheel_builds_without_a_compiler_and_uses_the_python_versions(tmp_path: Path) -> None:
    env = dict(os.environ, CC="false", CXX="false", LDSHARED="false")
    wheel = build_wheel(tmp_path / "dist", env)
    names = zipfile.ZipFile(wheel).namelist()
    assert not any(n.endswith(".so") for n in names)
    py = clean_venv(tmp_path / "venv", wheel)
    log = tmp_path / "audit.log"
    probe = run(py, ["-c", "import importlib.util as u, cosim.dynamics as d;"
                           "print(u.find_spec('cosim._step'), u.find_spec('cosim._rays'), d._step)"], tmp_path, log)
    assert probe.returncode == 0, probe.stderr
    assert probe.stdout.split() == ["None", "None", "None"]
    ran = run(py, ["cosim", "run", "paper_a_empty_curve", "--duration", "2", "--out", str(tmp_path / "o")],
              tmp_path, log)
    assert ran.returncode == 0, ran.stderr
    assert checkout_paths(log) == []
