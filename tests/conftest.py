"""Shared fixtures. libsumo allows one simulation per process: tests that open one close
it (fixtures below) so the next test can start its own."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NETS = {
    name: ROOT / "networks" / name / f"{name}.net.xml"
    for name in ("merge_paper", "merge_2lane", "merge_curve")
}


@pytest.fixture
def make_env():
    """Factory of MergeParallelEnv that closes every env it made."""
    from symco_sumo.environment import MergeParallelEnv

    made = []

    def factory(**options):
        options.setdefault("observation", "kinematics")
        env = MergeParallelEnv(**options)
        made.append(env)
        return env

    yield factory
    for env in made:
        env.close()


def squash(markdown: str) -> str:
    """A Markdown table with its column padding squashed (``| a   | b |`` -> ``| a | b |``),
    so tests can look for rows as they read."""
    return re.sub(r" *\| *", " | ", markdown)


def run_symco(*args, cwd=None, env: dict | None = None):
    """``symco ARGS`` in this process, as a ``subprocess.CompletedProcess`` (returncode,
    stdout, stderr): the same ``main`` as the console script without a fresh interpreter's
    seconds of imports. An exception that escapes ``main`` fails the test with its
    traceback (a subprocess would have printed it). Tests of signals, kills and the
    installed script itself keep real subprocesses."""
    import contextlib
    import io
    import os
    import subprocess
    import warnings

    from symco_sumo.commands import main

    out, err = io.StringIO(), io.StringIO()
    saved_env = {k: os.environ.get(k) for k in (env or {})}
    with contextlib.ExitStack() as stack:
        stack.enter_context(warnings.catch_warnings())  # main() replaces showwarning
        stack.enter_context(contextlib.redirect_stdout(out))
        stack.enter_context(contextlib.redirect_stderr(err))
        if cwd is not None:
            stack.enter_context(contextlib.chdir(cwd))
        os.environ.update({k: str(v) for k, v in (env or {}).items()})
        if env and "TMPDIR" in env:  # tempfile caches its directory: point it there too
            stack.enter_context(_tempdir(str(env["TMPDIR"])))
        try:
            status = main([str(a) for a in args])
        except SystemExit as exc:  # argparse: --help and usage errors
            status = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        finally:
            for k, v in saved_env.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
    return subprocess.CompletedProcess(list(args), status, out.getvalue(), err.getvalue())


def _tempdir(path: str):
    import contextlib
    import tempfile

    @contextlib.contextmanager
    def use():
        old, tempfile.tempdir = tempfile.tempdir, path
        try:
            yield
        finally:
            tempfile.tempdir = old

    return use()
