"""Read a merge network with sumolib: main road, on-ramps, merge point, Frenet frame.

Any ``.net.xml`` with an on-ramp joining a main road is a scenario. The analysis finds,
without code changes:

- the *main road*: at an edge entered from two (or more) upstream edges, the incoming
  edge that is the main road is, in this order: the one whose lanes do not run out
  (an acceleration lane ends while the road goes on: :func:`_lane_runs_out`), the
  higher ``priority``, the higher speed limit, the more lanes, the straighter
  continuation. Its chain upstream and the widest successor chain downstream are the
  main route; where several such routes exist (separate roads), the one with the most
  on-ramps, then the longest, is taken;
- the *on-ramps* (:class:`OnRamp`, ``NetworkInfo.on_ramps``): every other edge that
  enters a main-route edge, ordered along the road. The **default** is the first one
  downstream of the road's start (ties at one merge edge: the ramp ranked first by the
  rule above); ``ramp_edge`` picks another (an edge further up a ramp's chain works too);
- the acceleration lane(s) of each ramp: lanes of its merge edge reached from the ramp
  and not from the main road, followed downstream along the route (an acceleration lane
  may span several edges) until they end or join a main lane. Where a ramp lane instead
  continues to the end of the route (a lane gain), the merge is a zipper and
  ``merge_end_s == merge_s``;
- the Frenet reference line: the rightmost through lane of the main route (no
  acceleration lane, continuing on the route), lane shapes concatenated (sumolib
  geometry).

``main_route`` (edge ids) and ``ramp_edge`` override the automatic choice; they may come
from a ``scenario.toml`` beside the network (see :func:`load_scenario_file`). Overrides
that contradict the network are refused with one line naming the edge and what was
expected: a ``ramp_edge`` that is a main-road edge or does not lead onto the main road,
a ``main_route`` whose edges do not follow each other, and any merge lane shorter than
one car plus its gap (:data:`MIN_MERGE_LANE_M`; refused, not warned: the mission vehicle
could not enter it).
"""

from __future__ import annotations

import functools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from symco_sumo.errors import ScenarioError
from symco_sumo.snapshot import LaneStrip, RoadGeometry

_PASSENGER = "passenger"
#: [m] shortest usable acceleration lane: one car (5 m, routes/vtypes.add.xml) plus its
#: minGap (2 m). A shorter one is refused: the mission vehicle could not even enter it.
MIN_MERGE_LANE_M = 7.0
#: [m] how far :func:`_lane_runs_out` follows a lane before it counts as continuing.
_RUN_OUT_LOOKAHEAD_M = 1000.0
#: [m] a road entering the main road that starts at the network's fringe less than this
#: before the merge, where the main road starts too, and has no acceleration lane is a lane
#: feeder drawn to fill the road's start, not an on-ramp.
FEEDER_MAX_M = 100.0
#: [m/s] a speed limit from which a road counts as fast (80 km/h): the main road is the
#: route with the longest fast stretch (a motorway among town streets)
FAST_MPS = 22.0

# How an on-ramp joins the main road (OnRamp.kind):
ACCEL = "acceleration lane"  # a lane of its own beside the main lanes that ends (or drops)
GAIN = "lane gain"  # its lanes go on as main-road lanes: nothing to merge into
ZIPPER = "zipper"  # its lane and a main lane meet at a zipper junction and take turns
YIELD = "yield"  # it meets a main lane at a priority junction and must wait for a gap
FEEDER = "feeder"  # a short stub at the network's fringe (FEEDER_MAX_M): not a ramp
RAMP_KINDS = (ACCEL, GAIN, ZIPPER, YIELD, FEEDER)
#: the kinds a mission vehicle can merge from, in the order the default ramp is chosen (the
#: first ramp, upstream first, of the earliest kind here): an acceleration lane is the merge
#: the task is about; at a zipper SUMO lets the ramp's vehicles in by turns; a lane gain
#: leaves nothing to merge into. A feeder is not a ramp at all, and a yield ramp is not
#: played: its mission vehicle stops at the ramp's end, and no AV can stop the main road for
#: it (the lowest speed level is 15 m/s), so no merge can be learned there; netconvert's
#: --ramps.guess gives such imports the acceleration lanes they lack.
PLAYABLE = (ACCEL, ZIPPER, GAIN)


