"""A benchmark folder's tables and figures, from its ``episodes.csv`` alone (``symco
plot`` remakes them; docs/benchmark.md):

- ``policies.csv``: each policy over the whole suite — crashed %, merge failed %,
  episodes with a TTC conflict % (Wilson 95 % intervals), HV hard brakes per episode, HV
  time loss, throughput and time to merge (normal 95 % intervals), and the seconds its
  cells took;
- ``paired.csv``: each policy against the reference on the same episodes (same cell,
  same seed): the mean per-episode difference of merge failed, crashed, TTC conflict
  (points) and HV time loss (s), with 95 % intervals, and the discordant pairs (episodes
  only one of the two failed);
- ``cells.csv``: every policy in every cell;
- ``networks.csv``: merge failed % and crashed % per policy and network;
- ``figures/heatmap_<policy>.png``: merge failed %, TTC-conflict % and the median minimum
  TTC over density × AV share, every network and randomness level pooled;
- ``results.md``: all of it, with the suite and the sittings that made it.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

from symco_sumo.benchmark.runner import CELL_KEYS, MANIFEST
from symco_sumo.evaluation import ci_cell
from symco_sumo.rollout import mean_ci, wilson_pct

RATES = (
    ("crashed", "crashed %"),
    ("merge_failed", "merge failed %"),
    ("ttc_conflict", "TTC conflict %"),
)
MEANS = (
    ("hv_hard_brakes", "HV hard brakes"),
    ("hv_time_loss_s", "HV time loss s"),
    ("throughput_vph", "throughput veh/h"),
    ("time_to_merge_s", "time to merge s"),
)


def _episodes(out: Path) -> pd.DataFrame:
    from symco_sumo.files import read_csv_log

    df = read_csv_log(out / "episodes.csv", "benchmark episodes")
    df["ttc_conflict"] = df["ttc_conflicts"].fillna(0) > 0
    for col in ("crashed", "merge_failed", "merged"):
        df[col] = df[col].astype(str).str.lower().eq("true")  # bools, or their CSV text
    return df


def _summary(df: pd.DataFrame) -> dict:
    row: dict = {"episodes": len(df)}
    for col, _ in RATES:
        v, lo, hi = wilson_pct(df[col].astype(float))
        row[f"{col}_pct"], row[f"{col}_ci_low"], row[f"{col}_ci_high"] = v, lo, hi
    for col, _ in MEANS:
        v, lo, hi = mean_ci(df[col].astype(float))
        row[col], row[f"{col}_ci_low"], row[f"{col}_ci_high"] = v, lo, hi
    return row


def _paired(df: pd.DataFrame, policy: str, reference: str) -> dict | None:
    keys = [*CELL_KEYS, "seed"]
    a = df[df.policy == policy].set_index(keys)
    b = df[df.policy == reference].set_index(keys)
    both = a.index.intersection(b.index)
    if policy == reference or not len(both):
        return None
    a, b = a.loc[both], b.loc[both]
    row: dict = {"policy": policy, "reference": reference, "pairs": len(both)}
    for col, unit in (
        ("merge_failed", 100.0),
        ("crashed", 100.0),
        ("ttc_conflict", 100.0),
        ("hv_time_loss_s", 1.0),
    ):
        d = (a[col].astype(float) - b[col].astype(float)).dropna() * unit
        row[f"d_{col}"], row[f"d_{col}_ci_low"], row[f"d_{col}_ci_high"] = mean_ci(d)
    fa, fb = a["merge_failed"].astype(bool), b["merge_failed"].astype(bool)
    row["only_policy_failed"] = int((fa & ~fb).sum())
    row["only_reference_failed"] = int((~fa & fb).sum())
    return row


def _safe(label: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", label).strip("_") or "policy"


# the heat maps' panels: (column, title, reduce over a cell's episodes, colour range, reversed)
PANELS = (
    ("merge_failed", "merge failed %", lambda x: 100.0 * x.astype(float).mean(), 100.0, False),
    (
        "ttc_conflict",
        "episodes with TTC < 3 s, %",
        lambda x: 100.0 * x.astype(float).mean(),
        100.0,
        False,
    ),
    ("min_ttc_s", "median min TTC, s", lambda x: x.dropna().median(), 10.0, True),
)


def heatmap(df: pd.DataFrame, policy: str, out: Path) -> Path:
    """Merge failed %, TTC-conflict % and the median minimum TTC of ``policy`` over
    density × AV share (the minimum TTC: of the mission vehicle and the equipped humans,
    over the episodes that had an encounter)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from symco_sumo.files import atomic_write

    d = df[df.policy == policy].assign(
        min_ttc_s=lambda x: x[["mission_min_ttc_s", "hv_min_ttc_s"]].min(axis=1)
    )
    flows = sorted(d.flow_veh_h_lane.unique())
    shares = sorted(d.av_share.unique())
    fig, axes = plt.subplots(1, len(PANELS), figsize=(13.5, 3.6))
    for ax, (col, title, reduce, top, low_is_bad) in zip(axes, PANELS, strict=True):
        grid = np.full((len(shares), len(flows)), np.nan)
        for i, s in enumerate(shares):
            for j, f in enumerate(flows):
                cell = d[(d.av_share == s) & (d.flow_veh_h_lane == f)][col]
                if len(cell):
                    grid[i, j] = reduce(cell)
        cmap = "magma" if low_is_bad else "magma_r"
        im = ax.imshow(grid, origin="lower", cmap=cmap, vmin=0, vmax=top)
        for i in range(len(shares)):
            for j in range(len(flows)):
                if not math.isnan(grid[i, j]):
                    dark = grid[i, j] < top / 2 if low_is_bad else grid[i, j] > top / 2
                    ax.text(
                        j,
                        i,
                        f"{grid[i, j]:.1f}" if low_is_bad else f"{grid[i, j]:.0f}",
                        ha="center",
                        va="center",
                        color="w" if dark else "k",
                    )
        ax.set_xticks(range(len(flows)), [f"{f:g}" for f in flows])
        ax.set_yticks(range(len(shares)), [f"{s:g}" for s in shares])
        ax.set_xlabel("density, veh/h per main lane")
        ax.set_ylabel("AV share of the traffic")
        ax.set_title(title)
        fig.colorbar(im, ax=ax, fraction=0.046)
    fig.suptitle(f"{policy}: {d.network.nunique()} networks, {len(d)} episodes")
    fig.tight_layout()
    path = out / "figures" / f"heatmap_{_safe(policy)}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, lambda f: fig.savefig(f, dpi=110, format="png"), binary=True)
    plt.close(fig)
    return path


