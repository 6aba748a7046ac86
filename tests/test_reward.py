"""SVO reward terms on hand-made states with known values (Toghi et al. 2021, Eq. 2-4)."""

import numpy as np
import pytest

from symco_sumo.config import RewardConfig
from symco_sumo.errors import ConfigError
from symco_sumo.reward import compute_rewards, utility, visibility
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot


def state(merged=False, collided=(False, False, False, False)):
    # av_a at s=0 (25 m/s), av_b at s=30 (35 m/s), hv at s=20 (15 m/s), mission at s=10 on the ramp
    return Snapshot.from_rows(
        ids=["av_a", "av_b", "hv", "mission"],
        role=[AV, AV, HV, MISSION],
        s=[0.0, 30.0, 20.0, 10.0],
        d=[0.0, 0.0, 0.0, -4.0],
        speed=[25.0, 35.0, 15.0, 20.0],
        accel=[1.0, 0.0, 0.0, 0.0],
        collided=list(collided),
        mission_merged=merged,
    )


def test_utility_is_the_authors_lmap():
    cfg = RewardConfig()
    np.testing.assert_allclose(
        utility(np.array([10.0, 15.0, 25.0, 35.0, 40.0]), cfg), [0, 0, 0.5, 1, 1]
    )


def test_terms_match_hand_computation():
    cfg = RewardConfig(eta=0.1, psi=1.0, lambda_e=1.0, lambda_c=2.0, lambda_s=3.0, merge_reward=1.0)
    snap = state(merged=True)
    snap.lane_changed[0] = True  # its last meta-action was a lane change
    vis = [np.ones(4, bool)]
    (t,) = compute_rewards(snap, [0], vis, cfg)
    assert t["speed"] == pytest.approx(0.5)
    assert t["lane_change"] == pytest.approx(-0.2)
    assert t["accel_change"] == pytest.approx(-0.1 * 1.0 / 8.0)
    assert t["collision"] == 0.0
    assert t["egoistic"] == pytest.approx(0.5 - 0.2 - 0.1 / 8)
    assert t["cooperative"] == pytest.approx(1.0)  # av_b's utility
    # HV: u = 0, d = 20 -> 0; mission: rM = 1 + u(20)=0.25 / (0.1 * sqrt(10^2 + 4^2))
    d_m = np.hypot(10.0, 4.0)
    assert t["sympathetic"] == pytest.approx(1.0 + 0.25 / (0.1 * d_m))
    assert t["total"] == pytest.approx(t["egoistic"] + 2 * t["cooperative"] + 3 * t["sympathetic"])


def test_psi_and_eta_scale_the_sympathy_term():
    snap = state()
    vis = [np.ones(4, bool)]
    a = compute_rewards(snap, [0], vis, RewardConfig(eta=1.0, psi=2.0))[0]["sympathetic"]
    d_m = np.hypot(10.0, 4.0)
    assert a == pytest.approx(0.25 / d_m**2)


def test_presets_switch_terms_off():
    snap = state(merged=True)
    vis = [np.ones(4, bool)]
    e = compute_rewards(snap, [0], vis, RewardConfig.preset("E"))[0]
    assert e["total"] == pytest.approx(e["egoistic"])
    c = compute_rewards(snap, [0], vis, RewardConfig.preset("C"))[0]
    assert c["total"] == pytest.approx(c["egoistic"] + c["cooperative"])
    with pytest.raises(ConfigError, match="expected one of"):
        RewardConfig.preset("XYZ")
    with pytest.raises(ConfigError, match="lambda_s: expected a number"):
        RewardConfig(lambda_s="lots")


def test_collision_and_invisible_vehicles():
    snap = state(collided=(True, False, False, False))
    vis = [np.array([True, False, False, False])]  # sees nobody but itself
    (t,) = compute_rewards(snap, [0], vis, RewardConfig())
    assert t["collision"] == -5.0
    assert t["cooperative"] == 0.0 and t["sympathetic"] == 0.0


def test_mission_av_is_an_ally_not_a_human():
    snap = state(merged=True)
    vis = [np.ones(4, bool), np.ones(4, bool)]
    t_av, t_mission = compute_rewards(snap, [0, 3], vis, RewardConfig(merge_reward=1.0))
    # for av_a the mission AV is an ally: its utility plus its merge reward
    assert t_av["cooperative"] == pytest.approx(1.0 + 0.25 + 1.0)
    assert t_mission["mission"] == 1.0


def test_visibility_v2v_union_and_local():
    snap = Snapshot.from_rows(
        ids=["a", "b", "h1", "h2"], role=[AV, AV, HV, HV], s=[0, 200, 50, 260]
    )
    local = visibility(snap, [0, 1], range_m=100, v2v=False)
    np.testing.assert_array_equal(local[0], [True, False, True, False])
    shared = visibility(snap, [0, 1], range_m=100, v2v=True)
    np.testing.assert_array_equal(shared[0], [True, True, True, True])


def test_negative_psi_is_refused():
    # 1/d^psi with psi < 0 would weigh far humans more than near ones: meaningless episodes
    with pytest.raises(ConfigError, match="psi: expected >= 0"):
        RewardConfig(psi=-1.0)
    assert RewardConfig(psi=0.0).psi == 0.0
