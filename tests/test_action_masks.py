"""Action masks: the lane-change rule shared by the controller and the snapshot, the envs'
``info["action_mask"]``, masked acting in a training episode, and weighted network draws."""

from __future__ import annotations

import numpy as np
import pytest

from symco_sumo.policies import action_masks
from symco_sumo.sim.control import (
    ACCELERATE,
    DECELERATE,
    IDLE,
    LANE_LEFT,
    LANE_RIGHT,
    N_ACTIONS,
    lane_change_target,
)
from symco_sumo.snapshot import AV, Snapshot

DEAD = frozenset({"m1_0"})  # an acceleration lane that ends


@pytest.mark.parametrize(
    "lane, count, action, want",
    [
        ("m1_1", 3, LANE_LEFT, 2),
        ("m1_2", 3, LANE_LEFT, None),  # no lane further left
        ("m1_1", 3, LANE_RIGHT, None),  # into the lane that ends
        ("m1_2", 3, LANE_RIGHT, 1),
        ("main_in_0", 1, LANE_LEFT, None),
        ("my_long_edge_id_0", 2, LANE_LEFT, 1),  # underscores in the edge id
        (":J0_0_0", 2, LANE_LEFT, None),  # inside a junction
        ("", 2, LANE_LEFT, None),
    ],
)
def test_lane_change_target_rule(lane, count, action, want):
    assert lane_change_target(lane, count, DEAD, action) == want


def test_masks_from_the_snapshot_columns_and_speed_levels():
    snap = Snapshot.from_rows(
        ids=["a", "b", "c", "d"],
        role=[AV] * 4,
        speed_level=[0, 1, 2, 2],
        speed_level_top=[2, 2, 2, 1],
        can_change_left=[True, False, False, False],
        can_change_right=[False, True, False, False],
    )
    got = action_masks(snap, [0, 1, 2, 3])
    assert got.dtype == bool and got.shape == (4, N_ACTIONS)
    assert got[:, IDLE].all()
    assert got[:, LANE_LEFT].tolist() == [True, False, False, False]
    assert got[:, LANE_RIGHT].tolist() == [False, True, False, False]
    assert got[:, ACCELERATE].tolist() == [True, True, False, False]  # the top level cannot go up
    assert got[:, DECELERATE].tolist() == [False, True, True, True]  # nor the bottom one down
    assert action_masks(snap, [3, 0])[:, ACCELERATE].tolist() == [False, True]


def test_the_top_level_is_the_first_at_or_above_the_limit():
    from symco_sumo.sim.control import Controller

    ctl = Controller((15.0, 25.0, 35.0), frozenset())
    assert [ctl.top_level(v) for v in (80 / 3.6, 25.0, 27.8, 35.0, 40.0, 10.0)] == [
        1,
        1,
        2,
        2,
        2,
        0,
    ]


def test_on_an_80_kmh_road_a_step_up_from_25_mps_is_closed_and_one_down_slows(tmp_path, make_env):
    """Generator seed 13 (80 km/h): the AVs start at the 25 m/s level, which drives the
    22.2 m/s limit; Accelerate is closed there and changes nothing, Decelerate slows to
    15 m/s at once (before the top level, a Decelerate from the 35 m/s level did nothing)."""
    from symco_sumo.scenarios import expand_networks

    (net,) = expand_networks(["gen:13"], generated_dir=tmp_path)
    env = make_env(networks=(net,))
    _, infos = env.reset(seed=10000)
    assert all(i["action_mask"][ACCELERATE] == 0 for i in infos.values())
    snap = env.snapshot
    rows = [snap.index(a) for a in env.agents]
    assert (snap.speed_level_top[rows] == 1).all()
    # the snapshot says what SUMO is told: the 25 m/s level capped at the 22.2 m/s limit
    assert (
        np.allclose(snap.speed_limit_mps[rows], 80 / 3.6, atol=0.01)
        and np.isnan(np.delete(snap.speed_limit_mps, rows)).all()
    )
    assert np.allclose(snap.target_speed_mps[rows], 80 / 3.6, atol=0.01)
    _, _, _, _, infos = env.step({a: ACCELERATE for a in env.agents})
    snap = env.snapshot
    assert (snap.speed_level[[snap.index(a) for a in env.agents]] == 1).all()
    env.step({a: DECELERATE for a in env.agents})
    snap = env.snapshot
    assert (snap.target_speed_mps[[snap.index(a) for a in env.agents]] == 15.0).all()


