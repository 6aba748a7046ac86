"""`scripts/probe_actions.py` in a subprocess: a shipped model's greedy actions, bad input."""

import subprocess
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "probe_actions.py"
MODEL = ROOT / "models" / "archive" / "generalist_v1.pt"


def probe(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          timeout=300, cwd=ROOT)


def test_shares_and_traces_match_the_rows(tmp_path):
    """Two networks, one episode each: the printed shares are the CSV's, each episode line
    has one word per policy step with one letter per AV, and the outcome is env's."""
    out = tmp_path / "actions.csv"
    r = probe("--checkpoint", MODEL, "--network", "merge_paper", "merge_2lane", "--episodes", 1, "--out", out)
    assert r.returncode == 0, r.stderr
    rows = pd.read_csv(out)
    assert list(dict.fromkeys(rows["network"])) == ["merge_paper", "merge_2lane"]
    names = ("lane_left", "idle", "lane_right", "accelerate", "decelerate")
    for net, part in rows.groupby("network", sort=False):
        header = next(line for line in r.stdout.splitlines() if line.startswith(f"{net}:"))
        shares = part["action"].value_counts(normalize=True)
        for action, share in shares.items():
            assert f"{names[action]} {100 * share:.0f} %" in header
        trace = r.stdout.splitlines()[r.stdout.splitlines().index(header) + 1]
        words = trace.split("merged: ", 1)[1].split("  [")[0].split()
        # one letter per AV still driving at that step
        assert [len(w) for w in words] == part.groupby("step").size().tolist()
        assert "".join(words) == "".join("LIRAD"[a] for a in part["action"])
        assert ("not merged" in trace) == (not part["merged"].iloc[0])
        assert ("no crash" in trace) == (not part["crashed"].iloc[0])
    # generalist_v1 never decelerates on merge_paper and does not let the mission vehicle in
    paper = rows[rows["network"] == "merge_paper"]
    assert not paper["merged"].any() and 4 not in set(paper["action"])


def test_bad_input_is_one_line(tmp_path):
    for args, needle in ((["--checkpoint", tmp_path / "none.pt"], "none.pt"),
                         (["--checkpoint", MODEL, "--episodes", 0], "--episodes"),
                         (["--checkpoint", MODEL, "--network", "no_such_net"], "no_such_net")):
        r = probe(*args)
        assert r.returncode == 2, (args, r.stderr)
        assert needle in r.stderr and "Traceback" not in r.stderr
