"""What the quick start prints and writes explains itself: randomness by name, what the
table means, a Markdown table, and a smoke-run note after a short run."""

from tests.conftest import run_symco


def symco(*args):
    return run_symco(*args)


def test_evaluate_prints_randomness_by_name_and_writes_a_markdown_table(tmp_path):
    r = symco(
        "evaluate",
        "--policy",
        "idle",
        "--episodes",
        2,
        "--randomness",
        "medium",
        "--out",
        tmp_path,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert "randomness=medium" in r.stdout and "merge failed %" in r.stdout
    assert "crashed %: episodes with any collision" in r.stdout  # what the numbers mean
    md = (tmp_path / "summary.md").read_text().splitlines()
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in md]
    assert cells[0] == ["metric", "value", "ci95_low", "ci95_high", "n"] and md[1].startswith(
        "|:---"
    )
    assert any(row[:2] == ["merge failed %", "100.00"] for row in cells)


def test_a_short_training_run_says_it_is_a_smoke_run(tmp_path):
    r = symco("train", "--episodes", 2, "--validate-every", 0, "--out", tmp_path / "run", "--quiet")
    assert r.returncode == 0, r.stderr
    assert (
        "smoke run" in r.stdout and "symco train --out runs/NAME" in r.stdout
    )  # the README's real run
    assert "conv3d on velocity_map" in r.stdout
