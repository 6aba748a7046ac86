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
    info: NetworkInfo,
    vtype: str,
    edge: str,
    lane: int,
    vtypes: Path = VTYPES_PATH,
    ahead: bool = True,
) -> float:
    """The highest departure speed SUMO accepts for ``vtype`` on lane ``lane`` of
    ``edge``: min(limit × speedFactor, maxSpeed), rounded down to 3 decimals (the route
    file's precision, so that writing it never rounds above the limit). The limit is the
    lane's, or the lower one of the junction and lane after it (SUMO refuses a departure
    that could not brake for it: "slow lane ahead"); ``ahead=False``: the lane's own, the
    speed a vehicle drives along it (travel times)."""
    limit = info.lane_speed(edge, lane)
    if ahead:
        limit = min(limit, info.ahead_speed_mps.get(edge, math.inf))
    cap = min(
        limit * vtype_speed_factors(vtypes).get(vtype, 1.0),
        vtype_max_speeds(vtypes).get(vtype, math.inf),
    )
    return math.floor(cap * 1000.0) / 1000.0


@dataclass(frozen=True)
class VehicleSpec:
    """One vehicle of an episode: inserted at t = 0, or later where its place lies before
    its road's start (``depart_s``)."""

    vid: str
    vtype: str  # HV, AV, mission_HV, mission_AV
    edges: tuple[str, ...]  # route, starting with the departure edge
    depart_pos_m: float  # [m] front bumper position on the departure edge
    depart_lane: int
    depart_speed_mps: float  # NaN: the highest SUMO finds safe there ("max")
    depart_s: float = 0.0  # [s] > 0: it enters at its road's start then


def _clipped(rng: np.random.Generator, std: float, clip_sigmas: float) -> float:
    if std == 0:
        return 0.0
    bound = clip_sigmas * std
    return max(-bound, min(bound, float(rng.normal(0.0, std))))


def _locate(
    info: NetworkInfo, route: tuple[str, ...], starts: dict, offset_m: float, lane_of
) -> tuple[tuple[str, ...], float, int]:
    """A driving distance along ``route`` (``starts``: each edge's start, internal lanes
    included) -> (remaining route, position on its first edge, lane). A distance inside a
    junction is the end of the edge before it."""
    for i in range(len(route) - 1, -1, -1):
        eid = route[i]
        if offset_m >= starts[eid] or i == 0:
            pos = offset_m - starts[eid]
            length = info.lane_length_m[eid]
            if pos < 0 or (i == len(route) - 1 and pos > length):
                end = starts[route[-1]] + info.lane_length_m[route[-1]]
                missing = -offset_m if offset_m < 0 else offset_m - end
                raise ScenarioError(
                    f"{info.net_path}: a vehicle would start {offset_m:.1f} m along {' '.join(route)}, "
                    f"outside the route (length {end:.1f} m): {missing:.1f} m of road missing"
                )
            return route[i:], min(pos, length), lane_of(eid)
    raise AssertionError("unreachable")


_HALF_BODY_M = 2.5  # SUMO positions are front bumpers; bodies are 5 m (vtypes)
#: [m] the mission vehicle's front starts at least this far along the ramp's first edge
#: (its whole body on it); one that would start further back enters there later
_RAMP_ENTRY_M = 5.0


def _main_segments(info: NetworkInfo, centre_m: float) -> list[tuple[str, float]]:
    """(edge, driving metres on it) from ``centre_m`` (main-road distance; negative: before
    the road's start, counted on its first edge) to the merge point."""
    main = info.main_route
    before = main[: main.index(info.merge_edge)]
    starts = info.main_start_m
    out = []
    for k, eid in enumerate(before):
        lo = starts[eid] if k else -math.inf
        hi = starts[main[k + 1]]
        if hi > max(lo, centre_m):
            out.append((eid, hi - max(lo, centre_m)))
    return out


def _travel_mps(
    info: NetworkInfo, vtype: str, eid: str, lane: int, nominal: float, vtypes: Path
) -> float:
    """The speed ``vtype`` drives along lane ``lane`` of ``eid``: ``nominal``, capped by the
    lane's limit and the vType's maxSpeed."""
    return min(nominal, departure_cap_mps(info, vtype, eid, lane, vtypes, ahead=False))


