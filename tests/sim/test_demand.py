"""Demand mode (TrafficConfig.demand = "flow"): traffic on every main lane and on the
ramp, an AV share, driver types from a vTypeDistribution, and a fixed set of agents."""

from __future__ import annotations

import numpy as np
import pytest

from symco_sumo.config import TrafficConfig
from symco_sumo.errors import ConfigError
from symco_sumo.sim.network import analyze_network
from symco_sumo.sim.traffic import driver_types, spawn
from tests.conftest import NETS, run_symco

FLOW = TrafficConfig(demand="flow", flow_veh_h_lane=1500.0, av_share=0.3)


@pytest.fixture(scope="module")
def two_lanes():
    return analyze_network(NETS["merge_2lane"])


def test_every_main_lane_carries_traffic_and_the_agents_are_fixed(two_lanes):
    info = two_lanes
    ramp_hvs = 0
    for seed in range(20):
        specs = spawn(info, FLOW, mission="hv", randomness=1.0, rng=np.random.default_rng(seed))
        names = [v.vid for v in specs]
        assert len(names) == len(set(names))
        agents = [v for v in specs if v.vid.startswith("av_")]
        # the platoon's n_avs agents, front to back, on the platoon's lane
        assert sorted(v.vid for v in agents) == [f"av_{k}" for k in range(FLOW.n_avs)]
        assert all(v.vtype == "AV" for v in agents)
        assert all(v.depart_lane == info.platoon_lane_index[v.edges[0]] for v in agents)
        at_zero = [v for v in specs if v.depart_s == 0 and v.vid != "mission"]
        upstream = {v.depart_lane for v in at_zero if v.edges[0] == "main_in"}
        assert upstream == {0, 1}  # both main lanes
        ramp_hvs += sum(v.vid.startswith("ramp_hv_") for v in specs)
    assert ramp_hvs > 0  # HVs follow the mission vehicle up the ramp (300 veh/h)


def test_av_share_and_driver_types_follow_the_config(two_lanes):
    members, probs = driver_types()
    assert members == ("HV_calm", "HV_normal", "HV_assertive") and sum(probs) == pytest.approx(1)
    avs = total = 0
    types = set()
    for seed in range(40):
        specs = spawn(
            two_lanes, FLOW, mission="hv", randomness=1.0, rng=np.random.default_rng(seed)
        )
        traffic = [v for v in specs if not v.vid.startswith(("av_", "mission", "ramp_hv_"))]
        avs += sum(v.vtype == "AV" for v in traffic)
        total += len(traffic)
        types |= {v.vtype for v in traffic}
    assert types == {"AV", *members}
    assert 0.2 < avs / total < 0.4  # av_share 0.3 (the agents aside)


def test_an_episode_runs_with_the_agents_in_control(make_env):
    env = make_env(scenario="merge_2lane", traffic=FLOW, episode_s=8.0)
    obs, _ = env.reset(seed=3)
    assert sorted(obs) == sorted(env.possible_agents) == [f"av_{k}" for k in range(4)]
    controlled = set(env.backend.controller.states)
    assert controlled == set(env.possible_agents)  # background AVs drive as SUMO drives them
    while env.agents:
        env.step({a: 1 for a in env.agents})
    assert env.last_metrics is not None


@pytest.mark.parametrize(
    "field, value, needle",
    [
        ("demand", "rush", "TrafficConfig.demand: expected one of platoon, flow"),
        ("flow_veh_h_lane", 5000.0, "expected at most 2400 veh/h per lane"),
        ("av_share", 1.5, "TrafficConfig.av_share: expected a share in [0, 1]"),
        ("ramp_flow_veh_h", -1.0, "TrafficConfig.ramp_flow_veh_h"),
    ],
)
def test_bad_demand_values_are_refused(field, value, needle):
    with pytest.raises(ConfigError, match=needle.replace("[", r"\[").replace("]", r"\]")):
        TrafficConfig(**{field: value})


def test_the_cli_takes_the_demand_options(tmp_path):
    r = run_symco(
        "simulate", "--scenario", "merge_2lane", "--demand", "flow", "--flow", "900",
        "--av-share", "0.5", "--episodes", 1, "--episode-seconds", 6, "--out", tmp_path, "--quiet",
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    r = run_symco("simulate", "--av-share", "2", "--out", tmp_path / "x")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "--av-share" in r.stderr and not (tmp_path / "x").exists()


def test_every_agent_is_on_the_road_when_a_thin_stream_leaves_too_few_vehicles(two_lanes):
    # 600 veh/h on merge_2lane's 230 m approach: about one vehicle per 150 m on the lane; the
    # missing agents join at their platoon places, the minimum spacing kept, none enters later
    from symco_sumo.sim.traffic import _MIN_SPACING_M, meeting_point_m

    thin = TrafficConfig(demand="flow", flow_veh_h_lane=600.0, av_share=0.0)
    info = two_lanes
    for seed in range(30):
        specs = spawn(info, thin, mission="hv", randomness=1.0, rng=np.random.default_rng(seed))
        agents = [v for v in specs if v.vid.startswith("av_")]
        assert len(agents) == thin.n_avs and all(v.depart_s == 0 for v in agents)
        lane = [
            info.main_start_m[v.edges[0]] + v.depart_pos_m
            for v in specs
            if v.depart_s == 0
            and v.vid != "mission"
            and v.depart_lane == info.platoon_lane_index.get(v.edges[0])
        ]
        lane.sort()
        assert all(b - a >= _MIN_SPACING_M - 1e-6 for a, b in zip(lane, lane[1:], strict=False))
        fronts = [info.main_start_m[v.edges[0]] + v.depart_pos_m for v in agents]
        assert max(abs(f - meeting_point_m(info, thin)) for f in fronts) < 250.0
