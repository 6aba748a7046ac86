"""`scripts/mission_in_frame.py` in a subprocess: shares inside frames, bad input."""

import re

from tests.scripts.run_script import run_script


def run(*args):
    return run_script("mission_in_frame.py", *args)


def test_a_frame_over_the_whole_road_holds_every_step_a_point_frame_few():
    r = run("merge_paper", "--episodes", 2, "--frame=-10000:10000", "--frame=-1:1")
    assert r.returncode == 0, r.stderr
    line = r.stdout.strip().splitlines()[-1]
    steps = int(re.search(r"(\d+) agent steps", line).group(1))
    assert steps > 0
    shares = [float(x) for x in re.findall(r"m: ([\d.]+)%", line)]
    assert shares[0] == 100.0
    assert shares[1] < 50.0
    within = [float(x) for x in re.findall(r"\(([\d.]+)% within the width\)", line)]
    assert within[0] <= shares[0] and within[1] <= shares[1]
    # every agent of merge_paper sees the mission over V2V within 10 km
    r = run("merge_paper", "--episodes", 1, "--beacon", 10000)
    assert r.returncode == 0, r.stderr
    assert float(re.search(r"beacon 10000 m: ([\d.]+)%", r.stdout).group(1)) == 100.0


def test_bad_input_exits_2_with_one_line():
    for args in (
        ("merge_paper", "--frame", "5:1"),
        ("no_such_network",),
        ("merge_paper", "--width", 0),
    ):
        r = run(*args, "--episodes", 1)
        assert r.returncode == 2, (args, r.stderr)
        assert "Traceback" not in r.stderr
