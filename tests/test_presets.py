"""Training presets: package data, one recipe each, the default the best-known recipe."""

import pytest

from symco_sumo.commands import build_parser
from symco_sumo.commands.train import config_from_args
from symco_sumo.errors import ConfigError
from symco_sumo.presets import PRESETS, description, preset_changes
from symco_sumo.training.config import TrainConfig
from tests.conftest import run_symco


def _cli(*args: str):
    return config_from_args(build_parser().parse_args(["train", *args]))


def test_shipped_presets_and_their_descriptions():
    assert PRESETS == ("default", "paper")
    for name in PRESETS:
        assert description(name)
        assert TrainConfig.preset(name) == TrainConfig().with_changes(preset_changes(name))
    with pytest.raises(
        ConfigError, match=r"preset: expected one of \('default', 'paper'\), got 'cpu'"
    ):
        TrainConfig.preset("cpu")


def test_symco_train_with_no_options_is_the_default_preset(tmp_path):
    cfg = _cli("--out", str(tmp_path / "r"))
    assert cfg == TrainConfig.preset("default")
    assert (cfg.schedule, cfg.dqn.loss, cfg.dqn.network_width, cfg.dqn.target_tau) == (
        "simultaneous",
        "mse",
        0.5,
        0.005,
    )
    assert cfg.env.observation.history == 5 and cfg.dqn.replay_capacity == 50_000
    assert _cli("--preset", "paper", "--out", "x") == TrainConfig.preset("paper")
    # a flag changes the preset, nothing else
    assert _cli("--lr", "1e-4", "--out", "x") == cfg.replace(dqn=cfg.dqn.replace(lr=1e-4))


def test_a_preset_file_of_your_own_extends_a_shipped_one(tmp_path):
    own = tmp_path / "mine.toml"
    own.write_text(
        'extends = "default"\nepisodes = 900\n[dqn]\nlr = 0.0001\n[env]\nmission = "av"\n'
        "[env.reward]\nlambda_s = 0.5\n"
    )
    cfg = _cli("--config", str(own), "--out", "x")
    default = TrainConfig.preset("default")
    assert (
        cfg.episodes == 900 and cfg.dqn.lr == 1e-4 and cfg.dqn.loss == "mse"
    )  # the rest is the default's
    assert (
        cfg.env.mission == "av"
        and cfg.env.reward.lambda_s == 0.5
        and cfg.env.reward.lambda_c == 1.0
    )
    assert cfg.env.observation == default.env.observation
    # without extends a file changes the base config, as the shipped presets do
    base = tmp_path / "base.toml"
    base.write_text("episodes = 7\n")
    assert _cli("--config", str(base), "--out", "x") == TrainConfig(episodes=7)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("epsiodes = 3\n", "unknown field 'epsiodes' of TrainConfig"),
        ("[dqn]\nlrr = 3\n", "dqn: unknown field 'lrr' of DQNConfig"),
        ('extends = "fast"\n', "extends: expected one of"),
        ('[observation]\nsize = "huge"\n', 'observation.size: expected "paper"'),
        ("episodes = \n", "not a valid TOML"),
    ],
)
def test_a_bad_preset_file_is_one_line_naming_the_file_and_field(tmp_path, text, message):
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(ConfigError, match="bad.toml") as err:
        _cli("--config", str(bad), "--out", "x")
    assert message in str(err.value)
    r = run_symco("train", "--config", bad, "--out", tmp_path / "run", "--quiet")
    assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "run").exists()
