"""Before/after check for refactors: the same seeds must give the same CSVs.

Runs a fixed set of ``symco`` commands (scripted policies with both missions, two short
training runs with validation and checkpoints, an evaluation of a trained checkpoint)
into ``OUT``; ``--compare A B`` then compares every CSV under two such directories,
ignoring wall-clock columns.

    git worktree add /tmp/before BEFORE_COMMIT
    PYTHONPATH=/tmp/before python scripts/check_equivalence.py runs/eq_before   # that checkout's code
    python scripts/check_equivalence.py runs/eq_after
    python scripts/check_equivalence.py --compare runs/eq_before runs/eq_after
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pandas as pd

WALL_COLUMNS = {"wall_s", "fcd_file"}

COMMANDS = [
    "simulate --policy idle --episodes 10 --out {o}/sim_idle_hv",
    "simulate --policy cooperative --episodes 10 --out {o}/sim_coop_hv",
    "simulate --policy cooperative --mission av --episodes 10 --out {o}/sim_coop_av",
    "simulate --policy random --episodes 10 --seed 7 --scenario merge_2lane --out {o}/sim_random_2lane",
    # the training configs are spelled out flag by flag, so that one command line means the
    # same run before and after a change of the presets: the base TrainConfig() (the paper's
    # semi-sequential schedule) and the default recipe
    "train --schedule semi-sequential --history 10 --network-width 1 --target-tau 0 --loss huber "
    "--replay-capacity 5000 --validate-screen 0 --episodes 24 --validate-every 12 --validate-episodes 3 "
    "--checkpoint-every 12 --out {o}/train_semi",
    "train --schedule simultaneous --history 5 --network-width 0.5 --target-tau 0.005 --loss mse "
    "--replay-capacity 50000 --validate-screen 10 --episodes 12 --mission av --network toghi2021 "
    "--validate-every 0 --checkpoint-every 6 --out {o}/train_simul",
    "evaluate --checkpoint {o}/train_semi --episodes 6 --out {o}/eval_semi",
    "evaluate --policy cooperative --episodes 6 --randomness high --out {o}/eval_coop_high",
]


def run(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for cmd in COMMANDS:
        # the package on sys.path (PYTHONPATH=CHECKOUT runs another checkout's code)
        args = [sys.executable, "-m", "symco_sumo.commands", *cmd.format(o=out).split(), "--quiet"]
        print("$", " ".join(args), flush=True)
        subprocess.run(args, check=True)


def compare(a: Path, b: Path) -> int:
    files = sorted(p.relative_to(a) for p in a.rglob("*.csv"))
    if not files:
        print(f"{a}: no CSV files")
        return 1
    bad = 0
    for rel in files:
        fa, fb = a / rel, b / rel
        if not fb.exists():
            print(f"MISSING {rel}")
            bad += 1
            continue
        da, db = pd.read_csv(fa), pd.read_csv(fb)
        cols = [c for c in da.columns if c not in WALL_COLUMNS]
        same = list(da.columns) == list(db.columns) and da[cols].equals(db[cols])
        print(f"{'same' if same else 'DIFFERENT':9s} {rel} ({len(da)} rows, {len(cols)} columns)")
        bad += not same
    print(
        f"{len(files) - bad} of {len(files)} CSV files identical (ignoring {sorted(WALL_COLUMNS)})"
    )
    return 1 if bad else 0


def main() -> int:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("out", nargs="?", help="directory to run the commands into")
    p.add_argument("--compare", nargs=2, metavar=("A", "B"), help="compare two such directories")
    args = p.parse_args()
    if args.compare:
        return compare(Path(args.compare[0]), Path(args.compare[1]))
    if not args.out:
        p.error("give OUT or --compare A B")
    run(Path(args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
