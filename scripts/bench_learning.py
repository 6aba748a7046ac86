"""Time to competence: train recipes with a seed and report how long until the first
validation check with crashed <= 5 % and merge failed <= 5 % at low randomness (50
validation episodes), plus gradient steps/s, env steps/s and where the wall time went.

    python scripts/bench_learning.py --recipe default --recipe base --seed 0 --seed 1 --seed 2 \
        --time-limit 25 --limit base=40 --out runs/bench_learning

A recipe is a name from RECIPES (changes to the default preset). Recipes run one after another
in this invocation (``--jobs N``: N at once, each in its own process with one torch
thread), so their figures come from the same machine state; each run directory
is resumable (rerun the same command to continue an interrupted one, a finished one is
read, not rerun). Minutes to competence count training and validation wall time up to that
check. The last table gives each recipe's median over seeds and its speed-up over the
baseline recipe (``--baseline``, default base); a recipe that never reached competence
within its limit counts as "> limit", and a speed-up against it as "> ratio".
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import signal
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

from symco_sumo.files import read_json
from symco_sumo.parallel import interrupt_children
from symco_sumo.training import TrainConfig, Trainer, run_status
from symco_sumo.training.selection import COMPETENT_CRASHED, COMPETENT_MERGE_FAILED

MODELS = Path(__file__).resolve().parents[1] / "models"
# recipe name -> changes to the default preset (symco_sumo/presets/default.toml), the
# form of TrainConfig.with_changes. The recipes measured before the default was chosen,
# and their figures, are in docs/journal/learning.md.
RECIPES = {
    "default": {},  # the best-known recipe, what `symco train` trains
    # the paper's schedule, the recipe otherwise: one learner at a time, its allies frozen
    "semi_sequential": {"schedule": "semi-sequential"},
    # the base TrainConfig() the presets change (semi-sequential, full-width Conv3D, 10
    # frames, double DQN + Huber, a 5,000-transition replay, unscreened checks): the
    # baseline the default recipe's speed-up was measured against
    "base": {
        "schedule": "semi-sequential",
        "validate_screen": 0,
        "observation": {"history": 10},
        "dqn": {"network_width": 1.0, "target_tau": 0.0, "loss": "huber", "replay_capacity": 5_000},
    },
    # models/sc_hv_robust_ft_v2.pt's fine-tune: the default recipe's model of 5 frames goes
    # on over the three randomness levels (half of its episodes at high), exploring at
    # 0.1 -> 0.02 with a 3e-5 learning rate, every check at all three levels
    "robust_ft": {
        "init_from": str(MODELS / "archive" / "sc_hv_sim_w05_polyak_t5_v2.pt"),
        "validate_screen": 0,
        "dqn": {"eps_start": 0.1, "eps_end": 0.02, "lr": 3e-5},
        "train_randomness": (1.0, 2.0, 4.0, 4.0),
        "validate_randomness": (1.0, 2.0, 4.0),
    },
}
LEVEL = "low"  # the competence check's randomness
CRASHED_MAX = COMPETENT_CRASHED
MERGE_FAILED_MAX = COMPETENT_MERGE_FAILED
# robust: a check at every level with the paper's Conv3D row as the bar (the robustness target: crashed <= 5 %, merge failed <= 2 % at every level)
ROBUST_LEVELS = ("low", "medium", "high")
ROBUST_MERGE_FAILED_MAX = 0.02
INTERRUPTED = "interrupted: every run stopped with a checkpoint; rerun the same command to resume"


def config(recipe: str, seed: int, validate_every: int) -> TrainConfig:
    base = TrainConfig.preset(
        "default",
        episodes=1_000_000,
        seed=seed,
        validate_every=validate_every,
        validate_episodes=50,
        checkpoint_every=validate_every,
    )
    return base.with_changes(RECIPES[recipe])


def train(
    recipe: str, seed: int, validate_every: int, run: str, limit_min: float, one_thread: bool
) -> bool:
    """Train (or resume) one run up to its time limit; a complete run is left as it is.
    True when a signal (SIGINT, SIGTERM) stopped it, with a checkpoint."""
    if one_thread:
        import torch

        torch.set_num_threads(1)
    run = Path(run)
    state = run_status(run) if (run / "checkpoint.pt").exists() else None
    if state is None or state.get("status") != "complete":
        result = Trainer(
            config(recipe, seed, validate_every),
            run,
            resume=state is not None,
            progress=not one_thread,
            time_limit_s=60.0 * limit_min,
        ).run()
        return bool(result["signalled"])
    return False


def summarize(run: Path, recipe: str, seed: int) -> dict:
    log = pd.read_csv(run / "train_log.csv")
    vlog = (
        pd.read_csv(run / "validation_log.csv")
        if (run / "validation_log.csv").exists()
        else pd.DataFrame()
    )
    timing = read_json(run / "timing.json", "timing") if (run / "timing.json").exists() else {}
    row = {"recipe": recipe, "seed": seed, "episodes": len(log)}
    # a check over several levels logs each level's rates; a low-only check, the plain columns
    crashed, failed = (
        (f"crashed_{LEVEL}", f"merge_failed_{LEVEL}")
        if f"crashed_{LEVEL}" in vlog
        else ("crashed", "merge_failed")
    )
    good = (
        vlog[(vlog[crashed] <= CRASHED_MAX) & (vlog[failed] <= MERGE_FAILED_MAX)]
        if len(vlog)
        else vlog
    )
    if len(good):
        first = int(good["episode"].iloc[0])
        # train_log's wall_s is the wall time of this invocation, validation included
        row |= {
            "competent_at_episode": first,
            "minutes_to_competence": float(log.loc[log["episode"] == first - 1, "wall_s"].iloc[0])
            / 60,
        }
    else:
        row |= {"competent_at_episode": None, "minutes_to_competence": None}
    if all(f"crashed_{lv}" in vlog for lv in ROBUST_LEVELS):
        ok = np.logical_and.reduce(
            [
                (vlog[f"crashed_{lv}"] <= CRASHED_MAX)
                & (vlog[f"merge_failed_{lv}"] <= ROBUST_MERGE_FAILED_MAX)
                for lv in ROBUST_LEVELS
            ]
        )
        first = int(vlog.loc[ok, "episode"].iloc[0]) if ok.any() else None
        row["robust_at_episode"] = first
        row["minutes_to_robust"] = (
            None
            if first is None
            else float(log.loc[log["episode"] == first - 1, "wall_s"].iloc[0]) / 60
        )
    wall = sum(timing.get(k, 0.0) for k in ("collect_s", "learn_s", "validate_s", "checkpoint_s"))
    if wall:
        row |= {
            "grad_steps_per_s": timing["grad_steps"] / max(timing.get("learn_s", 0.0), 1e-9),
            "env_steps_per_s": timing["env_steps"] / max(timing.get("env_s", 0.0), 1e-9),
            **{
                f"{k[:-2]}_pct": 100 * timing.get(k, 0.0) / wall
                for k in (
                    "learn_s",
                    "act_s",
                    "env_s",
                    "demo_search_s",
                    "validate_s",
                    "checkpoint_s",
                )
            },
        }
    return row


def main() -> None:
    signal.signal(signal.SIGTERM, signal.default_int_handler)  # a kill stops as Ctrl-C does
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument(
        "--recipe",
        action="append",
        choices=sorted(RECIPES),
        required=True,
        help="a recipe to run (repeat to compare in one invocation)",
    )
    p.add_argument(
        "--seed", type=int, action="append", default=None, help="run seed(s) (default 0)"
    )
    p.add_argument("--time-limit", type=float, default=30.0, help="minutes per run (default 30)")
    p.add_argument(
        "--limit",
        action="append",
        default=[],
        metavar="RECIPE=MIN",
        help="another time limit for one recipe, e.g. base=40",
    )
    p.add_argument("--baseline", default="base", help="recipe the speed-ups are measured against")
    p.add_argument(
        "--summarize-only",
        action="store_true",
        help="train nothing: read the run directories in --out (finished or stopped at their limit)",
    )
    p.add_argument(
        "--validate-every", type=int, default=100, help="episodes between checks (default 100)"
    )
    p.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="runs trained at once, each in its own process with one torch thread (default 1: "
        "one after another, every core for each); on a 2-core machine --jobs 2 halves the "
        "wall time, and every run shares the machine the same way",
    )
    p.add_argument("--out", required=True, help="folder of the run directories and bench.csv")
    args = p.parse_args()
    out = Path(args.out)
    limits = {r: args.time_limit for r in args.recipe}
    for item in args.limit:
        name, _, minutes = item.partition("=")
        if name not in limits:
            p.error(f"--limit {item}: {name!r} is not one of the --recipe names")
        limits[name] = float(minutes)
    if args.jobs < 1:
        p.error(f"--jobs: expected >= 1, got {args.jobs}")
    if args.validate_every < 1:
        p.error(
            f"--validate-every: expected >= 1 (competence is read from the checks), got {args.validate_every}"
        )
    runs = [
        (recipe, seed, out / f"{recipe}_s{seed}")
        for seed in args.seed or [0]
        for recipe in args.recipe
    ]
    for recipe, seed, _ in runs:  # a bad config is one error here, not one per process
        config(recipe, seed, args.validate_every)
    if not args.summarize_only:
        jobs = [
            (recipe, seed, args.validate_every, str(run), limits[recipe], args.jobs > 1)
            for recipe, seed, run in runs
        ]
        if args.jobs == 1:
            for job in jobs:
                if train(*job):
                    print(INTERRUPTED, file=sys.stderr, flush=True)
                    sys.exit(130)
        else:  # one fresh process per run (libsumo: one simulation a process), one torch thread each
            ctx = mp.get_context("spawn")
            try:
                with ProcessPoolExecutor(args.jobs, mp_context=ctx, max_tasks_per_child=1) as pool:
                    futures = [pool.submit(train, *job) for job in jobs]
                    try:
                        for f in as_completed(futures):
                            f.result()
                    except KeyboardInterrupt:
                        for f in futures:
                            f.cancel()
                        interrupt_children()  # each run checkpoints and stops after its episode
                        raise
            except KeyboardInterrupt:
                print(INTERRUPTED, file=sys.stderr, flush=True)
                sys.exit(130)
    rows = []
    for recipe, seed, run in runs:
        if not (run / "train_log.csv").exists():
            print(f"{run}: no run, skipped", flush=True)
            continue
        rows.append(summarize(run, recipe, seed) | {"limit_min": limits[recipe]})
        print(rows[-1], flush=True)
    if not rows:
        sys.exit(
            f"error: no run in {out} has a train log yet (nothing to table; a longer --time-limit trains more)"
        )
    table = pd.DataFrame(rows)
    table.to_csv(out / "bench.csv", index=False)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    medians = median_table(table, args.baseline)
    medians.to_csv(out / "bench_median.csv", index=False)
    print(medians.to_string(index=False))


def median_table(table: pd.DataFrame, baseline: str) -> pd.DataFrame:
    """Per recipe: the median minutes to competence over its seeds (a run that never got
    there counts as its time limit and makes the median a lower bound, "> x"), and the
    speed-up over ``baseline``."""
    out = []
    for recipe, part in table.groupby("recipe", sort=False):
        minutes = part["minutes_to_competence"].astype(float)
        reached = minutes.notna()
        values = minutes.where(reached, part["limit_min"])
        med = float(values.median())
        # a run that never got there sorts last (its limit is above any time reached), so
        # the median is a reached time exactly when more than half the seeds got there
        exact = bool(reached.sum() * 2 > len(part))
        out.append(
            {
                "recipe": recipe,
                "seeds": len(part),
                "reached": int(reached.sum()),
                "median_minutes": med,
                "exact": exact,
            }
        )
    res = pd.DataFrame(out)
    base = res[res["recipe"] == baseline]
    if len(base):
        b, b_exact = float(base["median_minutes"].iloc[0]), bool(base["exact"].iloc[0])
        res["speedup"] = [
            (f"{b / m:.2f}" if b_exact and e else f"> {b / m:.2f}" if not b_exact and e else "n/a")
            if not math.isnan(m) and m > 0
            else "n/a"
            for m, e in zip(res["median_minutes"], res["exact"], strict=True)
        ]
    res["median_minutes"] = [
        f"{m:.1f}" if e else f"> {m:.1f}"
        for m, e in zip(res["median_minutes"], res["exact"], strict=True)
    ]
    return res


if __name__ == "__main__":
    main()
