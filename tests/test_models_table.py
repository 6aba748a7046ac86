"""`symco export --table` (symco_sumo.cards.models_table): a tiny table from a shipped
model, and bad input."""

from pathlib import Path

import pandas as pd

from tests.conftest import run_symco
from tests.markdown_rows import md_rows

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "models" / "archive" / "sc_hv_simultaneous_v2.pt"


def models_table(*args):
    return run_symco("export", "--table", *args, cwd=ROOT)


def test_models_table_from_a_shipped_model(tmp_path):
    r = models_table("--model", MODEL, "--episodes", 2, "--levels", "low", "--results", tmp_path)
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(tmp_path / "models_table.csv")
    assert list(table["policy"]) == [
        "sc_hv_simultaneous_v2",
        "idle (scripted)",
        "cooperative formation (scripted)",
    ]
    assert set(table["randomness"]) == {"low"} and set(table["episodes"]) == {2}
    for col in (
        "crashed_pct",
        "crashed_ci_low",
        "crashed_ci_high",
        "merge_failed_pct",
        "merge_failed_ci_low",
        "merge_failed_ci_high",
    ):
        assert table[col].between(0, 100).all(), col
    assert (table["crashed_ci_low"] <= table["crashed_pct"]).all()
    assert (table["crashed_pct"] <= table["crashed_ci_high"]).all()
    assert (table["distance_travelled_m"] > 0).all()
    md = (tmp_path / "models_table.md").read_text()
    first = md.splitlines()[0]
    assert "symco export --table --model" in first and "--episodes 2 --levels low" in first
    assert "commit `" in first
    assert [(row["policy"], row["randomness"], row["episodes"]) for row in md_rows(md)] == [
        (label, "low", "2") for label in table["policy"]
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "models_table.csv",
        "models_table.md",
    ]  # no temp files


def test_models_table_missing_model_is_one_line_error(tmp_path):
    out = tmp_path / "out"
    r = models_table(
        "--model",
        tmp_path / "no_such_model.pt",
        "--episodes",
        2,
        "--levels",
        "low",
        "--results",
        out,
    )
    assert r.returncode == 2
    assert "no_such_model.pt" in r.stderr
    assert "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not out.exists() or not any(out.iterdir())


def test_models_table_unloadable_model_is_one_line_error(tmp_path):
    bad = tmp_path / "garbage.pt"
    bad.write_text("not a checkpoint\n")
    out = tmp_path / "out"
    r = models_table("--model", bad, "--episodes", 2, "--results", out)
    assert r.returncode == 2
    assert "garbage.pt" in r.stderr and "Traceback" not in r.stderr
    assert not out.exists() or not any(out.iterdir())


def test_models_table_options_of_an_export_are_refused(tmp_path):
    r = models_table("--name", "x", "--results", tmp_path / "out")
    assert (
        r.returncode == 2
        and "--name are for exporting a RUN" in r.stderr
        and "Traceback" not in r.stderr
    )
    r = run_symco("export", "--model", MODEL, "--results", tmp_path / "out")
    assert r.returncode == 2 and "--model and --no-baselines: only with --table" in r.stderr
    assert not (tmp_path / "out").exists()
