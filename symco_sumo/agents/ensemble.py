"""Several trained Q-networks acting as one: a deployed ensemble.

Networks kept from different runs (or from one run's checkpoints) fail different roads:
each has learned its own picture. An ensemble scores every action with each member and
acts greedily on the combination (:func:`combine_q`):

- ``normalized`` (the default): each member's Q-values standardised over the actions
  (minus their mean, over their standard deviation), then averaged, so a member whose
  values spread wider does not outvote the others;
- ``mean``: the members' Q-values averaged as they are;
- ``vote``: each member's greedy action gets one vote and the most votes win; the
  normalized average breaks ties (it is scaled below half a vote, so it never overturns a
  majority). With action masking the masked greedy choice is then taken over the votes, so
  a closed action's votes are lost and the tie-break decides among the open ones.

An ensemble is a :class:`~symco_sumo.agents.dqn.DQNAgent` whose ``DQNConfig.ensemble`` is
its member count and whose network is a :class:`QEnsemble`, saved and loaded like any
other checkpoint, so ``symco evaluate``, ``render`` and the scripts play it unchanged. It
acts; it does not learn (``train_step`` and warm starts refuse it).
``symco ensemble`` builds one from kept networks.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import cast

import torch
from torch import nn

from symco_sumo.agents.config import ENSEMBLE_COMBINES, DQNConfig
from symco_sumo.errors import CheckpointError, ConfigError

_EPS = 1e-6  # keeps the standardisation finite for a member that values every action alike


def combine_q(member_q: torch.Tensor, how: str = "normalized") -> torch.Tensor:
    """``(K, B, A)`` Q-values of K members -> ``(B, A)`` the ensemble acts on (for
    ``vote``: votes plus the tie-break, not Q-values)."""
    if how not in ENSEMBLE_COMBINES:
        raise ConfigError(f"ensemble combine: expected one of {ENSEMBLE_COMBINES}, got {how!r}")
    if how == "mean":
        return member_q.mean(dim=0)
    centred = member_q - member_q.mean(dim=-1, keepdim=True)
    normalized = (centred / (member_q.std(dim=-1, keepdim=True, unbiased=False) + _EPS)).mean(dim=0)
    if how == "normalized":
        return normalized
    n_actions = member_q.shape[-1]
    votes = (
        torch.nn.functional.one_hot(member_q.argmax(dim=-1), n_actions)
        .sum(dim=0)
        .to(member_q.dtype)
    )
    # a standardised value is at most sqrt(A - 1) from 0, so this term stays inside
    # (-1/2, 1/2): two actions' tie-breaks differ by less than one vote
    return votes + normalized / (2.0 * n_actions**0.5)


class QEnsemble(nn.Module):
    """K Q-networks of one architecture and input; ``forward`` is their :func:`combine_q`."""

    def __init__(self, members: Sequence[nn.Module], combine: str = "normalized") -> None:
        super().__init__()
        if len(members) < 2:
            raise ConfigError(f"an ensemble needs at least 2 members, got {len(members)}")
        if combine not in ENSEMBLE_COMBINES:
            raise ConfigError(
                f"ensemble combine: expected one of {ENSEMBLE_COMBINES}, got {combine!r}"
            )
        self.members = nn.ModuleList(members)
        self.combine = combine

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return combine_q(torch.stack([m(x) for m in self.members]), self.combine)


def _config(path, state: dict) -> DQNConfig:
    try:
        return DQNConfig.from_dict(state["config"])
    except (KeyError, TypeError):
        raise CheckpointError(f"{path}: not a DQN checkpoint (no config)") from None


def ensemble_agent(paths: Sequence[str | os.PathLike[str]], combine: str = "normalized"):
    """A :class:`~symco_sumo.agents.dqn.DQNAgent` acting as the ensemble of the networks in
    ``paths`` (checkpoints or deployed models, full or half precision), in float32 on the
    CPU, and their saved states. The members must share the network, width, dueling head,
    action masking, observation shape and action count.

    Raises:
        CheckpointError: a file is unreadable, already an ensemble, or unlike the first.
    """
    from symco_sumo.agents.dqn import DQNAgent, read_checkpoint

    if len(paths) < 2:
        raise ConfigError(f"an ensemble needs at least 2 member files, got {len(paths)}")
    states = [read_checkpoint(p) for p in paths]
    first = states[0]
    same = ("network", "network_width", "dueling", "action_mask")
    configs = [
        _config(p, s) for p, s in zip(paths, states, strict=True)
    ]  # absent keys: their defaults
    for path, state, cfg in zip(paths, states, configs, strict=True):
        if cfg.ensemble > 1:
            raise CheckpointError(f"{path}: already an ensemble; list its members instead")
        for key in same:
            if getattr(cfg, key) != getattr(configs[0], key):
                raise CheckpointError(
                    f"{path}: {key} {getattr(cfg, key)!r}, unlike {paths[0]}'s "
                    f"{getattr(configs[0], key)!r}; an ensemble's members share {', '.join(same)}"
                )
        if (
            tuple(state["obs_shape"]) != tuple(first["obs_shape"])
            or state["n_actions"] != first["n_actions"]
        ):
            raise CheckpointError(
                f"{path}: made for observations {tuple(state['obs_shape'])} / {state['n_actions']} "
                f"actions, unlike {paths[0]}'s {tuple(first['obs_shape'])} / {first['n_actions']}"
            )
    members = [
        DQNAgent.from_state(s, device="cpu", where=str(p))
        for p, s in zip(paths, states, strict=True)
    ]
    config = members[0].config.replace(
        ensemble=len(members), ensemble_combine=combine, device="cpu"
    )
    agent = DQNAgent(
        config,
        members[0].obs_shape,
        members[0].n_actions,
        members[0].seed,
        members[0].obs_dtype,
        members[0].quantize_obs,
    )
    with torch.no_grad():
        for mine, theirs in zip(cast(QEnsemble, agent.q_network).members, members, strict=True):
            mine.load_state_dict(theirs.q_network.state_dict())
    agent.sync_target()
    return agent, [Path(p) for p in paths]
