"""The results table from synthetic test episodes: group order, per-seed spread."""

from __future__ import annotations

import pandas as pd

from symco_sumo.experiments.tables import results_table


def episodes(group, seed, crashed, merge_failed):
    return pd.DataFrame({"experiment": "settings", "group": group, "randomness": "low", "trial_seed": seed,
                         "crashed": crashed, "merge_failed": merge_failed,
                         "distance_travelled_m": [300.0] * len(crashed)})


def test_groups_follow_the_experiment_and_each_seed_is_reported():
    eps = pd.concat([episodes("HV+C", 0, [0, 0], [1, 1]), episodes("HV+E", 0, [0, 1], [1, 1]),
                     episodes("HV+SC", 1, [0, 0, 0, 0], [0, 0, 0, 1]), episodes("HV+SC", 0, [1, 0], [0, 0])])
    t = results_table(eps)
    assert list(t["group"]) == ["HV+E", "HV+C", "HV+SC"]  # E, C, S, SC as defined, not alphabetical
    sc = t.set_index("group").loc["HV+SC"]
    assert sc["MF % per seed"] == "0.0 / 25.0" and sc["C % per seed"] == "50.0 / 0.0"  # seed 0, seed 1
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
    assert t.set_index("group").loc["AV+SC", "sympathetic"] == 3.0 + TERM_COLUMNS.index("return_sympathetic") + 1
    md = terms_markdown(t)
    assert "| AV+SC | low |" in md and "sympathetic" in md
