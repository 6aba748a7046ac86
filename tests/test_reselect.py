"""`scripts/reselect.py` in a subprocess: a run's best checks replayed on other networks,
ranked by the in-run rule; resumable; bad input is one line."""

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "reselect.py"
MODEL = ROOT / "models" / "archive" / "sc_hv_sim_w05_polyak_v2.pt"  # trained on merge_paper alone


def reselect(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          timeout=300, cwd=ROOT)


def _run(tmp_path):
    """A run directory as `symco train --keep-every 50` leaves one: three checks, two kept."""
    run = tmp_path / "run"
    (run / "policies").mkdir(parents=True)
    for episode in (50, 150):
        shutil.copy(MODEL, run / "policies" / f"policy_{episode:06d}.pt")
    pd.DataFrame({"episode": [50, 100, 150], "crashed": [0.0, 0.0, 0.1], "merge_failed": [0.3, 0.1, 0.0],
                  "distance_travelled_m": [300.0, 300.0, 300.0], "episodes": [10, 10, 10],
                  "networks": ["x"] * 3}).to_csv(run / "validation_log.csv", index=False)
    return run


def test_the_best_kept_checks_are_replayed_and_ranked(tmp_path):
    run, out = _run(tmp_path), tmp_path / "out"
    r = reselect("--run", run, "--networks", "merge_2lane", "merge_curve", "--episodes", 1, "--top", 2, "--out", out)
    assert r.returncode == 0, r.stderr
    rows = pd.read_csv(out / "reselect.csv")
    # episode 100 scored best in the run but was not kept; 150 (0.1) then 50 (0.3)
    assert list(rows["episode"]) == [150, 150, 50, 50]
    assert list(rows["network"]) == ["merge_2lane", "merge_curve"] * 2
    assert set(rows["episodes"]) == {1}
    table = (out / "reselect.md").read_text()
    # the same weights on the same seeds: a tie, which the earlier episode wins
    assert table.index("| 1 | 50 |") < table.index("| 2 | 150 |")
    assert "| 1 | 50 | " in table and "10.0 / 0.0 |" in table  # the run's own check of episode 150
    # a rerun finds every row done and plays nothing
    r = reselect("--run", run, "--networks", "merge_2lane", "merge_curve", "--episodes", 1, "--top", 2, "--out", out)
    assert r.returncode == 0 and "episode 150 on" not in r.stderr, r.stderr
    assert len(pd.read_csv(out / "reselect.csv")) == 4


def test_candidates_add_episodes_beyond_the_top_checks(tmp_path):
    run, out = _run(tmp_path), tmp_path / "out"
    r = reselect("--run", run, "--networks", "merge_2lane", "--episodes", 1, "--top", 1, "--candidates", 50,
                 "--out", out)
    assert r.returncode == 0, r.stderr
    assert list(pd.read_csv(out / "reselect.csv")["episode"]) == [150, 50]
    assert "its 1 best kept checks and episodes 50 (2 networks)" in (out / "reselect.md").read_text()
    # training networks are refused unless asked for; then they join the same table
    r = reselect("--run", run, "--networks", "merge_2lane", "merge_paper", "--episodes", 1, "--top", 1,
                 "--candidates", 50, "--with-training-networks", "--out", out)
    assert r.returncode == 0, r.stderr
    assert sorted(pd.read_csv(out / "reselect.csv")["network"]) == ["merge_2lane"] * 2 + ["merge_paper"] * 2
    assert "--with-training-networks" in (out / "reselect.md").read_text()


def test_bad_input_is_one_line_and_writes_nothing(tmp_path):
    run, out = _run(tmp_path), tmp_path / "out"
    for args, needle in (((run, "merge_paper"), "is one of the run's training networks"),
                         ((tmp_path, "merge_2lane"), "no validation_log.csv"),
                         ((run, "nowhere"), "nowhere"),
                         ((run, "merge_2lane", "--candidates", 100), "--candidates 100: the run has no check")):
        r = reselect("--run", args[0], "--networks", *args[1:], "--episodes", 1, "--out", out)
        assert r.returncode != 0 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not out.exists()


