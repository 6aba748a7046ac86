"""DQN learner shared by all AVs: epsilon-greedy acting, replay, target network, checkpoints.

One network is trained and deployed in every AV (paper Sec. IV): :meth:`DQNAgent.act`
answers a batch of observations, one row per AV, in a single forward pass, and each AV's
transition is pushed separately with :meth:`DQNAgent.observe` (as in the authors' code).
Exploration is :func:`epsilon_greedy`, the one ε-greedy rule of the project (the rollout
workers of :mod:`symco_sumo.training` use it too).

Counters. ``steps`` counts observed transitions (every AV's transition counts once); the
epsilon schedule and ``learning_starts`` are in these units, as in the authors' code
(learning starts at 640 transitions, epsilon decays over 20,000). ``grad_steps`` counts
gradient steps; the target network is synced every ``target_period`` of them (or, with
``target_tau`` > 0, moved a fraction ``tau`` towards the online network after each).

Example:
    >>> import numpy as np
    >>> cfg = DQNConfig.cpu().replace(network="mnih2013", learning_starts=2, batch_size=2)
    >>> agent = DQNAgent(cfg, obs_shape=(1, 2, 8, 8), n_actions=5, seed=0)
    >>> obs = np.zeros((3, 1, 2, 8, 8), np.uint8)  # three AVs at once
    >>> agent.act(obs).shape
    (3,)
"""

from __future__ import annotations

import copy
import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import IO, Any

import numpy as np
import torch
import torch.nn.functional as F

from symco_sumo.agents.config import DQNConfig, epsilon_at
from symco_sumo.agents.ensemble import QEnsemble
from symco_sumo.agents.networks import QNetwork, as_input, make_network
from symco_sumo.agents.replay import Batch, MergeAwareReplay, Transition, UniformReplay, bits_mask
from symco_sumo.errors import CheckpointError, ConfigError

_FORMAT = 1  # checkpoint layout version


def epsilon_greedy(
    q_values: np.ndarray,
    epsilon: float,
    rng: np.random.Generator,
    explore: Sequence[bool] | None = None,
    allowed: np.ndarray | None = None,
) -> np.ndarray:
    """ε-greedy actions ``(B,)`` int64 from Q-values ``(B, n_actions)``.

    Row by row, in order: a row that may explore (``explore[i]``, default all) draws
    ``rng.random()`` and, below ``epsilon``, a uniform action ``rng.integers(0, n)``; every
    other row takes its argmax. ``allowed`` (bool ``(B, n_actions)``, optional) narrows a
    row's random action to its allowed ones, ``rng.integers(0, count)`` among them (safe
    exploration, or the env's action mask); a row with none allowed draws from all.
    ``allowed`` leaves the argmax alone: to mask it too, pass :func:`masked_q` values.
    The draws depend only on ``rng``'s state and the rows that explore, so an episode
    played with one seed is the same in any process.
    """
    q_values = np.asarray(q_values)
    actions = q_values.argmax(axis=1).astype(np.int64)
    n = q_values.shape[1]
    for i in range(len(actions)):
        if (explore is None or explore[i]) and rng.random() < epsilon:
            choices = np.flatnonzero(allowed[i]) if allowed is not None else ()
            if len(choices):
                actions[i] = int(choices[rng.integers(0, len(choices))])
            else:
                actions[i] = int(rng.integers(0, n))
    return actions


def lr_at(config: DQNConfig, step: int) -> float:
    """The learning rate of gradient step ``step`` (0-based): ``lr``, decayed linearly to
    ``lr_end`` over ``lr_decay_steps``, times the warm-up's ``min(1, (step + 1) / n)``."""
    lr = config.lr
    if config.lr_decay_steps:
        assert config.lr_end is not None  # DQNConfig: lr_end and lr_decay_steps come together
        lr += min(1.0, step / config.lr_decay_steps) * (config.lr_end - config.lr)
    if config.lr_warmup_steps:
        lr *= min(1.0, (step + 1) / config.lr_warmup_steps)
    return lr


def masked_q(q_values: np.ndarray, allowed: np.ndarray | None) -> np.ndarray:
    """Q-values with the closed actions (``allowed`` False) at -inf, so that no argmax picks
    one; ``allowed`` None: unchanged."""
    if allowed is None:
        return q_values
    return np.where(np.asarray(allowed, dtype=bool), q_values, -np.inf)


