"""The paper's figures from an experiment directory (PNG and PDF in ``OUT/figures/``).

Each figure is drawn only when its data exists:

- ``trajectories``: sampled mission-vehicle trajectories (x, y) per group, from FCD.
- ``distance``: distance travelled per group and randomness level, with 95 % CIs.
- ``guide_speed``: speed of the guide AV (the AV nearest behind the mission vehicle at
  the first FCD step) over time; for the SVO sweep the highest vs the lowest ratio.
- ``training``: rolling training return and merge rate per group (train_log.csv).
- ``svo``: crashed / merging failed / distance travelled vs λS/(λC+λE).
"""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from symco_sumo.experiments.grid import is_done
from symco_sumo.experiments.tables import GROUP_ORDER, LEVEL_ORDER, load_episodes, results_table
from symco_sumo.files import atomic_write


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _savefig(fig, ext: str, meta: dict, f) -> None:
    fig.savefig(f, dpi=120, bbox_inches="tight", format=ext, metadata=meta)


def _level_key(level: str) -> Any:
    """Sort key of a randomness level: its place in LEVEL_ORDER (None for another)."""
    return LEVEL_ORDER.get(level)


def _save(fig, out: Path, name: str) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()  # side-by-side panels: no y label over its neighbour's ticks
    paths = []
    for ext in ("png", "pdf"):
        p = out / f"{name}.{ext}"
        # no creation date in the PDF: the same results give the same bytes (a replot of
        # committed results leaves git clean)
        meta = {"CreationDate": None} if ext == "pdf" else {}
        atomic_write(p, functools.partial(_savefig, fig, ext, meta), binary=True)
        paths.append(p)
    _plt().close(fig)
    return paths


def _trials(out: Path) -> list[dict]:
    trials = []
    for p in sorted(out.glob("trials/*/trial.json")):
        t = json.loads(p.read_text())
        t["dir"] = str(p.parent)  # the directory may have moved since
        t["group"] = str(t["group"])
        trials.append(t)
    return trials


def _groups(trials: list[dict]) -> list[str]:
    if trials and all("ratio" in t for t in trials):
        return [
            str(g)
            for g in dict.fromkeys(t["group"] for t in sorted(trials, key=lambda t: t["ratio"]))
        ]
    seen = list(dict.fromkeys(t["group"] for t in trials))
    return [g for g in GROUP_ORDER if g in seen] + [g for g in seen if g not in GROUP_ORDER]


def _label(trials: list[dict], group: str) -> str:
    return f"λS/(λC+λE) = {group}" if trials and all("ratio" in t for t in trials) else str(group)


def _fcd_files(trial: dict) -> list[Path]:
    d = Path(trial["dir"]) / "eval_low" / "fcd"
    return sorted(
        p for p in d.glob("episode_*") if p.name.endswith((".xml", ".xml.gz", ".csv", ".parquet"))
    )


def _read(path: Path) -> pd.DataFrame:
    from symco_sumo.fcd import read_fcd

    if path.suffix == ".csv":
        return pd.read_csv(path)
    if path.suffix == ".parquet":
        return pd.read_parquet(path)
    return read_fcd(path)


def _first_seed(trials: list[dict], group: str) -> dict | None:
    cands = [t for t in trials if t["group"] == group and _fcd_files(t)]
    return min(cands, key=lambda t: t["seed"]) if cands else None


def fig_trajectories(trials, figdir: Path) -> list[Path]:
    first = {g: t for g in _groups(trials) if (t := _first_seed(trials, g))}
    groups = list(first)
    if not groups:
        return []
    plt = _plt()
    fig, axes = plt.subplots(
        len(groups), 1, figsize=(8, 1.6 * len(groups) + 0.6), sharex=True, squeeze=False
    )
    for ax, g in zip(axes[:, 0], groups, strict=True):
        for path in _fcd_files(first[g]):
            df = _read(path)
            m = df[df["type"].astype(str).str.startswith("mission")].sort_values("time")
            if len(m):
                ax.plot(m["x"], m["y"], lw=1.2, alpha=0.8)
                ax.plot(m["x"].iloc[-1], m["y"].iloc[-1], "k.", ms=4)
        ax.set_ylabel("y [m]")
        ax.set_title(_label(trials, g), fontsize=9, loc="left")
    axes[-1, 0].set_xlabel("x [m]")
    fig.suptitle("Mission vehicle trajectories (low randomness test episodes)")
    return _save(fig, figdir, "trajectories")


