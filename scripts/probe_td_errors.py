"""Probe: how a run's TD errors sit against the Huber loss's delta of 1.

    python scripts/probe_td_errors.py runs/bench_s7g/sim_w05_polyak_t5_s1/checkpoint.pt

Loads a ``checkpoint.pt`` (the learner with its replay), draws ``--batches`` uniform
mini-batches of ``--batch`` transitions from the replay (priorities ignored) and computes
each one's TD error ``target - Q(s, a)`` with the learner's own target
(``DQNAgent.td_target``: double DQN when the run used it, n-step discounts, ``reward_scale``). Prints the share of errors
beyond 1 in absolute value, where the Huber loss is an L1 loss (whose fit is the median
of the targets, not their mean), the median and 90th percentile of ``|error|`` and the mean
Q-value. The figures of docs/learning.md, "Session of 2026-12-17".
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from symco_sumo.agents.dqn import DQNAgent
from symco_sumo.agents.networks import as_input


def td_errors(agent: DQNAgent, batch) -> tuple[np.ndarray, np.ndarray]:
    """``target - Q(s, a)`` with the learner's own target (:meth:`DQNAgent.td_target`), and Q."""
    with torch.no_grad():
        obs = as_input(torch.from_numpy(batch.obs))
        q = agent.q_network(obs).gather(1, torch.from_numpy(batch.actions).long()[:, None])[:, 0]
        return (agent.td_target(batch) - q).numpy(), q.numpy()


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoint", help="a run's checkpoint.pt (it holds the replay)")
    p.add_argument("--batches", type=int, default=20)
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    torch.set_num_threads(1)
    agent = DQNAgent.load(args.checkpoint, device="cpu")
    rng = np.random.default_rng(args.seed)
    errors, values = [], []
    for _ in range(args.batches):
        idx = rng.integers(0, len(agent.replay), args.batch)
        e, q = td_errors(agent, agent.replay.get(idx, np.ones(args.batch, np.float32)))
        errors.append(e)
        values.append(q)
    e, q = np.abs(np.concatenate(errors)), np.concatenate(values)
    print(f"{args.checkpoint}: {len(e)} transitions ({agent.config.loss} loss); |TD error| > 1: "
          f"{100 * (e > 1).mean():.0f} %; median {np.median(e):.2f}; 90th percentile {np.percentile(e, 90):.1f}; "
          f"mean Q {q.mean():.1f}")


if __name__ == "__main__":
    main()
