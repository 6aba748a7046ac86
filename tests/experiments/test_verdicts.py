"""The hypotheses' verdicts from synthetic result tables: each rule can pass and fail."""

from __future__ import annotations

import pandas as pd

from symco_sumo.experiments.verdicts import compare, verdicts, verdicts_markdown
from tests.conftest import squash


def row(group, mf, crash, *, half=2.0, experiment="settings", level="low", seeds=3, **extra):
    """A results-table row with intervals ±half around each rate."""
    return {
        "experiment": experiment,
        "group": group,
        "randomness": level,
        "seeds": seeds,
        "MF %": mf,
        "MF % lo": mf - half,
        "MF % hi": mf + half,
        "C %": crash,
        "C % lo": crash - half,
        "C % hi": crash + half,
        **extra,
    }


def table(*rows):
    return pd.DataFrame(list(rows))


def by_hypothesis(t):
    return {(v["hypothesis"], v["randomness"]): v for v in verdicts(t)}


def test_compare_separates_clear_from_within_the_intervals():
    a, b = pd.Series(row("a", 1.0, 0.0)), pd.Series(row("b", 10.0, 0.0))
    assert compare(a, b, "MF %") == "clearly lower" and compare(b, a, "MF %") == "clearly higher"
    near = pd.Series(row("c", 3.0, 0.0))
    assert (
        compare(a, near, "MF %") == "lower within CIs"
        and compare(near, a, "MF %") == "higher within CIs"
    )
    assert compare(a, a, "C %") == "equal"


def test_h1_holds_only_when_sc_fails_less_without_crashing_more():
    ok = table(row("HV+SC", 2, 1), row("HV+C", 20, 1), row("HV+E", 40, 0))
    v = by_hypothesis(ok)[("H1", "low")]
    assert v["verdict"] == "holds" and v["seeds"] == 3 and v["HV+SC MF %"] == "2.0 [0.0, 4.0]"
    more_crashes = table(row("HV+SC", 2, 15), row("HV+C", 20, 1), row("HV+E", 40, 0))
    v = by_hypothesis(more_crashes)[("H1", "low")]
    assert v["verdict"] == "does not hold" and "crashes clearly more than HV+C and HV+E" in v["why"]
    overlapping = table(row("HV+SC", 18, 1), row("HV+C", 20, 1), row("HV+E", 40, 0))
    assert by_hypothesis(overlapping)[("H1", "low")]["verdict"] == "holds within CIs only"
    worse = table(row("HV+SC", 30, 1), row("HV+C", 20, 1), row("HV+E", 40, 0))
    assert by_hypothesis(worse)[("H1", "low")]["verdict"] == "does not hold"


def test_h2_needs_c_and_sc_alike_and_both_better_than_e():
    ok = table(row("AV+C", 3, 1), row("AV+SC", 4, 1), row("AV+E", 30, 1))
    assert by_hypothesis(ok)[("H2", "low")]["verdict"] == "holds"
    unlike = table(row("AV+C", 3, 1), row("AV+SC", 15, 1), row("AV+E", 30, 1))
    v = by_hypothesis(unlike)[("H2", "low")]
    assert v["verdict"] == "does not hold" and "differ clearly in MF %" in v["why"]
    e_best = table(row("AV+C", 3, 1), row("AV+SC", 4, 1), row("AV+E", 2, 1))
    assert by_hypothesis(e_best)[("H2", "low")]["verdict"] == "does not hold"
    # an egoistic mission AV that merges by crashing: better means crashes count too
    e_crashes = table(row("AV+C", 9, 25), row("AV+SC", 10, 24), row("AV+E", 10, 94))
    assert by_hypothesis(e_crashes)[("H2", "low")]["verdict"] == "holds"
    trade = table(
        row("AV+C", 30, 5), row("AV+SC", 31, 5), row("AV+E", 10, 94)
    )  # fewer crashes, more MF
    assert by_hypothesis(trade)[("H2", "low")]["verdict"] == "does not hold"


def test_h3_asks_for_an_optimum_inside_the_sweep():
    def sweep(scores):
        return table(
            *[
                row(f"{r:g}", s, 0.0, experiment="svo", ratio=r, seeds=2)
                for r, s in zip((0.0, 0.5, 1.0, 2.0, 4.0), scores, strict=True)
            ]
        )

    v = by_hypothesis(sweep((30, 10, 5, 12, 25)))[("H3", "low")]
    assert v["verdict"] == "holds" and "at λS/(λC+λE) = 1" in v["why"] and v["seeds"] == 2
    assert by_hypothesis(sweep((30, 20, 10, 8, 5)))[("H3", "low")]["verdict"] == "does not hold"
    # an optimum inside the sweep that the largest ratio matches within the intervals
    assert (
        by_hypothesis(sweep((30, 10, 5, 12, 6)))[("H3", "low")]["verdict"]
        == "holds within CIs only"
    )
    trade = table(
        row("0", 30, 0, experiment="svo", ratio=0.0),
        row("1", 0, 5, experiment="svo", ratio=1.0),
        row("4", 6, 0, experiment="svo", ratio=4.0),
    )  # fewer merge failures, more crashes
    assert by_hypothesis(trade)[("H3", "low")]["verdict"] == "unclear: a trade-off"
    assert by_hypothesis(sweep((5, 20, 10, 8, 6)))[("H3", "low")]["verdict"].startswith("partly")
    (v,) = verdicts(
        sweep((30, 10, 5, 12, 25)), {0: sweep((30, 10, 5, 12, 25)), 1: sweep((30, 20, 10, 8, 5))}
    )
    assert v["per seed"] == "s0 holds · s1 does not hold"


def test_each_level_is_judged_and_missing_groups_are_left_out():
    t = table(
        *[
            row(g, mf, 0, level=lv)
            for lv in ("low", "high")
            for g, mf in (("HV+SC", 2), ("HV+C", 20), ("HV+E", 40))
        ],
        row("AV+C", 3, 1),
    )
    got = by_hypothesis(t)
    assert set(got) == {("H1", "low"), ("H1", "high")}  # H2 lacks AV+SC and AV+E
    md = verdicts_markdown(t)
    assert "### H1" in md and "### H2" not in md and squash(md).count("| holds |") == 2
    assert verdicts_markdown(table(row("AV+C", 3, 1))) == ""


def test_each_seed_gets_its_own_verdict():
    """The pooled table can say "holds" while one seed's episodes alone say otherwise."""
    pooled = table(row("HV+SC", 2, 1), row("HV+C", 20, 1), row("HV+E", 40, 0))
    seed0 = table(
        row("HV+SC", 2, 1, seeds=1), row("HV+C", 20, 1, seeds=1), row("HV+E", 40, 0, seeds=1)
    )
    seed1 = table(
        row("HV+SC", 2, 15, seeds=1), row("HV+C", 20, 1, seeds=1), row("HV+E", 40, 0, seeds=1)
    )
    seed2 = table(row("HV+SC", 2, 1, seeds=1), row("HV+C", 20, 1, seeds=1))  # HV+E not trained yet
    (v,) = verdicts(pooled, {0: seed0, 1: seed1, 2: seed2})
    assert v["verdict"] == "holds" and v["per seed"] == "s0 holds · s1 does not hold"
    md = verdicts_markdown(pooled, {0: seed0, 1: seed1})
    assert "| per seed |" in squash(md) and "s1 does not hold" in md
    assert "per seed" not in verdicts(pooled)[0]  # no seed tables: no column
