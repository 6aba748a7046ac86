"""The merge search: fixed plans, noisy formations, find_merge and
scripts/probe_feasibility.py."""

import subprocess
import sys
from pathlib import Path

import pytest

from symco_sumo.policies import CooperativePolicy, PerturbedPolicy, PlanPolicy, plan_family
from symco_sumo.rollout import scripted
from symco_sumo.sim.control import ACCELERATE, DECELERATE, IDLE
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot
from tests.conftest import squash

ROOT = Path(__file__).resolve().parents[1]
HIGH = 4.0
# an episode at high randomness that the formation does not merge and the search does
# (docs/results/learning/feasibility_high.csv)
HARD_SEED = 10160  # the formation fails it, its third noisy copy merges it


def _road(time_s=0.0, merged=False):
    """Four AVs and an HV on a single file, the mission vehicle on the ramp between av_1 and
    av_2, everyone at 25 m/s and 30 m apart (room to accelerate)."""
    s = [200.0, 170.0, 140.0, 80.0, 50.0, 110.0]
    role = [AV, AV, HV, AV, AV, MISSION]
    d = [0.0] * 5 + [-4.0]
    snap = Snapshot.from_rows(
        ids=["av_0", "av_1", "hv_0", "av_2", "av_3", "mission"],
        role=role,
        s=s,
        d=d,
        speed=[25.0] * 6,
    )
    snap.time_s = time_s
    snap.mission_merged = merged
    return snap, [0, 1, 3, 4]


def test_plan_family_size_and_names():
    family = plan_family(4)
    # keep: 4 guides; next and all: the 3 guides with an AV behind; x 6 starts x 3 ahead
    assert len(family) == (4 + 3 + 3) * 6 * 3 == 180
    assert len({p.name for p in family}) == len(family)
    assert family[0].name == "av_0@0s,behind=keep,ahead=accelerate"


def test_plan_guide_brakes_from_its_start_and_the_others_hold():
    snap, rows = _road(time_s=1.0)
    early = PlanPolicy(2, start_s=3.0, behind="keep", ahead="idle")(snap, rows, [1, 1, 1, 1])
    assert early == [IDLE, IDLE, IDLE, IDLE]  # before 3 s nobody brakes
    snap.time_s = 3.0
    assert PlanPolicy(2, 3.0, "keep", "idle")(snap, rows, [1, 1, 1, 1]) == [
        IDLE,
        IDLE,
        DECELERATE,
        IDLE,
    ]
    assert PlanPolicy(2, 3.0, "all", "idle")(snap, rows, [1, 1, 1, 1]) == [
        IDLE,
        IDLE,
        DECELERATE,
        DECELERATE,
    ]
    assert PlanPolicy(1, 3.0, "next", "accelerate")(snap, rows, [1, 1, 1, 1]) == [
        ACCELERATE,
        DECELERATE,
        DECELERATE,
        IDLE,
    ]
    # an AV ahead of the mission vehicle decelerates under ahead=decelerate
    assert PlanPolicy(3, 3.0, "keep", "decelerate")(snap, rows, [1, 1, 1, 1])[:2] == [
        DECELERATE,
        DECELERATE,
    ]
    # a slowed AV that is not yielding goes back to the middle level (the formation's does not)
    assert PlanPolicy(3, 0.0, "keep", "idle")(snap, rows, [1, 1, 0, 1])[2] == ACCELERATE


def test_plan_after_the_merge_everyone_returns_to_the_middle_level():
    snap, rows = _road(time_s=5.0, merged=True)
    assert PlanPolicy(1, 0.0, "all", "decelerate")(snap, rows, [0, 2, 1, 0]) == [
        ACCELERATE,
        DECELERATE,
        IDLE,
        ACCELERATE,
    ]


def test_plan_rejects_unknown_modes():
    from symco_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="behind"):
        PlanPolicy(0, behind="some")
    with pytest.raises(ConfigError, match="ahead"):
        PlanPolicy(0, ahead="overtake")


def test_perturbed_policy_is_seeded_and_only_changes_speed():
    snap, rows = _road()
    base = CooperativePolicy()
    plain = base(snap, rows, [1, 1, 1, 1])
    assert PerturbedPolicy(base, 0.0, 1)(snap, rows, [1, 1, 1, 1]) == plain

    def draws(seed):
        pol = PerturbedPolicy(base, 1.0, seed)
        return [a for _ in range(50) for a in pol(snap, rows, [1, 1, 1, 1])]

    assert draws(3) == draws(3) and draws(3) != draws(4)
    assert set(draws(3)) == {ACCELERATE, IDLE, DECELERATE}


def test_find_merge_returns_a_candidate_that_merges_on_replay():
    from symco_sumo.environment import parallel_env
    from symco_sumo.search import find_merge, play

    env = parallel_env(randomness=HIGH)
    try:
        assert play(env, scripted(CooperativePolicy()), HARD_SEED)[1]  # the formation fails it
        found, tries = find_merge(env, HARD_SEED)
        assert found is not None and found.name != "formation" and tries > 1
        assert play(env, found.make(), HARD_SEED) == (
            False,
            False,
        )  # the same episode, merged, no crash
        none, tried = find_merge(env, HARD_SEED, max_tries=1)  # only the formation: none
        assert none is None and tried == 1
        easy, one = find_merge(env, 10000, {"randomness": 1.0})
        assert easy.name == "formation" and one == 1
    finally:
        env.close()


def test_probe_feasibility_script(tmp_path):
    out = tmp_path / "feas.csv"
    r = subprocess.run(
        [
            sys.executable,
            "scripts/probe_feasibility.py",
            "--episodes",
            "2",
            "--seed",
            str(HARD_SEED),
            "--noisy-tries",
            "3",
            "--out",
            str(out),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    import pandas as pd

    df = pd.read_csv(out, keep_default_na=False)
    assert df["seed"].tolist() == [HARD_SEED, HARD_SEED + 1]
    first = df.iloc[0]
    assert (
        first["formation_merge_failed"]
        and first["solved_by"] not in ("", "formation")
        and first["tries"] > 1
    )
    assert "| all | 2 |" in squash(out.with_suffix(".md").read_text()) and "| all | 2 |" in squash(
        r.stdout
    )
    bad = subprocess.run(
        [sys.executable, "scripts/probe_feasibility.py", "--episodes", "0"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "--episodes" in bad.stderr
