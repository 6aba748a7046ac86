"""Probe: a network's greedy Q-values step by step, beside what scripted AVs earn.

    python scripts/probe_values.py runs/bench_s6/sim_w05_polyak_n3_s0 --weights latest --seeds 10000 10001

For each seed it plays one greedy episode and prints, per policy step, every AV's action,
``av_0``'s Q-values and each AV's max Q. Then it prints ``av_0``'s discounted return
(gamma of the run) under idle AVs and the scripted formation on seeds 100-102. These are
the figures of docs/learning.md, "Session of 2026-12-16 (evening)".
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from symco_sumo.agents.networks import as_input, stack_shape
from symco_sumo.commands.evaluate import checkpoint_env, checkpoint_train_config
from symco_sumo.environment import parallel_env
from symco_sumo.policies import make_policy
from symco_sumo.rollout import scripted
from symco_sumo.training import greedy_policy, policy_file


def discounted_return(env, policy, seed: int, gamma: float) -> float:
    obs, _ = env.reset(seed=seed)
    total, discount = 0.0, 1.0
    while env.agents:
        obs, rewards, *_ = env.step(policy(env, obs))
        total += discount * rewards.get("av_0", 0.0)
        discount *= gamma
    return total


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", help="a run directory or weights file")
    p.add_argument("--weights", default="auto", help="auto, best, latest or disseminated")
    p.add_argument("--seeds", type=int, nargs="+", default=[10000, 10001])
    args = p.parse_args()

    ckpt = policy_file(args.run, args.weights)
    trained = checkpoint_env(ckpt)
    gamma = checkpoint_train_config(ckpt).dqn.gamma
    policy, agent = greedy_policy(ckpt, device="cpu")
    shape = stack_shape(agent.obs_shape)
    env = parallel_env(**trained)  # as the network was trained: its observation, reward and shield
    try:
        for seed in args.seeds:
            obs, _ = env.reset(seed=seed)
            t = 0
            while env.agents:
                actions = policy(env, obs)
                batch = np.stack([obs[a].reshape(shape) for a in env.agents])
                with torch.no_grad():
                    q = agent.q_network(as_input(torch.from_numpy(batch))).numpy()
                print(f"seed {seed} t {t}: actions {list(actions.values())}  Q(av_0) {np.round(q[0], 1)}  "
                      f"max Q {np.round(q.max(1), 1)}")
                obs, *_ = env.step(actions)
                t += 1
            m = env.last_metrics
            print(f"seed {seed}: crashed {m['crashed']}, merge failed {m['merge_failed']}")
    finally:
        env.close()
    env = parallel_env(observation="kinematics", reward=trained["reward"])
    try:
        for name in ("idle", "cooperative"):
            values = [discounted_return(env, scripted(make_policy(name)), s, gamma) for s in (100, 101, 102)]
            print(f"{name}: av_0's discounted return (gamma {gamma:g}) on seeds 100-102: "
                  + ", ".join(f"{v:.1f}" for v in values))
    finally:
        env.close()


if __name__ == "__main__":
    main()
