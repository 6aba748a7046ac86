"""How traffic density and AV penetration change the premise (demand mode).

    python scripts/demand_premise.py [--episodes 20] [--out docs/results/demand]

For each network (merge_paper: one main lane; the A4 import: two) and each flow (veh/h on
every main lane) x AV share (of the traffic, the 4 agents aside), the premise probes of
`symco inspect` in demand mode (`--demand flow`): idle AVs, each single yielding AV, the
scripted formation, on the same seeds. Writes OUT/premise.csv and OUT/premise.md.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NETWORKS = {
    "merge_paper": ROOT / "networks" / "merge_paper" / "merge_paper.net.xml",
    "de_bad_hersfeld_a4": ROOT
    / "networks"
    / "real"
    / "de_bad_hersfeld_a4"
    / "de_bad_hersfeld_a4.net.xml",
}
FLOWS = (600.0, 1200.0, 1800.0)
SHARES = (0.0, 0.2, 0.5)


def main(argv=None) -> int:
    import pandas as pd

    from symco_sumo.environment import make_config
    from symco_sumo.files import git_commit
    from symco_sumo.markdown import table
    from symco_sumo.scenario_report import competitiveness

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20, help="episodes per probe (default 20)")
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "results" / "demand")
    ap.add_argument("--networks", nargs="*", default=list(NETWORKS), choices=list(NETWORKS))
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    rows = []
    for name, flow, share in itertools.product(args.networks, FLOWS, SHARES):
        traffic = {"demand": "flow", "flow_veh_h_lane": flow, "av_share": share}
        df = competitiveness(
            make_config(net_path=str(NETWORKS[name]), traffic=traffic), args.episodes, 0, False
        ).set_index("probe")
        yields = df[df.index.str.startswith("yield_")]
        rows.append(
            {
                "network": name,
                "flow_veh_h_lane": flow,
                "av_share": share,
                "idle_merge_failed_pct": df.loc["idle", "merge_failed_pct"],
                "single_yield_merge_failed_min_pct": yields["merge_failed_pct"].min(),
                "formation_merged_pct": df.loc["cooperative", "merged_pct"],
                "formation_crashed_pct": df.loc["cooperative", "crashed_pct"],
                "cooperation_needed": bool(
                    df.loc["idle", "merge_failed_pct"] >= 80
                    and yields["merge_failed_pct"].min() >= 80
                ),
            }
        )
        print(rows[-1], flush=True)
    out = pd.DataFrame(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    out.to_csv(args.out / "premise.csv", index=False)
    text = [
        "# Demand mode: density, AV share and the premise",
        "",
        f"`python scripts/demand_premise.py --episodes {args.episodes}` at commit {git_commit()}: "
        "the premise probes in "
        f"demand mode, {args.episodes} episodes each (seeds 0..{args.episodes - 1}), HV mission, "
        "low randomness, 300 veh/h behind the mission vehicle on the ramp; *cooperation "
        "needed*: idle AVs and every single yielding AV fail >= 80 % of the merges.",
        "",
        table(out.to_dict(orient="records")),
    ]
    (args.out / "premise.md").write_text("\n".join(text) + "\n", encoding="utf-8")
    print(f"wrote {args.out / 'premise.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
