"""Run a suite for a list of policies: one job per (policy, cell), in this process, in
worker processes or on Ray; resumable (docs/benchmark.md).

The output folder holds:

- ``benchmark.json``: the suite, its networks as played, the policies, each sitting's
  commit, command and wall time;
- ``episodes.csv``: one row per episode (policy, network, density, share, randomness,
  seed and every metric of :mod:`symco_sumo.metrics`), rewritten after every cell,
  floats to six significant digits;
- ``timing.csv``: the seconds each cell took in its worker.

A rerun into the same folder plays only the cells it does not hold (new policies
included); a folder of another suite is refused. Tables and figures: :mod:`.report`.
"""

from __future__ import annotations

import time
from pathlib import Path

from symco_sumo.benchmark.contenders import Contender, make_player
from symco_sumo.benchmark.suite import Suite
from symco_sumo.errors import ConfigError
from symco_sumo.resources import data_dirs

CELL_KEYS = ("network", "flow_veh_h_lane", "av_share", "randomness")
MANIFEST = "benchmark.json"


def _six_digits(x: float) -> str:
    """A float of episodes.csv to six significant digits (0.001 m in a 500 m distance; the
    tables round far coarser, and a suite of a dozen policies stays a few MB), written as a
    float (``12.0``, not ``12``) so that a column reads back with the dtype it had."""
    return repr(float(f"{x:.6g}"))


def resolve_networks(entries, generated_dir) -> list[tuple[str, str]]:
    """``(label, network entry)`` for every network of a suite: shipped names, ``.net.xml``
    / ``scenario.toml`` paths (relative ones also found beside the shipped networks), ``gen:A-B``
    (built under ``generated_dir``) and ``import:FILE`` (rebuilt by ``symco import`` under
    ``generated_dir/imported`` the first time)."""
    from symco_sumo.scenarios import expand_networks

    out: list[tuple[str, str]] = []
    for entry in entries:
        text = str(entry)
        if text.startswith("import:"):
            net = _imported(_found(text[len("import:") :]), Path(generated_dir) / "imported")
            out.append((Path(text).name.split(".")[0], net))
            continue
        if not text.startswith("gen:") and text.endswith((".xml", ".toml")):
            text = _found(text)
        for net in expand_networks([text], generated_dir):
            label = net if "/" not in net and not net.endswith(".xml") else _label(net)
            out.append((label, net))
    labels = [label for label, _ in out]
    if len(set(labels)) != len(labels):
        raise ConfigError(f"suite networks: two networks share a name in {labels}")
    return out


def _label(path: str) -> str:
    p = Path(path)
    return p.parent.name if p.name == "scenario.toml" else p.name.split(".")[0]


def _found(path: str) -> str:
    p = Path(path)
    if p.exists() or p.is_absolute():
        return str(p)
    shipped = data_dirs().networks.parent / p
    return str(shipped) if shipped.exists() else str(p)


def _imported(source: str, folder: Path) -> str:
    from symco_sumo.sim.importer import import_scenario

    name = Path(source).name.split(".")[0]
    target = folder / name
    scenario = target / "scenario.toml"
    if not scenario.is_file():
        folder.mkdir(parents=True, exist_ok=True)
        import_scenario(source, target)
    return str(scenario)


def play_cell(
    c: Contender, network: str, cell: dict, episodes: int, seed: int, ssm: bool, worker: bool
):
    """One job: ``episodes`` episodes of policy ``c`` in one cell; ``(rows, seconds)``.
    ``worker``: in a process of a pool, where torch keeps to one thread (two workers' torch
    thread pools on two cores spin against each other: a cell took 8x as long)."""
    import warnings

    if worker:
        import torch

        torch.set_num_threads(1)

    from symco_sumo.config import SafetyConfig, TrafficConfig
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.rollout import run_episodes

    warnings.simplefilter("ignore", RuntimeWarning)  # a TraCI fallback says it once
    start = time.perf_counter()
    traffic = TrafficConfig(
        demand="flow",
        flow_veh_h_lane=cell["flow_veh_h_lane"],
        av_share=cell["av_share"],
        ramp_flow_veh_h=cell["ramp_flow_veh_h"],
    )
    fields: dict = {"mission": "hv"} | c.env
    env = MergeParallelEnv(
        networks=(network,),
        traffic=traffic,
        randomness=cell["randomness"],
        safety=SafetyConfig(ssm=ssm),
        **fields,
    )
    try:
        policy = make_player(c, env)
        df = run_episodes(env, policy, episodes, seed, progress=False)
    finally:
        env.close()
    keys = {k: cell[k] for k in CELL_KEYS} | {"policy": c.label, "mission": fields["mission"]}
    rows = [keys | {k: v for k, v in r.items() if k != "network"} for r in df.to_dict("records")]
    return rows, time.perf_counter() - start


