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

Beside the table the report says what it chose and why (:func:`choices`: the main road,
the ramp and its kind, the side it joins, where everyone starts, the episode length), and
checks the placement in SUMO itself (:func:`placement_check`: one idle episode without
randomness, read from its FCD output: when the mission vehicle and its platoon slot reach
the merge point, and, where it never merges, who did not reach it and when the episode
ended).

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


def choices(env) -> dict:
    """What the environment chose for its network, each with the rule that chose it."""
    from symco_sumo.sim.network import PLAYABLE
    from symco_sumo.sim.traffic import EPISODE_MARGIN_S, EPISODE_MIN_S, merge_times_s

    info, cfg = env.network, env.config
    t = cfg.traffic
    t_merge, t_end = merge_times_s(info, t, cfg.mission)
    return {
        "main_road": "at each merge, the entering road whose lanes do not run out, then the higher "
        "priority, speed limit and lane count, the straighter; of the routes so found, the one with "
        "the longest stretch at >= 80 km/h, then the most on-ramps, then the longest",
        "ramp": info.ramp_edge,
        "ramp_rule": "--ramp-edge / scenario.toml"
        if cfg.ramp_edge or env.source.ramp_edge
        else f"the first on-ramp of the earliest kind in {', '.join(PLAYABLE)}",
        "ramp_kind": info.ramp_kind,
        "ramp_side": info.ramp_side,
        "lefthand": info.lefthand,
        "platoon_lanes": {e: info.platoon_lane_index[e] for e in info.main_route},
        "merge_edge": info.merge_edge,
        "head_to_merge_m": t.head_to_merge_m,
        "mission_slot": t.mission_slot,
        "mission_reaches_merge_s": round(t_merge, 2),
        "mission_reaches_lane_end_s": round(t_end, 2),
        "episode_s": env.episode_s,
        "episode_rule": "EnvConfig.episode_s"
        if cfg.episode_s is not None
        else f"the end of the acceleration lane + {EPISODE_MARGIN_S:g} s, at least {EPISODE_MIN_S:g} s",
    }


def placement_check(config: EnvConfig, seed: int = 0) -> dict:
    """One idle episode without randomness, its FCD read back: when the mission vehicle and
    its platoon slot reach the merge point (the first FCD step on the merge edge or beyond),
    who entered the road later, and how and when the episode ended."""
    import dataclasses
    import tempfile

    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.fcd import read_fcd
    from symco_sumo.sim.traffic import merge_times_s

    t = config.traffic
    kind = t.platoon[t.mission_slot]
    # demand mode has no platoon: the mission vehicle meets a point, at its planned time
    slot = (
        f"{'av' if kind == 'A' else 'hv'}_{t.platoon[: t.mission_slot].count(kind)}"
        if t.demand == "platoon"
        else None
    )
    still = dataclasses.replace(t, spacing_std_m=0.0, speed_std_mps=0.0, mission_position_std_m=0.0)
    with tempfile.TemporaryDirectory(prefix="symco-check-") as tmp:
        env = MergeParallelEnv(
            config.replace(observation="kinematics", traffic=still, fcd_dir=tmp, fcd_format="xml")
        )
        try:
            env.reset(seed=seed)
            assert env.snapshot is not None  # reset took one
            start_s = env.snapshot.time_s
            while env.agents:
                env.step({a: 1 for a in env.agents})
            metrics, end_s = env.last_metrics or {}, float(env.snapshot.time_s)
            crashed = bool(metrics.get("crashed"))
            info = env.network
            fcd = read_fcd(env.flush_fcd())
        finally:
            env.close()
    beyond = set(info.main_route[info.main_route.index(info.merge_edge) :])
    edge = fcd["lane"].astype(str).str.rsplit("_", n=1).str[0]
    at_merge = fcd[edge.isin(beyond)].groupby("id")["time"].min()
    first_seen = fcd.groupby("id")["time"].min()
    last = fcd[fcd["id"] == "mission"].tail(1)

    def when(vid):
        return round(float(at_merge[vid]), 1) if vid in at_merge else None

    mission_t = when("mission")
    slot_t = when(slot) if slot else round(merge_times_s(info, t, config.mission)[0], 1)
    out = {
        "seed": seed,
        "slot": slot,
        "mission_at_merge_s": mission_t,
        "slot_at_merge_s": slot_t,
        "meeting_gap_s": round(mission_t - slot_t, 1) if None not in (mission_t, slot_t) else None,
        "entered_later": first_seen[first_seen > 0.15].sort_values().index.tolist(),
        "control_from_s": round(start_s, 1),
        "episode_end_s": round(end_s, 1),
        "ended_by": "a crash" if crashed else "the time limit",
        "merged": bool(metrics.get("merged")),
    }
    if len(last):
        row = last.iloc[0]
        out["mission_last"] = {
            "lane": str(row["lane"]),
            "speed_mps": round(float(row["speed"]), 1),
        }
    return out


