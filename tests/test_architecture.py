"""docs/architecture.md's import rules: SUMO only in sim/, pure kernels free of sim/ and
SUMO, and command modules that do not import one another."""

from __future__ import annotations

import ast
from pathlib import Path

import symco_sumo

PKG = Path(symco_sumo.__file__).parent
SUMO = ("libsumo", "traci", "sumolib")
PURE = ("observe", "reward.py", "metrics.py", "v2v.py", "shield.py", "snapshot.py")


def _imports(path: Path) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def _files(*parts: str) -> list[Path]:
    out: list[Path] = []
    for part in parts:
        p = PKG / part
        out += sorted(p.rglob("*.py")) if p.is_dir() else [p]
    return out


def test_only_sim_imports_sumo():
    """At any depth: a function-level import counts as much as a top-level one."""
    for path in sorted(PKG.rglob("*.py")):
        if path.is_relative_to(PKG / "sim"):
            continue
        bad = [n for n in _imports(path) if n.split(".")[0] in SUMO]
        assert not bad, f"{path.relative_to(PKG)} imports {bad}"


def test_pure_kernels_import_neither_sim_nor_sumo():
    for path in _files(*PURE):
        for name in _imports(path):
            # the meta-actions' names are sim/control.py's (which imports no SUMO at import time)
            ok = not name.startswith("symco_sumo.sim") or name == "symco_sumo.sim.control"
            assert ok, f"{path.relative_to(PKG)} imports {name}"
            assert name.split(".")[0] not in SUMO, f"{path.relative_to(PKG)} imports {name}"


def test_commands_do_not_import_each_other():
    for path in _files("commands"):
        for name in _imports(path):
            if name.startswith("symco_sumo.commands."):
                assert name == "symco_sumo.commands.common", f"{path.name} imports {name}"
