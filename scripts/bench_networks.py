"""Benchmark: what training over a pool of networks costs against one network, in one run.

    python scripts/bench_networks.py [--pool merge_paper merge_2lane merge_curve gen:0-4]
        [--copies 4] [--env-episodes 40] [--train-episodes 40] [--rounds 2]

The budget for the pool: training over many networks should cost at most 1.2x the
single-network recipe per episode. Three figures, each for merge_paper alone and for the
pool, alternated ``--rounds`` times in this process so that both see the same machine:

- the pool's one-off set-up: analysing every network (``analyze_network``, cached per
  process afterwards), in ms per network;
- env: episodes of idle AVs with the cpu-preset VelocityMaps, every episode on the network its
  seed draws (SUMO reloads the drawn .net.xml at reset; no netconvert), in ms per episode
  and per policy step;
- training: the learning recipe (``sim_w05`` of scripts/bench_learning.py: simultaneous,
  half-width Conv3D, one gradient step per transition; no validation), in s per episode and
  per policy step.

The ratio is pool / single. Episodes on other networks can be longer or shorter (a crash
ends one), so the per-step ratio is the cost of the pool itself, the per-episode ratio what
a run pays. A third arm, ``copies``, trains over ``--copies`` byte-identical copies of
merge_paper's folder at different paths: a pool whose episodes are merge_paper's own (the
same seeds give the same traffic), so its per-episode ratio is what the pool machinery
costs (the draw, one analysis per file, SUMO loading the drawn file) with the episode
lengths held equal.
"""

from __future__ import annotations

import argparse
import math
import statistics
import tempfile
import time
from pathlib import Path

SINGLE = ("merge_paper",)


def analysis_ms(pool: tuple[str, ...]) -> float:
    """Mean ms to analyse one network of the pool (uncached)."""
    from symco_sumo.scenarios import network_source
    from symco_sumo.sim.network import analyze_network

    t0 = time.perf_counter()
    for name in pool:
        src = network_source(name)
        analyze_network(src.net_path, main_route=src.main_route, ramp_edge=src.ramp_edge)
    return 1000 * (time.perf_counter() - t0) / len(pool)


def bench_env(networks: tuple[str, ...], episodes: int) -> tuple[float, float, float]:
    """(ms per episode, ms per policy step, ms per reset) of idle AVs over ``networks``."""
    from symco_sumo.environment import MergeParallelEnv

    env = MergeParallelEnv(networks=networks, scenario=None)
    try:
        env.reset(seed=0)  # starts SUMO
        steps = 0
        reset_s = 0.0
        t0 = time.perf_counter()
        for k in range(episodes):
            t1 = time.perf_counter()
            env.reset(seed=1000 + k)
            reset_s += time.perf_counter() - t1
            while env.agents:
                env.step({a: 1 for a in env.agents})
                steps += 1
        dt = time.perf_counter() - t0
    finally:
        env.close()
    return 1000 * dt / episodes, 1000 * (dt - reset_s) / max(steps, 1), 1000 * reset_s / episodes


def bench_train(networks: tuple[str, ...], episodes: int) -> tuple[float, float]:
    """(s per episode, s per policy step) of the learning recipe over ``networks``."""
    import pandas as pd

    from symco_sumo.training import TrainConfig, Trainer

    base = TrainConfig()
    env = base.env.replace(networks=networks, scenario=None) if len(networks) > 1 else base.env
    cfg = base.replace(
        env=env,
        episodes=episodes,
        schedule="simultaneous",
        validate_every=0,
        checkpoint_every=episodes,
        dqn=base.dqn.replace(network_width=0.5),
    )
    with tempfile.TemporaryDirectory(prefix="bench_networks_") as tmp:
        run = Path(tmp) / "run"
        t0 = time.perf_counter()
        Trainer(cfg, run, progress=False).run()
        dt = time.perf_counter() - t0
        log = pd.read_csv(run / "train_log.csv")
    # policy steps, approximately: every AV stores one transition per step
    steps = float(log["transitions"].iloc[-1]) / env.traffic.n_avs
    return dt / episodes, dt / max(steps, 1.0), math.nan


