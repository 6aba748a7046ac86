"""Experience replay with a de-duplicating frame store: uniform and merge-aware sampling.

Storage. An observation is a stack of the last T frames, ``(C, T, H, W)``, and
``obs[t+1]`` repeats ``obs[t]``'s last T-1 frames. Storing both stacks of every transition
would keep each frame ~2T times. Instead single frames ``(C, H, W)`` live in a reference
counted *frame store* and a transition holds two rows of T frame indices (``obs`` and
``next_obs``). When a transition is added:

- its ``obs`` reuses the frames of the previous ``next_obs`` of the same *stream* (one
  stream per agent, so interleaved agents do not break the chain);
- its ``next_obs`` reuses ``obs``'s last T-1 frames and adds only the newest one;
- inside a stack freshly written (episode start), a frame equal to its predecessor
  (the padded history of a reset) is stored once.

Every reuse is checked by comparing pixels, so a wrong stream id or a broken chain costs
memory, never correctness: the stacks returned by :meth:`sample` are always exactly the
ones given to :meth:`add` (after ``uint8`` quantisation of float input, unless
``quantize=False``). A frame is freed when the last transition referencing it is evicted.

Dtypes. VelocityMaps (values in [0, 1]) are stored as ``uint8`` (value x 255) and sampled
as ``uint8``; the networks divide by 255. Observations outside [0, 1] (the occupancy grid
lies in [-1, 1]) need ``quantize=False``: frames are then kept in the float ``obs_dtype``
and sampled as such.

Bytes per transition at the paper's size (4 x 64 x 512 frames, T = 10): one new frame of
131,072 B, plus 2*T int32 indices, action, reward, done, merge distance, priority, the
n-step links and the next state's action mask (129 B), and a 4 B
reference count per frame,
plus each episode's first frame amortised over the episode (a reset that pads the history
with copies of its first frame costs one frame). Measured with 4 interleaved agents and 18-step episodes
(``scripts/bench_agents.py``): 1.056 frames and 138,488 B per transition, against
2,621,440 B for two full ``uint8`` stacks (x18.9): the paper's 10,000-transition buffer
needs ~1.3 GiB instead of ~24 GiB.

Sampling. :class:`UniformReplay` draws indices uniformly with replacement.
:class:`MergeAwareReplay` realises the paper's merge-aware replay (Sec. IV, "inspired by
Schaul et al. 2015"): a transition's draw probability grows with its reward and its
closeness to the merge point,
``P(i) = p_i / sum_j p_j`` with
``p_i = (eps + reward_weight*|r_i| + merge_weight*exp(-|d_i| / merge_scale_m)) ** alpha``,
and the importance-sampling weights of prioritized replay correct the bias,
``w_i = (N * P(i)) ** -beta / max_j w_j`` (max over the whole buffer, as in Schaul et al.
Alg. 1, so that a weight does not depend on what else was drawn).

Example:
    >>> import numpy as np
    >>> buf = UniformReplay(100, (1, 2, 4, 4), np.uint8, seed=0)
    >>> o = np.zeros((1, 2, 4, 4), np.uint8)
    >>> buf.add(Transition(o, 1, 0.5, o, False, stream="av0"))
    0
    >>> buf.sample(4).obs.shape
    (4, 1, 2, 4, 4)
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from typing import Any, NamedTuple

import numpy as np

from symco_sumo.errors import ConfigError, must

ObsShape = tuple[int, int, int, int]

# Per-transition metadata [B]: two rows of frame indices (int32) + action (int64) +
# reward (float32) + done (bool) + merge distance (float32) + priority (float64) + the
# n-step links (serial, next slot, next serial: int64 each) + the next state's action mask
# (uint8 bits).
_META_BYTES_PER_T = 2 * 4  # two int32 indices per history frame
_META_BYTES_FIXED = 8 + 4 + 1 + 4 + 8 + 3 * 8 + 1
ALL_ACTIONS = 0xFF  # a next-state mask with every action open (bit k: action k)


def mask_bits(mask) -> int:
    """A bool action mask (at most 8 actions) as the replay's uint8 bits; None: all open."""
    if mask is None:
        return ALL_ACTIONS
    mask = np.asarray(mask, dtype=bool).reshape(-1)
    if len(mask) > 8:
        raise ValueError(f"an action mask has at most 8 actions, actual length: {len(mask)}")
    return int(np.packbits(mask, bitorder="little")[0]) | (ALL_ACTIONS << len(mask) & ALL_ACTIONS)


