"""The layers: ``cosim`` (the world and its orchestration) never imports ``agents`` or ``analysis``, at any
depth, under TYPE_CHECKING included; ``agents`` uses only public names of ``cosim``; what the upper layers
provide reaches the world through the ``cosim.plugins`` entry points, a third-party package's included."""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
UPPER = ("agents", "analysis")
IMPORTERS = {"import_module", "__import__", "run_module", "find_spec"}


def _modules(pkg: str) -> list[Path]:
    return sorted(p for p in (ROOT / pkg).rglob("*.py*") if p.suffix in (".py", ".pyi"))


def _imported(tree: ast.AST) -> list[tuple[int, str]]:
    """(line, module) of every import in ``tree``: statements at any depth, and importlib calls on a literal."""
    out: list[tuple[int, str]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            out += [(node.lineno, f"{node.module}.{a.name}") for a in node.names]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else ""
            if name in IMPORTERS:
                out.append((node.lineno, node.args[0].value))
    return out


def _upper_imports(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    return [f"{path.relative_to(ROOT)}:{line}: {mod}" for line, mod in _imported(tree)
            if mod.partition(".")[0] in UPPER]


def test_the_world_never_imports_the_layers_above() -> None:
    found = [hit for p in _modules("cosim") for hit in _upper_imports(p)]
    assert not found, "cosim imports agents/analysis:\n" + "\n".join(found)


def test_the_check_sees_every_kind_of_import(tmp_path: Path) -> None:
    """The scan itself: a deferred import, a TYPE_CHECKING import and an importlib call are all found."""
    p = tmp_path / "m.py"
    p.write_text(textwrap.dedent("""
        from typing import TYPE_CHECKING
        if TYPE_CHECKING:
            from agents.base import Command
        def f():
            import analysis.report
            return importlib.import_module("agents.controllers")
        import cosim.world
    """))
    mods = [m for _, m in _imported(ast.parse(p.read_text()))]
    assert [m for m in mods if m.partition(".")[0] in UPPER] == ["agents.base.Command", "analysis.report",
                                                                 "agents.controllers"]


def test_agents_uses_only_public_names_of_cosim() -> None:
    found = []
    for p in _modules("agents"):
        tree = ast.parse(p.read_text(encoding="utf-8"))
        for line, mod in _imported(tree):
            parts = mod.split(".")
            if parts[0] == "cosim" and any(s.startswith("_") and s != "__version__" for s in parts[1:]):
                found.append(f"{p.relative_to(ROOT)}:{line}: {mod}")
        for node in ast.walk(tree):  # cosim._x, cosim.mod._x
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
                base = node.value
                while isinstance(base, ast.Attribute):
                    base = base.value
                if isinstance(base, ast.Name) and base.id == "cosim":
                    found.append(f"{p.relative_to(ROOT)}:{node.lineno}: cosim...{node.attr}")
    assert not found, "agents uses private names of cosim:\n" + "\n".join(found)


def _python(code: str, env: dict[str, str] | None = None) -> dict[str, object]:
    res = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                         timeout=300, check=False, env=env, cwd=ROOT.parent)
    assert res.returncode == 0, res.stderr
    out: dict[str, object] = json.loads(res.stdout.strip().splitlines()[-1])
    return out


def test_importing_every_world_module_imports_nothing_above() -> None:
    """At run time too: every module of cosim imported (no plugin looked up) leaves agents and analysis out.
    (``cosim.batch.preload`` is the one that loads the plugins, for the batch's workers.)"""
    got = _python("""
        import json, pkgutil, importlib, sys, cosim
        names = [m.name for m in pkgutil.walk_packages(cosim.__path__, "cosim.")
                 if m.name not in ("cosim.__main__", "cosim.batch.preload")]
        for name in names:
            importlib.import_module(name)
        print(json.dumps({"n": len(names), "upper": sorted(m for m in sys.modules
                                                           if m.partition(".")[0] in ("agents", "analysis"))}))
    """)
    assert got["upper"] == [] and int(str(got["n"])) > 30


def test_the_built_ins_arrive_through_the_plugin_entry_points() -> None:
    got = _python("""
        import json, sys
        from cosim import plugins, registry
        before = sorted(m for m in sys.modules if m.partition(".")[0] in ("agents", "analysis"))
        names = registry.controller_names()
        files = plugins.policy_files()
        print(json.dumps({"before": before, "names": names, "loaded": plugins.load(),
                          "commands": [c.name for c in plugins.commands()],
                          "report": plugins.report_writer() is not None,
                          "policy": files.default.name if files else None,
                          "torch": "torch" in sys.modules}))
    """)
    assert got["before"] == []
    assert {"fusion", "ddpg", "fusion_safe", "idm_stanley", "sumo"} <= set(got["names"])  # type: ignore[arg-type]
    assert got["loaded"] == ["agents.plugin", "analysis.plugin"]
    assert got["commands"] == ["train", "export-policy", "tune"]
    assert got["report"] is True and got["policy"] == "ddpg_oval.pt"
    assert got["torch"] is False  # the plugin's commands are not imported until named


@pytest.fixture
def third_party(tmp_path: Path) -> dict[str, str]:
    """An installed package of a user's, as pip would lay it out: a module and a dist-info with its entry point."""
    (tmp_path / "my_plugin.py").write_text(textwrap.dedent("""
        from cosim import plugins
        from cosim.control import NOTHING_EXTRA, Command
        from cosim.registry import register

        class Coast:
            name = "coast"
            requirements = NOTHING_EXTRA
            def reset(self, seed=None): pass
            def act(self, sensors): return Command(0.0, 0.0, {})

        def add_hello(sub):
            p = sub.add_parser("hello", help="say hello")
            p.set_defaults(func=lambda args: print("hello from a plugin") or 0)

        def register_all():
            register("coast", "no steering, no throttle")(lambda ctx: Coast())
            plugins.add_command("hello", "say hello", "my_plugin:add_hello")
    """))
    dist = tmp_path / "my_plugin-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: my-plugin\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text("[cosim.plugins]\nmine = my_plugin:register_all\n")
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}


def test_a_third_party_plugin_registers_a_controller_and_a_command(third_party: dict[str, str]) -> None:
    got = _python("""
        import json
        from cosim import plugins, registry
        print(json.dumps({"names": registry.controller_names(), "loaded": plugins.load(),
                          "source": registry.controller_source("coast")}))
    """, env=third_party)
    assert "coast" in got["names"] and "fusion" in got["names"]  # type: ignore[operator]
    assert "my_plugin" in got["loaded"]  # type: ignore[operator]
    assert got["source"] is None  # every process loads the plugins: nothing to ship to a worker
    res = subprocess.run([sys.executable, "-m", "cosim", "hello"], capture_output=True, text=True, timeout=300,
                         check=False, env=third_party, cwd=ROOT.parent)
    assert res.returncode == 0 and res.stdout.strip() == "hello from a plugin", res.stderr


def test_the_architecture_page_lists_every_module() -> None:
    """docs/architecture.md has one line per module (``- `path`: role``), and no line for a module that is gone."""
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"^- `((?:cosim|agents|analysis)/[\w/]+\.py)`: \S", text, re.M))
    modules = {str(p.relative_to(ROOT)) for pkg in ("cosim", "agents", "analysis") for p in (ROOT / pkg).rglob("*.py")}
    assert not modules - listed, f"modules missing from docs/architecture.md: {sorted(modules - listed)}"
    assert not listed - modules, f"docs/architecture.md lists modules that do not exist: {sorted(listed - modules)}"
