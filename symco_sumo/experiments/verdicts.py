"""The paper's hypotheses judged from a results table (Toghi et al. 2021, Sec. V-E;
(docs/paper.md, "The paper")).

- **H1** (HV mission): HV+SC fails the merge less often than HV+C and HV+E, without
  crashing more.
- **H2** (AV mission): AV+C and AV+SC are alike, and both do better than AV+E: lower in
  crashes or merge failures, higher in neither.
- **H3** (SVO sweep): too much altruism hurts: the crashed + merge-failed rate is
  lowest at a ratio λS/(λC+λE) inside the sweep, and that optimum is clearly better than
  the sweep's largest ratio (lower in crashes or merge failures, higher in neither).

Every comparison uses the table's 95 % intervals (over all test episodes of all seeds):
``a`` is *clearly* lower than ``b`` when a's upper bound is below b's lower bound; when
only the point estimates differ that way the difference is *within the intervals*.
A hypothesis is judged at each randomness level its groups were tested at; one whose
groups are missing from the table is left out.

The pooled intervals treat every test episode as independent, but episodes of one
training seed share one network, and seeds differ (one seed's HV+E crashed in 0 % of
episodes, another's in 22.5 %). So each verdict is also given per training seed, from
that seed's episodes alone (``per seed``): a pooled "holds" that one seed contradicts is a
verdict to read with care.
"""

from __future__ import annotations

import pandas as pd

from symco_sumo.markdown import table as md_table

LEVELS = ("low", "medium", "high")


def compare(a: pd.Series, b: pd.Series, metric: str) -> str:
    """``"clearly lower"``, ``"clearly higher"``, ``"lower within CIs"``,
    ``"higher within CIs"`` or ``"equal"``: a's ``metric`` against b's."""
    if a[f"{metric} hi"] < b[f"{metric} lo"]:
        return "clearly lower"
    if a[f"{metric} lo"] > b[f"{metric} hi"]:
        return "clearly higher"
    if a[metric] == b[metric]:
        return "equal"
    return "lower within CIs" if a[metric] < b[metric] else "higher within CIs"


def _rows(table: pd.DataFrame, experiment: str, level: str) -> dict[str, pd.Series]:
    t = table[(table["experiment"] == experiment) & (table["randomness"] == level)]
    return {str(r["group"]): r for _, r in t.iterrows()}


def _cell(r: pd.Series, metric: str) -> str:
    return f"{r[metric]:.1f} [{r[f'{metric} lo']:.1f}, {r[f'{metric} hi']:.1f}]"


def judge_h1(r: dict[str, pd.Series]) -> tuple[str, str]:
    """(verdict, why) for H1 from the rows HV+SC, HV+C, HV+E of one level."""
    sc = r["HV+SC"]
    mf = {k: compare(sc, r[f"HV+{k}"], "MF %") for k in ("C", "E")}
    crash = {k: compare(sc, r[f"HV+{k}"], "C %") for k in ("C", "E")}
    why = "HV+SC against " + ", ".join(f"HV+{k}: MF {mf[k]}, C {crash[k]}" for k in ("C", "E"))
    more_crashes = [k for k, v in crash.items() if v == "clearly higher"]
    if more_crashes:
        return (
            "does not hold",
            f"HV+SC crashes clearly more than HV+{' and HV+'.join(more_crashes)}; {why}",
        )
    if all(v == "clearly lower" for v in mf.values()):
        return "holds", why
    if all(v in ("clearly lower", "lower within CIs") for v in mf.values()):
        return "holds within CIs only", why
    return "does not hold", why


def _better(a: pd.Series, b: pd.Series) -> str:
    """``"clearly"``: a is clearly lower than b in crashes or merge failures and clearly
    higher in neither; ``"within CIs"``: the same on point estimates; else ``"no"``."""
    cmp = [compare(a, b, m) for m in ("C %", "MF %")]
    if "clearly higher" not in cmp and "clearly lower" in cmp:
        return "clearly"
    if not any(c.startswith("higher") or c == "clearly higher" for c in cmp) and any(
        "lower" in c for c in cmp
    ):
        return "within CIs"
    return "no"


def judge_h2(r: dict[str, pd.Series]) -> tuple[str, str]:
    """(verdict, why) for H2 from the rows AV+C, AV+SC, AV+E of one level."""
    c, sc, e = r["AV+C"], r["AV+SC"], r["AV+E"]
    unlike = [m for m in ("MF %", "C %") if compare(c, sc, m).startswith("clearly")]
    better = {k: _better(x, e) for k, x in (("AV+C", c), ("AV+SC", sc))}
    why = "; ".join(f"{k} better than AV+E: {v}" for k, v in better.items())
    why = (
        f"AV+C and AV+SC differ clearly in {' and '.join(unlike)}; "
        if unlike
        else "AV+C and AV+SC alike (intervals overlap); "
    ) + why
    if not unlike and all(v == "clearly" for v in better.values()):
        return "holds", why
    if not unlike and all(v in ("clearly", "within CIs") for v in better.values()):
        return "holds within CIs only", why
    return "does not hold", why


