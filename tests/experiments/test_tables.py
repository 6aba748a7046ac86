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