def why_nothing_merges(check: dict) -> str:
    """The reason, in one sentence, from a :func:`placement_check` where nothing merged."""
    end = f"the episode ended at {check['episode_end_s']:g} s ({check['ended_by']})"
    if check["mission_at_merge_s"] is None:
        last = check.get("mission_last", {})
        return (
            f"the mission vehicle never reached the merge point: {end} with it on lane "
            f"{last.get('lane', '?')} at {last.get('speed_mps', '?')} m/s"
        )
    return (
        f"the mission vehicle reached the merge point at {check['mission_at_merge_s']:g} s "
        f"(its slot {check['slot']} at {check['slot_at_merge_s']} s) but found no gap before "
        f"its lane ended; {end}"
    )


def scenario_report(
    config: EnvConfig, episodes: int = 30, seed: int = 0, progress: bool = True
) -> dict:
    """Geometry, choices, placement check, competitiveness table and premise verdict."""
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.sim.describe import describe_network

    env = MergeParallelEnv(config.replace(observation="kinematics"))
    try:
        geometry = describe_network(env.network)
        chosen = choices(env)
    finally:
        env.close()
    check = placement_check(config, seed)
    table = competitiveness(config, episodes, seed, progress)
    return {
        "scenario": config.scenario or shown_path(config.net_path or ""),
        "mission": config.mission,
        "randomness": randomness_name(config.randomness),
        "episodes": episodes,
        "first_seed": seed,
        "traffic": {
            "demand": config.traffic.demand,
            "flow_veh_h_lane": config.traffic.flow_veh_h_lane,
            "av_share": config.traffic.av_share,
            "platoon": config.traffic.platoon,
            "mission_slot": config.traffic.mission_slot,
            "mission_offset_m": config.traffic.mission_offset_m,
            "spacing_m": config.traffic.spacing_m,
            "platoon_speed_mps": config.traffic.platoon_speed_mps,
        },
        "geometry": geometry,
        "choices": chosen,
        "placement_check": check,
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
        f"{report['randomness']} randomness; "
        + _traffic_text(report["traffic"])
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
        + _around_merge(
            [
                f"`{e['edge']}` ({e['lanes']} lanes, {e['length_m']} m, {e['speed_limit_mps']} m/s)"
                for e in g["main_road"]
            ],
            [e["edge"] for e in g["main_road"]].index(g["merge_edge"]),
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
        *_choices_markdown(report),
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
    if any(row["merged_pct"] + row["merge_failed_pct"] > 100.0 + 1e-9 for row in report["probes"]):
        lines += [
            "",
            "merged % and merge failed % overlap: an episode where the mission vehicle merged and "
            "then crashed within 3 s counts as merged and as a failed merge (symco_sumo.metrics).",
        ]
    if (
        report["probes"]
        and "placement_check" in report
        and all(row["merged_pct"] == 0 for row in report["probes"])
    ):
        lines += ["", f"Nothing merges: {why_nothing_merges(report['placement_check'])}."]
    checks = report["premise"]["checks"]
    lines += ["", "## Premise (one yielding AV is not enough)", ""]
    lines += [f"- {'yes' if ok else 'NO'}: {name}" for name, ok in checks.items()]
    lines += [
        "",
        f"Premise {'met' if report['premise']['premise_met'] else 'NOT met'} "
        f"(thresholds: {PREMISE}).",
    ]
    return "\n".join(lines) + "\n"


#: a long road's edges are listed around the merge edge only, this many on each side
_AROUND = 4


def _around_merge(items: list[str], k: int) -> str:
    """``items`` joined; of a long list only those within :data:`_AROUND` of ``k``."""
    if len(items) <= 2 * _AROUND + 3:
        return ", ".join(items)
    lo, hi = max(0, k - _AROUND), min(len(items), k + _AROUND + 1)
    return (
        ("… " if lo else "")
        + ", ".join(items[lo:hi])
        + (" …" if hi < len(items) else "")
        + f" ({len(items)} edges; those around the merge edge shown)"
    )


def _traffic_text(t: dict) -> str:
    if t.get("demand", "platoon") == "flow":
        return (
            f"demand mode: {t['flow_veh_h_lane']:g} veh/h on each main lane, AV share "
            f"{t['av_share']:g}, the agents the AVs nearest the meeting point"
        )
    return (
        f"platoon `{t['platoon']}`, mission slot {t['mission_slot']}, offset "
        f"{t['mission_offset_m']:g} m"
    )


def _choices_markdown(report: dict) -> list[str]:
    if "choices" not in report:  # a report written before it had them
        return []
    c, k = report["choices"], report["placement_check"]
    edges = list(c["platoon_lanes"])
    lanes = _around_merge(
        [f"`{e}` {i}" for e, i in c["platoon_lanes"].items()],
        edges.index(c.get("merge_edge", edges[0])) if c.get("merge_edge") in edges else 0,
    )
    slot = f"its slot `{k['slot']}`" if k["slot"] else "its planned meeting time (no platoon)"
    meet = (
        f"the mission vehicle reaches the merge point at {k['mission_at_merge_s']:g} s, {slot} "
        f"at {k['slot_at_merge_s']:g} s ({k['meeting_gap_s']:+.1f} s)"
        if k["meeting_gap_s"] is not None
        else f"the mission vehicle at the merge point: {k['mission_at_merge_s']}, its slot "
        f"`{k['slot']}`: {k['slot_at_merge_s']} (s)"
    )
    later = ", ".join(f"`{v}`" for v in k["entered_later"]) or "nobody"
    return [
        "## Choices",
        "",
        f"- main road: {c['main_road']}",
        f"- ramp `{c['ramp']}` ({c['ramp_rule']}): {c['ramp_kind']}, joining on the "
        f"{c['ramp_side']} (lane indices){'; left-hand traffic' if c['lefthand'] else ''}",
        f"- platoon lane (index) on each main-road edge: {lanes}",
        f"- placement, backwards from the merge point in SUMO's driving distance: the head "
        f"{c['head_to_merge_m']:g} m before it, the mission vehicle beside slot {c['mission_slot']}; "
        f"at nominal speed it reaches the merge point at {c['mission_reaches_merge_s']:g} s and "
        f"the end of its acceleration lane at {c['mission_reaches_lane_end_s']:g} s",
        f"- episode: {c['episode_s']:g} s ({c['episode_rule']})",
        "",
        f"Placement check (one idle episode, no randomness, seed {k['seed']}, from SUMO's FCD): "
        f"{meet}; entered the road later: {later}; the AVs took control at "
        f"{k['control_from_s']:g} s; the episode ended at {k['episode_end_s']:g} s "
        f"({k['ended_by']}).",
    ]


def write_report(report: dict, out) -> tuple[Path, Path]:
    """``OUT/report.json`` and ``OUT/report.md``."""
    from symco_sumo.files import write_json, write_text

    out = Path(out)
    return write_json(out / "report.json", report), write_text(
        out / "report.md", report_markdown(report)
    )
