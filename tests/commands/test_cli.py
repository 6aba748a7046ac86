"""The `symco` command: smoke runs and bad input (in this process, tests/conftest.run_symco)."""

import subprocess
import sys

import pandas as pd
import pytest

from tests.conftest import NETS, run_symco


def symco(*args, cwd=None):
    return run_symco(*args, cwd=cwd)


def test_help_lists_every_option():
    r = symco("simulate", "--help")
    assert r.returncode == 0
    for opt in (
        "--scenario",
        "--net",
        "--routes",
        "--episodes",
        "--policy",
        "--mission",
        "--randomness",
        "--seed",
        "--out",
        "--fcd-output",
        "--fcd-format",
        "--main-route",
        "--ramp-edge",
        "--backend",
    ):
        assert opt in r.stdout


def test_scenarios_lists_both_networks():
    r = symco("scenarios")
    assert r.returncode == 0, r.stderr
    assert "merge_paper" in r.stdout and "merge_2lane" in r.stdout and "110.0" in r.stdout


@pytest.mark.parametrize("fmt", ["xml", "xml.gz", "csv", "parquet"])
def test_simulate_writes_metrics_and_fcd(tmp_path, fmt):
    out = tmp_path / "run"
    r = symco(
        "simulate",
        "--episodes",
        2,
        "--policy",
        "cooperative",
        "--out",
        out,
        "--quiet",
        "--fcd-output",
        out / "fcd",
        "--fcd-format",
        fmt,
    )
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(out / "episodes.csv")
    assert len(df) == 2
    assert {
        "crashed",
        "merged",
        "merge_failed",
        "time_to_merge_s",
        "distance_travelled_m",
        "mean_speed_av_mps",
        "mean_speed_hv_mps",
        "mean_speed_mission_mps",
    } <= set(df.columns)
    files = sorted((out / "fcd").iterdir())
    assert [f.name.split(".", 1)[1] for f in files] == [fmt] * 2
    if fmt.startswith("xml"):
        from symco_sumo.fcd import read_fcd

        fcd = read_fcd(files[0])
    else:
        fcd = pd.read_csv(files[0]) if fmt == "csv" else pd.read_parquet(files[0])
    assert {"HV", "AV", "mission_HV"} <= set(fcd["type"])  # roles are in SUMO's own output
    assert "crashed %" in r.stdout


def test_simulate_any_net_and_mission_av(tmp_path):
    r = symco(
        "simulate",
        "--net",
        NETS["merge_2lane"],
        "--episodes",
        1,
        "--mission",
        "av",
        "--policy",
        "random",
        "--out",
        tmp_path,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert len(pd.read_csv(tmp_path / "episodes.csv")) == 1


def _fails(r, *needles):
    assert r.returncode != 0
    assert "Traceback" not in r.stderr
    for n in needles:
        assert n in r.stderr, r.stderr


def test_bad_inputs_fail_cleanly(tmp_path):
    out = tmp_path / "out"
    _fails(
        symco("simulate", "--net", tmp_path / "nope.net.xml", "--out", out),
        "nope.net.xml",
        "not found",
    )
    truncated = tmp_path / "cut.net.xml"
    truncated.write_text(NETS["merge_paper"].read_text()[:5000])
    _fails(
        symco("simulate", "--net", truncated, "--out", out),
        "cut.net.xml",
        "not a readable SUMO network",
    )
    _fails(symco("simulate", "--scenario", "atlantis", "--out", out), "unknown scenario 'atlantis'")
    _fails(symco("simulate", "--policy", "chaos", "--out", out), "--policy", "chaos")
    _fails(symco("simulate", "--episodes", "-3", "--out", out), "--episodes", "positive integer")
    _fails(symco("simulate", "--episode-seconds", "-1", "--out", out), "--episode-seconds")
    _fails(symco("simulate", "--lambda-s", "lots", "--out", out), "--lambda-s", "expected a number")
    _fails(symco("simulate", "--randomness", "wild", "--out", out), "randomness")
    _fails(symco("simulate", "--routes", tmp_path / "none.rou.xml", "--out", out), "none.rou.xml")
    bad_routes = tmp_path / "bad.rou.xml"
    bad_routes.write_text("<routes><vehicle id=")
    _fails(symco("simulate", "--routes", bad_routes, "--out", out, "--quiet"), "bad.rou.xml")
    _fails(
        symco("simulate", "--net", NETS["merge_paper"], "--ramp-edge", "nowhere", "--out", out),
        "'nowhere'",
    )
    assert not (out / "episodes.csv").exists()


@pytest.mark.parametrize(
    "command",
    [
        [],
        ["scenarios"],
        ["inspect"],
        ["generate"],
        ["simulate"],
        ["render"],
        ["train"],
        ["evaluate"],
        ["experiment"],
        ["experiment", "settings"],
        ["experiment", "svo"],
        ["experiment", "architectures"],
        ["plot"],
    ],
)
def test_every_help_page_renders(command):
    r = symco(*command, "--help")
    assert r.returncode == 0, r.stderr
    assert "usage: symco" in r.stdout
    # argparse %-formats help strings but prints a description as written
    assert "%%" not in r.stdout


def test_train_help_is_short_and_grouped(monkeypatch):
    """`symco train --help` fits 120 lines of an 80-column terminal, in named groups, and
    quotes the current recipe only."""
    monkeypatch.setenv("COLUMNS", "80")
    r = symco("train", "--help")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) <= 120, len(lines)
    for group in (
        "recipe:",
        "scenario and reward:",
        "observation and network:",
        "learning:",
        "checks and checkpoints:",
        "run:",
    ):
        assert group in lines
    assert "--preset" in r.stdout and "best-known" in r.stdout and "--preset cpu" not in r.stdout