@dataclass(frozen=True)
class FrenetFrame:
    """Projection of world points onto the main road's reference polyline."""

    points: np.ndarray  # (P, 2) polyline vertices [m]
    # derived in __post_init__ (not arguments, not compared, not shown)
    _seg: np.ndarray = field(init=False, repr=False, compare=False)
    _seg_len: np.ndarray = field(init=False, repr=False, compare=False)
    _cum: np.ndarray = field(init=False, repr=False, compare=False)
    _dir: np.ndarray = field(init=False, repr=False, compare=False)
    _angle: np.ndarray = field(init=False, repr=False, compare=False)
    _t_lo: np.ndarray = field(init=False, repr=False, compare=False)
    _t_hi: np.ndarray = field(init=False, repr=False, compare=False)
    _start: np.ndarray = field(init=False, repr=False, compare=False)
    _rot: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        seg = np.diff(self.points, axis=0)
        seg_len = np.hypot(seg[:, 0], seg[:, 1])
        keep = seg_len > 1e-9
        if not keep.all():  # drop zero-length segments so directions are defined
            pts = np.vstack([self.points[:1], self.points[1:][keep]])
            object.__setattr__(self, "points", pts)
            seg = np.diff(pts, axis=0)
            seg_len = np.hypot(seg[:, 0], seg[:, 1])
        object.__setattr__(self, "_seg", seg)
        object.__setattr__(self, "_seg_len", seg_len)
        object.__setattr__(self, "_cum", np.concatenate([[0.0], np.cumsum(seg_len)]))
        object.__setattr__(self, "_dir", seg / seg_len[:, None])
        object.__setattr__(self, "_angle", np.arctan2(seg[:, 1], seg[:, 0]))
        # clip bounds of the along-segment coordinate; the end segments extend forever
        lo, hi = np.zeros_like(seg_len), seg_len.copy()
        lo[0], hi[-1] = -np.inf, np.inf
        object.__setattr__(self, "_t_lo", lo)
        object.__setattr__(self, "_t_hi", hi)
        object.__setattr__(self, "_start", self.points[:-1, 0] + 1j * self.points[:-1, 1])
        object.__setattr__(self, "_rot", np.conj(self._dir[:, 0] + 1j * self._dir[:, 1]))

    @property
    def length(self) -> float:
        return float(self._cum[-1])

    def project(self, x, y) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World points -> (s, d, road angle at s). Vectorised over points and segments.

        The first and last segments extend beyond the polyline ends so points upstream
        of the start or past the end still get a meaningful (s, d).
        """
        # Complex arithmetic: (p - start) * conj(direction) is the point in each segment's
        # own frame, real part along the segment, imaginary part to its left.
        p = np.asarray(x, float).reshape(-1) + 1j * np.asarray(y, float).reshape(-1)
        w = (p[:, None] - self._start) * self._rot  # (N, S)
        t = w.real
        tc = np.minimum(np.maximum(t, self._t_lo), self._t_hi)
        along = t - tc  # offset from the foot point, along the segment
        k = np.argmin(along * along + w.imag * w.imag, axis=1)
        rows = np.arange(len(k))
        s = self._cum[k] + tc[rows, k]
        d = w.imag[rows, k]  # + left of the road
        return s, d, self._angle[k]


@dataclass(frozen=True)
class OnRamp:
    """One on-ramp of the main road, as :func:`analyze_network` found it."""

    edge: str  # the ramp edge that enters the main road
    merge_edge: str  # the main-road edge it enters
    lanes: int  # passenger lanes of ``edge``
    speed_limit_mps: float  # [m/s] highest lane speed limit of ``edge``
    accel_lane_m: float  # [m] acceleration-lane length along s (0: lane gain / zipper)
    merge_s: float  # [m] merge point (start of ``merge_edge``) along the reference line
    accel_lanes: tuple[str, ...]  # lane ids of its acceleration lane (empty for a zipper)
    default: bool  # the one used without ramp_edge (module docstring)
    kind: str = ACCEL  # how it joins the main road: one of RAMP_KINDS
    side: str = "right"  # which side of the main road it joins: "right" or "left"


@dataclass(frozen=True)
class NetworkInfo:
    """What a merge scenario needs to know about its network."""

    net_path: Path
    main_route: tuple[str, ...]  # edge ids, upstream -> downstream
    ramp_route: tuple[str, ...]  # ramp edge chain ending at the merge edge's predecessor
    merge_edge: str
    accel_lanes: tuple[str, ...]  # lane ids of the acceleration lane(s) (may be empty)
    main_lanes_downstream: frozenset[str]  # main-road lanes at / after the merge point
    lane_edge: dict  # lane id -> edge id (internal lanes included)
    frame: FrenetFrame
    road: RoadGeometry
    main_lane_count: int
    on_ramps: tuple[OnRamp, ...] = ()  # every on-ramp of the main road, upstream first
    # edge id -> speed limit of each lane [m/s] (main route and ramp chain)
    lane_speeds_mps: dict = field(default_factory=dict)
    # ramp-chain edge id -> lane the mission vehicle departs on (the one nearest the main road)
    ramp_lane_index: dict = field(default_factory=dict)
    # acceleration lanes of every on-ramp: neither main-road lanes nor platoon lanes
    dead_end_lanes: frozenset[str] = frozenset()
    # main-route edge id -> index of the lane the ramp joins (the platoon's lane): the
    # rightmost through lane, or the leftmost where the ramp joins on the left
    platoon_lane_index: dict = field(default_factory=dict)
    ramp_side: str = "right"  # which side of the main road the ramp in use joins
    ramp_kind: str = "acceleration lane"  # how the ramp in use joins it (RAMP_KINDS)
    lefthand: bool = False  # a left-hand-traffic network (lefthand="true"; lane 0 on the left)
    # [m] SUMO's driving distance (lane lengths and junctions) from the main route's start
    # to each main-route edge's start, along the platoon's lane
    main_start_m: dict = field(default_factory=dict)
    # [m] the same from the ramp chain's start, along the mission's lanes, to each ramp
    # edge's start and to the merge edge's start
    ramp_start_m: dict = field(default_factory=dict)
    merge_lane_length_m: float = 0.0  # [m] the acceleration lane's lane length (0: zipper)
    # edge id -> [m/s] the lowest speed limit from its end into the next edge (the junction's
    # internal lanes and the next lane): a vehicle departing faster could not brake for it
    ahead_speed_mps: dict = field(default_factory=dict)
    # edge id -> length [m] of the lane driven on it (platoon lane; mission lane on the ramp)
    lane_length_m: dict = field(default_factory=dict)

    @property
    def ramp_edge(self) -> str:
        """The on-ramp in use: the ramp edge that enters the merge edge."""
        return self.ramp_route[-1]

    def lane_speed(self, edge: str, lane: int) -> float:
        """Speed limit [m/s] of lane ``lane`` of ``edge`` (main route or ramp chain)."""
        return self.lane_speeds_mps[edge][lane]

    @property
    def merge_s(self) -> float:
        return self.road.merge_s

    @property
    def merge_end_s(self) -> float:
        return self.road.merge_end_s

    def summary(self) -> dict:
        return {
            "net": str(self.net_path),
            "main_route": " ".join(self.main_route),
            "ramp": " ".join(self.ramp_route),
            "main_lanes": self.main_lane_count,
            "length_m": round(self.frame.length, 1),
            "merge_point_m": round(self.merge_s, 1),
            "merge_lane_m": round(self.merge_end_s - self.merge_s, 1),
            "on_ramps": " ".join(r.edge for r in self.on_ramps),
        }


def _read_net(path: Path):
    import sumolib  # imported here: the pure packages must not need SUMO

    if not path.exists():
        raise ScenarioError(f"{path}: network file not found")
    if not path.is_file():
        raise ScenarioError(f"{path}: not a file")
    try:
        return sumolib.net.readNet(str(path), withInternal=True)
    except Exception as exc:  # sumolib raises SAX errors, KeyErrors, ... on bad files
        raise ScenarioError(
            f"{path}: not a readable SUMO network ({type(exc).__name__}: {exc})"
        ) from None


def _allows_cars(edge) -> bool:
    return any(lane.allows(_PASSENGER) for lane in edge.getLanes())


def _car_lanes(edge) -> list:
    return [lane for lane in edge.getLanes() if lane.allows(_PASSENGER)]


def _heading(shape, at_end: bool) -> float:
    (x0, y0), (x1, y1) = (shape[-2], shape[-1]) if at_end else (shape[0], shape[1])
    return math.atan2(y1 - y0, x1 - x0)


def _turn(a: float, b: float) -> float:
    return abs((b - a + math.pi) % (2 * math.pi) - math.pi)


def _turn_into(edge, into) -> float:
    return _turn(_heading(edge.getShape(), True), _heading(into.getShape(), False))


def _edge_speed(edge) -> float:
    return max((lane.getSpeed() for lane in _car_lanes(edge)), default=0.0)


def _is_turnaround(a, b) -> bool:
    """``a`` -> ``b`` is a U-turn onto the opposite direction of the same road."""
    return (
        a.getFromNode().getID() == b.getToNode().getID()
        and a.getToNode().getID() == b.getFromNode().getID()
    )


def _normal_incoming(edge):
    return [
        e
        for e in edge.getIncoming()
        if e.getFunction() != "internal" and _allows_cars(e) and not _is_turnaround(e, edge)
    ]


def _normal_outgoing(edge):
    return [
        e
        for e in edge.getOutgoing()
        if e.getFunction() != "internal" and _allows_cars(e) and not _is_turnaround(edge, e)
    ]


def _reached_lanes(src, dst) -> list:
    """Lanes of ``dst`` that a connection from a lane of ``src`` leads to (passenger only)."""
    out = []
    for lane in src.getLanes():
        for c in lane.getOutgoing():
            to = c.getToLane()
            if c.getTo() is dst and to.allows(_PASSENGER) and to not in out:
                out.append(to)
    return out


def _lane_runs_out(lane, travelled_m: float = 0.0, seen: frozenset = frozenset()) -> bool:
    """True if every way on from ``lane`` ends in a lane that stops while its road goes on
    (an acceleration lane), within :data:`_RUN_OUT_LOOKAHEAD_M`. A lane that reaches the
    end of the network, or goes on further than that, does not run out."""
    outs = [
        c.getToLane()
        for c in lane.getOutgoing()
        if c.getToLane().allows(_PASSENGER) and c.getTo().getFunction() != "internal"
    ]
    if not outs:
        return bool(_normal_outgoing(lane.getEdge()))  # the road goes on, this lane does not
    travelled_m += lane.getLength()
    if travelled_m >= _RUN_OUT_LOOKAHEAD_M:
        return False
    seen = seen | {lane.getID()}
    return all(t.getID() not in seen and _lane_runs_out(t, travelled_m, seen) for t in outs)


def _main_key(edge, into):
    """Sort key of the edges entering ``into``: the main road first (module docstring)."""
    reached = _reached_lanes(edge, into)
    runs_out = bool(reached) and all(_lane_runs_out(lane) for lane in reached)
    return (
        runs_out,
        -edge.getPriority(),
        -_edge_speed(edge),
        -len(_car_lanes(edge)),
        _turn_into(edge, into),
    )


#: [m/s] netconvert's --ramps.min-highway-speed default: --ramps.guess adds acceleration
#: lanes only where the main road is at least this fast
RAMPS_GUESS_MIN_MPS = 21.9444


def _yield_advice(net_path: Path, route_edges: list) -> str:
    """What fixes a network whose ramps meet the main road at plain junctions."""
    fastest = max(_edge_speed(e) for e in route_edges)
    if fastest >= RAMPS_GUESS_MIN_MPS:
        return (
            f"rebuild it with acceleration lanes: `symco import {net_path.name} --out DIR` "
            "(netconvert --ramps.guess)"
        )
    return (
        f"its main road's limit ({fastest:.1f} m/s) is below the {RAMPS_GUESS_MIN_MPS:.1f} m/s from "
        "which netconvert --ramps.guess adds acceleration lanes: draw one in netedit"
    )


def _default_ramp(ramps: list, kind_of: dict):
    """The on-ramp used without ``ramp_edge``: the first (upstream first) of the earliest
    kind in :data:`PLAYABLE`; None if none is playable."""
    playable = [ir for ir in ramps if kind_of[(ir[0], ir[1].getID())] in PLAYABLE]
    if not playable:
        return None
    return min(playable, key=lambda ir: (PLAYABLE.index(kind_of[(ir[0], ir[1].getID())]), ir[0]))


def _main_in(edge):
    """The main road among the edges entering ``edge`` (:func:`_main_key`)."""
    return min(_normal_incoming(edge), key=functools.partial(_main_key, into=edge))


def _follows_main_roads(route, edges: dict) -> bool:
    """Whether every edge of ``route`` is entered from its main road (:func:`_main_in`)."""
    return all(
        len(_normal_incoming(edges[b])) < 2 or _main_in(edges[b]).getID() == a
        for a, b in zip(route, route[1:], strict=False)
    )


def _next_key(cur, nxt):
    """Sort key of the edges leaving ``cur``: the main road goes on along the first."""
    return (-nxt.getPriority(), -nxt.getLaneNumber(), _turn_into(cur, nxt))


def _upstream_chain(edge, seen: set) -> list[str]:
    """``edge`` and its main-road predecessors (:func:`_main_key`) back to a source,
    upstream first. ``seen`` (edge ids to avoid; updated) stops cycles and keeps chains apart."""
    chain = [edge.getID()]
    cur = edge
    while True:
        prev = [e for e in _normal_incoming(cur) if e.getID() not in seen]
        if not prev:
            return chain
        cur = min(prev, key=functools.partial(_main_key, into=cur))
        chain.insert(0, cur.getID())
        seen.add(cur.getID())


def _route_through(merge, main_in) -> list[str]:
    """The main route through ``merge`` entered from ``main_in``: its chain upstream and
    the widest, straightest successor chain downstream."""
    seen = {main_in.getID(), merge.getID()}
    route = _upstream_chain(main_in, seen) + [merge.getID()]
    cur = merge
    while True:
        nxt = [e for e in _normal_outgoing(cur) if e.getID() not in seen]
        if not nxt:
            return route
        cur = min(nxt, key=functools.partial(_next_key, cur))
        route.append(cur.getID())
        seen.add(cur.getID())


def _ramps_along(route: list[str], edges: dict) -> list[tuple[int, Any]]:  # Any: a sumolib edge
    """(index of the merge edge in ``route``, ramp edge) of every edge entering the route
    from off it, upstream first; ramps into one merge edge in :func:`_main_key` order."""
    on_route = set(route)
    found: list[tuple[int, Any]] = []
    for i in range(1, len(route)):
        merge = edges[route[i]]
        ramps = [e for e in _normal_incoming(merge) if e.getID() not in on_route]
        found += [(i, e) for e in sorted(ramps, key=functools.partial(_main_key, into=merge))]
    return found


def _ramp_onto(ramp, on_route: set, max_edges: int = 100):
    """(edges from ``ramp`` to the one entering the route, the route edge it enters),
    walking downstream along a single chain; None if it does not reach the route so."""
    path = [ramp]
    for _ in range(max_edges):
        outs = _normal_outgoing(path[-1])
        onto = [e for e in outs if e.getID() in on_route]
        if onto:
            return path, onto[0]
        if len(outs) != 1 or outs[0] in path:
            return None
        path.append(outs[0])
    return None


def _first_merge_downstream(ramp, max_edges: int = 100):
    """(edges from ``ramp`` to the one entering the merge, the merge edge): the first edge
    downstream of ``ramp`` (a single chain) that another road enters too; or None."""
    path = [ramp]
    for _ in range(max_edges):
        outs = _normal_outgoing(path[-1])
        for o in outs:
            if len(_normal_incoming(o)) >= 2:
                return path, o
        if len(outs) != 1 or outs[0] in path:
            return None
        path.append(outs[0])
    return None


def _accel_lanes(route_edges: list, i: int, ramp) -> list:
    """The acceleration lane(s) of ``ramp`` entering ``route_edges[i]``: lanes reached from
    the ramp and not from the main road, followed along the route while they go on as a
    lane of their own. A lane that reaches the route's end is a lane gain, not one."""
    merge = route_edges[i]
    main_targets = _reached_lanes(route_edges[i - 1], merge)
    lanes = []
    for start in _reached_lanes(ramp, merge):
        if start in main_targets:
            continue
        chain, lane, k = [start], start, i
        while True:
            if k + 1 >= len(route_edges):  # still a lane of its own at the route's end
                chain = []
                break
            nxt = route_edges[k + 1]
            cont = [c.getToLane() for c in lane.getOutgoing() if c.getTo() is nxt]
            if not cont:
                break  # the lane ends here (a dead end)
            others = _reached_lanes_from(route_edges[k], nxt, exclude=chain)
            if cont[0] in others:
                break  # it joins a main lane at the end of this edge
            chain.append(cont[0])
            lane, k = cont[0], k + 1
        lanes += [ln for ln in chain if ln not in lanes]
    return lanes


