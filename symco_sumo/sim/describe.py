"""A plain description of a scenario's detected geometry, for the scenario report.

Reads the network once more with sumolib (speed limits, lane counts) beside what
:func:`symco_sumo.sim.network.analyze_network` found; returns plain dicts (JSON-ready).
"""

from __future__ import annotations

import dataclasses

from symco_sumo.files import shown_path
from symco_sumo.sim.network import NetworkInfo


def _edges(net, ids) -> list[dict]:
    out = []
    for eid in ids:
        e = net.getEdge(eid)
        out.append(
            {
                "edge": eid,
                "lanes": e.getLaneNumber(),
                "length_m": round(e.getLength(), 1),
                "speed_limit_mps": round(e.getSpeed(), 2),
            }
        )
    return out


def describe_network(info: NetworkInfo) -> dict:
    """Main road (edges, lanes, speed limits), every on-ramp found and the one used, the
    acceleration lane, the merge point."""
    import sumolib  # imported here: the pure packages must not need SUMO

    net = sumolib.net.readNet(str(info.net_path), withInternal=False)
    ramps = [
        dataclasses.asdict(r)
        if dataclasses.is_dataclass(r) and not isinstance(r, type)
        else dict(r)
        for r in getattr(info, "on_ramps", ())
    ]
    main = _edges(net, info.main_route)
    ramp = _edges(net, info.ramp_route)
    return {
        "net": shown_path(info.net_path),  # reports are committed: no absolute path
        "length_m": round(info.frame.length, 1),
        "main_road": main,
        "main_lanes": info.main_lane_count,
        "on_ramps": ramps or [{"edge": info.ramp_route[-1] if info.ramp_route else None}],
        "ramp_used": ramp,
        "merge_edge": info.merge_edge,
        "merge_point_m": round(info.merge_s, 1),
        "acceleration_lane_m": round(info.merge_end_s - info.merge_s, 1),
        "acceleration_lanes": list(info.accel_lanes),
        "main_speed_limit_mps": max((e["speed_limit_mps"] for e in main), default=None),
        "ramp_speed_limit_mps": min((e["speed_limit_mps"] for e in ramp), default=None),
    }
