"""The results table in the paper's format (REFERENCE §1, Table).

Rows: one per group (setting, network or λS/(λC+λE) ratio) × randomness level.
Columns: crashed C %, merging failed MF %, distance travelled DT m, each with a 95 %
confidence interval over every test episode of every seed (Wilson for the two
proportions, normal for DT), and the numbers of seeds and episodes.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from symco_sumo.errors import SymcoError
from symco_sumo.rollout import mean_ci, wilson_pct

LEVEL_ORDER = {"low": 0, "medium": 1, "high": 2}
GROUP_TITLE = {"settings": "setting", "architectures": "network", "svo": "λS/(λC+λE)"}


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
    for (exp, group, level), g in episodes.groupby(["experiment", "group", "randomness"], sort=False):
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
        row["seeds"] = g["trial_seed"].nunique()
        row["episodes"] = len(g)
        rows.append(row)
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    first_seen = {g: i for i, g in enumerate(dict.fromkeys(episodes["group"]))}
    table["_g"] = table["ratio"] if "ratio" in table else table["group"].map(first_seen)
    table["_g"] = table["_g"].fillna(table["group"].map(first_seen))
    table["_l"] = table["randomness"].map(LEVEL_ORDER)
    table = table.sort_values(["experiment", "_g", "_l"]).drop(columns=["_g", "_l"])
    return table.reset_index(drop=True)


def to_markdown(table: pd.DataFrame) -> str:
    """``value [lo, hi]`` cells, one markdown table per experiment."""
    parts = []
    for exp, t in table.groupby("experiment", sort=False):
        head = [GROUP_TITLE.get(exp, "group"), "randomness", "C %", "MF %", "DT m", "seeds", "episodes"]
        lines = [f"### {exp}", "", "| " + " | ".join(head) + " |",
                 "|" + "|".join("---" for _ in head) + "|"]
        for _, r in t.iterrows():
            cells = [str(r["group"]), r["randomness"]]
            for name, fmt in (("C %", ".1f"), ("MF %", ".1f"), ("DT m", ".0f")):
                lo, hi = r[f"{name} lo"], r[f"{name} hi"]
                ci = f" [{lo:{fmt}}, {hi:{fmt}}]" if not (math.isnan(lo) or math.isnan(hi)) else ""
                cells.append(f"{r[name]:{fmt}}{ci}")
            cells += [str(int(r["seeds"])), str(int(r["episodes"]))]
            lines.append("| " + " | ".join(cells) + " |")
        parts.append("\n".join(lines))
    return "\n\n".join(parts) + "\n"


def write_results(out, *, echo: bool = True) -> pd.DataFrame:
    """Write ``out/results.csv`` and ``out/results.md`` (and print the markdown)."""
    from symco_sumo.files import write_csv, write_text

    out = Path(out)
    episodes = load_episodes(out)
    if episodes.empty:
        raise SymcoError(f"{out}: no evaluated trials (trials/*/eval_*/episodes.csv)")
    table = results_table(episodes)
    write_csv(out / "results.csv", table)
    md = to_markdown(table)
    write_text(out / "results.md", md)
    if echo:
        print(md)
    return table


__all__ = ["load_episodes", "results_table", "to_markdown", "write_results"]
