"""Replay buffers: stacks come back exactly as stored, memory is shared, sampling laws hold."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symco_sumo.agents.replay import (
    ALL_ACTIONS,
    Batch,
    MergeAwareReplay,
    Transition,
    UniformReplay,
    bits_mask,
    mask_bits,
)
from symco_sumo.errors import ConfigError


def _chi2_critical(dof: int, z: float = 3.09) -> float:
    """Wilson-Hilferty approximation of the chi-square quantile (z = 3.09: p = 0.001)."""
    a = 2.0 / (9.0 * dof)
    return dof * (1.0 - a + z * math.sqrt(a)) ** 3


class _Stream:
    """One agent's frame stacks: reset pads the history with copies of the first frame."""

    def __init__(self, rng: np.random.Generator, shape: tuple[int, int, int, int]) -> None:
        self.rng = rng
        self.shape = shape
        self.stack = np.empty(0)

    def frame(self) -> np.ndarray:
        c, _, h, w = self.shape
        # few distinct values: equal neighbouring frames happen, exercising de-duplication
        return self.rng.integers(0, 3, (c, h, w), dtype=np.uint8) * 100

    def reset(self) -> np.ndarray:
        first = self.frame()
        self.stack = np.repeat(first[:, None], self.shape[1], axis=1)
        return self.stack.copy()

    def step(self) -> np.ndarray:
        self.stack = np.concatenate([self.stack[:, 1:], self.frame()[:, None]], axis=1)
        return self.stack.copy()


def _fill(
    buf: UniformReplay,
    n: int,
    n_streams: int,
    seed: int,
    max_len: int = 18,
    scramble_streams: bool = False,
) -> dict[int, tuple[np.ndarray, np.ndarray, int, float, bool]]:
    """Interleave n transitions from n_streams agents; return slot -> what was stored."""
    rng = np.random.default_rng(seed)
    streams = [_Stream(rng, buf.obs_shape) for _ in range(n_streams)]
    obs = [s.reset() for s in streams]
    left = [int(rng.integers(1, max_len + 1)) for _ in streams]
    stored = {}
    for i in range(n):
        k = int(rng.integers(n_streams))
        nxt = streams[k].step()
        left[k] -= 1
        terminated = left[k] == 0 and bool(rng.integers(2))
        truncated = left[k] == 0 and not terminated
        action, reward = int(rng.integers(5)), float(rng.normal())
        key = int(rng.integers(3)) if scramble_streams else k
        slot = buf.add(
            Transition(
                obs[k], action, reward, nxt, terminated, merge_distance_m=float(i), stream=key
            )
        )
        stored[slot] = (obs[k].copy(), nxt.copy(), action, reward, terminated)
        if terminated or truncated:
            obs[k] = streams[k].reset()
            left[k] = int(rng.integers(1, max_len + 1))
        else:
            obs[k] = nxt
    return stored


def _check_all(buf: UniformReplay, stored: dict) -> None:
    slots = np.array(sorted(stored))
    batch = buf.get(slots)
    for j, slot in enumerate(slots):
        o, n, a, r, d = stored[slot]
        np.testing.assert_array_equal(batch.obs[j], o)
        np.testing.assert_array_equal(batch.next_obs[j], n)
        assert batch.actions[j] == a and batch.rewards[j] == np.float32(r)
        assert batch.dones[j] == float(d)


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    capacity=st.integers(1, 40),
    n=st.integers(1, 150),
    n_streams=st.integers(1, 4),
    t=st.integers(1, 5),
    scramble=st.booleans(),
)
def test_stacks_round_trip(
    seed: int, capacity: int, n: int, n_streams: int, t: int, scramble: bool
) -> None:
    buf = UniformReplay(capacity, (2, t, 3, 4), np.uint8, seed=seed)
    stored = _fill(buf, n, n_streams, seed, max_len=6, scramble_streams=scramble)
    assert len(buf) == min(n, capacity) == len(stored)
    _check_all(buf, stored)
    # references are exact: nothing leaks and nothing live is freed
    fs = buf._frames
    assert fs.live == len(
        np.unique(
            np.concatenate(
                [buf._obs_ref[: len(buf)].ravel(), buf._next_ref[: len(buf)].ravel()]
                + [c for c in buf._cursors.values()]
            )
        )
    )
    assert (fs.refcount[: fs.top] >= 0).all()


