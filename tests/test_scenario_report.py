"""The scenario report and the paper's premise on the default scenario: one yielding AV is
not enough for the human-driven mission vehicle to merge, the formation is."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from symco_sumo.config import EnvConfig
from symco_sumo.scenario_report import PREMISE, competitiveness, premise_verdict


@pytest.fixture(scope="module")
def merge_paper_table():
    return competitiveness(
        EnvConfig(observation="kinematics"), episodes=30, progress=False
    ).set_index("probe")


def test_idle_avs_do_not_let_the_mission_in(merge_paper_table):
    assert merge_paper_table.loc["idle", "merge_failed_pct"] >= PREMISE["idle_merge_failed_min"]


@pytest.mark.parametrize("k", range(4))
def test_one_yielding_av_is_not_enough(merge_paper_table, k):
    row = merge_paper_table.loc[f"yield_{k}"]
    assert row["merge_failed_pct"] >= PREMISE["single_yield_merge_failed_min"], row.to_dict()


def test_the_cooperative_formation_merges_safely(merge_paper_table):
    row = merge_paper_table.loc["cooperative"]
    assert row["merge_failed_pct"] <= PREMISE["cooperative_merge_failed_max"]
    assert row["crashed_pct"] <= PREMISE["cooperative_crashed_max"]
    assert premise_verdict(merge_paper_table.reset_index())["premise_met"]


def test_inspect_command_writes_json_and_markdown(tmp_path):
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "symco_sumo.commands",
            "inspect",
            "--scenario",
            "merge_2lane",
            "--episodes",
            "3",
            "--out",
            str(tmp_path),
            "--quiet",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    report = json.loads((tmp_path / "report.json").read_text())
    assert [p["probe"] for p in report["probes"]] == [
        "idle",
        "yield_0",
        "yield_1",
        "yield_2",
        "yield_3",
        "cooperative",
    ]
    assert report["geometry"]["main_lanes"] == 2 and report["geometry"]["acceleration_lane_m"] > 0
    md = (tmp_path / "report.md").read_text()
    assert re.search(r"\| yield_3\s*\|", md) and "merge point" in md and "Premise" in r.stdout


def test_the_report_lists_every_on_ramp_and_says_which_is_used(tmp_path):
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.scenario_report import report_markdown
    from symco_sumo.sim.describe import describe_network
    from tests.sim.netbuild import merge_net

    net = merge_net(tmp_path, "two", second_ramp={"id": "a_ramp", "lanes": 2, "gap_m": 150.0})
    env = MergeParallelEnv(net_path=str(net), observation="kinematics")
    try:
        geometry = describe_network(env.network)
    finally:
        env.close()
    ramps = geometry["on_ramps"]
    assert len(ramps) == 2 and sum(r["default"] for r in ramps) == 1
    assert (
        ramps[0]["default"] and ramps[1]["edge"] == "a_ramp"
    )  # the first downstream is the default
    report = {
        "scenario": str(net),
        "mission": "hv",
        "randomness": "low",
        "episodes": 0,
        "first_seed": 0,
        "traffic": {"platoon": "HA", "mission_slot": 0, "mission_offset_m": 0.0},
        "geometry": geometry,
        "probes": [],
        "premise": {"checks": {}, "premise_met": False},
    }
    md = report_markdown(report)
    assert "`a_ramp` (2 lanes" in md and md.count("— the default") == 1
    assert "safety shield" not in md
    assert "drive through the safety shield" in report_markdown(report | {"shield": True})


def _absolute_paths(value) -> list[str]:
    """Every string in a JSON value that reads as an absolute path."""
    if isinstance(value, dict):
        return [p for v in value.values() for p in _absolute_paths(v)]
    if isinstance(value, list):
        return [p for v in value for p in _absolute_paths(v)]
    return [value] if isinstance(value, str) and Path(value).is_absolute() else []


def test_a_report_on_the_shipped_network_names_no_absolute_path(tmp_path):
    # reports are committed (docs/results): they name the network relative to the repository
    from symco_sumo.resources import CHECKOUT_DIR, data_dirs
    from symco_sumo.scenario_report import scenario_report, write_report

    net = (data_dirs().networks / "merge_paper" / "merge_paper.net.xml").resolve()
    report = scenario_report(
        EnvConfig(net_path=str(net), scenario=None, observation="kinematics"),
        episodes=1,
        progress=False,
    )
    js, md = write_report(report, tmp_path)
    assert (
        report["scenario"]
        == report["geometry"]["net"]
        == "networks/merge_paper/merge_paper.net.xml"
    )
    assert _absolute_paths(json.loads(js.read_text())) == []
    text = md.read_text() + js.read_text()
    for root in {
        str(CHECKOUT_DIR.resolve()),
        str(data_dirs().networks.resolve()),
        str(Path.cwd()),
        str(Path.home()),
        str(tmp_path),
    }:
        assert root not in text, root
    assert re.search(r"(^|[\s`(\"'])/\w", md.read_text()) is None, md.read_text()