def imitation_loss(
    logits: torch.Tensor, labels: torch.Tensor, balance: float = 0.0
) -> torch.Tensor:
    """The cross-entropy of ``logits`` (B, A) against the teacher's ``labels`` (B,), each
    row weighted by its label's count in the batch to the power ``-balance`` (weights
    normalised to sum to one; ``DQNConfig.imitation_balance``): 0 is the plain mean."""
    if not balance:
        return F.cross_entropy(logits, labels)
    counts = torch.bincount(labels, minlength=logits.shape[1]).to(logits.dtype)
    weights = counts[labels].pow(-balance)
    per_row = F.cross_entropy(logits, labels, reduction="none")
    return (weights * per_row).sum() / weights.sum()


def resolve_device(name: str) -> torch.device:
    """``"auto"`` -> CUDA when available, else CPU; ``"cuda"`` without a GPU is an error."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise ConfigError(
            "DQNConfig.device: 'cuda' requested but torch.cuda.is_available() is False"
        )
    return torch.device(name)


def _as_obs_tensor(obs: np.ndarray | torch.Tensor, device: torch.device) -> torch.Tensor:
    if isinstance(obs, torch.Tensor):
        return obs.to(device)
    obs = np.asarray(obs)
    if obs.ndim != 5:
        raise ValueError(
            f"expected a batch (B, C, T, H, W); actual shape: {obs.shape} "
            "(add a leading axis for a single observation)"
        )
    # uint8 crosses to the GPU 4x smaller; the network scales it.
    return torch.from_numpy(np.ascontiguousarray(obs)).to(device, non_blocking=True)


def _tree_to_torch(x: Any) -> Any:
    """numpy arrays -> tensors, recursively, so that ``torch.load(weights_only=True)`` works."""
    if isinstance(x, np.ndarray):
        return torch.from_numpy(np.ascontiguousarray(x))
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, dict):
        return {k: _tree_to_torch(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return type(x)(_tree_to_torch(v) for v in x)
    return x


def _tree_to_numpy(x: Any) -> Any:
    if isinstance(x, torch.Tensor):
        return x.cpu().numpy()
    if isinstance(x, dict):
        return {k: _tree_to_numpy(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return type(x)(_tree_to_numpy(v) for v in x)
    return x


def _added_channels(theirs: tuple[int, ...], mine: tuple[int, ...]) -> int | None:
    """Channels ``mine`` adds to ``theirs`` (0: the same shape); None when the shapes
    differ in anything but a larger first (channel) axis."""
    if len(theirs) != len(mine) or not mine or theirs[1:] != mine[1:] or theirs[0] > mine[0]:
        return None
    return mine[0] - theirs[0]


def _pad_input_channels(
    saved: dict[str, torch.Tensor],
    fresh: dict[str, torch.Tensor],
    old_c: int,
    new_c: int,
    where: str,
) -> dict[str, torch.Tensor]:
    """``saved`` weights fitted to a network whose input has ``new_c`` channels, not
    ``old_c``: a tensor that differs from ``fresh``'s only in its input axis (1), in the
    ratio of the channel counts (a Conv3d's ``C``, or a Conv2d's ``C * T`` with frames
    folded in), gets zeros for the added channels, which come last."""
    out = dict(saved)
    for key, mine in fresh.items():
        theirs = saved.get(key)
        if theirs is None or theirs.shape == mine.shape:
            continue
        if (
            theirs.dim() < 2
            or theirs.shape[:1] != mine.shape[:1]
            or theirs.shape[2:] != mine.shape[2:]
            or theirs.shape[1] * new_c != mine.shape[1] * old_c
        ):
            raise CheckpointError(
                f"{where}: weights {key} of shape {tuple(theirs.shape)} do not fit this "
                f"network's {tuple(mine.shape)}"
            )
        pad = torch.zeros_like(mine)
        pad[:, : theirs.shape[1]] = theirs
        out[key] = pad
    return out


class DQNAgent:
    """Deep Q-learning with a target network and (uniform or merge-aware) replay.

    Args:
        config: Hyper-parameters.
        obs_shape: ``(C, T, H, W)`` of one observation.
        n_actions: Number of discrete actions (5 meta-actions in the paper).
        seed: Seeds the network initialisation, exploration and replay sampling
            (independent streams), so two agents with one seed act and learn identically.
        obs_dtype: dtype of the observations given to :meth:`observe` (uint8, or float).
        quantize_obs: Store float observations as uint8 (they must lie in [0, 1], like the
            VelocityMap); False for observations in another range (the occupancy grid).
    """

    def __init__(
        self,
        config: DQNConfig,
        obs_shape: Sequence[int],
        n_actions: int,
        seed: int = 0,
        obs_dtype: Any = np.uint8,
        quantize_obs: bool = True,
    ) -> None:
        self.config = config
        self.obs_shape = tuple(int(v) for v in obs_shape)
        self.n_actions = int(n_actions)
        self.seed = int(seed)
        self.obs_dtype = np.dtype(obs_dtype)
        self.quantize_obs = bool(quantize_obs)
        self.device = resolve_device(config.device)

        net_ss, act_ss, replay_ss = np.random.SeedSequence(self.seed).spawn(3)
        torch_seed = int(net_ss.generate_state(1, np.uint64)[0] % (2**63))
        # A private torch RNG: building an agent neither depends on nor disturbs global state.
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(torch_seed)
            nets = [
                make_network(
                    config.network,
                    self.obs_shape,
                    self.n_actions,
                    width=float(config.network_width),
                    dueling=config.dueling,
                )
                for _ in range(config.ensemble)
            ]
        q = nets[0] if config.ensemble == 1 else QEnsemble(nets, config.ensemble_combine)
        # an ensemble (config.ensemble > 1) only acts: it is loaded, never trained
        self.q_network: QNetwork | QEnsemble = q.to(self.device)
        self.target_network: QNetwork | QEnsemble = copy.deepcopy(self.q_network).requires_grad_(
            False
        )
        self.optimizer = torch.optim.Adam(self.q_network.parameters(), lr=config.lr)
        self._rng = np.random.Generator(np.random.PCG64(act_ss))
        replay_seed = int(replay_ss.generate_state(1, np.uint64)[0])
        self.replay: UniformReplay
        if config.replay == "uniform":
            self.replay = UniformReplay(
                config.replay_capacity,
                self.obs_shape,
                self.obs_dtype,
                replay_seed,
                quantize=self.quantize_obs,
                n_step=config.n_step,
                gamma=config.gamma,
            )
        else:
            self.replay = MergeAwareReplay(
                config.replay_capacity,
                self.obs_shape,
                self.obs_dtype,
                replay_seed,
                quantize=self.quantize_obs,
                alpha=config.merge_alpha,
                beta=config.merge_beta,
                reward_weight=config.merge_reward_weight,
                merge_weight=config.merge_weight,
                merge_scale_m=config.merge_scale_m,
                eps=config.merge_eps,
                n_step=config.n_step,
                gamma=config.gamma,
            )
        self.steps = 0  # transitions observed
        self.grad_steps = 0

    # ----------------------------------------------------------------- acting
    @property
    def epsilon(self) -> float:
        """Current exploration rate (linear in observed transitions)."""
        return epsilon_at(self.config, self.steps)

    @torch.no_grad()
    def q_values(self, obs: np.ndarray | torch.Tensor) -> np.ndarray:
        """``(B, n_actions)`` float32 Q-values of the online network."""
        return self.q_network(_as_obs_tensor(obs, self.device)).float().cpu().numpy()

    def act(
        self, obs: np.ndarray | torch.Tensor, greedy: bool = False, mask: np.ndarray | None = None
    ) -> np.ndarray:
        """Epsilon-greedy (or greedy) actions for a batch, one row per agent.

        Args:
            obs: ``(B, C, T, H, W)`` observations (uint8 or float in [0, 1]).
            greedy: Ignore epsilon (evaluation).
            mask: bool ``(B, n_actions)``, the actions open to each row (the env's
                ``info["action_mask"]``); used with ``DQNConfig.action_mask`` only.

        Returns:
            ``(B,)`` int64 actions; each row explores independently with prob. epsilon.
        """
        if obs.ndim != 5 or tuple(obs.shape[1:]) != self.obs_shape:
            raise ValueError(
                f"expected a batch (B, *{self.obs_shape}); actual shape: {tuple(obs.shape)} "
                "(add a leading axis for a single observation)"
            )
        q = self.q_values(obs)
        allowed = mask if self.config.action_mask else None
        if greedy:
            return masked_q(q, allowed).argmax(axis=1).astype(np.int64)
        return epsilon_greedy(masked_q(q, allowed), self.epsilon, self._rng, allowed=allowed)

    # --------------------------------------------------------------- learning
    def observe(self, t: Transition, stream_prefix: str = "") -> None:
        """Store one agent's :class:`Transition` (see :meth:`UniformReplay.add`; its
        ``stream`` prefixed, e.g. with the episode) and count a step. ``t.done`` means
        *terminated* (no bootstrap); a time-limit truncation is False. With
        ``DQNConfig.action_mask`` the TD target's max runs over ``t.next_mask``'s actions."""
        if stream_prefix:
            t = t._replace(stream=f"{stream_prefix}{t.stream}")
        self.replay.add(t)
        self.steps += 1

    @property
    def ready(self) -> bool:
        """Whether :meth:`train_step` will take a gradient step."""
        return len(self.replay) >= max(self.config.learning_starts, self.config.batch_size)

    def sync_target(self) -> None:
        """Copy the online weights into the target network."""
        self.target_network.load_state_dict(self.q_network.state_dict())

    def td_target(self, batch: Batch) -> torch.Tensor:
        """Each transition's TD target ``r·reward_scale + gamma^m (1 - done) Q-(s', a*)``
        (no gradient): ``a*`` is the online network's argmax with double DQN, else the
        target network's; ``gamma^m`` is the batch's own discount with n-step returns. With
        ``DQNConfig.action_mask`` both the argmax and the max run over the actions open in
        ``s'`` (``Batch.next_masks``)."""
        cfg, dev = self.config, self.device
        # converted once: the target and (double DQN) the online network both read it
        next_obs = as_input(torch.from_numpy(batch.next_obs).to(dev, non_blocking=True))
        rewards = torch.from_numpy(batch.rewards).to(dev)
        if cfg.reward_scale != 1.0:
            rewards = rewards * cfg.reward_scale
        dones = torch.from_numpy(batch.dones).to(dev)
        closed = None
        if cfg.action_mask and batch.next_masks is not None:
            closed = torch.from_numpy(~bits_mask(batch.next_masks, self.n_actions)).to(dev)
        with torch.no_grad():
            next_q_target = self.target_network(next_obs)
            if closed is not None:
                next_q_target = next_q_target.masked_fill(closed, -math.inf)
            if cfg.double_dqn:
                online = self.q_network(next_obs)
                if closed is not None:
                    online = online.masked_fill(closed, -math.inf)
                best = online.argmax(dim=1, keepdim=True)
                next_q = next_q_target.gather(1, best).squeeze(1)
            else:
                next_q = next_q_target.max(dim=1).values
            # n-step: the batch's own discount gamma^m per row (m rewards summed)
            discount = cfg.gamma if cfg.n_step == 1 else torch.from_numpy(batch.discounts).to(dev)
            return rewards + discount * (1.0 - dones) * next_q

    def train_step(self) -> dict[str, float]:
        """One gradient step on a replay mini-batch.

        Returns:
            ``{}`` before ``learning_starts`` transitions are stored; else ``loss``,
            ``q_mean``, ``q_max``, ``target_mean``, ``td_abs_mean``, ``grad_norm`` (before
            clipping), ``epsilon`` and ``grad_steps``. With the ``imitation`` loss,
            ``target_mean`` is the batch's agreement with the labels (the share of rows
            whose argmax is the label) and ``td_abs_mean`` 0.
        """
        if self.config.ensemble > 1:
            raise ConfigError(
                f"an ensemble of {self.config.ensemble} networks acts but does not train"
            )
        if not self.ready:
            return {}
        cfg = self.config
        batch = self.replay.sample(cfg.batch_size)
        dev = self.device
        obs = torch.from_numpy(batch.obs).to(dev, non_blocking=True)
        actions = torch.from_numpy(batch.actions).to(dev)
        weights = torch.from_numpy(batch.weights).to(dev)

        if cfg.loss == "imitation":  # DAgger: the stored actions are a teacher's labels
            logits = self.q_network(obs)
            loss = imitation_loss(logits, actions, cfg.imitation_balance)
            q = logits.detach().gather(1, actions[:, None]).squeeze(1)
            target = (logits.detach().argmax(dim=1) == actions).float()  # agreement
            td = torch.zeros_like(q)
        else:
            q = self.q_network(obs).gather(1, actions[:, None]).squeeze(1)
            target = self.td_target(batch)
            td = q - target
            if cfg.loss == "mse":
                per_sample = td.pow(2)
            else:
                per_sample = F.smooth_l1_loss(q, target, reduction="none")
            loss = (weights * per_sample).mean()

        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        params = [p for p in self.q_network.parameters() if p.grad is not None]
        grad_norm = torch.nn.utils.get_total_norm([p.grad for p in params if p.grad is not None])
        if cfg.grad_clip_mode == "value":
            torch.nn.utils.clip_grad_value_(params, cfg.grad_clip)
        elif cfg.grad_clip_mode == "norm":
            torch.nn.utils.clip_grad_norm_(params, cfg.grad_clip)
        if cfg.lr_warmup_steps or cfg.lr_decay_steps:
            for group in self.optimizer.param_groups:
                group["lr"] = lr_at(cfg, self.grad_steps)
        self.optimizer.step()
        self.grad_steps += 1
        if cfg.target_tau > 0:
            with torch.no_grad():
                torch._foreach_lerp_(
                    list(self.target_network.parameters()),
                    list(self.q_network.parameters()),
                    cfg.target_tau,
                )
        elif self.grad_steps % cfg.target_period == 0:
            self.sync_target()

        # One device->host sync for all statistics.
        stats = torch.stack(
            [
                loss.detach(),
                q.detach().mean(),
                q.detach().max(),
                target.mean(),
                td.detach().abs().mean(),
                grad_norm.detach(),
            ]
        ).tolist()
        names = ("loss", "q_mean", "q_max", "target_mean", "td_abs_mean", "grad_norm")
        out = dict(zip(names, stats, strict=True))
        out["epsilon"] = self.epsilon
        out["grad_steps"] = float(self.grad_steps)
        return out

    # ------------------------------------------------------------ checkpoints
    def state_dict(self, include_replay: bool = True) -> dict[str, Any]:
        """Everything needed to resume exactly: weights, optimizer, counters, RNG state and
        (optionally, it dominates the size) the replay buffer."""
        return {
            "format": _FORMAT,
            "config": self.config.to_dict(),
            "obs_shape": list(self.obs_shape),
            "n_actions": self.n_actions,
            "seed": self.seed,
            "obs_dtype": self.obs_dtype.name,
            "quantize_obs": self.quantize_obs,
            "q": self.q_network.state_dict(),
            "target": self.target_network.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "steps": self.steps,
            "grad_steps": self.grad_steps,
            "rng": self._rng.bit_generator.state,
            "replay": _tree_to_torch(self.replay.state_dict()) if include_replay else None,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore :meth:`state_dict` output into this agent.

        Raises:
            CheckpointError: The state was made for another shape, action count or config
                (the device may differ).
        """
        if state.get("format") != _FORMAT:
            raise CheckpointError(f"unsupported checkpoint format {state.get('format')!r}")
        if tuple(state["obs_shape"]) != self.obs_shape or state["n_actions"] != self.n_actions:
            raise CheckpointError(
                f"checkpoint is for obs_shape {tuple(state['obs_shape'])} / "
                f"{state['n_actions']} actions, agent has {self.obs_shape} / {self.n_actions}"
            )
        # fields added after a checkpoint was written take their defaults
        saved = DQNConfig.from_dict(state["config"]).to_dict()
        saved.pop("device")
        mine = {k: v for k, v in self.config.to_dict().items() if k != "device"}
        if saved != mine:
            diff = {k: (saved.get(k), mine.get(k)) for k in mine if saved.get(k) != mine.get(k)}
            raise CheckpointError(f"checkpoint config differs (saved, agent): {diff}")
        if state.get("deployed"):  # weights only (deployable_state): q serves as the target too
            q = {k: v.float() for k, v in state["q"].items()}
            self.q_network.load_state_dict(q)
            self.target_network.load_state_dict(q)
            self.steps = int(state.get("steps", 0))
            self.grad_steps = int(state.get("grad_steps", 0))
            return
        self.q_network.load_state_dict(state["q"])
        self.target_network.load_state_dict(state["target"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.steps = int(state["steps"])
        self.grad_steps = int(state["grad_steps"])
        self._rng.bit_generator.state = state["rng"]
        if state.get("replay") is not None:
            self.replay.load_state_dict(_tree_to_numpy(state["replay"]))

    def warm_start(self, state: dict[str, Any], where: str = "checkpoint") -> None:
        """Start learning from another run's network: the online and target networks take
        the weights in ``state`` (a checkpoint or a deployed model, full or half precision);
        the optimizer, counters, exploration schedule and replay stay those of a new agent.
        Its other hyper-parameters may differ, the network must not.

        One difference of observation is allowed: more channels than the saved network
        had (e.g. the VelocityMap's speed channel, added last). The first layer's weights
        for the added channels start at zero, so the warm-started network acts exactly as
        the saved one until learning gives them weight.

        Raises:
            CheckpointError: ``state`` holds another network, width, observation shape
                (beyond added channels) or action count (``where`` names the file).
        """
        saved = state.get("config") or {}
        if int(saved.get("ensemble", 1)) > 1:
            raise CheckpointError(
                f"{where}: an ensemble of {saved['ensemble']} networks acts but does not train; "
                "warm-start from one of its members"
            )
        for key, default in (("network", None), ("network_width", 1.0), ("dueling", False)):
            theirs, mine = saved.get(key, default), getattr(self.config, key)
            if theirs != mine:
                raise CheckpointError(
                    f"{where}: holds a network with {key} {theirs!r}; this run trains "
                    f"{key} {mine!r} (match --network, --network-width, --dueling)"
                )
        theirs = tuple(state.get("obs_shape", ()))
        added = _added_channels(theirs, self.obs_shape)
        if added is None or state.get("n_actions") != self.n_actions:
            raise CheckpointError(
                f"{where}: made for observations {theirs} / "
                f"{state.get('n_actions')} actions; this run's are {self.obs_shape} / {self.n_actions} "
                "(same observation preset and frames needed; only channels may be added)"
            )
        q = {k: (v.float() if v.is_floating_point() else v) for k, v in state["q"].items()}
        if added:
            q = _pad_input_channels(
                q, self.q_network.state_dict(), theirs[0], self.obs_shape[0], where
            )
        self.q_network.load_state_dict(q)
        self.target_network.load_state_dict(q)

    def deployable_state(self, half: bool = True) -> dict[str, Any]:
        """The online network only (no target, optimizer, RNG or replay), in half precision
        by default: what a shipped model holds (``models/*.pt``). :meth:`load` reads it
        back as an agent that acts greedily; it cannot resume training."""
        state = self.state_dict(include_replay=False)
        q = {
            k: (v.half() if half and v.is_floating_point() else v).cpu()
            for k, v in state["q"].items()
        }
        keep = (
            "format",
            "config",
            "obs_shape",
            "n_actions",
            "seed",
            "obs_dtype",
            "quantize_obs",
            "steps",
            "grad_steps",
        )
        return {k: state[k] for k in keep} | {"q": q, "deployed": True}

    def save(self, file: str | os.PathLike[str] | IO[bytes], include_replay: bool = True):
        """``torch.save`` of :meth:`state_dict` into ``file`` (a path or a binary file).

        This writes in place; for a crash-safe file use
        ``symco_sumo.files.atomic_write(path, agent.save, binary=True)``, as training does.
        Returns ``file``.
        """
        if isinstance(file, (str, os.PathLike)):
            Path(file).parent.mkdir(parents=True, exist_ok=True)
        torch.save(self.state_dict(include_replay), file)
        return Path(file) if isinstance(file, (str, os.PathLike)) else file

    @classmethod
    def load(cls, path: str | os.PathLike[str], device: str | None = None) -> DQNAgent:
        """Rebuild an agent from :meth:`save` output.

        Args:
            path: Checkpoint file.
            device: Overrides the saved config's device (e.g. "cpu" for a GPU checkpoint).
        """
        return cls.from_state(read_checkpoint(path), device=device, where=str(path))

    @classmethod
    def from_state(
        cls, state: dict[str, Any], device: str | None = None, where: str = "checkpoint"
    ) -> DQNAgent:
        """Rebuild an agent from a state already read (:func:`read_checkpoint`), so a caller
        that also needs the file's other keys reads it once."""
        path = where
        try:
            config = DQNConfig.from_dict(state["config"])
            if device is not None:
                config = config.replace(device=device)
            agent = cls(
                config,
                state["obs_shape"],
                state["n_actions"],
                state["seed"],
                np.dtype(state["obs_dtype"]),
                bool(state.get("quantize_obs", True)),  # absent in the first checkpoints
            )
        except (KeyError, TypeError) as exc:
            raise CheckpointError(f"{path}: not a DQN checkpoint (missing {exc})") from None
        agent.load_state_dict(state)
        return agent


def read_checkpoint(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The state dict saved in ``path``; a missing, truncated or foreign file raises
    :class:`~symco_sumo.errors.CheckpointError` naming it."""
    try:
        # weights_only: a checkpoint is tensors and plain Python values, never code.
        state = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise CheckpointError(f"{path}: checkpoint not found") from None
    except Exception as exc:  # torch raises RuntimeError, EOFError, UnpicklingError, ...
        raise CheckpointError(f"{path}: not a readable checkpoint ({type(exc).__name__})") from None
    if not isinstance(state, dict) or state.get("format") != _FORMAT or "q" not in state:
        raise CheckpointError(f"{path}: not a symco-sumo DQN checkpoint")
    return state