def fig_distance(table: pd.DataFrame, figdir: Path) -> list[Path]:
    if table.empty:
        return []
    plt = _plt()
    groups = list(dict.fromkeys(table["group"]))
    levels = sorted(table["randomness"].unique(), key=_level_key)
    width = 0.8 / len(levels)
    fig, ax = plt.subplots(figsize=(max(5, 1.1 * len(groups) + 2), 3.6))
    x = np.arange(len(groups))
    for i, lv in enumerate(levels):
        t = table[table["randomness"] == lv].set_index("group").reindex(groups)
        err = np.vstack([t["DT m"] - t["DT m lo"], t["DT m hi"] - t["DT m"]])
        ax.bar(
            x + (i - (len(levels) - 1) / 2) * width,
            t["DT m"],
            width,
            yerr=np.nan_to_num(err),
            capsize=3,
            label=f"{lv} randomness",
        )
    ax.set_xticks(x, groups)
    ax.set_ylabel("distance travelled [m]")
    ax.legend(fontsize=8)
    ax.set_title("Average distance travelled per vehicle (95 % CI)")
    return _save(fig, figdir, "distance")


def guide_av_speed(df: pd.DataFrame) -> pd.DataFrame | None:
    """Speed over time of the AV nearest behind the mission vehicle at the first step."""
    types = df["type"].astype(str)
    mission = df[types.str.startswith("mission")]
    if mission.empty:
        return None
    t0 = mission["time"].min()
    m0 = mission[mission["time"] == t0].iloc[0]
    avs = df[(types == "AV") & (df["time"] == t0)]
    if avs.empty:
        return None
    behind = avs[avs["x"] < m0["x"]]
    pool = behind if len(behind) else avs
    guide = pool.loc[(np.hypot(pool["x"] - m0["x"], pool["y"] - m0["y"])).idxmin(), "id"]
    return df[df["id"] == guide].sort_values("time")[["time", "speed"]]


def fig_guide_speed(trials, figdir: Path) -> list[Path]:
    """The guide AV's speed over the first low-randomness test episodes of each group's
    lowest seed (the first episode bold); one panel per mission vehicle when the groups
    have both (the settings grid); the SVO sweep compares its largest and smallest ratio
    (strongly vs weakly sympathetic)."""
    first = {g: t for g in _groups(trials) if (t := _first_seed(trials, g))}
    groups = list(first)
    if trials and all("ratio" in t for t in trials) and len(groups) > 2:
        groups = [groups[-1], groups[0]]  # strongly vs weakly sympathetic
    if not groups:
        return []
    mission = {g: first[g].get("mission", "hv") for g in groups}
    panels = list(dict.fromkeys(mission[g] for g in groups))
    plt = _plt()
    fig, axes = plt.subplots(
        1,
        len(panels),
        figsize=(7 * len(panels) if len(panels) > 1 else 7, 3.6),
        sharey=True,
        squeeze=False,
    )
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    drawn = False
    for ax, panel in zip(axes[0], panels, strict=True):
        for i, g in enumerate(g for g in groups if mission[g] == panel):
            label = _label(trials, g)
            for j, path in enumerate(_fcd_files(first[g])):
                s = guide_av_speed(_read(path))
                if s is None:
                    continue
                ax.plot(
                    s["time"] - s["time"].iloc[0],
                    s["speed"],
                    color=colors[i % len(colors)],
                    alpha=0.9 if j == 0 else 0.35,
                    lw=1.5 if j == 0 else 0.8,
                    label=label if j == 0 else None,
                )
                drawn = True
        ax.set_xlabel("time [s]")
        ax.legend(fontsize=8)
        if len(panels) > 1:
            ax.set_title(f"{panel.upper()} mission vehicle", fontsize=9)
    if not drawn:
        plt.close(fig)
        return []
    axes[0, 0].set_ylabel("guide AV speed [m/s]")
    fig.suptitle("Speed profile of the guide AV (low randomness; first test episode bold)")
    return _save(fig, figdir, "guide_speed")


