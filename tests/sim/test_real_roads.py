"""Roads as users bring them: the published networks of networks/real/ (each played or
refused with its one-line reason), left-side ramps, custom lengths, feeders, yield and
zipper junctions, and `symco import`."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from symco_sumo.config import TrafficConfig
from symco_sumo.errors import ScenarioError
from symco_sumo.sim.network import ACCEL, FEEDER, ZIPPER, analyze_network
from symco_sumo.sim.traffic import spawn
from tests.sim.netbuild import merge_net

REAL = Path(__file__).parents[2] / "networks" / "real"
SOURCES = json.loads((REAL / "sources.json").read_text())
# how each published network comes: played, or refused with this reason
REFUSED = {
    "au_fremantle_stirling_hwy": "are lane feeders",
    "uk_leeds_inner_ring": "below the 21.9 m/s from which netconvert --ramps.guess adds",
    "us_i24_nashville": "rebuild it with acceleration lanes: `symco import us_i24_nashville.net.xml",
}


def _net(name: str) -> Path:
    return REAL / name / f"{name}.net.xml"


def test_the_set_records_its_sources():
    """Every network has its source repository, commit, path and licence; the set has
    OSM imports from at least three countries, both traffic sides."""
    names = {p.name for p in REAL.iterdir() if p.is_dir()}
    assert {s["name"] for s in SOURCES} == names and len(names) >= 6
    for s in SOURCES:
        assert len(s["commit"]) == 40 and s["repo"].count("/") == 1 and s["licence"], s
        head = _net(s["name"]).read_text(encoding="utf-8", errors="replace")[:4000]
        assert 'value="/' not in head, s["name"]  # no machine's absolute path in the header
    assert len({s["country"] for s in SOURCES}) >= 3
    assert {s["lefthand"] for s in SOURCES} == {True, False}


@pytest.mark.parametrize("name", sorted(s["name"] for s in SOURCES))
def test_each_published_network_plays_or_is_refused_fairly(make_env, name):
    """Played: a short idle episode runs and every draw at high randomness places its
    vehicles (acceptance does not depend on the episode's draw). Refused: one line."""
    if name in REFUSED:
        with pytest.raises(ScenarioError, match=REFUSED[name]) as exc:
            analyze_network(_net(name))
        assert "\n" not in str(exc.value)
        return
    info = analyze_network(_net(name))
    for seed in range(100):
        spawn(info, TrafficConfig(), mission="hv", randomness=4.0, rng=np.random.default_rng(seed))
    env = make_env(net_path=_net(name), episode_s=6.0)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 1 for a in env.agents})
    assert env.last_metrics is not None


def test_a_left_side_ramp_puts_the_platoon_on_the_lane_it_joins(make_env, tmp_path):
    """The ramp joins at the highest lane index: the platoon drives on the leftmost main
    lane, the mission vehicle merges with a change to the right (the AV mission's
    scripted merge too), and the formation merges."""
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import run_episodes, scripted

    net = merge_net(tmp_path, "left", main_lanes=2, side="left")
    info = analyze_network(net)
    assert info.ramp_side == "left" and info.platoon_lane_index["main_in"] == 1
    env = make_env(net_path=net, mission="av")
    env.reset(seed=0)
    assert env.snapshot.ramp_left
    df = run_episodes(env, scripted(make_policy("cooperative", seed=0)), 3, 0, progress=False)
    assert df["merged"].all() and not df["crashed"].any()


def test_custom_lengths_are_what_placement_measures(tmp_path):
    """A main road drawn 218.5 m long with length="300": SUMO drives 300 m, and so does
    the placement (the head's distance to the merge point is in lane lengths), so the
    mission vehicle still meets its slot at the merge point (SUMO's FCD, within 1 s)."""
    from symco_sumo.environment import make_config
    from symco_sumo.scenario_report import placement_check

    net = merge_net(tmp_path, "long", main_in_length_m=300.0)
    info = analyze_network(net)
    assert info.main_start_m["m1"] == pytest.approx(300.0 + 3.0, abs=0.1)  # + the junction
    assert info.merge_s == pytest.approx(221.5, abs=0.1)  # the drawn frame is unchanged
    specs = spawn(info, TrafficConfig(), mission="hv", randomness=0.0, rng=np.random.default_rng(0))
    head = specs[0]
    assert head.edges[0] == "main_in"
    gap = info.main_start_m["m1"] - (head.depart_pos_m - 2.5)
    assert gap == pytest.approx(TrafficConfig().head_to_merge_m, abs=0.01)
    check = placement_check(make_config(net_path=str(net)))
    assert check["meeting_gap_s"] is not None and abs(check["meeting_gap_s"]) <= 1.0, check


@pytest.mark.parametrize("name", ["merge_paper", "merge_2lane", "merge_curve"])
def test_the_mission_meets_its_slot_on_the_shipped_roads(name):
    from symco_sumo.environment import make_config
    from symco_sumo.scenario_report import placement_check

    check = placement_check(make_config(scenario=name))
    assert abs(check["meeting_gap_s"]) <= 1.0, check


def test_a_lane_feeder_is_never_the_ramp(tmp_path):
    """A 46 m stub that starts at the fringe beside the main road's start is listed as a
    feeder; the default is the real on-ramp downstream."""
    info = analyze_network(merge_net(tmp_path, "feed", feeder_m=46.0))
    kinds = {r.edge: r.kind for r in info.on_ramps}
    assert kinds == {"f0": FEEDER, "r1": ACCEL} and info.ramp_edge == "r1"


