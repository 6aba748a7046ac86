"""Training: the run config, rollout workers, the trainer, validation and model selection.

- :mod:`~symco_sumo.training.config`: :class:`TrainConfig` (nests the EnvConfig and the
  DQNConfig), presets, episode seeds;
- :mod:`~symco_sumo.training.worker`: rollout workers, one env each;
- :mod:`~symco_sumo.training.trainer`: :class:`Trainer`, the run directory;
- :mod:`~symco_sumo.training.selection`: validation score, which weights to deploy, a
  greedy policy from a checkpoint.
"""

from symco_sumo.training.config import (
    PRESETS,
    SCHEDULES,
    TRAIN_SEED,
    VALIDATION_SEED,
    TrainConfig,
    default_network,
    train_seed,
)
from symco_sumo.training.selection import WEIGHTS, greedy_policy, policy_file, validation_score
from symco_sumo.training.trainer import Trainer, env_spaces, run_status

__all__ = [
    "PRESETS",
    "SCHEDULES",
    "TRAIN_SEED",
    "VALIDATION_SEED",
    "WEIGHTS",
    "TrainConfig",
    "Trainer",
    "default_network",
    "env_spaces",
    "greedy_policy",
    "policy_file",
    "run_status",
    "train_seed",
    "validation_score",
]
