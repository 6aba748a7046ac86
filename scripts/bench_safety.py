"""What the safety metrics cost per policy step: SUMO's SSM device and its reads.

    python scripts/bench_safety.py [--episodes 20] [--repeats 3] [--demand platoon]

Figures (same process, same seeds, interleaved repeats, the fastest kept): env steps/s of
the scripted cooperative policy with the SSM device off and on (``SafetyConfig.ssm``), and
their ratio; only ``env.step`` is timed (a reset loads SUMO either way). Hard braking and
time loss are read in both.
"""

from __future__ import annotations

import argparse
import time
import warnings


def steps_per_s(env, policy, episodes: int, seed: int) -> float:
    steps, spent = 0, 0.0
    for k in range(episodes):
        obs, _ = env.reset(seed=seed + k)
        while env.agents:
            actions = policy(env, obs)
            t = time.perf_counter()
            obs, *_ = env.step(actions)
            spent += time.perf_counter() - t
            steps += 1
    return steps / spent


def main(argv=None) -> int:
    from symco_sumo.config import EnvConfig, SafetyConfig, TrafficConfig
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import scripted

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--episodes", type=int, default=20, help="episodes per measurement (default 20)"
    )
    ap.add_argument(
        "--repeats", type=int, default=3, help="interleaved repeats, fastest kept (default 3)"
    )
    ap.add_argument(
        "--demand", choices=("platoon", "flow"), default="platoon", help="traffic (default platoon)"
    )
    ap.add_argument(
        "--ssm-humans",
        type=int,
        default=SafetyConfig().ssm_humans,
        help="humans that carry the SSM device (default: SafetyConfig's)",
    )
    ap.add_argument(
        "--range",
        type=float,
        default=SafetyConfig().ssm_range_m,
        help="the SSM device's range, m (default: SafetyConfig's)",
    )
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    policy = scripted(make_policy("cooperative"))
    traffic = TrafficConfig(demand=args.demand)
    best = {False: 0.0, True: 0.0}
    for _ in range(args.repeats):
        for ssm in (False, True):
            env = MergeParallelEnv(
                EnvConfig(
                    traffic=traffic,
                    safety=SafetyConfig(
                        ssm=ssm, ssm_humans=args.ssm_humans, ssm_range_m=args.range
                    ),
                )
            )
            steps_per_s(env, policy, 2, 0)  # warm: SUMO started, caches filled
            best[ssm] = max(best[ssm], steps_per_s(env, policy, args.episodes, 10000))
            env.close()
    print(
        f"merge_paper, {args.demand} traffic, cooperative policy, {args.episodes} episodes, "
        f"SSM on the mission and {args.ssm_humans} humans"
    )
    print(f"SSM off: {best[False]:8.1f} env steps/s")
    print(
        f"SSM on:  {best[True]:8.1f} env steps/s  ({best[False] / best[True]:.3f}x per policy step)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
