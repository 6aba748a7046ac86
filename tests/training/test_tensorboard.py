"""The TensorBoard scalars of a training run (``tb/``), read back with TensorBoard's own
reader: environment steps on the x axis, ``by_episode/`` copies against episodes,
validation and throughput tags, and never a non-finite value."""

from __future__ import annotations

import math

import pandas as pd
import pytest

EPISODES = 4


@pytest.fixture(scope="module")
def board(tmp_path_factory):
    """(the event accumulator of tb/, train_log.csv) of a 4-episode run with validation
    every 2 episodes and learning from the 8th transition."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import TrainConfig, Trainer

    run = tmp_path_factory.mktemp("tb") / "run"
    cfg = TrainConfig(
        episodes=EPISODES,
        validate_every=2,
        validate_episodes=1,
        checkpoint_every=2,
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu"),
    )
    Trainer(cfg, run, progress=False).run()
    acc = EventAccumulator(str(run / "tb"), size_guidance={"scalars": 0})  # 0: keep every event
    acc.Reload()
    return acc, pd.read_csv(run / "train_log.csv")


def scalars(acc, tag: str) -> tuple[list[int], list[float]]:
    events = acc.Scalars(tag)
    return [e.step for e in events], [e.value for e in events]


def test_training_scalars_are_against_environment_steps(board):
    acc, log = board
    steps, values = scalars(acc, "train/return")
    assert len(steps) == EPISODES
    assert all(b > a for a, b in zip(steps, steps[1:], strict=False))  # strictly increasing
    # each episode adds its policy steps (>= 1), so the axis runs ahead of the episode count,
    # and an 18 s episode has at most 18 policy steps of 1 s
    assert steps[0] >= 1 and all(b - a >= 1 for a, b in zip(steps, steps[1:], strict=False))
    assert steps[-1] > EPISODES and steps[-1] <= 18 * EPISODES
    assert values == pytest.approx(
        list(log["return"]), rel=1e-6, abs=1e-6
    )  # float32 in the event file
    for tag in (
        "train/crashed",
        "train/merged",
        "train/merge_failed",
        "train/distance_travelled_m",
        "train/epsilon",
    ):
        assert scalars(acc, tag)[0] == steps, tag


def test_by_episode_copies_are_against_the_episode_count(board):
    acc, log = board
    for tag in ("return", "crashed", "merged", "merge_failed", "distance_travelled_m", "epsilon"):
        steps, values = scalars(acc, f"by_episode/train/{tag}")
        assert steps == list(range(1, EPISODES + 1)), tag
        assert values == pytest.approx(list(log[tag].astype(float)), rel=1e-6, abs=1e-6), tag


def test_loss_only_where_learning_happened(board):
    acc, log = board
    finite = [
        e + 1 for e, loss in zip(log["episode"], log["loss"], strict=True) if math.isfinite(loss)
    ]
    assert finite, "the run never learned: raise its episodes or lower learning_starts"
    assert scalars(acc, "by_episode/train/loss")[0] == finite
    assert len(scalars(acc, "train/loss")[0]) == len(finite)


def test_non_finite_values_are_skipped(tmp_path):
    """An episode without gradient steps has no loss (NaN in train_log.csv): no event;
    neither for any other NaN or infinite value."""
    from types import SimpleNamespace

    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from symco_sumo.training.trainer import _Board

    board = _Board(tmp_path)
    agent = SimpleNamespace(epsilon=1.0, grad_steps=0)
    metrics = {"crashed": 0.0, "merged": 1.0, "merge_failed": 0.0, "distance_travelled_m": math.inf}
    board.episode(0, 18, {"return": 1.5, "metrics": metrics}, [], agent)
    board.episode(1, 30, {"return": math.nan, "metrics": metrics}, [0.25, 0.75], agent)
    board.validation(
        30, {"episode": 2, "crashed": math.nan, "merge_failed": 0.5, "distance_travelled_m": 9.0}
    )
    board.close()
    acc = EventAccumulator(str(tmp_path))
    acc.Reload()
    tags = set(acc.Tags()["scalars"])
    assert scalars(acc, "train/loss") == ([30], [0.5])
    assert scalars(acc, "train/return") == ([18], [1.5])
    assert "train/distance_travelled_m" not in tags and "validation/crashed" not in tags
    assert scalars(acc, "by_episode/validation/merge_failed") == ([2], [0.5])


def test_validation_and_throughput_tags(board):
    acc, _ = board
    train_steps = scalars(acc, "train/return")[0]
    for k in ("crashed", "merge_failed", "distance_travelled_m"):
        steps, _ = scalars(acc, f"validation/{k}")
        # checks after episodes 2 and 4, at the env steps reached then
        assert steps == [train_steps[1], train_steps[3]], k
        assert scalars(acc, f"by_episode/validation/{k}")[0] == [2, 4], k
    for tag in ("speed/env_steps_per_s", "speed/grad_steps_per_s"):
        steps, values = scalars(acc, tag)
        assert steps == train_steps[1:], tag  # a rate needs two episodes
        assert all(v >= 0 for v in values), tag
    assert max(scalars(acc, "speed/env_steps_per_s")[1]) > 0


def test_no_value_is_nan_or_infinite(board):
    acc, _ = board
    tags = acc.Tags()["scalars"]
    assert len(tags) >= 2 * 7 + 2 * 3 + 2
    for tag in tags:
        assert all(math.isfinite(v) for v in scalars(acc, tag)[1]), tag
