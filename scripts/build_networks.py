"""Rebuild the shipped merge networks from plain-XML sources with SUMO's netconvert.

Writes ``networks/<name>/<name>.{nod,edg,con}.xml`` (the plain sources, kept in git)
and runs ``netconvert`` on them to produce ``networks/<name>/<name>.net.xml``.

    python scripts/build_networks.py            # all three networks
    python scripts/build_networks.py merge_paper

Geometry (docs/paper.md, "The authors' code" and "highway-env's merge"). x runs along the highway, y is up (SUMO's frame),
so the on-ramp lies at negative y, to the right of the driving direction. Lane width 4 m.

- ``merge_paper`` (the authors' highway-env fork): one main lane; 220 m of highway
  before the merge (100 m + 120 m converging); the ramp is 100 m straight at y = -10.5
  then a 120 m half-cosine curve into a 110 m acceleration lane that ends (dead end,
  SUMO's equivalent of the authors' obstacle); 1,100 m of highway after it.
- ``merge_2lane`` (highway-env ``merge-v0``): two main lanes; 150 m + 80 m before the
  merge; ramp 150 m straight + an 80 m curve into an 80 m merge lane; 150 m after.
- ``merge_curve`` (a motorway junction as an OSM import would give it, not our naming):
  two main lanes at 130 km/h on a left-hand curve (radius 900 m) that turns into a
  right-hand one (radius 1,200 m) after the junction; 300 m of motorway before the merge
  in two edges (``A12_north.2``, ``A12_north.3``); the 1-lane on-ramp ``ramp:exit-9``
  (80 km/h, ≈ 290 m, from the outside of the curve) into a 200 m acceleration lane that
  spans two edges (``-4711#0``, ``-4711#1``) and ends; 900 m after it (``-4711#2``). Its
  ``scenario.toml`` has no overrides: the analysis finds all of it.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path

import sumolib

ROOT = Path(__file__).resolve().parents[1]
LANE_WIDTH_M = 4.0
SPEED_LIMIT_MPS = 40.0  # above the AVs' top target speed (35 m/s)


def _curve(x0: float, x1: float, y0: float, y1: float, n: int = 24) -> list[tuple[float, float]]:
    """Half-cosine from (x0, y0) to (x1, y1): tangent to the road at both ends."""
    pts = []
    for i in range(1, n + 1):
        x = x0 + (x1 - x0) * i / n
        y = y0 + (y1 - y0) * (1 - math.cos(math.pi * (x - x0) / (x1 - x0))) / 2
        pts.append((round(x, 3), round(y, 3)))
    return pts


def _shape(points) -> str:
    return " ".join(f"{x},{y}" for x, y in points)


def _spec(name: str) -> dict:
    # merge_len includes the ~5.5 m that netconvert gives the junction where the
    # acceleration lane ends, so the drivable merge lane is 110 m (80 m) as specified.
    if name == "merge_paper":
        main_lanes, before, merge_len, after = 1, (100.0, 120.0), 115.5, 1100.0
        ramp_y = -10.5
    elif name == "merge_2lane":
        main_lanes, before, merge_len, after = 2, (150.0, 80.0), 85.5, 150.0
        ramp_y = -(LANE_WIDTH_M * 2 + 6.5)
    else:
        raise SystemExit(f"unknown network {name!r}; expected one of {', '.join(NAMES)}")
    return dict(
        main_lanes=main_lanes, before=before, merge_len=merge_len, after=after, ramp_y=ramp_y
    )


def write_sources(name: str, out_dir: Path) -> list[Path]:
    """Write the plain-XML node, edge and connection files of network ``name``."""
    if name == "merge_curve":
        return _write(name, out_dir, *_curve_sources())
    spec = _spec(name)
    n = spec["main_lanes"]
    straight, converge = spec["before"]
    x_merge = straight + converge
    x_merge_end = x_merge + spec["merge_len"]
    x_end = x_merge_end + spec["after"]
    # spreadType="right": an edge's geometry is its left border, so the main road's
    # left border sits at y = W/2 and its rightmost main lane is centred on
    # y = -(n - 1) * W; the acceleration lane is the next lane to the right.
    top = LANE_WIDTH_M / 2
    accel_y = -n * LANE_WIDTH_M
    ramp = [(0.0, spec["ramp_y"]), (straight, spec["ramp_y"])]
    ramp += _curve(straight, x_merge, spec["ramp_y"], accel_y)

    nodes = {
        "start": (0.0, top),
        "merge": (x_merge, top),
        "merge_end": (x_merge_end, top),
        "end": (x_end, top),
        "ramp_start": ramp[0],
    }
    nod = ["<nodes>"]
    for nid, (x, y) in nodes.items():
        nod.append(f'    <node id="{nid}" x="{x}" y="{y}" type="priority"/>')
    nod.append("</nodes>")

    speed = SPEED_LIMIT_MPS
    edg = ["<edges>"]
    edg.append(
        f'    <edge id="main_in" from="start" to="merge" numLanes="{n}" speed="{speed}" '
        f'width="{LANE_WIDTH_M}" spreadType="right"/>'
    )
    edg.append(
        f'    <edge id="main_merge" from="merge" to="merge_end" numLanes="{n + 1}" '
        f'speed="{speed}" width="{LANE_WIDTH_M}" spreadType="right"/>'
    )
    edg.append(
        f'    <edge id="main_out" from="merge_end" to="end" numLanes="{n}" speed="{speed}" '
        f'width="{LANE_WIDTH_M}" spreadType="right"/>'
    )
    # The ramp's shape is its lane centre line (one lane, spreadType center).
    edg.append(
        f'    <edge id="ramp" from="ramp_start" to="merge" numLanes="1" speed="{speed}" '
        f'width="{LANE_WIDTH_M}" spreadType="center" shape="{_shape(ramp)}"/>'
    )
    edg.append("</edges>")

    con = ["<connections>"]
    for i in range(n):  # main lanes keep their lanes; lane 0 of main_merge is the accel lane
        con.append(
            f'    <connection from="main_in" to="main_merge" fromLane="{i}" toLane="{i + 1}"/>'
        )
        con.append(
            f'    <connection from="main_merge" to="main_out" fromLane="{i + 1}" toLane="{i}"/>'
        )
    con.append('    <connection from="ramp" to="main_merge" fromLane="0" toLane="0"/>')
    con.append("</connections>")
    return _write(name, out_dir, nod, edg, con)


def _write(name: str, out_dir: Path, nod: list[str], edg: list[str], con: list[str]) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    header = f"<!-- {name}: generated by scripts/build_networks.py; edit there, not here -->\n"
    paths = []
    for suffix, lines in (("nod", nod), ("edg", edg), ("con", con)):
        path = out_dir / f"{name}.{suffix}.xml"
        path.write_text(header + "\n".join(lines) + "\n")
        paths.append(path)
    return paths


# merge_curve: a curved two-lane motorway with a slow on-ramp, ids in an OSM-like style
CURVE_SPEED_MPS = 36.11  # 130 km/h on the motorway
CURVE_RAMP_SPEED_MPS = 22.22  # 80 km/h on the ramp: below the mission's 25 m/s
CURVE_R1_M, CURVE_R2_M = (
    900.0,
    1200.0,
)  # left-hand curve up to the merge lane's end, then right-hand


def _curve_frame(u: float) -> tuple[float, float, float]:
    """The motorway's left border at distance ``u`` along it: (x, y, heading)."""
    split = 505.5  # where the left-hand curve turns into the right-hand one (end of -4711#1)
    a = min(u, split) / CURVE_R1_M
    x, y = CURVE_R1_M * math.sin(a), CURVE_R1_M * (1 - math.cos(a))
    if u <= split:
        return x, y, a
    b = (u - split) / CURVE_R2_M  # the heading turns back to the right
    cx, cy = x + CURVE_R2_M * math.sin(a), y - CURVE_R2_M * math.cos(a)  # centre on the right
    h = a - b
    return cx - CURVE_R2_M * math.sin(h), cy + CURVE_R2_M * math.cos(h), h


