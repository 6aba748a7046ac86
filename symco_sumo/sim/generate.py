"""Generated merge networks: one seed, one on-ramp junction, built with SUMO's netconvert.

A :class:`MergeSpec` describes a highway with one on-ramp whose acceleration lane ends
(the shape of the shipped networks, ``scripts/build_networks.py``): lane counts, the
acceleration lane's length, the ramp's angle, length and curve, the main road's curve,
speed limits, lane width, the road before and after the merge, and the style of its
edge ids. :meth:`MergeSpec.sample` draws every parameter from its range
(:data:`RANGES`) with ``numpy.random.default_rng(seed)``; :func:`write_network` writes
the plain XML sources (``.nod/.edg/.con.xml``) and converts them with netconvert; the
same seed gives a byte-identical ``.net.xml``. :func:`qualify` runs the scenario report's
probes on a network and says whether its merge needs cooperation (the paper's premise).

Geometry. Every distance along the road is measured on the *reference line*, the centre
of the rightmost main lane — the line :mod:`symco_sumo.sim.network` measures along — so
``before_m``, ``accel_lane_m`` and ``after_m`` are what the analysis finds. The road is
straight or one circular arc (``main_radius_m``, ``main_turn``); its left border, the
geometry of every main-road edge (``spreadType="right"``), lies ``(main_lanes - 0.5) *
lane_width_m`` left of the reference line. The ramp comes from the right: walking up it
from the merge point, its angle to the road turns smoothly (a half-cosine) from 1°
(:data:`RAMP_END_ANGLE_DEG`) to ``ramp_angle_deg`` over ``ramp_curve_m``, then stays
there for the rest of ``ramp_length_m``. It is laid out in the road's own frame (angles
relative to the road at the same distance along it), so on a curve it bends with the
road and never crosses it.

Example:
    >>> spec = MergeSpec.sample(3)
    >>> spec == MergeSpec.sample(3)
    True
    >>> net = write_network(spec, "runs/generated", "gen_3")  # doctest: +SKIP
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from symco_sumo.errors import ConfigError, ScenarioError, SymcoError
from symco_sumo.files import shown_path

ID_STYLES = ("plain", "osm")
TURNS = ("left", "right")

#: [m] how far netconvert's junctions cut into the merge edge, measured with netconvert
#: 1.28 (the same for lane widths 3-4 m and 1-3 main lanes): the junction where the ramp
#: joins ends this far past its node (1.5 m for one ramp lane, 4 m for two), the one where
#: the acceleration lane ends begins 4 m before its node. The nodes are placed so that
#: the analysis finds the merge point at ``before_m`` and the acceleration lane
#: ``accel_lane_m`` long (merge_paper's 115.5 m edge for its 110 m lane is the 1-lane case).
START_JUNCTION_M = {1: 1.5, 2: 4.0}
END_JUNCTION_M = 4.0
#: [deg] the ramp's angle to the road where it joins. Not 0: a ramp exactly tangent to the
#: road is a tie in netconvert's ordering of the junction's incoming edges; broken the
#: wrong way, the ramp counts as coming from the left, its links cross the main lanes' and
#: must yield to them, and the mission vehicle waits at the ramp's end for a gap in the
#: platoon that never comes (9 of seeds 0-23 with two ramp lanes, before this was 1°;
#: 0.5° already cleared all of them).
RAMP_END_ANGLE_DEG = 1.0

#: [m] shortest road before the merge point the generator draws: merge_paper's 220 m (the
#: platoon no longer needs it: vehicles placed before a road's start enter there later,
#: symco_sumo.sim.traffic; kept so that every generator seed draws the road it drew)
MIN_BEFORE_M = 220

#: Range of every parameter, (low, high) inclusive, in the unit of the field's name.
#: ``before_m`` stops at 300 m: the mission vehicle meets its platoon slot (slot 4, 129 m
#: along the road at t = 0) at the merge point, (before_m - 129 m) / 25 m/s after the start
#: — 3.6 s on merge_paper, 6.8 s at 300 m — and an episode lasts 18 s. ``ramp_length_m``
#: starts at 180 m: the mission vehicle starts up to (300 - 129) m before the merge point.
RANGES: dict[str, tuple[float, float]] = {
    "main_lanes": (1, 3),
    "ramp_lanes": (1, 2),
    "accel_lane_m": (60.0, 250.0),
    "ramp_angle_deg": (2.0, 20.0),
    "ramp_curve_m": (40.0, 180.0),
    "ramp_length_m": (180.0, 400.0),
    "main_radius_m": (600.0, 5000.0),
    "main_speed_kmh": (80.0, 130.0),
    "ramp_speed_kmh": (50.0, 100.0),
    "lane_width_m": (3.0, 4.0),
    "before_m": (float(MIN_BEFORE_M), 300.0),
    "after_m": (300.0, 1100.0),
    "id_number": (1, 99999),
}
#: share of sampled networks whose main road is straight (the others curve)
STRAIGHT_SHARE = 1.0 / 3.0

_NETCONVERT_OPTIONS = (  # scripts/build_networks.py
    "--no-turnarounds",
    "true",
    "--offset.disable-normalization",
    "true",
    "--no-internal-links",
    "false",  # keep the acceleration lane's end a dead end, junctions drawn
    "--junctions.corner-detail",
    "0",
    "--output.street-names",
    "false",
    "--no-warnings",
    "true",
)


class NetworkBuildError(SymcoError):
    """netconvert could not build a generated network (its stderr tail is in the message)."""


@dataclass(frozen=True)
class MergeSpec:
    """One on-ramp junction; every field is drawn by :meth:`sample` from :data:`RANGES`.

    The defaults are merge_paper's layout (1 main lane, 110 m acceleration lane, 220 m
    before the merge) at this generator's speed limits.
    """

    main_lanes: int = 1  # lanes of the main road before and after the merge
    ramp_lanes: int = 1  # lanes of the ramp; all of them end in the one acceleration lane
    accel_lane_m: float = 110.0  # [m] drivable acceleration lane, along the reference line
    ramp_angle_deg: float = 5.0  # [deg] angle of the ramp's straight part to the main road
    ramp_curve_m: float = 120.0  # [m] curved part of the ramp, ending (almost) tangent to the road
    ramp_length_m: float = 220.0  # [m] the whole ramp, curve included
    main_radius_m: float | None = None  # [m] radius of the main road's arc; None: straight
    main_turn: str = "left"  # "left" | "right": which way the arc turns (ignored when straight)
    main_speed_kmh: float = 130.0  # [km/h] speed limit of the main road
    ramp_speed_kmh: float = 80.0  # [km/h] speed limit of the ramp (<= main_speed_kmh)
    lane_width_m: float = 4.0  # [m] every lane
    before_m: float = 220.0  # [m] main road from its start to the merge point
    after_m: float = 1100.0  # [m] main road after the acceleration lane's end node
    id_style: str = (
        "plain"  # "plain" (main_in, ramp, ...) | "osm" (A12_north.2, -4711#0, ramp:exit-9, ...)
    )
    id_number: int = 4711  # the number the "osm" ids are built from (ignored by "plain")

    def __post_init__(self):
        for name in ("main_lanes", "ramp_lanes", "id_number"):
            _in_range(name, getattr(self, name), integer=True)
        for name in (
            "accel_lane_m",
            "ramp_angle_deg",
            "ramp_curve_m",
            "ramp_length_m",
            "main_speed_kmh",
            "ramp_speed_kmh",
            "lane_width_m",
            "before_m",
            "after_m",
        ):
            _in_range(name, getattr(self, name))
        if self.main_radius_m is not None:
            _in_range("main_radius_m", self.main_radius_m)
        if self.main_turn not in TURNS:
            raise ConfigError(
                f"MergeSpec.main_turn: expected one of {', '.join(TURNS)}, got {self.main_turn!r}"
            )
        if self.id_style not in ID_STYLES:
            raise ConfigError(
                f"MergeSpec.id_style: expected one of {', '.join(ID_STYLES)}, got {self.id_style!r}"
            )
        if self.ramp_curve_m > self.ramp_length_m:
            raise ConfigError(
                f"MergeSpec.ramp_curve_m: expected <= ramp_length_m ({self.ramp_length_m:g} m), "
                f"got {self.ramp_curve_m:g}"
            )
        if self.ramp_speed_kmh > self.main_speed_kmh:
            raise ConfigError(
                f"MergeSpec.ramp_speed_kmh: expected <= main_speed_kmh ({self.main_speed_kmh:g} km/h), "
                f"got {self.ramp_speed_kmh:g}"
            )
        # plain numbers in spec.json and the CSV (numpy scalars from sample() included)
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
                value, bool
            ):
                cast = int if f.name in ("main_lanes", "ramp_lanes", "id_number") else float
                object.__setattr__(self, f.name, cast(value))

    @classmethod
    def sample(cls, seed: int) -> MergeSpec:
        """Draw every parameter from :data:`RANGES` with ``numpy.random.default_rng(seed)``.

        Every parameter is drawn in a fixed order and always drawn (a straight road still
        draws its radius and turn), so each keeps its place in the random stream. Lengths
        are rounded to 0.1 m, the angle to 0.1°, the width to 1 cm; speed limits are
        multiples of 10 km/h, the ramp's no higher than the main road's.
        """
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ConfigError(f"MergeSpec.sample: seed expected an integer >= 0, got {seed!r}")
        rng = np.random.default_rng(int(seed))
        r = RANGES

        def uniform(name: str, digits: int, high: float | None = None) -> float:
            lo, hi = r[name]
            return round(float(rng.uniform(lo, hi if high is None else high)), digits)

        def integer(name: str) -> int:
            lo, hi = r[name]
            return int(rng.integers(int(lo), int(hi) + 1))  # the integer ranges hold whole numbers

        main_lanes = integer("main_lanes")
        ramp_lanes = integer("ramp_lanes")
        accel = uniform("accel_lane_m", 1)
        angle = uniform("ramp_angle_deg", 1)
        ramp_len = uniform("ramp_length_m", 1)
        curve = uniform("ramp_curve_m", 1, high=min(r["ramp_curve_m"][1], ramp_len))
        straight = bool(rng.random() < STRAIGHT_SHARE)
        radius = round(float(rng.uniform(*r["main_radius_m"])), -1)
        turn = TURNS[int(rng.integers(0, 2))]
        main_lo, main_hi = (int(v // 10) for v in r["main_speed_kmh"])
        main_kmh = 10.0 * int(rng.integers(main_lo, main_hi + 1))
        ramp_lo, ramp_hi = (
            int(r["ramp_speed_kmh"][0] // 10),
            int(min(r["ramp_speed_kmh"][1], main_kmh) // 10),
        )
        ramp_kmh = 10.0 * int(rng.integers(ramp_lo, ramp_hi + 1))
        width = uniform("lane_width_m", 2)
        before = uniform("before_m", 1)
        after = uniform("after_m", 1)
        style = ID_STYLES[int(rng.integers(0, len(ID_STYLES)))]
        number = integer("id_number")
        return cls(
            main_lanes=main_lanes,
            ramp_lanes=ramp_lanes,
            accel_lane_m=accel,
            ramp_angle_deg=angle,
            ramp_curve_m=curve,
            ramp_length_m=ramp_len,
            main_radius_m=None if straight else radius,
            main_turn=turn,
            main_speed_kmh=main_kmh,
            ramp_speed_kmh=ramp_kmh,
            lane_width_m=width,
            before_m=before,
            after_m=after,
            id_style=style,
            id_number=number,
        )

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> MergeSpec:
        """Inverse of :meth:`to_dict`; unknown keys are errors."""
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ConfigError(
                f"MergeSpec: unknown fields {unknown}; expected some of {sorted(known)}"
            )
        return cls(**data)

    def summary(self) -> str:
        """One line: lanes, speeds, lengths, curves, ids."""
        road = (
            "straight"
            if self.main_radius_m is None
            else f"{self.main_turn} R {self.main_radius_m:.0f} m"
        )
        return (
            f"main {self.main_lanes} lane(s) {self.main_speed_kmh:.0f} km/h {road}, "
            f"ramp {self.ramp_lanes} lane(s) {self.ramp_speed_kmh:.0f} km/h {self.ramp_length_m:.0f} m "
            f"({self.ramp_angle_deg:.1f} deg, curve {self.ramp_curve_m:.0f} m), "
            f"accel {self.accel_lane_m:.0f} m, before {self.before_m:.0f} m, after {self.after_m:.0f} m, "
            f"width {self.lane_width_m:.2f} m, ids {self.id_style}"
        )

    @property
    def main_speed_mps(self) -> float:
        """[m/s] the main road's limit as written to the network (2 decimals)."""
        return round(self.main_speed_kmh / 3.6, 2)

    @property
    def ramp_speed_mps(self) -> float:
        """[m/s] the ramp's limit as written to the network (2 decimals)."""
        return round(self.ramp_speed_kmh / 3.6, 2)


