"""symco-sumo: altruistic autonomous vehicles (SymCoDrive, IROS 2021) on SUMO traffic.

Where things are:

- ``symco_sumo.sim``: the only code that talks to SUMO (network analysis, spawning,
  libsumo/traci backend, meta-action control in ``sim/control.py``);
- ``symco_sumo.observe``: VelocityMaps, occupancy grids, kinematics (pure numpy);
- ``symco_sumo.reward``: the SVO reward; ``symco_sumo.metrics``: episode metrics;
- ``symco_sumo.environment``: the PettingZoo ParallelEnv and the Gymnasium
  ``symco_sumo/Merge-v0``; :func:`parallel_env` and :func:`env` (AEC) build them;
- ``symco_sumo.agents``: the learning core (networks, replay, DQN);
- ``symco_sumo.training``: trainer, rollout workers, validation, model selection;
- ``symco_sumo.experiments``: the paper's experiment grids, tables and figures;
- ``symco_sumo.commands``: the ``symco`` command, one module per subcommand.
"""

from __future__ import annotations

__version__ = "0.1.0"


def parallel_env(**options):
    """PettingZoo ParallelEnv over the AVs; options are :class:`symco_sumo.config.EnvConfig`
    fields (plus ``render_mode``)."""
    from symco_sumo.environment import MergeParallelEnv

    return MergeParallelEnv(**options)


def env(**options):
    """PettingZoo AEC view of :func:`parallel_env` (agents act one after another; the
    world steps once all have acted), through PettingZoo's ``parallel_to_aec``."""
    from pettingzoo.utils.conversions import parallel_to_aec

    return parallel_to_aec(parallel_env(**options))


def _register() -> None:
    import gymnasium

    if "symco_sumo/Merge-v0" not in gymnasium.registry:
        gymnasium.register("symco_sumo/Merge-v0", entry_point="symco_sumo.environment:MergeGymEnv")


_register()
