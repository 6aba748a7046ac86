"""Shipped scenarios (``networks/<name>/``) and how a config names its network.

A scenario is data: a ``.net.xml`` plus, optionally, a ``scenario.toml`` beside it with
``main_route`` / ``ramp_edge`` overrides and a ``description``. Any other network is
used through ``net_path`` (CLI ``--net``) with the same optional overrides.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from symco_sumo.errors import ScenarioError, SymcoError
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


def resolve(
    scenario: str | None = None, net_path=None, main_route=None, ramp_edge=None, routes_path=None
) -> ScenarioSource:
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
        main_route=tuple(main_route)
        if main_route
        else (tuple(toml["main_route"]) if toml.get("main_route") else None),
        ramp_edge=ramp_edge or toml.get("ramp_edge"),
        routes_path=routes,
        description=toml.get("description", ""),
    )


# ---------------------------------------------------------------------- network pools
#: the most networks one ``gen:A-B`` may name (each is built with netconvert)
MAX_GENERATED = 1000
#: where ``gen:A-B`` builds the generator's networks (the default of ``symco generate --out``)
GENERATED_DIR = Path("runs/generated")


def _generated(first: int, last: int, root: Path) -> list[str]:
    """Networks of generator seeds ``first..last`` under ``root``: built with netconvert
    once (a folder whose spec.json is the seed's draw is reused), never checked here."""
    from symco_sumo.sim.generate import MergeSpec, read_spec, write_network

    nets = []
    for seed in range(first, last + 1):
        name = f"gen_{seed}"
        net = root / name / f"{name}.net.xml"
        spec = MergeSpec.sample(seed)
        try:
            current = net.is_file() and read_spec(net.parent) == spec
        except SymcoError:
            current = False
        if not current:
            net = write_network(spec, root, name, seed=seed)
        nets.append(str(net))
    return nets


def _directory(folder: Path) -> list[str]:
    """A ``symco generate`` folder (its qualified networks, by generated.csv) or any folder
    of networks (every ``*.net.xml`` in it and in its subfolders, sorted)."""
    import csv

    table = folder / "generated.csv"
    if table.is_file():
        with table.open(newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        if rows and not {"net", "status"} <= set(rows[0]):
            raise ScenarioError(
                f"{table}: expected the columns 'net' and 'status' of `symco generate`"
            )
        nets = [str(folder / r["net"]) for r in rows if r["status"] == "qualified"]
        if not nets:
            raise ScenarioError(
                f"{table}: no network there qualified (status 'qualified'); list the .net.xml "
                "files to train on them anyway, or generate more"
            )
        return nets
    nets = sorted({str(p) for p in (*folder.glob("*.net.xml"), *folder.glob("*/*.net.xml"))})
    if not nets:
        raise ScenarioError(f"{folder}: no .net.xml in it or in its subfolders")
    return nets


def expand_networks(specs, generated_dir: Path | str = GENERATED_DIR) -> tuple[str, ...]:
    """A pool of networks from the command line's ``--networks`` items, in order, without
    repeats. Each item is one of:

    - a shipped scenario name (``merge_paper``);
    - a ``.net.xml`` or a ``scenario.toml``;
    - a folder: the networks ``symco generate`` qualified there (its ``generated.csv``), or,
      in any other folder, every ``*.net.xml`` in it and its subfolders;
    - ``gen:A-B`` (or ``gen:A``): the generator's networks of seeds A..B, built under
      ``generated_dir`` with netconvert the first time (not checked for the premise: run
      ``symco generate`` and give its folder for qualified networks only).

    Returns scenario names and file paths, the entries of ``EnvConfig.networks``.
    """
    names = set(shipped_scenarios())
    out: list[str] = []
    for item in specs:
        text = str(item).strip()
        if not text:
            raise ScenarioError("networks: an empty entry")
        if text.startswith("gen:"):
            first, sep, last = text[4:].partition("-")
            try:
                a, b = int(first), int(last) if sep else int(first)
            except ValueError:
                raise ScenarioError(
                    f"networks: {text!r}: expected gen:A-B with generator seeds A <= B"
                ) from None
            if a < 0 or b < a:
                raise ScenarioError(
                    f"networks: {text!r}: expected gen:A-B with generator seeds 0 <= A <= B"
                )
            if b - a + 1 > MAX_GENERATED:
                raise ScenarioError(
                    f"networks: {text!r}: {b - a + 1:,} networks; expected at most {MAX_GENERATED:,} "
                    "in one gen:A-B (each is built with netconvert)"
                )
            found = _generated(a, b, Path(generated_dir))
        elif text in names:
            found = [text]
        else:
            path = Path(text)
            if path.is_dir():
                found = _directory(path)
            elif path.is_file():
                found = [text]
            else:
                raise ScenarioError(
                    f"networks: {text!r} is not a shipped scenario ({', '.join(sorted(names))}), "
                    "a .net.xml, a scenario.toml, a folder of networks or gen:A-B"
                )
        out.extend(n for n in found if n not in out)
    if not out:
        raise ScenarioError("networks: expected at least one network")
    return tuple(out)


def expand_weighted(
    specs, weights, generated_dir: Path | str = GENERATED_DIR
) -> tuple[tuple[str, ...], tuple[float, ...]]:
    """:func:`expand_networks` with one draw weight per item (``--network-weights``): each
    network an item names gets the item's weight. Returns the pool and its weights."""
    specs, weights = list(specs), list(weights)
    if len(weights) != len(specs):
        raise ScenarioError(
            f"network weights: expected one per --networks item ({len(specs)}), got {len(weights)}"
        )
    pool: list[str] = []
    out: list[float] = []
    for item, w in zip(specs, weights, strict=True):
        if not (isinstance(w, (int, float)) and 0 < w < float("inf")):
            raise ScenarioError(
                f"network weights: {item!r}: expected a finite number > 0, got {w!r}"
            )
        for net in expand_networks([item], generated_dir):
            if net in pool:
                raise ScenarioError(
                    f"networks: {net} is named by two items; with --network-weights "
                    "each network takes one weight"
                )
            pool.append(net)
            out.append(float(w))
    return tuple(pool), tuple(out)


# the stream of an episode seed that draws its network from a pool (apart from the traffic's)
NETWORK_STREAM = 0x6E6574


def draw_network(seed: int, n: int, weights=None) -> int:
    """Index of the network that episode ``seed`` plays in a pool of ``n``: uniform, or in
    proportion to ``weights`` (one number > 0 per network)."""
    if n == 1:
        return 0
    import numpy as np

    rng = np.random.default_rng([NETWORK_STREAM, int(seed)])
    if weights is None:
        return int(rng.integers(n))
    p = np.asarray(weights, dtype=float)
    if p.shape != (n,) or not (np.isfinite(p).all() and (p > 0).all()):
        raise ValueError(f"weights: expected {n} finite numbers > 0, got {list(weights)}")
    with np.errstate(over="ignore"):
        total = p.sum()
    if not np.isfinite(total):  # huge weights: their ratios are what counts
        p = p / p.max()
        total = p.sum()
    return int(rng.choice(n, p=p / total))


def network_source(entry: str) -> ScenarioSource:
    """The :class:`ScenarioSource` of one ``EnvConfig.networks`` entry."""
    return resolve(scenario=entry) if entry in shipped_scenarios() else resolve(net_path=entry)


def same_network(a: str, b: str) -> bool:
    """Whether two pool entries name the same .net.xml."""
    return network_source(a).net_path.resolve() == network_source(b).net_path.resolve()
