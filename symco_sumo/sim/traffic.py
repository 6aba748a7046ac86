"""Episode spawning: the mixed platoon and the mission vehicle, as a SUMO route file.

Positions are drawn from clipped Gaussians whose spread is scaled by the randomness
level (docs/paper.md, "The authors' code"; ``low`` = 1×, ``medium`` = 2×, ``high`` = 4×). Everything is
drawn from a ``numpy.random.Generator`` seeded with the episode seed, so one seed is one
episode.

The departures fit the road they are on:

- a departure speed never exceeds the departure lane's speed limit times the vType's
  ``speedFactor``, nor the vType's ``maxSpeed`` (SUMO refuses a vehicle faster than
  that: "Departure speed ... is too high for the departure edge"); it is rounded down
  to the route file's 3 decimals (:func:`departure_cap_mps`);
- the mission vehicle starts where, at its nominal speed, it reaches the merge point
  beside its platoon slot: as far before it as the slot is (``mission_offset_m`` and
  the position jitter added, in metres). Where a speed limit or a ``maxSpeed`` caps a
  nominal speed on the way (a slow ramp, a slow main road), it is placed *by time*
  instead: where, driving at the capped speeds edge by edge, it arrives as late as the
  slot is delayed by its own caps (:func:`mission_distance_m`). Without caps both rules
  are the same, to the bit. On a ramp of several lanes it departs on the lane nearest
  the main road;
- a network too short for the platoon (its head beyond the main road's end, the mission
  vehicle's slot not upstream of the merge point) or for the mission vehicle's approach
  (the ramp shorter than the distance it must start before the merge point) raises
  :class:`ScenarioError` naming the length that is missing and by how much.
"""

from __future__ import annotations

import functools
import math
import re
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

    return {
        v.get("id", ""): float(v.get("maxSpeed", "inf"))
        for v in ET.parse(path).getroot().iter("vType")
    }