def _slot_legs(
    info: NetworkInfo, traffic: TrafficConfig, centre_m: float, vtype: str, vtypes: Path
) -> list[tuple[float, float]]:
    """(driving metres, capped speed) of each edge a platoon vehicle whose centre starts
    ``centre_m`` along the main road drives to the merge point at the platoon speed."""
    lanes = info.platoon_lane_index
    v_p = traffic.platoon_speed_mps
    return [
        (d, _travel_mps(info, vtype, eid, lanes[eid], v_p, vtypes))
        for eid, d in _main_segments(info, centre_m)
    ]


def slot_time_s(
    info: NetworkInfo,
    traffic: TrafficConfig,
    centre_m: float,
    vtype: str,
    vtypes: Path = VTYPES_PATH,
) -> float:
    """[s] how long a platoon vehicle whose centre starts ``centre_m`` along the main road
    takes to reach the merge point at the platoon speed, capped edge by edge."""
    return sum(d / v for d, v in _slot_legs(info, traffic, centre_m, vtype, vtypes))


def mission_distance_m(
    info: NetworkInfo,
    traffic: TrafficConfig,
    slot_centre_m: float,
    slot_vtype: str,
    mission_vtype: str,
    vtypes: Path = VTYPES_PATH,
) -> float:
    """How far before the merge point the mission vehicle's centre starts (before
    ``mission_offset_m`` and the jitter), in SUMO's driving distance along the ramp.

    Uncapped, it is the slot's own distance to the merge point (``merge - slot_centre_m``
    along the main road, returned as is): at equal speeds both arrive together. Where a
    speed limit or a ``maxSpeed`` caps a nominal speed on the way — the slot's
    (``platoon_speed_mps``) on the main road, or the mission vehicle's
    (``mission_speed_mps``) on the ramp — the placement is by time: the mission vehicle
    needs the time it needed uncapped (distance / ``mission_speed_mps``), stretched by the
    slot's own delay from its caps, and is placed where, edge by edge at its capped
    speeds, that time brings it to the merge point. Beyond the ramp's start, the distance
    goes on at the first ramp edge's speed (the vehicle enters later: :func:`spawn`).
    """
    gap = info.main_start_m[info.merge_edge] - slot_centre_m
    v_p = traffic.platoon_speed_mps
    v_m = traffic.mission_speed_mps
    segments = _slot_legs(info, traffic, slot_centre_m, slot_vtype, vtypes)
    ramp = info.ramp_route
    speed = {
        eid: _travel_mps(info, mission_vtype, eid, info.ramp_lane_index.get(eid, 0), v_m, vtypes)
        for eid in ramp
    }
    if all(v >= v_p for _, v in segments) and all(v >= v_m for v in speed.values()):
        return gap
    stretch = (
        (sum(d / v for d, v in segments) / sum(d / v_p for d, _ in segments)) if segments else 1.0
    )
    remaining = stretch * gap / v_m  # [s] the mission vehicle's time to the merge point
    starts = info.ramp_start_m
    distance = 0.0
    ends = [starts[e] for e in ramp[1:]] + [starts[info.merge_edge]]
    for eid, end in zip(reversed(ramp), reversed(ends), strict=True):
        length = end - starts[eid]
        if remaining * speed[eid] <= length:
            return distance + remaining * speed[eid]
        distance += length
        remaining -= length / speed[eid]
    return distance + remaining * speed[ramp[0]]


#: [s] the shortest episode: the authors' 18 s (docs/paper.md, "The authors' code")
EPISODE_MIN_S = 18.0
#: [s] the time an episode goes on after the mission vehicle, at its nominal speed, has
#: reached the end of its acceleration lane (:func:`episode_seconds`)
EPISODE_MARGIN_S = 10.0


def merge_times_s(info: NetworkInfo, traffic: TrafficConfig, mission: str) -> tuple[float, float]:
    """[s] when, with no randomness and nobody braking, the mission vehicle reaches the
    merge point (with its platoon slot) and the end of its acceleration lane."""
    slot = traffic.mission_slot
    centre = info.main_start_m[info.merge_edge] - traffic.head_to_merge_m - slot * traffic.spacing_m
    slot_vtype = "AV" if traffic.platoon[slot] == "A" else "HV"
    t_merge = slot_time_s(info, traffic, centre, slot_vtype)
    vtype = "mission_AV" if mission == "av" else "mission_HV"
    lane = info.platoon_lane_index[info.merge_edge]
    v = min(
        traffic.mission_speed_mps,
        departure_cap_mps(info, vtype, info.merge_edge, lane, ahead=False),
    )
    return t_merge, t_merge + info.merge_lane_length_m / v


