"""Plot one training run's curves (rolling return, crash rate, merge rate, epsilon, and the
greedy validation checks with the selected best network when the run has them).

    python scripts/plot_training.py runs/cpu_sc_hv docs/img/learning_curve.png [--window 50]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="run directory with train_log.csv")
    parser.add_argument("out", type=Path, help="PNG to write")
    parser.add_argument(
        "--window", type=int, default=50, help="rolling window in episodes (default 50)"
    )
    args = parser.parse_args()
    log = pd.read_csv(args.run / "train_log.csv")
    roll = (
        log[["return", "crashed", "merged", "merge_failed"]]
        .astype(float)
        .rolling(args.window, min_periods=1)
        .mean()
    )
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    a.plot(log["episode"], roll["return"], color="k")
    a.set_xlabel("episode")
    a.set_ylabel(f"mean AV return ({args.window}-episode mean)")
    a.grid(alpha=0.3)
    b.plot(log["episode"], 100 * roll["crashed"], label="crashed %", color="tab:red")
    b.plot(log["episode"], 100 * roll["merge_failed"], label="merge failed %", color="tab:blue")
    b.plot(log["episode"], 100 * log["epsilon"], label="epsilon %", color="0.6", ls="--")
    vpath = args.run / "validation_log.csv"
    if vpath.exists():
        val = pd.read_csv(vpath)
        b.plot(
            val["episode"],
            100 * val["crashed"],
            "v",
            color="tab:red",
            ms=4,
            label="crashed %, greedy validation",
        )
        b.plot(
            val["episode"],
            100 * val["merge_failed"],
            "^",
            color="tab:blue",
            ms=4,
            label="merge failed %, greedy validation",
        )
        best = args.run / "best.json"
        if best.exists():
            b.axvline(
                pd.read_json(best, typ="series")["episode"],
                color="k",
                lw=0.8,
                ls=":",
                label="best.pt",
            )
    b.set_xlabel("episode")
    b.set_ylim(0, 100)
    b.legend(fontsize=7)
    b.grid(alpha=0.3)
    fig.suptitle(
        f"training {args.run.name}: {len(log)} episodes, {log['wall_s'].iloc[-1] / 60:.0f} min"
    )
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