def _in_range(name: str, value, integer: bool = False) -> None:
    lo, hi = RANGES[name]
    unit = {"m": " m", "deg": " deg", "kmh": " km/h"}.get(name.rsplit("_", 1)[-1], "")
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ConfigError(
            f"MergeSpec.{name}: expected a number in [{lo:g}, {hi:g}]{unit}, got {value!r}"
        )
    if not math.isfinite(value):
        raise ConfigError(
            f"MergeSpec.{name}: expected a finite number in [{lo:g}, {hi:g}]{unit}, got {value}"
        )
    if integer and int(value) != value:
        raise ConfigError(f"MergeSpec.{name}: expected an integer in [{lo:g}, {hi:g}], got {value}")
    if not lo <= value <= hi:
        raise ConfigError(
            f"MergeSpec.{name}: expected {'an integer' if integer else 'a value'} in "
            f"[{lo:g}, {hi:g}]{unit}, got {value:g}"
        )


# ---------------------------------------------------------------------- geometry
class _Road:
    """The reference line (centre of the rightmost main lane) and its frame.

    A point ``(s, v)`` is ``v`` metres left of the reference line at distance ``s`` along
    it (``v < 0``: right, the ramp's side).
    """

    def __init__(self, spec: MergeSpec):
        self.k = (
            0.0
            if spec.main_radius_m is None
            else (1.0 if spec.main_turn == "left" else -1.0) / spec.main_radius_m
        )

    def point(self, s: float, v: float = 0.0) -> tuple[float, float]:
        k = self.k
        h = k * s
        if k == 0.0:
            x, y = s, 0.0
        else:
            x, y = math.sin(h) / k, (1.0 - math.cos(h)) / k
        return round(x - v * math.sin(h), 3), round(y + v * math.cos(h), 3)

    def scale(self, v: float) -> float:
        """Length of 1 m of reference line at offset ``v`` (a lane on a curve's outside is longer)."""
        return 1.0 - self.k * v


