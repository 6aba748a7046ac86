"""Where a policy step's time goes, and what each way of reading SUMO costs.

    python scripts/bench_breakdown.py [--episodes 20]

Part 1 — ms per policy step of each stage of ``MergeParallelEnv.step`` (kinematics
observation, 4 AVs idle): SUMO's 10 steps, the snapshot read, V2V visibility, reward,
observation, metrics.

Part 2 — ms per policy step of SUMO alone on the same episodes, reading all vehicles
(position, angle, speed, acceleration, lane, lane index, odometer, type) once per policy
step in four ways: not at all (raw), per-vehicle subscriptions (evaluated by SUMO on every
0.1 s step), one getter call per attribute and vehicle (the env's default with libsumo),
and one context subscription on the merge junction armed for the last step of the policy
step (the env's default with traci); the same with a 10 m range; one getter call's cost.

Part 3 — ms per ``env.reset``, and how much of it is SUMO's own ``libsumo.load``; the
per-episode route file's write to the system temp dir and to ``/dev/shm``.

The env runs without SUMO's SSM device (the raw runs replay its route files; the
device's cost: scripts/bench_safety.py).
"""

from __future__ import annotations

import argparse
import time

import numpy as np


def part1(episodes: int) -> None:
    from symco_sumo.config import SafetyConfig
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.reward import compute_rewards, visibility

    env = MergeParallelEnv(observation="kinematics", safety=SafetyConfig(ssm=False))
    env.reset(seed=0)
    total, n = 0.0, 0
    for ep in range(episodes):
        env.reset(seed=100 + ep)
        while env.agents:
            t0 = time.perf_counter()
            env.step({a: 1 for a in env.agents})
            total += time.perf_counter() - t0
            n += 1
    parts = dict.fromkeys(
        (
            "SUMO: 10 steps (advance)",
            "snapshot read + Frenet",
            "V2V visibility",
            "reward",
            "observation",
            "metrics",
        ),
        0.0,
    )
    m = 0
    for ep in range(episodes):
        env.reset(seed=100 + ep)
        be, cfg = env.backend, env.config
        for _ in range(env.max_policy_steps - 1):
            t = [time.perf_counter()]
            hit = be.advance(cfg.substeps)
            t.append(time.perf_counter())
            snap = be.snapshot()
            t.append(time.perf_counter())
            rows = [snap.index(a) for a in env.possible_agents]
            masks = visibility(snap, rows, cfg.perception_range_m, cfg.v2v)
            t.append(time.perf_counter())
            compute_rewards(snap, rows, masks, cfg.reward)
            t.append(time.perf_counter())
            env.observer.observe(snap, rows, masks)
            t.append(time.perf_counter())
            env.metrics.update(snap)
            t.append(time.perf_counter())
            for key, a, b in zip(parts, t, t[1:], strict=False):
                parts[key] += b - a
            m += 1
            if hit:
                break
    env.close()
    print(f"env.step, whole: {1e3 * total / n:.3f} ms per policy step ({n} steps)")
    for key, v in parts.items():
        print(f"  {key:<28}{1e3 * v / m:>8.3f} ms")


