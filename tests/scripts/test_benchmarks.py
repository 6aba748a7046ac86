"""Every benchmark in scripts/ runs, at a tiny size, and prints its figures (a smoke test:
no wall-clock time is asserted)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

SMOKE = {
    "bench_agents.py": ["--iters-cpu", "2", "--skip-paper", "--networks", "conv3d"],
    "bench_breakdown.py": ["--episodes", "1"],
    "bench_env.py": ["--episodes", "1", "--rounds", "1"],
    "bench_import.py": [
        "--episodes",
        "1",
        "--net",
        str(ROOT / "networks" / "real" / "de_bad_hersfeld_a4" / "de_bad_hersfeld_a4.net.xml"),
    ],
    "bench_render.py": ["--frames", "2"],
    "bench_safety.py": ["--episodes", "1", "--repeats", "1"],
    "bench_learner.py": ["--iters", "2", "--variants", "baseline"],
    "bench_observe.py": ["--reps", "2"],
    "bench_replay.py": ["--sizes", "100", "--repeats", "2"],
    "bench_shield.py": ["--episodes", "1", "--rounds", "1", "--calls", "1"],
    "bench_workers.py": ["--episodes", "2", "--workers", "1"],
    "soak.py": ["--episodes", "3", "--no-progress"],
}


def test_every_benchmark_has_a_smoke_run():
    # bench_learning.py and bench_networks.py have their own tests
    scripts = {p.name for p in (ROOT / "scripts").glob("bench_*.py")} | {"soak.py"}
    assert scripts - {"bench_learning.py", "bench_networks.py"} == set(SMOKE)


@pytest.mark.parametrize("script", sorted(SMOKE))
def test_benchmark_smoke_run_prints_figures(script):
    r = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / script), *SMOKE[script]],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    assert re.search(r"\d+\.\d", r.stdout), r.stdout  # some figure was printed