@pytest.mark.parametrize("scenario", ["merge_paper", "merge_2lane"])
def test_an_open_action_changes_something_and_a_closed_one_nothing(make_env, scenario):
    """Random actions for two episodes: a lane change is carried out (the snapshot's
    ``lane_changed``) exactly when the mask had it open, and a speed step moves the level
    exactly when it was open; the infos and ``env.action_masks()`` agree."""
    env = make_env(scenario=scenario)
    rng = np.random.default_rng(0)
    lane_open = closed_tried = 0
    for seed in (0, 1):
        _, infos = env.reset(seed=seed)
        while env.agents:
            masks = {a: infos[a]["action_mask"] for a in env.agents}
            assert all(m.dtype == np.int8 and m.shape == (N_ACTIONS,) for m in masks.values())
            assert {a: m.tolist() for a, m in env.action_masks().items()} == {
                a: m.astype(bool).tolist() for a, m in masks.items()
            }
            before = env.snapshot
            levels = {a: int(before.speed_level[before.index(a)]) for a in env.agents}
            actions = {a: int(rng.integers(N_ACTIONS)) for a in env.agents}
            _, _, _, _, infos = env.step(actions)
            snap = env.snapshot
            for a, act in actions.items():
                if a not in snap.ids:
                    continue
                row, is_open = snap.index(a), bool(masks[a][act])
                closed_tried += not is_open
                if act in (LANE_LEFT, LANE_RIGHT):
                    assert bool(snap.lane_changed[row]) == is_open, (a, act, masks[a])
                    lane_open += is_open
                elif act in (ACCELERATE, DECELERATE):
                    assert (int(snap.speed_level[row]) != levels[a]) == is_open, (a, act, masks[a])
    assert closed_tried > 0
    # merge_paper has one through lane (its acceleration lane ends): no lane change is open
    assert (lane_open > 0) == (scenario == "merge_2lane")


def test_gym_env_action_masks_for_maskable_ppo():
    from symco_sumo.environment import MergeGymEnv

    env = MergeGymEnv(scenario="merge_paper", observation="kinematics")
    try:
        _, info = env.reset(seed=0)
        np.testing.assert_array_equal(env.action_masks(), info["action_mask"].astype(bool))
        _, _, _, _, info = env.step(DECELERATE)
        assert env.action_masks().tolist() == info["action_mask"].astype(bool).tolist()
    finally:
        env.close()


@pytest.mark.parametrize("mask", [False, True])
def test_training_episode_acts_among_open_actions(mask):
    """At ε = 1 on merge_paper, a worker with ``action_mask`` only takes actions that were
    open (each agent's mask is its previous transition's ``next_mask``); without it the
    random draws take closed ones too."""
    from symco_sumo.training.config import TrainConfig
    from symco_sumo.training.trainer import env_spaces
    from symco_sumo.training.worker import EpisodeJob, RolloutWorker, WorkerSpec

    env = TrainConfig().env.replace(observation="kinematics")
    _, space, n = env_spaces(env)
    worker = RolloutWorker(
        WorkerSpec(env.to_dict(), "mlp", tuple(space.shape), n, 0, action_mask=mask)
    )
    try:
        weights = {k: v.numpy() for k, v in worker.net.state_dict().items()}
        closed = checked = 0
        for seed in (3, 4):
            res = worker.run(EpisodeJob(weights, None, 1.0, None, seed))
            previous = {}
            for t in res["transitions"]:
                assert t.next_mask is not None and t.next_mask.shape == (N_ACTIONS,)
                if t.stream in previous:
                    checked += 1
                    closed += not previous[t.stream][t.action]
                previous[t.stream] = t.next_mask
        assert checked > 20
        assert (closed == 0) == mask
    finally:
        worker.close()