def training_logs(trials) -> dict[str, list[pd.DataFrame]]:
    """group -> the train logs of its finished trials; an unfinished trial's log is left
    out, as it would end the group's mean curve early."""
    logs: dict[str, list[pd.DataFrame]] = {}
    for t in trials:
        p = Path(t["dir"]) / "train" / "train_log.csv"
        if p.exists() and is_done(t):
            df = pd.read_csv(p)
            if len(df):
                logs.setdefault(t["group"], []).append(df)
    return logs


def fig_training(trials, figdir: Path, window: int = 50) -> list[Path]:
    """Rolling return and merge rate of each group's finished trials."""
    logs = training_logs(trials)
    if not logs:
        return []
    plt = _plt()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    for g in [g for g in _groups(trials) if g in logs]:
        runs = logs[g]
        w = max(1, min(window, min(len(r) for r in runs) // 5 or 1))
        ret = pd.concat(
            [r.set_index("episode")["return"].rolling(w, min_periods=1).mean() for r in runs],
            axis=1,
        ).mean(axis=1)
        merge = pd.concat(
            [
                r.set_index("episode")["merged"].astype(float).rolling(w, min_periods=1).mean()
                for r in runs
            ],
            axis=1,
        ).mean(axis=1)
        a1.plot(ret.index, ret.values, label=str(g))
        a2.plot(merge.index, 100 * merge.values, label=str(g))
    a1.set_xlabel("episode")
    a1.set_ylabel("return (rolling mean)")
    a2.set_xlabel("episode")
    a2.set_ylabel("merged % (rolling mean)")
    a1.legend(fontsize=8)
    fig.suptitle("Training curves")
    return _save(fig, figdir, "training")


def fig_svo(table: pd.DataFrame, figdir: Path) -> list[Path]:
    if table.empty or "ratio" not in table:
        return []
    t = table[table["experiment"] == "svo"].dropna(subset=["ratio"])
    if t["ratio"].nunique() < 2:
        return []
    plt = _plt()
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
    for lv in sorted(t["randomness"].unique(), key=_level_key):
        d = t[t["randomness"] == lv].sort_values("ratio")
        for ax, name in zip(axes, ("C %", "MF %", "DT m"), strict=True):
            ax.errorbar(
                d["ratio"],
                d[name],
                yerr=np.nan_to_num(
                    np.vstack([d[name] - d[f"{name} lo"], d[f"{name} hi"] - d[name]])
                ),
                marker="o",
                capsize=3,
                label=f"{lv}",
            )
    for ax, name in zip(
        axes, ("crashed %", "merging failed %", "distance travelled [m]"), strict=True
    ):
        ax.set_xlabel("λS / (λC + λE)")
        ax.set_ylabel(name)
    axes[0].legend(title="randomness", fontsize=8)
    fig.suptitle("Metrics vs social value orientation")
    return _save(fig, figdir, "svo")


def make_figures(out) -> list[Path]:
    """Every figure whose data exists under ``out``; returns the files written."""
    out = Path(out)
    figdir = out / "figures"
    trials = _trials(out)
    episodes = load_episodes(out)
    table = results_table(episodes) if not episodes.empty else pd.DataFrame()
    paths: list[Path] = []
    paths += fig_trajectories(trials, figdir)
    paths += fig_distance(table, figdir)
    paths += fig_guide_speed(trials, figdir)
    paths += fig_training(trials, figdir)
    paths += fig_svo(table, figdir)
    return paths


__all__ = ["guide_av_speed", "make_figures"]