def _manifest(out: Path, suite: Suite, networks, contenders, reference: str | None) -> dict:
    from symco_sumo.files import read_json

    path = out / MANIFEST
    new: dict = {
        "suite": suite.to_dict(),
        "networks": [list(n) for n in networks],
        "policies": [c.label for c in contenders],
        "reference": reference,
        "sittings": [],
    }
    if not path.exists():
        return new
    old = read_json(path, "benchmark manifest")
    if old.get("suite") != new["suite"]:
        raise ConfigError(
            f"{out}: holds the results of suite {old.get('suite', {}).get('name')!r} with other "
            "settings; give another --out (or the same suite)"
        )
    labels = list(dict.fromkeys([*old["policies"], *new["policies"]]))
    return old | {"policies": labels, "reference": reference or old.get("reference")}


def run_benchmark(
    suite: Suite,
    contenders: list[Contender],
    out: Path,
    *,
    networks: list[tuple[str, str]],
    reference: str | None = None,
    workers: int = 1,
    ray: str | None = None,
    ssm: bool = True,
    progress: bool = True,
    command: str = "",
) -> dict:
    """Play every cell of ``suite`` not yet in ``out`` for every contender; returns the
    manifest. Interrupted, what finished is kept (module docstring)."""
    import pandas as pd
    from tqdm.auto import tqdm

    from symco_sumo.files import git_commit, locked_dir, read_csv_log, write_csv, write_json
    from symco_sumo.parallel import WorkerPool

    out.mkdir(parents=True, exist_ok=True)
    with locked_dir(out, "symco benchmark"):
        manifest = _manifest(out, suite, networks, contenders, reference)
        episodes_path, timing_path = out / "episodes.csv", out / "timing.csv"
        have = read_csv_log(episodes_path, "benchmark episodes") if episodes_path.exists() else None
        timing = read_csv_log(timing_path, "benchmark timing") if timing_path.exists() else None
        done = set()
        if have is not None and len(have):
            counts = have.groupby(["policy", *CELL_KEYS]).size()
            done = {k for k, n in counts.items() if n >= suite.episodes}
        expanded = [
            {**cell, "network": label, "_entry": entry}
            for label, entry in networks
            for cell in suite.grid()
        ]
        jobs, keys = [], []
        pooled = workers > 1 or ray is not None  # the cells run in worker processes
        for c in contenders:
            for cell in expanded:
                key = (c.label, *(cell[k] for k in CELL_KEYS))
                if key in done:
                    continue
                jobs.append((c, cell["_entry"], cell, suite.episodes, suite.seed, ssm, pooled))
                keys.append(key)
        sitting = {
            "commit": git_commit(),
            "command": command,
            "cells": len(jobs),
            "workers": workers,
            "ray": ray,
        }
        started = time.time()
        frames = [have] if have is not None and len(have) else []
        timings = [timing] if timing is not None and len(timing) else []
        bar = tqdm(
            total=len(jobs) * suite.episodes,
            desc=f"benchmark {suite.name}",
            unit="ep",
            disable=not progress or not jobs,
            dynamic_ncols=True,
        )
        try:
            if jobs:
                with WorkerPool(min(workers, len(jobs)), ray=ray) as pool:
                    for i, (rows, seconds) in pool.as_completed(play_cell, jobs):
                        frames.append(pd.DataFrame(rows))
                        row = dict(zip(("policy", *CELL_KEYS), keys[i], strict=True))
                        timings.append(pd.DataFrame([row | {"seconds": round(seconds, 3)}]))
                        write_csv(
                            episodes_path,
                            pd.concat(frames, ignore_index=True),
                            float_format=_six_digits,
                        )
                        write_csv(timing_path, pd.concat(timings, ignore_index=True))
                        bar.update(suite.episodes)
        finally:
            bar.close()
            sitting["wall_s"] = round(time.time() - started, 1)
            if jobs:
                manifest["sittings"].append(sitting)
            write_json(out / MANIFEST, manifest)
    return manifest
