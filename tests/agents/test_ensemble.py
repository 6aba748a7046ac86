"""Deployed ensembles (symco_sumo.agents.ensemble): the combination, a file that loads and
acts as its members combined, and the refusals (an ensemble acts, it never trains)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from symco_sumo.agents.dqn import DQNAgent, DQNConfig
from symco_sumo.agents.ensemble import combine_q, ensemble_agent
from symco_sumo.agents.replay import Transition
from symco_sumo.errors import CheckpointError, ConfigError
from symco_sumo.training import TrainConfig

SHAPE = (1, 2, 4, 4)
N_ACTIONS = 3
CONFIG = DQNConfig(
    network="mnih2013",
    replay="uniform",
    replay_capacity=100,
    learning_starts=4,
    batch_size=4,
    device="cpu",
)


def _members(tmp_path, n=3, **changes):
    paths = []
    for seed in range(n):
        agent = DQNAgent(
            dataclasses.replace(CONFIG, **changes) if seed == n - 1 else CONFIG,
            SHAPE,
            N_ACTIONS,
            seed=seed,
        )
        paths.append(agent.save(tmp_path / f"m{seed}.pt", include_replay=False))
    return paths


def _obs(n=16):
    return np.random.default_rng(0).integers(0, 256, size=(n, *SHAPE), dtype=np.uint8)


def test_normalized_ignores_each_members_scale_and_offset_mean_does_not():
    q = torch.randn(3, 8, N_ACTIONS, generator=torch.Generator().manual_seed(0))
    rescaled = q.clone()
    rescaled[1] = 40.0 * q[1] + 7.0  # one member's values spread 40x wider, shifted
    assert torch.allclose(combine_q(q), combine_q(rescaled), atol=1e-4)
    assert not torch.equal(combine_q(q, "mean").argmax(1), combine_q(rescaled, "mean").argmax(1))
    assert torch.equal(
        combine_q(rescaled, "mean").argmax(1), rescaled[1].argmax(1)
    )  # the wide one decides
    assert torch.allclose(combine_q(q, "mean"), q.mean(0))
    flat = torch.ones(2, 1, N_ACTIONS)  # a member that values every action alike stays finite
    assert torch.isfinite(combine_q(flat)).all()
    with pytest.raises(ConfigError, match="ensemble combine"):
        combine_q(q, "median")


def test_vote_takes_the_majority_and_breaks_ties_by_the_normalized_average():
    # three members over three actions; member 2 spreads its values 100x wider
    q = torch.tensor(
        [
            [[0.0, 1.0, 0.9]],  # votes 1
            [[0.0, 1.0, 0.0]],  # votes 1
            [[0.0, 0.0, 100.0]],
        ]
    )  # votes 2, by far
    assert combine_q(q, "vote").argmax(1).tolist() == [1]  # two votes beat one sharp preference
    assert combine_q(q, "mean").argmax(1).tolist() == [2]
    tie = torch.tensor([[[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.8]], [[0.0, 0.0, 1.0]]])  # one vote each
    # action 2: second in member 1, first in member 2 -> the best normalized average
    assert combine_q(tie, "vote").argmax(1).tolist() == [2] == combine_q(tie).argmax(1).tolist()
    many = torch.randn(5, 64, 5, generator=torch.Generator().manual_seed(1))
    votes = torch.nn.functional.one_hot(many.argmax(-1), 5).sum(0)
    combined = combine_q(many, "vote")
    assert ((combined - votes).abs() < 0.5).all()  # the tie-break never reaches half a vote
    assert (
        votes.gather(1, combined.argmax(1, keepdim=True)) == votes.max(1, keepdim=True).values
    ).all()


@pytest.mark.parametrize("combine", ["normalized", "mean", "vote"])
def test_an_ensemble_file_acts_as_its_members_combined(tmp_path, combine):
    paths = _members(tmp_path)
    agent, _ = ensemble_agent(paths, combine)
    members = [DQNAgent.load(p) for p in paths]
    obs = _obs()
    expected = combine_q(
        torch.from_numpy(np.stack([m.q_values(obs) for m in members])), combine
    ).numpy()
    np.testing.assert_allclose(agent.q_values(obs), expected, atol=1e-5)
    assert agent.config.ensemble == 3 and agent.config.ensemble_combine == combine
    # saved and loaded like any checkpoint, in full or half precision
    saved = DQNAgent.load(agent.save(tmp_path / "ens.pt", include_replay=False))
    np.testing.assert_array_equal(saved.act(obs, greedy=True), expected.argmax(1))
    torch.save(agent.deployable_state(half=True), tmp_path / "half.pt")
    half = DQNAgent.load(tmp_path / "half.pt")
    assert half.config.ensemble == 3
    np.testing.assert_allclose(half.q_values(obs), expected, atol=0.05)


def test_an_ensemble_never_trains(tmp_path):
    agent, _ = ensemble_agent(_members(tmp_path, 2))
    for _ in range(8):
        agent.observe(Transition(_obs(1)[0], 0, 1.0, _obs(1)[0], False))
    with pytest.raises(ConfigError, match="does not train"):
        agent.train_step()
    with pytest.raises(CheckpointError, match="warm-start from one of its members"):
        DQNAgent(CONFIG, SHAPE, N_ACTIONS).warm_start(
            agent.state_dict(include_replay=False), where="ens.pt"
        )
    with pytest.raises(ConfigError, match="TrainConfig.dqn.ensemble: expected 1"):
        TrainConfig(dqn=dataclasses.replace(CONFIG, ensemble=2))
    with pytest.raises(ConfigError, match="DQNConfig.ensemble"):
        dataclasses.replace(CONFIG, ensemble=0)


def test_members_must_be_alike(tmp_path):
    (tmp_path / "w").mkdir()
    with pytest.raises(CheckpointError, match="network_width 0.5, unlike"):
        ensemble_agent(_members(tmp_path / "w", 2, network_width=0.5))
    with pytest.raises(ConfigError, match="at least 2 member files"):
        ensemble_agent(_members(tmp_path, 1))
    paths = _members(tmp_path, 2)
    agent, _ = ensemble_agent(paths)
    nested = agent.save(tmp_path / "ens.pt", include_replay=False)
    with pytest.raises(CheckpointError, match="already an ensemble"):
        ensemble_agent([paths[0], nested])
    other = DQNAgent(CONFIG, (1, 2, 4, 5), N_ACTIONS).save(
        tmp_path / "shape.pt", include_replay=False
    )
    with pytest.raises(CheckpointError, match="made for observations"):
        ensemble_agent([paths[0], other])
