"""Where a network parts from the formation: action agreement on the states it reaches itself.

    python scripts/imitation_agreement.py POLICY NETWORK [--flow 1200] [--episodes 20]
        [--sight BEHIND:AHEAD]

POLICY (a run directory, a weights file or a shipped model's name, as `symco benchmark
--policies` takes) drives every agent in demand traffic (AV share 0.25, HV mission, seeds
600,000.., the observation, shield and reward it trained with); at each step before the
mission vehicle has merged, the formation (``cooperative``) is asked what it would do in
the same state. Prints, per role the formation gives the agent (``guide``: the agent
nearest behind the mission, which brakes; ``ahead``: agents ahead of it, which open the
gap; ``behind``: the others) and per whether the mission lies inside the cpu map's frame
(38 m behind to 90 m ahead: ``near``, else ``far``), the agent steps and the share in which
the network chose the formation's action, then the most frequent (role, formation's action,
network's action) triples. ``--sight BEHIND:AHEAD`` asks the formation limited to that
stretch of road (``cooperative_view``, the teacher of a run that imitated it) instead: an
agent that does not count the mission there has the role ``blind`` (it drives as after the
merge), and the guide is the nearest behind among those that count it. With a map that has
the mission beacon, a step beyond the frame where the agent's newest frame draws no beacon
(it does not know of the mission over V2V, or the mission is beyond the beacon's reach) is
``dark`` instead of ``far``.
Actions: 0 lane left, 1 idle, 2 lane right, 3 faster, 4 slower.
Actions are compared by what they do: a speed step past the end of the agent's speed levels
(slower at the lowest, faster at the top under the lane's limit) keeps its speed, and a lane
change where there is no lane to go to keeps its lane; both count as idle.
"""

from __future__ import annotations

import argparse
import collections
import sys
import warnings

import numpy as np


def effective(
    action: int, level: int, top: int, can_left: bool = True, can_right: bool = True
) -> int:
    """``action`` as the controller carries it out at speed level ``level`` under the top
    level ``top`` (the lane limit's), with or without a lane to change to on each side
    (the snapshot's ``can_change_left`` / ``can_change_right``): a speed step that changes
    no speed and a lane change that changes no lane are idle."""
    from symco_sumo.sim.control import ACCELERATE, DECELERATE, IDLE, LANE_LEFT, LANE_RIGHT

    if (action == DECELERATE and level <= 0) or (action == ACCELERATE and level >= top):
        return IDLE
    if (action == LANE_LEFT and not can_left) or (action == LANE_RIGHT and not can_right):
        return IDLE
    return int(action)


def role_of(sees: bool, is_guide: bool, ahead: bool) -> str:
    """The formation's role for an agent: ``blind`` (it does not count the mission),
    ``guide``, ``ahead`` (of the mission) or ``behind``."""
    if not sees:
        return "blind"
    if is_guide:
        return "guide"
    return "ahead" if ahead else "behind"


def placement(near: bool, beacon: np.ndarray | None) -> str:
    """``near`` (the mission inside the cpu frame), ``far`` or ``dark`` (beyond it and
    ``beacon``, the agent's newest mission-beacon frame, blank); ``beacon`` None: a map
    without the channel, never dark."""
    if near:
        return "near"
    return "dark" if beacon is not None and not beacon.any() else "far"


def agreement(
    policy: str,
    network: str,
    flow: float,
    episodes: int,
    sight: tuple[float, float] | None = None,
):
    """``(steps, agreed, triples)``: Counters by (role, near/far) and (role, teacher, net);
    ``sight``: the teacher's (behind, ahead) [m], None for the unlimited formation."""
    from symco_sumo.benchmark.contenders import contender, make_player
    from symco_sumo.config import TrafficConfig
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.observe.config import VelocityMapConfig
    from symco_sumo.observe.velocity_map import BEACON_CHANNEL_NAME, channel_names
    from symco_sumo.policies import VIEW_SIGHT_M, CooperativePolicy, ViewCooperativePolicy
    from symco_sumo.rollout import scripted
    from symco_sumo.snapshot import MISSION

    c = contender(policy)
    env = MergeParallelEnv(
        networks=(network,),
        traffic=TrafficConfig(demand="flow", flow_veh_h_lane=flow, av_share=0.25),
        **({"mission": "hv"} | c.env),
    )
    asker = CooperativePolicy() if sight is None else ViewCooperativePolicy(sight_m=sight)
    student, teacher = make_player(c, env), scripted(asker)
    view = env.config.observation
    has_beacon = isinstance(view, VelocityMapConfig) and view.beacon_channel
    beacon = channel_names(view).index(BEACON_CHANNEL_NAME) if has_beacon else None
    steps: collections.Counter = collections.Counter()
    agreed: collections.Counter = collections.Counter()
    triples: collections.Counter = collections.Counter()
    try:
        for ep in range(episodes):
            obs, _ = env.reset(seed=600_000 + ep)
            while env.agents:
                snap = env.snapshot
                chosen = student(env, obs)
                mission = np.flatnonzero(snap.role == MISSION)
                if len(mission) and not snap.mission_merged:
                    asked = teacher(env, obs)
                    s_m = snap.s[mission[0]]
                    rows = {a: snap.index(a) for a in env.agents}
                    sees, guide = asker.guide_among(snap, list(rows.values()), s_m)
                    for a, i in rows.items():
                        state = (
                            int(snap.speed_level[i]),
                            int(snap.speed_level_top[i]),
                            bool(snap.can_change_left[i]),
                            bool(snap.can_change_right[i]),
                        )
                        net, formation = effective(chosen[a], *state), effective(asked[a], *state)
                        role = role_of(sees[i], i == guide, snap.s[i] > s_m)
                        near = -VIEW_SIGHT_M[0] <= s_m - snap.s[i] <= VIEW_SIGHT_M[1]
                        drawn = None if beacon is None else np.asarray(obs[a])[beacon, -1]
                        key = (role, placement(near, drawn))
                        steps[key] += 1
                        agreed[key] += int(net == formation)
                        triples[(role, formation, net)] += 1
                obs, *_ = env.step(chosen)
    finally:
        env.close()
    return steps, agreed, triples


def main(argv=None) -> int:
    from symco_sumo.commands.common import sight_pair

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policy", help="a run directory, weights file or shipped model")
    ap.add_argument("network", help="a network (any form --networks takes)")
    ap.add_argument("--flow", type=float, default=1200.0, help="veh/h per main lane")
    ap.add_argument("--episodes", type=int, default=20, help="episodes")
    ap.add_argument(
        "--sight",
        type=sight_pair,
        default=None,
        metavar="BEHIND:AHEAD",
        help="ask the formation limited to this stretch [m] (cooperative_view); default unlimited",
    )
    args = ap.parse_args(argv)
    if args.episodes < 1:
        ap.error(f"--episodes: expected an integer >= 1, got {args.episodes}")
    from symco_sumo.errors import SymcoError

    warnings.simplefilter("ignore", RuntimeWarning)
    try:
        steps, agreed, triples = agreement(
            args.policy, args.network, args.flow, args.episodes, args.sight
        )
    except SymcoError as e:
        print(f"imitation_agreement.py: error: {e}", file=sys.stderr)
        return 2
    for key in sorted(steps):
        print(f"{key[0]:6} {key[1]:4} {steps[key]:6} steps, agree {agreed[key] / steps[key]:.0%}")
    print("(role, formation's action, network's action): steps")
    for key, n in triples.most_common(12):
        print(f"{key}: {n}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
