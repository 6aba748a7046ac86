"""Learning core, independent of SUMO and of the environment: Q-networks, replay buffers
and the DQN learner. Nothing here imports from ``symco_sumo`` outside ``agents/``
besides :mod:`symco_sumo.errors` (a test checks it); training lives in
:mod:`symco_sumo.training`.

The names below load their module (and torch) on first use, so that
:mod:`symco_sumo.agents.config` — the torch-free :class:`DQNConfig` — imports alone.
"""

import importlib

# (symco_sumo.lazy does this for other packages; agents/ imports nothing from outside it)
_WHERE = {
    "DQNConfig": "config",
    "IMAGE_NETWORKS": "config",
    "NETWORK_NAMES": "config",
    "epsilon_at": "config",
    "DQNAgent": "dqn",
    "epsilon_greedy": "dqn",
    "NETWORKS": "networks",
    "QNetwork": "networks",
    "make_network": "networks",
    "stack_shape": "networks",
    "Batch": "replay",
    "MergeAwareReplay": "replay",
    "Transition": "replay",
    "UniformReplay": "replay",
}
__all__ = sorted(_WHERE)


def __getattr__(name: str):
    if name in _WHERE:
        return getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_WHERE))
