"""agents/ is the learning core: it imports nothing of the project outside agents/
besides symco_sumo.errors (no env, sim, training, commands, experiments)."""

from __future__ import annotations

import ast
from pathlib import Path

import symco_sumo.agents

AGENTS = Path(symco_sumo.agents.__file__).parent


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
        elif isinstance(node, ast.ImportFrom) and node.level > 0:
            names.add("." * node.level + (node.module or ""))
    return names


def test_agents_import_nothing_outside_agents():
    files = sorted(AGENTS.glob("*.py"))
    assert len(files) >= 4
    for path in files:
        for name in _imports(path):
            assert not name.startswith("."), f"{path.name}: relative import {name}"
            if name == "symco_sumo" or name.startswith("symco_sumo."):
                ok = name.startswith("symco_sumo.agents") or name == "symco_sumo.errors"
                assert ok, f"{path.name} imports {name}"