def bits_mask(bits: np.ndarray, n_actions: int) -> np.ndarray:
    """``(B,)`` uint8 bits -> bool ``(B, n_actions)`` masks."""
    return (
        (np.asarray(bits, dtype=np.uint8)[:, None] >> np.arange(n_actions, dtype=np.uint8)) & 1
    ).astype(bool)


# Streams whose last transition was not terminal keep a cursor (T frame references) and a
# link to that transition. A stream that ends by truncation never says so, so only the
# most recent MAX_STREAMS streams are kept: an older one that goes on costs a full stack
# and starts a new n-step chain, never a wrong sample.
MAX_STREAMS = 64


class Transition(NamedTuple):
    """One agent's step, as a rollout worker returns it and the replay stores it
    (:meth:`UniformReplay.add`, :meth:`DQNAgent.observe`).

    Attributes:
        obs: observation before the step, ``(C, T, H, W)``.
        action: the meta-action taken.
        reward: the reward received.
        next_obs: observation after the step.
        done: the episode terminated (no bootstrap); False on a time-limit truncation.
        merge_distance_m: the agent's distance past the merge point [m] (merge-aware
            replay; ``inf`` when unknown).
        stream: the agent's key (its index in the env's ``possible_agents``, or a str):
            the history it shares with its previous transition is stored once. An int or
            str, for checkpoints.
        next_mask: bool ``(n_actions,)``, the actions open in ``next_obs``
            (``info["action_mask"]``); None: all (``DQNConfig.action_mask``).
    """

    obs: np.ndarray
    action: int
    reward: float
    next_obs: np.ndarray
    done: bool
    merge_distance_m: float = math.inf
    stream: Hashable = 0
    next_mask: np.ndarray | None = None


class Batch(NamedTuple):
    """A sampled mini-batch; every field is a numpy array ready for ``torch.from_numpy``.

    Attributes:
        obs: ``(B, C, T, H, W)`` uint8 (value x 255), or the float ``obs_dtype`` when the
            buffer was built with ``quantize=False``.
        actions: ``(B,)`` int64.
        rewards: ``(B,)`` float32; with ``n_step`` > 1 the discounted sum of up to n
            rewards of the agent's following steps, ``sum_k gamma^k r_{t+k}``.
        next_obs: ``(B, C, T, H, W)``, same dtype as ``obs``: the observation the target
            bootstraps from (n steps ahead, or fewer where the agent's stream ended).
        dones: ``(B,)`` float32, 1.0 where the episode terminated (no bootstrap).
        weights: ``(B,)`` float32 importance-sampling weights (all 1 for uniform replay).
        indices: ``(B,)`` int64 buffer slots of the drawn transitions.
        discounts: ``(B,)`` float32, ``gamma^m`` for the m rewards summed (``gamma`` with
            ``n_step`` 1).
        next_masks: ``(B,)`` uint8, the actions open in ``next_obs`` as bits (bit k:
            action k; :func:`bits_mask` unpacks them); 255 where none was stored.
    """

    obs: np.ndarray
    actions: np.ndarray
    rewards: np.ndarray
    next_obs: np.ndarray
    dones: np.ndarray
    weights: np.ndarray
    indices: np.ndarray
    discounts: np.ndarray
    next_masks: np.ndarray | None = None