def _curve_point(u: float, right_m: float = 0.0) -> tuple[float, float]:
    """The point ``right_m`` to the right of the left border at ``u``, rounded to mm."""
    x, y, h = _curve_frame(u)
    return round(x + right_m * math.sin(h), 3), round(y - right_m * math.cos(h), 3)


def _curve_sources() -> tuple[list[str], list[str], list[str]]:
    w = LANE_WIDTH_M
    # distances along the left border [m]: 300 m before the merge in two edges, the
    # acceleration lane over 120 + 85.5 m (5.5 m of it the junction where it ends), 900 m after
    u = {
        "J12": 0.0,
        "J12.5": 150.0,
        "J#13": 300.0,
        "J#13b": 420.0,
        "-J14": 505.5,
        "J15/end": 1405.5,
    }
    ramp_start_u, ramp_curve_u = 20.0, 80.0  # the ramp: 60 m straight, then a 220 m half-cosine
    ramp_far_m, accel_m = (
        45.0,
        2 * w + w / 2,
    )  # its offset right of the left border; the accel lane's

    def border(u0: float, u1: float, step: float = 10.0) -> list[tuple[float, float]]:
        n = max(1, int(math.ceil((u1 - u0) / step)))
        return [_curve_point(u0 + (u1 - u0) * i / n) for i in range(n + 1)]

    ramp = [_curve_point(ramp_start_u, ramp_far_m), _curve_point(ramp_curve_u, ramp_far_m)]
    for i in range(1, 25):
        t = i / 24
        uu = ramp_curve_u + (u["J#13"] - ramp_curve_u) * t
        ramp.append(
            _curve_point(uu, ramp_far_m + (accel_m - ramp_far_m) * (1 - math.cos(math.pi * t)) / 2)
        )

    nodes = {nid: _curve_point(uu) for nid, uu in u.items()} | {"ramp_src": ramp[0]}
    nod = ["<nodes>"] + [
        f'    <node id="{nid}" x="{x}" y="{y}" type="priority"/>' for nid, (x, y) in nodes.items()
    ]
    nod.append("</nodes>")
    v, vr = CURVE_SPEED_MPS, CURVE_RAMP_SPEED_MPS
    main = [
        ("A12_north.2", "J12", "J12.5", 2),
        ("A12_north.3", "J12.5", "J#13", 2),
        ("-4711#0", "J#13", "J#13b", 3),
        ("-4711#1", "J#13b", "-J14", 3),
        ("-4711#2", "-J14", "J15/end", 2),
    ]
    edg = ["<edges>"]
    for eid, a, b, lanes in main:
        edg.append(
            f'    <edge id="{eid}" from="{a}" to="{b}" numLanes="{lanes}" speed="{v}" width="{w}" '
            f'spreadType="right" shape="{_shape(border(u[a], u[b]))}"/>'
        )
    edg.append(
        f'    <edge id="ramp:exit-9" from="ramp_src" to="J#13" numLanes="1" speed="{vr}" width="{w}" '
        f'spreadType="center" shape="{_shape(ramp)}"/>'
    )
    edg.append("</edges>")
    con = ["<connections>"]
    for i in range(2):
        con.append(
            f'    <connection from="A12_north.2" to="A12_north.3" fromLane="{i}" toLane="{i}"/>'
        )
        con.append(
            f'    <connection from="A12_north.3" to="-4711#0" fromLane="{i}" toLane="{i + 1}"/>'
        )
        con.append(f'    <connection from="-4711#1" to="-4711#2" fromLane="{i + 1}" toLane="{i}"/>')
    for i in range(3):  # lane 0 of -4711#0/#1 is the acceleration lane; it ends with -4711#1
        con.append(f'    <connection from="-4711#0" to="-4711#1" fromLane="{i}" toLane="{i}"/>')
    con.append('    <connection from="ramp:exit-9" to="-4711#0" fromLane="0" toLane="0"/>')
    con.append("</connections>")
    return nod, edg, con


NAMES = ("merge_paper", "merge_2lane", "merge_curve")


def build(name: str) -> Path:
    out_dir = ROOT / "networks" / name
    nod, edg, con = write_sources(name, out_dir)
    net = out_dir / f"{name}.net.xml"
    cmd = [
        sumolib.checkBinary("netconvert"),
        "--node-files",
        str(nod),
        "--edge-files",
        str(edg),
        "--connection-files",
        str(con),
        "--output-file",
        str(net),
        "--no-turnarounds",
        "true",
        "--offset.disable-normalization",
        "true",
        # Keep the lane-end of the acceleration lane a dead end (no automatic connection).
        "--no-internal-links",
        "false",
        "--junctions.corner-detail",
        "0",
        "--output.street-names",
        "false",
        "--no-warnings",
        "true",
    ]
    subprocess.run(cmd, check=True)
    print(f"wrote {net.relative_to(ROOT)}")
    return net


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "names",
        nargs="*",
        default=list(NAMES),
        choices=NAMES,
        help="networks to build (default: all)",
    )
    args = parser.parse_args(argv)
    for name in args.names:
        build(name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