def _ramp_points(
    spec: MergeSpec, road: _Road, s_merge: float, v_end: float
) -> list[tuple[float, float]]:
    """The ramp's centre line, upstream first, ending at ``(s_merge, v_end)`` (road frame).

    Walking up the ramp from its end, each step of ``dl`` metres (its own length) moves
    ``dl * cos(a) / scale(v)`` back along the road and ``dl * sin(a)`` away from it, ``a``
    its angle to the road: a half-cosine from :data:`RAMP_END_ANGLE_DEG` to
    ``ramp_angle_deg`` over ``ramp_curve_m``, then constant.
    """
    theta = math.radians(spec.ramp_angle_deg)
    curve, total = spec.ramp_curve_m, spec.ramp_length_m
    marks = [min(t, curve) for t in np.arange(0.0, curve, 2.0)] + [curve]  # 2 m steps on the curve
    marks += [t for t in np.arange(curve + 10.0, total, 10.0)] + [
        total
    ]  # 10 m on the straight part
    marks = sorted(set(round(float(t), 6) for t in marks))
    end = math.radians(RAMP_END_ANGLE_DEG)

    def angle(t: float) -> float:
        return end + (theta - end) * (1.0 - math.cos(math.pi * min(t, curve) / curve)) / 2.0

    s, v = s_merge, v_end
    pts = [(s, v)]
    for t0, t1 in zip(marks, marks[1:], strict=False):
        n = max(
            1, int(math.ceil((t1 - t0) / 0.5))
        )  # integrate in <= 0.5 m substeps (midpoint rule)
        dl = (t1 - t0) / n
        for i in range(n):
            a = angle(t0 + (i + 0.5) * dl)
            v_mid = v - 0.5 * dl * math.sin(a)
            s -= dl * math.cos(a) / road.scale(v_mid)
            v -= dl * math.sin(a)
        if road.scale(v) <= 0.1:
            raise ConfigError(
                f"MergeSpec: the ramp ({total:g} m at {spec.ramp_angle_deg:g} deg) reaches the "
                f"centre of the main road's {spec.main_radius_m:g} m curve; expected a larger "
                "main_radius_m, a shorter ramp_length_m or a smaller ramp_angle_deg"
            )
        pts.append((s, v))
    pts.reverse()
    return [road.point(s, v) for s, v in pts]