def _module():
    import importlib.util

    spec = importlib.util.spec_from_file_location("reselect", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _args(rule):
    import argparse

    return argparse.Namespace(run="r", top=3, candidates=(), networks=["a", "b"], episodes=10, seed=600_000,
                              randomness="low", with_training_networks=False, out="o", rule=rule)


def test_the_table_ranks_by_the_in_run_rule():
    """The pooled crash + merge-failed rate decides, whatever the episode order; a tie goes
    to the longer distance."""
    mod = _module()
    row = dict(episodes=10, run_check_crashed=0.0, run_check_merge_failed=0.0)
    df = pd.DataFrame([
        {**row, "episode": 50, "weights": "w50", "network": "a", "crashed": 0.0, "merge_failed": 0.4, "distance_travelled_m": 300.0},
        {**row, "episode": 50, "weights": "w50", "network": "b", "crashed": 0.0, "merge_failed": 0.0, "distance_travelled_m": 300.0},
        {**row, "episode": 900, "weights": "w900", "network": "a", "crashed": 0.1, "merge_failed": 0.0, "distance_travelled_m": 300.0},
        {**row, "episode": 900, "weights": "w900", "network": "b", "crashed": 0.0, "merge_failed": 0.0, "distance_travelled_m": 300.0},
        {**row, "episode": 450, "weights": "w450", "network": "a", "crashed": 0.0, "merge_failed": 0.1, "distance_travelled_m": 320.0},
        {**row, "episode": 450, "weights": "w450", "network": "b", "crashed": 0.0, "merge_failed": 0.0, "distance_travelled_m": 320.0},
    ])
    text = mod.table(df, _args("pooled"))
    # 900 and 450 both score 0.05; 450 drove further. 50 scores 0.2.
    assert text.index("| 1 | 450 |") < text.index("| 2 | 900 |") < text.index("| 3 | 50 |")
    # 50: network a is 30 points over the 10 % target, b within: 1 of 2 within, 15 points on average
    assert "| 3 | 50 | `w50` | 0.0 | 20.0 | a (40) | 1 | 15.0 |" in text
    assert "the in-run rule" in text and "--rule" not in text


def test_the_targets_rule_ranks_by_the_excess_over_each_networks_targets():
    """Failures under a network's target count for nothing: the candidate perfect on one
    road and far over on the other loses to the one a little over on both, which the
    pooled rule ranks the other way; within the targets, the pooled rule breaks the tie."""
    mod = _module()
    row = dict(episodes=10, run_check_crashed=0.0, run_check_merge_failed=0.0,
               distance_travelled_m=300.0, crashed=0.0)
    df = pd.DataFrame([
        {**row, "episode": 50, "weights": "w50", "network": "a", "merge_failed": 0.0},   # pooled 0.25; excess (0 + 0.4) / 2
        {**row, "episode": 50, "weights": "w50", "network": "b", "merge_failed": 0.5},
        {**row, "episode": 100, "weights": "w100", "network": "a", "merge_failed": 0.1},  # pooled 0.26; excess (0 + 0.32) / 2
        {**row, "episode": 100, "weights": "w100", "network": "b", "merge_failed": 0.42},
        {**row, "episode": 150, "weights": "w150", "network": "a", "merge_failed": 0.1},  # pooled 0.10; excess 0 (both within)
        {**row, "episode": 150, "weights": "w150", "network": "b", "merge_failed": 0.1},
        {**row, "episode": 200, "weights": "w200", "network": "a", "merge_failed": 0.0},  # pooled 0.05; excess 0, wins the tie
        {**row, "episode": 200, "weights": "w200", "network": "b", "merge_failed": 0.1},
        {**row, "episode": 250, "weights": "w250", "network": "a", "merge_failed": 0.0, "crashed": 0.2},  # excess 0.15 / 2
        {**row, "episode": 250, "weights": "w250", "network": "b", "merge_failed": 0.0},
    ])
    pooled, targets = mod.table(df, _args("pooled")), mod.table(df, _args("targets"))
    assert pooled.index("| 50 |") < pooled.index("| 100 |")
    order = [targets.index(f"| {e} |") for e in (200, 150, 250, 100, 50)]
    assert order == sorted(order), targets
    assert "| 3 | 250 | `w250` | 10.0 | 0.0 | a (0) | 1 | 7.5 |" in targets
    assert "| 4 | 100 | `w100` | 0.0 | 26.0 | b (42) | 1 | 16.0 |" in targets
    assert "--rule targets" in targets and "(the generalization targets)" in targets
    # within: 200 and 150 hold both networks; 250, 100 and 50 one each, then by their excess
    within = mod.table(df, _args("within"))
    order = [within.index(f"| {e} |") for e in (200, 150, 250, 100, 50)]
    assert order == sorted(order) and "--rule within" in within, within
    # one road held and one lost beats two roads a little over: within ranks them the other way round
    df = pd.DataFrame([{**row, "episode": e, "weights": f"w{e}", "network": n, "merge_failed": f}
                       for e, n, f in ((300, "a", 0.0), (300, "b", 1.0), (350, "a", 0.2), (350, "b", 0.2))])
    assert mod.table(df, _args("targets")).index("| 350 |") < mod.table(df, _args("targets")).index("| 300 |")
    assert mod.table(df, _args("within")).index("| 300 |") < mod.table(df, _args("within")).index("| 350 |")


def test_combine_ranks_the_candidates_of_several_folders_together(tmp_path):
    """Two runs' tables ranked as one by the targets rule; a candidate missing a network of
    the others is a one-line error that writes nothing."""
    row = dict(episodes=10, run_check_crashed=0.0, run_check_merge_failed=0.0, distance_travelled_m=300.0,
               crashed=0.0)
    for run, episode, fails in (("a", 50, (0.0, 0.5)), ("a", 100, (0.3, 0.3)), ("b", 50, (0.1, 0.1))):
        folder = tmp_path / f"rs_{run}"
        folder.mkdir(exist_ok=True)
        old = pd.read_csv(folder / "reselect.csv") if (folder / "reselect.csv").exists() else pd.DataFrame()
        new = pd.DataFrame([{**row, "episode": episode, "weights": f"runs/{run}/policies/policy_{episode:06d}.pt",
                             "network": net, "merge_failed": f} for net, f in zip(("n1", "n2"), fails, strict=True)])
        pd.concat([old, new]).to_csv(folder / "reselect.csv", index=False)
    out = tmp_path / "all"
    r = reselect("--combine", tmp_path / "rs_a", tmp_path / "rs_b", "--rule", "targets", "--out", out)
    assert r.returncode == 0, r.stderr
    text = (out / "reselect.md").read_text()
    # b/50 within both targets on both networks; a/50 and a/100 tie at 20 points over, a/50's pooled 0.25 beats 0.3
    assert text.index("| 1 | 50 | `runs/b/") < text.index("| 2 | 50 | `runs/a/") < text.index("| 3 | 100 | `runs/a/")
    assert "--combine " in text and len(pd.read_csv(out / "reselect.csv")) == 6
    pd.DataFrame([{**row, "episode": 50, "weights": "runs/c/policies/policy_000050.pt", "network": "n1",
                   "merge_failed": 0.0}]).to_csv((tmp_path / "rs_c").mkdir() or tmp_path / "rs_c" / "reselect.csv",
                                                 index=False)
    for args, needle in (((tmp_path / "rs_a", tmp_path / "rs_c"), "was not replayed on n2"),
                         ((tmp_path / "nowhere",), "no reselect.csv")):
        r = reselect("--combine", *args, "--out", tmp_path / "bad")
        assert r.returncode != 0 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "bad").exists()
    r = reselect("--run", tmp_path, "--out", tmp_path / "bad")
    assert r.returncode != 0 and "--networks: required with --run" in r.stderr
