"""The results table in the paper's format (Toghi et al. 2021, Table I).

Rows: one per group (setting, network or λS/(λC+λE) ratio) × randomness level.
Columns: crashed C %, merging failed MF %, distance travelled DT m, each with a 95 %
confidence interval over every test episode of every seed (Wilson for the two
proportions, normal for DT); the spread over training seeds (``C % per seed``,
``MF % per seed``: each seed's rate, in seed order); and the numbers of seeds and episodes.

:func:`terms_table` gives the mean raw reward terms of the same rows (why one setting beats
another); :func:`checks_table` what each trial's validation checks saw and which one it
deployed; :func:`cost_table` the wall time of every finished trial (training and evaluation).
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from symco_sumo.errors import SymcoError
from symco_sumo.markdown import table as md_table
from symco_sumo.rollout import RAW_TERMS, TERM_COLUMNS, mean_ci, wilson_pct

LEVEL_ORDER = {"low": 0, "medium": 1, "high": 2}
GROUP_TITLE = {"settings": "setting", "architectures": "network", "svo": "λS/(λC+λE)"}
# groups in the order the experiments define them (settings: HV then AV, E C S SC;
# architectures: the paper's networks, then the occupancy grid); others as first seen
GROUP_ORDER = (
    *(f"{m}+{s}" for m in ("HV", "AV") for s in ("E", "C", "S", "SC")),
    "conv3d",
    "mnih2013",
    "egorov2016",
    "toghi2021",
    "occupancy_mlp",
)
# the paper's architecture table (Toghi et al. 2021, Table I): network -> level -> (C %, MF %, DT m)
PAPER_ARCHITECTURES = {
    "conv3d": {"low": (3.3, 0.2, 334), "medium": (2.4, 0.4, 373), "high": (4.8, 1.0, 351)},
    "mnih2013": {"low": (9.6, 7.2, 350), "medium": (41.2, 41.2, 240), "high": (12.9, 10.8, 344)},
    "egorov2016": {"low": (19.7, 9.0, 312), "medium": (7.3, 1.7, 366), "high": (18.9, 8.4, 313)},
    "toghi2021": {"low": (6.2, 0.0, 288), "medium": (65.2, 65.2, 304), "high": (78.9, 31.4, 212)},
}


def load_episodes(out) -> pd.DataFrame:
    """Every complete ``trials/*/eval_*/episodes.csv`` under ``out``, concatenated."""
    files = sorted(Path(out).glob("trials/*/eval_*/episodes.csv"))
    files = [f for f in files if not f.parent.name.endswith(".part")]
    if not files:
        return pd.DataFrame()
    frames = []
    for f in files:
        df = pd.read_csv(f)
        df["trial"] = f.parent.parent.name
        df["trial_dir"] = str(f.parent.parent)
        df["group"] = df["group"].astype(str)
        frames.append(df)
    return pd.concat(frames, ignore_index=True)


def results_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Tidy table: one row per experiment × group × randomness."""
    rows = []
    for (exp, group, level), g in episodes.groupby(
        ["experiment", "group", "randomness"], sort=False
    ):
        c = wilson_pct(g["crashed"].astype(float))
        mf = wilson_pct(g["merge_failed"].astype(float))
        dt = mean_ci(g["distance_travelled_m"].astype(float))
        row = {"experiment": exp, "group": group, "randomness": level}
        if "ratio" in g and g["ratio"].notna().any():
            row["ratio"] = float(g["ratio"].iloc[0])
        for name, (v, lo, hi) in (("C %", c), ("MF %", mf), ("DT m", dt)):
            row[name] = v
            row[f"{name} lo"] = lo
            row[f"{name} hi"] = hi
        for name, col in (("C %", "crashed"), ("MF %", "merge_failed")):
            per_seed = 100 * g[col].astype(float).groupby(g["trial_seed"]).mean()
            row[f"{name} per seed"] = " / ".join(f"{v:.1f}" for v in per_seed.sort_index())
        row["seeds"] = g["trial_seed"].nunique()
        row["episodes"] = len(g)
        rows.append(row)
    return _in_order(pd.DataFrame(rows), episodes)