def _ids(spec: MergeSpec) -> dict:
    """Edge and node ids: ours (``plain``) or an OSM import's (``osm``, as merge_curve's)."""
    if spec.id_style == "plain":
        return {
            "edges": {
                "in": ["main_in"],
                "merge": ["main_merge"],
                "out": "main_out",
                "ramp": "ramp",
            },
            "nodes": {
                "start": "start",
                "in_mid": None,
                "merge": "merge",
                "merge_mid": None,
                "merge_end": "merge_end",
                "end": "end",
                "ramp": "ramp_start",
            },
        }
    k = spec.id_number
    road = f"A{k % 97 + 1}_{('north', 'south', 'east', 'west')[k % 4]}"
    return {
        "edges": {
            "in": [f"{road}.2", f"{road}.3"],
            "merge": [f"-{k}#0", f"-{k}#1"],
            "out": f"-{k}#2",
            "ramp": f"ramp:exit-{k % 60 + 1}",
        },
        "nodes": {
            "start": f"{k * 10 + 1}",
            "in_mid": f"{k * 10 + 2}",
            "merge": f"cluster_{k * 10 + 3}_{k + 17}",
            "merge_mid": f"J#{k % 1000}",
            "merge_end": f"-J{k % 100}",
            "end": f"{k * 10 + 9}/end",
            "ramp": f"{k * 10 + 5}",
        },
    }


