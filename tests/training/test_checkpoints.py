"""symco_sumo.training.checkpoints: what a weights file says about how it was trained; a
file without a training config is an error naming it, never a default config."""

import shutil
from pathlib import Path

import pytest
import torch

from symco_sumo.errors import CheckpointError
from symco_sumo.training.checkpoints import (
    checkpoint_env,
    checkpoint_networks,
    checkpoint_train_config,
)
from tests.conftest import run_symco

ROOT = Path(__file__).resolve().parents[2]
MODEL = ROOT / "models" / "archive" / "generalist_shield_v2.pt"  # carries its training config


@pytest.fixture
def stray(tmp_path):
    """A shipped model's weights without the training config it carries."""
    state = torch.load(MODEL, map_location="cpu", weights_only=True)
    state.pop("train_config")
    path = tmp_path / "stray.pt"
    torch.save(state, path)
    return path


def test_a_shipped_model_carries_its_training_config():
    cfg = checkpoint_train_config(MODEL)
    assert checkpoint_env(MODEL)["shield"] is True and cfg.env.shield
    assert checkpoint_env(MODEL)["observation"] == cfg.env.observation
    assert checkpoint_networks(MODEL)["train_networks"] == cfg.train_networks


def test_a_file_without_a_training_config_is_an_error_naming_it(stray):
    for read in (checkpoint_train_config, checkpoint_env, checkpoint_networks):
        with pytest.raises(
            CheckpointError,
            match=r"stray\.pt: holds no training config .*export it with symco "
            r"export or pass a run directory",
        ):
            read(stray)


def test_a_run_config_beside_the_file_or_above_policies_is_read(stray, tmp_path):
    run = tmp_path / "run"
    (run / "policies").mkdir(parents=True)
    shutil.copy(stray, run / "policies" / "policy_000050.pt")
    with pytest.raises(CheckpointError, match="holds no training config"):
        checkpoint_train_config(run / "policies" / "policy_000050.pt")
    cfg = checkpoint_train_config(MODEL)
    import json

    (run / "config.json").write_text(json.dumps({"config": cfg.to_dict()}))
    assert checkpoint_train_config(run / "policies" / "policy_000050.pt") == cfg
    shutil.copy(stray, run / "best.pt")
    assert checkpoint_env(run / "best.pt") == checkpoint_env(MODEL)


def test_symco_refuses_to_play_a_file_without_a_training_config(stray, tmp_path):
    """Every command that plays a checkpoint says so in one line, writing nothing."""
    for args in (
        ("evaluate", "--checkpoint", stray, "--episodes", 1, "--out", tmp_path / "out"),
        (
            "evaluate",
            "--baselines",
            "--checkpoint",
            stray,
            "--networks",
            "merge_paper",
            "--episodes",
            1,
            "--out",
            tmp_path / "out",
        ),
        (
            "select",
            "--weights",
            stray,
            "--networks",
            "merge_2lane",
            "--episodes",
            1,
            "--out",
            tmp_path / "out",
        ),
        ("render", "--checkpoint", stray, "--out", tmp_path / "out", "--quiet"),
        ("export", "--table", "--model", stray, "--episodes", 1, "--results", tmp_path / "out"),
    ):
        r = run_symco(*args)
        assert r.returncode == 2 and "Traceback" not in r.stderr, (args, r.stderr)
        assert (
            f"{stray}: holds no training config" in r.stderr
            and len(r.stderr.strip().splitlines()) == 1
        ), r.stderr
        assert not (tmp_path / "out").exists(), args
