"""How far an AV must see for the formation's roles: the formation limited to a frame.

    python scripts/view_sight.py NETWORK [NETWORK ...] [--flow 1200 --flow 1800]
        [--episodes 100] [--sight=38.4:89.6 --sight=38.4:512]

``cooperative_view`` (``symco_sumo.policies.ViewCooperativePolicy``) counts the mission
vehicle only while it lies between BEHIND metres behind and AHEAD metres ahead of an AV;
a frame the formation needs is one where it merges as often as the unlimited formation
(``cooperative``, the first row). Demand-mode episodes (AV share 0.25, HV mission, the
shield on, validation seeds 500,000..), the same seeds for every row. Prints a Markdown
table, one row per sight, one column per network: crashed / merge failed % at each
``--flow`` in turn. BEHIND and AHEAD are distances (>= 0).
"""

from __future__ import annotations

import argparse
import sys
import warnings


def rates(network: str, flow: float, sights: list, episodes: int) -> list[tuple[float, float]]:
    """(crashed %, merge failed %) of the formation, then of each limited sight."""
    from symco_sumo.config import TrafficConfig
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.policies import CooperativePolicy, ViewCooperativePolicy
    from symco_sumo.rollout import run_episodes, scripted
    from symco_sumo.seeds import VALIDATION_SEED

    env = MergeParallelEnv(
        networks=(network,),
        traffic=TrafficConfig(demand="flow", flow_veh_h_lane=flow, av_share=0.25),
        mission="hv",
        shield=True,
    )
    out = []
    try:
        for sight in [None, *sights]:
            policy = CooperativePolicy() if sight is None else ViewCooperativePolicy(sight_m=sight)
            df = run_episodes(env, scripted(policy), episodes, VALIDATION_SEED, progress=False)
            out.append((100 * df["crashed"].mean(), 100 * df["merge_failed"].mean()))
    finally:
        env.close()
    return out


def main(argv=None) -> int:
    from symco_sumo.commands.common import sight_pair

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("networks", nargs="+", help="networks (any form --networks takes)")
    ap.add_argument(
        "--flow",
        type=float,
        action="append",
        help="veh/h per main lane (repeatable; default 1200 and 1800)",
    )
    ap.add_argument("--episodes", type=int, default=100, help="episodes per network and flow")
    ap.add_argument(
        "--sight", type=sight_pair, action="append", help="BEHIND:AHEAD [m] (repeatable)"
    )
    args = ap.parse_args(argv)
    flows = args.flow or [1200.0, 1800.0]
    sights = args.sight or [(38.4, 89.6), (38.4, 512.0)]
    if args.episodes < 1:
        ap.error(f"--episodes: expected an integer >= 1, got {args.episodes}")
    if any(f <= 0 for f in flows):
        ap.error(f"--flow: expected veh/h > 0, got {flows}")
    from symco_sumo.errors import SymcoError

    warnings.simplefilter("ignore", RuntimeWarning)
    columns = []
    for net in args.networks:
        try:
            columns.append([rates(net, f, sights, args.episodes) for f in flows])
        except SymcoError as e:
            print(f"view_sight.py: error: {e}", file=sys.stderr)
            return 2
    flows_txt = " / ".join(f"{f:g}" for f in flows)
    print(f"crashed / merge failed % at {flows_txt} veh/h, {args.episodes} episodes each\n")
    print("| sight behind, ahead [m] | " + " | ".join(args.networks) + " |")
    print("|---" * (len(args.networks) + 1) + "|")
    for i, sight in enumerate([None, *sights]):
        name = "unlimited (`cooperative`)" if sight is None else f"{sight[0]:g}, {sight[1]:g}"
        cells = [
            " · ".join(f"{c:.1f} / {m:.1f}" for c, m in (per_flow[i] for per_flow in col))
            for col in columns
        ]
        print(f"| {name} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