def network_sources(spec: MergeSpec) -> tuple[list[str], list[str], list[str]]:
    """The plain-XML lines of the node, edge and connection files of ``spec``."""
    n, w = spec.main_lanes, spec.lane_width_m
    road = _Road(spec)
    border_v = (n - 0.5) * w  # the left border: every main-road edge's geometry
    s_merge = spec.before_m - START_JUNCTION_M[spec.ramp_lanes]  # the merge node (module constants)
    s_merge_end = spec.before_m + spec.accel_lane_m + END_JUNCTION_M
    s_end = s_merge_end + spec.after_m
    ids = _ids(spec)
    e, nid = ids["edges"], ids["nodes"]
    # where the main-road edges start and end (osm: the road before the merge and the
    # acceleration lane in two edges each, as an OSM import cuts ways)
    if spec.id_style == "osm":
        s_in_mid = s_merge / 2
        s_merge_mid = s_merge + 0.6 * (s_merge_end - s_merge)
        cuts = [
            (e["in"][0], "start", "in_mid", 0.0, s_in_mid, n),
            (e["in"][1], "in_mid", "merge", s_in_mid, s_merge, n),
            (e["merge"][0], "merge", "merge_mid", s_merge, s_merge_mid, n + 1),
            (e["merge"][1], "merge_mid", "merge_end", s_merge_mid, s_merge_end, n + 1),
        ]
        node_s = {
            "start": 0.0,
            "in_mid": s_in_mid,
            "merge": s_merge,
            "merge_mid": s_merge_mid,
            "merge_end": s_merge_end,
            "end": s_end,
        }
    else:
        cuts = [
            (e["in"][0], "start", "merge", 0.0, s_merge, n),
            (e["merge"][0], "merge", "merge_end", s_merge, s_merge_end, n + 1),
        ]
        node_s = {"start": 0.0, "merge": s_merge, "merge_end": s_merge_end, "end": s_end}
    cuts.append((e["out"], "merge_end", "end", s_merge_end, s_end, n))

    def border(s0: float, s1: float) -> list[tuple[float, float]]:
        if road.k == 0.0:
            return [road.point(s0, border_v), road.point(s1, border_v)]
        steps = max(1, int(math.ceil((s1 - s0) / 10.0)))
        return [road.point(s0 + (s1 - s0) * i / steps, border_v) for i in range(steps + 1)]

    v_ramp_end = (
        -w - (spec.ramp_lanes - 1) * w / 2
    )  # its left lane continues as the acceleration lane
    ramp = _ramp_points(spec, road, s_merge, v_ramp_end)
    nodes = {nid[key]: road.point(s, border_v) for key, s in node_s.items()} | {
        nid["ramp"]: ramp[0]
    }
    nod = ["<nodes>"] + [
        f'    <node id="{_attr(i)}" x="{x}" y="{y}" type="priority"/>'
        for i, (x, y) in nodes.items()
    ]
    nod.append("</nodes>")

    v_main, v_ramp = spec.main_speed_mps, spec.ramp_speed_mps
    edg = ["<edges>"]
    for eid, a, b, s0, s1, lanes in cuts:
        edg.append(
            f'    <edge id="{_attr(eid)}" from="{_attr(nid[a])}" to="{_attr(nid[b])}" numLanes="{lanes}" '
            f'speed="{v_main}" width="{w}" spreadType="right" shape="{_shape(border(s0, s1))}"/>'
        )
    # the ramp's shape is its centre line (spreadType center)
    edg.append(
        f'    <edge id="{_attr(e["ramp"])}" from="{_attr(nid["ramp"])}" to="{_attr(nid["merge"])}" '
        f'numLanes="{spec.ramp_lanes}" speed="{v_ramp}" width="{w}" spreadType="center" '
        f'shape="{_shape(ramp)}"/>'
    )
    edg.append("</edges>")

    con = ["<connections>"]

    def connect(a: str, b: str, pairs) -> None:
        con.extend(
            f'    <connection from="{_attr(a)}" to="{_attr(b)}" fromLane="{i}" toLane="{j}"/>'
            for i, j in pairs
        )

    if spec.id_style == "osm":
        connect(e["in"][0], e["in"][1], [(i, i) for i in range(n)])
    connect(
        e["in"][-1], e["merge"][0], [(i, i + 1) for i in range(n)]
    )  # lane 0: the acceleration lane
    if spec.id_style == "osm":  # the acceleration lane goes on into the second edge, where it ends
        connect(e["merge"][0], e["merge"][1], [(i, i) for i in range(n + 1)])
    connect(e["merge"][-1], e["out"], [(i + 1, i) for i in range(n)])
    connect(e["ramp"], e["merge"][0], [(j, 0) for j in range(spec.ramp_lanes)])
    con.append("</connections>")
    return nod, edg, con


