"""Shipped scenarios (``networks/<name>/``) and how a config names its network.

A scenario is data: a ``.net.xml`` plus, optionally, a ``scenario.toml`` beside it with
``main_route`` / ``ramp_edge`` overrides and a ``description``. Any other network is
used through ``net_path`` (CLI ``--net``) with the same optional overrides.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from symco_sumo.errors import ScenarioError
from symco_sumo.resources import data_dirs
from symco_sumo.sim.network import load_scenario_file

NETWORKS_DIR = data_dirs().networks


@dataclass(frozen=True)
class ScenarioSource:
    net_path: Path
    main_route: tuple[str, ...] | None = None
    ramp_edge: str | None = None
    routes_path: Path | None = None
    description: str = ""


def shipped_scenarios() -> list[str]:
    """Names of the scenarios under ``networks/``."""
    if not NETWORKS_DIR.is_dir():
        return []
    return sorted(p.name for p in NETWORKS_DIR.iterdir() if (p / f"{p.name}.net.xml").exists())


def resolve(scenario: str | None = None, net_path=None, main_route=None, ramp_edge=None,
            routes_path=None) -> ScenarioSource:
    """Turn a scenario name, a ``.net.xml`` or a ``scenario.toml`` into a source."""
    toml: dict = {}
    if net_path is not None:
        net = Path(net_path)
        if net.suffix == ".toml":
            toml = load_scenario_file(net)
            net = toml["net"]
        elif (net.parent / "scenario.toml").exists() and net.suffix == ".xml":
            toml = load_scenario_file(net.parent / "scenario.toml")
            if Path(toml["net"]).resolve() != net.resolve():
                toml = {}
    else:
        names = shipped_scenarios()
        if scenario not in names:
            raise ScenarioError(
                f"unknown scenario {scenario!r}; shipped scenarios: {', '.join(names) or 'none'} "
                "(or pass a .net.xml with --net)"
            )
        net = NETWORKS_DIR / scenario / f"{scenario}.net.xml"
        if (NETWORKS_DIR / scenario / "scenario.toml").exists():
            toml = load_scenario_file(NETWORKS_DIR / scenario / "scenario.toml")
    routes = routes_path if routes_path is not None else toml.get("routes")
    if routes is not None:
        routes = Path(routes)
        if not routes.is_file():
            raise ScenarioError(f"{routes}: route file not found")
    return ScenarioSource(
        net_path=Path(net),
        main_route=tuple(main_route) if main_route else (tuple(toml["main_route"]) if toml.get("main_route") else None),
        ramp_edge=ramp_edge or toml.get("ramp_edge"),
        routes_path=routes,
        description=toml.get("description", ""),
    )
