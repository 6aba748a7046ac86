"""`symco select` (symco_sumo.training.reselect): a run's best checks replayed on other
networks, ranked by the in-run rule; resumable; bad input is one line."""

import re
import shutil
from pathlib import Path

import pandas as pd
import pytest

from symco_sumo.errors import ConfigError
from symco_sumo.training import reselect as mod
from tests.conftest import run_symco
from tests.markdown_rows import md_rows

ROOT = Path(__file__).resolve().parents[2]
MODEL = ROOT / "models" / "archive" / "sc_hv_sim_w05_polyak_v2.pt"  # trained on merge_paper alone
CELLS = (
    "rank",
    "episode",
    "weights",
    "crashed %",
    "merge failed %",
    "worst network (merge failed %)",
)


def select(*args):
    return run_symco("select", *args, cwd=ROOT)


def _run(tmp_path):
    """A run directory as `symco train --keep-every 50` leaves one: three checks, two kept."""
    run = tmp_path / "run"
    (run / "policies").mkdir(parents=True)
    for episode in (50, 150):
        shutil.copy(MODEL, run / "policies" / f"policy_{episode:06d}.pt")
    pd.DataFrame(
        {
            "episode": [50, 100, 150],
            "crashed": [0.0, 0.0, 0.1],
            "merge_failed": [0.3, 0.1, 0.0],
            "distance_travelled_m": [300.0, 300.0, 300.0],
            "episodes": [10, 10, 10],
            "networks": ["x"] * 3,
        }
    ).to_csv(run / "validation_log.csv", index=False)
    return run


def _cells(row, n=8):
    """The first ``n`` cells of a ranked row (rank .. mean excess)."""
    return list(row.values())[:n]