def test_yield_and_zipper_junctions(make_env, tmp_path):
    """A ramp that meets main lane 0 at a priority junction is refused with the fix; at a
    zipper junction it is played."""
    yield_net = merge_net(tmp_path / "y", "y", accel_lanes=0)
    with pytest.raises(ScenarioError, match=r"symco import y.net.xml --out DIR"):
        analyze_network(yield_net)
    zipper = merge_net(tmp_path / "z", "z", accel_lanes=0, merge_node="zipper")
    assert analyze_network(zipper).ramp_kind == ZIPPER
    env = make_env(net_path=zipper, episode_s=6.0)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 1 for a in env.agents})


def _symco(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "symco_sumo", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
    )


def test_import_fixes_the_refused_network_and_the_advice_is_right(make_env, tmp_path):
    """The refusal's advice works: `symco import` of the yield-only US import gives a
    scenario folder whose ramp has an acceleration lane, and it plays."""
    out = tmp_path / "i24"
    r = _symco("import", _net("us_i24_nashville"), "--out", out)
    assert r.returncode == 0, r.stderr
    assert (out / "us_i24_nashville.net.xml").is_file() and (out / "scenario.toml").is_file()
    assert sorted(p.name for p in out.iterdir()) == ["scenario.toml", "us_i24_nashville.net.xml"]
    assert not list(tmp_path.glob(".i24.import-*"))  # no scratch left
    env = make_env(net_path=out / "scenario.toml", episode_s=6.0)
    assert env.network.ramp_kind == ACCEL and env.network.frame.length < 3000
    env.reset(seed=0)


def test_import_picks_the_kth_ramp(tmp_path):
    r = _symco("import", _net("es_alicante_murcia_a7"), "--ramp", 3, "--out", tmp_path / "a3")
    assert r.returncode == 0, r.stderr
    third = analyze_network(_net("es_alicante_murcia_a7")).on_ramps[2].edge
    assert f'ramp_edge = "{third}"' in (tmp_path / "a3" / "scenario.toml").read_text()


@pytest.mark.parametrize(
    "args, needle",
    [
        (["missing.osm"], "missing.osm: file not found"),
        (["BAK"], "expected an OpenStreetMap extract"),
        (["NET", "--ramp", "99"], "on-ramp(s) on its main road"),
        (["NET", "--ramp-edge", "nope"], "ramp edge 'nope' does not exist"),
        (["NET", "--upstream", "0"], "expected a positive number"),
    ],
)
def test_import_bad_input_is_one_line_and_writes_nothing(tmp_path, args, needle):
    bak = tmp_path / "road.net.bak"
    bak.write_text("x")
    paths = {"NET": str(_net("us_i210_pasadena")), "BAK": str(bak)}
    out = tmp_path / "out"
    r = _symco("import", *[paths.get(a, a) for a in args], "--out", out, cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and needle in r.stderr, r.stderr
    assert not out.exists() and not list(tmp_path.glob(".out.import-*"))


def test_an_osm_extract_without_a_motorway_is_refused(tmp_path):
    osm = tmp_path / "town.osm"
    osm.write_text(
        '<?xml version="1.0"?><osm version="0.6">'
        '<node id="1" lat="52.0" lon="13.0"/><node id="2" lat="52.001" lon="13.0"/>'
        '<way id="10"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way></osm>'
    )
    r = _symco("import", osm, "--out", tmp_path / "t")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "town.osm" in r.stderr and not (tmp_path / "t").exists()


def _osm(path: Path) -> Path:
    """A hand-written OSM extract: a 2-lane motorway (120 km/h) running east for 1.2 km,
    and a motorway_link that joins it from the south-west 500 m along (no acceleration
    lane drawn: netconvert's --ramps.guess adds it)."""
    lat0, lon0, m = 52.0, 13.0, 1.0 / 111_320.0  # degrees per metre (lat; lon at cos 52 deg)
    lon_m = m / 0.6157

    def node(i, x, y):
        return f'<node id="{i}" lat="{lat0 + y * m:.7f}" lon="{lon0 + x * lon_m:.7f}"/>'

    nodes = [node(1, 0, 0), node(2, 500, 0), node(3, 1200, 0), node(4, 100, -60), node(5, 350, -20)]
    ways = [
        '<way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="motorway"/>'
        '<tag k="oneway" v="yes"/><tag k="lanes" v="2"/><tag k="maxspeed" v="120"/></way>',
        '<way id="11"><nd ref="4"/><nd ref="5"/><nd ref="2"/><tag k="highway" v="motorway_link"/>'
        '<tag k="oneway" v="yes"/><tag k="lanes" v="1"/><tag k="maxspeed" v="80"/></way>',
    ]
    path.write_text('<?xml version="1.0"?><osm version="0.6">' + "".join(nodes + ways) + "</osm>")
    return path


def test_an_osm_motorway_is_imported_and_plays(make_env, tmp_path):
    out = tmp_path / "osm_road"
    r = _symco("import", _osm(tmp_path / "road.osm"), "--out", out)
    assert r.returncode == 0, r.stderr
    info = analyze_network(out / "road.net.xml", ramp_edge=None)
    assert info.ramp_kind == ACCEL and info.merge_lane_length_m > 50  # guessed by netconvert
    toml = (out / "scenario.toml").read_text()
    assert "--ramps.guess" in toml and str(tmp_path) not in toml  # no machine path
    env = make_env(net_path=out / "scenario.toml", episode_s=6.0)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 1 for a in env.agents})


def test_inspect_says_why_nothing_merges():
    """An episode that ends right after the mission vehicle reaches the merge point: no
    probe merges, and the report says who reached the merge point and when it ended."""
    from symco_sumo.environment import make_config
    from symco_sumo.scenario_report import report_markdown, scenario_report

    report = scenario_report(make_config(episode_s=4.0), episodes=1, progress=False)
    md = report_markdown(report)
    assert "Nothing merges: the mission vehicle reached the merge point at" in md
    assert "the episode ended at 4.1 s (the time limit)" in md
