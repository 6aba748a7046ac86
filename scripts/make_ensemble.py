"""Make one policy of several trained networks: a deployed ensemble (symco_sumo.agents.ensemble).

Each member scores the actions; the ensemble acts on their combination (``--combine``:
``normalized``, each member's Q-values standardised over the actions and averaged,
``mean``, or ``vote``: each member's greedy action one vote). The members must have been trained with the same network, observation, reward
and shield (their runs' config.json, or the config a shipped model carries):

    python scripts/make_ensemble.py runs/fix_s0/policies/policy_000650.pt \\
        runs/fix_s1/policies/policy_000450.pt runs/ft_wide_s0/policies/policy_001100.pt --out runs/ens3

Writes OUT/policy.pt (the ensemble in float32, with the first member's training config
and the members: each one's file and the networks its run trained and validated on, which
``checkpoint_networks`` then unites) and OUT/config.json (the same config, members and
combine), so
that ``symco evaluate --checkpoint OUT/policy.pt``, ``scripts/cross_scenario.py`` and
``scripts/export_model.py OUT --weights policy.pt`` treat it as a run's network.

``--recombine ENSEMBLE`` takes the members of an existing ensemble file instead (a shipped
``models/*.pt`` whose members' files are gone) and writes it again with another
``--combine``; its weights, configs and members are copied unchanged:

    python scripts/make_ensemble.py --recombine models/generalist_ensemble_v1.pt --combine vote --out runs/ens3_vote
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from symco_sumo.agents.config import ENSEMBLE_COMBINES
from symco_sumo.errors import SymcoError


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("members", nargs="*", type=Path, metavar="WEIGHTS",
                   help="two or more weights files (a run's best.pt or policies/policy_N.pt, or models/NAME.pt)")
    p.add_argument("--recombine", type=Path, metavar="ENSEMBLE",
                   help="instead of WEIGHTS: an ensemble file, written again with --combine")
    p.add_argument("--combine", choices=ENSEMBLE_COMBINES, default="normalized",
                   help="normalized (default): each member's Q-values standardised over the actions, then "
                        "averaged; mean: averaged as they are; vote: each member's greedy action one vote, "
                        "ties broken by the normalized average")
    p.add_argument("--out", required=True, type=Path, help="folder for policy.pt and config.json")
    args = p.parse_args()
    if (args.recombine is None) == (not args.members):
        p.error("give either two or more WEIGHTS files or --recombine ENSEMBLE")
    try:
        if args.recombine is not None:
            recombine(args.recombine, args.combine, args.out)
        else:
            make(args.members, args.combine, args.out)
    except SymcoError as e:
        sys.exit(f"error: {e}")


def make(members: list[Path], combine: str, out: Path) -> Path:
    """Write ``out/policy.pt`` and ``out/config.json``; returns the policy file."""
    from symco_sumo.agents.ensemble import ensemble_agent
    from symco_sumo.commands.evaluate import (
        checkpoint_env,
        checkpoint_networks,
        checkpoint_train_config,
    )
    from symco_sumo.errors import CheckpointError
    from symco_sumo.files import write_json, write_torch

    agent, paths = ensemble_agent(members, combine)
    envs = [checkpoint_env(m) for m in paths]
    for path, env in zip(paths[1:], envs[1:], strict=True):
        for key, value in env.items():
            if value != envs[0][key]:
                raise CheckpointError(f"{path}: trained with {key} {value!r}, unlike {paths[0]}'s {envs[0][key]!r}; "
                                      "an ensemble's members play one env")
    config = checkpoint_train_config(paths[0]).to_dict()
    listed = [{"file": str(m), **checkpoint_networks(m)} for m in paths]
    state = agent.deployable_state(half=False) | {"train_config": config, "members": listed, "combine": combine}
    policy = write_torch(out / "policy.pt", state)
    write_json(out / "config.json", {"config": config, "members": listed, "combine": combine})
    print(f"wrote {policy} (an ensemble of {len(paths)} networks, {combine}) and {out / 'config.json'}")
    return policy


def recombine(source: Path, combine: str, out: Path) -> Path:
    """Write the ensemble in ``source`` again as ``out/policy.pt`` and ``out/config.json``
    with ``combine``; the weights (full or half precision, as stored) are unchanged."""
    from symco_sumo.agents.dqn import DQNAgent, read_checkpoint
    from symco_sumo.errors import CheckpointError
    from symco_sumo.files import write_json, write_torch

    state = read_checkpoint(source)
    if int(state.get("config", {}).get("ensemble", 1)) < 2 or "members" not in state:
        raise CheckpointError(f"{source}: not an ensemble (no members); give its weights files as WEIGHTS")
    state = dict(state)
    state["config"] = dict(state["config"], ensemble_combine=combine)
    state["combine"] = combine
    DQNAgent.from_state(state, device="cpu", where=str(source))  # it must still load
    policy = write_torch(out / "policy.pt", state)
    write_json(out / "config.json", {"config": state.get("train_config"), "members": state["members"],
                                     "combine": combine, "recombined_from": str(source)})
    print(f"wrote {policy} ({source} with combine {combine}) and {out / 'config.json'}")
    return policy


if __name__ == "__main__":
    main()
