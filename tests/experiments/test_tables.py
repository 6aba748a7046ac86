"""The results table from synthetic test episodes: group order, per-seed spread."""

from __future__ import annotations

import pandas as pd

from symco_sumo.experiments.tables import results_table
from tests.conftest import squash


def episodes(group, seed, crashed, merge_failed):
    return pd.DataFrame(
        {
            "experiment": "settings",
            "group": group,
            "randomness": "low",
            "trial_seed": seed,
            "crashed": crashed,
            "merge_failed": merge_failed,
            "distance_travelled_m": [300.0] * len(crashed),
        }
    )


def test_groups_follow_the_experiment_and_each_seed_is_reported():
    eps = pd.concat(
        [
            episodes("HV+C", 0, [0, 0], [1, 1]),
            episodes("HV+E", 0, [0, 1], [1, 1]),
            episodes("HV+SC", 1, [0, 0, 0, 0], [0, 0, 0, 1]),
            episodes("HV+SC", 0, [1, 0], [0, 0]),
        ]
    )
    t = results_table(eps)
    assert list(t["group"]) == ["HV+E", "HV+C", "HV+SC"]  # E, C, S, SC as defined, not alphabetical
    sc = t.set_index("group").loc["HV+SC"]
    assert (
        sc["MF % per seed"] == "0.0 / 25.0" and sc["C % per seed"] == "50.0 / 0.0"
    )  # seed 0, seed 1
    assert sc["seeds"] == 2 and sc["episodes"] == 6
    assert abs(sc["MF %"] - 100 / 6) < 1e-9  # the pooled rate is over episodes, not a mean of seeds


def test_terms_table_pools_only_the_evaluations_that_recorded_the_terms():
    from symco_sumo.experiments.tables import terms_markdown, terms_table
    from symco_sumo.rollout import TERM_COLUMNS

    old = episodes("AV+C", 0, [0, 0], [0, 1])  # evaluated before the columns existed
    new = episodes("AV+C", 1, [0, 1], [0, 0])
    sc = episodes("AV+SC", 1, [0, 0], [0, 0])
    for df, base in ((new, 1.0), (sc, 3.0)):
        for i, c in enumerate(TERM_COLUMNS):
            df[c] = [base + i, base + i + 2]  # mean: base + i + 1
    assert terms_table(old).empty
    t = terms_table(pd.concat([sc, old, new], ignore_index=True))
    assert list(t["group"]) == ["AV+C", "AV+SC"]
    c = t.set_index("group").loc["AV+C"]
    assert c["seeds"] == 1 and c["episodes"] == 2  # seed 0 had no terms
    assert c["egoistic"] == 1.0 + TERM_COLUMNS.index("return_egoistic") + 1
    assert (
        t.set_index("group").loc["AV+SC", "sympathetic"]
        == 3.0 + TERM_COLUMNS.index("return_sympathetic") + 1
    )
    md = terms_markdown(t)
    assert "| AV+SC | low |" in squash(md) and "sympathetic" in md


def test_checks_table_replays_the_trainers_choice_of_deployed_check(tmp_path):
    """A full check beats any screened one, a lower crashed + merge-failed rate beats a
    higher one; the first full check at the 5 % bar is the competent one."""
    from symco_sumo.experiments.tables import checks_markdown, checks_table

    trial = tmp_path / "trials" / "HV_SC-s0"
    (trial / "train").mkdir(parents=True)
    (trial / "DONE.json").write_text('{"group": "HV+SC"}')
    pd.DataFrame(
        {
            "episode": [10, 20, 30, 40, 50],
            "crashed": [0.0, 0.1, 0.04, 0.02, 0.0],
            "merge_failed": [0.1, 0.3, 0.06, 0.02, 0.0],
            "distance_travelled_m": [300.0] * 5,
            "episodes": [10, 50, 50, 50, 10],
            "screened": [True, False, False, False, True],
        }
    ).to_csv(trial / "train" / "validation_log.csv", index=False)
    (trial / "eval_low").mkdir()
    episodes("HV+SC", 0, [0, 1], [0, 0]).to_csv(trial / "eval_low" / "episodes.csv", index=False)
    # 150 training episodes: the last 100 crashed in 25 and merged in 60
    tail = [(i < 25, i >= 40) for i in range(100)]
    pd.DataFrame(
        {
            "episode": range(150),
            "crashed": [True] * 50 + [c for c, _ in tail],
            "merged": [False] * 50 + [m for _, m in tail],
        }
    ).to_csv(trial / "train" / "train_log.csv", index=False)
    (row,) = checks_table(tmp_path).to_dict("records")
    assert row["train last C %"] == 25.0 and row["train last merged %"] == 60.0
    assert row["checks"] == 5 and row["full checks"] == 3
    assert row["competent at episode"] == 40  # episode 30 misses the bar on merge failures
    assert (
        row["deployed episode"] == 40
    )  # the screened 0 / 0 at episode 50 cannot replace a full check
    assert row["deployed val C %"] == 2.0 and row["test low C %"] == 50.0
    assert "| HV_SC-s0 | HV+SC | 5 | 3 | 40 | 40 |" in squash(
        checks_markdown(checks_table(tmp_path))
    )
