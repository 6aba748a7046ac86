"""Overrides that contradict the network are refused with one line naming the edge and
what was expected."""

from __future__ import annotations

import pytest

from symco_sumo.errors import ScenarioError
from symco_sumo.sim.network import MIN_MERGE_LANE_M, analyze_network
from tests.sim.netbuild import merge_net


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    return merge_net(tmp_path_factory.mktemp("ovr"), "ovr", second_ramp={"id": "r2"})


def _refused(net, match, **overrides) -> str:
    with pytest.raises(ScenarioError, match=match) as exc:
        analyze_network(net, **overrides)
    message = str(exc.value)
    assert "\n" not in message and message.startswith(str(net))
    return message


@pytest.mark.parametrize("edge", ["main_in", "m1", "out"])
def test_ramp_edge_on_the_main_road(net, edge):
    msg = _refused(net, f"ramp edge '{edge}' is an edge of the main road", ramp_edge=edge)
    assert "expected an on-ramp (r1, r2)" in msg


def test_ramp_edge_on_the_given_main_route(net):
    _refused(
        net,
        "ramp edge 'm1' is an edge of the main road",
        ramp_edge="m1",
        main_route=["main_in", "m1", "mid"],
    )


def test_ramp_edge_that_does_not_exist_or_leads_elsewhere(net):
    _refused(net, "ramp edge 'nope' does not exist in the network", ramp_edge="nope")
    _refused(
        net,
        "ramp edge 'r2' does not lead onto the main road \\(main_in m1 mid\\)",
        ramp_edge="r2",
        main_route=["main_in", "m1", "mid"],
    )


def test_main_route_not_connected(net):
    _refused(
        net,
        "main-route edges 'm1' -> 'm2' are not connected \\(expected an edge that 'm1' leads to: mid\\)",
        main_route=["main_in", "m1", "m2", "out"],
    )
    _refused(net, "main-route edge 'x' does not exist", main_route=["main_in", "x"])


def test_main_route_through_a_ramp(net):
    """The ramp given as the main road: its lanes run out on the merge edge."""
    _refused(
        net,
        "no lane of main-route edge 'm1' entered from 'r1' goes on to 'mid'",
        main_route=["r1", "m1", "mid"],
    )


def test_main_route_starting_at_the_merge(net):
    _refused(
        net,
        "the main route starts at the merge edge 'm1'",
        main_route=["m1", "mid", "m2", "out"],
        ramp_edge="r1",
    )


def test_ramp_edge_further_up_its_chain(tmp_path):
    """A ramp of two edges: naming the upstream one is fine, the ramp route keeps both."""
    from tests.sim.netbuild import netconvert

    nodes = [
        '<node id="a" x="0" y="2"/>',
        '<node id="m" x="300" y="2"/>',
        '<node id="e" x="400" y="2"/>',
        '<node id="z" x="800" y="2"/>',
        '<node id="r0" x="60" y="-30"/>',
        '<node id="r1" x="200" y="-20"/>',
    ]
    edges = [
        '<edge id="in" from="a" to="m" numLanes="1" width="4" spreadType="right"/>',
        '<edge id="acc" from="m" to="e" numLanes="2" width="4" spreadType="right"/>',
        '<edge id="out" from="e" to="z" numLanes="1" width="4" spreadType="right"/>',
        '<edge id="ra" from="r0" to="r1" numLanes="1" width="4"/>',
        '<edge id="rb" from="r1" to="m" numLanes="1" width="4"/>',
    ]
    cons = [
        '<connection from="in" to="acc" fromLane="0" toLane="1"/>',
        '<connection from="acc" to="out" fromLane="1" toLane="0"/>',
        '<connection from="rb" to="acc" fromLane="0" toLane="0"/>',
    ]
    chain = netconvert(tmp_path, "chain", nodes, edges, cons)
    info = analyze_network(chain, ramp_edge="ra")
    assert info.ramp_route == ("ra", "rb") and info.ramp_edge == "rb" and info.merge_edge == "acc"
    assert analyze_network(chain).ramp_route == ("ra", "rb")


@pytest.mark.parametrize("merge_len_m,drivable_m", [(10.5, 5.0), (5.0, 0.2)])
def test_merge_lane_shorter_than_a_car_is_refused(tmp_path, merge_len_m, drivable_m):
    """A 5 m merge lane (and netconvert's 0.2 m stub of a 5 m edge) is refused, not
    warned about: the mission vehicle could not enter it."""
    short = merge_net(tmp_path, "short", merge_len_m=merge_len_m)
    msg = _refused(
        short,
        "the acceleration lane of ramp 'r1' \\(m1_0\\) is ([0-9.]+) m long; expected at least 7 m",
    )
    assert f"is {drivable_m:.1f} m long" in msg
    assert MIN_MERGE_LANE_M == 7.0
    # one car plus its gap is enough
    ok = analyze_network(merge_net(tmp_path / "ok", "ok", merge_len_m=12.5))
    assert ok.merge_end_s - ok.merge_s == pytest.approx(7.0, abs=0.05)
