"""``symco export``: ship a trained network with its card, or remake the shipped models'
table (``--table``); both through :mod:`symco_sumo.cards`."""

from __future__ import annotations

import argparse
import shlex
from pathlib import Path

from symco_sumo.commands.common import positive_int

LEVELS = ("low", "medium", "high")  # symco_sumo.cards.LEVELS
RESULTS = "docs/results/models"


def level_list(text: str) -> list[str]:
    """``low,medium,high`` (some of them, comma-separated)."""
    out = [v.strip().lower() for v in text.split(",") if v.strip()]
    bad = [v for v in out if v not in LEVELS]
    if bad or not out:
        raise argparse.ArgumentTypeError(
            f"expected some of {', '.join(LEVELS)} (comma-separated), got {text!r}"
        )
    return out


def register(sub) -> None:
    p = sub.add_parser(
        "export",
        help="ship a run's network as models/NAME.pt with its card; --table: the shipped models' table",
        description="symco export RUN --name NAME --command CMD --commit SHA: models/NAME.pt (the online "
        "network in half precision, with the run's training config) and its card models/NAME.md (command, "
        "commit, seed, scenario or networks, the deployed network and why, the test table at each randomness "
        "level beside the scripted idle and cooperative rows, the validation history); the test table also "
        "as RESULTS/NAME_test.csv. The test is measured on seeds 10000.. (apart from the training and "
        "validation seeds) before any file is written. "
        "symco export --table [--model PATH ...]: every shipped model greedy in every AV at each level, in "
        "the env it was trained in, beside the scripted rows: RESULTS/models_table.csv and models_table.md "
        "(roughly 1 min per model per level at 200 episodes on one core, as much again for the baselines). "
        "One row again: symco evaluate --checkpoint models/NAME.pt --episodes 200 --randomness LEVEL --out DIR.",
    )
    p.add_argument(
        "run",
        nargs="?",
        type=Path,
        metavar="RUN",
        help="a training run directory (the --out of symco train, or of symco ensemble); not with --table",
    )
    card = p.add_argument_group("a model and its card (RUN)")
    card.add_argument(
        "--name",
        default=None,
        metavar="NAME",
        help="model name: models/NAME.pt and models/NAME.md (required with RUN)",
    )
    card.add_argument(
        "--weights",
        default="auto",
        metavar="WHICH",
        help="which weights of the run: auto (default; = best.pt where the run has it), best, "
        "latest, disseminated, or a file of the run such as policies/policy_000650.pt (a "
        "network kept by --keep-every)",
    )
    card.add_argument(
        "--command",
        default=None,
        metavar="CMD",
        help="the command that trained the run, for the card (required with RUN)",
    )
    card.add_argument(
        "--commit",
        default=None,
        metavar="SHA",
        help="the commit the run was trained on, for the card (required with RUN)",
    )
    card.add_argument(
        "--selection",
        type=Path,
        default=None,
        metavar="MD",
        help="the re-selection table that chose --weights (symco select's reselect.md), "
        "copied into the card",
    )
    card.add_argument(
        "--networks-table",
        type=Path,
        default=None,
        metavar="MD",
        help="a per-network test table (symco evaluate --baselines' cross_scenario.md), copied "
        "into the card, for a model trained over a pool of networks",
    )
    card.add_argument(
        "--models",
        type=Path,
        default=Path("models"),
        metavar="DIR",
        help="output folder of NAME.pt and NAME.md (default models)",
    )
    table = p.add_argument_group("the shipped models' table (--table)")
    table.add_argument(
        "--table",
        action="store_true",
        help="instead of RUN: write RESULTS/models_table.csv and models_table.md, the README's "
        "'Does it learn?' table, from the shipped weights",
    )
    table.add_argument(
        "--model",
        action="append",
        type=Path,
        default=None,
        metavar="PATH",
        help="with --table: a model file (models/NAME.pt, or a run's best.pt / policy.pt); "
        "repeatable. Default: every models/*.pt of the current directory",
    )
    table.add_argument(
        "--no-baselines",
        action="store_true",
        help="with --table: skip the scripted rows idle and cooperative formation",
    )
    both = p.add_argument_group("both")
    both.add_argument(
        "--episodes",
        type=positive_int,
        default=200,
        metavar="N",
        help="test episodes per policy and randomness level, seeds 10000..10000+N-1 (default 200)",
    )
    both.add_argument(
        "--levels",
        type=level_list,
        default=list(LEVELS),
        metavar="LIST",
        help="randomness levels of the test table, comma-separated of low, medium, high "
        "(default low,medium,high)",
    )
    both.add_argument(
        "--results",
        type=Path,
        default=Path(RESULTS),
        metavar="DIR",
        help=f"folder of NAME_test.csv, or of the models table with --table (default {RESULTS})",
    )
    p.set_defaults(func=run)


def table_command(args) -> str:
    """The ``symco export --table`` command line that remakes this table."""
    words = ["symco", "export", "--table"]
    for m in args.model or ():
        words += ["--model", str(m)]
    words += ["--episodes", str(args.episodes), "--levels", ",".join(args.levels)]
    if args.no_baselines:
        words.append("--no-baselines")
    if str(args.results) != RESULTS:
        words += ["--results", str(args.results)]
    return shlex.join(words)


def run(args) -> int:
    import functools

    from symco_sumo.errors import ConfigError

    log = functools.partial(print, flush=True)
    if args.table:
        from symco_sumo.cards import models_table

        given = [
            o
            for o, v in (
                ("RUN", args.run),
                ("--name", args.name),
                ("--command", args.command),
                ("--commit", args.commit),
                ("--selection", args.selection),
                ("--networks-table", args.networks_table),
            )
            if v is not None
        ]
        if given:
            raise ConfigError(
                f"--table: writes the models table; {', '.join(given)} are for exporting a RUN"
            )
        paths = args.model or sorted(Path("models").glob("*.pt"))
        if not paths:
            raise ConfigError(f"{Path('models').resolve()}: no *.pt models; give --model PATH")
        csv, md = models_table(
            paths,
            args.results,
            command=table_command(args),
            levels=args.levels,
            episodes=args.episodes,
            baselines=not args.no_baselines,
            log=log,
        )
        print(f"wrote {csv} and {md}")
        return 0
    if args.model or args.no_baselines:
        raise ConfigError("--model and --no-baselines: only with --table")
    missing = [
        o
        for o, v in (
            ("RUN", args.run),
            ("--name", args.name),
            ("--command", args.command),
            ("--commit", args.commit),
        )
        if v is None
    ]
    if missing:
        raise ConfigError(f"{', '.join(missing)}: required to export a run (or give --table)")
    from symco_sumo.cards import export_model

    model, card, csv = export_model(
        args.run,
        args.name,
        command=args.command,
        commit=args.commit,
        weights=args.weights,
        selection=args.selection,
        networks_table=args.networks_table,
        episodes=args.episodes,
        levels=args.levels,
        models=args.models,
        results=args.results,
        log=log,
    )
    print(f"wrote {model}, {card} and {csv}")
    return 0