def test_the_best_kept_checks_are_replayed_and_ranked(tmp_path):
    run, out = _run(tmp_path), tmp_path / "out"
    r = select(
        "--run",
        run,
        "--networks",
        "merge_2lane",
        "merge_curve",
        "--episodes",
        1,
        "--top",
        2,
        "--out",
        out,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    rows = pd.read_csv(out / "reselect.csv")
    # episode 100 scored best in the run but was not kept; 150 (0.1) then 50 (0.3)
    assert list(rows["episode"]) == [150, 150, 50, 50]
    assert list(rows["network"]) == ["merge_2lane", "merge_curve"] * 2
    assert set(rows["episodes"]) == {1}
    text = (out / "reselect.md").read_text()
    table = md_rows(text)
    # the same weights on the same seeds: a tie, which the earlier episode wins
    assert [(t["rank"], t["episode"]) for t in table] == [("1", "50"), ("2", "150")]
    assert (
        table[1]["run's own check (crashed / merge failed %)"] == "10.0 / 0.0"
    )  # the run's own check of 150
    assert f"Command: `symco select --run {run} --networks merge_2lane merge_curve" in text
    # a rerun finds every row done and plays nothing
    r = select(
        "--run",
        run,
        "--networks",
        "merge_2lane",
        "merge_curve",
        "--episodes",
        1,
        "--top",
        2,
        "--out",
        out,
    )
    assert (
        r.returncode == 0 and "episode 150 on" not in r.stderr and " on merge_" not in r.stderr
    ), r.stderr
    assert len(pd.read_csv(out / "reselect.csv")) == 4


def test_candidates_add_episodes_beyond_the_top_checks(tmp_path):
    run, out = _run(tmp_path), tmp_path / "out"
    r = select(
        "--run",
        run,
        "--networks",
        "merge_2lane",
        "--episodes",
        1,
        "--top",
        1,
        "--candidates",
        50,
        "--out",
        out,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert list(pd.read_csv(out / "reselect.csv")["episode"]) == [150, 50]
    assert (
        "its 1 best kept checks and episodes 50 (2 networks)" in (out / "reselect.md").read_text()
    )
    # training networks are refused unless asked for; then they join the same table
    r = select(
        "--run",
        run,
        "--networks",
        "merge_2lane",
        "merge_paper",
        "--episodes",
        1,
        "--top",
        1,
        "--candidates",
        50,
        "--with-training-networks",
        "--out",
        out,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert (
        sorted(pd.read_csv(out / "reselect.csv")["network"])
        == ["merge_2lane"] * 2 + ["merge_paper"] * 2
    )
    assert "--with-training-networks" in (out / "reselect.md").read_text()


def test_bad_input_is_one_line_and_writes_nothing(tmp_path):
    run, out = _run(tmp_path), tmp_path / "out"
    for args, needle in (
        ((run, "merge_paper"), "is one of the run's training networks"),
        ((tmp_path, "merge_2lane"), "no validation_log.csv"),
        ((run, "nowhere"), "nowhere"),
        ((run, "merge_2lane", "--candidates", 100), "--candidates 100: the run has no check"),
        ((run, "merge_2lane", "--randomness", "wild"), "wild"),
    ):
        r = select("--run", args[0], "--networks", *args[1:], "--episodes", 1, "--out", out)
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert not out.exists()
    r = select("--run", run, "--networks", "merge_2lane", "--episodes", 0, "--out", out)
    assert r.returncode == 2 and "--episodes" in r.stderr and not out.exists()
    out.write_text("a file")
    r = select("--run", run, "--networks", "merge_2lane", "--episodes", 1, "--out", out)
    assert r.returncode == 2 and "is a file" in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_help_explains_every_option():
    r = run_symco("select", "--help")
    assert r.returncode == 0, r.stderr
    for opt in (
        "--run",
        "--weights",
        "--combine",
        "--networks",
        "--episodes",
        "--top",
        "--candidates",
        "--with-training-networks",
        "--rule",
        "--seed",
        "--randomness",
        "--out",
        "--quiet",
    ):
        assert re.search(rf"^\s+{opt}\b", r.stdout, re.M), opt  # listed with its help
    from symco_sumo.commands import select as command

    assert command.RULES == mod.RULES and command.RESELECT_SEED == mod.RESELECT_SEED


def _sel(rule):
    return mod.Selection(
        run=Path("r"),
        top=3,
        candidates=(),
        networks=("a", "b"),
        episodes=10,
        seed=600_000,
        randomness="low",
        with_training_networks=False,
        out=Path("o"),
        rule=rule,
    )


def _order(text):
    return [int(r["episode"]) for r in md_rows(text)]


def test_the_table_ranks_by_the_in_run_rule():
    """The pooled crash + merge-failed rate decides, whatever the episode order; a tie goes
    to the longer distance."""
    row = dict(episodes=10, run_check_crashed=0.0, run_check_merge_failed=0.0)
    df = pd.DataFrame(
        [
            {
                **row,
                "episode": 50,
                "weights": "w50",
                "network": "a",
                "crashed": 0.0,
                "merge_failed": 0.4,
                "distance_travelled_m": 300.0,
            },
            {
                **row,
                "episode": 50,
                "weights": "w50",
                "network": "b",
                "crashed": 0.0,
                "merge_failed": 0.0,
                "distance_travelled_m": 300.0,
            },
            {
                **row,
                "episode": 900,
                "weights": "w900",
                "network": "a",
                "crashed": 0.1,
                "merge_failed": 0.0,
                "distance_travelled_m": 300.0,
            },
            {
                **row,
                "episode": 900,
                "weights": "w900",
                "network": "b",
                "crashed": 0.0,
                "merge_failed": 0.0,
                "distance_travelled_m": 300.0,
            },
            {
                **row,
                "episode": 450,
                "weights": "w450",
                "network": "a",
                "crashed": 0.0,
                "merge_failed": 0.1,
                "distance_travelled_m": 320.0,
            },
            {
                **row,
                "episode": 450,
                "weights": "w450",
                "network": "b",
                "crashed": 0.0,
                "merge_failed": 0.0,
                "distance_travelled_m": 320.0,
            },
        ]
    )
    text = mod.table(df, _sel("pooled"))
    # 900 and 450 both score 0.05; 450 drove further. 50 scores 0.2.
    rows = md_rows(text)
    assert [(r["rank"], r["episode"]) for r in rows] == [("1", "450"), ("2", "900"), ("3", "50")]
    # 50: network a is 30 points over the 10 % target, b within: 1 of 2 within, 15 points on average
    assert _cells(rows[2]) == ["3", "50", "`w50`", "0.0", "20.0", "a (40)", "1", "15.0"]
    assert list(rows[2])[6] == "networks within targets (of 2)"
    assert "the in-run rule" in text and "--rule" not in text
    assert re.search(r"^\|\s*3\s*\|\s*50\s*\|\s*`w50`\s*\|", text, re.M)  # the padded table itself


def test_the_targets_rule_ranks_by_the_excess_over_each_networks_targets():
    """Failures under a network's target count for nothing: the candidate perfect on one
    road and far over on the other loses to the one a little over on both, which the
    pooled rule ranks the other way; within the targets, the pooled rule breaks the tie."""
    row = dict(
        episodes=10,
        run_check_crashed=0.0,
        run_check_merge_failed=0.0,
        distance_travelled_m=300.0,
        crashed=0.0,
    )
    df = pd.DataFrame(
        [
            {
                **row,
                "episode": 50,
                "weights": "w50",
                "network": "a",
                "merge_failed": 0.0,
            },  # pooled 0.25; excess (0 + 0.4) / 2
            {**row, "episode": 50, "weights": "w50", "network": "b", "merge_failed": 0.5},
            {
                **row,
                "episode": 100,
                "weights": "w100",
                "network": "a",
                "merge_failed": 0.1,
            },  # pooled 0.26; excess (0 + 0.32) / 2
            {**row, "episode": 100, "weights": "w100", "network": "b", "merge_failed": 0.42},
            {
                **row,
                "episode": 150,
                "weights": "w150",
                "network": "a",
                "merge_failed": 0.1,
            },  # pooled 0.10; excess 0 (both within)
            {**row, "episode": 150, "weights": "w150", "network": "b", "merge_failed": 0.1},
            {
                **row,
                "episode": 200,
                "weights": "w200",
                "network": "a",
                "merge_failed": 0.0,
            },  # pooled 0.05; excess 0, wins the tie
            {**row, "episode": 200, "weights": "w200", "network": "b", "merge_failed": 0.1},
            {
                **row,
                "episode": 250,
                "weights": "w250",
                "network": "a",
                "merge_failed": 0.0,
                "crashed": 0.2,
            },  # excess 0.15 / 2
            {**row, "episode": 250, "weights": "w250", "network": "b", "merge_failed": 0.0},
        ]
    )
    pooled, targets = mod.table(df, _sel("pooled")), mod.table(df, _sel("targets"))
    assert _order(pooled).index(50) < _order(pooled).index(100)
    assert _order(targets) == [200, 150, 250, 100, 50], targets
    rows = md_rows(targets)
    assert _cells(rows[2]) == ["3", "250", "`w250`", "10.0", "0.0", "a (0)", "1", "7.5"]
    assert _cells(rows[3]) == ["4", "100", "`w100`", "0.0", "26.0", "b (42)", "1", "16.0"]
    assert "--rule targets" in targets and "(the generalization targets)" in targets
    # within: 200 and 150 hold both networks; 250, 100 and 50 one each, then by their excess
    within = mod.table(df, _sel("within"))
    assert _order(within) == [200, 150, 250, 100, 50] and "--rule within" in within, within
    # one road held and one lost beats two roads a little over: within ranks them the other way round
    df = pd.DataFrame(
        [
            {**row, "episode": e, "weights": f"w{e}", "network": n, "merge_failed": f}
            for e, n, f in ((300, "a", 0.0), (300, "b", 1.0), (350, "a", 0.2), (350, "b", 0.2))
        ]
    )
    assert _order(mod.table(df, _sel("targets"))) == [350, 300]
    assert _order(mod.table(df, _sel("within"))) == [300, 350]


def test_a_selection_is_a_run_or_weights_with_positive_counts():
    with pytest.raises(ConfigError, match="either a run"):
        mod.Selection(out=Path("o"), networks=("a",))
    with pytest.raises(ConfigError, match="--top"):
        mod.Selection(out=Path("o"), run=Path("r"), top=0)
    with pytest.raises(ConfigError, match="--rule"):
        mod.Selection(out=Path("o"), run=Path("r"), rule="best")


def test_combine_ranks_the_candidates_of_several_folders_together(tmp_path):
    """Two runs' tables ranked as one by the targets rule; a candidate missing a network of
    the others is a one-line error that writes nothing."""
    row = dict(
        episodes=10,
        run_check_crashed=0.0,
        run_check_merge_failed=0.0,
        distance_travelled_m=300.0,
        crashed=0.0,
    )
    for run, episode, fails in (
        ("a", 50, (0.0, 0.5)),
        ("a", 100, (0.3, 0.3)),
        ("b", 50, (0.1, 0.1)),
    ):
        folder = tmp_path / f"rs_{run}"
        folder.mkdir(exist_ok=True)
        old = (
            pd.read_csv(folder / "reselect.csv")
            if (folder / "reselect.csv").exists()
            else pd.DataFrame()
        )
        new = pd.DataFrame(
            [
                {
                    **row,
                    "episode": episode,
                    "weights": f"runs/{run}/policies/policy_{episode:06d}.pt",
                    "network": net,
                    "merge_failed": f,
                }
                for net, f in zip(("n1", "n2"), fails, strict=True)
            ]
        )
        pd.concat([old, new]).to_csv(folder / "reselect.csv", index=False)
    out = tmp_path / "all"
    r = select("--combine", tmp_path / "rs_a", tmp_path / "rs_b", "--rule", "targets", "--out", out)
    assert r.returncode == 0, r.stderr
    text = (out / "reselect.md").read_text()
    # b/50 within both targets on both networks; a/50 and a/100 tie at 20 points over, a/50's pooled 0.25 beats 0.3
    assert [(t["rank"], t["episode"], t["weights"][:8]) for t in md_rows(text)] == [
        ("1", "50", "`runs/b/"),
        ("2", "50", "`runs/a/"),
        ("3", "100", "`runs/a/"),
    ]
    assert "symco select --combine " in text and len(pd.read_csv(out / "reselect.csv")) == 6
    pd.DataFrame(
        [
            {
                **row,
                "episode": 50,
                "weights": "runs/c/policies/policy_000050.pt",
                "network": "n1",
                "merge_failed": 0.0,
            }
        ]
    ).to_csv((tmp_path / "rs_c").mkdir() or tmp_path / "rs_c" / "reselect.csv", index=False)
    (tmp_path / "rs_d").mkdir()
    (tmp_path / "rs_d" / "reselect.csv").write_text("not,a\nreselect,table\n")
    for args, needle in (
        ((tmp_path / "rs_a", tmp_path / "rs_c"), "was not replayed on n2"),
        ((tmp_path / "nowhere",), "no reselect.csv"),
        ((tmp_path / "rs_d",), "not a reselect.csv table"),
    ):
        r = select("--combine", *args, "--out", tmp_path / "bad")
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "bad").exists()
    r = select("--run", tmp_path, "--out", tmp_path / "bad")
    assert r.returncode == 2 and "--networks: required with --run" in r.stderr
    r = select("--combine", tmp_path / "rs_a", "--networks", "n1", "--out", tmp_path / "bad")
    assert r.returncode == 2 and "--combine: plays nothing" in r.stderr


def test_networks_are_named_by_file_or_by_a_scenario_files_folder():
    assert mod.short("runs/generated/gen_18/gen_18.net.xml") == "gen_18"
    assert mod.short("merge_paper") == "merge_paper"
    assert mod.short("roads/uk_eccles_ramp2/scenario.toml") == "uk_eccles_ramp2"
