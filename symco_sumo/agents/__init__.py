"""Learning core, independent of SUMO and of the environment: Q-networks, replay buffers
and the DQN learner. Nothing here imports from ``symco_sumo`` outside ``agents/``
besides :mod:`symco_sumo.errors` (a test checks it); training lives in
:mod:`symco_sumo.training`."""

from symco_sumo.agents.dqn import DQNAgent, DQNConfig, epsilon_at, epsilon_greedy
from symco_sumo.agents.networks import IMAGE_NETWORKS, NETWORKS, QNetwork, make_network, stack_shape
from symco_sumo.agents.replay import Batch, MergeAwareReplay, Transition, UniformReplay

__all__ = [
    "IMAGE_NETWORKS",
    "NETWORKS",
    "Batch",
    "DQNAgent",
    "DQNConfig",
    "MergeAwareReplay",
    "QNetwork",
    "Transition",
    "UniformReplay",
    "epsilon_at",
    "epsilon_greedy",
    "make_network",
    "stack_shape",
]