def test_sample_returns_stored_transitions() -> None:
    buf = UniformReplay(200, (4, 10, 4, 8), np.uint8, seed=1)
    stored = _fill(buf, 500, 4, seed=2)
    batch = buf.sample(64)
    assert isinstance(batch, Batch)
    assert batch.obs.shape == (64, 4, 10, 4, 8) and batch.obs.dtype == np.uint8
    assert batch.obs.flags["C_CONTIGUOUS"]
    assert batch.actions.dtype == np.int64 and batch.rewards.dtype == np.float32
    assert batch.dones.dtype == np.float32 and batch.weights.dtype == np.float32
    np.testing.assert_array_equal(batch.weights, 1.0)
    for j, slot in enumerate(batch.indices):
        np.testing.assert_array_equal(batch.obs[j], stored[int(slot)][0])
        np.testing.assert_array_equal(batch.next_obs[j], stored[int(slot)][1])


def test_history_is_stored_once() -> None:
    """Four interleaved agents, 18-step episodes, T = 10: ~1 frame per transition."""
    shape = (4, 10, 8, 16)
    buf = UniformReplay(1000, shape, np.uint8, seed=0)
    _fill(buf, 3000, 4, seed=3)  # wraps three times: evicted frames must be freed
    assert len(buf) == 1000
    # 1 new frame per transition + 1 first frame per episode (~every 9.5 transitions)
    assert buf.live_frames < 1.25 * len(buf)
    naive = 2 * 10 * buf.frame_nbytes
    assert buf.bytes_per_transition < naive / 10
    assert buf.nbytes < 1000 * naive / 5


def test_float_obs_are_quantised() -> None:
    buf = UniformReplay(4, (1, 2, 2, 2), np.float32, seed=0)
    o = np.linspace(0, 1, 8, dtype=np.float32).reshape(1, 2, 2, 2)
    buf.add(Transition(o, 0, 0.0, o, True))
    np.testing.assert_array_equal(buf.get(np.array([0])).obs[0], np.rint(o * 255).astype(np.uint8))
    with pytest.raises(ValueError, match=r"must lie in \[0, 1\], actual range: \[0.0, 2.0\]"):
        buf.add(Transition(o * 2, 0, 0.0, o, True))


def test_unquantized_float_storage() -> None:
    """Occupancy grids lie in [-1, 1]: quantize=False keeps them exactly, as float32."""
    shape = (7, 3, 4, 5)
    buf = MergeAwareReplay(30, shape, np.float32, seed=0, quantize=False)
    rng = np.random.default_rng(0)
    stored = {}
    obs = rng.uniform(-1, 1, shape).astype(np.float32)
    for _ in range(40):
        nxt = np.concatenate([obs[:, 1:], rng.uniform(-1, 1, (7, 1, 4, 5))], axis=1)
        nxt = nxt.astype(np.float32)
        stored[buf.add(Transition(obs, 0, 0.0, nxt, False))] = (obs, nxt)
        obs = nxt
    batch = buf.get(np.array(sorted(stored)))
    assert batch.obs.dtype == np.float32
    for j, slot in enumerate(sorted(stored)):
        np.testing.assert_array_equal(batch.obs[j], stored[slot][0])
        np.testing.assert_array_equal(batch.next_obs[j], stored[slot][1])
    assert buf.frame_nbytes == 7 * 4 * 5 * 4
    assert buf.live_frames <= 30 + 3