def _reached_lanes_from(src, dst, exclude) -> list:
    """Like :func:`_reached_lanes`, from the lanes of ``src`` not in ``exclude``."""
    return [
        c.getToLane()
        for lane in src.getLanes()
        if lane not in exclude
        for c in lane.getOutgoing()
        if c.getTo() is dst
    ]


def analyze_network(net_path, main_route=None, ramp_edge: str | None = None) -> NetworkInfo:
    """Find the merge structure of ``net_path``; raises :class:`ScenarioError` if none, or
    if ``main_route`` / ``ramp_edge`` contradict the network."""
    net_path = Path(net_path)
    net = _read_net(net_path)
    edges = {e.getID(): e for e in net.getEdges(withInternal=False)}
    if not edges:
        raise ScenarioError(f"{net_path}: the network has no edges")

    def edge(eid: str, what: str):
        if eid not in edges:
            raise ScenarioError(f"{net_path}: {what} edge {eid!r} does not exist in the network")
        return edges[eid]

    # 1. the main route: given, or detected (module docstring)
    if main_route:
        route = [str(e) for e in main_route]
        for eid in route:
            edge(eid, "main-route")
        for a, b in zip(route, route[1:], strict=False):
            if edges[b] not in edges[a].getOutgoing():
                nxt = ", ".join(e.getID() for e in _normal_outgoing(edges[a])) or "nothing"
                raise ScenarioError(
                    f"{net_path}: main-route edges {a!r} -> {b!r} are not connected "
                    f"(expected an edge that {a!r} leads to: {nxt})"
                )
        if len(set(route)) != len(route):
            raise ScenarioError(f"{net_path}: main route {' '.join(route)} visits an edge twice")
    else:
        candidates = sorted(
            (e for e in edges.values() if _allows_cars(e) and len(_normal_incoming(e)) >= 2),
            key=lambda e: e.getID(),
        )
        if not candidates:
            raise ScenarioError(
                f"{net_path}: no on-ramp found (no edge is entered from two roads); "
                "pass --ramp-edge / --main-route or a scenario.toml"
            )
        routes: dict[tuple[str, ...], None] = {}
        for m in candidates:
            r = _route_through(m, _main_in(m))
            routes.setdefault(tuple(r))
        # a route that enters one of its edges from a road that is not that edge's main
        # road (a ramp chain taken for the road) is not a main road; of the rest, the one
        # with the longest fast stretch (a motorway among town streets), then the most
        # on-ramps, then the longest
        main_roads = [r for r in routes if _follows_main_roads(r, edges)] or list(routes)
        route = list(
            max(
                main_roads,
                key=lambda r: (
                    round(
                        sum(edges[e].getLength() for e in r if _edge_speed(edges[e]) >= FAST_MPS)
                    ),
                    len(_ramps_along(list(r), edges)),
                    sum(edges[e].getLength() for e in r),
                ),
            )
        )

    # 2. the on-ramp in use: ramp_edge, else the first one downstream of the road's start
    def route_text() -> str:
        return " ".join(route)

    if ramp_edge:
        ramp = edge(ramp_edge, "ramp")
        if ramp_edge in route:
            found = ", ".join(e.getID() for _, e in _ramps_along(route, edges)) or "none found"
            raise ScenarioError(
                f"{net_path}: ramp edge {ramp_edge!r} is an edge of the main road ({route_text()}); "
                f"expected an on-ramp ({found}), or pass main_route to choose another main road"
            )
        onto = _ramp_onto(ramp, set(route))
        if onto is None and not main_route:
            # a ramp onto another road than the detected one: that road is the main road
            onto = _first_merge_downstream(ramp)
            if onto is not None:
                path, m = onto
                others = [e for e in _normal_incoming(m) if e is not path[-1]]
                route = _route_through(m, min(others, key=functools.partial(_main_key, into=m)))
        if onto is None:
            raise ScenarioError(
                f"{net_path}: ramp edge {ramp_edge!r} does not lead onto the main road "
                f"({route_text()}); expected an edge that enters one of its edges"
            )
        ramp_path, merge = onto
        ramp = ramp_path[-1]
    ramps = _ramps_along(route, edges)
    if not ramps:
        raise ScenarioError(
            f"{net_path}: no on-ramp joins the main route ({route_text()}); "
            "expected an edge that enters one of its edges from off the route"
        )
    route_edges = [edges[e] for e in route]
    accel_of = {
        (i, r.getID()): tuple(sorted(ln.getID() for ln in _accel_lanes(route_edges, i, r)))
        for i, r in ramps
    }
    kind_of = {
        (i, r.getID()): _ramp_kind(route_edges, i, r, accel_of[(i, r.getID())]) for i, r in ramps
    }
    if not ramp_edge:
        if not any(k in PLAYABLE for k in kind_of.values()) and YIELD not in kind_of.values():
            found = ", ".join(f"{r.getID()!r}" for _, r in ramps)
            raise ScenarioError(
                f"{net_path}: no on-ramp joins the main road; what enters it ({found}) are lane "
                f"feeders: roads that, like the main road, start at the network's fringe less than "
                f"{FEEDER_MAX_M:g} m before they join it (pass --ramp-edge to play one as a ramp anyway)"
            )
        if not any(k in PLAYABLE for k in kind_of.values()):
            found = ", ".join(
                f"{r.getID()!r}" for _, r in ramps if kind_of[(_, r.getID())] == YIELD
            )
            raise ScenarioError(
                f"{net_path}: every on-ramp of the main road ({found}) meets a main lane at a "
                "priority junction without an acceleration lane, where the mission vehicle stops "
                f"at the ramp's end; {_yield_advice(net_path, route_edges)}"
            )
        merge_idx, ramp = _default_ramp(ramps, kind_of)
        merge = edges[route[merge_idx]]
        ramp_path = [ramp]
    merge_idx = route.index(merge.getID())
    if merge_idx == 0:
        raise ScenarioError(
            f"{net_path}: the main route starts at the merge edge {merge.getID()!r}; "
            "no road upstream of the merge"
        )
    if kind_of.get((merge_idx, ramp.getID())) == YIELD:
        raise ScenarioError(
            f"{net_path}: ramp {ramp.getID()!r} meets the main road at a priority junction without "
            "an acceleration lane, where the mission vehicle stops at the ramp's end; "
            f"{_yield_advice(net_path, route_edges)}"
        )

    # 3. the ramp chain upstream (for the mission vehicle's route)
    seen = set(route) | {e.getID() for e in ramp_path}
    ramp_chain = _upstream_chain(ramp_path[0], seen) + [e.getID() for e in ramp_path[1:]]

    # 4. acceleration lanes of every on-ramp; the one in use decides the merge lane
    accel = accel_of[(merge_idx, ramp.getID())]
    dead_ends = frozenset(lid for lanes in accel_of.values() for lid in lanes)
    main_targets = {ln.getID() for ln in _reached_lanes(route_edges[merge_idx - 1], merge)}
    side_of = {(i, r.getID()): _ramp_side(route_edges, i, r) for i, r in ramps}
    joins_right = side_of[(merge_idx, ramp.getID())] == "right"

    # 5. the reference line: rightmost through lane of each main-route edge
    pts: list[tuple[float, float]] = []
    offsets: dict[str, float] = {}
    through = []
    platoon = []  # the lane the ramp joins: the rightmost through lane, or the leftmost
    for k, eid in enumerate(route):
        e = edges[eid]
        lanes = [ln for ln in e.getLanes() if ln.getID() not in dead_ends and ln.allows(_PASSENGER)]
        if not lanes:
            raise ScenarioError(
                f"{net_path}: main-route edge {eid!r} has no lane for cars that is not an "
                "acceleration lane"
            )
        if eid == merge.getID():
            lanes = [ln for ln in lanes if ln.getID() in main_targets] or lanes
        if k + 1 < len(route):  # a lane that goes on along the route (not an exit lane)
            lanes = [
                ln for ln in lanes if any(c.getTo() is route_edges[k + 1] for c in ln.getOutgoing())
            ]
            if not lanes:
                came = f" entered from {route[k - 1]!r}" if eid == merge.getID() else ""
                raise ScenarioError(
                    f"{net_path}: no lane of main-route edge {eid!r}{came} goes on to {route[k + 1]!r}; "
                    f"expected the main road's lanes to continue (is {route[merge_idx - 1]!r} an on-ramp? "
                    "check main_route)"
                )
        lane = lanes[0]
        through.append(lane)
        platoon.append(lanes[0] if joins_right else lanes[-1])
        for p in lane.getShape():
            if not pts or math.dist(pts[-1], p) > 1e-6:
                pts.append(p)
    frame = FrenetFrame(np.asarray(pts, float))
    for eid, lane in zip(route, through, strict=True):
        s0, _, _ = frame.project(*lane.getShape()[0])
        offsets[eid] = float(s0[0])

    # 6. lanes in the Frenet frame (internal lanes included, so junctions are drawn)
    main_edges = set(route)
    downstream = set(route[merge_idx:])
    strips = []
    lane_edge = {}
    main_down: set[str] = set()
    for e in net.getEdges(withInternal=True):
        for lane in e.getLanes():
            if not lane.allows(_PASSENGER):
                continue
            lid = lane.getID()
            lane_edge[lid] = e.getID()
            is_main = False
            if e.getFunction() != "internal":  # internal lanes are classified below
                is_main = e.getID() in main_edges and lid not in dead_ends
                if is_main and e.getID() in downstream:
                    main_down.add(lid)
            sx, sy = _resample(lane.getShape(), step_m=1.0)
            s, d, _ = frame.project(sx, sy)
            strips.append(LaneStrip(lid, s, d, float(lane.getWidth()), is_main))
    # Internal lanes between two downstream main lanes count as main-road lanes too.
    for conn_from in main_down.copy():
        lane = net.getLane(conn_from)
        for c in lane.getOutgoing():
            via = c.getViaLaneID()
            if via and c.getToLane().getID() in main_down:
                main_down.add(via)
    strips = [
        LaneStrip(st.lane_id, st.s, st.d, st.width_m, st.is_main or st.lane_id in main_down)
        for st in strips
    ]

    def merge_end(lane_ids, start_s: float) -> float:
        if not lane_ids:
            return start_s
        return max(float(frame.project(*net.getLane(lid).getShape()[-1])[0][0]) for lid in lane_ids)

    merge_s = offsets[merge.getID()]
    merge_end_s = merge_end(accel, merge_s)
    if 0.0 < merge_end_s - merge_s < MIN_MERGE_LANE_M:
        raise ScenarioError(
            f"{net_path}: the acceleration lane of ramp {ramp.getID()!r} ({', '.join(accel)}) is "
            f"{merge_end_s - merge_s:.1f} m long; expected at least {MIN_MERGE_LANE_M:.0f} m (one car, 5 m, "
            "plus its 2 m minGap) so that the mission vehicle can enter it"
        )
    default = _default_ramp(ramps, kind_of)
    on_ramps = []
    for i, r in ramps:
        ramp_lanes = accel_of[(i, r.getID())]
        m_s = offsets[route[i]]
        on_ramps.append(
            OnRamp(
                edge=r.getID(),
                merge_edge=route[i],
                lanes=len(_car_lanes(r)),
                speed_limit_mps=_edge_speed(r),
                accel_lane_m=round(merge_end(ramp_lanes, m_s) - m_s, 3),
                merge_s=round(m_s, 3),
                accel_lanes=ramp_lanes,
                default=(i, r) == default,
                kind=kind_of[(i, r.getID())],
                side=side_of[(i, r.getID())],
            )
        )

    # the mission drives on the ramp lane nearest the main road: the left one where the
    # ramp joins on the right of the main lanes (lower lane indices), else the right one
    ramp_lane_index = {}
    for eid in ramp_chain:
        idx = [ln.getIndex() for ln in _car_lanes(edges[eid])]
        ramp_lane_index[eid] = max(idx) if joins_right else min(idx)

    # SUMO's driving distances (lane lengths, junctions' internal lanes included), which
    # every departure position and time is computed from (symco_sumo.sim.traffic)
    platoon_lanes = _lane_path(route_edges, merge_idx, platoon, joins_right)
    main_start_m = _distances(net, [(eid, platoon_lanes[eid]) for eid in route])
    ramp_lanes_used = [(eid, edges[eid].getLane(ramp_lane_index[eid])) for eid in ramp_chain] + [
        (merge.getID(), platoon_lanes[merge.getID()])
    ]
    ramp_start_m = _distances(net, ramp_lanes_used)
    ahead = _speeds_ahead(net, [(eid, platoon_lanes[eid]) for eid in route])
    ahead |= _speeds_ahead(net, ramp_lanes_used)
    accel_len = 0.0
    for eid in route[merge_idx:]:
        on_edge = [net.getLane(lid).getLength() for lid in accel if lane_edge.get(lid) == eid]
        accel_len += max(on_edge, default=0.0)

    s_all = np.concatenate([st.s for st in strips])
    road = RoadGeometry(
        lanes=tuple(strips),
        s_min=float(s_all.min()),
        s_max=float(s_all.max()),
        merge_s=merge_s,
        merge_end_s=merge_end_s,
        main_lane_width_m=float(through[0].getWidth()),
    )
    info = NetworkInfo(
        net_path=net_path,
        main_route=tuple(route),
        ramp_route=tuple(ramp_chain),
        merge_edge=merge.getID(),
        accel_lanes=accel,
        main_lanes_downstream=frozenset(main_down),
        lane_edge=lane_edge,
        frame=frame,
        road=road,
        main_lane_count=len(
            [ln for ln in edges[route[merge_idx - 1]].getLanes() if ln.allows(_PASSENGER)]
        ),
        on_ramps=tuple(on_ramps),
        lane_speeds_mps={
            eid: tuple(ln.getSpeed() for ln in edges[eid].getLanes())
            for eid in (*route, *ramp_chain)
        },
        ramp_lane_index=ramp_lane_index,
        dead_end_lanes=dead_ends,
        platoon_lane_index={eid: lane.getIndex() for eid, lane in platoon_lanes.items()},
        ramp_side="right" if joins_right else "left",
        ramp_kind=kind_of.get((merge_idx, ramp.getID()), ACCEL),
        lefthand=lefthand_network(net_path),
        main_start_m=main_start_m,
        ramp_start_m=ramp_start_m,
        merge_lane_length_m=accel_len,
        ahead_speed_mps=ahead,
        lane_length_m={eid: lane.getLength() for eid, lane in platoon_lanes.items()}
        | {eid: lane.getLength() for eid, lane in ramp_lanes_used[:-1]},
    )
    return info


