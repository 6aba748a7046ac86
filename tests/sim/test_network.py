"""Network analysis on the shipped nets and on hand-broken files."""

import numpy as np
import pytest

from symco_sumo.errors import ScenarioError
from symco_sumo.sim.network import FrenetFrame, analyze_network
from tests.conftest import NETS


@pytest.mark.parametrize(
    "name,lanes,merge_lane", [("merge_paper", 1, 110.0), ("merge_2lane", 2, 80.0)]
)
def test_shipped_networks_are_found_automatically(name, lanes, merge_lane):
    info = analyze_network(NETS[name])
    assert info.main_route == ("main_in", "main_merge", "main_out")
    assert info.ramp_route == ("ramp",)
    assert info.merge_edge == "main_merge"
    assert info.accel_lanes == ("main_merge_0",)
    assert info.main_lane_count == lanes
    assert info.merge_end_s - info.merge_s == pytest.approx(merge_lane, abs=0.5)
    # the acceleration lane is not a main lane; the through lanes downstream are
    assert "main_merge_0" not in info.main_lanes_downstream
    assert (
        "main_merge_1" in info.main_lanes_downstream and "main_out_0" in info.main_lanes_downstream
    )
    assert "main_in_0" not in info.main_lanes_downstream


def test_paper_geometry_lengths():
    info = analyze_network(NETS["merge_paper"])
    assert info.merge_s == pytest.approx(221.5, abs=2)  # 100 + 120 m before the merge
    assert info.frame.length == pytest.approx(220 + 110 + 1100, abs=10)
    ramp = sum(info.lane_length_m[e] for e in info.ramp_route)
    assert 215 < ramp < 225  # 100 m straight + ~120 m curve


def test_ramp_lies_right_of_the_main_road_and_converges():
    info = analyze_network(NETS["merge_paper"])
    ramp = next(st for st in info.road.lanes if st.lane_id == "ramp_0")
    assert not ramp.is_main
    assert ramp.d[0] == pytest.approx(-10.5, abs=0.1)  # 100 m straight at y = -10.5
    assert ramp.d[-1] == pytest.approx(-4.0, abs=0.1)  # joins the acceleration lane
    assert np.all(np.diff(ramp.d) >= -1e-9)  # approaches monotonically


def test_frenet_projection_of_known_points():
    frame = FrenetFrame(np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 100.0]]))
    s, d, ang = frame.project([50, 90, 110, -10], [2, -3, 50, 0])
    np.testing.assert_allclose(s, [50, 90, 150, -10])
    np.testing.assert_allclose(d, [2, -3, -10, 0])
    np.testing.assert_allclose(ang, [0, 0, np.pi / 2, 0])


def test_overrides_by_edge_id():
    info = analyze_network(
        NETS["merge_2lane"], main_route=["main_in", "main_merge", "main_out"], ramp_edge="ramp"
    )
    assert info.merge_edge == "main_merge"
    with pytest.raises(ScenarioError, match="ramp edge 'nope' does not exist"):
        analyze_network(NETS["merge_2lane"], ramp_edge="nope")
    with pytest.raises(ScenarioError, match="not connected"):
        analyze_network(NETS["merge_2lane"], main_route=["main_out", "main_in"])


def test_missing_truncated_and_mergeless_networks(tmp_path):
    with pytest.raises(ScenarioError, match="not found"):
        analyze_network(tmp_path / "missing.net.xml")
    text = NETS["merge_paper"].read_text()
    bad = tmp_path / "truncated.net.xml"
    bad.write_text(text[: len(text) // 2])
    with pytest.raises(ScenarioError, match="truncated.net.xml: not a readable SUMO network"):
        analyze_network(bad)
    # a straight road: build one from the paper net's main_in edge only
    import subprocess

    import sumolib

    (tmp_path / "s.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="500" y="0"/></nodes>'
    )
    (tmp_path / "s.edg.xml").write_text(
        '<edges><edge id="e" from="a" to="b" numLanes="1"/></edges>'
    )
    net = tmp_path / "straight.net.xml"
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "-n",
            str(tmp_path / "s.nod.xml"),
            "-e",
            str(tmp_path / "s.edg.xml"),
            "-o",
            str(net),
        ],
        check=True,
        capture_output=True,
    )
    with pytest.raises(ScenarioError, match="straight.net.xml: no on-ramp found"):
        analyze_network(net)
