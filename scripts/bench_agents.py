"""Benchmark the learning core: gradient steps/s, batched inference latency, replay bytes.

For every registered network, at the CPU preset (4 x 10 x 64 x 16) and at the paper's size
(4 x 10 x 512 x 64): median gradient steps per second (batch 32, one ``DQNAgent.train_step`` each,
including replay sampling and the target forward pass) and median milliseconds per greedy query
for 4 AVs batched. Then the replay's bytes per transition at the paper's size for 4
interleaved agents in 18-step episodes. Uses CUDA when available (``--device auto``).

Usage:
    python scripts/bench_agents.py [--device auto|cpu|cuda] [--iters-cpu 20]
        [--iters-paper 3] [--networks conv3d mnih2013] [--skip-paper] [--malloc-tuned]
        [--threads N]

Each row runs in a fresh interpreter, so one network's memory does not slow the next.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
import torch

from symco_sumo.agents import NETWORKS, DQNAgent, DQNConfig, UniformReplay
from symco_sumo.agents.dqn import resolve_device
from symco_sumo.agents.replay import Transition

SIZES = {"cpu": (4, 10, 64, 16), "paper": (4, 10, 512, 64)}  # (C, T, H, W) as the env gives them
N_ACTIONS = 5
N_AVS = 4


def _random_frame(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    c, _, h, w = shape
    return rng.integers(0, 256, (c, h, w), dtype=np.uint8)


def _fill(buf_owner: DQNAgent | UniformReplay, shape: tuple[int, ...], n: int, seed: int) -> None:
    """n transitions from N_AVS interleaved agents, 18-step episodes, reset-padded history."""
    rng = np.random.default_rng(seed)
    stacks: list[np.ndarray] = [np.empty(0)] * N_AVS
    ages = [0] * N_AVS
    add = buf_owner.observe if isinstance(buf_owner, DQNAgent) else buf_owner.add
    for i in range(n):
        k = i % N_AVS
        if ages[k] == 0:
            stacks[k] = np.repeat(_random_frame(rng, shape)[:, None], shape[1], axis=1)
        nxt = np.concatenate([stacks[k][:, 1:], _random_frame(rng, shape)[:, None]], axis=1)
        ages[k] += 1
        end = ages[k] == 18
        add(
            Transition(
                stacks[k],
                int(rng.integers(N_ACTIONS)),
                float(rng.random()),
                nxt,
                False,
                float(rng.uniform(0, 300)),
                stream=k,
            )
        )
        stacks[k] = nxt
        if end:
            ages[k] = 0


def bench_network(name: str, shape: tuple[int, ...], iters: int, device: str) -> dict[str, float]:
    cfg = DQNConfig.paper().replace(
        network=name, replay_capacity=128, learning_starts=32, batch_size=32, device=device
    )
    agent = DQNAgent(cfg, shape, N_ACTIONS, seed=0)
    _fill(agent, shape, 96, seed=1)
    agent.train_step()  # warm-up: allocator, cuDNN autotuning, lazy init
    # Medians of single timings: this kind of shared machine is noisy.
    times = []
    for _ in range(iters):
        t0 = time.perf_counter()
        agent.train_step()  # ends in .tolist(): synchronises CUDA
        times.append(time.perf_counter() - t0)
    steps_per_s = 1.0 / float(np.median(times))

    obs = np.random.default_rng(2).integers(0, 256, (N_AVS, *shape), dtype=np.uint8)
    agent.act(obs, greedy=True)
    q_times = []
    for _ in range(max(5, 4 * iters)):
        t0 = time.perf_counter()
        agent.act(obs, greedy=True)  # host -> device -> host, as in deployment
        q_times.append(time.perf_counter() - t0)
    ms_per_query = 1e3 * float(np.median(q_times))
    return {
        "params": agent.q_network.parameter_count(),
        "steps_per_s": steps_per_s,
        "ms_per_query": ms_per_query,
    }


def bench_replay(shape: tuple[int, ...], n: int = 720) -> None:
    buf = UniformReplay(n, shape, np.uint8, seed=0)
    _fill(buf, shape, n, seed=3)
    naive = 2 * shape[1] * buf.frame_nbytes
    print(
        f"\nreplay at {shape}: {buf.bytes_per_transition:,.0f} B/transition used "
        f"({buf.live_frames / len(buf):.3f} frames/transition; {N_AVS} interleaved agents, "
        f"18-step episodes) vs {naive:,} B for two full uint8 stacks "
        f"(x{naive / buf.bytes_per_transition:.1f}); 10,000 transitions ~ "
        f"{10_000 * buf.bytes_per_transition / 2**30:.2f} GiB"
    )


def _run_isolated(
    name: str, size: str, iters: int, device: str, malloc_tuned: bool, threads: int
) -> dict:
    """One measurement in a fresh interpreter: a previous paper-size network's heap (GBs of
    activations) otherwise slows the next one's allocations several-fold on this kind of VM."""
    env = dict(os.environ)
    if malloc_tuned:
        # Keep freed memory in glibc's heap instead of unmapping it: no page faults per step.
        env["MALLOC_MMAP_THRESHOLD_"] = env["MALLOC_TRIM_THRESHOLD_"] = str(2**32)
    cmd = [sys.executable, __file__, "--one", name, size, str(iters), "--device", device]
    cmd += ["--threads", str(threads)]
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--device", default="auto", choices=["auto", "cpu", "cuda"])
    parser.add_argument("--iters-cpu", type=int, default=20, help="gradient steps, CPU preset")
    parser.add_argument("--iters-paper", type=int, default=3, help="gradient steps, paper size")
    parser.add_argument("--networks", nargs="+", default=sorted(NETWORKS), choices=sorted(NETWORKS))
    parser.add_argument("--skip-paper", action="store_true", help="CPU preset only")
    parser.add_argument(
        "--malloc-tuned",
        action="store_true",
        help="run each measurement with MALLOC_MMAP_THRESHOLD_/MALLOC_TRIM_THRESHOLD_ = 4 GiB",
    )
    parser.add_argument("--threads", type=int, default=0, help="torch threads (0: default)")
    parser.add_argument(
        "--one", nargs=3, metavar=("NETWORK", "SIZE", "ITERS"), help=argparse.SUPPRESS
    )
    args = parser.parse_args()

    device = resolve_device(args.device)
    if args.threads > 0:
        torch.set_num_threads(args.threads)
    if args.one:  # child process of _run_isolated
        name, size, iters = args.one
        print(json.dumps(bench_network(name, SIZES[size], int(iters), str(device.type))))
        return

    where = torch.cuda.get_device_name(device) if device.type == "cuda" else "CPU"
    print(
        f"device: {device} ({where}); torch {torch.__version__}; "
        f"threads {torch.get_num_threads()}; batch 32; inference batch {N_AVS} AVs; "
        f"malloc tuned: {args.malloc_tuned}; one fresh process per row"
    )
    print(f"{'size':6} {'network':11} {'params':>11} {'grad steps/s':>13} {'ms/query':>9}")
    for size in SIZES:
        if size == "paper" and args.skip_paper:
            continue
        iters = args.iters_paper if size == "paper" else args.iters_cpu
        for name in args.networks:
            r = _run_isolated(name, size, iters, str(device.type), args.malloc_tuned, args.threads)
            print(
                f"{size:6} {name:11} {r['params']:>11,} {r['steps_per_s']:>13.2f} "
                f"{r['ms_per_query']:>9.2f}"
            )
    bench_replay(SIZES["paper"])


if __name__ == "__main__":
    main()
