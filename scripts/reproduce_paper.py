"""Reproduce the paper's experiments: settings, architectures and the SVO sweep.

    python scripts/reproduce_paper.py --out results/paper [any `symco experiment` option]

Runs ``symco experiment <name> --budget paper --out OUT/<name> ...`` for each of the
three experiments; extra arguments (``--seeds 3``, ``--workers 4``, ``--ray auto``,
``--budget cpu`` …) are passed through unchanged. Re-running resumes where it stopped.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from symco_sumo.commands import main as symco

EXPERIMENTS = ("settings", "architectures", "svo")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="results/paper", metavar="DIR",
                   help="root directory: one experiment directory per experiment (default results/paper)")
    p.add_argument("--only", default=",".join(EXPERIMENTS), metavar="LIST",
                   help=f"comma-separated subset of {','.join(EXPERIMENTS)}")
    args, rest = p.parse_known_args(argv)
    if "--budget" not in rest:
        rest = ["--budget", "paper", *rest]
    for name in [n.strip() for n in args.only.split(",") if n.strip()]:
        if name not in EXPERIMENTS:
            p.error(f"--only: unknown experiment {name!r}")
        rc = symco(["experiment", name, *rest, "--out", str(Path(args.out) / name)])
        if rc:
            return rc
    return 0


if __name__ == "__main__":
    sys.exit(main())
