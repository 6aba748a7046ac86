"""Merge-aware replay sampling: the sum tree against a cumulative sum over every stored
priority (what the replay did before), per draw of a mini-batch, at several replay sizes.

    python scripts/bench_replay.py                      # sizes 5,000 50,000 500,000
    python scripts/bench_replay.py --sizes 1000 --repeats 50

Prints, per size: microseconds per mini-batch of 32 for each method, their ratio, and the
sum tree's cost per stored transition (one leaf update). Both methods run in this
invocation on the same priorities and the same uniform draws.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from symco_sumo.agents.replay import SumTree


def bench(size: int, repeats: int, batch: int = 32) -> dict[str, float]:
    rng = np.random.default_rng(0)
    p = rng.random(size) + 0.01
    tree = SumTree(size)
    t0 = time.perf_counter()
    for i, v in enumerate(p):
        tree[i] = v
    add_us = (time.perf_counter() - t0) / size * 1e6
    draws = rng.random((repeats, batch))
    t0 = time.perf_counter()
    for r in draws:
        cdf = np.cumsum(p)
        idx_old = np.searchsorted(cdf, r * cdf[-1], side="right")
        _ = p[idx_old] / p.min()
    cumsum_us = (time.perf_counter() - t0) / repeats * 1e6
    t0 = time.perf_counter()
    for r in draws:
        idx_new = tree.find(r * tree.total)
        _ = p[idx_new] / tree.min
    tree_us = (time.perf_counter() - t0) / repeats * 1e6
    return {
        "size": size,
        "cumsum_us": cumsum_us,
        "sum_tree_us": tree_us,
        "ratio": cumsum_us / tree_us,
        "add_us": add_us,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--sizes", type=int, nargs="+", default=[5_000, 50_000, 500_000], help="replay sizes"
    )
    ap.add_argument(
        "--repeats", type=int, default=1000, help="mini-batches drawn per method and size"
    )
    args = ap.parse_args()
    if min(args.sizes) < 1 or args.repeats < 1:
        print("bench_replay.py: --sizes and --repeats: expected integers >= 1", file=sys.stderr)
        return 2
    print(
        "| replay size | cumulative sum us/batch | sum tree us/batch | speed-up | sum tree us/add |"
    )
    print("|---|---|---|---|---|")
    for size in args.sizes:
        r = bench(size, args.repeats)
        print(
            f"| {size:,} | {r['cumsum_us']:.1f} | {r['sum_tree_us']:.1f} | {r['ratio']:.2f}x | {r['add_us']:.1f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
