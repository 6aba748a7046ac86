"""Shared fixtures. libsumo allows one simulation per process: tests that open one close
it (fixtures below) so the next test can start its own."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NETS = {name: ROOT / "networks" / name / f"{name}.net.xml" for name in ("merge_paper", "merge_2lane", "merge_curve")}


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
