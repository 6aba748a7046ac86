"""Every shipped scenario (networks/*), the third one (merge_curve) included: sources in
sync with scripts/build_networks.py, detection without overrides, idle episodes that run
through, and merge_curve's own shape."""

from __future__ import annotations

import pytest

from symco_sumo.scenarios import NETWORKS_DIR, resolve, shipped_scenarios
from symco_sumo.sim.network import analyze_network
from tests.scripts.run_script import load_script

SHIPPED = shipped_scenarios()


def _build_script():
    return load_script("build_networks.py")


def test_three_networks_are_shipped():
    assert {"merge_paper", "merge_2lane", "merge_curve"} <= set(SHIPPED)
    assert set(_build_script().NAMES) == set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_plain_xml_sources_match_the_build_script(tmp_path, name):
    """networks/<name>/*.{nod,edg,con}.xml are what scripts/build_networks.py writes."""
    for path in _build_script().write_sources(name, tmp_path):
        assert path.read_text() == (NETWORKS_DIR / name / path.name).read_text(), path.name


@pytest.mark.parametrize("name", SHIPPED)
def test_detection_agrees_with_the_scenario_card(name):
    src = resolve(name)
    found = analyze_network(src.net_path)
    card = analyze_network(src.net_path, main_route=src.main_route, ramp_edge=src.ramp_edge)
    assert found.main_route == card.main_route and found.ramp_route == card.ramp_route
    assert found.accel_lanes == card.accel_lanes and found.merge_s == card.merge_s
    assert src.description


@pytest.mark.parametrize("name", SHIPPED)
def test_idle_episodes_run_through(make_env, name):
    from symco_sumo.rollout import run_episodes

    env = make_env(scenario=name)
    df = run_episodes(env, lambda e, o: {a: 1 for a in e.agents}, 3, seed=0, progress=False)
    assert not df["crashed"].any()
    assert df["episode_length_s"].min() > 10.0


def test_merge_curve_is_found_as_built():
    src = resolve("merge_curve")
    assert src.main_route is None and src.ramp_edge is None  # no overrides: detection does it
    info = analyze_network(src.net_path)
    assert info.main_route == ("A12_north.2", "A12_north.3", "-4711#0", "-4711#1", "-4711#2")
    assert info.ramp_route == ("ramp:exit-9",)
    assert info.main_lane_count == 2
    # the acceleration lane spans two edges and ends: ~200 m
    assert info.accel_lanes == ("-4711#0_0", "-4711#1_0")
    assert info.merge_end_s - info.merge_s == pytest.approx(200.0, abs=5.0)
    assert info.merge_s == pytest.approx(300.0, abs=5.0)
    (ramp,) = info.on_ramps
    assert ramp.speed_limit_mps == pytest.approx(22.22) and ramp.lanes == 1
    assert info.lane_speed("-4711#0", 1) == pytest.approx(36.11)
    # a curved road: the reference line turns (S-curve: left, then right)
    angles = info.frame._angle
    assert angles.max() - angles.min() > 0.4


def test_merge_curve_is_competitive(make_env):
    from symco_sumo.policies import CooperativePolicy
    from symco_sumo.rollout import run_episodes, scripted

    env = make_env(scenario="merge_curve")
    idle = run_episodes(env, lambda e, o: {a: 1 for a in e.agents}, 3, seed=0, progress=False)
    coop = run_episodes(env, scripted(CooperativePolicy()), 3, seed=0, progress=False)
    assert idle["merge_failed"].all()  # competitive: idle AVs keep it out, the formation lets it in
    assert coop["merged"].all() and not coop["crashed"].any()
