"""The merge-network generator: spec validation, seeded sampling, netconvert builds that
the network analysis reads without overrides, qualification and ``symco generate``."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
import warnings

import pandas as pd
import pytest
import sumolib

from symco_sumo.errors import ConfigError
from symco_sumo.sim import generate
from symco_sumo.sim.generate import RANGES, MergeSpec, NetworkBuildError, qualify, write_network
from symco_sumo.sim.network import analyze_network


@pytest.mark.parametrize(
    ("fields", "needles"),
    [
        ({"main_lanes": 4}, ["MergeSpec.main_lanes", "[1, 3]", "got 4"]),
        ({"main_lanes": 1.5}, ["MergeSpec.main_lanes", "integer", "got 1.5"]),
        ({"accel_lane_m": 30.0}, ["MergeSpec.accel_lane_m", "[60, 250] m", "got 30"]),
        ({"lane_width_m": 5.0}, ["MergeSpec.lane_width_m", "[3, 4] m", "got 5"]),
        ({"main_speed_kmh": 150}, ["MergeSpec.main_speed_kmh", "[80, 130] km/h", "got 150"]),
        ({"ramp_angle_deg": float("nan")}, ["MergeSpec.ramp_angle_deg", "finite", "nan"]),
        ({"main_radius_m": 100.0}, ["MergeSpec.main_radius_m", "[600, 5000] m", "got 100"]),
        ({"before_m": "long"}, ["MergeSpec.before_m", "expected a number", "'long'"]),
        ({"id_style": "sumo"}, ["MergeSpec.id_style", "plain, osm", "'sumo'"]),
        ({"main_turn": "up"}, ["MergeSpec.main_turn", "left, right", "'up'"]),
        (
            {"ramp_curve_m": 170.0, "ramp_length_m": 180.0, "ramp_angle_deg": 3.0},
            [],
        ),  # valid: curve <= length
        (
            {"ramp_speed_kmh": 100.0, "main_speed_kmh": 90.0},
            ["MergeSpec.ramp_speed_kmh", "<= main_speed_kmh (90 km/h)", "got 100"],
        ),
    ],
)
def test_spec_validation_names_field_range_and_value(fields, needles):
    if not needles:
        MergeSpec(**fields)
        return
    with pytest.raises(ConfigError) as err:
        MergeSpec(**fields)
    for n in needles:
        assert n in str(err.value), str(err.value)


def test_sample_is_reproducible_in_range_and_varied():
    specs = [MergeSpec.sample(s) for s in range(40)]
    assert specs[7] == MergeSpec.sample(7) and specs[7] != specs[8]
    for spec in specs:
        d = spec.to_dict()
        assert (
            MergeSpec.from_dict(d) == spec and json.loads(json.dumps(d)) == d
        )  # plain JSON numbers
        for name, (lo, hi) in RANGES.items():
            if d[name] is not None:
                assert lo <= d[name] <= hi, (name, d[name])
        assert (
            spec.ramp_speed_kmh <= spec.main_speed_kmh and spec.ramp_curve_m <= spec.ramp_length_m
        )
    seen = {f.name: {getattr(s, f.name) for s in specs} for f in dataclasses.fields(MergeSpec)}
    assert seen["main_lanes"] == {1, 2, 3} and seen["ramp_lanes"] == {1, 2}
    assert (
        seen["id_style"] == {"plain", "osm"}
        and None in seen["main_radius_m"]
        and len(seen["main_radius_m"]) > 10
    )
    assert len(seen["accel_lane_m"]) == 40 and len(seen["main_speed_kmh"]) >= 4
    with pytest.raises(ConfigError, match="seed expected an integer >= 0, got -1"):
        MergeSpec.sample(-1)
    with pytest.raises(ConfigError, match="unknown fields"):
        MergeSpec.from_dict(specs[0].to_dict() | {"lanes": 2})


def test_same_seed_gives_a_byte_identical_network(tmp_path):
    a = write_network(MergeSpec.sample(3), tmp_path / "a", "gen_3", seed=3)
    b = write_network(MergeSpec.sample(3), tmp_path / "b", "gen_3", seed=3)
    assert a.read_bytes() == b.read_bytes()
    assert sorted(p.name for p in a.parent.iterdir()) == [
        "gen_3.con.xml",
        "gen_3.edg.xml",
        "gen_3.net.xml",
        "gen_3.nod.xml",
        "spec.json",
    ]
    assert json.loads((a.parent / "spec.json").read_text())["seed"] == 3
    assert generate.read_spec(a.parent) == MergeSpec.sample(3)
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["gen_3"]  # no temporary folder left


CASES = {
    "one_lane_straight": MergeSpec(
        main_lanes=1,
        ramp_lanes=1,
        accel_lane_m=80.0,
        lane_width_m=3.5,
        main_speed_kmh=100,
        ramp_speed_kmh=60,
    ),
    "three_lanes_two_ramp_lanes_curve": MergeSpec(
        main_lanes=3,
        ramp_lanes=2,
        accel_lane_m=200.0,
        lane_width_m=3.2,
        main_radius_m=800.0,
        main_turn="right",
        ramp_angle_deg=15.0,
        ramp_length_m=300.0,
        ramp_curve_m=60.0,
        before_m=260.0,
        main_speed_kmh=120,
        ramp_speed_kmh=70,
    ),
    "osm_two_lanes_two_ramp_lanes": MergeSpec(
        main_lanes=2,
        ramp_lanes=2,
        accel_lane_m=150.0,
        id_style="osm",
        id_number=4711,
        main_radius_m=1200.0,
        main_turn="left",
        main_speed_kmh=130,
        ramp_speed_kmh=80,
        lane_width_m=3.75,
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_generated_networks_are_analysed_without_overrides(tmp_path, case):
    spec = CASES[case]
    info = analyze_network(write_network(spec, tmp_path, case))
    (ramp,) = info.on_ramps
    assert ramp.default and info.ramp_edge == ramp.edge
    assert info.main_lane_count == spec.main_lanes and ramp.lanes == spec.ramp_lanes
    assert info.merge_end_s - info.merge_s == pytest.approx(spec.accel_lane_m, abs=1.0)
    assert ramp.accel_lane_m == pytest.approx(spec.accel_lane_m, abs=1.0)
    assert info.merge_s == pytest.approx(spec.before_m, abs=1.0)
    assert info.road.main_lane_width_m == pytest.approx(spec.lane_width_m)
    for eid in info.main_route:
        assert info.lane_speeds_mps[eid] == pytest.approx(
            [spec.main_speed_kmh / 3.6] * len(info.lane_speeds_mps[eid]), abs=0.01
        )
    assert ramp.speed_limit_mps == pytest.approx(spec.ramp_speed_kmh / 3.6, abs=0.01)
    assert sum(info.lane_length_m[e] for e in info.ramp_route) == pytest.approx(
        spec.ramp_length_m, abs=5.0
    )
    # the whole road is found (its reference line): before + acceleration lane + after
    assert info.frame.length == pytest.approx(
        spec.before_m + spec.accel_lane_m + generate.END_JUNCTION_M + spec.after_m, abs=3.0
    )
    # netconvert sees the ramp join from the right: its links never have to yield to the main
    # lanes' (they did for ramps exactly tangent to the road: RAMP_END_ANGLE_DEG)
    net = sumolib.net.readNet(str(info.net_path), withFoes=True)
    node = net.getEdge(info.ramp_edge).getToNode()
    main_in = info.main_route[info.main_route.index(info.merge_edge) - 1]
    links = {
        eid: [
            node.getLinkIndex(c) for lane in net.getEdge(eid).getLanes() for c in lane.getOutgoing()
        ]
        for eid in (info.ramp_edge, main_in)
    }
    assert not any(node.areFoes(a, b) for a in links[info.ramp_edge] for b in links[main_in])
    if (
        spec.id_style == "osm"
    ):  # ids an OSM import gives, none of ours; the acceleration lane spans two edges
        assert info.main_route == ("A56_west.2", "A56_west.3", "-4711#0", "-4711#1", "-4711#2")
        assert info.ramp_edge == "ramp:exit-32"
        assert info.accel_lanes == ("-4711#0_0", "-4711#1_0")
    else:
        assert info.main_route == ("main_in", "main_merge", "main_out") and info.ramp_edge == "ramp"


def test_a_netconvert_failure_leaves_nothing_half_written(tmp_path, monkeypatch):
    good = write_network(MergeSpec(), tmp_path, "net")
    before = good.read_bytes()

    def broken(spec):
        return (
            ["<nodes>", '<node id="a" x="0" y="0"/>', "</nodes>"],
            ["<edges>", '<edge id="e" from="a" to="nowhere"/>', "</edges>"],
            ["<connections>", "</connections>"],
        )

    monkeypatch.setattr(generate, "network_sources", broken)
    with pytest.raises(NetworkBuildError, match=r"netconvert failed \(exit \d+\): .*nowhere"):
        write_network(MergeSpec(), tmp_path, "net")
    assert [p.name for p in tmp_path.iterdir()] == [
        "net"
    ] and good.read_bytes() == before  # the old one stays
    with pytest.raises(NetworkBuildError):
        write_network(MergeSpec(), tmp_path, "fresh")
    assert not (tmp_path / "fresh").exists()


def test_qualify_returns_the_verdict_shape(tmp_path):
    net = write_network(MergeSpec(), tmp_path, "q")
    v = qualify(net, episodes=2, seed=0)
    assert {
        "net",
        "qualified",
        "reasons",
        "checks",
        "measured",
        "error",
        "warnings",
        "thresholds",
        "episodes",
        "first_seed",
    } <= set(v)
    assert isinstance(v["qualified"], bool) and v["error"] is None and v["episodes"] == 2
    assert set(v["checks"]) == {
        "idle fails",
        "every single yield fails",
        "the formation merges",
        "the formation is safe",
    }
    m = v["measured"]
    assert set(m["yield_merge_failed_pct"]) == {"yield_0", "yield_1", "yield_2", "yield_3"}
    assert all(
        0.0 <= x <= 100.0
        for x in [
            m["idle_merge_failed_pct"],
            m["cooperative_merge_failed_pct"],
            m["cooperative_crashed_pct"],
            *m["yield_merge_failed_pct"].values(),
        ]
    )
    failed = [name for name, ok in v["checks"].items() if not ok]
    assert v["qualified"] == (not failed) and [r.split(":")[0] for r in v["reasons"]] == failed
    assert all("%" in r for r in v["reasons"])
    # a network that cannot be analysed is not qualified, with the analysis error as the reason
    bad = qualify(tmp_path / "missing.net.xml", episodes=2)
    assert (
        bad["qualified"] is False
        and bad["error"].startswith("analysis: ")
        and "not found" in bad["error"]
    )
    assert bad["reasons"] == [bad["error"]] and bad["measured"] == {}


def symco(*args):
    return subprocess.run(
        [sys.executable, "-m", "symco_sumo.commands", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=120,
    )


def symco_here(monkeypatch, capsys, *args) -> tuple[int, str, str]:
    """``symco ARGS`` in this process (no interpreter start-up): (exit status, stdout, stderr)."""
    from symco_sumo.commands import main

    monkeypatch.setattr(warnings, "showwarning", warnings.showwarning)  # main() replaces it
    try:
        rc = main([str(a) for a in args])
    except SystemExit as exc:  # argparse
        rc = exc.code
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_cli_writes_networks_and_the_csv(tmp_path, monkeypatch, capsys):
    r = symco("generate", "--seed", 10, "--count", 2, "--out", tmp_path, "--no-check", "--quiet")
    assert r.returncode == 0, r.stderr
    for seed in (10, 11):
        folder = tmp_path / f"gen_{seed}"
        assert (folder / f"gen_{seed}.net.xml").is_file()
        assert MergeSpec.from_dict(
            json.loads((folder / "spec.json").read_text())["spec"]
        ) == MergeSpec.sample(seed)
        assert f"gen_{seed}: main " in r.stdout
    df = pd.read_csv(tmp_path / "generated.csv")
    assert list(df["seed"]) == [10, 11] and set(df["status"]) == {"unchecked"}
    assert {"qualified", "reasons", *(f.name for f in dataclasses.fields(MergeSpec))} <= set(
        df.columns
    )
    assert list(df["main_lanes"]) == [
        MergeSpec.sample(10).main_lanes,
        MergeSpec.sample(11).main_lanes,
    ]
    # a second run keeps the other seeds' rows and replaces its own
    rc, out, err = symco_here(
        monkeypatch,
        capsys,
        "generate",
        "--seed",
        11,
        "--count",
        2,
        "--out",
        tmp_path,
        "--no-check",
        "--quiet",
    )
    assert rc == 0, err
    assert list(pd.read_csv(tmp_path / "generated.csv")["seed"]) == [10, 11, 12]
    assert "wrote 2 network(s)" in out


def test_cli_help_and_bad_input_is_one_line_exit_2(tmp_path, monkeypatch, capsys):
    rc, out, _ = symco_here(monkeypatch, capsys, "generate", "--help")
    assert rc == 0
    for opt in ("--seed", "--count", "--out", "--episodes", "--no-check", "--quiet", "rejected"):
        assert opt in out
    for args, needle in (
        (("--seed", 0, "--count", 0), "--count: expected a positive integer, got 0"),
        (("--seed", -1), "--seed: expected an integer >= 0, got -1"),
        (("--count", 2), "the following arguments are required: --seed"),
    ):
        rc, _, err = symco_here(
            monkeypatch, capsys, "generate", *args, "--out", tmp_path, "--no-check"
        )
        assert rc == 2 and "Traceback" not in err
        assert needle in err.strip().splitlines()[-1], err
    (tmp_path / "file").write_text("x")
    rc, _, err = symco_here(
        monkeypatch, capsys, "generate", "--seed", 0, "--out", tmp_path / "file", "--no-check"
    )
    assert rc == 2 and err.strip().splitlines() == [
        f"symco generate: error: {tmp_path / 'file'}: --out is a file, not a directory"
    ]
