"""TrainConfig.validate_screen: a check stops after its first episodes when they already fail."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from symco_sumo.errors import ConfigError
from symco_sumo.training.config import TRAIN_SEED, VALIDATION_SEED, TrainConfig
from symco_sumo.training.selection import replaces_best


def test_a_screened_check_never_replaces_a_full_one():
    full = {"score": [0.5, -300.0]}
    screened_good = {"score": [0.3, -300.0], "screened": True}
    assert replaces_best(full, None) and replaces_best(screened_good, None)
    assert not replaces_best(screened_good, full)  # a lower score on fewer episodes does not count
    assert replaces_best(
        {"score": [0.9, -100.0]}, screened_good
    )  # any full check beats a screened best
    assert replaces_best({"score": [0.4, -300.0]}, full) and not replaces_best(
        {"score": [0.5, -200.0]}, full
    )
    assert replaces_best(
        {"score": [0.6, 0.0], "screened": True}, {"score": [0.8, 0.0], "screened": True}
    )


def _fake_validation(monkeypatch, outcomes: list[float]):
    """Validation episodes get made-up metrics: check k's episodes all crash when
    ``outcomes[k]`` is 1, none does when 0. Training episodes are played for real.
    Returns the list of validation episodes played per check."""
    import symco_sumo.training.trainer as trainer_mod

    real = trainer_mod.play_episode
    played: list[int] = []

    def fake(spec, job):
        if not VALIDATION_SEED <= job.seed < TRAIN_SEED:  # a training episode
            return real(spec, job)
        if job.seed == VALIDATION_SEED:  # the first episode of a check
            played.append(0)
        played[-1] += 1
        bad = outcomes[len(played) - 1]
        metrics = {"crashed": bad, "merge_failed": bad, "distance_travelled_m": 100.0 * (2 - bad)}
        return {
            "metrics": metrics,
            "network": "merge_paper",
            "transitions": [],
            "steps": 1,
            "timing": {"env_s": 0.0, "act_s": 0.0},
            "return": 0.0,
        }

    monkeypatch.setattr(trainer_mod, "play_episode", fake)
    return played


def _config(**changes) -> TrainConfig:
    from symco_sumo.agents.dqn import DQNConfig

    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu", network="mlp")
    env = TrainConfig().env.replace(observation="kinematics")
    return TrainConfig(
        episodes=3,
        checkpoint_every=3,
        validate_every=1,
        validate_episodes=5,
        schedule="simultaneous",
        dqn=dqn,
        env=env,
        **changes,
    )


def test_failing_checks_stop_after_the_screen_and_the_full_check_stays_best(tmp_path, monkeypatch):
    from symco_sumo.training import Trainer

    played = _fake_validation(monkeypatch, [0, 1, 1])
    run = tmp_path / "run"
    Trainer(_config(validate_screen=2, validate_screen_rate=0.2), run, progress=False).run()
    assert played == [5, 2, 2]  # the passing check played all 5, the failing ones their screen
    log = pd.read_csv(run / "validation_log.csv")
    assert log["episodes"].tolist() == [5, 2, 2] and log["screened"].tolist() == [False, True, True]
    assert json.loads((run / "best.json").read_text())["episode"] == 1


def test_without_a_screen_every_check_plays_all_its_episodes(tmp_path, monkeypatch):
    from symco_sumo.training import Trainer

    played = _fake_validation(monkeypatch, [1, 1, 0])
    run = tmp_path / "run"
    Trainer(_config(), run, progress=False).run()
    assert played == [5, 5, 5]
    log = pd.read_csv(run / "validation_log.csv")
    assert "screened" not in log and json.loads((run / "best.json").read_text())["episode"] == 3


def test_config_and_cli(tmp_path):
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args

    cfg = config_from_args(
        build_parser().parse_args(
            [
                "train",
                "--out",
                str(tmp_path / "r"),
                "--validate-screen",
                "10",
                "--validate-screen-rate",
                "0.1",
            ]
        )
    )
    assert (cfg.validate_screen, cfg.validate_screen_rate) == (10, 0.1)
    assert TrainConfig.from_dict(cfg.to_dict()).validate_screen == 10
    for bad in ({"validate_screen": -1}, {"validate_screen": 1.5}, {"validate_screen_rate": 3.0}):
        with pytest.raises(ConfigError, match="validate_screen"):
            TrainConfig(**bad)