def test_greedy_policy_masks_when_the_agent_was_trained_with_masks():
    """LANE_LEFT has the highest Q-value; on merge_paper it is closed: the greedy policy of
    an agent trained with masks takes the best open action, another agent LANE_LEFT."""
    import torch

    from symco_sumo.agents.dqn import DQNAgent, DQNConfig
    from symco_sumo.agents.networks import stack_shape
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.training import greedy_policy

    env = MergeParallelEnv(scenario="merge_paper", observation="kinematics")
    try:
        obs, _ = env.reset(seed=0)
        shape = stack_shape(env.observation_space("av_0").shape)
        for masked in (False, True):
            agent = DQNAgent(
                DQNConfig(network="mlp", device="cpu", action_mask=masked), shape, N_ACTIONS, seed=0
            )
            bias = agent.q_network.output_bias()
            with torch.no_grad():
                for p in agent.q_network.parameters():
                    p.zero_()
                bias.copy_(torch.tensor([9.0, 1.0, 0.0, 0.0, 0.0]))
            policy, _ = greedy_policy(agent)
            assert set(policy(env, obs).values()) == ({IDLE} if masked else {LANE_LEFT})
    finally:
        env.close()


# ------------------------------------------------------------------ weighted draws
def test_weighted_draws_follow_the_weights_and_stay_reproducible():
    from symco_sumo.scenarios import draw_network

    draws = np.array([draw_network(s, 2, (3.0, 1.0)) for s in range(4000)])
    assert 0.72 < (draws == 0).mean() < 0.78  # 3 : 1, 4,000 draws: sd 0.7 %
    assert draws.tolist()[:50] == [draw_network(s, 2, (3.0, 1.0)) for s in range(50)]
    with pytest.raises(ValueError, match="weights"):
        draw_network(0, 2, (1.0, 0.0))


def test_network_weights_config_and_cli(tmp_path):
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args
    from symco_sumo.errors import ConfigError, ScenarioError
    from symco_sumo.training.config import TrainConfig

    def parse(*extra):
        return config_from_args(
            build_parser().parse_args(["train", "--out", str(tmp_path / "r"), *extra])
        )

    cfg = parse(
        "--networks", "merge_paper", "merge_2lane", "--network-weights", "3", "1", "--action-mask"
    )
    assert cfg.train_networks == ("merge_paper", "merge_2lane") and cfg.network_weights == (
        3.0,
        1.0,
    )
    assert cfg.dqn.action_mask
    back = TrainConfig.from_dict(cfg.to_dict())
    assert back.network_weights == (3.0, 1.0) and back.dqn.action_mask
    draws = [cfg.episode_network(s) for s in range(400)]
    assert 0.65 < draws.count("merge_paper") / 400 < 0.85
    assert not parse().dqn.action_mask and parse().network_weights == ()
    with pytest.raises(ScenarioError, match="one per --networks item"):
        parse("--networks", "merge_paper", "merge_2lane", "--network-weights", "3")
    with pytest.raises(ScenarioError, match="named by two items"):
        parse("--networks", "merge_paper", "merge_paper", "--network-weights", "3", "1")
    with pytest.raises(ConfigError, match="--networks too"):
        parse("--network-weights", "3")
    with pytest.raises(ConfigError, match="one weight per training network"):
        TrainConfig(network_weights=(1.0, 2.0))
    with pytest.raises(ConfigError, match="network_weights"):
        TrainConfig(network_weights=(-1.0,))