def episode_seconds(
    info: NetworkInfo, traffic: TrafficConfig, mission: str, policy_period_s: float
) -> float:
    """The episode length a network needs: until the mission vehicle, at its nominal
    speed, reaches the end of its acceleration lane (:func:`merge_times_s`), plus
    :data:`EPISODE_MARGIN_S`, in whole policy periods, and at least :data:`EPISODE_MIN_S`."""
    _, t_end = merge_times_s(info, traffic, mission)
    periods = math.floor((t_end + EPISODE_MARGIN_S) / policy_period_s + 0.5)
    return max(EPISODE_MIN_S, periods * policy_period_s)


def spawn(
    info: NetworkInfo,
    traffic: TrafficConfig,
    *,
    mission: str,
    randomness: float,
    rng: np.random.Generator,
    horizon_s: float | None = None,
) -> list[VehicleSpec]:
    """Draw one episode's vehicles, placed backwards from the merge point (module
    docstring); a vehicle whose place lies before its road's start enters there later.
    ``horizon_s``: the episode's length (demand mode draws later entries until then;
    default: what the network needs, :func:`episode_seconds`)."""
    if traffic.demand == "flow":
        if horizon_s is None:
            horizon_s = episode_seconds(info, traffic, mission, 1.0)
        return spawn_flow(
            info, traffic, mission=mission, randomness=randomness, rng=rng, horizon_s=horizon_s
        )
    main = info.main_route
    r = randomness
    lanes = info.platoon_lane_index

    def lane_of(eid):
        return lanes[eid]

    merge_at = info.main_start_m[info.merge_edge]
    specs: list[VehicleSpec] = []
    hv_i = av_i = 0
    centre = merge_at - traffic.head_to_merge_m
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
            # Before the road's start: it enters there when it would have reached it at
            # platoon speed (capped by the speed allowed there).
            v_in = min(speed_base, departure_cap_mps(info, vtype, main[0], lane_of(main[0])))
            depart, front = -front / v_in, 0.0
        edges, pos, lane = _locate(info, main, info.main_start_m, front, lane_of)
        speed = min(speed, departure_cap_mps(info, vtype, edges[0], lane))
        specs.append(VehicleSpec(vid, vtype, edges, pos, lane, speed, depart))

    # Mission vehicle: as far before the merge point as its platoon slot is, so that at
    # equal speeds both arrive together (by time where speed limits cap the speeds:
    # mission_distance_m); plus its head start and its own clipped-Gaussian jitter.
    assert slot_centre is not None  # TrafficConfig keeps mission_slot inside the platoon
    slot_vtype = "AV" if traffic.platoon[traffic.mission_slot] == "A" else "HV"
    specs.append(_mission(info, traffic, mission, slot_centre, slot_vtype, r, rng))
    return specs


def _mission(
    info: NetworkInfo,
    traffic: TrafficConfig,
    mission: str,
    slot_centre: float,
    slot_vtype: str,
    r: float,
    rng: np.random.Generator,
) -> VehicleSpec:
    """The mission vehicle, placed to meet a platoon vehicle whose centre starts
    ``slot_centre`` along the main road at the merge point (two draws: position, speed)."""
    main = info.main_route
    vtype = "mission_AV" if mission == "av" else "mission_HV"
    gap_to_merge = mission_distance_m(info, traffic, slot_centre, slot_vtype, vtype)
    ramp = info.ramp_route
    starts = info.ramp_start_m
    ramp_end = starts[ramp[-1]] + info.lane_length_m[ramp[-1]]
    jitter = _clipped(rng, traffic.mission_position_std_m * r, traffic.clip_sigmas)
    mission_centre = starts[info.merge_edge] - gap_to_merge + traffic.mission_offset_m + jitter
    mission_front = min(mission_centre + _HALF_BODY_M, ramp_end - 0.1)
    speed = max(
        0.0,
        traffic.mission_speed_mps + _clipped(rng, traffic.speed_std_mps * r, traffic.clip_sigmas),
    )
    entry = min(_RAMP_ENTRY_M, info.lane_length_m[ramp[0]])
    depart = 0.0
    if mission_front < entry:
        # before the ramp's start: it enters there when it would have reached it
        v_in = min(
            speed, departure_cap_mps(info, vtype, ramp[0], info.ramp_lane_index.get(ramp[0], 0))
        )
        depart, mission_front = (entry - mission_front) / max(v_in, 1.0), entry
    edges, pos, lane = _locate(
        info, tuple(ramp), starts, mission_front, lambda eid: info.ramp_lane_index.get(eid, 0)
    )
    edges += tuple(main[main.index(info.merge_edge) :])
    speed = min(speed, departure_cap_mps(info, vtype, edges[0], lane))
    return VehicleSpec(MISSION_ID, vtype, edges, pos, lane, speed, depart)


