"""``symco import``: an OpenStreetMap extract or any ``.net.xml`` -> a ready scenario folder.

Three netconvert runs, each written to a scratch folder and moved into place only when the
result has been analysed (nothing half-written is left behind):

1. **Convert** with the options SUMO users use for motorways (:data:`OSM_OPTIONS`): keep
   motorways, trunk roads and their links; guess the on-ramps' acceleration lanes
   (``--ramps.guess``: OSM draws ramps that meet the carriageway at a plain junction);
   remove geometry points that only bend a straight road, join the clusters of junctions
   OSM draws at interchanges, drop simple traffic lights. A ``.net.xml`` is re-read through
   SUMO's plain XML with its connections left out, so that netconvert guesses the
   acceleration lanes *and* connects them (re-reading the network as it is would add the
   lanes and keep the old connections that bypass them); its edges, lengths and lane
   counts stay as they were.
2. **Choose** the on-ramp: ``ramp_edge``, the ``ramp_index``-th on-ramp of the main road
   (1 = the first downstream of the road's start), or the default of
   :func:`symco_sumo.sim.network.analyze_network`.
3. **Cut** to the region around it: the main-road edges within ``upstream_m`` before and
   ``downstream_m`` after the merge point, and the ramp's chain within ``upstream_m`` of
   it (whole edges; ``--keep-edges.explicit``). ``scenario.toml`` beside the network names
   the ramp and the main road, so the folder plays as it was chosen.

Left-hand traffic: an OSM extract does not say on which side its country drives;
``lefthand=True`` builds it so (a ``.net.xml`` keeps its own ``lefthand``).
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from symco_sumo.errors import ScenarioError

#: netconvert options for an OSM import (module docstring)
OSM_OPTIONS = (
    "--keep-edges.by-type",
    "highway.motorway,highway.motorway_link,highway.trunk,highway.trunk_link",
    "--ramps.guess",
    "true",
    "--geometry.remove",
    "true",
    "--junctions.join",
    "true",
    "--tls.discard-simple",
    "true",
    "--remove-edges.isolated",
    "true",
)
#: netconvert options when a .net.xml is rebuilt from its plain XML
NET_OPTIONS = ("--ramps.guess", "true")
#: the suffixes ``import_scenario`` reads
OSM_SUFFIXES = (".osm", ".osm.xml", ".osm.gz", ".osm.xml.gz")
NET_SUFFIXES = (".net.xml", ".net.xml.gz")
_COMMON = ("--no-warnings", "true", "--no-turnarounds", "true")


@dataclass(frozen=True)
class ImportResult:
    """What :func:`import_scenario` wrote and chose."""

    folder: Path
    net_path: Path
    scenario_path: Path
    ramp_edge: str
    main_route: tuple[str, ...]
    on_ramps: tuple[str, ...]  # every on-ramp of the converted main road, upstream first
    commands: tuple[str, ...]  # the netconvert command lines, as run (paths relative)


def _kind(source: Path) -> str:
    name = source.name.lower()
    if name.endswith(OSM_SUFFIXES):
        return "osm"
    if name.endswith(NET_SUFFIXES):
        return "net"
    raise ScenarioError(
        f"{source}: expected an OpenStreetMap extract ({', '.join(OSM_SUFFIXES)}) or a SUMO "
        f"network ({', '.join(NET_SUFFIXES)})"
    )


def _netconvert(args: list[str], source: Path, commands: list[str], cwd: Path) -> None:
    import sumolib  # imported here: the pure packages must not need SUMO

    cmd = [sumolib.checkBinary("netconvert"), *args, *_COMMON]
    commands.append(" ".join(["netconvert", *args]).replace(str(source), source.name))
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    except OSError as exc:
        raise ScenarioError(f"netconvert could not run ({exc})") from None
    if done.returncode != 0:
        errors = [ln for ln in (done.stderr + done.stdout).splitlines() if ln.startswith("Error")]
        last = errors[-1] if errors else (done.stderr.strip().splitlines() or ["no output"])[-1]
        raise ScenarioError(f"{source}: netconvert failed ({last})")


def _convert(source: Path, kind: str, lefthand: bool, scratch: Path, commands: list[str]) -> Path:
    full = scratch / "converted.net.xml"
    side = ["--lefthand", "true"] if lefthand else []
    if kind == "osm":
        _netconvert(
            ["--osm-files", str(source), *OSM_OPTIONS, *side, "-o", full.name],
            source,
            commands,
            scratch,
        )
        return full
    from symco_sumo.sim.network import lefthand_network

    plain = scratch / "plain"
    _netconvert(["-s", str(source), "--plain-output-prefix", plain.name], source, commands, scratch)
    side = ["--lefthand", "true"] if lefthand or lefthand_network(source) else []
    args = ["-n", "plain.nod.xml", "-e", "plain.edg.xml"]
    if (scratch / "plain.typ.xml").is_file():
        args += ["-t", "plain.typ.xml"]
    _netconvert([*args, *NET_OPTIONS, *side, "-o", full.name], source, commands, scratch)
    return full


def _region(info, upstream_m: float, downstream_m: float) -> tuple[list[str], list[str]]:
    """(main-route edges, ramp-chain edges) that overlap the region around the merge."""
    starts = info.main_start_m
    merge = starts[info.merge_edge]
    route = list(info.main_route)
    ends = [starts[e] for e in route[1:]] + [starts[route[-1]] + info.lane_length_m[route[-1]]]
    main = [
        e
        for e, end in zip(route, ends, strict=True)
        if end > merge - upstream_m and starts[e] < merge + downstream_m
    ]
    r_starts = info.ramp_start_m
    r_merge = r_starts[info.merge_edge]
    chain = list(info.ramp_route)
    r_ends = [r_starts[e] for e in chain[1:]] + [r_merge]
    ramp = [e for e, end in zip(chain, r_ends, strict=True) if end > r_merge - upstream_m]
    return main, ramp


def import_scenario(
    source,
    out,
    *,
    name: str | None = None,
    ramp_edge: str | None = None,
    ramp_index: int | None = None,
    upstream_m: float = 1500.0,
    downstream_m: float = 1000.0,
    lefthand: bool = False,
) -> ImportResult:
    """Build the scenario folder ``out`` (``NAME.net.xml`` and ``scenario.toml``) from
    ``source`` (module docstring). ``out`` must not exist or be empty."""
    from symco_sumo.sim.network import analyze_network

    source = Path(source)
    kind = _kind(source)
    if not source.is_file():
        raise ScenarioError(f"{source}: file not found")
    if ramp_edge is not None and ramp_index is not None:
        raise ScenarioError("give a ramp edge or a ramp index, not both")
    if ramp_index is not None and ramp_index < 1:
        raise ScenarioError(f"ramp index: expected 1 or more, got {ramp_index}")
    for what, value in (("upstream", upstream_m), ("downstream", downstream_m)):
        if not value > 0:
            raise ScenarioError(f"{what} length: expected > 0 m, got {value:g}")
    out = Path(out)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise ScenarioError(f"{out}: exists and is not an empty folder; choose another --out")
    stem = source.name.split(".")[0]
    name = name or stem
    if not name or any(c in name for c in "/\\") or name.startswith("."):
        raise ScenarioError(f"name: expected a file name without folders, got {name!r}")
    commands: list[str] = []
    out.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{out.name}.import-", dir=out.parent))
    try:
        full = _convert(source.resolve(), kind, lefthand, scratch, commands)
        try:
            info = analyze_network(full, ramp_edge=ramp_edge)
        except ScenarioError as exc:
            raise ScenarioError(
                f"{source}: after conversion: {str(exc).split(': ', 1)[-1]}"
            ) from None
        ramps = tuple(r.edge for r in info.on_ramps)
        if ramp_index is not None:
            if ramp_index > len(ramps):
                raise ScenarioError(
                    f"ramp index: {source} has {len(ramps)} on-ramp(s) on its main road "
                    f"({', '.join(ramps)}); expected 1..{len(ramps)}, got {ramp_index}"
                )
            info = analyze_network(full, ramp_edge=ramps[ramp_index - 1])
        main, ramp = _region(info, upstream_m, downstream_m)
        net_name = f"{name}.net.xml"
        _netconvert(
            ["-s", full.name, "--keep-edges.explicit", ",".join(main + ramp), "-o", net_name],
            source,
            commands,
            scratch,
        )
        cut = analyze_network(scratch / net_name, main_route=main, ramp_edge=info.ramp_edge)
        toml = _scenario_toml(source, net_name, cut, commands, upstream_m, downstream_m)
        (scratch / "scenario.toml").write_text(toml, encoding="utf-8")
        for f in scratch.iterdir():  # only the scenario stays
            if f.name not in (net_name, "scenario.toml"):
                f.unlink() if f.is_file() else shutil.rmtree(f)
        if out.exists():
            out.rmdir()
        scratch.rename(out)
    except BaseException:
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    return ImportResult(
        folder=out,
        net_path=out / net_name,
        scenario_path=out / "scenario.toml",
        ramp_edge=cut.ramp_edge,
        main_route=cut.main_route,
        on_ramps=ramps,
        commands=tuple(commands),
    )


def _scenario_toml(source: Path, net_name: str, info, commands, up: float, down: float) -> str:
    def q(text: str) -> str:
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'

    description = (
        f"imported from {source.name} by symco import: the on-ramp {info.ramp_edge} and "
        f"{up:g} m of road before its merge point, {down:g} m after"
    )
    lines = [
        f"# made by `symco import` from {source.name}; netconvert runs:",
        *(f"#   {c}" for c in commands),
        f"net = {q(net_name)}",
        f"description = {q(description)}",
        f"ramp_edge = {q(info.ramp_edge)}",
        "main_route = [" + ", ".join(q(e) for e in info.main_route) + "]",
    ]
    return "\n".join(lines) + "\n"
