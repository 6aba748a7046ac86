"""The project's Q-networks as Stable-Baselines3 feature extractors.

:class:`QNetworkExtractor` wraps any network of :data:`symco_sumo.agents.networks.NETWORKS`
(``conv3d``, ``mnih2013``, ``egorov2016``, ``toghi2021``) for observations shaped
``(C, T, H, W)``: the VelocityMap stack (uint8 or float32) or the occupancy-grid stack.
It is the network's *trunk*: its convolutions and its hidden fully connected layer
(``Flatten -> Linear(flat, hidden) -> ReLU``), without the last ``Linear(hidden,
n_actions)``. So ``features_dim`` is the network's hidden width (conv3d 512, mnih2013
256, egorov2016 256, toghi2021 512, or ``features_dim=`` to change it), and SB3's head
on top with ``net_arch=[]`` is that last layer: DQN then learns exactly the project's
Q-network.

uint8 observations: SB3 divides by 255 only for what it calls image spaces (3-D uint8
Boxes); it hands a 4-D uint8 observation over as float in [0, 255]. The extractor
therefore reads the observation space's dtype and scales uint8 observations to [0, 1]
itself, as :class:`~symco_sumo.agents.networks.QNetwork` does with uint8 tensors.

Needs Stable-Baselines3: ``pip install 'symco-sumo[sb3]'``. Recipe: docs/sb3.md.

Example:
    >>> import numpy as np, torch
    >>> from gymnasium import spaces
    >>> space = spaces.Box(0, 255, (4, 10, 64, 16), np.uint8)
    >>> ex = QNetworkExtractor(space, network="conv3d")
    >>> ex.features_dim
    512
    >>> ex(torch.full((2, 4, 10, 64, 16), 255.0)).shape
    torch.Size([2, 512])
"""

from __future__ import annotations

from typing import Any, cast

try:
    from stable_baselines3.common.preprocessing import get_action_dim
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
except ImportError as exc:  # an optional part: say how to get it
    raise ImportError(
        "symco_sumo.sb3 needs Stable-Baselines3, which is not installed: "
        "pip install 'symco-sumo[sb3]'"
    ) from exc

import numpy as np
import torch
from gymnasium import spaces

from symco_sumo.agents.networks import NETWORKS, make_network

__all__ = ["NETWORKS", "QNetworkExtractor", "replay_bytes_per_transition"]

_DTYPES = (np.uint8, np.float32)


def _stack_shape(observation_space: spaces.Space) -> tuple[int, int, int, int]:
    if not isinstance(observation_space, spaces.Box):
        raise ValueError(
            f"QNetworkExtractor needs a Box observation space, actual value: {observation_space!r}"
        )
    if len(observation_space.shape) != 4:
        raise ValueError(
            "QNetworkExtractor needs (C, T, H, W) observations, e.g. observation='velocity_map'; "
            f"actual shape: {observation_space.shape}"
        )
    if observation_space.dtype not in _DTYPES:
        raise ValueError(
            f"QNetworkExtractor needs uint8 or float32 observations, actual dtype: "
            f"{observation_space.dtype}"
        )
    return tuple(int(v) for v in observation_space.shape)  # type: ignore[return-value]


class QNetworkExtractor(BaseFeaturesExtractor):
    """The trunk of one of the project's Q-networks, as an SB3 features extractor.

    Args:
        observation_space: A ``Box`` of shape ``(C, T, H, W)``, dtype uint8 (values
            0..255, scaled to [0, 1] here) or float32 (used as is).
        network: A key of :data:`~symco_sumo.agents.networks.NETWORKS`.
        features_dim: Width of the hidden fully connected layer, i.e. of the features;
            ``None`` keeps the network's own (conv3d 512, mnih2013 256, egorov2016 256,
            toghi2021 512).
        **network_kwargs: Further constructor arguments of the network (e.g.
            ``n_frames`` of ``egorov2016``).

    Raises:
        ValueError: An observation space that is not a 4-D uint8/float32 Box, or an
            unknown network name.
    """

    def __init__(
        self,
        observation_space: spaces.Box,
        network: str = "conv3d",
        features_dim: int | None = None,
        **network_kwargs: Any,
    ) -> None:
        shape = _stack_shape(observation_space)
        if features_dim is not None:
            network_kwargs["hidden"] = int(features_dim)
        # n_actions is a placeholder: the layer it sizes is dropped below
        net = make_network(network, shape, n_actions=1, **network_kwargs)
        *trunk, _q_layer = cast(
            torch.nn.Sequential, net.head
        )  # Flatten, Linear(flat, hidden), ReLU | Linear(hidden, n)
        net.head = torch.nn.Sequential(*trunk)
        super().__init__(observation_space, cast(torch.nn.Linear, trunk[1]).out_features)
        self.network_name = network
        self.network = net
        self._scale_uint8 = observation_space.dtype == np.uint8

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        """Features ``(B, features_dim)`` of a batch ``(B, C, T, H, W)``."""
        if self._scale_uint8 and observations.dtype != torch.uint8:
            # SB3's preprocessing: a uint8 space arrives as float in [0, 255]
            observations = observations * (1.0 / 255.0)
        return self.network(observations)  # a uint8 tensor the network scales itself


def replay_bytes_per_transition(
    observation_space: spaces.Box, action_space: spaces.Space, optimize_memory_usage: bool = False
) -> int:
    """Bytes one transition takes in SB3's ``ReplayBuffer`` (DQN), to size ``buffer_size``.

    The buffer keeps the observation and the next observation in the observation
    space's dtype (only the observation with ``optimize_memory_usage=True``, where the
    next one is the following slot), the action (float64 stored as float32), and a
    float32 reward, done and timeout flag each.

    Example:
        >>> obs = spaces.Box(0, 255, (4, 10, 64, 16), np.uint8)  # VelocityMap, cpu preset
        >>> replay_bytes_per_transition(obs, spaces.Discrete(5))
        81940
        >>> replay_bytes_per_transition(obs, spaces.Discrete(5), optimize_memory_usage=True)
        40980
    """
    obs = int(np.prod(observation_space.shape)) * np.dtype(observation_space.dtype).itemsize
    action_dtype = np.dtype(action_space.dtype)
    if action_dtype == np.float64:
        action_dtype = np.dtype(np.float32)
    action_dim = get_action_dim(action_space)
    flags = 3 * np.dtype(np.float32).itemsize  # reward, done, timeout
    return obs * (1 if optimize_memory_usage else 2) + action_dim * action_dtype.itemsize + flags