def test_bad_inputs() -> None:
    with pytest.raises(ValueError, match="capacity must be > 0, actual value: 0"):
        UniformReplay(0, (1, 1, 1, 1))
    with pytest.raises(ValueError, match="obs_shape must be 4 positive ints"):
        UniformReplay(1, (1, 1, 1))
    with pytest.raises(ValueError, match="obs_dtype must be uint8 or a float dtype"):
        UniformReplay(1, (1, 1, 1, 1), np.int32)
    buf = UniformReplay(2, (1, 2, 2, 2))
    with pytest.raises(ValueError, match="cannot sample from an empty"):
        buf.sample(1)
    with pytest.raises(ValueError, match=r"obs must have shape \(1, 2, 2, 2\)"):
        buf.add(
            Transition(
                np.zeros((1, 2, 2), np.uint8), 0, 0.0, np.zeros((1, 2, 2, 2), np.uint8), False
            )
        )
    with pytest.raises(ValueError, match="reward must be finite, actual value: nan"):
        z = np.zeros((1, 2, 2, 2), np.uint8)
        buf.add(Transition(z, 0, float("nan"), z, False))
    for kwargs, msg in (
        ({"alpha": -1.0}, "alpha must be >= 0, actual value: -1.0"),
        ({"beta": 1.5}, r"beta must be in \[0, 1\], actual value: 1.5"),
        ({"merge_scale_m": 0.0}, "merge_scale_m must be > 0, actual value: 0.0"),
        ({"eps": 0.0}, "eps must be > 0, actual value: 0.0"),
        ({"reward_weight": -2.0}, "reward_weight must be >= 0, actual value: -2.0"),
    ):
        with pytest.raises(ValueError, match=msg):
            MergeAwareReplay(4, (1, 1, 1, 1), **kwargs)


def _merge_buffer(n: int = 20, **kwargs: float) -> tuple[MergeAwareReplay, np.ndarray, np.ndarray]:
    buf = MergeAwareReplay(n, (1, 1, 2, 2), np.uint8, seed=7, **kwargs)
    rng = np.random.default_rng(0)
    rewards = rng.uniform(-1, 1, n)
    dists = rng.uniform(-300, 300, n)
    dists[:3] = [0.0, 5.0, math.inf]
    z = np.zeros((1, 1, 2, 2), np.uint8)
    for r, d in zip(rewards, dists, strict=True):
        buf.add(Transition(z, 0, r, z, False, merge_distance_m=d))
    return buf, rewards.astype(np.float32), dists


def _expected_p(rewards, dists, alpha, rw, mw, scale, eps) -> np.ndarray:
    base = eps + rw * np.abs(rewards.astype(np.float64)) + mw * np.exp(-np.abs(dists) / scale)
    p = base**alpha
    return p / p.sum()


def test_merge_aware_probabilities_formula() -> None:
    kw = dict(alpha=0.7, reward_weight=2.0, merge_weight=3.0, merge_scale_m=40.0, eps=0.05)
    buf, rewards, dists = _merge_buffer(**kw)
    expected = _expected_p(
        rewards,
        dists,
        kw["alpha"],
        kw["reward_weight"],
        kw["merge_weight"],
        kw["merge_scale_m"],
        kw["eps"],
    )
    np.testing.assert_allclose(buf.probabilities(), expected, rtol=1e-6)


def test_merge_aware_empirical_distribution() -> None:
    buf, _, _ = _merge_buffer(alpha=1.0, merge_scale_m=30.0)
    p = buf.probabilities()
    draws = np.concatenate([buf.sample_indices(10_000)[0] for _ in range(20)])
    counts = np.bincount(draws, minlength=len(p))
    expected = p * len(draws)
    chi2 = float(((counts - expected) ** 2 / expected).sum())
    assert chi2 < _chi2_critical(len(p) - 1), (chi2, counts, expected)
    # and it is far from uniform, so the test has power
    uniform = np.full(len(p), len(draws) / len(p))
    assert float(((counts - uniform) ** 2 / uniform).sum()) > 10 * _chi2_critical(len(p) - 1)