class _FrameStore:
    """Reference-counted single frames ``(C, H, W)`` in one growable array."""

    def __init__(
        self, frame_shape: tuple[int, int, int], initial_capacity: int, dtype: np.dtype
    ) -> None:
        self.frame_shape = frame_shape
        self.frames = np.zeros((max(1, initial_capacity), *frame_shape), dtype=dtype)
        self.refcount = np.zeros(len(self.frames), dtype=np.int32)
        self.top = 0  # slots [0, top) have been handed out at least once
        self.free: list[int] = []

    @property
    def live(self) -> int:
        return self.top - len(self.free)

    def put(self, frame: np.ndarray) -> int:
        """Write a frame into a free slot; its refcount starts at 0 (caller increfs)."""
        if self.free:
            slot = self.free.pop()
        else:
            if self.top == len(self.frames):
                self._grow()
            slot = self.top
            self.top += 1
        self.frames[slot] = frame
        return slot

    def _grow(self) -> None:
        # Doubling keeps the amortised copy cost O(1) per frame; a few grows at most.
        n = len(self.frames)
        frames = np.empty((2 * n, *self.frame_shape), dtype=self.frames.dtype)
        frames[:n] = self.frames
        refcount = np.zeros(2 * n, dtype=np.int32)
        refcount[:n] = self.refcount
        self.frames, self.refcount = frames, refcount

    def incref(self, slots: np.ndarray) -> None:
        np.add.at(self.refcount, slots, 1)

    def decref(self, slots: np.ndarray) -> None:
        np.subtract.at(self.refcount, slots, 1)
        for slot in np.unique(slots):
            if self.refcount[slot] == 0:
                self.free.append(int(slot))

    def equal(self, slot: int, frame: np.ndarray) -> bool:
        return bool(np.array_equal(self.frames[slot], frame))


