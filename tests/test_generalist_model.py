"""The shipped generalist (`models/generalist_shield_v3.pt`) from a clean tree: its
card, and `symco evaluate` on a generated 1-lane road it never saw, against v2 there."""

from pathlib import Path

import pandas as pd

from tests.conftest import run_symco

ROOT = Path(__file__).resolve().parents[1]
V3, V2 = (
    ROOT / "models" / "generalist_shield_v3.pt",
    ROOT / "models" / "archive" / "generalist_shield_v2.pt",
)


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


def test_v3_merges_on_the_1_lane_test_road_where_v2_fails(tmp_path):
    """gen_14 (1 main lane, 120 km/h) is held out of v3's training and selection; on the test's
    seeds v3 merged 200 of 200 there and v2 4 of 200 (docs/journal/generalization.md). Two episodes each,
    the shield on as trained."""
    merged = {}
    for name, model in (("v3", V3), ("v2", V2)):
        r = evaluate(model, tmp_path / name, tmp_path / "generated")
        assert r.returncode == 0, r.stderr
        episodes = pd.read_csv(tmp_path / name / "episodes.csv")
        assert len(episodes) == 2 and not episodes["crashed"].any()
        merged[name] = int(episodes["merged"].sum())
    assert merged == {"v3": 2, "v2": 0}
