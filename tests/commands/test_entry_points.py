"""How `symco` is started: `symco --version`, `python -m symco_sumo` and the help of the
result-producing subcommands."""

import subprocess
import sys
from importlib.metadata import version
from pathlib import Path

import pytest

from tests.conftest import run_symco

ROOT = Path(__file__).resolve().parents[2]


def test_version_names_the_distribution():
    r = run_symco("--version")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == f"symco-sumo {version('symco-sumo')}"


def test_python_dash_m_symco_sumo_is_symco():
    r = subprocess.run(
        [sys.executable, "-m", "symco_sumo", "--version"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == f"symco-sumo {version('symco-sumo')}"
    r = subprocess.run(
        [sys.executable, "-m", "symco_sumo", "select", "--bogus"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )
    assert r.returncode == 2 and "usage: symco select" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("command", ["select", "ensemble", "export"])
def test_the_result_commands_have_help_pages(command):
    r = run_symco(command, "--help")
    assert r.returncode == 0, r.stderr
    assert f"usage: symco {command}" in r.stdout and "%%" not in r.stdout