def _lane_path(route_edges: list, merge_idx: int, fallback: list, joins_right: bool) -> dict:
    """edge id -> the lane the platoon drives on: one lane path along the main route, so
    that vehicles that never change lanes (the AVs) can drive it through. It starts at the
    merge edge's main lane beside the ramp (``fallback[merge_idx]``) and follows the
    connections upstream and downstream, at each edge taking the connected lane nearest
    the ramp's side; ``fallback`` (each edge's through lane on that side) where none connects."""
    near = min if joins_right else max
    path = {merge_idx: fallback[merge_idx]}
    for k in range(merge_idx - 1, -1, -1):  # upstream: lanes that lead to the next one
        nxt = path[k + 1]
        feeding = [
            ln
            for ln in route_edges[k].getLanes()
            if ln.allows(_PASSENGER) and any(c.getToLane() is nxt for c in ln.getOutgoing())
        ]
        path[k] = near(feeding, key=lambda ln: ln.getIndex()) if feeding else fallback[k]
    for k in range(merge_idx + 1, len(route_edges)):  # downstream: where the lane leads
        reached = [
            c.getToLane()
            for c in path[k - 1].getOutgoing()
            if c.getTo() is route_edges[k] and c.getToLane().allows(_PASSENGER)
        ]
        path[k] = near(reached, key=lambda ln: ln.getIndex()) if reached else fallback[k]
    return {route_edges[k].getID(): path[k] for k in range(len(route_edges))}