class UniformReplay:
    """Ring buffer of transitions over a frame store, sampled uniformly with replacement.

    Args:
        capacity: Maximum number of transitions; the oldest is evicted first.
        obs_shape: ``(C, T, H, W)``.
        obs_dtype: dtype of the observations given to :meth:`add`: ``np.uint8``
            (value x 255) or a float dtype.
        seed: Seed of the sampling generator.
        quantize: Store float observations as uint8 (they must lie in [0, 1]); False keeps
            them in ``obs_dtype`` (any range, 4x the memory for float32).
        n_step: Rewards summed per sampled transition (1 = one-step returns). Each stream's
            transitions are linked in the order they are added, and a sample follows the
            links for up to ``n_step`` steps, stopping at a termination, at the stream's
            last stored transition or at an evicted one.
        gamma: Discount of the n-step sums and of ``Batch.discounts``.
    """

    def __init__(
        self,
        capacity: int,
        obs_shape: Sequence[int],
        obs_dtype: Any = np.uint8,
        seed: int = 0,
        quantize: bool = True,
        n_step: int = 1,
        gamma: float = 0.99,
    ) -> None:
        if int(capacity) <= 0:
            raise ConfigError(f"capacity must be > 0, actual value: {capacity}")
        if isinstance(n_step, bool) or not isinstance(n_step, (int, np.integer)) or n_step < 1:
            raise ConfigError(f"n_step must be an integer >= 1, actual value: {n_step!r}")
        if not (isinstance(gamma, (int, float)) and 0 <= gamma <= 1):
            raise ConfigError(f"gamma must be in [0, 1], actual value: {gamma!r}")
        self.n_step = int(n_step)
        self.gamma = float(gamma)
        shape = tuple(int(v) for v in obs_shape)
        if len(shape) != 4 or any(v <= 0 for v in shape):
            raise ConfigError(
                f"obs_shape must be 4 positive ints (C, T, H, W), actual value: {tuple(obs_shape)}"
            )
        dtype = np.dtype(obs_dtype)
        if dtype != np.uint8 and dtype.kind != "f":
            raise ConfigError(f"obs_dtype must be uint8 or a float dtype, actual value: {dtype}")
        self.capacity = int(capacity)
        self.obs_shape: ObsShape = shape
        self.obs_dtype = dtype
        self.quantize = bool(quantize)
        self.store_dtype = np.dtype(np.uint8) if dtype == np.uint8 or quantize else dtype
        c, t, h, w = shape
        self._t = t
        # Steady state needs ~1 frame per transition; start there, grow if episodes are short.
        self._frames = _FrameStore((c, h, w), min(self.capacity, 1024) + 2 * t, self.store_dtype)
        n = self.capacity
        self._obs_ref = np.zeros((n, t), dtype=np.int32)
        self._next_ref = np.zeros((n, t), dtype=np.int32)
        self._actions = np.zeros(n, dtype=np.int64)
        self._rewards = np.zeros(n, dtype=np.float32)
        self._dones = np.zeros(n, dtype=bool)
        self._merge_m = np.full(n, np.inf, dtype=np.float32)
        self._next_mask = np.full(n, ALL_ACTIONS, dtype=np.uint8)
        self._priority = np.zeros(n, dtype=np.float64)
        # n-step links: a slot's insertion serial, and the slot (and its serial, so that a
        # reused slot breaks the link) of the same stream's next transition
        self._serial = np.full(n, -1, dtype=np.int64)
        self._next_slot = np.full(n, -1, dtype=np.int64)
        self._next_serial = np.full(n, -1, dtype=np.int64)
        self._added = 0
        self._pos = 0
        self._size = 0
        # stream -> frame indices of its last next_obs (holding a reference each), oldest
        # stream first; stream -> (slot, serial) of its last transition
        self._cursors: dict[Hashable, np.ndarray] = {}
        self._last: dict[Hashable, tuple[int, int]] = {}
        self._rng = np.random.Generator(np.random.PCG64(seed))

    # ------------------------------------------------------------------ sizes
    def __len__(self) -> int:
        return self._size

    @property
    def frame_nbytes(self) -> int:
        """Bytes of one stored frame ``(C, H, W)``."""
        c, _, h, w = self.obs_shape
        return c * h * w * self.store_dtype.itemsize

    @property
    def nbytes(self) -> int:
        """Bytes allocated by the buffer (frame store capacity + transition arrays)."""
        arrays = (
            self._frames.frames,
            self._frames.refcount,
            self._obs_ref,
            self._next_ref,
            self._actions,
            self._rewards,
            self._dones,
            self._merge_m,
            self._next_mask,
            self._priority,
            self._serial,
            self._next_slot,
            self._next_serial,
        )
        return int(sum(a.nbytes for a in arrays))

    @property
    def live_frames(self) -> int:
        """Frames currently referenced (by stored transitions or stream cursors)."""
        return self._frames.live

    @property
    def bytes_per_transition(self) -> float:
        """Bytes actually used per stored transition (live frames + metadata), or 0."""
        if self._size == 0:
            return 0.0
        meta = _META_BYTES_PER_T * self._t + _META_BYTES_FIXED
        # + 4 B: each frame's int32 reference count
        return self._frames.live * (self.frame_nbytes + 4) / self._size + meta

    # ------------------------------------------------------------------- add
    def _quantise(self, obs: np.ndarray, name: str) -> np.ndarray:
        obs = np.asarray(obs)
        if tuple(obs.shape) != self.obs_shape:
            raise ValueError(f"{name} must have shape {self.obs_shape}, actual: {obs.shape}")
        if self.store_dtype != np.uint8:
            if obs.dtype.kind != "f":
                raise TypeError(f"{name} must be a float array, actual dtype: {obs.dtype}")
            return obs.astype(self.store_dtype, copy=False)
        if obs.dtype == np.uint8:
            return obs
        if obs.dtype.kind != "f":
            raise TypeError(f"{name} must be uint8 or float in [0, 1], actual dtype: {obs.dtype}")
        lo, hi = float(obs.min()), float(obs.max())
        if lo < 0.0 or hi > 1.0:
            raise ValueError(f"float {name} must lie in [0, 1], actual range: [{lo}, {hi}]")
        return np.rint(obs * 255.0).astype(np.uint8)

    def _write_stack(self, stack: np.ndarray) -> np.ndarray:
        """Store a (T, C, H, W) stack, de-duplicating consecutive equal frames."""
        refs = np.empty(self._t, dtype=np.int32)
        for k in range(self._t):
            if k > 0 and np.array_equal(stack[k], stack[k - 1]):
                refs[k] = refs[k - 1]
            else:
                refs[k] = self._frames.put(stack[k])
        return refs

    def _matches(self, refs: np.ndarray, stack: np.ndarray) -> bool:
        return all(self._frames.equal(int(r), stack[k]) for k, r in enumerate(refs))

    def add(self, t: Transition) -> int:
        """Store one :class:`Transition`; returns its buffer slot.

        ``t.done`` means *terminated* (a crash): no bootstrapping from ``t.next_obs``; a
        time-limit truncation is False. ``t.merge_distance_m`` weighs the draw of
        :class:`MergeAwareReplay`; ``t.stream`` keys the agent, whose history frames are
        stored once; ``t.next_mask`` is :attr:`Batch.next_masks`'s source (None: all open).
        """
        o = self._quantise(t.obs, "obs").transpose(1, 0, 2, 3)  # (T, C, H, W) view
        n = self._quantise(t.next_obs, "next_obs").transpose(1, 0, 2, 3)
        reward = float(t.reward)
        merge_distance_m = float(t.merge_distance_m)
        done, stream = bool(t.done), t.stream
        if not math.isfinite(reward):
            raise ValueError(f"reward must be finite, actual value: {reward}")
        if math.isnan(merge_distance_m):
            raise ValueError(f"merge_distance_m must not be NaN, actual value: {merge_distance_m}")
        slot = self._pos
        if self._size == self.capacity:  # evict first so its frames can be reused
            self._frames.decref(self._obs_ref[slot])
            self._frames.decref(self._next_ref[slot])

        cursor = self._cursors.get(stream)
        # the stream goes on (its last next_obs is this obs): reuse its frames, link its step
        continues = cursor is not None and self._matches(cursor, o)
        if continues and cursor is not None:  # (continues implies a cursor)
            obs_ref = cursor.copy()
        else:
            obs_ref = self._write_stack(o)
        # hold obs frames now: put() below must not hand out one of them
        self._frames.incref(obs_ref)

        if np.array_equal(n[:-1], o[1:]):
            next_ref = np.empty(self._t, dtype=np.int32)
            next_ref[:-1] = obs_ref[1:]
            if self._t > 1 and np.array_equal(n[-1], n[-2]):
                next_ref[-1] = next_ref[-2]
            else:
                next_ref[-1] = self._frames.put(n[-1])
        else:
            next_ref = self._write_stack(n)
        self._frames.incref(next_ref)

        # Move the stream cursor (to the end: newest stream last): take the new references
        # before dropping the old ones.
        self._cursors.pop(stream, None)
        if not done:
            self._frames.incref(next_ref)
            self._cursors[stream] = next_ref.copy()
        if cursor is not None:
            self._frames.decref(cursor)

        serial = self._added
        self._added += 1
        prev = self._last.pop(stream, None)
        if continues and prev is not None and self._serial[prev[0]] == prev[1]:
            self._next_slot[prev[0]], self._next_serial[prev[0]] = slot, serial
        self._serial[slot], self._next_slot[slot], self._next_serial[slot] = serial, -1, -1
        if not done:
            self._last[stream] = (slot, serial)
        while len(self._cursors) > MAX_STREAMS:
            oldest = next(iter(self._cursors))
            self._frames.decref(self._cursors.pop(oldest))
            self._last.pop(oldest, None)

        self._obs_ref[slot] = obs_ref
        self._next_ref[slot] = next_ref
        self._actions[slot] = int(t.action)
        self._rewards[slot] = reward
        self._dones[slot] = done
        self._merge_m[slot] = merge_distance_m
        self._next_mask[slot] = mask_bits(t.next_mask)
        self._priority[slot] = self._priority_of(reward, merge_distance_m)
        self._pos = (slot + 1) % self.capacity
        self._size = min(self._size + 1, self.capacity)
        return slot

    def _priority_of(self, reward: float, merge_distance_m: float) -> float:
        return 1.0

    # ---------------------------------------------------------------- sample
    def sample_indices(self, batch_size: int) -> tuple[np.ndarray, np.ndarray]:
        """Draw ``batch_size`` slots; returns ``(indices int64, weights float32)``."""
        self._check_sample(batch_size)
        idx = self._rng.integers(0, self._size, size=batch_size, dtype=np.int64)
        return idx, np.ones(batch_size, dtype=np.float32)

    def _check_sample(self, batch_size: int) -> None:
        if int(batch_size) <= 0:
            raise ValueError(f"batch_size must be > 0, actual value: {batch_size}")
        if self._size == 0:
            raise ValueError("cannot sample from an empty replay buffer")

    def stacks(self, refs: np.ndarray) -> np.ndarray:
        """Rebuild ``(B, C, T, H, W)`` stacks from ``(B, T)`` frame indices."""
        refs = np.asarray(refs)
        frames = self._frames.frames
        c, t, h, w = self.obs_shape
        out = np.empty((len(refs), c, t, h, w), dtype=frames.dtype)
        # One frame slot per history step straight into the output layout: 3x faster than
        # gathering (B, T, C, H, W) and transposing (42 MB per batch at the paper's size).
        for k in range(t):
            out[:, :, k] = frames[refs[:, k]]
        return out

    def get(self, indices: np.ndarray, weights: np.ndarray | None = None) -> Batch:
        """The transitions at ``indices`` as a :class:`Batch` (n-step returns when the
        buffer's ``n_step`` > 1)."""
        idx = np.asarray(indices, dtype=np.int64)
        if weights is None:
            weights = np.ones(len(idx), dtype=np.float32)
        rewards, discounts, last, done = self._follow(idx, self.n_step - 1, np.float32)
        return Batch(
            obs=self.stacks(self._obs_ref[idx]),
            actions=self._actions[idx].copy(),
            rewards=rewards,
            next_obs=self.stacks(self._next_ref[last]),
            dones=done.astype(np.float32),
            weights=np.asarray(weights, dtype=np.float32),
            indices=idx,
            discounts=discounts,
            next_masks=self._next_mask[last].copy(),  # the state the target bootstraps from
        )

    def _follow(
        self, idx: np.ndarray, max_steps: int | None, dtype: type
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Walk each transition's stream links at most ``max_steps`` steps on (None: to the
        end), stopping at a termination, the stream's last stored step or a link broken by
        eviction. Returns ``(sum_k gamma^k r_{t+k}, gamma^m, last slot, done)`` per row, the
        sums and discounts in ``dtype``; m is the number of rewards summed."""
        total = self._rewards[idx].astype(dtype)
        done = self._dones[idx].copy()
        discount: np.ndarray = np.full(len(idx), self.gamma, dtype=dtype)
        last = idx.copy()
        steps = 0
        while max_steps is None or steps < max_steps:
            nxt = self._next_slot[last]
            ok = ~done & (nxt >= 0)
            ok[ok] = self._serial[nxt[ok]] == self._next_serial[last[ok]]
            if not ok.any():
                break
            step = nxt[ok]
            total[ok] += discount[ok] * self._rewards[step]
            discount[ok] *= self.gamma
            last[ok], done[ok] = step, self._dones[step]
            steps += 1
        return total, discount, last, done

    def sample(self, batch_size: int) -> Batch:
        """Draw a mini-batch (with replacement)."""
        idx, w = self.sample_indices(batch_size)
        return self.get(idx, w)

    # ------------------------------------------------------------ checkpoint
    def state_dict(self) -> dict[str, Any]:
        """Everything needed to resume exactly (numpy arrays and plain Python values)."""
        fs = self._frames
        return {
            "kind": type(self).__name__,
            "capacity": self.capacity,
            "obs_shape": self.obs_shape,
            "frames": fs.frames[: fs.top].copy(),
            "refcount": fs.refcount[: fs.top].copy(),
            "free": np.asarray(fs.free, dtype=np.int64),
            "obs_ref": self._obs_ref.copy(),
            "next_ref": self._next_ref.copy(),
            "actions": self._actions.copy(),
            "rewards": self._rewards.copy(),
            "dones": self._dones.copy(),
            "merge_m": self._merge_m.copy(),
            "next_mask": self._next_mask.copy(),
            "priority": self._priority.copy(),
            "serial": self._serial.copy(),
            "next_slot": self._next_slot.copy(),
            "next_serial": self._next_serial.copy(),
            "added": self._added,
            "pos": self._pos,
            "size": self._size,
            "cursors": [(k, v.copy()) for k, v in self._cursors.items()],
            "last": [(k, int(slot), int(serial)) for k, (slot, serial) in self._last.items()],
            "rng": self._rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore :meth:`state_dict` output (arrays may be numpy or anything array-like)."""
        if state["kind"] != type(self).__name__:
            raise ValueError(f"state is for a {state['kind']}, not a {type(self).__name__}")
        if int(state["capacity"]) != self.capacity or tuple(state["obs_shape"]) != self.obs_shape:
            raise ValueError(
                f"state has capacity {state['capacity']} / obs_shape {tuple(state['obs_shape'])}, "
                f"buffer has {self.capacity} / {self.obs_shape}"
            )
        frames = np.asarray(state["frames"])
        if frames.dtype != self.store_dtype:
            raise ValueError(
                f"state stores {frames.dtype} frames, buffer stores {self.store_dtype}"
            )
        top = len(frames)
        fs = _FrameStore(
            self._frames.frame_shape,
            max(top, min(self.capacity, 1024) + 2 * self._t),
            self.store_dtype,
        )
        fs.frames[:top] = frames
        fs.refcount[:top] = np.asarray(state["refcount"], dtype=np.int32)
        fs.top = top
        fs.free = [int(v) for v in np.asarray(state["free"])]
        self._frames = fs
        self._obs_ref[:] = np.asarray(state["obs_ref"])
        self._next_ref[:] = np.asarray(state["next_ref"])
        self._actions[:] = np.asarray(state["actions"])
        self._rewards[:] = np.asarray(state["rewards"])
        self._dones[:] = np.asarray(state["dones"])
        self._merge_m[:] = np.asarray(state["merge_m"])
        self._next_mask[:] = np.asarray(state["next_mask"])
        self._priority[:] = np.asarray(state["priority"])
        self._pos = int(state["pos"])
        self._size = int(state["size"])
        self._cursors = {k: np.asarray(v, dtype=np.int32).copy() for k, v in state["cursors"]}
        for name in ("serial", "next_slot", "next_serial"):
            getattr(self, f"_{name}")[:] = np.asarray(state[name])
        self._added = int(state["added"])
        self._last = {k: (int(slot), int(serial)) for k, slot, serial in state["last"]}
        self._rng.bit_generator.state = state["rng"]