def _shape(points) -> str:
    return " ".join(f"{x},{y}" for x, y in points)


def _attr(text: str) -> str:
    return text.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")


# ---------------------------------------------------------------------- building
def write_network(spec: MergeSpec, out_dir, name: str, seed: int | None = None) -> Path:
    """Write ``out_dir/name/`` — ``name.{nod,edg,con}.xml``, ``name.net.xml`` (netconvert)
    and ``spec.json`` (every parameter, and ``seed`` when given) — and return the .net.xml.

    The folder is built in a temporary folder beside it and renamed into place, replacing
    an earlier one of that name: a failure leaves nothing half-written. A netconvert
    failure raises :class:`NetworkBuildError` with the tail of its stderr.
    """
    import sumolib  # imported here: the pure packages must not need SUMO

    if not name or "/" in name or name.startswith("."):
        raise ConfigError(f"write_network: name expected a plain folder name, got {name!r}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    final = out_dir / name
    tmp = Path(tempfile.mkdtemp(dir=out_dir, prefix=f".{name}.", suffix=".tmp"))
    try:
        nod, edg, con = network_sources(spec)
        header = f"<!-- {name}: generated by symco_sumo.sim.generate from spec.json; rebuild, do not edit -->\n"
        files = []
        for suffix, lines in (("nod", nod), ("edg", edg), ("con", con)):
            path = tmp / f"{name}.{suffix}.xml"
            path.write_text(header + "\n".join(lines) + "\n", encoding="utf-8")
            files.append(path.name)
        net = f"{name}.net.xml"
        # relative paths, run inside the folder: netconvert writes its options into the
        # net's header, and they must not name the temporary folder
        cmd = [
            sumolib.checkBinary("netconvert"),
            "--node-files",
            files[0],
            "--edge-files",
            files[1],
            "--connection-files",
            files[2],
            "--output-file",
            net,
            *_NETCONVERT_OPTIONS,
        ]
        try:
            proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, timeout=300)
        except FileNotFoundError:
            raise NetworkBuildError(
                f"netconvert not found ({cmd[0]}); install SUMO (pip install eclipse-sumo) "
                "or set SUMO_HOME"
            ) from None
        except subprocess.TimeoutExpired:
            raise NetworkBuildError(f"{final}: netconvert did not finish within 300 s") from None
        if proc.returncode != 0 or not (tmp / net).is_file():
            tail = " | ".join((proc.stderr or proc.stdout or "").strip().splitlines()[-5:])[-800:]
            raise NetworkBuildError(
                f"{final}: netconvert failed (exit {proc.returncode}): {tail or 'no output'}"
            )
        _drop_timestamp(tmp / net)
        payload = {
            "name": name,
            "seed": seed,
            "spec": spec.to_dict(),
            "generator": "symco_sumo.sim.generate",
        }
        (tmp / "spec.json").write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
        os.chmod(tmp, 0o755 & ~_umask())
        _replace_dir(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final / net


def _drop_timestamp(net: Path) -> None:
    """netconvert stamps the net with the time of conversion; the same spec must give the
    same bytes, so the stamp goes (the version and the options stay)."""
    text = net.read_text(encoding="utf-8")
    text = re.sub(r"<!-- generated on \S+ by", "<!-- generated by", text, count=1)
    net.write_text(text, encoding="utf-8")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _replace_dir(src: Path, dst: Path) -> None:
    """Rename the folder ``src`` to ``dst``; an existing ``dst`` is moved aside first and
    removed once ``src`` is in place (restored if the rename fails)."""
    old = None
    if dst.exists() or dst.is_symlink():
        if not dst.is_dir():
            raise ConfigError(
                f"{dst}: exists and is not a folder; expected a network folder or nothing"
            )
        old = Path(tempfile.mkdtemp(dir=dst.parent, prefix=f".{dst.name}.", suffix=".old"))
        os.rmdir(old)
        os.rename(dst, old)
    try:
        os.rename(src, dst)
    except BaseException:
        if old is not None:
            os.rename(old, dst)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def read_spec(folder) -> MergeSpec:
    """The :class:`MergeSpec` of a generated network folder (its ``spec.json``)."""
    from symco_sumo.files import read_json

    data = read_json(Path(folder) / "spec.json", "generated network spec")
    if not isinstance(data, dict) or not isinstance(data.get("spec"), dict):
        raise ConfigError(
            f"{Path(folder) / 'spec.json'}: expected a 'spec' object of MergeSpec fields"
        )
    return MergeSpec.from_dict(data["spec"])


# ---------------------------------------------------------------------- qualification
def qualify(net_path, episodes: int = 30, seed: int = 0, progress: bool = False) -> dict:
    """Does the merge of ``net_path`` need cooperation? The scenario report's probes
    (:func:`symco_sumo.scenario_report.scenario_report`: idle, each single yield, the
    formation) on ``EnvConfig(net_path=..., scenario=None)``, judged by its
    :data:`~symco_sumo.scenario_report.PREMISE` thresholds.

    Returns ``qualified`` (bool), ``reasons`` (one line per failed check with its measured
    %, or the error), ``checks`` (check -> met), ``measured`` (the probes' %), ``error``
    (None, or why the network could not be analysed or run), ``warnings``, ``thresholds``,
    ``episodes``, ``first_seed`` and ``net``. Never raises for a bad network: a network
    the analysis cannot read (no on-ramp, ...) is not qualified, with the reason.
    """
    from symco_sumo.config import EnvConfig
    from symco_sumo.scenario_report import PREMISE, scenario_report
    from symco_sumo.sim.network import analyze_network

    out = {
        "net": shown_path(net_path),
        "qualified": False,
        "reasons": [],
        "checks": {},
        "measured": {},
        "error": None,
        "warnings": [],
        "thresholds": dict(PREMISE),
        "episodes": int(episodes),
        "first_seed": int(seed),
    }
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            analyze_network(net_path)
        except ScenarioError as exc:
            out["error"] = f"analysis: {exc}"
        if out["error"] is None:
            try:
                report = scenario_report(
                    EnvConfig(net_path=str(net_path), scenario=None), episodes, seed, progress
                )
            except (
                SymcoError
            ) as exc:  # e.g. a road too short for the platoon, SUMO refusing the net
                out["error"] = f"episodes: {exc}"
    out["warnings"] = sorted({str(w.message) for w in caught})
    if out["error"] is not None:
        out["reasons"] = [out["error"]]
        return out
    by = {row["probe"]: row for row in report["probes"]}
    yields = {p: by[p]["merge_failed_pct"] for p in by if p.startswith("yield_")}
    m = out["measured"] = {
        "idle_merge_failed_pct": by["idle"]["merge_failed_pct"],
        "yield_merge_failed_pct": yields,
        "cooperative_merge_failed_pct": by["cooperative"]["merge_failed_pct"],
        "cooperative_crashed_pct": by["cooperative"]["crashed_pct"],
    }
    checks = out["checks"] = dict(report["premise"]["checks"])
    p = PREMISE
    why = {
        "idle fails": f"idle merge failed {m['idle_merge_failed_pct']:.0f} %, needs >= {p['idle_merge_failed_min']:g} %",
        "every single yield fails": "merge failed "
        + ", ".join(
            f"{k} {v:.0f} %" for k, v in yields.items() if v < p["single_yield_merge_failed_min"]
        )
        + f"; each needs >= {p['single_yield_merge_failed_min']:g} %",
        "the formation merges": f"cooperative merge failed {m['cooperative_merge_failed_pct']:.0f} %, "
        f"needs <= {p['cooperative_merge_failed_max']:g} %",
        "the formation is safe": f"cooperative crashed {m['cooperative_crashed_pct']:.0f} %, "
        f"needs <= {p['cooperative_crashed_max']:g} %",
    }
    out["reasons"] = [f"{name}: no ({why[name]})" for name, ok in checks.items() if not ok]
    out["qualified"] = bool(report["premise"]["premise_met"])
    return out