def lefthand_network(path: Path) -> bool:
    """Whether the network drives on the left (the ``lefthand`` attribute of ``<net>``;
    sumolib does not read it)."""
    import gzip
    import re

    opener = gzip.open if path.name.endswith(".gz") else open
    with opener(path, "rb") as f:
        head = f.read(65536).decode("utf-8", "replace")
    tag = re.search(r"<net\b[^>]*>", head)
    return bool(tag and re.search(r'lefthand="(?:true|1)"', tag.group()))


def _distances(net, lanes: list) -> dict[str, float]:
    """[m] SUMO's driving distance from the start of the first edge to the start of each
    edge of a chain ``[(edge id, the lane driven on it), ...]``: lane lengths plus the
    internal lanes that cross each junction (the shortest connection between the two edges;
    the lane's ``length`` attribute, which SUMO drives by, not its drawn shape)."""
    out, at = {}, 0.0
    for k, (eid, lane) in enumerate(lanes):
        out[eid] = at
        if k + 1 < len(lanes):
            at += lane.getLength() + _junction_length(
                net, lane.getEdge(), lanes[k + 1][1].getEdge()
            )
    return out


def _speeds_ahead(net, lanes: list) -> dict[str, float]:
    """edge id -> the lowest speed limit [m/s] a vehicle meets from the end of its lane
    into the next one of the chain ``[(edge id, lane), ...]``: the internal lanes crossing
    the junction and the next lane itself (inf for the last)."""
    out = {}
    for k, (eid, lane) in enumerate(lanes):
        if k + 1 == len(lanes):
            out[eid] = math.inf
            continue
        nxt = lanes[k + 1][1]
        speeds = [nxt.getSpeed()]
        for c in lane.getOutgoing():
            if c.getToLane() is not nxt:
                continue
            via, seen = c.getViaLaneID(), set()
            while via and via not in seen:
                seen.add(via)
                internal = net.getLane(via)
                speeds.append(internal.getSpeed())
                via = next(
                    (o.getViaLaneID() for o in internal.getOutgoing() if o.getToLane() is nxt), ""
                )
        out[eid] = min(speeds)
    return out