# ---------------------------------------------------------------------- demand mode
DEMAND_PATH = data_dirs().routes / "demand.add.xml"
#: [m] the shortest centre-to-centre spacing of two drawn vehicles at t = 0: a body (5 m),
#: the longest minGap (2.5 m) and half a second at the platoon speed's order (12.5 m)
_MIN_SPACING_M = 20.0
#: [s] later entries are drawn until this long after the episode's end
_HORIZON_PAD_S = 5.0


@functools.lru_cache(maxsize=4)
def driver_types(path: Path = DEMAND_PATH) -> tuple[tuple[str, ...], tuple[float, ...]]:
    """(vType ids, probabilities) of the ``HV_mix`` vTypeDistribution in ``path``."""
    import xml.etree.ElementTree as ET

    dist = next(
        (d for d in ET.parse(path).getroot().iter("vTypeDistribution") if d.get("id") == "HV_mix"),
        None,
    )
    if dist is None:
        raise ScenarioError(f"{path}: no vTypeDistribution with id 'HV_mix'")
    members = [(v.get("id", ""), float(v.get("probability", "1"))) for v in dist.iter("vType")]
    total = sum(p for _, p in members)
    return tuple(m for m, _ in members), tuple(p / total for _, p in members)


@dataclass
class _Drawn:
    """One vehicle of demand mode's draw, before it is named and placed."""

    j: int  # lanes away from the platoon's lane (away from the ramp)
    x: float | None  # [m] its centre along the main road at t = 0; None: it enters later
    depart: float  # [s]
    av: bool
    name: str | None = None


def _lane_on(info: NetworkInfo, eid: str, j: int) -> int | None:
    """The lane ``j`` lanes away from the platoon's lane (away from the ramp) on ``eid``,
    or None where that edge has no such lane for cars."""
    step = 1 if info.ramp_side == "right" else -1
    lane = info.platoon_lane_index[eid] + j * step
    lanes = info.lane_speeds_mps[eid]
    if not 0 <= lane < len(lanes) or f"{eid}_{lane}" in info.dead_end_lanes:
        return None
    return lane


def meeting_point_m(info: NetworkInfo, traffic: TrafficConfig) -> float:
    """[m] Where the mission vehicle's platoon slot starts (t = 0), in driving distance from
    the main road's start (negative: before it, the slot enters later)."""
    merge_at = info.main_start_m[info.merge_edge]
    return merge_at - traffic.head_to_merge_m - traffic.mission_slot * traffic.spacing_m


def humans_nearest_meeting(
    specs: list[VehicleSpec], info: NetworkInfo, traffic: TrafficConfig, k: int
) -> list[str]:
    """The ``k`` main-road humans of ``specs`` whose start (t = 0; a later entry where it
    would have been then at its speed) is nearest the mission's meeting point: those the
    merge concerns first. Ties go to the one ahead."""
    meet = meeting_point_m(info, traffic)
    start = info.main_start_m

    def where(spec: VehicleSpec) -> float:
        if spec.depart_s > 0:
            return -spec.depart_s * (spec.depart_speed_mps if spec.depart_speed_mps > 0 else 25.0)
        return start[spec.edges[0]] + spec.depart_pos_m - _HALF_BODY_M

    humans = [
        sp
        for sp in specs
        if sp.vtype not in ("AV", "mission_AV", "mission_HV") and sp.edges[0] in start
    ]
    humans.sort(key=lambda sp: (abs(where(sp) - meet), -where(sp)))
    return [sp.vid for sp in humans[:k]]


