"""H2 under the AV-mission recipe: the per-run test table and the verdict, from the test
episodes (docs/results/av_mission/h2_protocol.md).

    python scripts/h2_av_mission.py --collect runs    # read runs/av_eval/*, write the episodes CSV
    python scripts/h2_av_mission.py                   # tables and verdict from the committed CSVs

``--collect RUNS``: each run ``RUNS/av_X_shield_sS`` (X in e, c, s, sc; SC's test folders are
``RUNS/av_eval/sS_LEVEL``, the others ``RUNS/av_eval/x_sS_LEVEL``), its ``best.json`` and its
``symco evaluate`` episodes at every level, into ``docs/results/av_mission/h2_episodes.csv``
(one row per test episode) and ``h2_runs.csv`` (one per run: the deployed episode). Without
it, only the committed CSVs are read. Writes ``h2_results.csv`` (one row per run and level)
and ``h2_verdicts.md`` (the settings grid's H2 rule, pooled over seeds and per seed).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "results" / "av_mission"
SETTINGS = ("E", "C", "S", "SC")
LEVELS = ("low", "medium", "high")
# the code each run trained at (merge_paper's episodes are the same on every one of them:
# tests/sim/test_departures.py); SC: results.csv
COMMITS = {
    ("E", 0): "a565865",
    ("C", 0): "a565865+ (tree before f5e8e25)",
    ("S", 0): "f5e8e25",
    ("E", 1): "e8799a9",
    ("C", 1): "19dc4f1",
    ("S", 1): "b78557c",
    ("E", 2): "b78557c..b0fe123 (the training code the same)",
    ("C", 2): "b0fe123 (resumed at episode 78 on the same code)",
    ("S", 2): "caff798 (its tree before the commit)",
}
KEEP = ("seed", "crashed", "merge_failed", "merged", "distance_travelled_m")


def collect(runs: Path, out: Path) -> None:
    episodes, meta = [], []
    sc = pd.read_csv(OUT / "results.csv")  # SC's commits
    for setting in SETTINGS:
        for seed in (0, 1, 2):
            run = runs / f"av_{setting.lower()}_shield_s{seed}"
            prefix = f"s{seed}" if setting == "SC" else f"{setting.lower()}_s{seed}"
            tests = [runs / "av_eval" / f"{prefix}_{level}" / "episodes.csv" for level in LEVELS]
            if not run.is_dir() or not all(t.is_file() for t in tests):
                print(f"skipped {setting} seed {seed}: not trained and tested at every level")
                continue
            best = json.loads((run / "best.json").read_text())
            if setting == "SC":
                commit = str(sc[sc["seed"] == seed]["commit"].iloc[0])
            else:
                commit = COMMITS[(setting, seed)]
            meta.append(
                {
                    "setting": setting,
                    "seed": seed,
                    "commit": commit,
                    "deployed episode": best["episode"],
                }
            )
            for level, test in zip(LEVELS, tests, strict=True):
                df = pd.read_csv(test)[list(KEEP)].rename(columns={"seed": "episode_seed"})
                df.insert(0, "randomness", level)
                df.insert(0, "seed", seed)
                df.insert(0, "setting", setting)
                episodes.append(df)
    pd.concat(episodes, ignore_index=True).to_csv(out / "h2_episodes.csv", index=False)
    pd.DataFrame(meta).to_csv(out / "h2_runs.csv", index=False)


def rates(df: pd.DataFrame) -> dict:
    from symco_sumo.rollout import mean_ci, wilson_pct

    c, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
    f, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
    return {
        "episodes": len(df),
        "C %": c,
        "C % lo": c_lo,
        "C % hi": c_hi,
        "MF %": f,
        "MF % lo": f_lo,
        "MF % hi": f_hi,
        "distance m": mean_ci(df["distance_travelled_m"])[0],
    }


def main(argv=None) -> int:
    from symco_sumo.evaluation import ci_cell
    from symco_sumo.experiments.verdicts import judge_h2
    from symco_sumo.markdown import table

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--collect", type=Path, default=None, metavar="RUNS", help="read the runs folder first"
    )
    ap.add_argument(
        "--out",
        type=Path,
        default=OUT,
        help="folder of the CSVs read and the tables written (default docs/results/av_mission)",
    )
    args = ap.parse_args(argv)
    out = args.out
    if args.collect is not None:
        collect(args.collect, out)
    episodes = pd.read_csv(out / "h2_episodes.csv")
    runs = pd.read_csv(out / "h2_runs.csv")
    rows = []
    for _, run in runs.iterrows():
        for level in LEVELS:
            d = episodes[
                (episodes.setting == run.setting)
                & (episodes.seed == run.seed)
                & (episodes.randomness == level)
            ]
            r = rates(d)
            rows.append(
                {
                    "setting": run.setting,
                    "seed": int(run.seed),
                    "commit": run.commit,
                    "deployed episode": int(run["deployed episode"]),
                    "randomness": level,
                    "episodes": r["episodes"],
                    "crashed %": ci_cell(r["C %"], r["C % lo"], r["C % hi"]),
                    "merge failed %": ci_cell(r["MF %"], r["MF % lo"], r["MF % hi"]),
                    "distance m": round(r["distance m"]),
                }
            )
    results = pd.DataFrame(rows)
    results.to_csv(out / "h2_results.csv", index=False)

    seeds = episodes.groupby("setting")["seed"].nunique()
    complete = all(seeds.get(s, 0) >= 3 for s in ("E", "C", "SC"))
    lines = [
        "# H2 under the AV-mission recipe: the verdict",
        "",
        "The settings grid's rule (`symco_sumo/experiments/verdicts.py`, `judge_h2`; "
        "[h2_protocol.md](h2_protocol.md)): per randomness level, over every test episode of "
        "every seed, AV+C and AV+SC *alike* when neither their crashed nor their merge-failed "
        "95 % intervals separate, and each *better* than AV+E when clearly lower in crashes or "
        "merge failures and clearly higher in neither; then the same per training seed. Made by "
        "`python scripts/h2_av_mission.py` from `h2_episodes.csv`.",
        "",
    ]
    if not complete:
        lines += [f"Not judged: seeds per setting {dict(seeds)}; the protocol needs 3.", ""]
    verdict_rows = []
    for level in LEVELS:
        pooled = {
            f"AV+{s}": pd.Series(
                rates(episodes[(episodes.setting == s) & (episodes.randomness == level)])
            )
            for s in ("E", "C", "SC")
        }
        verdict, why = judge_h2(pooled) if complete else ("not judged", "")
        per_seed = []
        for seed in (0, 1, 2):
            r = {
                f"AV+{s}": pd.Series(
                    rates(
                        episodes[
                            (episodes.setting == s)
                            & (episodes.randomness == level)
                            & (episodes.seed == seed)
                        ]
                    )
                )
                for s in ("E", "C", "SC")
            }
            if all(x["episodes"] for x in r.values()):
                per_seed.append(f"seed {seed}: {judge_h2(r)[0]}")
        verdict_rows.append(
            {
                "randomness": level,
                "verdict (pooled)": verdict,
                "per seed": "; ".join(per_seed),
                **{
                    f"{k} crashed / merge failed %": f"{v['C %']:.1f} / {v['MF %']:.1f}"
                    for k, v in pooled.items()
                },
                "why": why,
            }
        )
    s = episodes[episodes.setting == "S"]
    lines += [
        table(verdict_rows),
        "",
        "AV+S (sympathy without the cooperative term) is not part of H2; over its seeds at low "
        f"randomness it crashed {100 * s[s.randomness == 'low'].crashed.mean():.1f} % and failed "
        f"{100 * s[s.randomness == 'low'].merge_failed.mean():.1f} % of the merges.",
        "",
        "Per run: [h2_results.md](h2_results.md).",
        "",
    ]
    (out / "h2_verdicts.md").write_text("\n".join(lines))
    md = (out / "h2_results.md").read_text() if (out / "h2_results.md").exists() else ""
    head = md.split("\n| setting")[0]
    (out / "h2_results.md").write_text(head + "\n" + table(results) + "\n")
    print((out / "h2_verdicts.md").read_text())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
