"""Probe: what a trained network does, network by network: the shares of its greedy
meta-actions, and each episode's actions step by step.

    python scripts/probe_actions.py --checkpoint models/generalist_v1.pt --network merge_paper --episodes 6

Every AV acts greedily (as in ``symco evaluate``) on each ``--network`` in turn, on the
same episode seeds. It prints, per network, the share of each meta-action over every AV
and step with the episodes' crashed and merged shares, then, for each episode, one word
per policy step with one letter per AV in the agents' order (L lane left, I idle,
R lane right, A accelerate, D decelerate) and the step of any collision. A lane change
towards no usable lane is counted as chosen, though SUMO is left as it is
(``symco_sumo/sim/control.py``). A network trained with the safety shield plays with it
(docs/scenario.md): a request the shield replaced shows as the lower-case letter of the
action driven instead (``i`` idle, ``d`` decelerate), and the shares are of the requests.
``--out`` writes one row per agent and step (CSV; ``action`` requested, ``applied`` driven).
These are the action shares of docs/generator.md, "Why the 1-lane roads fail inside a pool".
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from symco_sumo.errors import SymcoError

LETTERS = "LIRAD"  # in the order of symco_sumo.sim.control's actions


def probe(checkpoint: str, networks: list[str], episodes: int, seed: int, randomness: float) -> list[dict]:
    """One row per (network, episode, step, agent): the greedy action and the outcome."""
    from symco_sumo.commands.evaluate import checkpoint_env
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.scenarios import expand_networks
    from symco_sumo.training import greedy_policy, policy_file

    ckpt = policy_file(checkpoint)
    trained = checkpoint_env(ckpt)
    pool = expand_networks(networks)
    env = MergeParallelEnv(networks=pool, randomness=randomness, **trained)  # as the network was trained
    policy, _ = greedy_policy(ckpt)
    rows = []
    try:
        for net in pool:
            for k in range(episodes):
                obs, _ = env.reset(seed=seed + k, options={"network": net})
                start, step = len(rows), 0
                while env.agents:
                    actions = policy(env, obs)
                    obs, _, _, _, infos = env.step(actions)
                    snap = env.snapshot
                    collided = [snap.ids[i] for i in np.flatnonzero(snap.collided)]
                    for agent in sorted(actions):
                        rows.append({"network": net, "episode": k, "seed": seed + k, "step": step, "agent": agent,
                                     "action": int(actions[agent]),
                                     "applied": int(infos.get(agent, {}).get("applied_action", actions[agent])),
                                     "collided": " ".join(collided)})
                    step += 1
                m = env.last_metrics
                for row in rows[start:]:
                    row["crashed"], row["merged"] = bool(m["crashed"]), bool(m["merged"])
    finally:
        env.close()
    return rows


def report(rows: list[dict]) -> str:
    """The shares per network and one line per episode."""
    from symco_sumo.sim.control import ACTION_NAMES

    lines = []
    for net in dict.fromkeys(r["network"] for r in rows):
        part = [r for r in rows if r["network"] == net]
        counts = Counter(r["action"] for r in part)
        ends = {r["episode"]: (r["crashed"], r["merged"]) for r in part}
        shares = ", ".join(f"{ACTION_NAMES[a]} {100 * counts[a] / len(part):.0f} %" for a in sorted(counts))
        replaced = sum(r["applied"] != r["action"] for r in part)
        if replaced:
            shares += f"; the shield replaced {100 * replaced / len(part):.0f} % of them"
        crashed = 100 * np.mean([c for c, _ in ends.values()])
        merged = 100 * np.mean([m for _, m in ends.values()])
        lines.append(f"{net}: {len(ends)} episodes, crashed {crashed:.0f} %, merged {merged:.0f} %; {shares}")
        for k in ends:
            episode = [r for r in part if r["episode"] == k]
            steps: dict[int, str] = {}
            crash = ""
            for r in episode:
                letter = LETTERS[r["action"]] if r["applied"] == r["action"] else LETTERS[r["applied"]].lower()
                steps[r["step"]] = steps.get(r["step"], "") + letter
            for r in episode:
                if r["collided"] and f"step {r['step']}:" not in crash:
                    crash += f"  [step {r['step']}: {r['collided']} collided]"
            c, m = ends[k]
            lines.append(f"  seed {episode[0]['seed']}: {'crashed' if c else 'no crash'}, "
                         f"{'merged' if m else 'not merged'}: {' '.join(steps.values())}{crash}")
    return "\n".join(lines) + "\n"


def main() -> int:
    p = argparse.ArgumentParser(prog="python scripts/probe_actions.py", description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", required=True, metavar="PATH",
                   help="a run directory or a weights file (best.pt, policy.pt, models/*.pt)")
    p.add_argument("--network", nargs="+", default=["merge_paper"], metavar="NET",
                   help="networks to play, the forms of `symco train --networks` (default merge_paper)")
    p.add_argument("--episodes", type=int, default=6, metavar="N", help="episodes per network (default 6)")
    p.add_argument("--seed", type=int, default=10000, metavar="S", help="first episode seed (default 10000)")
    p.add_argument("--randomness", default="low", metavar="LEVEL", help="low, medium, high or a number (default low)")
    p.add_argument("--out", type=Path, default=None, metavar="CSV", help="one row per agent and step (optional)")
    args = p.parse_args()
    if args.episodes < 1:
        p.error(f"--episodes: expected a positive integer, got {args.episodes}")
    try:
        from symco_sumo.config import parse_randomness

        rows = probe(args.checkpoint, args.network, args.episodes, args.seed, parse_randomness(args.randomness))
    except (SymcoError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(report(rows), end="")
    if args.out is not None:
        import pandas as pd

        from symco_sumo.files import write_csv

        write_csv(args.out, pd.DataFrame(rows))
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
