"""One policy of several trained networks, as a file (``symco ensemble``); the network
itself is :mod:`symco_sumo.agents.ensemble`.

Each member scores the actions; the ensemble acts on their combination (``normalized``:
each member's Q-values standardised over the actions and averaged; ``mean``; ``vote``:
each member's greedy action one vote). The members must have been trained with the same
network, observation, reward and shield (their runs' config.json, or the config a
shipped model carries).

:func:`make` writes OUT/policy.pt (the ensemble in float32, with the first member's
training config and the members: each one's file and the networks its run trained and
validated on, which :func:`~symco_sumo.training.checkpoints.checkpoint_networks` then
unites) and OUT/config.json (the same config, members and combine), so that ``symco
evaluate --checkpoint OUT/policy.pt``, ``symco evaluate --baselines`` and ``symco export
OUT --weights policy.pt`` treat it as a run's network. :func:`recombine` writes the
members of an existing ensemble file again (a shipped ``models/*.pt`` whose members'
files are gone) with another combination; its weights, configs and members are copied
unchanged.
"""

from __future__ import annotations

from pathlib import Path

from symco_sumo.errors import CheckpointError, ConfigError


def _out_dir(out: Path) -> Path:
    """The output folder, made; a file there is a ConfigError naming it."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{out}: --out is a file, not a directory")
    out.mkdir(parents=True, exist_ok=True)
    return out


def make(members: list[Path], combine: str, out: Path) -> tuple[Path, Path]:
    """Write ``out/policy.pt`` and ``out/config.json`` of the ensemble of ``members``;
    returns both. Unlike members (another observation, reward or shield, or another
    network) are a CheckpointError, before anything is written."""
    from symco_sumo.agents.ensemble import ensemble_agent
    from symco_sumo.files import write_json, write_torch
    from symco_sumo.training.checkpoints import (
        checkpoint_env,
        checkpoint_networks,
        checkpoint_train_config,
    )

    if Path(out).is_file():
        raise ConfigError(f"{out}: --out is a file, not a directory")
    agent, paths = ensemble_agent(members, combine)
    envs = [checkpoint_env(m) for m in paths]
    for path, env in zip(paths[1:], envs[1:], strict=True):
        for key, value in env.items():
            if value != envs[0][key]:
                raise CheckpointError(
                    f"{path}: trained with {key} {value!r}, unlike {paths[0]}'s {envs[0][key]!r}; "
                    "an ensemble's members play one env"
                )
    config = checkpoint_train_config(paths[0]).to_dict()
    listed = [{"file": str(m), **checkpoint_networks(m)} for m in paths]
    state = agent.deployable_state(half=False) | {
        "train_config": config,
        "members": listed,
        "combine": combine,
    }
    out = _out_dir(out)
    policy = write_torch(out / "policy.pt", state)
    return policy, write_json(
        out / "config.json", {"config": config, "members": listed, "combine": combine}
    )


def recombine(source: Path, combine: str, out: Path) -> tuple[Path, Path]:
    """Write the ensemble in ``source`` again as ``out/policy.pt`` and ``out/config.json``
    with ``combine``; the weights (full or half precision, as stored) are unchanged."""
    from symco_sumo.agents.config import ENSEMBLE_COMBINES
    from symco_sumo.agents.dqn import DQNAgent, read_checkpoint
    from symco_sumo.files import write_json, write_torch

    if combine not in ENSEMBLE_COMBINES:
        raise ConfigError(
            f"--combine: expected one of {', '.join(ENSEMBLE_COMBINES)}, got {combine!r}"
        )
    if Path(out).is_file():
        raise ConfigError(f"{out}: --out is a file, not a directory")
    state = read_checkpoint(source)
    if int(state.get("config", {}).get("ensemble", 1)) < 2 or "members" not in state:
        raise CheckpointError(
            f"{source}: not an ensemble (no members); give its weights files as WEIGHTS"
        )
    state = dict(state)
    state["config"] = dict(state["config"], ensemble_combine=combine)
    state["combine"] = combine
    DQNAgent.from_state(state, device="cpu", where=str(source))  # it must still load
    out = _out_dir(out)
    policy = write_torch(out / "policy.pt", state)
    return policy, write_json(
        out / "config.json",
        {
            "config": state.get("train_config"),
            "members": state["members"],
            "combine": combine,
            "recombined_from": str(source),
        },
    )