def _in_order(table: pd.DataFrame, episodes: pd.DataFrame) -> pd.DataFrame:
    """Rows by experiment, then group (ratio, or :data:`GROUP_ORDER`, or first seen), then level."""
    if table.empty:
        return table
    first_seen = {g: i for i, g in enumerate(dict.fromkeys([*GROUP_ORDER, *episodes["group"]]))}
    table["_g"] = table["ratio"] if "ratio" in table else table["group"].map(first_seen)
    table["_g"] = table["_g"].fillna(table["group"].map(first_seen))
    table["_l"] = table["randomness"].map(LEVEL_ORDER)
    table = table.sort_values(["experiment", "_g", "_l"]).drop(columns=["_g", "_l"])
    return table.reset_index(drop=True)


def terms_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Mean raw reward terms (``return_<term>`` of :func:`symco_sumo.rollout.run_episodes`:
    unweighted episode sums, mean over the AVs) per experiment × group × randomness, over
    the test episodes that recorded them (evaluations made before the columns existed are
    left out; ``seeds`` and ``episodes`` say what each row pools). Empty when none did."""
    if not set(TERM_COLUMNS) <= set(episodes.columns):
        return pd.DataFrame()
    have = episodes.dropna(subset=list(TERM_COLUMNS))
    rows = []
    for (exp, group, level), g in have.groupby(["experiment", "group", "randomness"], sort=False):
        row = {"experiment": exp, "group": group, "randomness": level}
        if "ratio" in g and g["ratio"].notna().any():
            row["ratio"] = float(g["ratio"].iloc[0])
        row.update({t: float(g[c].mean()) for t, c in zip(RAW_TERMS, TERM_COLUMNS, strict=True)})
        row["seeds"] = g["trial_seed"].nunique()
        row["episodes"] = len(g)
        rows.append(row)
    return _in_order(pd.DataFrame(rows), episodes)


def terms_markdown(terms: pd.DataFrame) -> str:
    """One markdown table per experiment of :func:`terms_table`."""
    parts = [
        "## Reward terms\n\nMean over test episodes of each raw reward term (before the λ "
        "weights), summed over the episode's steps and averaged over the AVs "
        "(symco_sumo/reward.py): `egoistic` = speed + collision + lane change + accel change "
        "+ mission; `cooperative` = the allies' speed utilities and merge reward; `sympathetic` "
        "= the humans' merge reward and speed utility over distance. An AV is paid "
        "λE·egoistic + λC·cooperative + λS·sympathetic, but every term is measured in every "
        "setting, so a row shows what its AVs did to the humans whatever they were paid for. "
        "Test episodes evaluated before the terms were recorded are left out (a trial copied "
        "or kept from such a run has no row here); `seeds` and `episodes` say what each row pools."
    ]
    for exp, t in terms.groupby("experiment", sort=False):
        head = [GROUP_TITLE.get(exp, "group"), "randomness", *RAW_TERMS, "seeds", "episodes"]
        rows = [
            [
                str(r["group"]),
                r["randomness"],
                *(f"{r[k]:.2f}" for k in RAW_TERMS),
                str(int(r["seeds"])),
                str(int(r["episodes"])),
            ]
            for _, r in t.iterrows()
        ]
        parts.append(f"### {exp}\n\n" + md_table(pd.DataFrame(rows, columns=head)))
    return "\n\n".join(parts) + "\n"


def to_markdown(table: pd.DataFrame) -> str:
    """``value [lo, hi]`` cells, one markdown table per experiment."""
    parts = []
    for exp, t in table.groupby("experiment", sort=False):
        paper = exp == "architectures"  # the paper's row beside ours
        head = [
            GROUP_TITLE.get(exp, "group"),
            "randomness",
            "C %",
            "MF %",
            "DT m",
            "C % per seed",
            "MF % per seed",
            "seeds",
            "episodes",
        ] + (["paper C / MF / DT"] if paper else [])
        rows = []
        for _, r in t.iterrows():
            cells = [str(r["group"]), r["randomness"]]
            for name, fmt in (("C %", ".1f"), ("MF %", ".1f"), ("DT m", ".0f")):
                lo, hi = r[f"{name} lo"], r[f"{name} hi"]
                ci = f" [{lo:{fmt}}, {hi:{fmt}}]" if not (math.isnan(lo) or math.isnan(hi)) else ""
                cells.append(f"{r[name]:{fmt}}{ci}")
            cells += [
                r["C % per seed"],
                r["MF % per seed"],
                str(int(r["seeds"])),
                str(int(r["episodes"])),
            ]
            if paper:
                ref = PAPER_ARCHITECTURES.get(str(r["group"]), {}).get(r["randomness"])
                cells.append(f"{ref[0]:g} / {ref[1]:g} / {ref[2]:g}" if ref else "—")
            rows.append(cells)
        parts.append(f"### {exp}\n\n" + md_table(pd.DataFrame(rows, columns=head)))
    return "\n\n".join(parts) + "\n"


TRAIN_TAIL = 100  # checks_table: the last training episodes summarised


def checks_table(out) -> pd.DataFrame:
    """One row per finished trial from its committed ``train/validation_log.csv``: how many
    validation checks it ran (``full``: not stopped by the screen), the first full check at
    the learning benchmark's bar (crashed and merge failed <= 5 %), the check it deployed
    (the trainer's own rule, :func:`symco_sumo.training.selection.replaces_best`, replayed
    over the log) with its validation rates, the crashed and merged rates of its last
    :data:`TRAIN_TAIL` training episodes (exploring, ε-greedy) and its test rates at low
    randomness, so a seed that never learned shows as one. Empty when no trial has a log."""
    from symco_sumo.files import read_json
    from symco_sumo.training.selection import (
        COMPETENT_CRASHED,
        COMPETENT_MERGE_FAILED,
        replaces_best,
        validation_score,
    )

    rows = []
    for done in sorted(Path(out).glob("trials/*/DONE.json")):
        log = done.parent / "train" / "validation_log.csv"
        if not log.exists():
            continue
        v = pd.read_csv(log)
        if v.empty:
            continue
        rec = read_json(done, "trial record")
        screened = (
            v["screened"].astype(bool) if "screened" in v else pd.Series(False, index=v.index)
        )
        full = v[~screened]
        bar = full[
            (full["crashed"] <= COMPETENT_CRASHED)
            & (full["merge_failed"] <= COMPETENT_MERGE_FAILED)
        ]
        best = None
        for r in v.assign(screened=screened).to_dict("records"):
            r["score"] = list(validation_score([r]))  # a log row holds its check's means
            if replaces_best(r, best):
                best = r
        assert best is not None  # v has rows: replaces_best takes the first
        row = {
            "trial": done.parent.name,
            "group": str(rec.get("group")),
            "checks": len(v),
            "full checks": len(full),
            "competent at episode": int(bar["episode"].iloc[0]) if len(bar) else None,
            "deployed episode": int(best["episode"]),
            "deployed val C %": 100 * best["crashed"],
            "deployed val MF %": 100 * best["merge_failed"],
            "deployed val episodes": int(best["episodes"]),
        }
        train = done.parent / "train" / "train_log.csv"
        if train.exists():  # what the exploring AVs did at the end of training
            tail = pd.read_csv(train).tail(TRAIN_TAIL)
            row |= {
                "train last C %": 100 * tail["crashed"].astype(float).mean(),
                "train last merged %": 100 * tail["merged"].astype(float).mean(),
            }
        low = done.parent / "eval_low" / "episodes.csv"
        if low.exists():
            e = pd.read_csv(low)
            row |= {
                "test low C %": 100 * e["crashed"].astype(float).mean(),
                "test low MF %": 100 * e["merge_failed"].astype(float).mean(),
            }
        rows.append(row)
    return pd.DataFrame(rows)


def checks_markdown(checks: pd.DataFrame) -> str:
    """:func:`checks_table` as one markdown table."""
    from symco_sumo.training.selection import COMPETENT_CRASHED, COMPETENT_MERGE_FAILED

    head = list(checks.columns)
    lines = [
        "## Validation checks",
        "",
        "Per trial: its validation checks (every 10 episodes; a check stops after 10 episodes "
        f"when those already fail, else plays 50), the first full check with crashed ≤ "
        f"{COMPETENT_CRASHED:.0%} and merge failed ≤ {COMPETENT_MERGE_FAILED:.0%} (the learning "
        "benchmark's bar), the check it deployed (the "
        "trainer's rule: the lowest crashed + merge failed rate, a full check before a screened "
        f"one), what its last {TRAIN_TAIL} training episodes did (exploring: crashed, and merged "
        "before any crash) and its test rates at low randomness (200 episodes).",
        "",
    ]

    def cell(k: str, x) -> str:
        if isinstance(x, float):
            return "—" if math.isnan(x) else (f"{x:.0f}" if k.endswith("episode") else f"{x:.1f}")
        return "—" if x is None else str(x)

    rows = [{k: cell(k, r[k]) for k in head} for r in checks.to_dict("records")]
    return "\n".join(lines) + "\n" + md_table(rows, head) + "\n"


PAPER_HOURS = (
    33.0  # Toghi et al. 2021, Sec. V-B: one 15,000-episode training run on a V100 + Xeon 6126
)
PAPER_EPISODES = 15_000


def cost_table(out) -> pd.DataFrame:
    """Wall time of every finished trial (``DONE.json``): training minutes summed over
    resumes (the trainer's ``timing.json``) and evaluation minutes over its levels."""
    from symco_sumo.experiments.grid import train_seconds
    from symco_sumo.files import read_json

    rows = []
    for done in sorted(Path(out).glob("trials/*/DONE.json")):
        rec = read_json(done, "trial record")
        train_s = rec.get("train_s")
        if train_s is None:  # trials finished before train_s was recorded
            train_s = train_seconds(done.parent / "train")
        eval_s = (
            sum(rec["eval_s"].values())
            if "eval_s" in rec
            else (rec["wall_s"] - train_s if train_s is not None else None)
        )  # one-invocation trials
        rows.append(
            {
                "trial": done.parent.name,
                "experiment": rec.get("experiment"),
                "group": str(rec.get("group")),
                "train_episodes": rec.get("train_episodes"),
                "train_min": None if train_s is None else train_s / 60,
                "eval_min": None if eval_s is None else eval_s / 60,
                "finished": rec.get("finished"),
                # a finished run of another folder copied in (grid.reuse_trials): no new cost
                "reused_from": (rec.get("reused_from") or {}).get("dir"),
            }
        )
    table = pd.DataFrame(rows)
    if not table.empty:
        table["total_min"] = table["train_min"] + table["eval_min"]
    return table


def cost_markdown(cost: pd.DataFrame) -> str:
    """Per-trial minutes, their sum, and the paper's cost for the same episodes."""
    reused = (
        cost["reused_from"].notna() if "reused_from" in cost else pd.Series(False, index=cost.index)
    )
    rows = [
        {
            "trial": f"{r['trial']}" + (f" (run once, in {r['reused_from']})" if copy else ""),
            "train episodes": str(r["train_episodes"]),
            "train min": f"{r['train_min']:.1f}",
            "eval min": f"{r['eval_min']:.1f}",
            "total min": f"{r['total_min']:.1f}",
        }
        for (_, r), copy in zip(cost.iterrows(), reused, strict=True)
    ]
    lines = [md_table(rows, ["trial", "train episodes", "train min", "eval min", "total min"])]
    own = cost[~reused]
    total_h = own["total_min"].sum() / 60
    episodes = own["train_episodes"].sum()
    paper_h = PAPER_HOURS * episodes / PAPER_EPISODES
    if reused.any():
        lines += [
            "",
            f"{int(reused.sum())} trials are the same runs as trials of another folder and were "
            "copied from it; the sums below leave them out.",
        ]
    if own.empty:
        return "\n".join(lines) + "\n"
    lines += [
        "",
        f"{len(own)} trials, {episodes} training episodes: **{total_h:.1f} h** of one core "
        f"(mean {own['total_min'].mean():.1f} min a trial). At the paper's {PAPER_HOURS:g} h per "
        f"{PAPER_EPISODES:,} episodes on a V100, the same episodes would take {paper_h:.1f} h; the paper "
        f"trained {PAPER_EPISODES:,} episodes a run, {PAPER_HOURS:g} h a trial.",
    ]
    return "\n".join(lines) + "\n"


def reproduction_cost(dirs) -> pd.DataFrame:
    """One row per experiment folder and a total: trials, how many were trained there
    (the rest copied with ``--reuse``), training episodes and hours of one core of the
    trials trained there, so a run two folders share is counted once."""
    rows = []
    for d in dirs:
        cost = cost_table(d)
        if cost.empty:
            raise SymcoError(f"{d}: no finished trials (trials/*/DONE.json)")
        own = cost[cost["reused_from"].isna()]
        exp = cost["experiment"].dropna()
        rows.append(
            {
                "experiment": str(exp.iloc[0]) if len(exp) else Path(d).name,
                "folder": str(d),
                "trials": len(cost),
                "trained here": len(own),
                "training episodes": int(own["train_episodes"].sum()),
                "core h": own["total_min"].sum() / 60,
            }
        )
    table = pd.DataFrame(rows)
    total = {
        "experiment": "all",
        "folder": "",
        "trials": table["trials"].sum(),
        "trained here": table["trained here"].sum(),
        "training episodes": table["training episodes"].sum(),
        "core h": table["core h"].sum(),
    }
    return pd.concat([table, pd.DataFrame([total])], ignore_index=True)


def reproduction_cost_markdown(costs: pd.DataFrame, cores: int = 2) -> str:
    """:func:`reproduction_cost` as markdown, beside the paper's cost for the same trials."""
    rows = []
    for r in costs.to_dict("records"):
        bold = "**" if r["experiment"] == "all" else ""
        rows.append(
            {
                "experiment": f"{bold}{r['experiment']}{bold}",
                "folder": r["folder"],
                "trials": str(r["trials"]),
                "trained there": str(r["trained here"]),
                "training episodes": f"{r['training episodes']:,}",
                "hours of one core": f"{bold}{r['core h']:.1f}{bold}",
            }
        )
    lines = [md_table(rows)]
    total = costs.iloc[-1]
    lines += [
        "",
        f"{total['trained here']} trainings of {total['trials']} trials: {total['core h']:.1f} h of one core, "
        f"{total['core h'] / cores:.1f} h of wall time with {cores} trials at a time on a {cores}-core machine. "
        f"The paper trained {PAPER_EPISODES:,} episodes a trial, {PAPER_HOURS:g} h each on a V100: the same "
        f"{total['trained here']} trainings would take {PAPER_HOURS * total['trained here']:.0f} h there.",
    ]
    return "\n".join(lines) + "\n"


def write_results(out, *, echo: bool = True) -> pd.DataFrame:
    """Write ``out/results.csv`` and ``out/results.md`` (and print the markdown), the
    hypotheses' verdicts (``verdicts.md``), the reward terms (``terms.csv``, ``terms.md``,
    when the evaluations recorded them), the validation checks (``checks.csv``,
    ``checks.md``) and the trials' cost (``cost.csv``, ``cost.md``)."""
    from symco_sumo.experiments.verdicts import verdicts_markdown
    from symco_sumo.files import write_csv, write_text

    out = Path(out)
    episodes = load_episodes(out)
    if episodes.empty:
        raise SymcoError(f"{out}: no evaluated trials (trials/*/eval_*/episodes.csv)")
    table = results_table(episodes)
    write_csv(out / "results.csv", table)
    md = to_markdown(table)
    write_text(out / "results.md", md)
    per_seed = {int(k): results_table(g) for k, g in episodes.groupby("trial_seed")}
    verdicts = verdicts_markdown(table, per_seed)
    if verdicts:
        write_text(out / "verdicts.md", verdicts)
    terms = terms_table(episodes)
    if not terms.empty:
        write_csv(out / "terms.csv", terms)
        write_text(out / "terms.md", terms_markdown(terms))
    checks = checks_table(out)
    if not checks.empty:
        write_csv(out / "checks.csv", checks)
        write_text(out / "checks.md", checks_markdown(checks))
    cost = cost_table(out)
    if not cost.empty and cost["total_min"].notna().all():
        write_csv(out / "cost.csv", cost)
        write_text(out / "cost.md", cost_markdown(cost))
    if echo:
        print(md)
        if verdicts:
            print(verdicts)
    return table


__all__ = [
    "checks_markdown",
    "checks_table",
    "cost_markdown",
    "cost_table",
    "load_episodes",
    "results_table",
    "terms_markdown",
    "terms_table",
    "to_markdown",
    "write_results",
]