def copies_of_merge_paper(k: int, root: Path) -> tuple[str, ...]:
    """``k`` copies of merge_paper's folder (net and scenario.toml) under ``root``, as pool
    entries: each is its own file to the env, and plays as merge_paper does."""
    import shutil

    from symco_sumo.scenarios import network_source

    src = network_source("merge_paper").net_path.parent
    nets = []
    for i in range(k):
        dst = root / f"merge_paper_copy{i}"
        shutil.copytree(src, dst)
        nets.append(str(dst / "merge_paper.net.xml"))
    return tuple(nets)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument(
        "--pool",
        nargs="+",
        default=["merge_paper", "merge_2lane", "merge_curve", "gen:0-4"],
        help="the pool's --networks entries (default: the shipped three and generator seeds 0-4)",
    )
    p.add_argument(
        "--copies",
        type=int,
        default=4,
        help="copies of merge_paper in the third arm (default 4; 0 leaves the arm out)",
    )
    p.add_argument(
        "--env-episodes", type=int, default=40, help="env episodes per measurement (default 40)"
    )
    p.add_argument(
        "--train-episodes", type=int, default=40, help="training episodes per run (default 40)"
    )
    p.add_argument("--rounds", type=int, default=2, help="alternations of the arms (default 2)")
    args = p.parse_args()

    from symco_sumo.scenarios import expand_networks

    if args.copies < 0 or args.rounds < 1 or args.env_episodes < 1 or args.train_episodes < 0:
        p.error("--copies and --train-episodes must be >= 0, --rounds and --env-episodes >= 1")
    pool = expand_networks(args.pool)
    print(
        f"pool of {len(pool)} networks: {', '.join(Path(n).stem.removesuffix('.net') for n in pool)}"
    )
    print(f"analysis: {analysis_ms(pool):.0f} ms per network, once per process")
    with tempfile.TemporaryDirectory(prefix="bench_copies_") as tmp:
        arms = {"single": SINGLE, "pool": pool}
        if args.copies:
            arms["copies"] = copies_of_merge_paper(args.copies, Path(tmp))
        figures: dict[tuple[str, str], list[tuple[float, float, float]]] = {}
        for r in range(args.rounds):
            for label, nets in arms.items():
                figures.setdefault(("env", label), []).append(bench_env(nets, args.env_episodes))
                if args.train_episodes:
                    figures.setdefault(("train", label), []).append(
                        bench_train(nets, args.train_episodes)
                    )
                print(f"round {r + 1}: {label} done", flush=True)
    others = [a for a in arms if a != "single"]
    print()
    print("| what | single | " + " | ".join(f"{a} | ratio {a} / single" for a in others) + " |")
    print("|---|---|" + "---|---|" * len(others))
    rows = (
        ("env", "per episode", 0, "ms"),
        ("env", "per policy step (reset apart)", 1, "ms"),
        ("env", "per reset", 2, "ms"),
        ("train", "per episode", 0, "s"),
        ("train", "per policy step", 1, "s"),
    )
    for key, what, i, unit in rows:
        if (key, "single") not in figures:
            continue
        single = statistics.median(x[i] for x in figures[(key, "single")])
        cells = []
        for a in others:
            value = statistics.median(x[i] for x in figures[(key, a)])
            cells.append(f"{value:.3g} {unit} | {value / single:.2f}")
        name = (
            "env (idle AVs, VelocityMaps)"
            if key == "env"
            else "training (sim_w05, learning included)"
        )
        print(f"| {name}, {what} | {single:.3g} {unit} | " + " | ".join(cells) + " |")
    print(
        f"\nmedians of {args.rounds} rounds; env {args.env_episodes} episodes, training "
        f"{args.train_episodes} episodes per measurement"
        + (f"; copies: {args.copies} copies of merge_paper" if args.copies else "")
    )


if __name__ == "__main__":
    main()
