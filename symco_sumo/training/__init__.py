"""Training: the run config, rollout workers, the trainer, validation and model selection.

- :mod:`~symco_sumo.training.config`: :class:`TrainConfig` (nests the EnvConfig and the
  DQNConfig), presets, episode seeds;
- :mod:`~symco_sumo.training.worker`: rollout workers, one env each;
- :mod:`~symco_sumo.training.trainer`: :class:`Trainer`, the run directory;
- :mod:`~symco_sumo.training.selection`: validation score, which weights to deploy, a
  greedy policy from a checkpoint.

The names below load their module on first use: ``symco_sumo.training.config`` imports
without torch, pandas or SUMO (the command line's ``--help`` needs no more).
"""

from symco_sumo.lazy import lazy_attributes

_WHERE = {
    "PRESETS": "config",
    "SCHEDULES": "config",
    "TRAIN_SEED": "config",
    "VALIDATION_SEED": "config",
    "WEIGHTS": "config",
    "TrainConfig": "config",
    "default_network": "config",
    "train_seed": "config",
    "greedy_policy": "selection",
    "policy_file": "selection",
    "validation_score": "selection",
    "Trainer": "trainer",
    "env_spaces": "trainer",
    "run_status": "trainer",
}
__all__ = sorted(_WHERE)
__getattr__, __dir__ = lazy_attributes(__name__, _WHERE)
