"""Several on-ramps: every one is listed on ``NetworkInfo.on_ramps``, the first one
downstream of the road's start is the default, ``ramp_edge`` picks another."""

from __future__ import annotations

import dataclasses

import pytest

from symco_sumo.sim.network import OnRamp, analyze_network
from tests.conftest import NETS
from tests.sim.netbuild import merge_net


@pytest.fixture(scope="module")
def two_ramps(tmp_path_factory):
    # the downstream ramp sorts first by id: the default must still be the upstream one
    return merge_net(
        tmp_path_factory.mktemp("two"),
        "two",
        second_ramp={"id": "a_ramp", "lanes": 2, "gap_m": 150.0},
    )


def test_every_on_ramp_is_listed_in_road_order(two_ramps):
    info = analyze_network(two_ramps)
    assert info.main_route == ("main_in", "m1", "mid", "m2", "out")
    first, second = info.on_ramps
    assert isinstance(first, OnRamp) and dataclasses.is_dataclass(first)
    assert (first.edge, first.merge_edge, first.lanes, first.default) == ("r1", "m1", 1, True)
    assert (second.edge, second.merge_edge, second.lanes, second.default) == (
        "a_ramp",
        "m2",
        2,
        False,
    )
    assert first.accel_lane_m == pytest.approx(110.0, abs=0.5)
    assert second.accel_lane_m == pytest.approx(80.0, abs=3.0)
    assert first.merge_s == pytest.approx(info.merge_s)
    assert second.merge_s == pytest.approx(first.merge_s + 115.5 + 150.0, abs=3.0)
    assert first.accel_lanes == ("m1_0",) and second.accel_lanes == ("m2_0",)
    # the default is in use; the summary names every ramp
    assert info.ramp_edge == "r1" and info.merge_edge == "m1"
    assert info.summary()["on_ramps"] == "r1 a_ramp"
    # the other ramp's acceleration lane is not a main lane, and no platoon lane
    assert "m2_0" in info.dead_end_lanes and "m2_0" not in info.main_lanes_downstream
    assert info.platoon_lane_index["m2"] == 1


def test_ramp_edge_picks_another_on_ramp(two_ramps):
    info = analyze_network(two_ramps, ramp_edge="a_ramp")
    assert info.ramp_route == ("a_ramp",) and info.merge_edge == "m2"
    assert info.accel_lanes == ("m2_0",)
    assert info.merge_s == pytest.approx(info.on_ramps[1].merge_s)
    assert info.merge_end_s - info.merge_s == pytest.approx(info.on_ramps[1].accel_lane_m)
    assert [r.default for r in info.on_ramps] == [True, False]  # the default stays the default
    # the first ramp's merge lane is upstream: not main road, as the acceleration lane in use
    assert "m1_0" not in info.main_lanes_downstream and "m2_1" in info.main_lanes_downstream


def test_an_episode_on_the_second_ramp(make_env, two_ramps):
    """Spawned against the second merge point with the default traffic (placement is
    measured from the merge point in use), idle runs."""
    from symco_sumo.rollout import run_episodes

    env = make_env(net_path=two_ramps, ramp_edge="a_ramp")
    df = run_episodes(env, lambda e, o: {a: 1 for a in e.agents}, 2, seed=0, progress=False)
    assert not df["crashed"].any()
    env.reset(seed=0)
    mission = env.snapshot.index("mission")
    assert env.backend.conn.vehicle.getRoadID("mission") == "a_ramp"
    assert (
        env.backend.conn.vehicle.getLaneIndex("mission") == 1
    )  # the ramp lane nearest the main road
    assert env.snapshot.s[mission] < env.network.merge_s


def test_shipped_networks_list_their_single_ramp():
    expected = {"merge_paper": "ramp", "merge_2lane": "ramp", "merge_curve": "ramp:exit-9"}
    for name in NETS:
        (ramp,) = analyze_network(NETS[name]).on_ramps
        assert ramp.edge == expected[name] and ramp.default