def test_uniform_empirical_distribution() -> None:
    buf = UniformReplay(20, (1, 1, 1, 1), seed=3)
    z = np.zeros((1, 1, 1, 1), np.uint8)
    for _ in range(20):
        buf.add(Transition(z, 0, 0.0, z, False))
    draws = np.concatenate([buf.sample_indices(10_000)[0] for _ in range(10)])
    counts = np.bincount(draws, minlength=20)
    expected = len(draws) / 20
    assert float(((counts - expected) ** 2 / expected).sum()) < _chi2_critical(19)


def test_importance_weights() -> None:
    buf, _, _ = _merge_buffer(beta=0.6)
    p = buf.probabilities()
    n = len(p)
    idx, w = buf.sample_indices(500)
    expected = (n * p[idx]) ** -0.6 / ((n * p.min()) ** -0.6)
    np.testing.assert_allclose(w, expected, rtol=1e-5)
    assert w.max() <= 1.0 + 1e-6
    batch = buf.sample(8, beta=0.0)  # no correction
    np.testing.assert_array_equal(batch.weights, 1.0)


def test_alpha_zero_is_uniform() -> None:
    buf, _, _ = _merge_buffer(alpha=0.0)
    np.testing.assert_allclose(buf.probabilities(), 1.0 / 20)


@pytest.mark.parametrize("cls", [UniformReplay, MergeAwareReplay])
def test_state_dict_round_trip(cls: type[UniformReplay]) -> None:
    a = cls(50, (2, 3, 2, 3), np.uint8, seed=5)
    _fill(a, 120, 3, seed=9)
    b = cls(50, (2, 3, 2, 3), np.uint8, seed=0)
    b.load_state_dict(a.state_dict())
    for _ in range(3):
        ba, bb = a.sample(16), b.sample(16)
        for x, y in zip(ba, bb, strict=True):
            np.testing.assert_array_equal(x, y)
    # both keep evolving identically (cursors, free lists and RNG restored)
    stored_a = _fill(a, 60, 3, seed=11)
    _fill(b, 60, 3, seed=11)
    _check_all(b, stored_a)
    for x, y in zip(a.sample(16), b.sample(16), strict=True):
        np.testing.assert_array_equal(x, y)


def _episode(buf: UniformReplay, stream, rewards, terminal: bool, rng) -> list[np.ndarray]:
    """One agent's episode of len(rewards) steps; returns its observations o_0..o_n."""
    s = _Stream(rng, buf.obs_shape)
    obs = [s.reset()]
    for k, r in enumerate(rewards):
        obs.append(s.step())
        buf.add(
            Transition(obs[-2], 0, r, obs[-1], terminal and k == len(rewards) - 1, stream=stream)
        )
    return obs


def test_n_step_returns_follow_each_stream_and_stop_at_its_end() -> None:
    """n = 3: the batch sums r_t + g r_t+1 + g^2 r_t+2 along the transition's own stream
    (another stream interleaved), bootstraps from o_t+3 with discount g^3, and near the
    end sums fewer: to the termination (done) or the truncated stream's last step."""
    g = 0.5
    buf = UniformReplay(100, (1, 2, 2, 2), np.uint8, seed=0, n_step=3, gamma=g)
    rng = np.random.default_rng(0)
    a_rewards, b_rewards = [1.0, 2.0, 4.0, 8.0], [10.0, 20.0]
    s_a, s_b = _Stream(rng, buf.obs_shape), _Stream(rng, buf.obs_shape)
    a, b = [s_a.reset()], [s_b.reset()]
    for k in range(4):  # a's steps 0-3 (terminal at the last), b's 0-1 (truncated) between them
        a.append(s_a.step())
        buf.add(Transition(a[-2], 0, a_rewards[k], a[-1], k == 3, stream="a"))
        if k < 2:
            b.append(s_b.step())
            buf.add(Transition(b[-2], 0, b_rewards[k], b[-1], False, stream="b"))
    slots_a, slots_b = [0, 2, 4, 5], [1, 3]
    batch = buf.get(np.array(slots_a + slots_b))
    np.testing.assert_allclose(
        batch.rewards, [1 + g * 2 + g * g * 4, 2 + g * 4 + g * g * 8, 4 + g * 8, 8, 10 + g * 20, 20]
    )
    np.testing.assert_allclose(batch.discounts, [g**3, g**3, g**2, g, g**2, g])
    np.testing.assert_array_equal(batch.dones, [0, 1, 1, 1, 0, 0])
    for j, want in enumerate([a[3], a[4], a[4], a[4], b[2], b[2]]):
        np.testing.assert_array_equal(batch.next_obs[j], want)
    np.testing.assert_array_equal(batch.obs[0], a[0])
    # one-step buffers are unchanged: discount gamma, the stored next_obs
    one = UniformReplay(100, (1, 2, 2, 2), np.uint8, seed=0, gamma=g)
    obs = _episode(one, "a", a_rewards, True, np.random.default_rng(1))
    batch = one.get(np.arange(4))
    np.testing.assert_allclose(batch.rewards, a_rewards)
    np.testing.assert_allclose(batch.discounts, g)
    np.testing.assert_array_equal(batch.next_obs[1], obs[2])


