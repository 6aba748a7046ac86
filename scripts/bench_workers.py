"""Benchmark: rollout env steps/s with 1 and N worker processes (and optionally Ray).

    python scripts/bench_workers.py [--episodes 24] [--workers 1 2] [--ray]

Each worker is a ``symco_sumo.training.worker.RolloutWorker`` in its own process (libsumo
runs one simulation per process) acting ε-greedily (ε = 1: no network forward pass is
skipped — every step runs the Q-network for all AVs) with the cpu-preset VelocityMap
observation, exactly as in training. Steps are policy steps of one env (1 s simulated).
"""

from __future__ import annotations

import argparse
import time

from symco_sumo.agents.dqn import DQNAgent, DQNConfig
from symco_sumo.parallel import WorkerPool
from symco_sumo.training import TrainConfig, env_spaces
from symco_sumo.training.worker import EpisodeJob, WorkerSpec, close_worker, play_episode


def measure(pool, spec, agent, episodes: int, n_workers: int) -> float:
    weights = {k: v.detach().cpu() for k, v in agent.q_network.state_dict().items()}

    def jobs(seeds):
        return [(spec, EpisodeJob(weights, None, 0.5, None, s)) for s in seeds]

    pool.map(play_episode, jobs([0] * n_workers))  # warm-up: SUMO start, imports
    steps = 0
    t0 = time.perf_counter()
    done = 0
    while done < episodes:
        for res in pool.map(play_episode, jobs(range(100 + done, 100 + done + n_workers))):
            steps += res["steps"]
        done += n_workers
    return steps / (time.perf_counter() - t0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=24)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--ray", action="store_true", help="also measure Ray tasks (local cluster)")
    args = parser.parse_args()

    cfg = TrainConfig(schedule="simultaneous")
    agents, space, n_actions = env_spaces(cfg.env)
    spec = WorkerSpec(cfg.env.to_dict(), cfg.dqn.network, space.shape, n_actions, 0)
    agent = DQNAgent(DQNConfig.cpu(), space.shape, n_actions, seed=0)
    print(f"{'rollouts':<28}{'env steps/s':>14}{'speed-up':>10}")
    base = None
    for n in args.workers:
        with WorkerPool(n) as pool:
            sps = measure(pool, spec, agent, args.episodes, n)
        close_worker()
        base = base or sps
        print(
            f"{f'{n} worker process(es)' if n > 1 else '1 (in-process)':<28}{sps:>14.1f}{sps / base:>10.2f}"
        )
    if args.ray:
        n = max(args.workers)
        with WorkerPool(n, ray="local") as pool:
            sps = measure(pool, spec, agent, args.episodes, n)
        print(f"{f'{n} Ray tasks':<28}{sps:>14.1f}{sps / base:>10.2f}")


if __name__ == "__main__":
    main()
