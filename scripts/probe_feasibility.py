"""Probe: could the AVs have merged the mission vehicle? The merge search, episode by
episode: an estimate of what a learned policy could reach.

    python scripts/probe_feasibility.py --randomness high --episodes 200 \\
        --out docs/results/learning/feasibility_high.csv

For every episode seed (10000.. by default) the probe replays the episode under the
candidates of :func:`symco_sumo.search.find_merge`, in a fixed order, until one merges the
mission vehicle with no crash:

1. the cooperative formation (:class:`~symco_sumo.policies.CooperativePolicy`);
2. ``--noisy-tries`` copies of the formation in which each AV's action is, with
   probability 0.2 per step, a random speed action;
3. every plan of :func:`~symco_sumo.policies.plan_family` (180 with 4 AVs): a guide AV
   (any of them) decelerates from second 0, 1, 2, 3, 4 or 6 until the merge; none, the
   next or all of the AVs behind it decelerate with it; the AVs ahead of the mission
   vehicle accelerate, hold the middle speed or decelerate.

The search knows each episode's future (it plays it again), so it is not a policy; an
episode it cannot solve may still be solvable by cleverer driving, so its "none" share
estimates the floor, it does not prove it. It prints, by the mission vehicle's arrival slot
(as in ``probe_merge_failures.py``), how many episodes the formation merges, how many the
search merges, and which candidates merged the formation's failures; ``--out`` writes one
row per episode (CSV) and the table beside it (``.md``).
These are the figures of docs/learning.md, "Session of 2026-12-18".
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

# scripts/ is sys.path[0] when this file is run as a script: share the arrival slot and
# the report
from probe_merge_failures import arrival_slot, report
from tqdm.auto import tqdm

from symco_sumo.config import parse_randomness
from symco_sumo.environment import parallel_env
from symco_sumo.errors import SymcoError
from symco_sumo.policies import CooperativePolicy
from symco_sumo.rollout import scripted
from symco_sumo.search import NOISY_TRIES, candidates, find_merge, play


def probe(
    randomness: float, episodes: int, seed: int, noisy_tries: int, env_options: dict
) -> pd.DataFrame:
    env = parallel_env(randomness=randomness, **env_options)
    rows = []
    try:
        n_candidates = sum(1 for _ in candidates(len(env.possible_agents), noisy_tries))
        for k in tqdm(range(episodes), desc="episodes", unit="ep", dynamic_ncols=True):
            env.reset(seed=seed + k)
            slot, dist, speed = arrival_slot(env)
            crashed, failed = play(env, scripted(CooperativePolicy()), seed + k)
            row = {
                "seed": seed + k,
                "arrival_slot": slot,
                "mission_to_merge_m": dist,
                "mission_speed_mps": speed,
                "formation_crashed": crashed,
                "formation_merge_failed": failed,
                "tries": 1,
                "solved_by": "formation" if not (crashed or failed) else "",
            }
            if row["solved_by"] == "":
                found, row["tries"] = find_merge(
                    env, seed + k, tries=candidates(len(env.possible_agents), noisy_tries)
                )
                row["solved_by"] = found.name if found is not None else ""
            rows.append(row)
    finally:
        env.close()
    df = pd.DataFrame(rows)
    df.attrs["n_candidates"] = n_candidates
    return df


def markdown(df: pd.DataFrame, randomness: float, n_candidates: int, args: str) -> str:
    """Per arrival slot: episodes, formation merged (no crash), the search merged, and the
    candidates that merged the formation's failures."""
    lines = [
        f"Made by `python scripts/probe_feasibility.py {args}`.",
        "",
        f"Randomness {randomness:g}, seeds {df['seed'].min()}..{df['seed'].max()}; {n_candidates} candidates, the "
        'formation first. "Merged": the mission vehicle merged and no vehicle crashed.',
        "",
        "| arrival slot | episodes | formation merged % | search merged % | none merged % | candidates that did it |",
        "|---|---|---|---|---|---|",
    ]

    def line(label, part):
        ok_f = ~(part["formation_crashed"] | part["formation_merge_failed"])
        ok_any = part["solved_by"] != ""
        by = part.loc[ok_any & ~ok_f, "solved_by"].value_counts()
        named = ", ".join(f"{name} ({n})" for name, n in by.items()) or "—"
        return (
            f"| {label} | {len(part)} | {100 * ok_f.mean():.1f} | {100 * ok_any.mean():.1f} | "
            f"{100 * (~ok_any).mean():.1f} | {named} |"
        )

    for slot, part in df.groupby("arrival_slot"):
        lines.append(line(str(slot), part))
    lines.append(line("all", df))
    return "\n".join(lines) + "\n"


def main() -> int:
    p = argparse.ArgumentParser(
        prog="python scripts/probe_feasibility.py", description=__doc__.splitlines()[0]
    )
    p.add_argument(
        "--randomness",
        default="high",
        metavar="LEVEL",
        help="low, medium, high or a number (default high)",
    )
    p.add_argument("--episodes", type=int, default=200, metavar="N", help="episodes (default 200)")
    p.add_argument(
        "--seed", type=int, default=10000, metavar="S", help="first episode seed (default 10000)"
    )
    p.add_argument(
        "--noisy-tries",
        type=int,
        default=NOISY_TRIES,
        metavar="N",
        help=f"noisy formations tried after the formation, before the plans (default {NOISY_TRIES})",
    )
    p.add_argument(
        "--scenario",
        default=None,
        metavar="NAME",
        help="a shipped scenario (default: the default one)",
    )
    p.add_argument(
        "--out", type=Path, default=None, metavar="CSV", help="per-episode rows (optional)"
    )
    args = p.parse_args()
    if args.episodes < 1:
        p.error(f"--episodes: expected a positive integer, got {args.episodes}")
    if args.noisy_tries < 0:
        p.error(f"--noisy-tries: expected an integer >= 0, got {args.noisy_tries}")
    try:
        randomness = parse_randomness(args.randomness)
        options = {"scenario": args.scenario} if args.scenario else {}
        df = probe(randomness, args.episodes, args.seed, args.noisy_tries, options)
    except (SymcoError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    report(df, markdown(df, randomness, df.attrs["n_candidates"], " ".join(sys.argv[1:])), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