def test_n_step_chain_breaks_at_an_evicted_transition_and_survives_a_checkpoint() -> None:
    g = 0.9
    buf = MergeAwareReplay(4, (1, 1, 2, 2), np.uint8, seed=0, n_step=3, gamma=g)
    _episode(buf, "a", [1.0, 1.0, 1.0], False, np.random.default_rng(0))  # slots 0-2
    _episode(
        buf, "b", [5.0, 5.0], False, np.random.default_rng(1)
    )  # slots 3, then 0 (evicts a's first)
    # a's second step (slot 1) links to slot 2; a's third (slot 2) has no successor
    np.testing.assert_allclose(buf.get(np.array([1, 2])).rewards, [1 + g, 1])
    # b's first (slot 3) links to slot 0, now b's second
    np.testing.assert_allclose(buf.get(np.array([3])).rewards, [5 + g * 5])
    copy = MergeAwareReplay(4, (1, 1, 2, 2), np.uint8, seed=0, n_step=3, gamma=g)
    copy.load_state_dict(buf.state_dict())
    _episode(buf, "a", [2.0], False, np.random.default_rng(2))
    _episode(copy, "a", [2.0], False, np.random.default_rng(2))
    for x, y in zip(buf.get(np.arange(4)), copy.get(np.arange(4)), strict=True):
        np.testing.assert_array_equal(x, y)
    with pytest.raises(ConfigError, match="n_step"):
        UniformReplay(4, (1, 1, 2, 2), n_step=0)


def test_truncated_streams_do_not_hold_frames_forever() -> None:
    """Episodes that end by the time limit never send done; only the newest MAX_STREAMS
    streams keep a cursor, so live frames stay bounded by the buffer, not the run."""
    from symco_sumo.agents.replay import MAX_STREAMS

    buf = UniformReplay(50, (1, 3, 2, 2), np.uint8, seed=0)
    rng = np.random.default_rng(0)
    for e in range(300):
        _episode(buf, f"e{e}", [0.0, 0.0], False, rng)
    assert len(buf._cursors) == MAX_STREAMS
    held = np.unique(
        np.concatenate(
            [buf._obs_ref[:50].ravel(), buf._next_ref[:50].ravel()] + list(buf._cursors.values())
        )
    )
    assert buf._frames.live == len(held) <= 50 * 2 * 3 + MAX_STREAMS * 3


def test_n_step_chain_never_crosses_into_a_new_episode_of_the_same_stream() -> None:
    """A stream id reused after a truncated episode (no done): the new episode's first
    obs is not the old one's last next_obs, so the old episode's last step is not linked."""
    buf = UniformReplay(10, (1, 2, 2, 2), np.uint8, seed=0, n_step=3, gamma=0.5)
    _episode(buf, "av0", [1.0, 1.0], False, np.random.default_rng(0))
    _episode(buf, "av0", [7.0, 7.0], False, np.random.default_rng(1))
    np.testing.assert_allclose(buf.get(np.arange(4)).rewards, [1.5, 1.0, 10.5, 7.0])


