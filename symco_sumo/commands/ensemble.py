"""``symco ensemble``: one policy of several trained networks (:mod:`symco_sumo.training.ensemble`)."""

from __future__ import annotations

from pathlib import Path

from symco_sumo.agents.config import ENSEMBLE_COMBINES


def register(sub) -> None:
    p = sub.add_parser(
        "ensemble",
        help="make one policy of several trained networks (a deployed ensemble)",
        description="Each member scores the actions and the ensemble acts on their combination. The "
        "members must have been trained with the same network, observation, reward and shield (their runs' "
        "config.json, or the config a shipped model carries). Writes OUT/policy.pt (float32, with the first "
        "member's training config and each member's file and training / validation networks) and "
        "OUT/config.json, so that `symco evaluate --checkpoint OUT/policy.pt`, `symco evaluate --baselines` "
        "and `symco export OUT --weights policy.pt` treat it as a run's network. --recombine writes the "
        "members of an existing ensemble file again with another --combine (weights unchanged).",
    )
    p.add_argument(
        "members",
        nargs="*",
        type=Path,
        metavar="WEIGHTS",
        help="two or more weights files (a run's best.pt or policies/policy_N.pt, or models/NAME.pt)",
    )
    p.add_argument(
        "--recombine",
        type=Path,
        metavar="ENSEMBLE",
        help="instead of WEIGHTS: an ensemble file (say a shipped models/*.pt whose members' files "
        "are gone), written again with --combine; its weights, configs and members are copied "
        "unchanged",
    )
    p.add_argument(
        "--combine",
        choices=ENSEMBLE_COMBINES,
        default="normalized",
        help="normalized (default): each member's Q-values standardised over the actions, then "
        "averaged; mean: averaged as they are; vote: each member's greedy action one vote, "
        "ties broken by the normalized average",
    )
    p.add_argument(
        "--out",
        required=True,
        type=Path,
        metavar="DIR",
        help="folder for policy.pt and config.json (made if missing)",
    )
    p.set_defaults(func=run)


def run(args) -> int:
    from symco_sumo.errors import ConfigError
    from symco_sumo.training.ensemble import make, recombine

    if (args.recombine is None) == (not args.members):
        raise ConfigError("give either two or more WEIGHTS files or --recombine ENSEMBLE")
    if args.recombine is not None:
        policy, config = recombine(args.recombine, args.combine, args.out)
        print(f"wrote {policy} ({args.recombine} with combine {args.combine}) and {config}")
    else:
        policy, config = make(args.members, args.combine, args.out)
        print(
            f"wrote {policy} (an ensemble of {len(args.members)} networks, {args.combine}) and {config}"
        )
    return 0