def judge_h3(rows: pd.DataFrame) -> tuple[str, str]:
    """(verdict, why) for H3 from one level's rows of the SVO sweep (one per ratio)."""
    rows = rows.sort_values("ratio")
    score = rows["C %"] + rows["MF %"]
    best = rows.loc[score.idxmin()]
    ratios = list(rows["ratio"])
    at = f"lowest C % + MF % = {score.min():.1f} at λS/(λC+λE) = {best['ratio']:g}"
    if best["ratio"] == ratios[-1]:
        return "does not hold", f"{at}, the sweep's largest ratio: more altruism kept helping"
    if best["ratio"] == ratios[0]:
        return "partly: no sympathy is best", f"{at}, the sweep's smallest ratio"
    # too much altruism must *hurt*: the optimum against the largest ratio, by intervals
    last = rows.iloc[-1]
    why = (
        f"{at}, inside the sweep ({ratios[0]:g}–{ratios[-1]:g}); at the largest: {score.iloc[-1]:.1f} "
        f"(C {compare(best, last, 'C %')}, MF {compare(best, last, 'MF %')} at the optimum)"
    )
    better = _better(best, last)
    if better == "clearly":
        return "holds", why
    if better == "within CIs":
        return "holds within CIs only", why
    return "unclear: a trade-off", why


def verdicts(table: pd.DataFrame, per_seed: dict[int, pd.DataFrame] | None = None) -> list[dict]:
    """One dict per hypothesis × level: hypothesis, randomness, verdict, why, seeds, the
    numbers compared (``"<group> <metric>"`` cells) and, given ``per_seed`` (training seed
    -> that seed's results table), each seed's own verdict (``per seed``)."""
    out = []
    for level in LEVELS:
        r = _rows(table, "settings", level)
        for h, groups, judge in (
            ("H1", ("HV+SC", "HV+C", "HV+E"), judge_h1),
            ("H2", ("AV+C", "AV+SC", "AV+E"), judge_h2),
        ):
            if all(g in r for g in groups):
                verdict, why = judge(r)
                cells = {f"{g} {m}": _cell(r[g], m) for g in groups for m in ("MF %", "C %")}
                seeds = min(int(r[g]["seeds"]) for g in groups)
                out.append(
                    {
                        "hypothesis": h,
                        "randomness": level,
                        "verdict": verdict,
                        "why": why,
                        "seeds": seeds,
                        **cells,
                    }
                )
        svo = table[(table["experiment"] == "svo") & (table["randomness"] == level)]
        if "ratio" in svo and svo["ratio"].nunique() >= 3:
            verdict, why = judge_h3(svo)
            out.append(
                {
                    "hypothesis": "H3",
                    "randomness": level,
                    "verdict": verdict,
                    "why": why,
                    "seeds": int(svo["seeds"].min()),
                    **{
                        f"{r['ratio']:g} C+MF %": f"{r['C %'] + r['MF %']:.1f}"
                        for _, r in svo.iterrows()
                    },
                }
            )
    if per_seed:  # each seed's own verdicts, where its episodes cover the groups compared
        by_seed = {
            seed: {(v["hypothesis"], v["randomness"]): v["verdict"] for v in verdicts(t)}
            for seed, t in sorted(per_seed.items())
        }
        for row in out:
            key = (row["hypothesis"], row["randomness"])
            row["per seed"] = " · ".join(
                f"s{seed} {v[key]}" for seed, v in by_seed.items() if key in v
            )
    return out


def verdicts_markdown(table: pd.DataFrame, per_seed: dict[int, pd.DataFrame] | None = None) -> str:
    """The verdicts as markdown, one table per hypothesis; empty when none can be judged."""
    rows = verdicts(table, per_seed)
    if not rows:
        return ""
    parts = [
        "## Verdicts",
        "",
        "Intervals are 95 % over all test episodes of all seeds; "
        "'clearly' means the intervals do not overlap (symco_sumo/experiments/verdicts.py). "
        "`per seed`: the same rules on each training seed's episodes alone (seeds differ more "
        "than the pooled intervals say).",
    ]
    for h in ("H1", "H2", "H3"):
        hrows = [r for r in rows if r["hypothesis"] == h]
        if not hrows:
            continue
        cols = [
            k
            for k in hrows[0]
            if k not in ("hypothesis", "randomness", "verdict", "why", "seeds", "per seed")
        ]
        head = [
            "randomness",
            "verdict",
            *cols,
            "seeds",
            *(["per seed"] if "per seed" in hrows[0] else []),
            "why",
        ]
        parts += [
            "",
            f"### {h}",
            "",
            md_table([{k: str(r.get(k, "")) for k in head} for r in hrows], head),
        ]
    return "\n".join(parts) + "\n"


__all__ = ["compare", "judge_h1", "judge_h2", "judge_h3", "verdicts", "verdicts_markdown"]