@given(st.lists(st.booleans(), min_size=1, max_size=8))
def test_mask_bits_round_trip(mask: list[bool]) -> None:
    bits = mask_bits(np.array(mask))
    assert 0 <= bits <= 255
    assert bits_mask(np.array([bits]), len(mask))[0].tolist() == mask
    assert (bits == ALL_ACTIONS) == all(mask)


def test_next_masks_follow_the_bootstrap_state_and_are_checkpointed() -> None:
    """A transition's next mask is the one of the state its target bootstraps from: with
    n = 2, the mask stored with the next step's transition; none given: every action."""
    buf = UniformReplay(8, (1, 1, 2, 2), np.uint8, seed=0, n_step=2)
    rng = np.random.default_rng(0)
    s = _Stream(rng, buf.obs_shape)
    obs = [s.reset()]
    masks = [np.array([1, 1, 0, 1, 1], bool), np.array([0, 1, 1, 1, 0], bool), None]
    for m in masks:
        obs.append(s.step())
        buf.add(Transition(obs[-2], 1, 1.0, obs[-1], False, stream="a", next_mask=m))
    got = bits_mask(buf.get(np.arange(3)).next_masks, 5)
    assert got.tolist() == [masks[1].tolist(), [True] * 5, [True] * 5]
    one = UniformReplay(8, (1, 1, 2, 2), np.uint8, seed=0)
    one.add(Transition(obs[0], 1, 1.0, obs[1], False, next_mask=masks[0]))
    assert bits_mask(one.get(np.array([0])).next_masks, 5)[0].tolist() == masks[0].tolist()
    copy = UniformReplay(8, (1, 1, 2, 2), np.uint8, seed=0, n_step=2)
    copy.load_state_dict(buf.state_dict())
    np.testing.assert_array_equal(
        copy.get(np.arange(3)).next_masks, buf.get(np.arange(3)).next_masks
    )
    with pytest.raises(ValueError, match="at most 8"):
        mask_bits(np.ones(9, bool))


def test_sum_tree_draws_what_a_cumulative_sum_draws() -> None:
    """The merge-aware replay's sum tree gives the slots a cumulative sum over every stored
    priority gives for the same uniform draws, through evictions and a checkpoint."""
    from symco_sumo.agents.replay import SumTree

    rng = np.random.default_rng(0)
    buf = MergeAwareReplay(300, (1, 1, 2, 2), np.uint8, seed=0)
    z = np.zeros((1, 1, 2, 2), np.uint8)
    for _ in range(700):  # wraps the ring twice
        buf.add(
            Transition(
                z, 0, float(rng.normal()), z, True, merge_distance_m=float(rng.uniform(-100, 100))
            )
        )
    p = buf._priority[: len(buf)]
    cdf = np.cumsum(p)
    u = rng.random(5000) * cdf[-1]
    expected = np.minimum(np.searchsorted(cdf, u, side="right"), len(buf) - 1)
    np.testing.assert_array_equal(buf._tree.find(u), expected)
    assert buf._tree.total == pytest.approx(cdf[-1], rel=1e-12) and buf._tree.min == p.min()
    copy = MergeAwareReplay(300, (1, 1, 2, 2), np.uint8, seed=0)
    copy.load_state_dict(buf.state_dict())
    np.testing.assert_array_equal(copy._tree.find(u), expected)
    np.testing.assert_array_equal(copy.sample(64).indices, buf.sample(64).indices)
    t = SumTree(5)  # capacities that are not a power of two
    t.rebuild(np.array([0.0, 3.0, 0.0, 1.0]))
    assert (
        t.leaves == 8
        and t.total == 4.0
        and t.min == 0.0
        and t.find(np.array([0.0, 2.9, 3.0])).tolist() == [1, 1, 3]
    )
