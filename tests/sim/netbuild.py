"""Hand-built test networks: plain XML written to a temporary folder, converted by
netconvert with the options of ``scripts/build_networks.py``.

:func:`merge_net` makes a straight highway (x along the road, ramps from the right) with
one or two on-ramps; every length, lane count and speed limit is a parameter.
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

W = 4.0  # [m] lane width


def netconvert(
    folder: Path, name: str, nodes: list[str], edges: list[str], connections: list[str]
) -> Path:
    """Write ``name.{nod,edg,con}.xml`` under ``folder`` and convert them; the .net.xml."""
    import sumolib

    folder.mkdir(parents=True, exist_ok=True)
    files = []
    for suffix, root, lines in (
        ("nod", "nodes", nodes),
        ("edg", "edges", edges),
        ("con", "connections", connections),
    ):
        path = folder / f"{name}.{suffix}.xml"
        path.write_text(f"<{root}>\n" + "\n".join(lines) + f"\n</{root}>\n")
        files.append(path)
    net = folder / f"{name}.net.xml"
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "--node-files",
            str(files[0]),
            "--edge-files",
            str(files[1]),
            "--connection-files",
            str(files[2]),
            "--output-file",
            str(net),
            "--no-turnarounds",
            "true",
            "--offset.disable-normalization",
            "true",
            "--junctions.corner-detail",
            "0",
            "--no-warnings",
            "true",
        ],
        check=True,
        capture_output=True,
    )
    return net


def _ramp_shape(x_merge: float, length_m: float, y_far: float, y_end: float) -> str:
    """A ramp of about ``length_m``: straight at ``y_far``, then a 120 m half-cosine
    (shorter ramps are all curve) ending at ``(x_merge, y_end)``."""
    curve = min(120.0, length_m)
    x0, x1 = x_merge - length_m, x_merge - curve
    pts = [(x0, y_far)] + ([(x1, y_far)] if x1 > x0 + 1e-6 else [])
    for i in range(1, 25):
        x = x1 + curve * i / 24
        pts.append((x, y_far + (y_end - y_far) * (1 - math.cos(math.pi * i / 24)) / 2))
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in pts)


def merge_net(
    folder: Path,
    name: str = "m",
    *,
    main_lanes: int = 1,
    ramp_lanes: int = 1,
    accel_lanes: int = 1,
    upstream_m: float = 220.0,
    merge_len_m: float = 115.5,
    after_m: float = 400.0,
    ramp_len_m: float = 220.0,
    ramp_speed_mps: float = 40.0,
    main_speed_mps: float = 40.0,
    second_ramp: dict | None = None,
    side: str = "right",
    main_in_length_m: float | None = None,
    merge_node: str = "priority",
    feeder_m: float | None = None,
) -> Path:
    """A straight highway ``main_in -> m1 -> out`` with the on-ramp ``r1`` into ``m1``,
    whose ``accel_lanes`` rightmost lanes end; the ramp's lanes j go to lane
    min(j, accel_lanes - 1).

    ``second_ramp`` (``{"id": ..., "gap_m": ..., "merge_len_m": ..., "lanes": ...}``) adds a
    second on-ramp downstream: ``m1 -> mid -> m2 -> out``, ``mid`` ``gap_m`` long.
    ``side="left"``: the ramp comes from the left and its acceleration lane is ``m1``'s
    highest lane index (one lane; no second ramp). ``accel_lanes=0``: the ramp meets main
    lane 0 at the junction ``n_m1`` of type ``merge_node`` ("priority": a yield ramp,
    "zipper"). ``main_in_length_m``: a ``length`` attribute for ``main_in`` that differs
    from its drawn shape (SUMO drives by it). ``feeder_m``: a one-lane stub ``f0`` of that
    length that starts at the fringe and meets main lane 0 40 m into the road.
    """
    if side == "left":
        return _left_merge_net(
            Path(folder), name, main_lanes, upstream_m, merge_len_m, after_m, ramp_len_m
        )
    n, top = main_lanes, W / 2
    x_m1 = upstream_m
    x_e1 = x_m1 + merge_len_m
    nodes = {"start": (0.0, top), "n_m1": (x_m1, top), "n_e1": (x_e1, top)}
    y_r1_end = -n * W - (ramp_lanes - 1) * W / 2
    y_far = y_r1_end - 10.5
    nodes["r1_src"] = (x_m1 - ramp_len_m, y_far)
    edges = [
        f'<edge id="main_in" from="start" to="n_m1" numLanes="{n}" speed="{main_speed_mps}" width="{W}" spreadType="right"/>',
        f'<edge id="m1" from="n_m1" to="n_e1" numLanes="{n + accel_lanes}" speed="{main_speed_mps}" width="{W}" spreadType="right"/>',
        f'<edge id="r1" from="r1_src" to="n_m1" numLanes="{ramp_lanes}" speed="{ramp_speed_mps}" width="{W}" '
        f'spreadType="center" shape="{_ramp_shape(x_m1, ramp_len_m, y_far, y_r1_end)}"/>',
    ]
    cons = [
        f'<connection from="main_in" to="m1" fromLane="{i}" toLane="{i + accel_lanes}"/>'
        for i in range(n)
    ]
    cons += [
        f'<connection from="r1" to="m1" fromLane="{j}" toLane="{max(0, min(j, accel_lanes - 1))}"/>'
        for j in range(ramp_lanes)
    ]
    if main_in_length_m is not None:
        edges[0] = edges[0].replace("/>", f' length="{main_in_length_m}"/>')
    if feeder_m is not None:
        # main_in starts 40 m into the road, where the stub f0 joins main lane 0
        nodes["n_f"] = (40.0, top)
        nodes["f_src"] = (40.0 - feeder_m, top - n * W - 6.0)
        edges[0] = edges[0].replace('from="start"', 'from="n_f"')
        edges += [
            f'<edge id="main_0" from="start" to="n_f" numLanes="{n}" speed="{main_speed_mps}" width="{W}" spreadType="right"/>',
            f'<edge id="f0" from="f_src" to="n_f" numLanes="1" speed="{main_speed_mps}" width="{W}" spreadType="center"/>',
        ]
        cons += [
            f'<connection from="main_0" to="main_in" fromLane="{i}" toLane="{i}"/>'
            for i in range(n)
        ]
        cons += ['<connection from="f0" to="main_in" fromLane="0" toLane="0"/>']
    last, last_node, x_last = "m1", "n_e1", x_e1
    if second_ramp:
        rid, gap, mlen = (
            second_ramp["id"],
            second_ramp.get("gap_m", 150.0),
            second_ramp.get("merge_len_m", 85.5),
        )
        lanes2 = second_ramp.get("lanes", 1)
        x_m2, x_e2 = x_e1 + gap, x_e1 + gap + mlen
        nodes |= {"n_m2": (x_m2, top), "n_e2": (x_e2, top), "r2_src": (x_m2 - 150.0, y_far)}
        y_r2_end = -n * W - (lanes2 - 1) * W / 2
        edges += [
            f'<edge id="mid" from="n_e1" to="n_m2" numLanes="{n}" speed="{main_speed_mps}" width="{W}" spreadType="right"/>',
            f'<edge id="m2" from="n_m2" to="n_e2" numLanes="{n + 1}" speed="{main_speed_mps}" width="{W}" spreadType="right"/>',
            f'<edge id="{rid}" from="r2_src" to="n_m2" numLanes="{lanes2}" speed="{ramp_speed_mps}" width="{W}" '
            f'spreadType="center" shape="{_ramp_shape(x_m2, 150.0, y_far, y_r2_end)}"/>',
        ]
        cons += [
            f'<connection from="m1" to="mid" fromLane="{i + accel_lanes}" toLane="{i}"/>'
            for i in range(n)
        ]
        cons += [
            f'<connection from="mid" to="m2" fromLane="{i}" toLane="{i + 1}"/>' for i in range(n)
        ]
        cons += [
            f'<connection from="{rid}" to="m2" fromLane="{j}" toLane="0"/>' for j in range(lanes2)
        ]
        last, last_node, x_last = "m2", "n_e2", x_e2
    nodes["end"] = (x_last + after_m, top)
    edges.append(
        f'<edge id="out" from="{last_node}" to="end" numLanes="{n}" '
        f'speed="{main_speed_mps}" width="{W}" spreadType="right"/>'
    )
    shift = 1 if second_ramp else accel_lanes
    cons += [
        f'<connection from="{last}" to="out" fromLane="{i + shift}" toLane="{i}"/>'
        for i in range(n)
    ]
    node_lines = [
        f'<node id="{nid}" x="{x}" y="{y}" type="{merge_node if nid == "n_m1" else "priority"}"/>'
        for nid, (x, y) in nodes.items()
    ]
    return netconvert(Path(folder), name, node_lines, edges, cons)


def _left_merge_net(
    folder: Path,
    name: str,
    n: int,
    upstream_m: float,
    merge_len_m: float,
    after_m: float,
    ramp_len_m: float,
) -> Path:
    """:func:`merge_net` mirrored: the ramp joins on the left, its lane ``m1_<n>``."""
    top = W / 2
    x_m1, x_e1 = upstream_m, upstream_m + merge_len_m
    y_end = top + W / 2  # the centre of m1's extra lane, above the main lanes
    nodes = {
        "start": (0.0, top),
        "n_m1": (x_m1, top),
        "n_e1": (x_e1, top),
        "r1_src": (x_m1 - ramp_len_m, y_end + 10.5),
        "end": (x_e1 + after_m, top),
    }
    edges = [
        f'<edge id="main_in" from="start" to="n_m1" numLanes="{n}" speed="40" width="{W}" spreadType="right"/>',
        f'<edge id="m1" from="n_m1" to="n_e1" numLanes="{n + 1}" speed="40" width="{W}" spreadType="right" '
        f'shape="{x_m1},{top + W} {x_e1},{top + W}"/>',
        f'<edge id="r1" from="r1_src" to="n_m1" numLanes="1" speed="40" width="{W}" '
        f'spreadType="center" shape="{_ramp_shape(x_m1, ramp_len_m, y_end + 10.5, y_end)}"/>',
        f'<edge id="out" from="n_e1" to="end" numLanes="{n}" speed="40" width="{W}" spreadType="right"/>',
    ]
    cons = [f'<connection from="main_in" to="m1" fromLane="{i}" toLane="{i}"/>' for i in range(n)]
    cons += [f'<connection from="r1" to="m1" fromLane="0" toLane="{n}"/>']
    cons += [f'<connection from="m1" to="out" fromLane="{i}" toLane="{i}"/>' for i in range(n)]
    node_lines = [
        f'<node id="{nid}" x="{x}" y="{y}" type="priority"/>' for nid, (x, y) in nodes.items()
    ]
    return netconvert(folder, name, node_lines, edges, cons)
