"""Run one of scripts/ in a subprocess from the repository root, as a user would."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def run_script(name: str, *args, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python scripts/NAME ARGS...``; stdout and stderr captured as text."""
    return subprocess.run(
        [sys.executable, str(ROOT / "scripts" / name), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=ROOT,
    )
