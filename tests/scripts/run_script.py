"""Run one of scripts/ in a subprocess from the repository root, as a user would, or load it
as a module to call its functions."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path
from types import ModuleType

from tests.conftest import ROOT


def run_script(name: str, *args, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python scripts/NAME ARGS...``; stdout and stderr captured as text."""
    return subprocess.run(
        [sys.executable, str(ROOT / "scripts" / name), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=ROOT,
    )


def load_script(name: str) -> ModuleType:
    """``scripts/NAME`` imported as a module (its ``main`` is not run)."""
    spec = importlib.util.spec_from_file_location(Path(name).stem, ROOT / "scripts" / name)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