def spawn_flow(
    info: NetworkInfo,
    traffic: TrafficConfig,
    *,
    mission: str,
    randomness: float,
    rng: np.random.Generator,
    horizon_s: float,
) -> list[VehicleSpec]:
    """Demand mode: a stream on every main lane at ``flow_veh_h_lane`` (spacings a shifted
    exponential, at least :data:`_MIN_SPACING_M`), filled at t = 0 from as far back as can
    reach the merge point within ``horizon_s`` to just past it, and entering at the road's
    start after; each vehicle an AV with probability ``av_share``, else an HV of a driver
    type drawn from ``HV_mix``. The agents ``av_0 ..`` (front to back) are the ``n_avs``
    AVs on the platoon's lane nearest the meeting point, where the mission's slot would be
    in platoon mode (HVs there are made AVs if the draw left too few; where the lane holds
    too few vehicles at t = 0, the missing agents are added at their platoon places, moved
    back to keep the minimum spacing; on a road too short even for that, the next vehicles
    to enter that lane). The mission vehicle
    meets that point; HVs follow it up the ramp at ``ramp_flow_veh_h``."""
    r = randomness
    main = info.main_route
    v = traffic.platoon_speed_mps
    merge_at = info.main_start_m[info.merge_edge]
    meet = meeting_point_m(info, traffic)
    types, probs = driver_types()
    horizon = horizon_s + _HORIZON_PAD_S
    mean = v * 3600.0 / traffic.flow_veh_h_lane  # [m] mean centre-to-centre spacing
    x_lo, x_hi = max(0.0, merge_at - v * horizon), merge_at + _MIN_SPACING_M
    drawn: list[_Drawn] = []
    for j in range(info.main_lane_count):
        x = x_hi - rng.uniform(0.0, mean)
        while x >= x_lo:
            drawn.append(_Drawn(j, x, 0.0, bool(rng.random() < traffic.av_share)))
            x -= _MIN_SPACING_M + rng.exponential(max(mean - _MIN_SPACING_M, 1e-6))
        if x_lo == 0.0 and _lane_on(info, main[0], j) is not None:  # later entries
            t = rng.exponential(3600.0 / traffic.flow_veh_h_lane)
            while t < horizon:
                drawn.append(_Drawn(j, None, t, bool(rng.random() < traffic.av_share)))
                t += rng.exponential(3600.0 / traffic.flow_veh_h_lane)
    # the agents: the n_avs AVs at t = 0 on the platoon's lane nearest the meeting point
    at_zero = {id(d): d.x for d in drawn if d.j == 0 and d.x is not None}
    on_lane = sorted(
        (d for d in drawn if id(d) in at_zero), key=lambda d: abs(at_zero[id(d)] - meet)
    )
    n = traffic.n_avs
    agents = [d for d in on_lane if d.av][:n]
    for d in on_lane:  # too few AVs there: the nearest HVs
        if len(agents) >= n:
            break
        if not d.av:
            d.av = True
            agents.append(d)
    # too few vehicles there at all (a short road, a thin stream): the missing agents join
    # at their platoon places, each moved back until it keeps the minimum spacing, so that
    # every agent is on the road when the episode starts
    taken = [at_zero[id(d)] for d in on_lane]
    head = merge_at - traffic.head_to_merge_m
    places = sorted(
        (head - k * traffic.spacing_m for k, kind in enumerate(traffic.platoon) if kind == "A"),
        key=lambda x: abs(x - meet),
    )
    for x in places:
        if len(agents) >= n:
            break
        while any(abs(x - y) < _MIN_SPACING_M for y in taken):
            x = min(y for y in taken if abs(x - y) < _MIN_SPACING_M) - _MIN_SPACING_M
        if x - _HALF_BODY_M < 0:  # before the road's start
            continue
        d = _Drawn(0, x, 0.0, True)
        drawn.append(d)
        agents.append(d)
        taken.append(x)
    later = sorted((d for d in drawn if d.j == 0 and d.x is None), key=lambda d: d.depart)
    for d in later:  # a road too short to hold them: the next vehicles to enter that lane
        if len(agents) >= n:
            break
        d.av = True
        agents.append(d)
    for k, d in enumerate(sorted(agents, key=lambda d: (d.depart, -(d.x or 0.0)))):
        d.name = f"av_{k}"
    specs: list[VehicleSpec] = []
    counts = {"hv": 0, "bg": 0}
    for d in sorted(drawn, key=lambda d: (d.depart, -(d.x or 0.0))):
        if d.av:
            vtype, vtypes = "AV", VTYPES_PATH
            if d.name is None:
                d.name = f"bg_av_{counts['bg']}"
                counts["bg"] += 1
        else:
            vtype, vtypes = types[int(rng.choice(len(types), p=probs))], DEMAND_PATH
            d.name = f"hv_{counts['hv']}"
            counts["hv"] += 1
        speed = max(1.0, v + _clipped(rng, traffic.speed_std_mps * r, traffic.clip_sigmas))
        front = 0.0 if d.x is None else d.x + _HALF_BODY_M
        edges, pos, _ = _locate(info, main, info.main_start_m, front, info.platoon_lane_index.get)
        lane = _lane_on(info, edges[0], d.j)
        if lane is None:  # this edge has no such lane: the vehicle is not drawn
            continue
        speed = min(speed, departure_cap_mps(info, vtype, edges[0], lane, vtypes))
        specs.append(VehicleSpec(d.name, vtype, edges, pos, lane, speed, d.depart))
    slot_centre = meet
    specs.append(_mission(info, traffic, mission, slot_centre, "HV", r, rng))
    # HVs following the mission vehicle up the ramp
    ramp = info.ramp_route
    ramp_route = tuple(ramp) + tuple(main[main.index(info.merge_edge) :])
    if traffic.ramp_flow_veh_h > 0:
        t = specs[-1].depart_s + rng.exponential(3600.0 / traffic.ramp_flow_veh_h) + 2.0
        k = 0
        while t < horizon:
            vtype = types[int(rng.choice(len(types), p=probs))]
            lane = info.ramp_lane_index.get(ramp[0], 0)
            # SUMO's safe speed there ("max"): a ramp's first metres may end at a junction
            specs.append(VehicleSpec(f"ramp_hv_{k}", vtype, ramp_route, 0.0, lane, math.nan, t))
            k += 1
            t += rng.exponential(3600.0 / traffic.ramp_flow_veh_h)
    return specs


