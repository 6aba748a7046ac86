"""What a trained network's file says about how it was trained.

A weights file (a run's ``best.pt`` / ``policy.pt``, a kept ``policies/policy_<episode>.pt``,
a shipped ``models/*.pt``, an ensemble made by ``symco ensemble``) plays in the env it
learned in: its observation, reward and shield come from the training config the file
carries (a shipped model) or its run's ``config.json``. A file with neither is refused
(:class:`~symco_sumo.errors.CheckpointError` naming it), never played with a default
config it was not trained with.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from symco_sumo.errors import CheckpointError

if TYPE_CHECKING:
    from symco_sumo.training.config import TrainConfig


def run_config_file(ckpt: Path) -> Path:
    """The run's ``config.json`` of a weights file: beside it, or one folder up for a kept
    ``policies/policy_<episode>.pt``."""
    ckpt = Path(ckpt)
    run_cfg = ckpt.parent / "config.json"
    if ckpt.parent.name == "policies" and not run_cfg.exists():
        run_cfg = ckpt.parent.parent / "config.json"
    return run_cfg


def checkpoint_train_config(ckpt: Path) -> TrainConfig:
    """The training config a checkpoint was made with: the one a shipped model carries
    (``models/*.pt``), else its run's config.json (:func:`run_config_file`).

    Raises:
        CheckpointError: the file carries no training config and no run config.json is
            beside it (say a weights file copied out of its run).
    """
    from symco_sumo.agents.dqn import read_checkpoint
    from symco_sumo.files import read_json
    from symco_sumo.training.config import TrainConfig

    ckpt = Path(ckpt)
    embedded = read_checkpoint(ckpt).get("train_config")
    if embedded is not None:
        return TrainConfig.from_dict(embedded)
    run_cfg = run_config_file(ckpt)
    if run_cfg.exists():
        data = read_json(run_cfg, "run config")
        return TrainConfig.from_dict(data.get("config", {}) if isinstance(data, dict) else data)
    raise CheckpointError(
        f"{ckpt}: holds no training config (how its network observes, its reward and "
        f"shield) and no run config.json is beside it; export it with symco export or "
        "pass a run directory"
    )


def checkpoint_env(ckpt: Path) -> dict[str, Any]:
    """The observation, reward, shield, mission and traffic a checkpoint was trained
    with, as EnvConfig fields: ``MergeParallelEnv(networks=..., randomness=..., **checkpoint_env(ckpt))`` plays
    the network in the env it learned in."""
    env = checkpoint_train_config(ckpt).env
    return {
        "observation": env.observation,
        "reward": env.reward,
        "shield": env.shield,
        "shield_margin_m": env.shield_margin_m,
        "mission": env.mission,
        "traffic": env.traffic,
    }


def checkpoint_networks(ckpt: Path) -> dict[str, tuple[str, ...]]:
    """The networks a checkpoint's run trained (``train_networks``) and validated on
    (``validate_networks``); for an ensemble (``symco ensemble``), those of any of its
    members."""
    from symco_sumo.agents.dqn import read_checkpoint

    members = read_checkpoint(ckpt).get("members")
    if members:
        return {
            key: tuple(dict.fromkeys(n for m in members for n in m[key]))
            for key in ("train_networks", "validate_networks")
        }
    train = checkpoint_train_config(ckpt)
    return {"train_networks": train.train_networks, "validate_networks": train.validate_networks}


def check_shapes(env, agent, ckpt: Path) -> None:
    """A network that observes another shape than the env gives is refused, naming the file
    (the env is closed first)."""
    from symco_sumo.agents.networks import stack_shape

    env_shape = stack_shape(env.observation_space(env.possible_agents[0]).shape)
    if tuple(env_shape) != tuple(agent.obs_shape):
        env.close()
        raise CheckpointError(
            f"{ckpt}: its network observes {tuple(agent.obs_shape)}, the evaluation env "
            f"gives {tuple(env_shape)}; its training config does not describe this network "
            "(a weights file moved into another run's folder?)"
        )