def part2(episodes: int) -> None:
    import libsumo

    from symco_sumo.config import SafetyConfig
    from symco_sumo.environment import MergeParallelEnv

    env = MergeParallelEnv(observation="kinematics", safety=SafetyConfig(ssm=False))
    env.reset(seed=0)
    be = env.backend
    anchor = be._anchor
    routes = []
    for ep in range(episodes):
        env.reset(seed=100 + ep)
        routes.append((100 + ep, (env._tmp / "episode.rou.xml").read_text()))
    env.close()
    import tempfile
    from pathlib import Path

    tmp = Path(tempfile.mkdtemp())
    files = []
    for seed, text in routes:
        p = tmp / f"r{seed}.rou.xml"
        p.write_text(text)
        files.append((seed, p))
    import sumolib

    libsumo.start([sumolib.checkBinary("sumo"), *be._args(*files[0], None)])
    v = libsumo.vehicle
    D = libsumo.CMD_GET_VEHICLE_VARIABLE

    def calls():
        for vid in v.getIDList():
            v.getPosition(vid), v.getAngle(vid), v.getSpeed(vid), v.getAcceleration(vid)
            v.getLaneID(vid), v.getLaneIndex(vid), v.getDistance(vid), v.getTypeID(vid)

    def run(mode: str) -> float:
        total, n = 0.0, 0
        for seed, p in files:
            libsumo.load(be._args(seed, p, None))
            libsumo.simulationStep()
            if mode == "per-vehicle subscriptions":
                for vid in v.getIDList():
                    v.subscribe(vid, be._vars)
            t0 = time.perf_counter()
            for _ in range(17):
                if mode.startswith("context subscription, armed"):
                    t_end = libsumo.simulation.getTime() + 1.0
                    rng = 10.0 if mode.endswith("10 m range") else be._ctx_range
                    libsumo.junction.subscribeContext(
                        anchor, D, rng, be._vars, t_end - 0.05, t_end + 0.05
                    )
                for _ in range(10):
                    libsumo.simulationStep()
                if mode == "per-vehicle subscriptions":
                    v.getAllSubscriptionResults()
                elif mode == "getter calls":
                    calls()
                elif mode.startswith("context subscription, armed"):
                    libsumo.junction.getContextSubscriptionResults(anchor)
                n += 1
            total += time.perf_counter() - t0
        return 1e3 * total / n

    modes = (
        "raw (no reads)",
        "per-vehicle subscriptions",
        "getter calls",
        "context subscription, armed",
        "context subscription, armed, 10 m range",
    )
    results = {mode: run(mode) for mode in modes}
    ids = v.getIDList()
    t0 = time.perf_counter()
    for _ in range(2000):
        for vid in ids:
            v.getSpeed(vid)
    getter_us = 1e6 * (time.perf_counter() - t0) / (2000 * len(ids))
    libsumo.close()
    raw = results[modes[0]]
    print("SUMO alone, 10 x 0.1 s steps + one read of all vehicles:")
    for mode, ms in results.items():
        print(f"  {mode:<42}{ms:>8.3f} ms  {ms / raw:>5.2f}x raw")
    print("  (the 10 m range reads almost no vehicle: it shows what the range search costs)")
    print(f"one libsumo getter call (vehicle.getSpeed, {len(ids)} vehicles): {getter_us:.2f} us")


def part3(episodes: int) -> None:
    """A reset: SUMO's load against everything else, and the route file's write."""
    import os
    import tempfile
    from pathlib import Path

    import libsumo

    from symco_sumo.config import SafetyConfig
    from symco_sumo.environment import MergeParallelEnv

    env = MergeParallelEnv(observation="kinematics", safety=SafetyConfig(ssm=False))
    env.reset(seed=0)
    load = 0.0
    real_load = libsumo.load

    def timed_load(args):
        nonlocal load
        t = time.perf_counter()
        real_load(args)
        load += time.perf_counter() - t

    libsumo.load = timed_load
    try:
        t0 = time.perf_counter()
        for ep in range(episodes):
            env.reset(seed=100 + ep)
        total = time.perf_counter() - t0
    finally:
        libsumo.load = real_load
    text = (env._tmp / "episode.rou.xml").read_text()
    env.close()
    print(
        f"env.reset: {1e3 * total / episodes:.2f} ms per episode, of which libsumo.load "
        f"{1e3 * load / episodes:.2f} ms ({episodes} episodes)"
    )
    dirs = {"system temp dir": tempfile.mkdtemp()}
    if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK):
        dirs["/dev/shm"] = tempfile.mkdtemp(dir="/dev/shm")
    for name, d in dirs.items():
        path = Path(d) / "episode.rou.xml"
        t0 = time.perf_counter()
        for _ in range(200):
            path.write_text(text)
        print(
            f"route file write ({len(text)} bytes) to {name}: {1e3 * (time.perf_counter() - t0) / 200:.3f} ms"
        )
        path.unlink()
        os.rmdir(d)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=20)
    args = parser.parse_args()
    np.random.seed(0)
    part1(args.episodes)
    part2(args.episodes)
    part3(3 * args.episodes)


if __name__ == "__main__":
    main()
