"""The V2V channel: who is connected, late and lost messages; perfect sharing unchanged."""

from __future__ import annotations

import numpy as np
import pytest

from symco_sumo.config import CommsConfig, EnvConfig
from symco_sumo.errors import ConfigError
from symco_sumo.reward import visibility
from symco_sumo.snapshot import AV, HV, Snapshot
from symco_sumo.v2v import V2VChannel

RANGE = 100.0


def road(t: float, shift: float = 0.0) -> Snapshot:
    """Agent a0 at 0 m, AV a1 at 150 m, human h at 220 m (+ shift): h is beyond a0's range,
    within a1's."""
    return Snapshot.from_rows(
        time_s=t,
        ids=["a0", "a1", "h"],
        role=[AV, AV, HV],
        s=[0.0 + shift, 150.0 + shift, 220.0 + shift],
        speed=[20.0, 20.0, 30.0],
    )


def channel(seed: int = 0, **comms) -> V2VChannel:
    ch = V2VChannel(RANGE, True, CommsConfig(**comms))
    ch.reset(seed)
    return ch


def test_perfect_sharing_is_the_union_of_every_avs_range():
    snap = road(0.0)
    masks, perceived = channel().views(snap, [0])
    assert perceived is None
    np.testing.assert_array_equal(masks, visibility(snap, [0], RANGE, True))
    assert masks[0].tolist() == [True, True, True]


def test_the_general_path_at_perfect_settings_equals_the_fast_one():
    rng = np.random.default_rng(3)
    for _ in range(20):
        n = 12
        snap = Snapshot.from_rows(
            ids=[f"v{i}" for i in range(n)],
            role=rng.choice([AV, HV], n).tolist(),
            s=rng.uniform(0, 600, n).tolist(),
            d=rng.uniform(-4, 4, n).tolist(),
        )
        rows = [i for i in range(n) if snap.role[i] == AV][:3] or [0]
        ch = channel()
        ch.perfect = False  # force the channel's own bookkeeping
        masks, perceived = ch.views(snap, rows)
        assert perceived is None
        np.testing.assert_array_equal(masks, visibility(snap, rows, RANGE, True))


def test_an_unconnected_or_deaf_agent_sees_only_its_own_range():
    snap = road(0.0)
    for comms in ({"share": 0.0}, {"loss": 1.0}):
        masks, _ = channel(**comms).views(snap, [0])
        assert masks[0].tolist() == [True, False, False]


def test_a_late_message_reports_where_the_vehicle_was():
    ch = channel(delay_steps=1)
    masks, perceived = ch.views(road(0.0), [0])
    assert masks[0].tolist() == [True, False, False] and perceived is None  # nothing arrived yet
    now = road(1.0, shift=30.0)  # everybody moved 30 m
    masks, perceived = ch.views(now, [0])
    assert masks[0].tolist() == [True, True, True]
    seen = perceived[0]
    # a1 and h are known from a1's message of one step ago; a0 sees itself now
    assert seen.s.tolist() == [30.0, 150.0, 220.0]
    assert seen.ids == now.ids and now.s.tolist() == [30.0, 180.0, 250.0]  # the truth untouched
    np.testing.assert_array_equal(seen.distances()[0], np.abs(seen.s - 30.0))


def test_the_draws_follow_the_episode_seed():
    def run(seed):
        ch = channel(seed, share=0.5, loss=0.5)
        return [ch.views(road(float(t)), [0])[0].tolist() for t in range(30)]

    assert run(1) == run(1)
    runs = [run(s) for s in range(8)]
    assert any(r != runs[0] for r in runs)  # the draws do differ between episodes


def test_comms_fields_are_checked():
    for bad in ({"share": 1.5}, {"loss": -0.1}, {"delay_steps": 1.5}, {"delay_steps": -1}):
        with pytest.raises(ConfigError, match="CommsConfig"):
            CommsConfig(**bad)
    cfg = EnvConfig(comms=CommsConfig(share=0.5, delay_steps=2))
    assert EnvConfig.from_dict(cfg.to_dict()) == cfg


def test_an_episode_under_lossy_late_v2v(make_env):
    comms = CommsConfig(share=0.7, delay_steps=2, loss=0.3)

    def play(comms):
        env = make_env(observation="velocity_map", comms=comms)
        obs, _ = env.reset(seed=5)
        seen = [obs["av_1"].copy()]
        while env.agents:
            obs, *_ = env.step({a: 1 for a in env.agents})
            if "av_1" in obs:
                seen.append(obs["av_1"].copy())
        env.close()
        return seen

    lossy, again, perfect = play(comms), play(comms), play(CommsConfig())
    assert len(lossy) == len(perfect)
    assert all(np.array_equal(a, b) for a, b in zip(lossy, again, strict=True))
    assert not all(np.array_equal(a, b) for a, b in zip(lossy, perfect, strict=True))
