"""Soak test: many episodes through one env, watching for leaks.

    python scripts/soak.py [--episodes 5000] [--backend libsumo|traci] [--policy idle|cooperative]

Runs the episodes (kinematics observation, a scripted policy in every AV, seeds 0, 1, …)
through one :class:`~symco_sumo.environment.MergeParallelEnv` and prints, at the start,
after the first episode (SUMO loaded: the baseline for growth), every ``episodes / 10``
episodes and at the end: this process's resident memory (VmRSS
from /proc/self/status), its open file descriptors (/proc/self/fd) and its SUMO child
processes (children whose name contains "sumo": none with libsumo, which runs SUMO in
this process; at most the one live ``sumo`` with traci). Linux only (/proc).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path


def rss_mib(pid: int | str = "self") -> float:
    """Resident set size of a process (default this one) [MiB]."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return float("nan")
    for line in status.splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024  # the kernel reports kB
    return float("nan")


def open_fds() -> int:
    return len(os.listdir("/proc/self/fd"))


def sumo_children() -> list[str]:
    """Names of this process's descendants whose name contains 'sumo'."""
    found, todo = [], [os.getpid()]
    while todo:
        pid = todo.pop()
        try:
            children = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
        except OSError:
            continue
        for child in children:
            todo.append(int(child))
            try:
                name = Path(f"/proc/{child}/comm").read_text().strip()
            except OSError:
                continue
            if "sumo" in name:  # with its own memory: traci's SUMO is not in our RSS
                found.append(f"{name}[{child}] RSS {rss_mib(child):.1f} MiB")
    return found


def report(label: str, episodes_done: int, t0: float, write=print) -> float:
    """Print one line of figures; returns the RSS [MiB]."""
    kids = sumo_children()
    rss = rss_mib()
    rate = episodes_done / (time.perf_counter() - t0) if episodes_done else 0.0
    write(
        f"{label:>6}  episodes {episodes_done:6d}  RSS {rss:8.1f} MiB  fds {open_fds():4d}  "
        f"sumo children {len(kids)}{' ' + ', '.join(kids) if kids else ''}  ({rate:.1f} episodes/s)"
    )
    return rss


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=5000, help="episodes to run (default 5000)")
    parser.add_argument(
        "--backend", choices=("libsumo", "traci"), default="libsumo", help="default libsumo"
    )
    parser.add_argument(
        "--policy", choices=("idle", "cooperative"), default="idle", help="default idle"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args()
    if args.episodes < 1:
        parser.error(f"--episodes: expected a positive integer, got {args.episodes}")

    from tqdm.auto import tqdm

    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import scripted

    env = MergeParallelEnv(observation="kinematics", backend=args.backend)
    policy = scripted(make_policy(args.policy, seed=0))
    every = max(1, args.episodes // 10)
    print(
        f"soak: {args.episodes} episodes, {args.backend}, policy {args.policy}, pid {os.getpid()}"
    )
    t0 = time.perf_counter()
    report("start", 0, t0)
    bar = tqdm(range(args.episodes), unit="ep", disable=args.no_progress, dynamic_ncols=True)
    steps = 0
    try:
        for k in bar:
            obs, _ = env.reset(seed=k)
            while env.agents:
                obs, _, _, _, _ = env.step(policy(env, obs))
                steps += 1
            if k == 0:
                warm = report("first", 1, t0, write=bar.write)
            elif (k + 1) % every == 0 and k + 1 < args.episodes:
                report("", k + 1, t0, write=bar.write)
        bar.close()
        end = report("end", args.episodes, t0)
    finally:
        env.close()
    wall = time.perf_counter() - t0
    print(
        f"{steps} policy steps in {wall:.0f} s ({steps / wall:.0f} steps/s); RSS growth since the first "
        f"episode {end - warm:+.1f} MiB; after close: fds {open_fds()}, sumo children {len(sumo_children())}"
    )


if __name__ == "__main__":
    main()
