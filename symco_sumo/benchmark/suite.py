"""A benchmark suite: which networks, traffic densities, AV shares and randomness levels,
how many episodes per cell, from which seed (docs/benchmark.md).

Every cell is one network in demand mode (``TrafficConfig.demand = "flow"``) at one
density (vehicles per hour on each main lane) and one AV share of the traffic (the
agents aside), at one randomness level; every cell plays the same seeds ``seed ..
seed + episodes - 1``, so two policies are compared episode by episode.

The shipped suites are :data:`SUITES`; any TOML file with the same fields is a suite too.
"""

from __future__ import annotations

import dataclasses
import itertools
import tomllib
from dataclasses import dataclass
from pathlib import Path

from symco_sumo.config import MAX_FLOW_VEH_H_LANE, parse_randomness
from symco_sumo.errors import ConfigError, check_number
from symco_sumo.seeds import TEST_SEED

# the published real roads that play as they come, and the one that plays once imported
# (networks/real/SOURCES.md; `import:` builds it with `symco import` the first time)
REAL_ROADS = (
    "networks/real/de_bad_hersfeld_a4/de_bad_hersfeld_a4.net.xml",
    "networks/real/es_alicante_murcia_a7/es_alicante_murcia_a7.net.xml",
    "networks/real/uk_eccles_m602_m60/uk_eccles_m602_m60.net.xml",
    "networks/real/us_i210_pasadena/us_i210_pasadena.net.xml",
    "import:networks/real/us_i24_nashville/us_i24_nashville.net.xml",
)


@dataclass(frozen=True)
class Suite:
    """One declared grid (module docstring)."""

    name: str
    networks: tuple[str, ...]  # network entries (symco_sumo.benchmark.networks.resolve)
    flows_veh_h_lane: tuple[float, ...]  # demand levels: [veh/h] on each main lane
    av_shares: tuple[float, ...]  # AV penetration of the traffic, the agents aside
    randomness: tuple[str, ...] = ("low",)
    episodes: int = 10  # per cell
    seed: int = TEST_SEED  # first episode seed of every cell
    ramp_flow_veh_h: float = 300.0  # [veh/h] behind the mission vehicle on the ramp
    description: str = ""

    def __post_init__(self):
        where = f"suite {self.name!r}"
        for f in ("networks", "flows_veh_h_lane", "av_shares", "randomness"):
            value = getattr(self, f)
            if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
                raise ConfigError(f"{where}: {f}: expected a list, got {value!r}")
            value = tuple(value)
            if not value:
                raise ConfigError(f"{where}: {f}: an empty axis (give at least one value)")
            if len(set(value)) != len(value):
                raise ConfigError(f"{where}: {f}: a value repeats in {list(value)}")
            object.__setattr__(self, f, value)
        for flow in self.flows_veh_h_lane:
            check_number(f"{where}: flows_veh_h_lane", flow, positive=True)
            if flow > MAX_FLOW_VEH_H_LANE:
                raise ConfigError(
                    f"{where}: flows_veh_h_lane: expected at most {MAX_FLOW_VEH_H_LANE:g} veh/h "
                    f"per lane, got {flow:g}"
                )
        for share in self.av_shares:
            check_number(f"{where}: av_shares", share, share=True)
        for level in self.randomness:
            try:
                parse_randomness(level)
            except ConfigError as exc:
                raise ConfigError(f"{where}: randomness: {exc}") from None
        check_number(f"{where}: episodes", self.episodes, positive=True, integer=True)
        check_number(f"{where}: seed", self.seed, nonneg=True, integer=True)
        check_number(f"{where}: ramp_flow_veh_h", self.ramp_flow_veh_h, nonneg=True)

    def grid(self) -> list[dict]:
        """One network's cells: ``{"flow_veh_h_lane", "av_share", "randomness",
        "ramp_flow_veh_h"}`` for every combination, density-major."""
        return [
            {
                "flow_veh_h_lane": float(f),
                "av_share": float(a),
                "randomness": r,
                "ramp_flow_veh_h": float(self.ramp_flow_veh_h),
            }
            for f, a, r in itertools.product(self.flows_veh_h_lane, self.av_shares, self.randomness)
        ]

    def to_dict(self) -> dict:
        return {
            k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(self).items()
        }


SUITES = {
    s.name: s
    for s in (
        Suite(
            name="standard",
            description="the shipped roads, two generated ones and the five real roads that "
            "play, at three densities and three AV shares",
            networks=("merge_paper", "merge_2lane", "merge_curve", "gen:0-1", *REAL_ROADS),
            flows_veh_h_lane=(600.0, 1200.0, 1800.0),
            av_shares=(0.0, 0.25, 0.5),
        ),
        Suite(
            name="real",
            description="the five real roads that play, at three densities and three AV shares",
            networks=REAL_ROADS,
            flows_veh_h_lane=(600.0, 1200.0, 1800.0),
            av_shares=(0.0, 0.25, 0.5),
        ),
        Suite(
            name="quick",
            description="merge_paper alone, two episodes per cell: a first look in a minute",
            networks=("merge_paper",),
            flows_veh_h_lane=(600.0, 1200.0, 1800.0),
            av_shares=(0.0, 0.25, 0.5),
            episodes=2,
        ),
    )
}


def load_suite(spec: str) -> Suite:
    """A shipped suite by name, or a ``.toml`` file with :class:`Suite`'s fields (its
    ``name`` defaults to the file's stem)."""
    if spec in SUITES:
        return SUITES[spec]
    path = Path(spec)
    if path.suffix != ".toml":
        raise ConfigError(
            f"--suite: {spec!r} is no shipped suite ({', '.join(SUITES)}) nor a .toml file"
        )
    if not path.is_file():
        raise ConfigError(f"--suite: {path}: no such file")
    try:
        data = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not a TOML file ({exc})") from None
    fields = {f.name for f in dataclasses.fields(Suite)}
    unknown = sorted(set(data) - fields)
    if unknown:
        raise ConfigError(f"{path}: unknown fields {unknown}; expected some of {sorted(fields)}")
    missing = [f for f in ("networks", "flows_veh_h_lane", "av_shares") if f not in data]
    if missing:
        raise ConfigError(f"{path}: missing {missing[0]!r} (a list)")
    data.setdefault("name", path.stem)
    # networks given relative to the suite file are found from it
    data["networks"] = [_beside(path, n) for n in data["networks"]]
    try:
        return Suite(**data)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None


def _beside(suite_file: Path, entry) -> str:
    if not isinstance(entry, str):
        return entry
    prefix, _, rest = entry.rpartition(":") if entry.startswith("import:") else ("", "", entry)
    candidate = suite_file.parent / rest
    if rest.endswith((".xml", ".toml")) and not Path(rest).is_absolute() and candidate.exists():
        rest = str(candidate)
    return f"{prefix}:{rest}" if prefix else rest
