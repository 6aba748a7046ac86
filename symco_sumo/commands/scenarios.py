"""``symco scenarios``: the shipped scenarios with their geometry."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser(
        "scenarios",
        help="list the shipped scenarios with lengths, lanes and merge point",
        description="List the shipped scenarios (networks/*) with their geometry.",
    )
    p.set_defaults(func=run)


def run(args) -> int:
    import pandas as pd

    from symco_sumo.scenarios import resolve, shipped_scenarios
    from symco_sumo.sim.network import analyze_network

    rows = []
    for name in shipped_scenarios():
        src = resolve(name)
        info = analyze_network(src.net_path, main_route=src.main_route, ramp_edge=src.ramp_edge)
        s = info.summary()
        rows.append(
            {
                "scenario": name,
                "length_m": s["length_m"],
                "main_lanes": s["main_lanes"],
                "merge_point_m": s["merge_point_m"],
                "merge_lane_m": s["merge_lane_m"],
                "ramp": s["ramp"],
                "on_ramps": s["on_ramps"],
                "description": src.description,
            }
        )
    print(pd.DataFrame(rows).to_string(index=False))
    return 0