def write_report(out: Path) -> list[Path]:
    """Every table and figure of the folder ``out`` (module docstring); the paths written."""
    from symco_sumo.files import read_json, write_csv, write_text
    from symco_sumo.markdown import table

    out = Path(out)
    manifest = read_json(out / MANIFEST, "benchmark manifest")
    df = _episodes(out)
    order = [p for p in manifest["policies"] if p in set(df.policy)]
    timing = pd.read_csv(out / "timing.csv") if (out / "timing.csv").exists() else None
    reference = manifest.get("reference") or ("cooperative" if "cooperative" in order else order[0])

    policies = []
    for p in order:
        d = df[df.policy == p]
        row = {"policy": p, "mission": d["mission"].iloc[0]} | _summary(d)
        if timing is not None:
            row["cpu_s"] = round(float(timing[timing.policy == p]["seconds"].sum()), 1)
        policies.append(row)
    policies_df = pd.DataFrame(policies)
    paired = [r for p in order if (r := _paired(df, p, reference)) is not None]
    paired_df = pd.DataFrame(paired)
    cells = [
        {"policy": p, **dict(zip(CELL_KEYS, key, strict=True))} | _summary(g)
        for p in order
        for key, g in df[df.policy == p].groupby(list(CELL_KEYS), sort=False)
    ]
    cells_df = pd.DataFrame(cells)
    networks = []
    for net in dict.fromkeys(df.network):
        row = {"network": net}
        for p in order:
            g = df[(df.policy == p) & (df.network == net)]
            if len(g):
                f = wilson_pct(g.merge_failed.astype(float))
                c = wilson_pct(g.crashed.astype(float))
                row[p] = f"{f[0]:.1f} / {c[0]:.1f}"
        networks.append(row)
    networks_df = pd.DataFrame(networks)
    written = [
        write_csv(out / "policies.csv", policies_df),
        write_csv(out / "paired.csv", paired_df),
        write_csv(out / "cells.csv", cells_df),
        write_csv(out / "networks.csv", networks_df),
    ]
    figures = [heatmap(df, p, out) for p in order]
    written += figures

    def rate(r, col):
        return ci_cell(r[f"{col}_pct"], r[f"{col}_ci_low"], r[f"{col}_ci_high"])

    def mean(r, col, digits=1):
        v = r[col]
        return "" if v != v else f"{v:.{digits}f}"

    suite = manifest["suite"]
    wall = sum(s.get("wall_s", 0.0) for s in manifest["sittings"])
    lines = [
        f"# Benchmark `{suite['name']}`",
        "",
        f"{suite.get('description', '')}".strip(),
        "",
        f"Networks: {', '.join(label for label, _ in manifest['networks'])}. Demand mode; densities "
        f"{', '.join(f'{f:g}' for f in suite['flows_veh_h_lane'])} veh/h per main lane, AV shares "
        f"{', '.join(f'{a:g}' for a in suite['av_shares'])} (the agents aside), randomness "
        f"{', '.join(suite['randomness'])}, ramp {suite['ramp_flow_veh_h']:g} veh/h; "
        f"{suite['episodes']} episodes per cell on seeds {suite['seed']}..{suite['seed'] + suite['episodes'] - 1} "
        f"(every policy the same episodes). Made by:",
        "",
        *[
            f"- `{s['command']}` at {s['commit']}: {s['cells']} cells, {s['workers']} worker(s), "
            f"{s['wall_s']:.0f} s wall"
            for s in manifest["sittings"]
        ],
        "",
        f"Wall time over all sittings: {wall / 60:.1f} min. `cpu s`: the seconds each policy's "
        "cells took in their worker (one core). Intervals: 95 % (Wilson for rates, normal for "
        "means). TTC conflict: SUMO's SSM device saw a time-to-collision below 3 s for the "
        "mission vehicle or an equipped human (docs/benchmark.md).",
        "",
        "## Policies over the suite",
        "",
        table(
            [
                {
                    "policy": r["policy"],
                    "mission": r["mission"],
                    "episodes": str(int(r["episodes"])),
                    "crashed %": rate(r, "crashed"),
                    "merge failed %": rate(r, "merge_failed"),
                    "TTC conflict %": rate(r, "ttc_conflict"),
                    "HV hard brakes": mean(r, "hv_hard_brakes", 2),
                    "HV time loss s": mean(r, "hv_time_loss_s", 2),
                    "throughput veh/h": mean(r, "throughput_vph", 0),
                    "time to merge s": mean(r, "time_to_merge_s", 1),
                    **({"cpu s": f"{r['cpu_s']:.0f}"} if "cpu_s" in r else {}),
                }
                for r in policies
            ]
        ),
        "",
        f"## Paired against `{reference}` (same cells, same seeds)",
        "",
        "Differences of the policy minus the reference, per episode, averaged: percentage points "
        "for the rates, seconds for the time loss; `only P failed` / `only ref. failed`: the "
        "episodes where only one of the two failed to merge.",
        "",
        table(
            [
                {
                    "policy": r["policy"],
                    "pairs": str(r["pairs"]),
                    "Δ merge failed": ci_cell(
                        r["d_merge_failed"], r["d_merge_failed_ci_low"], r["d_merge_failed_ci_high"]
                    ),
                    "Δ crashed": ci_cell(
                        r["d_crashed"], r["d_crashed_ci_low"], r["d_crashed_ci_high"]
                    ),
                    "Δ TTC conflict": ci_cell(
                        r["d_ttc_conflict"], r["d_ttc_conflict_ci_low"], r["d_ttc_conflict_ci_high"]
                    ),
                    "Δ HV time loss s": ci_cell(
                        r["d_hv_time_loss_s"],
                        r["d_hv_time_loss_s_ci_low"],
                        r["d_hv_time_loss_s_ci_high"],
                    ),
                    "only P failed": str(r["only_policy_failed"]),
                    "only ref. failed": str(r["only_reference_failed"]),
                }
                for r in paired
            ]
        )
        if paired
        else "(one policy only)",
        "",
        "## Merge failed % / crashed % per network",
        "",
        table(networks_df),
        "",
        "## Heat maps",
        "",
        *[f"![{p}](figures/{f.name})" for p, f in zip(order, figures, strict=True)],
        "",
        "Every cell: `cells.csv`; every episode: `episodes.csv`.",
        "",
    ]
    written.append(write_text(out / "results.md", "\n".join(lines)))
    return written