def _junction_length(net, src, dst) -> float:
    """[m] length of the internal lanes a vehicle drives from ``src`` to ``dst`` (the
    shortest connection; 0 in a network built without internal links)."""
    best = math.inf
    for lane in src.getLanes():
        for c in lane.getOutgoing():
            if c.getTo() is not dst:
                continue
            total, via, seen = 0.0, c.getViaLaneID(), set()
            while via and via not in seen:
                seen.add(via)
                internal = net.getLane(via)
                total += internal.getLength()
                via = next(
                    (o.getViaLaneID() for o in internal.getOutgoing() if o.getTo() is dst), ""
                )
            best = min(best, total)
    return 0.0 if best == math.inf else best


def _ramp_side(route_edges: list, i: int, ramp) -> str:
    """Which side of the main road ``ramp`` joins at ``route_edges[i]``, in lane indices:
    "left" where the lanes it reaches lie above the main road's own (higher indices: the
    left in right-hand traffic), else "right". A ramp that shares a main lane (a zipper or
    a yield junction) joins the side of the lowest lane it meets."""
    merge = route_edges[i]
    ramp_idx = [ln.getIndex() for ln in _reached_lanes(ramp, merge)]
    main_idx = [ln.getIndex() for ln in _reached_lanes(route_edges[i - 1], merge)]
    if not ramp_idx or not main_idx or min(ramp_idx) <= min(main_idx):
        return "right"
    return "left" if min(ramp_idx) > max(main_idx) or max(ramp_idx) >= max(main_idx) else "right"


