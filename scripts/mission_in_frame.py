"""How often the mission vehicle lies inside an agent's VelocityMap frame before it merges.

    python scripts/mission_in_frame.py NETWORK [NETWORK ...] [--flow 1800] [--episodes 10]
        [--frame=-38.4:89.6 --frame=-128:512] [--width 32] [--beacon 512]

The formation (``cooperative``) drives demand-mode episodes (AV share 0.25, HV mission,
validation seeds 500,000..); at every policy step before the mission vehicle has merged,
for every agent, the mission's Frenet offset ``s_mission - s_agent`` is compared with each
``--frame=BEHIND:AHEAD`` (metres, behind negative, hence the ``=``; a VelocityMap of
length L and behind fraction b spans ``-b L .. (1 - b) L``). Prints one line per network: the decision steps,
the share inside each frame, and the offset's 5th / 50th / 95th percentiles. The default
frames are the cpu map (128 m, 30 % behind) and the 640 m map of 20 % behind. Each share
is also given for the steps where the mission also lies within the frame's width (``--width``,
32 m: half of it to each side of the agent), with the lateral offset's percentiles, and
the share of steps in which a cpu map's mission beacon (``--beacon``, its
``mission_beacon_m``; what the agent knows of over V2V) marks the mission vehicle.
"""

from __future__ import annotations

import argparse
import sys
import warnings

import numpy as np


def _frame(text: str) -> tuple[float, float]:
    lo, _, hi = text.partition(":")
    try:
        lo_m, hi_m = float(lo), float(hi)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected BEHIND:AHEAD in metres, got {text!r}") from None
    if not lo_m < hi_m:
        raise argparse.ArgumentTypeError(f"expected BEHIND < AHEAD, got {text!r}")
    return lo_m, hi_m


def offsets(network: str, flow: float, episodes: int, beacon_m: float) -> np.ndarray:
    """``(3, steps)``: the mission's offset ahead of each agent and to its left [m], and
    whether the agent's beacon marks it (1 or 0), at each step before it merged."""
    from symco_sumo.config import TrafficConfig
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.observe import VelocityMapConfig
    from symco_sumo.policies import CooperativePolicy
    from symco_sumo.rollout import scripted
    from symco_sumo.snapshot import MISSION

    env = MergeParallelEnv(
        networks=(network,),
        observation=VelocityMapConfig.cpu(history=1, mission_beacon_m=beacon_m),
        traffic=TrafficConfig(demand="flow", flow_veh_h_lane=flow, av_share=0.25),
        mission="hv",
    )
    act = scripted(CooperativePolicy())
    found: list[tuple[float, float, float]] = []
    try:
        for ep in range(episodes):
            obs, _ = env.reset(seed=500_000 + ep)
            while env.agents:
                snap = env.snapshot
                mission = np.flatnonzero(snap.role == MISSION)
                if len(mission) and not snap.mission_merged:
                    m = mission[0]
                    for a in env.agents:
                        i = snap.index(a)
                        lit = float(obs[a][-1].any())
                        found.append((snap.s[m] - snap.s[i], snap.d[m] - snap.d[i], lit))
                obs, *_ = env.step(act(env, obs))
    finally:
        env.close()
    return np.asarray(found, dtype=np.float64).reshape(-1, 3).T


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("networks", nargs="+", help="networks (any form --networks takes)")
    ap.add_argument("--flow", type=float, default=1800.0, help="veh/h per main lane")
    ap.add_argument("--episodes", type=int, default=10, help="episodes per network")
    ap.add_argument("--frame", type=_frame, action="append", help="BEHIND:AHEAD [m] (repeatable)")
    ap.add_argument("--width", type=float, default=32.0, help="the frames' width [m] (cpu: 32)")
    ap.add_argument("--beacon", type=float, default=512.0, help="the beacon's reach [m]")
    args = ap.parse_args(argv)
    frames = args.frame or [(-38.4, 89.6), (-128.0, 512.0)]
    if args.episodes < 1:
        ap.error(f"--episodes: expected an integer >= 1, got {args.episodes}")
    if not (args.width > 0 and args.beacon > 0):
        ap.error(f"--width and --beacon: expected metres > 0, got {args.width:g}, {args.beacon:g}")
    from symco_sumo.errors import SymcoError

    warnings.simplefilter("ignore", RuntimeWarning)
    for net in args.networks:
        try:
            ds, dd, lit = offsets(net, args.flow, args.episodes, args.beacon)
        except SymcoError as e:
            print(f"mission_in_frame.py: error: {e}", file=sys.stderr)
            return 2
        if ds.size == 0:
            print(f"{net} at {args.flow:g} veh/h: no agent step before a merge")
            continue
        beside = np.abs(dd) <= args.width / 2
        inside = ", ".join(
            f"{lo:g}..{hi:g} m: {np.mean((ds >= lo) & (ds <= hi)):.1%} "
            f"({np.mean((ds >= lo) & (ds <= hi) & beside):.1%} within the width)"
            for lo, hi in frames
        )
        p5, p50, p95 = np.percentile(ds, [5, 50, 95])
        q5, q50, q95 = np.percentile(dd, [5, 50, 95])
        print(
            f"{net} at {args.flow:g} veh/h: {len(ds)} agent steps; inside {inside}; "
            f"offset p5 / p50 / p95 {p5:.0f} / {p50:.0f} / {p95:.0f} m ahead, "
            f"{q5:.0f} / {q50:.0f} / {q95:.0f} m left; beacon {args.beacon:g} m: {lit.mean():.1%}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
