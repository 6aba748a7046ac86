"""``symco import``: an OpenStreetMap extract or a ``.net.xml`` -> a ready scenario folder."""

from __future__ import annotations

from symco_sumo.commands.common import positive_float, positive_int


def register(sub) -> None:
    p = sub.add_parser(
        "import",
        help="make a scenario folder from an OpenStreetMap extract or any .net.xml",
        description="Convert SOURCE with the netconvert options SUMO users use for motorways "
        "(motorways, trunk roads and their links kept; on-ramps' acceleration lanes guessed; "
        "geometry simplified; interchange junctions joined; docs/scenario.md), cut it to the "
        "road around one on-ramp and write OUT/NAME.net.xml with OUT/scenario.toml, which "
        "names the ramp and the main road. Play it with --net OUT/scenario.toml; "
        "`symco inspect --net OUT/scenario.toml` explains what was found. Nothing is "
        "written unless the result is a playable merge.",
    )
    p.add_argument(
        "source",
        metavar="SOURCE",
        help="an OpenStreetMap extract (.osm, .osm.xml[.gz]) or a .net.xml[.gz]",
    )
    p.add_argument(
        "--out", required=True, metavar="DIR", help="the scenario folder to write (new or empty)"
    )
    p.add_argument(
        "--name",
        default=None,
        metavar="NAME",
        help="the network's file name; default SOURCE's name",
    )
    which = p.add_mutually_exclusive_group()
    which.add_argument(
        "--ramp-edge",
        default=None,
        metavar="EDGE",
        help="the on-ramp to keep (an edge that enters the main road, or one further up its chain)",
    )
    which.add_argument(
        "--ramp",
        type=positive_int,
        default=None,
        metavar="K",
        help="keep the K-th on-ramp of the main road (1: the first downstream of its start); "
        "default: the ramp `symco inspect` would use (the first with an acceleration lane)",
    )
    p.add_argument(
        "--upstream",
        type=positive_float,
        default=1500.0,
        metavar="M",
        help="metres of main road (and of the ramp's chain) kept before the merge point; default 1500",
    )
    p.add_argument(
        "--downstream",
        type=positive_float,
        default=1000.0,
        metavar="M",
        help="metres of main road kept after the merge point; default 1000",
    )
    p.add_argument(
        "--lefthand",
        action="store_true",
        help="the extract's country drives on the left (OSM does not say; a .net.xml keeps its own)",
    )
    p.set_defaults(func=run)


def run(args) -> int:
    from symco_sumo.files import shown_path
    from symco_sumo.sim.importer import import_scenario

    result = import_scenario(
        args.source,
        args.out,
        name=args.name,
        ramp_edge=args.ramp_edge,
        ramp_index=args.ramp,
        upstream_m=args.upstream,
        downstream_m=args.downstream,
        lefthand=args.lefthand,
    )
    print(f"on-ramps of the main road, upstream first: {', '.join(result.on_ramps)}")
    print(f"kept: the on-ramp {result.ramp_edge} and {len(result.main_route)} main-road edges")
    print(f"wrote {shown_path(result.net_path)} and {shown_path(result.scenario_path)}")
    print(f"next: symco inspect --net {shown_path(result.scenario_path)}")
    return 0