def test_help_and_usage_errors_load_no_learning_stack():
    """Parsing the command line (every subcommand's --help, a usage error) imports neither
    torch nor pandas nor libsumo: the answer comes in about a second, not after the
    learning stack has loaded."""
    code = (
        "import sys; from symco_sumo.commands import build_parser; build_parser(); "
        "heavy = [m for m in ('torch', 'pandas', 'libsumo', 'traci') if m in sys.modules]; print(heavy)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stdout + r.stderr


def test_help_quotes_the_real_scenario_defaults(monkeypatch):
    from symco_sumo.config import TrafficConfig

    monkeypatch.setenv("COLUMNS", "200")
    traffic = TrafficConfig()
    for command in ("simulate", "evaluate", "inspect"):
        text = " ".join(symco(command, "--help").stdout.split())
        assert f"(default {traffic.platoon})" in text, command
        assert f"merge point (default {traffic.mission_slot})" in text, command


def test_generate_into_a_busy_folder_is_refused_naming_the_holder(tmp_path):
    """Two `symco generate` into one --out would drop each other's rows: the second exits 2."""
    import os

    from symco_sumo.files import locked_dir

    out = tmp_path / "gen"
    with locked_dir(out, "symco generate --out gen"):  # as another generate holds it
        r = symco("generate", "--seed", 0, "--count", 1, "--no-check", "--out", out, "--quiet")
    assert (
        r.returncode == 2 and f"in use by pid {os.getpid()} (symco generate --out gen)" in r.stderr
    )
    assert len(r.stderr.strip().splitlines()) == 1 and not (out / "generated.csv").exists()


def test_evaluate_plays_the_mission_a_checkpoint_was_trained_with(tmp_path):
    """models/settings/av_sc_seed0.pt learned an AV mission: evaluate plays that (and says
    so) unless --mission overrides it."""
    from tests.conftest import ROOT

    model = ROOT / "models" / "settings" / "av_sc_seed0.pt"
    r = symco(
        "evaluate", "--checkpoint", model, "--episodes", 1, "--out", tmp_path / "a", "--quiet"
    )
    assert r.returncode == 0, r.stderr
    assert "mission=av (as trained)" in r.stdout
    r = symco(
        "evaluate",
        "--checkpoint",
        model,
        "--mission",
        "hv",
        "--episodes",
        1,
        "--out",
        tmp_path / "h",
        "--quiet",
    )
    assert r.returncode == 0 and "mission=hv," in r.stdout, r.stdout
