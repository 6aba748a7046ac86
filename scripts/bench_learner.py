"""Benchmark the DQN learner's gradient step on the CPU under variants: threads, network width,
batch size, memory format, torch.compile, oneDNN, the observation's frame history.

What is measured: ``DQNAgent.train_step()`` for the Conv3D Q-network at the cpu observation
preset, (C, T, H, W) = (4, 10, 64, 16), uint8 observations, 5 actions, ``DQNConfig.cpu()``
(double DQN, Huber loss, merge-aware replay) on ``device="cpu"``, the replay filled with
1,024 transitions from 4 interleaved agents in 18-step episodes. One gradient step is
replay sampling, the online forward/backward on the batch, the target forward and the
double-DQN online forward on the next states, and the Adam step. Each row reports the
median of ``--iters`` timed steps after 3 warm-up steps: ms per step, steps/s, ms per 1,000
training samples (ms per step / batch * 1000, to compare batch sizes) and the ratio of its
ms per step to the baseline row's. Ratios compare rows of the same invocation only (the
baseline is always measured first for that reason); figures from two invocations, or two
machines, are not comparable. The script prints figures and never checks them.

Usage:
    python scripts/bench_learner.py [--iters 20] [--variants baseline compile ...]
        [--csv PATH]

Each row runs in a fresh interpreter (with OMP_NUM_THREADS set to its torch thread count),
so one variant's memory, threads or compiled code do not affect the next. A variant that
fails (e.g. torch.compile without a working compiler) gets a row with the error instead of
figures.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time
from typing import Any

import torch

# scripts/ is sys.path[0] when this file is run as a script: share bench_agents' replay fill.
from bench_agents import N_ACTIONS, _fill

from symco_sumo.agents import DQNAgent, DQNConfig

SHAPE = (4, 10, 64, 16)  # (C, T, H, W), the cpu observation preset
N_FILL = 1024  # transitions in the replay before timing
WARMUP = 3  # untimed gradient steps

BASE: dict[str, Any] = {
    "width": 1.0,
    "batch": 32,
    "threads": 1,
    "channels_last": False,
    "compile": False,
    "mkldnn": True,
    "history": SHAPE[1],
}
# variant name -> changes to BASE; baseline first
VARIANTS: dict[str, dict[str, Any]] = {
    "baseline": {},
    "threads=2": {"threads": 2},
    "width=0.5": {"width": 0.5},
    "width=0.25": {"width": 0.25},
    "batch=64": {"batch": 64},
    "batch=16": {"batch": 16},
    "channels_last": {"channels_last": True},
    "compile": {"compile": True},
    "mkldnn_off": {"mkldnn": False},
    "width=0.5,threads=2": {"width": 0.5, "threads": 2},
    # the observation's frame history: the first Conv3d layer runs over every frame
    "width=0.5,history=5": {"width": 0.5, "history": 5},
    "width=0.5,history=4": {"width": 0.5, "history": 4},
}
COLUMNS = ("variant", "ms_per_step", "steps_per_s", "ms_per_1k_samples", "ratio", "note")


def measure(spec: dict[str, Any], iters: int) -> dict[str, Any]:
    """One row, in this process: median ms per ``train_step`` and a note."""
    torch.set_num_threads(spec["threads"])
    torch.backends.mkldnn.enabled = spec["mkldnn"]
    cfg = DQNConfig.cpu().replace(
        network="conv3d",
        network_width=spec["width"],
        batch_size=spec["batch"],
        learning_starts=N_FILL,
        device="cpu",
    )
    shape = (SHAPE[0], spec["history"], *SHAPE[2:])
    agent = DQNAgent(cfg, obs_shape=shape, n_actions=N_ACTIONS, seed=0)
    _fill(agent, shape, N_FILL, seed=1)
    notes = []
    if spec["channels_last"]:
        agent.q_network.to(memory_format=torch.channels_last_3d)
        agent.target_network.to(memory_format=torch.channels_last_3d)
        notes.append("weights channels_last_3d; obs tensors in train_step not converted")
    if spec["compile"]:
        agent.q_network = torch.compile(agent.q_network)
        agent.target_network = torch.compile(agent.target_network)

    def timed_step() -> float:
        t0 = time.perf_counter()
        if not agent.train_step():
            raise RuntimeError("train_step took no gradient step (replay not ready)")
        return time.perf_counter() - t0

    warm = [timed_step() for _ in range(WARMUP)]
    if spec["compile"]:
        notes.append(f"first step incl. compile {warm[0]:.1f} s")
    ms = 1e3 * statistics.median([timed_step() for _ in range(iters)])
    return {"ms_per_step": ms, "note": "; ".join(notes)}


def run_isolated(spec: dict[str, Any], iters: int) -> dict[str, Any]:
    """:func:`measure` in a fresh interpreter; a failure becomes ``{"error": ...}``."""
    env = dict(os.environ, OMP_NUM_THREADS=str(spec["threads"]))
    cmd = [sys.executable, __file__, "--iters", str(iters), "--one", json.dumps(spec)]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    lines = proc.stdout.strip().splitlines()
    if proc.returncode == 0 and lines:
        return json.loads(lines[-1])
    tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
    return {"error": f"child exited with {proc.returncode}: {tail}"}


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iters", type=int, default=20, help="timed gradient steps per row")
    parser.add_argument(
        "--variants",
        nargs="+",
        default=list(VARIANTS),
        choices=list(VARIANTS),
        metavar="NAME",
        help=f"rows to run (default all; baseline is always run first): {', '.join(VARIANTS)}",
    )
    parser.add_argument("--csv", metavar="PATH", help="also write the rows as CSV")
    parser.add_argument("--one", metavar="SPEC", help=argparse.SUPPRESS)  # child of run_isolated
    args = parser.parse_args()

    if args.one:
        try:
            result = measure(json.loads(args.one), args.iters)
        except Exception as exc:  # the row reports it; the parent carries on
            result = {"error": _first_line(exc)}
        print(json.dumps(result))
        return

    names = ["baseline"] + [n for n in dict.fromkeys(args.variants) if n != "baseline"]
    print(
        f"torch {torch.__version__}; CPU capability {torch.backends.cpu.get_cpu_capability()}; "
        f"{os.cpu_count()} CPUs; conv3d at {SHAPE} uint8, {N_ACTIONS} actions, DQNConfig.cpu(); "
        f"median of {args.iters} train_step after {WARMUP} warm-up; one fresh process per row"
    )
    print(f"{'variant':20} {'ms/step':>9} {'steps/s':>8} {'ms/1k samples':>13} {'ratio':>6}  note")
    rows = []
    base_ms = None
    for name in names:
        spec = BASE | VARIANTS[name]
        r = run_isolated(spec, args.iters)
        if "error" in r:
            row = dict.fromkeys(COLUMNS, "") | {"variant": name, "note": r["error"]}
            print(f"{name:20} error: {r['error']}")
        else:
            ms = r["ms_per_step"]
            base_ms = ms if name == "baseline" else base_ms
            ratio = ms / base_ms if base_ms else float("nan")
            row = {
                "variant": name,
                "ms_per_step": round(ms, 3),
                "steps_per_s": round(1e3 / ms, 3),
                "ms_per_1k_samples": round(ms / spec["batch"] * 1e3, 3),
                "ratio": round(ratio, 3),
                "note": r["note"],
            }
            print(
                f"{name:20} {ms:>9.2f} {1e3 / ms:>8.2f} {row['ms_per_1k_samples']:>13.1f} "
                f"{ratio:>6.2f}  {r['note']}"
            )
        rows.append(row)
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
        print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
