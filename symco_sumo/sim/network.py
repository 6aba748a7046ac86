"""Read a merge network with sumolib: main road, on-ramp, merge point, Frenet frame.

Any ``.net.xml`` with an on-ramp joining a main road is a scenario. The analysis finds,
without code changes:

- the *merge edge*: the first edge entered from two (or more) upstream edges; the
  upstream edge with the most lanes (ties: the straightest continuation) is the main
  road, the others are ramps;
- the main route: the main edge's chain upstream and the widest successor chain
  downstream of the merge edge;
- the acceleration lane(s): lanes of the merge edge reached from the ramp that do not
  continue downstream; where the ramp lane continues (a lane gain), the merge is a
  zipper and ``merge_end_s == merge_s``;
- the Frenet reference line: the rightmost through lane of the main route, lane shapes
  concatenated (sumolib geometry).

``main_route`` (edge ids) and ``ramp_edge`` override the automatic choice; they may come
from a ``scenario.toml`` beside the network (see :func:`load_scenario_file`).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from symco_sumo.errors import ScenarioError
from symco_sumo.snapshot import LaneStrip, RoadGeometry

_PASSENGER = "passenger"


@dataclass(frozen=True)
class FrenetFrame:
    """Projection of world points onto the main road's reference polyline."""

    points: np.ndarray  # (P, 2) polyline vertices [m]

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
    main_start_offsets_m: dict  # main-route edge id -> distance of its start along the route
    through_lane_index: dict  # main-route edge id -> index of its rightmost through lane

    @property
    def merge_s(self) -> float:
        return self.road.merge_s

    @property
    def merge_end_s(self) -> float:
        return self.road.merge_end_s

    def route_length(self, edges) -> float:
        return sum(self._edge_len[e] for e in edges)

    def summary(self) -> dict:
        return {
            "net": str(self.net_path),
            "main_route": " ".join(self.main_route),
            "ramp": " ".join(self.ramp_route),
            "main_lanes": self.main_lane_count,
            "length_m": round(self.frame.length, 1),
            "merge_point_m": round(self.merge_s, 1),
            "merge_lane_m": round(self.merge_end_s - self.merge_s, 1),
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
        raise ScenarioError(f"{path}: not a readable SUMO network ({type(exc).__name__}: {exc})") from None


def _allows_cars(edge) -> bool:
    return any(lane.allows(_PASSENGER) for lane in edge.getLanes())


def _heading(shape, at_end: bool) -> float:
    (x0, y0), (x1, y1) = (shape[-2], shape[-1]) if at_end else (shape[0], shape[1])
    return math.atan2(y1 - y0, x1 - x0)


def _turn(a: float, b: float) -> float:
    return abs((b - a + math.pi) % (2 * math.pi) - math.pi)


def _rank_main(edge, into):
    """Sort key: the main road is the widest, then the straightest, incoming edge."""
    return (-edge.getLaneNumber(), _turn(_heading(edge.getShape(), True), _heading(into.getShape(), False)))


def _normal_incoming(edge):
    return [e for e in edge.getIncoming() if e.getFunction() != "internal" and _allows_cars(e)]


def _normal_outgoing(edge):
    return [e for e in edge.getOutgoing() if e.getFunction() != "internal" and _allows_cars(e)]


def _upstream_chain(edge, seen: set) -> list[str]:
    """``edge`` and its widest, straightest predecessors back to a source, upstream first.
    ``seen`` (edge ids to avoid; updated) stops cycles and keeps chains apart."""
    chain = [edge.getID()]
    cur = edge
    while True:
        prev = [e for e in _normal_incoming(cur) if e.getID() not in seen]
        if not prev:
            return chain
        cur = sorted(prev, key=lambda e: _rank_main(e, cur))[0]
        chain.insert(0, cur.getID())
        seen.add(cur.getID())


def analyze_network(net_path, main_route=None, ramp_edge: str | None = None) -> NetworkInfo:
    """Find the merge structure of ``net_path``; raises :class:`ScenarioError` if none."""
    net_path = Path(net_path)
    net = _read_net(net_path)
    edges = {e.getID(): e for e in net.getEdges(withInternal=False)}
    if not edges:
        raise ScenarioError(f"{net_path}: the network has no edges")

    def edge(eid: str, what: str):
        if eid not in edges:
            raise ScenarioError(f"{net_path}: {what} edge {eid!r} does not exist in the network")
        return edges[eid]

    # 1. the merge edge and its ramp
    if main_route:
        main_route = [str(e) for e in main_route]
        for eid in main_route:
            edge(eid, "main-route")
        for a, b in zip(main_route, main_route[1:], strict=False):
            if edges[b] not in edges[a].getOutgoing():
                raise ScenarioError(f"{net_path}: main-route edges {a!r} -> {b!r} are not connected")
    if ramp_edge:
        ramp = edge(ramp_edge, "ramp")
        outs = _normal_outgoing(ramp)
        if main_route:
            outs = [e for e in outs if e.getID() in main_route]
        if not outs:
            raise ScenarioError(f"{net_path}: ramp edge {ramp_edge!r} does not lead onto the main road")
        merge = outs[0]
    else:
        candidates = [e for e in edges.values() if len(_normal_incoming(e)) >= 2 and _allows_cars(e)]
        if main_route:
            candidates = [e for e in candidates if e.getID() in main_route[1:]]
        if not candidates:
            raise ScenarioError(
                f"{net_path}: no on-ramp found (no edge is entered from two roads); "
                "pass --ramp-edge / --main-route or a scenario.toml"
            )
        # Prefer the most upstream merge along the route if several exist.
        if main_route:
            candidates.sort(key=lambda e: main_route.index(e.getID()))
        else:
            candidates.sort(key=lambda e: e.getID())
        merge = candidates[0]
        incoming = sorted(_normal_incoming(merge), key=lambda e: _rank_main(e, merge))
        if main_route:
            i = main_route.index(merge.getID())
            ramps = [e for e in incoming if e.getID() != main_route[i - 1]]
        else:
            ramps = incoming[1:]
        ramp = ramps[0]

    # 2. the main route
    if main_route:
        if merge.getID() not in main_route:
            raise ScenarioError(f"{net_path}: merge edge {merge.getID()!r} is not on the main route")
        route = list(main_route)
    else:
        main_in = [e for e in sorted(_normal_incoming(merge), key=lambda e: _rank_main(e, merge)) if e is not ramp][0]
        seen = {main_in.getID(), merge.getID()}
        route = _upstream_chain(main_in, seen) + [merge.getID()]
        cur = merge
        while True:
            nxt = [e for e in _normal_outgoing(cur) if e.getID() not in seen]
            if not nxt:
                break
            cur = sorted(nxt, key=lambda e: (-e.getLaneNumber(), _turn(_heading(cur.getShape(), True), _heading(e.getShape(), False))))[0]
            route.append(cur.getID())
            seen.add(cur.getID())
    merge_idx = route.index(merge.getID())
    if merge_idx == 0:
        raise ScenarioError(f"{net_path}: the main route starts at the merge edge; no road upstream of the merge")

    # 3. the ramp chain upstream (for the mission vehicle's route)
    ramp_chain = _upstream_chain(ramp, set(route) | {ramp.getID()})

    # 4. which lanes of the merge edge are the acceleration lane / main lanes
    nxt_edge = edges[route[merge_idx + 1]] if merge_idx + 1 < len(route) else None
    ramp_targets = {c.getToLane().getID() for lane in ramp.getLanes() for c in lane.getOutgoing()
                    if c.getTo() is merge}
    main_targets = {c.getToLane().getID() for lane in edges[route[merge_idx - 1]].getLanes()
                    for c in lane.getOutgoing() if c.getTo() is merge}

    def continues(lane) -> bool:
        return nxt_edge is None or any(c.getTo() is nxt_edge for c in lane.getOutgoing())

    accel = tuple(sorted(lid for lid in ramp_targets - main_targets
                         if not continues(net.getLane(lid))))

    # 5. the reference line: rightmost through lane of each main-route edge
    pts: list[tuple[float, float]] = []
    offsets: dict[str, float] = {}
    edge_len = {}
    through = []
    for eid in route:
        e = edges[eid]
        edge_len[eid] = e.getLength()
        lanes = [ln for ln in e.getLanes() if ln.getID() not in accel and ln.allows(_PASSENGER)]
        if eid == merge.getID():
            lanes = [ln for ln in lanes if ln.getID() in main_targets] or lanes
        lane = lanes[0]
        through.append(lane)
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
                is_main = e.getID() in main_edges and lid not in accel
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
    strips = [LaneStrip(st.lane_id, st.s, st.d, st.width_m, st.is_main or st.lane_id in main_down)
              for st in strips]

    merge_s = offsets[merge.getID()]
    if accel:
        ends = []
        for lid in accel:
            ln = net.getLane(lid)
            s_end, _, _ = frame.project(*ln.getShape()[-1])
            ends.append(float(s_end[0]))
        merge_end_s = max(ends)
    else:
        merge_end_s = merge_s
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
        main_lane_count=len([ln for ln in edges[route[merge_idx - 1]].getLanes() if ln.allows(_PASSENGER)]),
        main_start_offsets_m=offsets,
        through_lane_index={eid: lane.getIndex() for eid, lane in zip(route, through, strict=True)},
    )
    object.__setattr__(info, "_edge_len", edge_len | {e: edges[e].getLength() for e in ramp_chain})
    return info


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
        raise ScenarioError(f"{path}: unknown keys {sorted(unknown)}; expected some of {sorted(allowed)}")
    if "net" not in data:
        raise ScenarioError(f"{path}: missing key 'net' (path of the .net.xml)")
    out = dict(data)
    out["net"] = (path.parent / data["net"]).resolve()
    if "routes" in out:
        out["routes"] = (path.parent / data["routes"]).resolve()
    if "main_route" in out and not (isinstance(out["main_route"], list) and all(isinstance(e, str) for e in out["main_route"])):
        raise ScenarioError(f"{path}: 'main_route' must be a list of edge ids, got {out['main_route']!r}")
    return out
