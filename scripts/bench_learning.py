"""Time to competence: train recipes with a seed and report how long until the first
validation check with crashed <= 5 % and merge failed <= 5 % (low randomness, 50
validation episodes), plus gradient steps/s, env steps/s and where the wall time went.

    python scripts/bench_learning.py --recipe today --recipe simultaneous --seed 0 \\
        --time-limit 30 --out runs/bench_learning

A recipe is a name from RECIPES (changes to the cpu preset). Recipes run one after another
in this invocation, so their figures come from the same machine state; each run directory
is resumable (rerun the same command to continue an interrupted one). Minutes to
competence count training and validation wall time up to that check.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import pandas as pd

from symco_sumo.files import read_json
from symco_sumo.training import TrainConfig, Trainer, run_status

# recipe name -> changes to TrainConfig.preset("cpu")
RECIPES = {
    "today": {},  # the cpu preset: semi-sequential, conv3d, double DQN + Huber, merge-aware replay
    "simultaneous": {"schedule": "simultaneous"},
    # simultaneous, one gradient step per policy step (4 AVs: 0.25 per transition)
    "sim_u025": {"schedule": "simultaneous", "updates_per_step": 0.25},
    # simultaneous, the Conv3D at half width, two gradient steps per policy step
    "sim_w05_u05": {"schedule": "simultaneous", "updates_per_step": 0.5, "dqn": {"network_width": 0.5}},
    "sim_w05_u025": {"schedule": "simultaneous", "updates_per_step": 0.25, "dqn": {"network_width": 0.5}},
}
CRASHED_MAX = 0.05
MERGE_FAILED_MAX = 0.05


def config(recipe: str, seed: int, validate_every: int) -> TrainConfig:
    base = TrainConfig.preset("cpu", episodes=1_000_000, seed=seed, validate_every=validate_every,
                              validate_episodes=50, checkpoint_every=validate_every)
    changes = dict(RECIPES[recipe])
    if "dqn" in changes:
        changes["dqn"] = base.dqn.replace(**changes["dqn"])
    return dataclasses.replace(base, **changes)


def summarize(run: Path, recipe: str, seed: int) -> dict:
    log = pd.read_csv(run / "train_log.csv")
    vlog = pd.read_csv(run / "validation_log.csv") if (run / "validation_log.csv").exists() else pd.DataFrame()
    timing = read_json(run / "timing.json", "timing") if (run / "timing.json").exists() else {}
    row = {"recipe": recipe, "seed": seed, "episodes": len(log)}
    good = vlog[(vlog["crashed"] <= CRASHED_MAX) & (vlog["merge_failed"] <= MERGE_FAILED_MAX)] if len(vlog) else vlog
    if len(good):
        first = int(good["episode"].iloc[0])
        # train_log's wall_s is the wall time of this invocation, validation included
        row |= {"competent_at_episode": first,
                "minutes_to_competence": float(log.loc[log["episode"] == first - 1, "wall_s"].iloc[0]) / 60}
    else:
        row |= {"competent_at_episode": None, "minutes_to_competence": None}
    wall = sum(timing.get(k, 0.0) for k in ("collect_s", "learn_s", "validate_s", "checkpoint_s"))
    if wall:
        row |= {"grad_steps_per_s": timing["grad_steps"] / max(timing.get("learn_s", 0.0), 1e-9),
                "env_steps_per_s": timing["env_steps"] / max(timing.get("env_s", 0.0), 1e-9),
                **{f"{k[:-2]}_pct": 100 * timing.get(k, 0.0) / wall
                   for k in ("learn_s", "act_s", "env_s", "validate_s", "checkpoint_s")}}
    return row


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--recipe", action="append", choices=sorted(RECIPES), required=True,
                   help="a recipe to run (repeat to compare in one invocation)")
    p.add_argument("--seed", type=int, action="append", default=None, help="run seed(s) (default 0)")
    p.add_argument("--time-limit", type=float, default=30.0, help="minutes per run (default 30)")
    p.add_argument("--validate-every", type=int, default=100, help="episodes between checks (default 100)")
    p.add_argument("--out", required=True, help="folder of the run directories and bench.csv")
    args = p.parse_args()
    out = Path(args.out)
    rows = []
    for seed in args.seed or [0]:
        for recipe in args.recipe:
            run = out / f"{recipe}_s{seed}"
            cfg = config(recipe, seed, args.validate_every)
            state = run_status(run) if (run / "checkpoint.pt").exists() else None
            if state is None or state.get("status") != "complete":
                Trainer(cfg, run, resume=state is not None, progress=True,
                        time_limit_s=60.0 * args.time_limit).run()
            rows.append(summarize(run, recipe, seed))
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(out / "bench.csv", index=False)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.2f}"))


if __name__ == "__main__":
    main()
