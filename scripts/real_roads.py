"""The real-road table: every network of networks/real/ as it comes (played, or refused with
its reason; a refusal that names `symco import` is followed: imported, then played), each
with its `symco inspect` report.

    python scripts/real_roads.py [--episodes 30] [--out docs/results/real_roads] [NAME ...]

Writes OUT/<name>_<mode>.md and .json (the inspect reports, platoon and demand mode),
OUT/../real_roads.csv and OUT/../real_roads.md (one row per network and mode: kind of ramp,
episode length, the placement check's meeting gap, the probes, whether the premise holds
and the targets are met).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT / "networks" / "real"

# the targets (docs/scenario.md): the mission meets its slot within 1 s; where idle fails
# >= 80 %, the formation merges >= 90 % with crashed <= 5 %
MEET_S, NEED_IDLE_FAILED, FORMATION_MERGED, FORMATION_CRASHED = 1.0, 80.0, 90.0, 5.0


def _row(
    name: str, source: dict, report: dict | None, status: str, reason: str = "", demand: str = ""
) -> dict:
    row = {
        "network": name,
        "traffic_mode": demand,
        "country": source["country"].split(" (")[0],
        "traffic": "left" if source["lefthand"] else "right",
        "status": status,
    }
    if report is None:
        return row | {"reason": reason}
    by = {p["probe"]: p for p in report["probes"]}
    yields = [p for k, p in by.items() if k.startswith("yield_")]
    check, chosen = report["placement_check"], report["choices"]
    idle_failed = by["idle"]["merge_failed_pct"]
    formation = by["cooperative"]
    needs = idle_failed >= NEED_IDLE_FAILED
    gap = check["meeting_gap_s"]
    row |= {
        "ramp": chosen["ramp"],
        "kind": chosen["ramp_kind"],
        "side": chosen["ramp_side"],
        "episode_s": chosen["episode_s"],
        "meeting_gap_s": gap,
        "idle_failed_pct": idle_failed,
        "single_yield_failed_min_pct": min(p["merge_failed_pct"] for p in yields),
        "formation_merged_pct": formation["merged_pct"],
        "formation_crashed_pct": formation["crashed_pct"],
        "premise_met": report["premise"]["premise_met"],
        "meets_slot": gap is not None and abs(gap) <= MEET_S,
        "formation_target": (not needs)
        or (
            formation["merged_pct"] >= FORMATION_MERGED
            and formation["crashed_pct"] <= FORMATION_CRASHED
        ),
        "reason": reason,
    }
    return row


def main(argv=None) -> int:
    from symco_sumo.environment import make_config
    from symco_sumo.errors import ScenarioError
    from symco_sumo.files import git_commit
    from symco_sumo.markdown import table
    from symco_sumo.scenario_report import report_markdown, scenario_report
    from symco_sumo.sim.importer import import_scenario
    from symco_sumo.sim.network import analyze_network

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", help="networks of networks/real/ (default: all)")
    ap.add_argument("--episodes", type=int, default=30, help="episodes per probe (default 30)")
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "results" / "real_roads")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    sources = {s["name"]: s for s in json.loads((REAL / "sources.json").read_text())}
    names = args.names or sorted(sources)
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            net = REAL / name / f"{name}.net.xml"
            status, reason, played = "as it comes", "", net
            try:
                analyze_network(net)
            except ScenarioError as exc:
                reason = str(exc).split(": ", 1)[-1]
                if "symco import" not in reason:
                    rows.append(_row(name, sources[name], None, "refused", reason))
                    print(f"{name}: refused: {reason}", flush=True)
                    continue
                played = import_scenario(net, Path(tmp) / name).scenario_path
                status = "imported (symco import)"
            for demand in ("platoon", "flow"):
                config = make_config(net_path=str(played), traffic={"demand": demand})
                report = scenario_report(config, args.episodes, 0, progress=False)
                report["scenario"] = f"networks/real/{name}" + (
                    " (symco import)" if played != net else ""
                )
                stem = f"{name}_{demand}"
                (args.out / f"{stem}.md").write_text(report_markdown(report), encoding="utf-8")
                (args.out / f"{stem}.json").write_text(
                    json.dumps(report, indent=2) + "\n", encoding="utf-8"
                )
                rows.append(_row(name, sources[name], report, status, reason, demand))
                print(f"{name} ({demand}): {status}", flush=True)
    import pandas as pd

    df = pd.DataFrame(rows)
    df.to_csv(args.out.parent / "real_roads.csv", index=False)
    lines = [
        "# Real roads: the published networks as they come",
        "",
        f"`python scripts/real_roads.py --episodes {args.episodes}` at commit {git_commit()}; sources, commits and licences: "
        "`networks/real/SOURCES.md`; each network's full `symco inspect` report: "
        "`docs/results/real_roads/<name>_<mode>.md`. Each network in the platoon mode (the "
        "default traffic) and in demand mode (`--demand flow`: 1200 veh/h on each main lane, "
        "300 veh/h on the ramp, AV share 0.2), HV mission, low randomness, "
        f"{args.episodes} episodes per probe, seeds 0..{args.episodes - 1}. "
        f"Targets: the mission vehicle meets its slot at the merge point within {MEET_S:g} s "
        "(placement check: one idle episode without randomness, from FCD); where idle fails "
        f">= {NEED_IDLE_FAILED:g} %, the formation merges >= {FORMATION_MERGED:g} % with "
        f"crashed <= {FORMATION_CRASHED:g} %.",
        "",
        table(df.fillna("").to_dict(orient="records")),
    ]
    (args.out.parent / "real_roads.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {args.out.parent / 'real_roads.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
