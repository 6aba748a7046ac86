"""`scripts/view_sight.py` in a subprocess: an unlimited sight is the formation, bad input."""

from tests.scripts.run_script import run_script


def run(*args):
    return run_script("view_sight.py", *args)


def test_a_sight_over_the_whole_road_is_the_formation():
    r = run("merge_paper", "--episodes", 2, "--flow", 1200, "--sight=10000:10000", "--sight=0:0")
    assert r.returncode == 0, r.stderr
    rows = [line for line in r.stdout.splitlines() if line.startswith("| ")]
    assert rows[0].startswith("| sight") and len(rows) == 4
    formation, whole, blind = (row.split("|")[2].strip() for row in rows[1:])
    assert whole == formation
    # blind AVs never open the gap: they merge no more often than the formation
    assert float(blind.split("/")[1]) >= float(formation.split("/")[1])


def test_bad_input_exits_2_with_one_line():
    for args in (
        ("merge_paper", "--sight=-5:1"),
        ("merge_paper", "--flow", 0),
        ("no_such_network",),
    ):
        r = run(*args, "--episodes", 1)
        assert r.returncode == 2, (args, r.stderr)
        assert "Traceback" not in r.stderr and "error" in r.stderr.strip().splitlines()[-1]


def test_a_sight_is_two_finite_distances():
    import argparse

    import pytest

    from symco_sumo.commands.common import sight_pair

    assert sight_pair("38.4:512") == (38.4, 512.0)
    for bad in ("-5:1", "1:inf", "512", "a:b", "1:nan"):
        with pytest.raises(argparse.ArgumentTypeError):
            sight_pair(bad)