@functools.lru_cache(maxsize=4096)
def _attr(text: str) -> str:
    """An XML attribute value, quoted (the same few ids and routes every episode)."""
    return quoteattr(text)


def _speed(v: float) -> str:
    """A departure speed as the route file writes it; NaN: SUMO's safe speed ("max")."""
    return "max" if math.isnan(v) else f"{v:.3f}"


def write_routes(specs: list[VehicleSpec], path: Path, ssm_ids: tuple[str, ...] = ()) -> Path:
    """Write the episode's vehicles as a SUMO route file; the vehicles ``ssm_ids`` carry
    SUMO's SSM device (a ``has.ssm.device`` parameter: SUMO keeps its option
    ``--device.ssm.explicit`` from the first load of a process)."""
    equipped = set(ssm_ids)
    lines = ["<routes>"]
    for v in sorted(specs, key=lambda v: v.depart_s):  # SUMO wants departures sorted
        # The t = 0 vehicles are inserted unchecked: the spawn chose their spacing, SUMO
        # must not delay or drop them. Later entries wait for room like any traffic.
        checks = ' insertionChecks="none"' if v.depart_s == 0 else ""
        lines.append(
            f'    <vehicle id={_attr(v.vid)} type={_attr(v.vtype)} depart="{v.depart_s:.2f}" '
            f'departPos="{v.depart_pos_m:.3f}" departLane="{v.depart_lane}" '
            f'departSpeed="{_speed(v.depart_speed_mps)}"{checks}>'
        )
        lines.append(f"        <route edges={_attr(' '.join(v.edges))}/>")
        if v.vid in equipped:
            lines.append('        <param key="has.ssm.device" value="true"/>')
        lines.append("    </vehicle>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    return path
