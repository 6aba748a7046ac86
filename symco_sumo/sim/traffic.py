"""Episode spawning: the mixed platoon and the mission vehicle, as a SUMO route file.

Positions are drawn from clipped Gaussians whose spread is scaled by the randomness
level (REFERENCE §2; ``low`` = 1×, ``medium`` = 2×, ``high`` = 4×). Everything is
drawn from a ``numpy.random.Generator`` seeded with the episode seed, so one seed is one
episode.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from symco_sumo.config import TrafficConfig
from symco_sumo.errors import ScenarioError
from symco_sumo.resources import data_dirs
from symco_sumo.sim.network import NetworkInfo

VTYPES_PATH = data_dirs().routes / "vtypes.add.xml"
MISSION_ID = "mission"


@functools.lru_cache(maxsize=8)
def vtype_max_speeds(path: Path = VTYPES_PATH) -> dict[str, float]:
    """maxSpeed [m/s] of each role vType: a departure speed above it is a SUMO error.
    Parsed once per file (every reset asks)."""
    import xml.etree.ElementTree as ET

    return {v.get("id"): float(v.get("maxSpeed", "inf")) for v in ET.parse(path).getroot().iter("vType")}


@dataclass(frozen=True)
class VehicleSpec:
    """One vehicle to insert at t = 0."""

    vid: str
    vtype: str  # HV, AV, mission_HV, mission_AV
    edges: tuple[str, ...]  # route, starting with the departure edge
    depart_pos_m: float  # [m] front bumper position on the departure edge
    depart_lane: int
    depart_speed_mps: float
    depart_s: float = 0.0  # [s] > 0 for the platoon's tail, which enters at the road start


def _clipped(rng: np.random.Generator, std: float, clip_sigmas: float) -> float:
    if std == 0:
        return 0.0
    bound = clip_sigmas * std
    return max(-bound, min(bound, float(rng.normal(0.0, std))))


def _locate(info: NetworkInfo, route: tuple[str, ...], offset_m: float, lane_of) -> tuple[tuple[str, ...], float, int]:
    """A distance along ``route`` -> (remaining route, position on its first edge, lane)."""
    pos = offset_m
    for i, eid in enumerate(route):
        length = info.route_length([eid])
        if pos < length or i == len(route) - 1:
            if pos < 0 or pos > length:
                raise ScenarioError(
                    f"{info.net_path}: a vehicle would start {offset_m:.1f} m along {' '.join(route)}, "
                    f"outside the route (length {info.route_length(route):.1f} m); reduce the platoon or move its head"
                )
            return route[i:], pos, lane_of(eid)
        pos -= length
    raise AssertionError("unreachable")


def spawn(info: NetworkInfo, traffic: TrafficConfig, *, mission: str, randomness: float,
          rng: np.random.Generator) -> list[VehicleSpec]:
    """Draw one episode's vehicles."""
    main = info.main_route
    r = randomness
    lanes = info.through_lane_index

    def lane_of(eid):
        return lanes[eid]

    specs: list[VehicleSpec] = []
    vmax = dict(vtype_max_speeds())
    hv_i = av_i = 0
    head = traffic.head_position_m
    centre = head
    slot_centre = None
    speed_base = traffic.platoon_speed_mps
    for slot, kind in enumerate(traffic.platoon):
        if slot > 0:
            centre -= traffic.spacing_m + _clipped(rng, traffic.spacing_std_m * r, traffic.clip_sigmas)
        if slot == traffic.mission_slot:
            slot_centre = centre
        front = centre + 2.5  # SUMO positions are front bumpers; bodies are 5 m (vtypes)
        if kind == "A":
            vid, vtype = f"av_{av_i}", "AV"
            av_i += 1
        else:
            vid, vtype = f"hv_{hv_i}", "HV"
            hv_i += 1
        speed = max(1.0, speed_base + _clipped(rng, traffic.speed_std_mps * r, traffic.clip_sigmas))
        speed = min(speed, vmax.get(vtype, speed))
        depart = 0.0
        if front < 0:
            # The tail of a platoon longer than the road upstream of the merge enters
            # at the road's start when it would have reached it at platoon speed.
            depart, front = -front / speed_base, 0.0
        edges, pos, lane = _locate(info, main, front, lane_of)
        specs.append(VehicleSpec(vid, vtype, edges, pos, lane, speed, depart))

    # Mission vehicle: as far before the merge point as its platoon slot is, so that at
    # equal speeds both arrive together; plus its own clipped-Gaussian jitter.
    gap_to_merge = info.merge_s - slot_centre
    ramp_len = info.route_length(info.ramp_route)
    jitter = _clipped(rng, traffic.mission_position_std_m * r, traffic.clip_sigmas)
    mission_centre = ramp_len - gap_to_merge + traffic.mission_offset_m + jitter
    mission_front = float(np.clip(mission_centre + 2.5, 5.0, ramp_len - 0.1))
    ramp_route = tuple(info.ramp_route) + tuple(main[main.index(info.merge_edge):])
    edges, pos, _ = _locate(info, ramp_route, mission_front, lambda eid: 0)
    speed = max(0.0, traffic.mission_speed_mps + _clipped(rng, traffic.speed_std_mps * r, traffic.clip_sigmas))
    vtype = "mission_AV" if mission == "av" else "mission_HV"
    speed = min(speed, vmax.get(vtype, speed))
    specs.append(VehicleSpec(MISSION_ID, vtype, edges, pos, 0, speed))
    return specs


@functools.lru_cache(maxsize=4096)
def _attr(text: str) -> str:
    """An XML attribute value, quoted (the same few ids and routes every episode)."""
    return quoteattr(text)


def write_routes(specs: list[VehicleSpec], path: Path) -> Path:
    """Write the episode's vehicles as a SUMO route file."""
    lines = ["<routes>"]
    for v in sorted(specs, key=lambda v: v.depart_s):  # SUMO wants departures sorted
        # The t = 0 vehicles are inserted unchecked: the spawn chose their spacing, SUMO
        # must not delay or drop them. Later entries wait for room like any traffic.
        checks = ' insertionChecks="none"' if v.depart_s == 0 else ""
        lines.append(
            f"    <vehicle id={_attr(v.vid)} type={_attr(v.vtype)} depart=\"{v.depart_s:.2f}\" "
            f"departPos=\"{v.depart_pos_m:.3f}\" departLane=\"{v.depart_lane}\" "
            f"departSpeed=\"{v.depart_speed_mps:.3f}\"{checks}>"
        )
        lines.append(f"        <route edges={_attr(' '.join(v.edges))}/>")
        lines.append("    </vehicle>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    return path
