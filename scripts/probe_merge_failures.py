"""Probe: which episodes' merges fail, by where the mission vehicle arrives in the platoon.

    python scripts/probe_merge_failures.py --policy cooperative --checkpoint models/NAME.pt \\
        --randomness high --episodes 200 --out runs/probe_failures.csv

Each policy drives every AV on the same seeds (10000.. by default). Before the first step
the probe reads the mission vehicle's *arrival slot*: how many main-road vehicles reach the
merge point before it at their initial speeds (time = distance to the merge point / speed).
The platoon is placed so that the mission meets slot ``TrafficConfig.mission_slot`` (4 on
merge_paper); at higher randomness its start and speed spread, so it arrives beside another
slot. It prints a Markdown table of crashed % and merge failed % per arrival slot and
policy, and the episodes whose merge every policy failed; ``--out`` writes the per-episode
rows (CSV) and the table beside them (``.md``).
These are the figures of docs/learning.md, "Session of 2026-12-17 (night)".
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm.auto import tqdm

from symco_sumo.config import parse_randomness
from symco_sumo.environment import parallel_env
from symco_sumo.errors import SymcoError
from symco_sumo.markdown import table
from symco_sumo.policies import make_policy
from symco_sumo.rollout import scripted
from symco_sumo.snapshot import MISSION
from symco_sumo.training import greedy_policy, policy_file
from symco_sumo.training.checkpoints import checkpoint_env


def arrival_slot(env) -> tuple[int, float, float]:
    """(vehicles reaching the merge point before the mission, mission's distance to it m,
    its speed m/s) at the current snapshot."""
    snap = env.snapshot
    m = int(np.flatnonzero(snap.role == MISSION)[0])
    to_merge = env.network.merge_s - snap.s
    eta = to_merge / np.maximum(snap.speed, 0.1)
    others = np.flatnonzero(snap.role != MISSION)
    return int(np.sum(eta[others] < eta[m])), float(to_merge[m]), float(snap.speed[m])


def label(path: Path) -> str:
    """A policy's name in the table: a run's folder name for its weights files."""
    if path.is_dir() or path.stem in ("best", "policy", "checkpoint", "disseminated"):
        return path.resolve().name if path.is_dir() else path.resolve().parent.name
    return path.stem


def run(
    name: str, policy, env_options: dict, randomness: float, episodes: int, seed: int
) -> list[dict]:
    env = parallel_env(randomness=randomness, **env_options)
    rows = []
    try:
        for k in tqdm(range(episodes), desc=name, unit="ep", dynamic_ncols=True):
            obs, _ = env.reset(seed=seed + k)
            slot, dist, speed = arrival_slot(env)
            while env.agents:
                obs, *_ = env.step(policy(env, obs))
            m = env.last_metrics
            rows.append(
                {
                    "policy": name,
                    "seed": seed + k,
                    "arrival_slot": slot,
                    "mission_to_merge_m": dist,
                    "mission_speed_mps": speed,
                    "crashed": bool(m["crashed"]),
                    "merge_failed": bool(m["merge_failed"]),
                }
            )
    finally:
        env.close()
    return rows


def markdown(df: pd.DataFrame, randomness: float, args: str) -> str:
    """Crashed % / merge failed % per arrival slot (rows) and policy (columns)."""
    policies = list(dict.fromkeys(df["policy"]))
    lines = [
        f"Made by `python scripts/probe_merge_failures.py {args}`.",
        "",
        f"Randomness {randomness:g}, seeds {df['seed'].min()}..{df['seed'].max()}; crashed % / merge failed % "
        "by the mission vehicle's arrival slot (main-road vehicles reaching the merge point before it).",
        "",
        "",
    ]

    def rates(part: pd.DataFrame) -> list[str]:
        return [
            f"{100 * part.loc[part['policy'] == n, 'crashed'].mean():.1f} / "
            f"{100 * part.loc[part['policy'] == n, 'merge_failed'].mean():.1f}"
            for n in policies
        ]

    rows = [
        [str(slot), str(len(part) // len(policies)), *rates(part)]
        for slot, part in df.groupby("arrival_slot")
    ]
    rows.append(["all", str(len(df) // len(policies)), *rates(df)])
    lines = [
        *lines[:-1],
        table(pd.DataFrame(rows, columns=["arrival slot", "episodes", *policies])),
    ]
    failed = df.pivot(index="seed", columns="policy", values="merge_failed").all(axis=1)
    lines += [
        "",
        f"Episodes whose merge failed under every policy: {int(failed.sum())} of {len(failed)} "
        f"({100 * failed.mean():.1f} %).",
    ]
    return "\n".join(lines) + "\n"


def report(df: pd.DataFrame, table: str, out: Path | None) -> None:
    """Print the Markdown ``table``; with ``out``, write the rows there (CSV) and the table
    beside them (``.md``)."""
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        df.to_csv(out, index=False)
        out.with_suffix(".md").write_text(table)
    print(table, end="")


def main() -> int:
    p = argparse.ArgumentParser(
        prog="python scripts/probe_merge_failures.py", description=__doc__.splitlines()[0]
    )
    p.add_argument(
        "--policy",
        action="append",
        default=[],
        metavar="NAME",
        help="a scripted policy (idle, cooperative, careful, yield_K); repeat for several",
    )
    p.add_argument(
        "--checkpoint",
        action="append",
        default=[],
        metavar="PATH",
        help="a run directory or weights file, greedy in every AV; repeat for several",
    )
    p.add_argument(
        "--randomness",
        default="high",
        metavar="LEVEL",
        help="low, medium, high or a number (default high)",
    )
    p.add_argument(
        "--episodes", type=int, default=200, metavar="N", help="episodes per policy (default 200)"
    )
    p.add_argument(
        "--seed", type=int, default=10000, metavar="S", help="first episode seed (default 10000)"
    )
    p.add_argument(
        "--out", type=Path, default=None, metavar="CSV", help="per-episode rows (optional)"
    )
    args = p.parse_args()
    if not args.policy and not args.checkpoint:
        p.error("give at least one --policy or --checkpoint")
    if args.episodes < 1:
        p.error(f"--episodes: expected a positive integer, got {args.episodes}")
    try:
        randomness = parse_randomness(args.randomness)
        rows = []
        for name in args.policy:
            rows += run(name, scripted(make_policy(name)), {}, randomness, args.episodes, args.seed)
        for path in args.checkpoint:
            ckpt = policy_file(path)
            policy, _ = greedy_policy(ckpt, device="cpu")
            rows += run(
                label(Path(path)),
                policy,
                checkpoint_env(ckpt),
                randomness,
                args.episodes,
                args.seed,
            )
    except (SymcoError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    df = pd.DataFrame(rows)
    report(df, markdown(df, randomness, " ".join(sys.argv[1:])), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
