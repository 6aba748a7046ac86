"""Benchmark: env policy steps/s against raw libsumo on the same traffic, in one run.

    python scripts/bench_env.py [--episodes 10] [--rounds 5] [--highway-env]

Prints, for the default scenario (merge_paper, ~20 vehicles at a time, 1 s of simulated time per
policy step = 10 SUMO steps of 0.1 s):

- raw libsumo: the same episodes (same route files and seeds) stepped with
  ``simulationStep`` only — no reads, no control;
- env, kinematics observation, all AVs idle (control + subscriptions + reward + metrics);
- env, cpu-preset VelocityMap stack for all 4 AVs;
- env, paper-size VelocityMap stacks (10 x 4 x 512 x 64) for all 4 AVs (uint8);
- optionally highway-env ``merge-v0`` with its default observation (pip install highway-env).

Ratios are against the raw run measured in this same process. The env runs without
SUMO's SSM device (the raw runs replay its route files; the device's cost:
scripts/bench_safety.py).
"""

from __future__ import annotations

import argparse
import time


def bench_env(episodes: int, **options) -> tuple[float, list[tuple[int, str, int]], float]:
    """Env policy steps/s; each episode's (seed, route file text, policy steps); and the
    mean number of vehicles in the simulation per policy step."""
    from symco_sumo.config import SafetyConfig
    from symco_sumo.environment import MergeParallelEnv

    env = MergeParallelEnv(safety=SafetyConfig(ssm=False), **options)
    env.reset(seed=0)  # warm-up: starts SUMO
    steps = 0
    vehicles = 0
    episodes_run = []
    t0 = time.perf_counter()
    for k in range(episodes):
        env.reset(seed=1000 + k)
        text = (env._tmp / "episode.rou.xml").read_text()
        n = 0
        while env.agents:
            env.step({a: 1 for a in env.agents})
            vehicles += len(env.snapshot)
            n += 1
        steps += n
        episodes_run.append((1000 + k, text, n))
    dt = time.perf_counter() - t0
    env.close()
    return steps / dt, episodes_run, vehicles / max(steps, 1)


def bench_raw(episodes_run, substeps: int) -> float:
    """The same episodes with libsumo stepping only (load + simulationStep).

    Same route files, seeds, SUMO options (the env backend's own argument list) and
    number of policy steps per episode as the env run that produced ``episodes_run``.
    """
    import tempfile
    from pathlib import Path

    import libsumo
    import sumolib

    from symco_sumo.environment import _network
    from symco_sumo.scenarios import resolve
    from symco_sumo.sim.backend import SumoBackend
    from symco_sumo.sim.traffic import VTYPES_PATH

    src = resolve("merge_paper")
    backend = SumoBackend(_network(src.net_path, src.main_route, src.ramp_edge), vtypes=VTYPES_PATH)
    tmp = Path(tempfile.mkdtemp())
    runs = []
    for seed, text, n in episodes_run:
        p = tmp / f"r{seed}.rou.xml"
        p.write_text(text)
        runs.append((backend._args(seed, p, None), n))

    libsumo.start([sumolib.checkBinary("sumo"), *runs[0][0]])
    steps = 0
    t0 = time.perf_counter()
    for args, n in runs:
        libsumo.load(args)
        libsumo.simulationStep()  # the env's reset also inserts the t = 0 vehicles
        for _ in range(n):
            for _ in range(substeps):
                libsumo.simulationStep()
            steps += 1
    dt = time.perf_counter() - t0
    libsumo.close()
    return steps / dt


def bench_highway_env(steps: int = 300) -> tuple[float, int, int] | None:
    """highway-env merge-v0 policy steps/s (ego IDLE), its number of vehicles and its
    simulation steps per policy step."""
    import warnings

    try:
        import gymnasium
        import highway_env  # noqa: F401
    except ImportError:
        return None
    with warnings.catch_warnings():  # "merge-v0 is out of date": keep v0, the one named in the docs
        warnings.simplefilter("ignore")
        env = gymnasium.make("merge-v0")
    env.reset(seed=0)
    n_vehicles = len(env.unwrapped.road.vehicles)
    cfg = env.unwrapped.config
    substeps = int(cfg["simulation_frequency"] // cfg["policy_frequency"])
    n = 0
    t0 = time.perf_counter()
    while n < steps:
        _, _, term, trunc, _ = env.step(1)
        n += 1
        if term or trunc:
            env.reset()
    rate = n / (time.perf_counter() - t0)
    env.close()
    return rate, n_vehicles, substeps


def main() -> None:
    import statistics

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--episodes",
        type=lambda s: max(1, int(s)),
        default=10,
        help="episodes per measurement and round (default 10)",
    )
    parser.add_argument(
        "--rounds",
        type=lambda s: max(1, int(s)),
        default=5,
        help="rounds; each measures every row once, in turn (default 5)",
    )
    parser.add_argument("--highway-env", action="store_true", help="also time highway-env merge-v0")
    args = parser.parse_args()

    # Rows are measured in turn, round after round, and each row reports its median over
    # the rounds: a noisy machine then slows every row alike instead of one of them.
    rows = {k: [] for k in ("raw", "kin", "vm", "paper", "hw")}
    n_ours = 0.0
    hw_info = None
    for _ in range(args.rounds):
        kin, routes, n_ours = bench_env(args.episodes, observation="kinematics")
        rows["kin"].append(kin)
        rows["raw"].append(bench_raw(routes, substeps=10))
        rows["vm"].append(
            bench_env(
                args.episodes, observation="velocity_map", observation_options={"preset": "cpu"}
            )[0]
        )
        rows["paper"].append(
            bench_env(
                max(2, args.episodes // 3),
                observation="velocity_map",
                observation_options={"preset": "paper", "dtype": "uint8"},
            )[0]
        )
        if args.highway_env:
            hw_info = bench_highway_env(steps=30 * args.episodes)
            if hw_info is not None:
                rows["hw"].append(hw_info[0])
    med = {k: statistics.median(v) for k, v in rows.items() if v}
    raw = med["raw"]
    print(f"median of {args.rounds} rounds, {args.episodes} episodes each")
    print(f"{'measurement':<48}{'policy steps/s':>16}{'cost vs raw':>14}")
    print(f"{'raw libsumo (10 x 0.1 s steps, no reads)':<48}{raw:>16.1f}{1.0:>14.2f}")
    print(f"{'env, kinematics, 4 AVs idle':<48}{med['kin']:>16.1f}{raw / med['kin']:>14.2f}")
    print(f"{'env, cpu VelocityMap stack, 4 AVs':<48}{med['vm']:>16.1f}{raw / med['vm']:>14.2f}")
    print(
        f"{'env, paper VelocityMap stack uint8, 4 AVs':<48}{med['paper']:>16.1f}{raw / med['paper']:>14.2f}"
    )
    print(
        f"VelocityMap (cpu) adds {100 * (med['kin'] / med['vm'] - 1):.0f} % per step over kinematics"
    )
    if args.highway_env:
        if hw_info is None:
            print("highway-env not installed (pip install 'symco-sumo[bench]')")
        else:
            _, n_hw, sub_hw = hw_info
            print(f"{'highway-env merge-v0, default observation':<48}{med['hw']:>16.1f}")
            print(
                f"ours (cpu VelocityMap, 4 AVs) / highway-env = {med['vm'] / med['hw']:.2f}x "
                f"(highway-env: 1 controlled vehicle of {n_hw}, {sub_hw} steps per policy step; "
                f"ours: 4 AVs of {n_ours:.0f} vehicles on average, 10 SUMO steps per policy step)"
            )


if __name__ == "__main__":
    main()
