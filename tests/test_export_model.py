"""`symco export` (symco_sumo.cards): a run's network shipped with its card, and how a
card names a warm start's weights file, the deployed network and an ensemble's members."""

from pathlib import Path

import pandas as pd
import pytest

from symco_sumo import cards
from tests.conftest import run_symco
from tests.markdown_rows import md_tables

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """A 2-episode run with a validation check each episode (best.pt, validation_log.csv)."""
    run = tmp_path_factory.mktemp("export") / "run"
    r = run_symco(
        "train",
        "--observation",
        "kinematics",
        "--schedule",
        "simultaneous",
        "--episodes",
        2,
        "--checkpoint-every",
        1,
        "--validate-every",
        1,
        "--validate-episodes",
        1,
        "--quiet",
        "--out",
        run,
    )
    assert r.returncode == 0, r.stderr
    return run


def export(run, tmp_path, *extra, name="tiny"):
    return run_symco(
        "export",
        run,
        "--name",
        name,
        "--command",
        "symco train --episodes 2",
        "--commit",
        "abc1234",
        "--episodes",
        1,
        "--levels",
        "low",
        "--models",
        tmp_path / "models",
        "--results",
        tmp_path / "results",
        *extra,
    )


def test_export_writes_the_model_its_card_and_its_test_table(tiny_run, tmp_path):
    selection = tmp_path / "reselect.md"
    selection.write_text("Re-selection of `run`.\n\n| rank | episode |\n|---|---|\n| 1 | 2 |\n")
    r = export(tiny_run, tmp_path, "--selection", selection)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "models").iterdir()) == ["tiny.md", "tiny.pt"]
    test = pd.read_csv(tmp_path / "results" / "tiny_test.csv")
    assert list(test["policy"]) == ["learned (tiny)", "idle (scripted)", "cooperative (scripted)"]
    assert set(test["randomness"]) == {"low"} and set(test["episodes"]) == {1}
    card = (tmp_path / "models" / "tiny.md").read_text()
    assert card.startswith("# Model `tiny`\n\n- file: `models/tiny.pt`")
    for needle in (
        "- command: `symco train --episodes 2`",
        "- commit: `abc1234`; seed 0; trained 2 episodes",
        "Made by `symco export` (this card)",
        "## Selection",
        "(symco select)",
        "## Validation history",
        "network mlp on kinematics",
    ):
        assert needle in card, needle
    tests, picked, history = md_tables(card)
    assert [row["policy"] for row in tests] == list(test["policy"])
    assert tests[0]["crashed % [95 % CI]"] == (
        f"{test['crashed_pct'][0]:.1f} [{test['crashed_ci_low'][0]:.1f}, "
        f"{test['crashed_ci_high'][0]:.1f}]"
    )
    assert picked == [{"rank": "1", "episode": "2"}]
    assert [row["episode"] for row in history] == ["1", "2"]
    # the shipped file plays as a model: symco evaluate reads its training config
    r = run_symco(
        "evaluate",
        "--checkpoint",
        tmp_path / "models" / "tiny.pt",
        "--episodes",
        1,
        "--quiet",
        "--out",
        tmp_path / "ev",
    )
    assert r.returncode == 0, r.stderr


def test_bad_input_is_one_line_and_writes_nothing(tiny_run, tmp_path):
    (tmp_path / "file").write_text("x")
    for extra, needle in (
        (("--selection", tmp_path / "none.md"), "none.md: --selection file not found"),
        (("--weights", "policies/policy_000650.pt"), "no such weights file"),
        (("--weights", "sideways"), "no such weights file"),
        (("--models", tmp_path / "file"), "--models is a file"),
        (("--levels", "low,extreme"), "extreme"),
    ):
        r = export(tiny_run, tmp_path, *extra)
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "models").exists() and not (tmp_path / "results").exists()
    r = export(tmp_path / "nowhere", tmp_path)
    assert r.returncode == 2 and "nowhere: not a run directory" in r.stderr
    r = export(tiny_run, tmp_path, name="../up")
    assert r.returncode == 2 and "--name" in r.stderr
    r = run_symco("export", tiny_run, "--name", "x")
    assert r.returncode == 2 and "--command, --commit: required" in r.stderr
    r = run_symco("export", tiny_run, "--table")
    assert (
        r.returncode == 2 and "--table: writes the models table; RUN are for exporting" in r.stderr
    )
    assert not (tmp_path / "models").exists()


def test_help_explains_every_option():
    r = run_symco("export", "--help")
    assert r.returncode == 0, r.stderr
    for opt in (
        "RUN",
        "--name",
        "--weights",
        "--command",
        "--commit",
        "--selection",
        "--networks-table",
        "--models",
        "--table",
        "--model",
        "--no-baselines",
        "--episodes",
        "--levels",
        "--results",
    ):
        assert opt in r.stdout, opt


def test_card_names_warm_start_relative_to_the_repository(tmp_path):
    # the bench's recipes give absolute paths; a card must not carry this machine's checkout
    assert cards.shown(str(ROOT / "models" / "a.pt")) == "models/a.pt"
    assert cards.shown("models/a.pt") == "models/a.pt"
    outside = str(tmp_path / "b.pt")
    assert cards.shown(outside) == outside


def test_card_says_which_network_is_deployed_and_why():
    best = {"episode": 1150, "crashed": 0.0, "merge_failed": 0.267, "episodes": 30}
    vlog = pd.DataFrame(
        {
            "episode": [650, 1150],
            "crashed": [0.0, 0.0],
            "merge_failed": [0.4, 0.267],
            "episodes": [30, 30],
        }
    )
    line = cards.deployed_line(Path("runs/r/best.pt"), best, vlog, None)
    assert "the best validation check, episode 1150" in line and "merge failed 27 %" in line
    line = cards.deployed_line(Path("runs/r/policies/policy_000650.pt"), best, vlog, "docs/rs.md")
    assert "the network of episode 650 (`policies/policy_000650.pt`)" in line
    assert (
        "chosen by re-selection on more networks (`docs/rs.md`" in line
        and "merge failed 40 % on 30" in line
    )
    assert "re-selection" not in cards.deployed_line(
        Path("runs/r/policies/policy_000650.pt"), best, vlog, None
    )


def test_card_names_an_ensembles_members():
    members = [
        {
            "file": str(ROOT / "runs" / "a" / "policies" / "policy_000650.pt"),
            "train_networks": ["x", "y"],
        },
        {"file": "runs/b/best.pt", "train_networks": ["x"]},
    ]
    line = cards.ensemble_line(members, "normalized", "docs/rs.md")
    assert line.startswith(
        "- deployed network: an ensemble of 2 networks acting on their normalized Q-values"
    )
    assert (
        "`runs/a/policies/policy_000650.pt` (trained over 2 networks); `runs/b/best.pt` (trained over 1"
        in line
    )
    assert "chosen by re-selection (`docs/rs.md`" in line
    assert "re-selection" not in cards.ensemble_line(members, "mean", None)


def test_a_card_is_a_title_its_facts_and_sections():
    text = cards.card_text(
        "Model `m`", ["- a", "- b"], [("Test", ["| x |", "|---|", "| 1 |"]), ("More", ["c"])]
    )
    assert text == "# Model `m`\n\n- a\n- b\n\n## Test\n\n| x |\n|---|\n| 1 |\n\n## More\n\nc\n"
