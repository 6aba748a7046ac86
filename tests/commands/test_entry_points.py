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
    assert r.returncode == 2 and "Traceback" not in r.stderr
    # one line: the command, the problem, where the help is (not argparse's usage block)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("symco select: error: "), lines
    assert lines[0].endswith("(see `symco select --help`)")


@pytest.mark.parametrize("command", ["select", "ensemble", "export"])
def test_the_result_commands_have_help_pages(command):
    r = run_symco(command, "--help")
    assert r.returncode == 0, r.stderr
    assert f"usage: symco {command}" in r.stdout and "%%" not in r.stdout


def test_an_interrupt_python_could_not_raise_is_delivered_again():
    """A SIGTERM handled inside a weakref callback would be printed and dropped ("Exception
    ignored in ...") and the command go on: the CLI's unraisable hook delivers it to the
    main thread again, silently; other unraisable errors go to the previous hook."""
    import signal
    import time
    import types

    from symco_sumo.commands import _sigterm_as_interrupt, _unraisable

    seen = []
    hook = _unraisable(seen.append)
    # as in main(): SIGTERM raises KeyboardInterrupt (and SIGINT ignored, as in a job a shell
    # started in the background: the interrupt must still arrive)
    old_term = signal.signal(signal.SIGTERM, _sigterm_as_interrupt)
    old_int = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        # the hook itself returns (a KeyboardInterrupt raised inside it would be dropped
        # too); the interrupt arrives at the main thread a moment later
        hook(types.SimpleNamespace(exc_type=KeyboardInterrupt))
        with pytest.raises(KeyboardInterrupt):
            time.sleep(5)
    finally:
        signal.signal(signal.SIGTERM, old_term)
        signal.signal(signal.SIGINT, old_int)
    other = types.SimpleNamespace(exc_type=ValueError)
    hook(other)
    assert seen == [other]
