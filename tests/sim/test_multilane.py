"""Multi-lane on-ramps and highways.

A two-lane ramp onto a one-lane highway used to be taken for the main road (the widest
incoming edge): the platoon was spawned on the ramp, its "through lane" on the merge edge
was the acceleration lane, and the idle AVs (no lane changes of their own) drove into its
dead end — every idle episode crashed at about 8 s. The main road is now the road whose
lanes do not run out."""

from __future__ import annotations

import pytest

from symco_sumo.rollout import run_episodes
from symco_sumo.sim.network import analyze_network
from tests.sim.netbuild import merge_net

IDLE = 1

CASES = {  # name: (main lanes, ramp lanes, acceleration lanes)
    "ramp2_accel2": (1, 2, 2),  # both ramp lanes run on as acceleration lanes
    "ramp2_accel1": (1, 2, 1),  # the two ramp lanes join into one acceleration lane
    "main2_ramp2": (2, 2, 2),  # as wide as the highway: the width rule could not tell them apart
}


@pytest.fixture(scope="module")
def nets(tmp_path_factory):
    root = tmp_path_factory.mktemp("multilane")
    return {
        name: merge_net(root, name, main_lanes=m, ramp_lanes=r, accel_lanes=a)
        for name, (m, r, a) in CASES.items()
    }


@pytest.mark.parametrize("name", list(CASES))
def test_the_main_road_is_the_road_that_goes_on(nets, name):
    main, ramp, accel = CASES[name]
    info = analyze_network(nets[name])
    assert info.main_route == ("main_in", "m1", "out")
    assert info.ramp_route == ("r1",) and info.merge_edge == "m1"
    assert info.accel_lanes == tuple(f"m1_{i}" for i in range(accel))
    assert info.main_lane_count == main
    assert info.platoon_lane_index["m1"] == accel  # the platoon drives on the first main lane
    assert info.ramp_lane_index == {
        "r1": ramp - 1
    }  # the mission on the ramp lane nearest the main road
    assert info.merge_end_s - info.merge_s == pytest.approx(110.0, abs=3.0)
    # only main lanes count as merged: no acceleration lane, no ramp lane
    assert not set(info.accel_lanes) & info.main_lanes_downstream
    assert {f"m1_{accel + i}" for i in range(main)} | {
        f"out_{i}" for i in range(main)
    } <= info.main_lanes_downstream


@pytest.mark.parametrize("name", list(CASES))
def test_idle_episodes_do_not_crash_and_the_mission_must_reach_a_main_lane(make_env, nets, name):
    env = make_env(net_path=nets[name])
    idle = run_episodes(env, lambda e, o: {a: IDLE for a in e.agents}, 3, seed=0, progress=False)
    assert not idle["crashed"].any()
    assert idle["episode_length_s"].min() > 10.0  # the 8 s crash is gone
    assert idle[
        "merge_failed"
    ].all()  # idle AVs keep the gap closed: no merge from the acceleration lane


def test_merged_only_on_a_main_lane(make_env, nets):
    """Cooperative AVs let the mission in; it counts as merged exactly when SUMO has it
    on a main lane (not while it changes across the two acceleration lanes)."""
    from symco_sumo.policies import CooperativePolicy
    from symco_sumo.rollout import scripted

    env = make_env(net_path=nets["ramp2_accel2"])
    policy = scripted(CooperativePolicy())
    env.reset(seed=1)
    lanes_seen = set()
    while env.agents:
        env.step(policy(env, None))
        lane = (
            env.backend.conn.vehicle.getLaneID("mission") if "mission" in env.snapshot.ids else None
        )
        lanes_seen.add(lane)
        assert env.snapshot.mission_merged == (lane in env.network.main_lanes_downstream)
    assert env.last_metrics["merged"]
    assert "m1_1" in lanes_seen  # it departed on ramp lane 1 and entered acceleration lane 1
