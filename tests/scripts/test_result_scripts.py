"""The result and probe scripts run at a tiny size and write what they measure (smoke tests)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]


def _run(*args):
    return subprocess.run(
        [sys.executable, *map(str, args)], capture_output=True, text=True, cwd=ROOT, timeout=600
    )


def test_real_roads_writes_a_row_per_network_and_mode(tmp_path):
    out = tmp_path / "real_roads"
    r = _run(
        ROOT / "scripts" / "real_roads.py", "--episodes", 1, "--out", out,
        "de_bad_hersfeld_a4", "au_fremantle_stirling_hwy",
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(tmp_path / "real_roads.csv")
    assert df["status"].tolist() == ["as it comes", "as it comes", "refused"]
    assert df["traffic_mode"].fillna("").tolist() == ["platoon", "flow", ""]
    assert (out / "de_bad_hersfeld_a4_flow.md").is_file()
    assert "| de_bad_hersfeld_a4" in (tmp_path / "real_roads.md").read_text()


def test_demand_premise_writes_its_grid(tmp_path):
    r = _run(
        ROOT / "scripts" / "demand_premise.py", "--episodes", 1, "--networks", "merge_paper",
        "--out", tmp_path,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(tmp_path / "premise.csv")
    assert len(df) == 9 and set(df["av_share"]) == {0.0, 0.2, 0.5}


def test_the_render_sigterm_probe_counts_its_signals():
    r = _run(ROOT / "scripts" / "probe_render_sigterm.py", "--runs", 1)
    assert r.returncode == 0, r.stderr
    assert "signals sent: " in r.stdout and "not stopping the render: " in r.stdout


def test_h2_av_mission_judges_from_the_committed_episodes(tmp_path):
    import shutil

    src = ROOT / "docs" / "results" / "av_mission"
    for name in ("h2_episodes.csv", "h2_runs.csv", "h2_results.md"):
        shutil.copy(src / name, tmp_path / name)
    r = _run(ROOT / "scripts" / "h2_av_mission.py", "--out", tmp_path)
    assert r.returncode == 0, r.stderr
    verdicts = (tmp_path / "h2_verdicts.md").read_text()
    assert "| low " in verdicts and "holds" in verdicts
    table = pd.read_csv(tmp_path / "h2_results.csv")
    assert set(table.setting) >= {"E", "C", "SC"} and set(table.randomness) == {
        "low",
        "medium",
        "high",
    }
    assert (table.episodes == 200).all()
    # the committed tables are what the script makes of the committed episodes
    assert verdicts == (src / "h2_verdicts.md").read_text()


def test_transfer_verdict_judges_each_cell_against_the_formation(tmp_path):
    import shutil

    shutil.copy(
        ROOT / "docs" / "results" / "transfer" / "test" / "cells.csv", tmp_path / "cells.csv"
    )
    r = _run(
        ROOT / "scripts" / "transfer_verdict.py", "generalist_shield_v3", "--results", tmp_path
    )
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(tmp_path / "verdict.csv")
    assert len(df) == 6  # three roads x two densities
    counted = df[df["needs cooperation"] == "yes"]
    assert set(counted["generalist_shield_v3 meets the targets"]) <= {"yes", "no"}
    assert (
        df[df["needs cooperation"] == "no"]["generalist_shield_v3 meets the targets"]
        == "(not counted)"
    ).all()
    r = _run(ROOT / "scripts" / "transfer_verdict.py", "nosuch", "--results", tmp_path)
    assert r.returncode == 2 and "no rows" in r.stderr
