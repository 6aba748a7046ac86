"""Departures that fit the road: speeds within the lane's limit and the vType's maxSpeed,
the mission vehicle placed by time where limits cap the speeds, and roads too short for
the platoon or the mission's approach played with later entries."""

from __future__ import annotations

import re

import numpy as np
import pytest

from symco_sumo.config import TrafficConfig
from symco_sumo.sim.network import analyze_network
from symco_sumo.sim.traffic import (
    departure_cap_mps,
    mission_distance_m,
    spawn,
    vtype_max_speeds,
    vtype_speed_factors,
    write_routes,
)
from tests.conftest import NETS
from tests.sim.netbuild import merge_net

SLOW_RAMP_MPS = 22.22  # 80 km/h: below the mission's nominal 25 m/s
MERGE_PAPER_ROUTES_SHA256 = "e135afc70522e2ecf41d9a90ed8fb637fd5640f426e538dccaf1a72d8d7a06ea"


@pytest.fixture(scope="module")
def slow_ramp(tmp_path_factory):
    return merge_net(tmp_path_factory.mktemp("slow"), "slow", ramp_speed_mps=SLOW_RAMP_MPS)


def _slot_vtype(traffic: TrafficConfig) -> str:
    return "AV" if traffic.platoon[traffic.mission_slot] == "A" else "HV"


def test_speeds_never_exceed_the_lane_limit_or_max_speed(slow_ramp, tmp_path):
    """Every departure at every randomness level: <= limit x speedFactor and <= maxSpeed,
    also as written (3 decimals) in the route file."""
    info = analyze_network(slow_ramp)
    vmax, factor = vtype_max_speeds(), vtype_speed_factors()
    for seed in range(40):
        for r in (1.0, 4.0):
            for mission in ("hv", "av"):
                specs = spawn(
                    info,
                    TrafficConfig(),
                    mission=mission,
                    randomness=r,
                    rng=np.random.default_rng(seed),
                )
                path = write_routes(specs, tmp_path / "e.rou.xml")
                written = [
                    float(v) for v in re.findall(r'departSpeed="([0-9.]+)"', path.read_text())
                ]
                assert len(written) == len(specs)
                for v, w in zip(sorted(specs, key=lambda v: v.depart_s), written, strict=True):
                    limit = info.lane_speed(v.edges[0], v.depart_lane) * factor[v.vtype]
                    assert v.depart_speed_mps <= min(limit, vmax[v.vtype])
                    assert w <= min(limit, vmax[v.vtype])
                mission_spec = specs[-1]
                assert (
                    mission_spec.edges[0] == "r1" and mission_spec.depart_speed_mps <= SLOW_RAMP_MPS
                )


def test_departure_cap_reads_speed_factor_and_rounds_down(slow_ramp, tmp_path):
    info = analyze_network(slow_ramp)
    assert departure_cap_mps(info, "mission_HV", "r1", 0) == 22.22  # min(22.22 x 1, 30)
    assert departure_cap_mps(info, "AV", "main_in", 0) == 35.0  # maxSpeed below the 40 m/s limit
    vtypes = tmp_path / "vt.add.xml"
    vtypes.write_text(
        '<additional><vType id="HV" maxSpeed="50" speedFactor="0.9"/>'
        '<vType id="AV" maxSpeed="50" speedFactor="norm(0.8,0.1)"/></additional>'
    )
    assert departure_cap_mps(info, "HV", "r1", 0, vtypes) == pytest.approx(
        19.998
    )  # 22.22 x 0.9, floored
    assert departure_cap_mps(info, "AV", "r1", 0, vtypes) == pytest.approx(
        17.776
    )  # the distribution's mean


def test_uncapped_placement_is_the_slot_distance_exactly():
    """merge_paper's limits (40 m/s) are above every nominal speed: the placement is
    the distance rule, to the bit (the default scenario's episodes do not change)."""
    info = analyze_network(NETS["merge_paper"])
    traffic = TrafficConfig()
    for slot_centre in (129.0, 86.0, -40.0):
        d = mission_distance_m(info, traffic, slot_centre, _slot_vtype(traffic), "mission_HV")
        assert d == info.main_start_m[info.merge_edge] - slot_centre


def test_capped_mission_is_placed_by_time(slow_ramp):
    """On an 80 km/h ramp the mission vehicle starts closer to the merge point, where at
    22.22 m/s it takes as long as its slot does at 25 m/s."""
    info = analyze_network(slow_ramp)
    traffic = TrafficConfig()
    gap = 120.0
    d = mission_distance_m(info, traffic, info.merge_s - gap, _slot_vtype(traffic), "mission_HV")
    assert d == pytest.approx(gap * SLOW_RAMP_MPS / traffic.platoon_speed_mps, rel=1e-3)
    # a main road slower than the platoon delays the slot too: the mission starts further back
    slow_main = analyze_network(
        merge_net(
            slow_ramp.parent / "both", "both", ramp_speed_mps=SLOW_RAMP_MPS, main_speed_mps=20.0
        )
    )
    d2 = mission_distance_m(
        slow_main, traffic, slow_main.merge_s - gap, _slot_vtype(traffic), "mission_HV"
    )
    assert d2 == pytest.approx(gap * (25.0 / 20.0) * SLOW_RAMP_MPS / 25.0, rel=1e-3)