def _starts_at_fringe(edge, within_m: float) -> bool:
    """Whether ``edge`` and its single chain upstream start at the network's fringe (an
    edge nothing enters) within ``within_m`` of driving."""
    total, cur, seen = 0.0, edge, set()
    while True:
        total += cur.getLength()
        if total >= within_m:
            return False
        seen.add(cur.getID())
        prev = [e for e in _normal_incoming(cur) if e.getID() not in seen]
        if not prev:
            return True
        if len(prev) > 1:
            return False
        cur = prev[0]


def _ramp_kind(route_edges: list, i: int, ramp, accel: tuple) -> str:
    """How ``ramp`` joins ``route_edges[i]`` (:data:`RAMP_KINDS`)."""
    merge = route_edges[i]
    if accel:
        return ACCEL
    upstream = sum(e.getLength() for e in route_edges[:i])
    if upstream < FEEDER_MAX_M and _starts_at_fringe(ramp, FEEDER_MAX_M):
        return FEEDER  # it and the main road both start at the fringe, just before the merge
    reached = _reached_lanes(ramp, merge)
    main = _reached_lanes(route_edges[i - 1], merge)
    if reached and not any(ln in main for ln in reached):
        return GAIN
    return ZIPPER if merge.getFromNode().getType() == "zipper" else YIELD