@functools.lru_cache(maxsize=8)
def vtype_speed_factors(path: Path = VTYPES_PATH) -> dict[str, float]:
    """speedFactor of each role vType (1 when absent; the mean of a distribution such as
    ``norm(1,0.1)``): a vehicle's top speed on a lane is the limit times this."""
    import xml.etree.ElementTree as ET

    out = {}
    for v in ET.parse(path).getroot().iter("vType"):
        text = v.get("speedFactor", "1")
        try:
            out[v.get("id", "")] = float(text)
        except ValueError:
            first = re.search(r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?", text)
            out[v.get("id", "")] = float(first.group()) if first else 1.0
    return out


def departure_cap_mps(
    info: NetworkInfo, vtype: str, edge: str, lane: int, vtypes: Path = VTYPES_PATH
) -> float:
    """The highest departure speed SUMO accepts for ``vtype`` on lane ``lane`` of
    ``edge``: min(limit × speedFactor, maxSpeed), rounded down to 3 decimals (the route
    file's precision, so that writing it never rounds above the limit)."""
    cap = min(
        info.lane_speed(edge, lane) * vtype_speed_factors(vtypes).get(vtype, 1.0),
        vtype_max_speeds(vtypes).get(vtype, math.inf),
    )
    return math.floor(cap * 1000.0) / 1000.0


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


def _locate(
    info: NetworkInfo, route: tuple[str, ...], offset_m: float, lane_of
) -> tuple[tuple[str, ...], float, int]:
    """A distance along ``route`` -> (remaining route, position on its first edge, lane)."""
    pos = offset_m
    for i, eid in enumerate(route):
        length = info.route_length([eid])
        if pos < length or i == len(route) - 1:
            if pos < 0 or pos > length:
                total = info.route_length(route)
                missing = -offset_m if offset_m < 0 else offset_m - total
                raise ScenarioError(
                    f"{info.net_path}: a vehicle would start {offset_m:.1f} m along {' '.join(route)}, "
                    f"outside the route (length {total:.1f} m): {missing:.1f} m of road missing"
                )
            return route[i:], pos, lane_of(eid)
        pos -= length
    raise AssertionError("unreachable")


_HALF_BODY_M = 2.5  # SUMO positions are front bumpers; bodies are 5 m (vtypes)


def mission_distance_m(
    info: NetworkInfo,
    traffic: TrafficConfig,
    slot_centre_m: float,
    slot_vtype: str,
    mission_vtype: str,
    vtypes: Path = VTYPES_PATH,
) -> float:
    """How far before the merge point the mission vehicle's centre starts (before
    ``mission_offset_m`` and the jitter).

    Uncapped, it is the slot's own distance to the merge point (``merge_s - slot_centre_m``,
    returned as is): at equal speeds both arrive together. Where a speed limit or a
    ``maxSpeed`` caps a nominal speed on the way — the slot's (``platoon_speed_mps``) on the
    main road, or the mission vehicle's (``mission_speed_mps``) on the ramp — the
    placement is by time: the mission vehicle needs the time it needed uncapped
    (distance / ``mission_speed_mps``), stretched by the slot's own delay from its caps,
    and is placed where, edge by edge at its capped speeds, that time brings it to the
    merge point.
    """
    gap = info.merge_s - slot_centre_m
    main = info.main_route
    lanes = info.through_lane_index
    v_p = traffic.platoon_speed_mps
    v_m = traffic.mission_speed_mps

    def travel(vtype: str, eid: str, lane: int, nominal: float) -> float:
        return min(nominal, departure_cap_mps(info, vtype, eid, lane, vtypes))

    # the slot's way to the merge point, edge by edge (route coordinates: edge lengths)
    segments = []  # (length [m], capped speed [m/s])
    if slot_centre_m < 0:  # the tail enters at the road's start: its virtual approach
        segments.append((-slot_centre_m, travel(slot_vtype, main[0], lanes[main[0]], v_p)))
    start = 0.0
    for eid in main[: main.index(info.merge_edge)]:
        end = start + info.route_length([eid])
        lo = max(start, slot_centre_m)
        if end > lo:
            segments.append((end - lo, travel(slot_vtype, eid, lanes[eid], v_p)))
        start = end
    ramp = info.ramp_route
    speed = {eid: travel(mission_vtype, eid, info.ramp_lane_index.get(eid, 0), v_m) for eid in ramp}
    if all(v >= v_p for _, v in segments) and all(v >= v_m for v in speed.values()):
        return gap
    stretch = (
        (sum(d / v for d, v in segments) / sum(d / v_p for d, _ in segments)) if segments else 1.0
    )
    remaining = stretch * gap / v_m  # [s] the mission vehicle's time to the merge point
    distance = 0.0
    for eid in reversed(ramp):
        length = info.route_length([eid])
        if remaining * speed[eid] <= length:
            return distance + remaining * speed[eid]
        distance += length
        remaining -= length / speed[eid]
    return distance + remaining * speed[ramp[0]]  # beyond the ramp's start: spawn() refuses it


def spawn(
    info: NetworkInfo,
    traffic: TrafficConfig,
    *,
    mission: str,
    randomness: float,
    rng: np.random.Generator,
) -> list[VehicleSpec]:
    """Draw one episode's vehicles."""
    main = info.main_route
    r = randomness
    lanes = info.through_lane_index

    def lane_of(eid):
        return lanes[eid]

    main_len = info.route_length(main)
    head = traffic.head_position_m
    if head + _HALF_BODY_M > main_len:
        raise ScenarioError(
            f"{info.net_path}: the main road ({' '.join(main)}) is {main_len:.1f} m long; the platoon's head "
            f"starts {head + _HALF_BODY_M:.1f} m along it (TrafficConfig.head_position_m {head:g} m + half a "
            f"body): {head + _HALF_BODY_M - main_len:.1f} m of main road missing"
        )

    specs: list[VehicleSpec] = []
    hv_i = av_i = 0
    centre = head
    slot_centre = None
    speed_base = traffic.platoon_speed_mps
    for slot, kind in enumerate(traffic.platoon):
        if slot > 0:
            centre -= traffic.spacing_m + _clipped(
                rng, traffic.spacing_std_m * r, traffic.clip_sigmas
            )
        if slot == traffic.mission_slot:
            slot_centre = centre
        front = centre + _HALF_BODY_M
        if kind == "A":
            vid, vtype = f"av_{av_i}", "AV"
            av_i += 1
        else:
            vid, vtype = f"hv_{hv_i}", "HV"
            hv_i += 1
        speed = max(1.0, speed_base + _clipped(rng, traffic.speed_std_mps * r, traffic.clip_sigmas))
        depart = 0.0
        if front < 0:
            # The tail of a platoon longer than the road upstream of the merge enters
            # at the road's start when it would have reached it at platoon speed (capped
            # by the speed allowed there).
            v_in = min(speed_base, departure_cap_mps(info, vtype, main[0], lane_of(main[0])))
            depart, front = -front / v_in, 0.0
        edges, pos, lane = _locate(info, main, front, lane_of)
        speed = min(speed, departure_cap_mps(info, vtype, edges[0], lane))
        specs.append(VehicleSpec(vid, vtype, edges, pos, lane, speed, depart))

    # Mission vehicle: as far before the merge point as its platoon slot is, so that at
    # equal speeds both arrive together (by time where speed limits cap the speeds:
    # mission_distance_m); plus its head start and its own clipped-Gaussian jitter.
    assert slot_centre is not None  # TrafficConfig keeps mission_slot inside the platoon
    if slot_centre >= info.merge_s:
        raise ScenarioError(
            f"{info.net_path}: the main road before the merge point is {info.merge_s:.1f} m long; platoon slot "
            f"{traffic.mission_slot} (where the mission vehicle merges) starts {slot_centre:.1f} m along it, "
            f"past the merge point: more than {slot_centre - info.merge_s:.1f} m of road before the merge point "
            "missing (or lower TrafficConfig.head_position_m / mission_slot)"
        )
    vtype = "mission_AV" if mission == "av" else "mission_HV"
    slot_vtype = "AV" if traffic.platoon[traffic.mission_slot] == "A" else "HV"
    gap_to_merge = mission_distance_m(info, traffic, slot_centre, slot_vtype, vtype)
    ramp_len = info.route_length(info.ramp_route)
    needed = gap_to_merge - traffic.mission_offset_m + _HALF_BODY_M  # its whole body on the ramp
    if needed > ramp_len:
        raise ScenarioError(
            f"{info.net_path}: the ramp ({' '.join(info.ramp_route)}) is {ramp_len:.1f} m long; to reach the "
            f"merge point beside platoon slot {traffic.mission_slot} the mission vehicle must start "
            f"{gap_to_merge:.1f} m before it, less TrafficConfig.mission_offset_m ({traffic.mission_offset_m:g} m), "
            f"with its 5 m body on the ramp: {needed - ramp_len:.1f} m of ramp missing "
            "(or a lower TrafficConfig.mission_slot)"
        )
    jitter = _clipped(rng, traffic.mission_position_std_m * r, traffic.clip_sigmas)
    mission_centre = ramp_len - gap_to_merge + traffic.mission_offset_m + jitter
    mission_front = float(np.clip(mission_centre + _HALF_BODY_M, 5.0, ramp_len - 0.1))
    ramp_route = tuple(info.ramp_route) + tuple(main[main.index(info.merge_edge) :])
    edges, pos, lane = _locate(
        info, ramp_route, mission_front, lambda eid: info.ramp_lane_index.get(eid, 0)
    )
    speed = max(
        0.0,
        traffic.mission_speed_mps + _clipped(rng, traffic.speed_std_mps * r, traffic.clip_sigmas),
    )
    speed = min(speed, departure_cap_mps(info, vtype, edges[0], lane))
    specs.append(VehicleSpec(MISSION_ID, vtype, edges, pos, lane, speed))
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
            f'    <vehicle id={_attr(v.vid)} type={_attr(v.vtype)} depart="{v.depart_s:.2f}" '
            f'departPos="{v.depart_pos_m:.3f}" departLane="{v.depart_lane}" '
            f'departSpeed="{v.depart_speed_mps:.3f}"{checks}>'
        )
        lines.append(f"        <route edges={_attr(' '.join(v.edges))}/>")
        lines.append("    </vehicle>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    return path
