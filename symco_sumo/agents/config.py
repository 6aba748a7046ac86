"""The DQN learner's hyper-parameters: :class:`DQNConfig`, validated, with the paper's
and the cpu presets. Plain Python (no torch), so that configs, the command line and
its ``--help`` load without the learning stack; :mod:`symco_sumo.agents.dqn` re-exports
it."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from symco_sumo.errors import ConfigError, drop_removed, field_checker, is_int, is_number

#: The registered Q-networks (``symco_sumo.agents.networks.NETWORKS``; a test checks both agree).
NETWORK_NAMES = ("conv3d", "mnih2013", "egorov2016", "toghi2021", "mlp")
#: The paper's four architectures, for image stacks ``(C, T, H, W)`` (VelocityMaps).
IMAGE_NETWORKS = ("conv3d", "mnih2013", "egorov2016", "toghi2021")

LOSSES = ("mse", "huber", "imitation")
CLIP_MODES = ("value", "norm", "none")
REPLAYS = ("uniform", "merge_aware")
# learner options that did not pay, removed (docs/journal/README.md, "Removed features"),
# with the defaults that saved configs hold them at
REMOVED_FIELDS = {
    "value_init": False,
    "return_bound": 0.0,
    "demo_margin_weight": 0.0,
    "demo_margin": 5.0,
}
DEVICES = ("auto", "cpu", "cuda")
ENSEMBLE_COMBINES = ("normalized", "mean", "vote")


@dataclass(frozen=True)
class DQNConfig:
    """DQN hyper-parameters, validated on construction.

    Defaults are the paper's Table II (and, where the paper is silent, the authors' code):
    see :meth:`paper`. Counts in ``steps`` are observed transitions; in ``grad_steps``,
    gradient steps.
    """

    network: str = "conv3d"
    """Q-network name, a key of ``symco_sumo.agents.networks.NETWORKS``."""
    network_width: float = 1.0
    """Scales the network's channels and hidden width (1 = the published sizes; 0.5 halves
    every layer, about a third of the Conv3D's cost per gradient step at the cpu preset)."""
    dueling: bool = False
    """A dueling head (value + advantages) on the network's features; False = the paper's."""
    action_mask: bool = False
    """Use the env's action masks (``info["action_mask"]``): a meta-action that would change
    nothing (a lane change towards no usable lane, a speed step past the last level) is
    never chosen, greedily or at random, and is left out of the TD target's max over the
    next state's actions. False = the paper's (every action always open)."""
    lr: float = 5e-4
    """Adam learning rate (paper: 0.0005)."""
    gamma: float = 0.95
    """Discount factor (paper: 0.95)."""
    n_step: int = 1
    """Rewards summed in each TD target: ``sum_{k<m} gamma^k r_{t+k} + gamma^m max Q(s_{t+m})``
    with m <= n_step along the agent's own steps (1 = the paper's one-step target)."""
    batch_size: int = 32
    """Mini-batch size (paper: 32)."""
    replay_capacity: int = 10_000
    """Replay buffer size in transitions (paper: 10,000)."""
    target_period: int = 200
    """Target network sync period [gradient steps] (paper: 200); unused when ``target_tau`` > 0."""
    target_tau: float = 0.0
    """Polyak averaging: after every gradient step the target moves ``tau`` of the way to the
    online weights (``w- <- (1 - tau) w- + tau w``); 0 = the paper's hard copy every
    ``target_period`` steps."""
    eps_start: float = 1.0
    """Initial exploration (paper: 1.0)."""
    eps_end: float = 0.1
    """Final exploration (paper: 0.1)."""
    eps_decay_steps: int = 20_000
    """Linear decay length [transitions observed] (authors' code: 20,000)."""
    learning_starts: int = 640
    """Transitions in the replay before the first gradient step (authors' code: 640)."""
    lr_warmup_steps: int = 0
    """Gradient steps over which the learning rate rises linearly from ``lr / n`` to
    ``lr`` (step k of n uses ``lr * k / n``); 0 = the full rate from the first step (the
    paper). A fresh Adam moves every weight by about ``lr`` per step whatever its gradient,
    so a warm start's first steps on a nearly empty replay can undo what it knew."""
    lr_end: float | None = None
    """With ``lr_decay_steps``: the learning rate falls linearly from ``lr`` at gradient
    step 0 to ``lr_end`` at step ``lr_decay_steps`` and stays there (times the warm-up's
    factor while it lasts). None = a constant ``lr`` (the paper)."""
    lr_decay_steps: int = 0
    """Gradient steps of the linear decay to ``lr_end`` (0 = none; both or neither)."""
    loss: str = "mse"
    """TD loss: "mse" (authors' code) or "huber" (smooth L1, delta 1); "imitation" is no
    TD loss: the cross-entropy of the network's outputs, read as logits, against the
    stored action, a teacher's label (``TrainConfig.teacher``, DAgger)."""
    imitation_balance: float = 0.0
    """With the ``imitation`` loss: each row's cross-entropy weighted by the count of its
    label in the mini-batch to the power ``-imitation_balance``, the weights normalised to
    sum to one. 0 (the default) is the plain mean; 1 gives every label present in the batch
    the same total weight, so a rare label (the guide's braking among many idle steps) is
    not drowned by the common ones; 0.5 is between."""
    double_dqn: bool = False
    """Select the bootstrap action with the online network (van Hasselt et al. 2016)."""
    reward_scale: float = 1.0
    """Rewards are multiplied by this in the TD target (they are stored as observed): a
    common DQN device to keep Q-values near the loss's scale; 1 = the paper."""
    grad_clip: float = 1.0
    """Clip threshold: each gradient element to [-c, c] ("value", authors' code) or the
    global norm to c ("norm")."""
    grad_clip_mode: str = "value"
    """One of "value", "norm" or "none"."""
    replay: str = "merge_aware"
    """Either "uniform" (authors' code) or "merge_aware" (the paper's prioritization)."""
    merge_alpha: float = 0.6
    """Merge-aware priority exponent (PER's alpha)."""
    merge_beta: float = 0.4
    """Merge-aware importance-sampling exponent (PER's beta)."""
    merge_reward_weight: float = 1.0
    """Weight of |reward| in the merge-aware priority."""
    merge_weight: float = 1.0
    """Weight of exp(-|distance to merge| / merge_scale_m) in the priority."""
    merge_scale_m: float = 50.0
    """[m] decay length of the closeness term."""
    merge_eps: float = 0.01
    """Priority floor, keeps every transition drawable."""
    device: str = "auto"
    """One of "auto" (CUDA when available), "cpu" or "cuda"."""
    ensemble: int = 1
    """Members of a deployed ensemble (``symco_sumo.agents.ensemble``, made by
    ``symco ensemble``): several trained networks acting on their combined
    Q-values. 1 = one network, the only value that trains."""
    ensemble_combine: str = "normalized"
    """How an ensemble combines its members' Q-values: ``normalized`` (each member's
    standardised over the actions, then averaged), ``mean`` (averaged as they are) or
    ``vote`` (each member's greedy action one vote; ties go to the normalized average)."""

    def __post_init__(self) -> None:
        need = field_checker(self, "DQNConfig")

        need(self.network in NETWORK_NAMES, "network", f"one of {sorted(NETWORK_NAMES)}")
        need(
            is_number(self.network_width) and 0 < self.network_width <= 8,
            "network_width",
            "a number in (0, 8]",
        )
        need(is_number(self.lr) and self.lr > 0, "lr", "> 0")
        need(is_number(self.gamma) and 0 <= self.gamma < 1, "gamma", "in [0, 1)")
        need(is_number(self.target_tau) and 0 <= self.target_tau <= 1, "target_tau", "in [0, 1]")
        need(
            is_int(self.lr_warmup_steps) and self.lr_warmup_steps >= 0,
            "lr_warmup_steps",
            "an int >= 0",
        )
        need(
            is_int(self.lr_decay_steps) and self.lr_decay_steps >= 0,
            "lr_decay_steps",
            "an int >= 0",
        )
        need(
            self.lr_end is None or (is_number(self.lr_end) and 0 < self.lr_end < math.inf),
            "lr_end",
            "a finite number > 0 or None",
        )
        need(
            (self.lr_end is None) == (self.lr_decay_steps == 0),
            "lr_decay_steps",
            "> 0 exactly when lr_end is set (a decay needs both)",
        )
        for name in ("batch_size", "replay_capacity", "target_period", "eps_decay_steps", "n_step"):
            need(is_int(getattr(self, name)) and getattr(self, name) > 0, name, "an int > 0")
        need(
            is_int(self.learning_starts) and self.learning_starts >= 0,
            "learning_starts",
            "an int >= 0",
        )
        need(
            self.batch_size <= self.replay_capacity,
            "batch_size",
            f"<= replay_capacity ({self.replay_capacity})",
        )
        need(
            self.learning_starts <= self.replay_capacity,
            "learning_starts",
            f"<= replay_capacity ({self.replay_capacity}), or training never starts",
        )
        for name in ("eps_start", "eps_end"):
            v = getattr(self, name)
            need(is_number(v) and 0 <= v <= 1, name, "in [0, 1]")
        need(self.loss in LOSSES, "loss", f"one of {LOSSES}")
        need(
            is_number(self.imitation_balance) and 0 <= self.imitation_balance <= 1,
            "imitation_balance",
            "in [0, 1]",
        )
        need(isinstance(self.double_dqn, bool), "double_dqn", "a bool")
        need(isinstance(self.dueling, bool), "dueling", "a bool")
        need(isinstance(self.action_mask, bool), "action_mask", "a bool")
        need(is_number(self.grad_clip) and self.grad_clip > 0, "grad_clip", "> 0")
        need(
            is_number(self.reward_scale) and 0 < self.reward_scale < math.inf,
            "reward_scale",
            "a finite number > 0",
        )
        need(self.grad_clip_mode in CLIP_MODES, "grad_clip_mode", f"one of {CLIP_MODES}")
        need(self.replay in REPLAYS, "replay", f"one of {REPLAYS}")
        need(is_number(self.merge_alpha) and self.merge_alpha >= 0, "merge_alpha", ">= 0")
        need(is_number(self.merge_beta) and 0 <= self.merge_beta <= 1, "merge_beta", "in [0, 1]")
        for name in ("merge_reward_weight", "merge_weight"):
            v = getattr(self, name)
            need(is_number(v) and v >= 0, name, ">= 0")
        need(is_number(self.merge_scale_m) and self.merge_scale_m > 0, "merge_scale_m", "> 0")
        need(is_number(self.merge_eps) and self.merge_eps > 0, "merge_eps", "> 0")
        need(self.device in DEVICES, "device", f"one of {DEVICES}")
        need(is_int(self.ensemble) and self.ensemble >= 1, "ensemble", "an int >= 1")
        need(
            self.ensemble_combine in ENSEMBLE_COMBINES,
            "ensemble_combine",
            f"one of {ENSEMBLE_COMBINES}",
        )

    @classmethod
    def paper(cls) -> DQNConfig:
        """The paper's setting: Table II, Conv3D, merge-aware replay; MSE loss, gradient
        value clipping at 1, 640 warm-up transitions and 20,000-step epsilon decay from
        the authors' code."""
        return cls()

    @classmethod
    def cpu(cls) -> DQNConfig:
        """A setting that learns within an hour on two CPU cores at the CPU observation
        preset (4 x 10 x 64 x 16): shorter warm-up (200) and epsilon decay (3,000), a 5,000
        transition buffer, and double DQN with the Huber loss (the plain-DQN/MSE run
        collapsed late in training, docs/learning.md); everything else as the paper."""
        return cls(
            replay_capacity=5_000,
            learning_starts=200,
            eps_decay_steps=3_000,
            double_dqn=True,
            loss="huber",
        )

    def replace(self, **changes: Any) -> DQNConfig:
        """A copy with ``changes`` applied (and validated)."""
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        """Plain dict of every field (for run directories and checkpoints)."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> DQNConfig:
        """Build from a dict, rejecting unknown keys (no silent typos)."""
        values = drop_removed(values, REMOVED_FIELDS, "DQNConfig")
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ConfigError(
                f"DQNConfig: unknown fields {unknown}; expected some of {sorted(known)}"
            )
        return cls(**values)


def epsilon_at(config: DQNConfig, steps: int) -> float:
    """Linear epsilon schedule: ``eps_start`` at 0 to ``eps_end`` at ``eps_decay_steps``."""
    frac = min(1.0, max(0, steps) / config.eps_decay_steps)
    return config.eps_start + frac * (config.eps_end - config.eps_start)