def _resample(shape, step_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every ``step_m`` along a polyline, ends included."""
    p = np.asarray(shape, float)
    seg = np.hypot(*np.diff(p, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    n = max(2, int(math.ceil(cum[-1] / step_m)) + 1)
    t = np.linspace(0.0, cum[-1], n)
    return np.interp(t, cum, p[:, 0]), np.interp(t, cum, p[:, 1])


def load_scenario_file(path) -> dict:
    """Read a scenario TOML: ``net`` (relative to the file), ``main_route``, ``ramp_edge``,
    ``routes`` (background demand) and ``description``. Unknown keys are errors."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{path}: scenario file not found") from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ScenarioError(f"{path}: not a readable TOML file ({exc})") from None
    allowed = {"net", "main_route", "ramp_edge", "routes", "description"}
    unknown = set(data) - allowed
    if unknown:
        raise ScenarioError(
            f"{path}: unknown keys {sorted(unknown)}; expected some of {sorted(allowed)}"
        )
    if "net" not in data:
        raise ScenarioError(f"{path}: missing key 'net' (path of the .net.xml)")
    out = dict(data)
    out["net"] = (path.parent / data["net"]).resolve()
    if "routes" in out:
        out["routes"] = (path.parent / data["routes"]).resolve()
    if "main_route" in out and not (
        isinstance(out["main_route"], list) and all(isinstance(e, str) for e in out["main_route"])
    ):
        raise ScenarioError(
            f"{path}: 'main_route' must be a list of edge ids, got {out['main_route']!r}"
        )
    return out
