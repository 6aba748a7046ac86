"""``symco select``: re-select a run's deployed network on more networks and episodes than
its in-run checks (:mod:`symco_sumo.training.reselect`)."""

from __future__ import annotations

from pathlib import Path

from symco_sumo.commands.common import add_quiet, nonneg_int, positive_int
from symco_sumo.seeds import RESELECT_SEED

RULES = (
    "pooled",
    "targets",
    "within",
)  # symco_sumo.training.reselect.RULES (that module loads pandas)


def register(sub) -> None:
    p = sub.add_parser(
        "select",
        help="re-select a run's deployed network on more networks (its kept checks, or weights files)",
        description="Replay a run's best kept networks (its --top validation checks by its own score, from "
        "policies/ of a run trained with --keep-every) on more networks and episodes than its in-run checks, "
        "and rank them: OUT/reselect.csv (one row per candidate and network, rewritten after every row; a "
        "rerun with the same --out skips the rows it holds) and OUT/reselect.md (one row per candidate, the "
        "winner first, the command in its header). Each network plays with the observation, reward and "
        "shield the run trained with, on seeds --seed.. (the same for every candidate and network). "
        "None of --networks may be a training network of the run unless --with-training-networks; a "
        "held-out test network should not be among them (choosing on it chooses on the test set).",
    )
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument(
        "--run",
        type=Path,
        metavar="DIR",
        help="a run directory with validation_log.csv and policies/ (train with --validate-every "
        "and --keep-every a multiple of it)",
    )
    which.add_argument(
        "--weights",
        type=Path,
        nargs="+",
        metavar="FILE",
        help="instead of a run's checks: replay these weights files (say, an ensemble made by "
        "symco ensemble, or shipped models), each one candidate; they must share the "
        "observation, reward and shield",
    )
    which.add_argument(
        "--combine",
        type=Path,
        nargs="+",
        metavar="DIR",
        help="instead of replaying: rank together the candidates of these earlier --out folders "
        "(say, one per run) by --rule; each must hold every network of the others, with "
        "one episode count",
    )
    p.add_argument(
        "--networks",
        nargs="+",
        metavar="NET",
        help="with --run or --weights (required): the selection networks, the forms of "
        "`symco train --networks` (shipped names, .net.xml or scenario.toml files, folders, "
        "gen:A-B); none of the run's training networks",
    )
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=20,
        metavar="N",
        help="episodes per network and candidate (default 20)",
    )
    p.add_argument(
        "--top",
        type=positive_int,
        default=6,
        metavar="K",
        help="with --run: how many of the run's best checks to replay (default 6)",
    )
    p.add_argument(
        "--candidates",
        type=nonneg_int,
        nargs="+",
        default=(),
        metavar="EPISODE",
        help="with --run: replay these checked episodes too (say, the peak of the training "
        "episodes' merges); each must have its network kept",
    )
    p.add_argument(
        "--with-training-networks",
        action="store_true",
        help="allow the run's training networks among --networks (training data, on seeds it never "
        "trained on): a network that forgot one of them shows it",
    )
    p.add_argument(
        "--rule",
        choices=RULES,
        default="pooled",
        help="pooled (default): crash rate + merge-failed rate over all episodes, then the longer "
        "distance (the in-run rule); targets: the mean over networks of each one's excess over "
        "crashed 5%% and merge failed 10%% (the generalization targets), then as pooled; "
        "within: the most networks within both targets, then as targets",
    )
    p.add_argument(
        "--seed",
        type=nonneg_int,
        default=RESELECT_SEED,
        metavar="S",
        help=f"first episode seed (default {RESELECT_SEED:,}: apart from the training seeds, the "
        "in-run validation seeds from 500,000 and the test seeds from 10,000)",
    )
    p.add_argument(
        "--randomness",
        default="low",
        metavar="LEVEL",
        help="spawn spread: low, medium, high or a positive number (default low)",
    )
    p.add_argument(
        "--out",
        required=True,
        type=Path,
        metavar="DIR",
        help="directory for reselect.csv and reselect.md",
    )
    add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from symco_sumo.errors import ConfigError
    from symco_sumo.training.reselect import Selection, combine, replay

    if args.combine:
        extra = [
            o
            for o, given in (("--networks", args.networks), ("--candidates", args.candidates))
            if given
        ]
        if extra:
            raise ConfigError(
                f"--combine: plays nothing; {' and '.join(extra)} are for --run or --weights"
            )
        csv, md = combine(args.combine, args.rule, args.out)
    else:
        if args.weights and args.candidates:
            raise ConfigError(
                "--candidates: with --run (episodes of its checks), not with --weights"
            )
        sel = Selection(
            out=args.out,
            networks=tuple(args.networks or ()),
            run=args.run,
            weights=tuple(args.weights or ()),
            episodes=args.episodes,
            top=args.top,
            candidates=tuple(args.candidates),
            with_training_networks=args.with_training_networks,
            rule=args.rule,
            seed=args.seed,
            randomness=args.randomness,
        )
        csv, md = replay(sel, progress=not args.quiet)
    print(f"wrote {csv} and {md}")
    return 0
