"""The transfer test's verdict (docs/results/transfer/protocol.md), from the benchmark's cells.

    python scripts/transfer_verdict.py POLICY [POLICY ...] [--results docs/results/transfer/test]

For each (road, density) cell of ``RESULTS/cells.csv``: whether it needs cooperation (idle
AVs fail at least 50 % of its merges) and, for each POLICY, whether it meets the targets
there (crashed <= 5 %, merge failed <= the scripted formation's + 5 points). Writes
``RESULTS/verdict.md`` and ``verdict.csv``; a policy passes when it meets both targets on
every cell that needs cooperation.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
NEEDS_PCT = 50.0  # idle merge failed from which a cell needs cooperation
CRASH_PCT = 5.0
MARGIN_POINTS = 5.0


def main(argv=None) -> int:
    from symco_sumo.evaluation import ci_cell
    from symco_sumo.markdown import table

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+", help="the policies judged (labels in cells.csv)")
    ap.add_argument(
        "--results",
        type=Path,
        default=ROOT / "docs" / "results" / "transfer" / "test",
        help="a benchmark folder (default docs/results/transfer/test)",
    )
    args = ap.parse_args(argv)
    cells = pd.read_csv(args.results / "cells.csv")
    missing = [p for p in ["idle", "cooperative", *args.policies] if p not in set(cells.policy)]
    if missing:
        ap.error(f"{args.results / 'cells.csv'} has no rows of {missing}")
    keys = ["network", "flow_veh_h_lane", "av_share", "randomness"]
    by = {p: cells[cells.policy == p].set_index(keys) for p in set(cells.policy)}
    rows, passed = [], {p: True for p in args.policies}
    for key, idle in by["idle"].iterrows():
        coop = by["cooperative"].loc[key]
        needs = idle.merge_failed_pct >= NEEDS_PCT
        row = {
            "network": key[0],
            "veh/h/lane": f"{key[1]:g}",
            "idle merge failed %": f"{idle.merge_failed_pct:.1f}",
            "needs cooperation": "yes" if needs else "no",
            "formation crashed / merge failed %": f"{coop.crashed_pct:.1f} / {coop.merge_failed_pct:.1f}",
        }
        for p in args.policies:
            r = by[p].loc[key]
            ok = (
                r.crashed_pct <= CRASH_PCT
                and r.merge_failed_pct <= coop.merge_failed_pct + MARGIN_POINTS
            )
            row[f"{p} crashed %"] = ci_cell(r.crashed_pct, r.crashed_ci_low, r.crashed_ci_high)
            row[f"{p} merge failed %"] = ci_cell(
                r.merge_failed_pct, r.merge_failed_ci_low, r.merge_failed_ci_high
            )
            row[f"{p} meets the targets"] = ("yes" if ok else "no") if needs else "(not counted)"
            if needs and not ok:
                passed[p] = False
        rows.append(row)
    df = pd.DataFrame(rows)
    df.to_csv(args.results / "verdict.csv", index=False)
    lines = [
        "# Transfer to real roads: the verdict",
        "",
        "By [protocol.md](../protocol.md): a (road, density) cell needs cooperation when idle "
        f"AVs fail at least {NEEDS_PCT:g} % of its merges; there a policy must crash at most "
        f"{CRASH_PCT:g} % and fail at most the formation's merge-failed % + {MARGIN_POINTS:g} "
        f"points. From [results.md](results.md)'s cells (`python scripts/transfer_verdict.py "
        f"{' '.join(args.policies)}`).",
        "",
        table(df),
        "",
        *[
            f"- `{p}`: {'meets' if ok else 'does not meet'} the targets on every cell that needs cooperation."
            for p, ok in passed.items()
        ],
        "",
    ]
    (args.results / "verdict.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
