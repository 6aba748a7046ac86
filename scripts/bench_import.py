"""How long `symco import` and `symco inspect` take on a 100 km motorway (one core).

    python scripts/bench_import.py [--episodes 30] [--net PATH]

The network: the 95 km A-7 near Alicante (networks/real/es_alicante_murcia_a7). Figures:
the analysis of the whole road (what every command that opens it does first), `symco
import` of it (three netconvert runs and the analyses), and `symco inspect` (the probes,
EPISODES episodes each, and the placement check) on the whole road and on the imported
cut, each against the analysis of merge_paper in the same invocation.
"""

from __future__ import annotations

import argparse
import tempfile
import time
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "real" / "es_alicante_murcia_a7" / "es_alicante_murcia_a7.net.xml"


def timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def main(argv=None) -> int:
    from symco_sumo.environment import _NETWORK_CACHE, make_config
    from symco_sumo.scenario_report import scenario_report
    from symco_sumo.scenarios import resolve
    from symco_sumo.sim.importer import import_scenario
    from symco_sumo.sim.network import analyze_network

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=30, help="episodes per probe (default 30)")
    ap.add_argument("--net", type=Path, default=NET, help="the long road (default the A-7)")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    base = timed(lambda: analyze_network(resolve("merge_paper").net_path))
    info = analyze_network(args.net)
    analyse = timed(lambda: analyze_network(args.net))
    km = info.frame.length / 1000.0
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "cut"
        imp = timed(lambda: import_scenario(args.net, out))
        _NETWORK_CACHE.clear()
        whole = timed(
            lambda: scenario_report(
                make_config(net_path=str(args.net)), args.episodes, progress=False
            )
        )
        _NETWORK_CACHE.clear()
        cut = timed(
            lambda: scenario_report(
                make_config(net_path=str(out / "scenario.toml")), args.episodes, progress=False
            )
        )
    print(
        f"road: {args.net.name}, {km:.1f} km, {len(info.main_route)} main-road edges, {len(info.on_ramps)} on-ramps"
    )
    print(f"analysis of merge_paper (baseline):  {base:7.2f} s")
    print(
        f"analysis of the whole road:          {analyse:7.2f} s  ({analyse / base:.0f}x the baseline)"
    )
    print(f"symco import (3 netconvert runs):    {imp:7.2f} s")
    print(f"symco inspect, whole road, {args.episodes} ep/probe: {whole:7.2f} s")
    print(f"symco inspect, imported cut:         {cut:7.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