class SumTree:
    """Sums and minimums of ``capacity`` non-negative values in a binary tree (numpy
    arrays): setting one value costs O(log n), and a batch of prefix-sum lookups descends
    the tree once for the whole batch, instead of a cumulative sum over every stored value
    per draw. Measured: sampling 32 of 50,000 takes 104 us against 219 us for ``np.cumsum``
    + ``searchsorted``, plus 10 us per stored transition; at 5,000 the cumulative sum is
    faster (33 us against 83), at 500,000 17x slower (scripts/bench_replay.py).

    Example:
        >>> t = SumTree(4)
        >>> for i, v in enumerate([1.0, 0.0, 2.0, 1.0]):
        ...     t[i] = v
        >>> t.total, t.min, t.find(np.array([0.5, 1.5, 3.9])).tolist()
        (4.0, 0.0, [0, 2, 3])
    """

    def __init__(self, capacity: int) -> None:
        self.leaves = 1 << max(0, int(capacity) - 1).bit_length()
        self._sum = np.zeros(2 * self.leaves, dtype=np.float64)
        self._min = np.full(2 * self.leaves, np.inf, dtype=np.float64)

    def __setitem__(self, i: int, value: float) -> None:
        j = int(i) + self.leaves
        s, m = self._sum, self._min
        s[j] = m[j] = value
        j //= 2
        while j:
            s[j] = s[2 * j] + s[2 * j + 1]
            m[j] = min(m[2 * j], m[2 * j + 1])
            j //= 2

    def rebuild(self, values: np.ndarray) -> None:
        """Set the first ``len(values)`` leaves (the rest empty) and every sum above them."""
        n, s, m = len(values), self._sum, self._min
        s[:] = 0.0
        m[:] = np.inf
        s[self.leaves : self.leaves + n] = m[self.leaves : self.leaves + n] = values
        lo = self.leaves
        while lo > 1:
            lo //= 2
            s[lo : 2 * lo] = s[2 * lo : 4 * lo : 2] + s[2 * lo + 1 : 4 * lo : 2]
            m[lo : 2 * lo] = np.minimum(m[2 * lo : 4 * lo : 2], m[2 * lo + 1 : 4 * lo : 2])

    @property
    def total(self) -> float:
        return float(self._sum[1])

    @property
    def min(self) -> float:
        """The smallest value set (``inf`` when none)."""
        return float(self._min[1])

    def find(self, u: np.ndarray) -> np.ndarray:
        """For each ``u`` in [0, total): the leaf ``i`` with ``sum(v[:i]) <= u < sum(v[:i+1])``."""
        u = np.asarray(u, dtype=np.float64).copy()
        idx = np.ones(len(u), dtype=np.int64)
        s = self._sum
        while idx[0] < self.leaves:
            left = 2 * idx
            ls = s[left]
            right = u >= ls
            u = np.where(right, u - ls, u)
            idx = np.where(right, left + 1, left)
        return idx - self.leaves


