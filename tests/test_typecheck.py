"""The package type-checks: ``mypy symco_sumo`` with pyproject.toml's ``[tool.mypy]`` reports
no error. Skipped where mypy is not installed (it is in the ``test`` extra)."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_mypy_finds_no_error_in_the_package():
    api = pytest.importorskip("mypy.api")
    # the default cache folder (.mypy_cache, git-ignored): a rerun checks only what changed
    stdout, stderr, status = api.run(
        [
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(ROOT / ".mypy_cache"),
            "--no-error-summary",
            "--show-error-codes",
            str(ROOT / "symco_sumo"),
        ]
    )
    errors = [line for line in stdout.splitlines() if ": error:" in line]
    assert status == 0 and not errors, "\n".join(errors) or stdout + stderr
