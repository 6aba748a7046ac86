"""Q-networks compared in the paper, sized from the observation shape.

Every network maps a batch of observations of shape ``(B, C, T, H, W)`` (C channels,
T history frames, H x W image, newest frame last) to ``(B, n_actions)`` Q-values.
``uint8`` input is read as ``value / 255``; floating input is used as is.

The four architectures are the ones the SymCoDrive paper compares (Sec. IV, Table I):

- ``conv3d``: the paper's 3D-convolutional Q-network over the last T VelocityMaps.
- ``mnih2013``: the Atari DQN CNN (Mnih et al. 2013), all T*C frames as image channels.
- ``egorov2016``: a multi-agent DQN CNN on an image-like state (Egorov 2016).
- ``toghi2021``: the authors' earlier social-coordination network, a 2D CNN on the newest
  VelocityMap only (Toghi et al. 2021).

Only the Conv3D layer sizes are published (and realised in the authors' code); the other
three are our readings of the cited works, documented on each class.

Small inputs. The kernels were chosen for 64 x 512 images; on a CPU-sized 16 x 64 image
a later layer would see fewer pixels than its kernel. Every convolution is therefore
*fitted* to its input along each dimension (time, height, width) by one rule:
``kernel = min(kernel, input_size)`` and ``stride = min(stride, kernel)``. At the paper's
size the rule changes nothing, so the paper's network is reproduced exactly; on a small
input a layer whose kernel would not fit degrades to a full-extent convolution along that
dimension (output size 1) instead of failing. Clamping the stride to the kernel keeps every
input pixel inside some receptive field. The flattened size feeding the first fully
connected layer is measured by a dummy forward pass, never hand-computed.

Example:
    >>> import torch
    >>> net = make_network("conv3d", (4, 10, 16, 64), n_actions=5)
    >>> net(torch.zeros(2, 4, 10, 16, 64, dtype=torch.uint8)).shape
    torch.Size([2, 5])
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar, cast

import torch
from torch import nn

from symco_sumo.agents.config import IMAGE_NETWORKS  # noqa: F401  (re-exported)
from symco_sumo.errors import ConfigError

ObsShape = tuple[int, int, int, int]  # (C, T, H, W)


def fit_conv(
    kernel: Sequence[int], stride: Sequence[int], size: Sequence[int]
) -> tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...]]:
    """Fit one convolution to its input, dimension by dimension.

    Args:
        kernel: Nominal kernel size per dimension.
        stride: Nominal stride per dimension.
        size: Input size per dimension.

    Returns:
        ``(kernel, stride, output_size)`` after ``kernel = min(kernel, size)`` and
        ``stride = min(stride, kernel)``; output size ``(size - kernel) // stride + 1``.
    """
    k = tuple(min(int(k_), int(n)) for k_, n in zip(kernel, size, strict=True))
    s = tuple(min(int(s_), k_) for s_, k_ in zip(stride, k, strict=True))
    out = tuple((int(n) - k_) // s_ + 1 for n, k_, s_ in zip(size, k, s, strict=True))
    return k, s, out


def _validate_shape(obs_shape: Sequence[int], n_actions: int) -> ObsShape:
    shape = tuple(int(v) for v in obs_shape)
    if len(shape) != 4 or any(v <= 0 for v in shape):
        raise ConfigError(
            f"obs_shape must be 4 positive ints (C, T, H, W), actual value: {tuple(obs_shape)}"
        )
    if int(n_actions) <= 0:
        raise ConfigError(f"n_actions must be > 0, actual value: {n_actions}")
    return shape  # a 4-tuple: mypy narrows it by len()


def as_input(obs: torch.Tensor) -> torch.Tensor:
    """A batch as the networks compute on it: float32, ``uint8`` pixels scaled to [0, 1]
    (in place on the new tensor: one allocation). Converting once and passing the float
    batch to several networks gives the same values as passing the ``uint8`` batch."""
    if obs.dtype == torch.uint8:
        return obs.to(torch.float32).div_(255.0)
    return obs.to(torch.float32)


class QNetwork(nn.Module):
    """Base class: input checks, ``uint8`` scaling and the fully connected head.

    Subclasses build ``self.features`` (a module mapping the prepared input to a feature
    map) in ``_build_features`` and may override ``_select`` to choose which frames they
    see. The head is ``Flatten -> Linear(flat, hidden) -> ReLU -> Linear(hidden, n_actions)``.

    Args:
        obs_shape: Observation shape ``(C, T, H, W)``.
        n_actions: Number of discrete actions.
        hidden: Width of the hidden fully connected layer.
        width: Scales every layer's channels and the hidden width (1 = the published
            sizes); a cheaper network at the same depth and kernels.
    """

    name: ClassVar[str] = ""

    def __init__(
        self, obs_shape: Sequence[int], n_actions: int, hidden: int, width: float = 1.0
    ) -> None:
        super().__init__()
        self.obs_shape: ObsShape = _validate_shape(obs_shape, n_actions)
        self.n_actions = int(n_actions)
        if isinstance(width, bool) or not isinstance(width, (int, float)) or not 0 < width <= 8:
            raise ConfigError(f"network width: expected a number in (0, 8], got {width!r}")
        self.width = float(width)
        hidden = self._ch(hidden)
        self.hidden = hidden
        self.dueling = False
        self.features = self._build_features()
        with torch.no_grad():
            # Measured, not computed: the fitted kernels make hand formulas error-prone.
            dummy = torch.zeros((1, *self.obs_shape))
            flat = int(self.features(self._select(dummy)).flatten(1).shape[1])
        self.flat_features = flat
        self.head: nn.Module = nn.Sequential(
            nn.Flatten(),
            nn.Linear(flat, hidden),
            nn.ReLU(),
            nn.Linear(hidden, self.n_actions),
        )

    def make_dueling(self) -> QNetwork:
        """Replace the head by a dueling one (Wang et al. 2016, "Dueling Network
        Architectures for Deep Reinforcement Learning"): after the hidden layer, a value
        ``V(s)`` and advantages ``A(s, a)``, combined as ``V + A - mean_a A``. Returns self."""
        self.head = DuelingHead(self.flat_features, self.hidden, self.n_actions)
        self.dueling = True
        return self

    def output_bias(self) -> nn.Parameter:
        """The bias every Q-value adds: the last layer's, or the value stream's (dueling)."""
        if self.dueling:
            return cast(DuelingHead, self.head).value.bias
        return cast(nn.Linear, cast(nn.Sequential, self.head)[-1]).bias

    def _ch(self, n: int) -> int:
        """``n`` channels (or units) scaled by ``width``."""
        return max(1, round(n * self.width))

    def _build_features(self) -> nn.Module:
        raise NotImplementedError

    def _select(self, x: torch.Tensor) -> torch.Tensor:
        """Map ``(B, C, T, H, W)`` to the tensor the feature extractor consumes."""
        return x

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q-values ``(B, n_actions)`` of a batch ``(B, C, T, H, W)``."""
        if tuple(obs.shape[1:]) != self.obs_shape or obs.dim() != 5:
            raise ValueError(
                f"{type(self).__name__} expects (B, *{self.obs_shape}), "
                f"actual shape: {tuple(obs.shape)}"
            )
        x = as_input(obs)
        return self.head(self.features(self._select(x)))

    def parameter_count(self) -> int:
        """Number of trainable parameters."""
        return sum(p.numel() for p in self.parameters() if p.requires_grad)


class DuelingHead(nn.Module):
    """``Flatten -> Linear(flat, hidden) -> ReLU``, then ``V = Linear(hidden, 1)`` and
    ``A = Linear(hidden, n_actions)``; Q = V + A - mean(A) (the mean keeps V and A
    identifiable)."""

    def __init__(self, flat: int, hidden: int, n_actions: int) -> None:
        super().__init__()
        self.trunk = nn.Sequential(nn.Flatten(), nn.Linear(flat, hidden), nn.ReLU())
        self.value = nn.Linear(hidden, 1)
        self.advantage = nn.Linear(hidden, n_actions)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = self.trunk(x)
        a = self.advantage(h)
        return self.value(h) + a - a.mean(dim=1, keepdim=True)


def _conv2d_stack(
    in_channels: int, hw: tuple[int, int], specs: Sequence[tuple[int, int, int]]
) -> nn.Sequential:
    """Conv2d + ReLU layers from ``(out_channels, kernel, stride)`` specs, fitted to ``hw``."""
    layers: list[nn.Module] = []
    size: tuple[int, ...] = hw
    c = in_channels
    for out_c, kernel, stride in specs:
        k, s, size = fit_conv((kernel, kernel), (stride, stride), size)
        layers += [nn.Conv2d(c, out_c, kernel_size=(k[0], k[1]), stride=(s[0], s[1])), nn.ReLU()]
        c = out_c
    return nn.Sequential(*layers)


class Conv3DQNet(QNetwork):
    """The paper's Conv3D Q-network (SymCoDrive, Toghi et al., IROS 2021, Fig. 4).

    Three 3D convolutions over (time, height, width), each followed by ReLU, as realised
    in the authors' code: ``Conv3d(C->32, k(1,8,8), s(1,4,4))`` (per-frame spatial
    features, no temporal mixing yet), ``Conv3d(32->64, k(3,4,4), s(1,2,2))`` (first
    temporal mixing over 3 frames), ``Conv3d(64->64, k3, s1)``, then FC 512 and FC
    ``n_actions``. At the paper's input (4, 10, 64, 512) the flattened size is 92,160 (the
    authors' 500 px wide map gives their 90,624). Kernels are fitted to small inputs by
    the module-level rule.
    """

    name = "conv3d"

    def __init__(
        self, obs_shape: Sequence[int], n_actions: int, hidden: int = 512, width: float = 1.0
    ) -> None:
        super().__init__(obs_shape, n_actions, hidden, width)

    def _build_features(self) -> nn.Module:
        c, t, h, w = self.obs_shape
        specs = [
            (self._ch(32), (1, 8, 8), (1, 4, 4)),
            (self._ch(64), (3, 4, 4), (1, 2, 2)),
            (self._ch(64), (3, 3, 3), (1, 1, 1)),
        ]
        layers: list[nn.Module] = []
        size: tuple[int, ...] = (t, h, w)
        in_c = c
        for out_c, kernel, stride in specs:
            k, s, size = fit_conv(kernel, stride, size)
            layers += [
                nn.Conv3d(in_c, out_c, kernel_size=(k[0], k[1], k[2]), stride=(s[0], s[1], s[2])),
                nn.ReLU(),
            ]
            in_c = out_c
        return nn.Sequential(*layers)


class Mnih2013QNet(QNetwork):
    """Atari DQN CNN (Mnih et al. 2013, "Playing Atari with Deep Reinforcement Learning").

    As in the Atari network, the frame history is folded into image channels: the input
    ``(C, T, H, W)`` becomes ``C*T`` channels. Layers as published: ``Conv2d(C*T->16, 8x8,
    s4)``, ``Conv2d(16->32, 4x4, s2)``, ReLU each, FC 256, FC ``n_actions``. Kernels are
    fitted to small inputs by the module-level rule.
    """

    name = "mnih2013"

    def __init__(
        self, obs_shape: Sequence[int], n_actions: int, hidden: int = 256, width: float = 1.0
    ) -> None:
        super().__init__(obs_shape, n_actions, hidden, width)

    def _build_features(self) -> nn.Module:
        c, t, h, w = self.obs_shape
        return _conv2d_stack(c * t, (h, w), [(self._ch(16), 8, 4), (self._ch(32), 4, 2)])

    def _select(self, x: torch.Tensor) -> torch.Tensor:
        return x.flatten(1, 2)  # (B, C, T, H, W) -> (B, C*T, H, W)


class Egorov2016QNet(QNetwork):
    """Multi-agent DQN CNN on an image-like state (Egorov 2016).

    Source: M. Egorov, "Multi-agent deep reinforcement learning", Stanford CS231n report,
    2016, which encodes a multi-agent grid world as an image with one channel per entity
    class (allies, opponents, obstacles, self) and learns Q-values with a small CNN. The
    SymCoDrive paper gives no layer sizes for it; our reading, chosen to stay small and to
    keep the 5x5-then-3x3 pattern of that report: ``Conv2d(n*C->32, 5x5, s2)``,
    ``Conv2d(32->64, 3x3, s2)``, ``Conv2d(64->64, 3x3, s2)``, ReLU each, FC 256, FC
    ``n_actions``. The VelocityMap channels play the role of its entity channels.

    Input: the ``n_frames`` newest frames stacked as channels (default 2). Egorov's state is
    a single time step; one extra frame gives one step of motion, which separates this
    baseline from ``toghi2021`` (newest frame only). ``n_frames=1`` is the literal reading.

    Args:
        obs_shape: ``(C, T, H, W)``.
        n_actions: Number of actions.
        hidden: Hidden FC width.
        n_frames: Newest frames used; clipped to T.
    """

    name = "egorov2016"

    def __init__(
        self,
        obs_shape: Sequence[int],
        n_actions: int,
        hidden: int = 256,
        n_frames: int = 2,
        width: float = 1.0,
    ) -> None:
        if int(n_frames) <= 0:
            raise ConfigError(f"n_frames must be > 0, actual value: {n_frames}")
        self.n_frames = min(int(n_frames), int(tuple(obs_shape)[1]))
        super().__init__(obs_shape, n_actions, hidden, width)

    def _build_features(self) -> nn.Module:
        c, _, h, w = self.obs_shape
        return _conv2d_stack(
            c * self.n_frames,
            (h, w),
            [(self._ch(32), 5, 2), (self._ch(64), 3, 2), (self._ch(64), 3, 2)],
        )

    def _select(self, x: torch.Tensor) -> torch.Tensor:
        return x[:, :, -self.n_frames :].flatten(1, 2)


class Toghi2021QNet(QNetwork):
    """2D CNN on the newest VelocityMap (Toghi et al. 2021, "Social coordination and
    altruism in autonomous driving", arXiv:2107.00200), the authors' earlier network.

    It sees one frame only, so any notion of motion must come from the VelocityMap's
    speed-encoding pixel values. The SymCoDrive paper gives no layer sizes; we use the
    2D counterpart of the Conv3D (same per-layer kernels and strides without the time
    axis), so that the comparison isolates the effect of the temporal stack:
    ``Conv2d(C->32, 8x8, s4)``, ``Conv2d(32->64, 4x4, s2)``, ``Conv2d(64->64, 3x3, s1)``,
    ReLU each, FC 512, FC ``n_actions``.
    """

    name = "toghi2021"

    def __init__(
        self, obs_shape: Sequence[int], n_actions: int, hidden: int = 512, width: float = 1.0
    ) -> None:
        super().__init__(obs_shape, n_actions, hidden, width)

    def _build_features(self) -> nn.Module:
        c, _, h, w = self.obs_shape
        return _conv2d_stack(
            c, (h, w), [(self._ch(32), 8, 4), (self._ch(64), 4, 2), (self._ch(64), 3, 1)]
        )

    def _select(self, x: torch.Tensor) -> torch.Tensor:
        return x[:, :, -1]  # newest frame, (B, C, H, W)


class MLPQNet(QNetwork):
    """A fully connected Q-network for small, non-image observations: the occupancy grid
    and the kinematics table (given as ``(1, 1, rows, features)``, see
    :func:`stack_shape`). Everything is flattened: ``Linear(C*T*H*W -> 256)``, ReLU, then
    the common head FC ``hidden``, FC ``n_actions``.
    """

    name = "mlp"

    def __init__(
        self, obs_shape: Sequence[int], n_actions: int, hidden: int = 256, width: float = 1.0
    ) -> None:
        super().__init__(obs_shape, n_actions, hidden, width)

    def _build_features(self) -> nn.Module:
        c, t, h, w = self.obs_shape
        return nn.Sequential(nn.Flatten(), nn.Linear(c * t * h * w, self._ch(256)), nn.ReLU())


NETWORKS: dict[str, type[QNetwork]] = {
    cls.name: cls for cls in (Conv3DQNet, Mnih2013QNet, Egorov2016QNet, Toghi2021QNet, MLPQNet)
}


def stack_shape(obs_shape: Sequence[int]) -> ObsShape:
    """The ``(C, T, H, W)`` a network and the replay use for an observation shape: a stack
    as it is, a 2-D table ``(rows, features)`` as ``(1, 1, rows, features)``."""
    shape = tuple(int(v) for v in obs_shape)
    if len(shape) == 4:
        return shape
    if len(shape) == 2:
        return (1, 1, *shape)
    raise ConfigError(f"obs_shape: expected (C, T, H, W) or (rows, features), got {shape}")


def make_network(
    name: str, obs_shape: Sequence[int], n_actions: int, dueling: bool = False, **kwargs: Any
) -> QNetwork:
    """Build a registered Q-network.

    Args:
        name: A key of :data:`NETWORKS`.
        obs_shape: Observation shape ``(C, T, H, W)``.
        n_actions: Number of discrete actions.
        dueling: With a dueling head (:meth:`QNetwork.make_dueling`).
        **kwargs: Extra constructor arguments (e.g. ``hidden``, ``n_frames``).

    Raises:
        ValueError: Unknown name or bad shape.
    """
    try:
        cls = NETWORKS[name]
    except KeyError:
        raise ConfigError(f"unknown network {name!r}; choose one of {sorted(NETWORKS)}") from None
    net = cls(obs_shape, n_actions, **kwargs)
    return net.make_dueling() if dueling else net