class MergeAwareReplay(UniformReplay):
    """Merge-aware prioritized replay (paper Sec. IV; after Schaul et al. 2015).

    A transition's priority is fixed when it is stored, from its reward and its vehicle's
    distance to the merge point:
    ``p_i = (eps + reward_weight*|r_i| + merge_weight*exp(-|d_i|/merge_scale_m)) ** alpha``.
    Draws are with replacement, ``P(i) = p_i / sum_j p_j``; importance weights are
    ``w_i = (N P(i)) ** -beta / max_j w_j``. The paper states only proportionality to the
    reward and to spatial closeness; the additive form, the exponential closeness kernel and
    the PER exponents are our choice.

    Args:
        capacity: Maximum number of transitions.
        obs_shape: ``(C, T, H, W)``.
        obs_dtype: ``np.uint8`` or a float dtype.
        seed: Sampling seed.
        quantize: See :class:`UniformReplay`.
        alpha: Priority exponent (0 = uniform).
        beta: Importance-sampling exponent (0 = no correction, 1 = full correction).
        reward_weight: Weight of ``|r_i|``.
        merge_weight: Weight of the closeness term.
        merge_scale_m: [m] decay length of the closeness term.
        eps: Floor keeping every transition drawable.
        n_step, gamma: See :class:`UniformReplay`.
    """

    def __init__(
        self,
        capacity: int,
        obs_shape: Sequence[int],
        obs_dtype: Any = np.uint8,
        seed: int = 0,
        quantize: bool = True,
        alpha: float = 0.6,
        beta: float = 0.4,
        reward_weight: float = 1.0,
        merge_weight: float = 1.0,
        merge_scale_m: float = 50.0,
        eps: float = 0.01,
        n_step: int = 1,
        gamma: float = 0.99,
    ) -> None:
        rules = (
            ("alpha", alpha, alpha >= 0, ">= 0"),
            ("beta", beta, 0 <= beta <= 1, "in [0, 1]"),
            ("reward_weight", reward_weight, reward_weight >= 0, ">= 0"),
            ("merge_weight", merge_weight, merge_weight >= 0, ">= 0"),
            ("merge_scale_m", merge_scale_m, merge_scale_m > 0, "> 0"),
            ("eps", eps, eps > 0, "> 0"),
        )
        for name, value, ok, rule in rules:
            must(ok and math.isfinite(value), name, rule, value, show=str)
        super().__init__(capacity, obs_shape, obs_dtype, seed, quantize, n_step, gamma)
        self.alpha = float(alpha)
        self.beta = float(beta)
        self.reward_weight = float(reward_weight)
        self.merge_weight = float(merge_weight)
        self.merge_scale_m = float(merge_scale_m)
        self.eps = float(eps)
        self._tree = SumTree(self.capacity)  # the stored priorities, for O(log N) draws

    def add(self, t: Transition) -> int:
        slot = super().add(t)
        self._tree[slot] = self._priority[slot]
        return slot

    def load_state_dict(self, state: dict[str, Any]) -> None:
        super().load_state_dict(state)
        self._tree.rebuild(self._priority[: self._size])

    def _priority_of(self, reward: float, merge_distance_m: float) -> float:
        closeness = math.exp(-abs(merge_distance_m) / self.merge_scale_m)
        base = self.eps + self.reward_weight * abs(reward) + self.merge_weight * closeness
        return base**self.alpha

    def probabilities(self) -> np.ndarray:
        """Draw probability ``P(i)`` of each stored slot ``0..len-1``."""
        p = self._priority[: self._size]
        return p / p.sum()

    def sample_indices(
        self, batch_size: int, beta: float | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Draw slots with probability ``P(i)``; returns ``(indices, IS weights)``.

        Args:
            batch_size: Number of draws (with replacement).
            beta: Overrides the IS exponent (e.g. for annealing towards 1).
        """
        self._check_sample(batch_size)
        beta = self.beta if beta is None else float(beta)
        u = self._rng.random(batch_size) * self._tree.total
        # rounding can carry a draw past the last stored slot: it is that slot
        idx = np.minimum(self._tree.find(u), self._size - 1)
        # (N P_i)^-beta / (N P_min)^-beta == (p_i / p_min)^-beta
        weights = (self._priority[idx] / self._tree.min) ** (-beta)
        return idx, weights.astype(np.float32)

    def sample(self, batch_size: int, beta: float | None = None) -> Batch:
        """Draw a prioritized mini-batch with its importance-sampling weights."""
        idx, w = self.sample_indices(batch_size, beta)
        return self.get(idx, w)
