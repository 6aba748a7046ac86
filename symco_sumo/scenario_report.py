"""The scenario report: what a network is, and whether its merge needs cooperation.

The paper's premise (Toghi et al. 2021, Sec. IV): one yielding AV is not enough, the AVs must work
together. The report measures it with scripted probes on the same episode seeds:

- ``idle``: every AV keeps lane and speed (the mission vehicle should fail to merge);
- ``yield_K`` for each AV K: AV K only decelerates until the mission has merged while
  every other AV is a careful non-cooperative driver
  (:class:`~symco_sumo.policies.CarefulPolicy`) — the premise says these fail too;
- ``cooperative``: the scripted formation (:class:`~symco_sumo.policies.CooperativePolicy`:
  the guide AV slows the stream behind the mission, the AVs ahead speed up), which should
  merge.

Each row: merged %, merge failed % and crashed % with 95 % Wilson intervals.

Example::

    symco inspect --scenario merge_paper --episodes 30 --out runs/inspect
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from symco_sumo.config import EnvConfig, randomness_name
from symco_sumo.files import shown_path
from symco_sumo.rollout import run_episodes, scripted, wilson_pct

# the premise thresholds (low randomness) the default scenario is built to meet
PREMISE = {
    "idle_merge_failed_min": 95.0,
    "single_yield_merge_failed_min": 80.0,
    "cooperative_merge_failed_max": 10.0,
    "cooperative_crashed_max": 5.0,
}


def probe_names(n_avs: int) -> list[str]:
    return ["idle", *(f"yield_{k}" for k in range(n_avs)), "cooperative"]


def competitiveness(
    config: EnvConfig, episodes: int = 30, seed: int = 0, progress: bool = True
) -> pd.DataFrame:
    """One row per probe: merged / merge failed / crashed % with their 95 % intervals."""
    from tqdm.auto import tqdm

    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.policies import make_policy

    env = MergeParallelEnv(config.replace(observation="kinematics"))
    rows = []
    try:
        names = probe_names(config.traffic.n_avs)
        bar = tqdm(names, desc="probes", unit="probe", disable=not progress, dynamic_ncols=True)
        for name in bar:
            bar.set_postfix_str(name)
            df = run_episodes(
                env, scripted(make_policy(name, seed=seed)), episodes, seed, progress=False
            )
            row = {"probe": name, "episodes": episodes}
            for col, label in (
                ("merged", "merged"),
                ("merge_failed", "merge_failed"),
                ("crashed", "crashed"),
            ):
                value, lo, hi = wilson_pct(df[col].astype(float))
                row |= {f"{label}_pct": value, f"{label}_ci_low": lo, f"{label}_ci_high": hi}
            rows.append(row)
    finally:
        env.close()
    return pd.DataFrame(rows)


def premise_verdict(table: pd.DataFrame) -> dict:
    """Which premise thresholds the table meets (meaningful at low randomness)."""
    by = table.set_index("probe")
    yields = by[by.index.str.startswith("yield_")]
    checks = {
        "idle fails": bool(by.loc["idle", "merge_failed_pct"] >= PREMISE["idle_merge_failed_min"]),
        "every single yield fails": bool(
            (yields["merge_failed_pct"] >= PREMISE["single_yield_merge_failed_min"]).all()
        ),
        "the formation merges": bool(
            by.loc["cooperative", "merge_failed_pct"] <= PREMISE["cooperative_merge_failed_max"]
        ),
        "the formation is safe": bool(
            by.loc["cooperative", "crashed_pct"] <= PREMISE["cooperative_crashed_max"]
        ),
    }
    return {"checks": checks, "premise_met": all(checks.values())}


def scenario_report(
    config: EnvConfig, episodes: int = 30, seed: int = 0, progress: bool = True
) -> dict:
    """Geometry, competitiveness table and premise verdict of a scenario."""
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.sim.describe import describe_network

    env = MergeParallelEnv(config.replace(observation="kinematics"))
    try:
        geometry = describe_network(env.network)
    finally:
        env.close()
    table = competitiveness(config, episodes, seed, progress)
    return {
        "scenario": config.scenario or shown_path(config.net_path or ""),
        "mission": config.mission,
        "randomness": randomness_name(config.randomness),
        "episodes": episodes,
        "first_seed": seed,
        "traffic": {
            "platoon": config.traffic.platoon,
            "mission_slot": config.traffic.mission_slot,
            "mission_offset_m": config.traffic.mission_offset_m,
            "spacing_m": config.traffic.spacing_m,
            "platoon_speed_mps": config.traffic.platoon_speed_mps,
        },
        "geometry": geometry,
        "probes": table.to_dict(orient="records"),
        "premise": premise_verdict(table),
        "shield": config.shield,
    }


def _pct(row: dict, name: str) -> str:
    return f"{row[f'{name}_pct']:.0f} [{row[f'{name}_ci_low']:.0f}, {row[f'{name}_ci_high']:.0f}]"


def report_markdown(report: dict) -> str:
    """The report as Markdown: geometry, then the probe table, then the verdict."""
    from symco_sumo.markdown import table

    g = report["geometry"]
    lines = [
        f"# Scenario report: {report['scenario']}",
        "",
        f"{report['episodes']} episodes per probe (seeds {report['first_seed']}–"
        f"{report['first_seed'] + report['episodes'] - 1}), {report['mission'].upper()} mission, "
        f"{report['randomness']} randomness; platoon `{report['traffic']['platoon']}`, mission slot "
        f"{report['traffic']['mission_slot']}, offset {report['traffic']['mission_offset_m']:g} m"
        + (
            "; every probe's AVs drive through the safety shield (`--shield`)."
            if report.get("shield")
            else "."
        ),
        "",
        "## Geometry",
        "",
        f"- network: `{g['net']}`, reference line {g['length_m']} m, {g['main_lanes']} main lane(s)",
        "- main road: "
        + ", ".join(
            f"`{e['edge']}` ({e['lanes']} lanes, {e['length_m']} m, {e['speed_limit_mps']} m/s)"
            for e in g["main_road"]
        ),
        "- on-ramps found (in road order): "
        + ", ".join(
            f"`{r.get('edge')}`"
            + (
                f" ({r['lanes']} lanes, {r['speed_limit_mps']:.1f} m/s, acceleration lane "
                f"{r['accel_lane_m']:.0f} m at s = {r['merge_s']:.0f} m)"
                if "lanes" in r
                else ""
            )
            + (" — the default" if r.get("default") else "")
            for r in g["on_ramps"]
        ),
        "- ramp used: "
        + ", ".join(
            f"`{e['edge']}` ({e['lanes']} lanes, {e['length_m']} m, {e['speed_limit_mps']} m/s)"
            for e in g["ramp_used"]
        ),
        f"- merge edge `{g['merge_edge']}`, merge point at s = {g['merge_point_m']} m, acceleration lane "
        f"{g['acceleration_lane_m']} m",
        "",
        "## Competitiveness (merged / merge failed / crashed %, 95 % CI)",
        "",
        table(
            [
                {
                    "probe": row["probe"],
                    "merged %": _pct(row, "merged"),
                    "merge failed %": _pct(row, "merge_failed"),
                    "crashed %": _pct(row, "crashed"),
                }
                for row in report["probes"]
            ]
        ),
    ]
    checks = report["premise"]["checks"]
    lines += ["", "## Premise (one yielding AV is not enough)", ""]
    lines += [f"- {'yes' if ok else 'NO'}: {name}" for name, ok in checks.items()]
    lines += [
        "",
        f"Premise {'met' if report['premise']['premise_met'] else 'NOT met'} "
        f"(thresholds: {PREMISE}).",
    ]
    return "\n".join(lines) + "\n"


def write_report(report: dict, out) -> tuple[Path, Path]:
    """``OUT/report.json`` and ``OUT/report.md``."""
    from symco_sumo.files import write_json, write_text

    out = Path(out)
    return write_json(out / "report.json", report), write_text(
        out / "report.md", report_markdown(report)
    )
