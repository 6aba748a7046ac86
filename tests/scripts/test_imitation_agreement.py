"""`scripts/imitation_agreement.py` in a subprocess: the formation agrees with itself, idle
AVs do not, bad input is one line."""

import re

from tests.scripts.run_script import load_script, run_script


def run(*args):
    return run_script("imitation_agreement.py", *args)


def shares(stdout: str) -> dict[str, float]:
    rows = re.findall(r"^(\w+)\s+(near|far|dark)\s+(\d+) steps, agree (\d+)%", stdout, re.M)
    return {f"{role} {where}": float(pct) for role, where, n, pct in rows if int(n) > 0}


def test_the_formation_agrees_with_itself_and_idle_avs_do_not():
    same = run("cooperative", "merge_paper", "--episodes", 2)
    assert same.returncode == 0, same.stderr
    assert shares(same.stdout) and set(shares(same.stdout).values()) == {100.0}
    idle = run("idle", "merge_paper", "--episodes", 2)
    assert idle.returncode == 0, idle.stderr
    assert min(shares(idle.stdout).values()) < 100.0  # the guide brakes, idle AVs do not
    assert "(role, formation's action, network's action)" in idle.stdout


def test_the_view_formation_agrees_with_itself_at_its_sight():
    """With --sight the teacher is the formation limited to it: the view formation at its own
    sight agrees everywhere, and the agents that do not count the mission are ``blind``."""
    r = run("cooperative_view", "merge_paper", "--episodes", 2, "--sight=38.4:89.6")
    assert r.returncode == 0, r.stderr
    got = shares(r.stdout)
    assert got and set(got.values()) == {100.0}
    assert any(k.startswith("blind") for k in got)  # the mission beyond some agents' frame
    wider = shares(
        run("cooperative_view", "merge_paper", "--episodes", 2, "--sight=512:512").stdout
    )
    assert min(wider.values()) < 100.0  # the wider formation brakes where the frame's does not


def test_bad_input_exits_2_with_one_line():
    for args in (("no_such_policy", "merge_paper"), ("idle", "no_such_network")):
        r = run(*args, "--episodes", 1)
        assert r.returncode == 2, (args, r.stderr)
        assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_a_step_that_changes_nothing_counts_as_idle():
    mod = load_script("imitation_agreement.py")
    idle, faster, slower, left = 1, 3, 4, 0
    assert mod.effective(slower, 0, 2) == idle  # the lowest level: no slower speed
    assert mod.effective(slower, 1, 2) == slower
    assert mod.effective(faster, 2, 2) == idle  # the top under the lane's limit
    assert mod.effective(faster, 2, 1) == idle  # above a lower limit's top: the same speed
    assert mod.effective(faster, 0, 2) == faster
    assert mod.effective(left, 0, 2) == left and mod.effective(idle, 0, 0) == idle
    right = 2
    assert mod.effective(left, 1, 2, can_left=False) == idle  # no lane on the left
    assert mod.effective(right, 1, 2, can_right=False) == idle
    assert mod.effective(right, 1, 2, can_left=False) == right


def test_a_step_beyond_the_frame_without_a_beacon_is_dark():
    import numpy as np

    place = load_script("imitation_agreement.py").placement
    blank, drawn = np.zeros((4, 2)), np.zeros((4, 2))
    drawn[0, 1] = 0.4
    assert place(True, blank) == "near"  # in the frame: whatever the beacon
    assert place(False, drawn) == "far" and place(False, blank) == "dark"
    assert place(False, None) == "far"  # a map without the beacon is never dark
