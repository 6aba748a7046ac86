"""`scripts/probe_merge_failures.py` in a subprocess: arrival slots at low randomness, bad input."""

import re

import pandas as pd

from tests.scripts.run_script import ROOT, run_script

MODEL = ROOT / "models" / "archive" / "sc_hv_simultaneous_v2.pt"


def probe(*args):
    return run_script("probe_merge_failures.py", *args)


def test_low_randomness_mission_arrives_beside_its_slot(tmp_path):
    out = tmp_path / "rows.csv"
    r = probe(
        "--policy",
        "idle",
        "--checkpoint",
        MODEL,
        "--randomness",
        "low",
        "--episodes",
        3,
        "--out",
        out,
    )
    assert r.returncode == 0, r.stderr
    rows = pd.read_csv(out)
    assert list(rows["policy"]) == ["idle"] * 3 + ["sc_hv_simultaneous_v2"] * 3
    assert list(rows["seed"]) == [10000, 10001, 10002] * 2
    # the platoon is placed so that the mission meets hv_3, the 5th vehicle (docs/scenario.md):
    # 4 vehicles reach the merge point before it, or 5 when hv_3 is a little ahead
    assert rows["arrival_slot"].isin([4, 5]).all()
    assert (rows.loc[rows["policy"] == "idle", "merge_failed"]).all()  # idle AVs never let it in
    assert "merge failed under every policy" in r.stdout
    table = (tmp_path / "rows.md").read_text()
    assert re.search(
        r"\| arrival slot\s*\| episodes\s*\| idle\s*\| sc_hv_simultaneous_v2\s*\|", table
    )
    assert re.search(r"\| all\s*\| 3\s*\| 0\.0 / 100\.0\s*\|", table)  # idle: no crash, no merge


def test_bad_input_is_one_line(tmp_path):
    for args, needle in (
        (["--policy", "idle", "--episodes", 0], "--episodes"),
        (["--checkpoint", tmp_path / "none"], "none"),
        (["--policy", "nobody"], "nobody"),
        ([], "--policy"),
    ):
        r = probe(*args)
        assert r.returncode == 2, (args, r.stderr)
        assert needle in r.stderr and "Traceback" not in r.stderr