def test_capped_mission_meets_its_slot_at_the_merge_point(make_env, slow_ramp):
    """In SUMO: without jitter, the mission vehicle and its slot reach the merge point
    within 0.5 s of each other (the distance rule would be 0.5 s late here)."""
    traffic = TrafficConfig(
        mission_offset_m=0.0, speed_std_mps=0.0, mission_position_std_m=0.0, spacing_std_m=0.0
    )
    env = make_env(net_path=slow_ramp, traffic=traffic)
    k, kind = traffic.mission_slot, traffic.platoon[traffic.mission_slot]
    slot_id = f"{'av' if kind == 'A' else 'hv'}_{traffic.platoon[:k].count(kind)}"
    env.reset(seed=0)
    crossed = {}
    while len(crossed) < 2 and env.backend.time_s() < 15:
        env.backend.advance(1)
        snap = env.backend.snapshot()
        for vid in ("mission", slot_id):
            if vid not in crossed and snap.s[snap.index(vid)] >= env.network.merge_s:
                crossed[vid] = snap.time_s
    assert abs(crossed["mission"] - crossed[slot_id]) <= 0.5, crossed


def test_the_original_failure_now_runs(make_env, slow_ramp):
    """An 80 km/h ramp used to stop SUMO at t = 0 ('Departure speed for vehicle
    'mission' is too high for the departure edge'); now an idle episode runs through."""
    from symco_sumo.rollout import run_episodes

    env = make_env(net_path=slow_ramp)
    df = run_episodes(env, lambda e, o: {a: 1 for a in e.agents}, 2, seed=0, progress=False)
    assert not df["crashed"].any()


def _meeting(env, slot_id: str, limit_s: float = 40.0) -> dict:
    """Simulation time at which the mission vehicle and ``slot_id`` reach the merge point
    (the start of the merge edge), read lane by lane from SUMO."""
    merge = env.network.merge_edge
    crossed: dict = {}
    while len(crossed) < 2 and env.backend.time_s() < limit_s:
        for vid in ("mission", slot_id):
            if vid in crossed or vid not in env.backend.conn.vehicle.getIDList():
                continue
            if env.backend.conn.vehicle.getRoadID(vid) == merge:
                crossed[vid] = env.backend.time_s()
        env.backend.advance(1)
    return crossed


STILL = dict(speed_std_mps=0.0, mission_position_std_m=0.0, spacing_std_m=0.0)


@pytest.mark.parametrize(
    "shape",
    [
        dict(upstream_m=100.0),  # the platoon's tail and av_1 enter the main road later
        dict(ramp_len_m=40.0),  # the mission vehicle enters the ramp later
        dict(upstream_m=60.0, ramp_len_m=30.0, merge_len_m=60.0),
    ],
    ids=["short_main", "short_ramp", "both_short"],
)
def test_short_roads_are_played_with_later_entries(make_env, tmp_path, shape):
    """Roads too short to hold the platoon or the mission's approach at t = 0 are
    accepted: the vehicles placed before a road's start enter there when they would
    have reached it, every agent is on the road at reset, and the mission vehicle meets
    its slot at the merge point within 1 s."""
    net = merge_net(tmp_path, "short", **shape)
    traffic = TrafficConfig(mission_offset_m=0.0, **STILL)
    specs = spawn(
        analyze_network(net), traffic, mission="hv", randomness=0.0, rng=np.random.default_rng(0)
    )
    late = [v for v in specs if v.depart_s > 0]
    assert late, "this road should be too short for someone at t = 0"
    assert all(v.depart_pos_m <= 5.0 for v in late)  # at the start of their road
    env = make_env(net_path=net, traffic=traffic)
    obs, _ = env.reset(seed=0)
    assert set(obs) == set(env.possible_agents)
    k, kind = traffic.mission_slot, traffic.platoon[traffic.mission_slot]
    slot_id = f"{'av' if kind == 'A' else 'hv'}_{traffic.platoon[:k].count(kind)}"
    crossed = _meeting(env, slot_id)
    assert set(crossed) == {"mission", slot_id}, crossed
    assert abs(crossed["mission"] - crossed[slot_id]) <= 1.0, crossed


def test_merge_paper_episodes_are_unchanged(tmp_path):
    """Placement measured from the merge point leaves the default scenario's route files
    byte for byte as they were (sha256 over 50 seeds x 3 levels x 2 missions, taken
    before the change)."""
    import hashlib

    info = analyze_network(NETS["merge_paper"])
    h = hashlib.sha256()
    for mission in ("hv", "av"):
        for r in (1.0, 2.0, 4.0):
            for seed in range(50):
                specs = spawn(
                    info,
                    TrafficConfig(),
                    mission=mission,
                    randomness=r,
                    rng=np.random.default_rng(seed),
                )
                h.update(write_routes(specs, tmp_path / "e.rou.xml").read_bytes())
    assert h.hexdigest() == MERGE_PAPER_ROUTES_SHA256
