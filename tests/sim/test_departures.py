"""Departures that fit the road: speeds within the lane's limit and the vType's maxSpeed,
the mission vehicle placed by time where limits cap the speeds, and networks too short
for the platoon or the mission's approach refused with the missing length."""

from __future__ import annotations

import re

import numpy as np
import pytest

from symco_sumo.config import TrafficConfig
from symco_sumo.errors import ScenarioError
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
# the placement these tests compute by hand (slot centre 215 - 4 x 21.5 = 129 m)
PLACED = dict(head_position_m=215.0, mission_slot=4, spacing_m=21.5, mission_offset_m=5.0)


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
        assert d == info.merge_s - slot_centre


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


def _missing(message: str) -> float:
    return float(
        re.search(
            r"([0-9.]+) m of (?:main road|ramp|road before the merge point) missing", message
        )[1]
    )


def test_network_too_short_for_the_platoon_head(tmp_path):
    info = analyze_network(
        merge_net(tmp_path, "short", upstream_m=100.0, merge_len_m=50.0, after_m=40.0)
    )
    length = info.route_length(info.main_route)
    with pytest.raises(
        ScenarioError, match="the main road .* is .* m long; the platoon's head"
    ) as exc:
        spawn(
            info,
            TrafficConfig(**PLACED),
            mission="hv",
            randomness=1.0,
            rng=np.random.default_rng(0),
        )
    assert _missing(str(exc.value)) == pytest.approx(215.0 + 2.5 - length, abs=0.05)


def test_slot_past_the_merge_point(tmp_path):
    info = analyze_network(merge_net(tmp_path, "early", upstream_m=100.0))
    traffic = TrafficConfig(**PLACED)  # slot centre 129 m > merge point at ~100 m
    with pytest.raises(
        ScenarioError, match=r"platoon slot \d+ .* past the merge point: more than ([0-9.]+) m"
    ):
        spawn(info, traffic, mission="hv", randomness=0.0, rng=np.random.default_rng(0))


def test_ramp_too_short_for_the_mission_approach(tmp_path):
    info = analyze_network(merge_net(tmp_path, "stub", ramp_len_m=60.0))
    traffic = TrafficConfig(**PLACED)
    slot_centre = traffic.head_position_m - traffic.mission_slot * traffic.spacing_m
    need = info.merge_s - slot_centre - traffic.mission_offset_m + 2.5
    with pytest.raises(ScenarioError, match=r"the ramp \(r1\) is .* m long; .* must start") as exc:
        spawn(info, traffic, mission="hv", randomness=0.0, rng=np.random.default_rng(0))
    assert _missing(str(exc.value)) == pytest.approx(
        need - info.route_length(info.ramp_route), abs=0.05
    )
