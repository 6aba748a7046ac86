"""The shipped generalist (`models/generalist_shield_v3.pt`) from a clean tree: its
card, and `symco evaluate` on a generated 1-lane road it never saw."""

from pathlib import Path

import pandas as pd

from tests.conftest import run_symco

ROOT = Path(__file__).resolve().parents[1]
V3 = ROOT / "models" / "generalist_shield_v3.pt"


def evaluate(model, out, generated):
    return run_symco(
        "evaluate",
        "--checkpoint",
        model,
        "--networks",
        "gen:14",
        "--generated-dir",
        generated,
        "--episodes",
        2,
        "--out",
        out,
        cwd=ROOT,
    )


def test_the_card_says_how_it_was_made():
    card = (ROOT / "models" / "generalist_shield_v3.md").read_text(encoding="utf-8")
    for needle in (
        "commit: `05b3625`",
        "seed 2",
        "--networks merge_paper",
        "selection4_protocol.md",
        "## Test per network",
        "gen_14",
        "## Validation history",
    ):
        assert needle in card, needle
    assert V3.stat().st_size < 5e6


def test_v3_merges_on_a_1_lane_test_road_it_never_saw(tmp_path):
    """gen_14 (1 main lane, 120 km/h) is held out of v3's training and selection. Two
    episodes, the shield on as trained. (Measured before placement counted from the merge
    point, v2 merged 4 of 200 there; with today's placement it merges too: the card's
    re-measured tables.)"""
    r = evaluate(V3, tmp_path / "v3", tmp_path / "generated")
    assert r.returncode == 0, r.stderr
    episodes = pd.read_csv(tmp_path / "v3" / "episodes.csv")
    assert len(episodes) == 2 and not episodes["crashed"].any()
    assert episodes["merged"].all()
