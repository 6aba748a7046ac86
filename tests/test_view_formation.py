"""The formation limited to each AV's frame (``cooperative_view``): roles come from what the
AV's VelocityMap shows."""

import numpy as np
import pytest

from symco_sumo.observe.config import VelocityMapConfig
from symco_sumo.policies import (
    ACCELERATE,
    DECELERATE,
    IDLE,
    VIEW_SIGHT_M,
    CooperativePolicy,
    ViewCooperativePolicy,
    make_policy,
)
from symco_sumo.snapshot import AV, MISSION, Snapshot


def _scene(s_avs: list[float], s_mission: float = 200.0) -> Snapshot:
    """AVs on the main road at ``s_avs`` (at least 60 m apart, no one else), the mission
    vehicle on the ramp at ``s_mission``; everyone at 25 m/s."""
    return Snapshot.from_rows(
        ids=[f"av_{i}" for i in range(len(s_avs))] + ["mission"],
        role=[AV] * len(s_avs) + [MISSION],
        s=[*s_avs, s_mission],
        d=[0.0] * len(s_avs) + [-3.5],
        speed=[25.0] * (len(s_avs) + 1),
    )


def test_an_av_that_sees_the_mission_plays_its_formation_role():
    # ahead by 20 m (in sight behind it: 38.4 m), the guide 50 m behind (sight 89.6 m ahead)
    snap = _scene([220.0, 150.0])
    rows, levels = [0, 1], [1, 1]
    assert ViewCooperativePolicy()(snap, rows, levels) == [ACCELERATE, DECELERATE]
    assert CooperativePolicy()(snap, rows, levels) == [ACCELERATE, DECELERATE]


def test_an_av_that_does_not_see_the_mission_drives_as_after_the_merge():
    # ahead by 60 m and behind by 120 m: both out of the default frame
    snap = _scene([260.0, 80.0])
    rows = [0, 1]
    assert CooperativePolicy()(snap, rows, [1, 1]) == [ACCELERATE, DECELERATE]
    view = ViewCooperativePolicy()
    assert view(snap, rows, [1, 1]) == [IDLE, IDLE]  # the middle level, held
    assert view(snap, rows, [0, 2]) == [ACCELERATE, DECELERATE]  # towards the middle level


def test_the_guide_is_the_nearest_av_behind_that_sees_the_mission():
    # 40 m and 100 m behind: the nearer guides; the other cannot see the mission
    snap = _scene([160.0, 100.0])
    assert ViewCooperativePolicy()(snap, [0, 1], [1, 1]) == [DECELERATE, IDLE]
    # 15 m and 80 m behind: both see it, the nearer guides, the other keeps its distance
    snap = _scene([185.0, 120.0])
    assert ViewCooperativePolicy()(snap, [0, 1], [1, 1]) == [DECELERATE, IDLE]


def test_the_sight_is_the_frame_and_is_a_named_teacher():
    p = make_policy("cooperative_view")
    assert p.name == "cooperative_view" and p.sight_m == VIEW_SIGHT_M == (38.4, 89.6)
    assert VelocityMapConfig.cpu().sight_m == pytest.approx(VIEW_SIGHT_M)  # the default frame
    assert VelocityMapConfig(length_m=550.0, behind_fraction=0.2).sight_m == (110.0, 440.0)
    # the mission beacon widens what the map tells of the mission, each side to its reach
    assert VelocityMapConfig.cpu().mission_sight_m == pytest.approx(VIEW_SIGHT_M)
    assert VelocityMapConfig.cpu(mission_beacon_m=512.0).mission_sight_m == (512.0, 512.0)
    wide = VelocityMapConfig(length_m=1000.0, behind_fraction=0.2, mission_beacon_m=512.0)
    assert wide.mission_sight_m == (512.0, 800.0)
    assert make_policy("cooperative_view", sight_m=(128, 512)).sight_m == (128.0, 512.0)
    assert make_policy("cooperative").sight_m is None
    # with a frame that reaches everyone it is the formation itself
    rng = np.random.default_rng(3)
    for _ in range(20):
        s = sorted(rng.uniform(0, 400, size=4))
        snap = _scene(list(s[:3]), s_mission=float(s[3]) - rng.uniform(0, 300))
        wide = ViewCooperativePolicy(sight_m=(1e4, 1e4))
        assert wide(snap, [0, 1, 2], [1, 1, 1]) == CooperativePolicy()(snap, [0, 1, 2], [1, 1, 1])


@pytest.mark.parametrize("row_s", [110.0, 240.0])
def test_the_frame_edges_count_as_seen(row_s):
    view = ViewCooperativePolicy(sight_m=(40.0, 90.0))
    a = view(_scene([row_s]), [0], [1])[0]
    assert a == (DECELERATE if row_s < 200.0 else ACCELERATE)
    beyond = _scene([row_s - 1.0 if row_s < 200.0 else row_s + 1.0])
    assert view(beyond, [0], [1])[0] == IDLE


def test_the_mission_role_channel_names_the_roles_of_the_formation_at_the_beacons_reach():
    """On random scenes (agents 10–900 m from the mission vehicle, everyone known) the
    map's mission-role channel names each agent's role as the formation limited to the
    map's mission sight does: the guide, an AV ahead of the mission (opener), one behind the
    guide that counts it (follower), or none."""
    from symco_sumo.observe.velocity_map import ROLE_VALUES, VelocityMapRasterizer
    from symco_sumo.snapshot import LaneStrip, RoadGeometry

    cfg = VelocityMapConfig.cpu(mission_beacon_m=512.0, av_beacon=True, mission_role=True)
    lane = LaneStrip("main_0", np.array([0.0, 3000.0]), np.zeros(2), 4.0, True)
    raster = VelocityMapRasterizer(cfg, RoadGeometry((lane,), 0.0, 3000.0, 1400.0, 1500.0, 4.0))
    view = ViewCooperativePolicy(sight_m=cfg.mission_sight_m)
    rng = np.random.default_rng(7)
    seen = set()
    for _ in range(40):
        n = int(rng.integers(1, 6))
        s_avs = (1500.0 + rng.choice([-1, 1], n) * rng.uniform(10.0, 900.0, n)).tolist()
        snap = _scene(s_avs, s_mission=1500.0)
        rows = list(range(n))
        sees, guide = view.guide_among(snap, rows, 1500.0)
        for r in rows:
            want = (
                "guide" if r == guide
                else "none" if not sees[r]
                else "opener" if snap.s[r] > 1500.0
                else "follower"
            )  # fmt: skip
            seen.add(want)
            assert raster.render(snap, r)[-1, 0, 0] == ROLE_VALUES[want], (s_avs, r)
    assert seen == set(ROLE_VALUES)
