"""Reproduce the paper's experiments: settings, architectures and the SVO sweep.

    python scripts/reproduce_paper.py --out results/paper [any `symco experiment` option]

Runs ``symco experiment <name> --budget paper --out OUT/<name> ...`` for each of the
three experiments; extra arguments (``--seeds 3``, ``--workers 4``, ``--ray auto``,
``--budget cpu`` …) are passed through unchanged. Re-running resumes where it stopped.
The architectures and the sweep get ``--reuse OUT/settings``: their runs that the
settings grid has already made (Conv3D on HV+SC; λS = 0 and 0.5·(λC + λE)) are copied,
not trained again. Last, ``OUT/cost.md`` and ``cost.csv`` sum the cost of the whole
reproduction, each training counted once.

    python scripts/reproduce_paper.py --cost-of DIR [DIR ...] --out DIR

only writes that cost summary for existing experiment folders (the committed one:
``--cost-of docs/results/settings_full_cpu docs/results/architectures_full_cpu
docs/results/svo_full_cpu --out docs/results``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from symco_sumo.commands import main as symco
from symco_sumo.errors import SymcoError

EXPERIMENTS = ("settings", "architectures", "svo")


def write_cost(dirs: list[Path], out: Path, cores: int) -> Path:
    from symco_sumo.experiments.tables import reproduction_cost, reproduction_cost_markdown
    from symco_sumo.files import write_csv, write_text

    table = reproduction_cost(dirs)
    write_csv(out / "cost.csv", table)
    md = reproduction_cost_markdown(table, cores=cores)
    write_text(out / "cost.md", "# The cost of the reproduction\n\n" + md)
    print(md)
    return out / "cost.md"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument(
        "--out",
        default="results/paper",
        metavar="DIR",
        help="root directory: one experiment directory per experiment (default results/paper)",
    )
    p.add_argument(
        "--only",
        default=",".join(EXPERIMENTS),
        metavar="LIST",
        help=f"comma-separated subset of {','.join(EXPERIMENTS)}",
    )
    p.add_argument(
        "--cost-of",
        nargs="+",
        default=None,
        metavar="DIR",
        help="train nothing: write OUT/cost.md for these experiment folders",
    )
    p.add_argument(
        "--cores",
        type=int,
        default=2,
        metavar="N",
        help="trials run at once, for the wall time in cost.md (default 2)",
    )
    args, rest = p.parse_known_args(argv)
    if args.cores < 1:
        p.error(f"--cores: expected a whole number of at least 1, got {args.cores}")
    out = Path(args.out)
    if args.cost_of:
        if rest:
            p.error(f"--cost-of trains nothing: unexpected {' '.join(rest)}")
        try:
            print(f"wrote {write_cost([Path(d) for d in args.cost_of], out, args.cores)}")
        except SymcoError as e:
            print(f"reproduce_paper: {e}", file=sys.stderr)
            return 2
        return 0
    if "--budget" not in rest:
        rest = ["--budget", "paper", *rest]
    names = [n.strip() for n in args.only.split(",") if n.strip()]
    for name in names:
        if name not in EXPERIMENTS:
            p.error(f"--only: unknown experiment {name!r}")
    for name in names:
        reuse = (
            ["--reuse", str(out / "settings")]
            if name != "settings" and (out / "settings" / "trials").is_dir()
            else []
        )
        rc = symco(["experiment", name, *rest, *reuse, "--out", str(out / name)])
        if rc:
            return rc
    done = [out / n for n in EXPERIMENTS if (out / n / "trials").is_dir()]
    print(f"wrote {write_cost(done, out, args.cores)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
