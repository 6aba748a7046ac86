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
) -> Path:
    """A straight highway ``main_in -> m1 -> out`` with the on-ramp ``r1`` into ``m1``,
    whose ``accel_lanes`` rightmost lanes end; the ramp's lanes j go to lane
    min(j, accel_lanes - 1).

    ``second_ramp`` (``{"id": ..., "gap_m": ..., "merge_len_m": ..., "lanes": ...}``) adds a
    second on-ramp downstream: ``m1 -> mid -> m2 -> out``, ``mid`` ``gap_m`` long.
    """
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
        f'<connection from="r1" to="m1" fromLane="{j}" toLane="{min(j, accel_lanes - 1)}"/>'
        for j in range(ramp_lanes)
    ]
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
        f'<node id="{nid}" x="{x}" y="{y}" type="priority"/>' for nid, (x, y) in nodes.items()
    ]
    return netconvert(Path(folder), name, node_lines, edges, cons)
