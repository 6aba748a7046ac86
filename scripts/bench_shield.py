"""Benchmark: what the safety shield costs per policy step, in one run.

    python scripts/bench_shield.py [--scenario merge_2lane] [--episodes 5] [--rounds 5] [--calls 20]

Plays ``--episodes`` episodes of random AVs (kinematics observation), keeping every
policy step's snapshot, then prints the median over ``--rounds`` of

- ``safe_requests`` (:mod:`symco_sumo.shield`) on those snapshots for the live AVs,
  µs per policy step (each snapshot judged ``--calls`` times);
- a whole env step with the shield off and on, on the same seeds and random draws, µs
  per policy step, and their ratio (the trajectories differ: unshielded random AVs crash
  within a few steps, shielded ones drive the whole episode).

Rounds alternate off and on, so a busy machine slows both alike.
"""

from __future__ import annotations

import argparse
import statistics
import time


def play(env, episodes: int) -> tuple[float, list]:
    """Seconds per env step over ``episodes`` seeded random episodes, and every step's
    snapshot with the live AVs' rows (for the shield alone)."""
    import numpy as np

    states, spent, steps = [], 0.0, 0
    for k in range(episodes):
        rng = np.random.default_rng(k)
        env.reset(seed=k)
        while env.agents:
            snap = env.snapshot
            states.append((snap, [snap.index(a) for a in env.agents]))
            actions = {a: int(rng.integers(5)) for a in env.agents}
            t = time.perf_counter()
            env.step(actions)
            spent += time.perf_counter() - t
            steps += 1
    return spent / steps, states


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="merge_2lane")
    p.add_argument("--episodes", type=int, default=5)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--calls", type=int, default=20, help="safe_requests calls per snapshot")
    args = p.parse_args()

    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.shield import safe_requests

    off_s, on_s, rule_s = [], [], []
    for _ in range(args.rounds):
        for shield, out in ((False, off_s), (True, on_s)):
            env = MergeParallelEnv(scenario=args.scenario, observation="kinematics", shield=shield)
            try:
                per_step, states = play(env, args.episodes)
            finally:
                env.close()
            out.append(per_step)
        cfg = env.config
        t = time.perf_counter()
        for _ in range(args.calls):
            for snap, rows in states:
                safe_requests(
                    snap, rows, cfg.speed_levels_mps, cfg.policy_period_s, cfg.shield_margin_m
                )
        rule_s.append((time.perf_counter() - t) / (args.calls * len(states)))
    off, on, rule = (statistics.median(x) * 1e6 for x in (off_s, on_s, rule_s))
    print(
        f"{args.scenario}, random AVs, {args.episodes} episodes x {args.rounds} rounds (medians):"
    )
    print(f"  safe_requests alone      {rule:8.0f} us per policy step")
    print(f"  env step, shield off     {off:8.0f} us per policy step")
    print(f"  env step, shield on      {on:8.0f} us per policy step   ({on / off:.2f}x)")


if __name__ == "__main__":
    main()
