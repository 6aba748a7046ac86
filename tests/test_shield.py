"""The safety shield: its kinematic rule on hand-made snapshots, the replacement of unsafe
requests, the env's ``info["shielded"]`` / ``info["applied_action"]``, the config and the
command lines that switch it on (symco_sumo/shield.py)."""

from __future__ import annotations

import numpy as np
import pytest

from symco_sumo.config import EnvConfig
from symco_sumo.errors import ConfigError
from symco_sumo.shield import approach, safe_requests, shield_actions, travel
from symco_sumo.sim.control import ACCELERATE, DECELERATE, IDLE, LANE_LEFT, LANE_RIGHT, N_ACTIONS
from symco_sumo.snapshot import AV, HV, Snapshot

LEVELS = (15.0, 25.0, 35.0)


def _road(*vehicles, levels=(1,)):
    """A snapshot of ``(id, s, d, v)`` vehicles; the first ``len(levels)`` are AVs at those
    speed levels, free to change lanes both ways."""
    n = len(vehicles)
    ids, s, d, v = zip(*vehicles, strict=True)
    role = [AV] * len(levels) + [HV] * (n - len(levels))
    level = list(levels) + [-1] * (n - len(levels))
    return Snapshot.from_rows(
        ids=ids,
        s=s,
        d=d,
        speed=v,
        role=role,
        speed_level=level,
        can_change_left=[True] * n,
        can_change_right=[True] * n,
    )


def test_travel_stops_at_zero_and_approach_holds_the_goal():
    assert travel(10.0, 0.0, 1.0) == (10.0, 10.0)
    assert travel(10.0, -5.0, 1.0) == (7.5, 5.0)
    assert travel(2.0, -5.0, 1.0) == pytest.approx((0.4, 0.0))  # stops after 0.4 s
    x, v = approach(15.0, 16.5, 3.0, 5.0, 1.0)  # 0.5 s to reach the goal, then hold it
    assert v == 16.5 and x == pytest.approx(15.0 * 0.5 + 0.5 * 3.0 * 0.25 + 16.5 * 0.5)
    assert approach(25.0, 15.0, 3.0, 5.0, 1.0) == (22.5, 20.0)  # decel-limited all period
    assert approach(20.0, 20.0, 3.0, 5.0, 1.0) == (20.0, 20.0)


def test_an_open_road_lets_every_request_through():
    safe = safe_requests(_road(("av", 0.0, 0.0, 25.0)), [0], LEVELS, 1.0)
    assert safe.shape == (1, N_ACTIONS) and safe.all()


def test_closing_on_a_slow_leader_leaves_only_decelerate():
    # 20 m behind a 15 m/s car at 25 m/s: in 1 s the gap is 10 m, and matching speeds
    # needs (25² - 15²) / 10 = 40 m more
    safe = safe_requests(_road(("av", 0.0, 0.0, 25.0), ("hv", 25.0, 0.0, 15.0)), [0], LEVELS, 1.0)
    assert safe[0].tolist() == [False, False, False, False, True]


def test_a_leader_far_enough_ahead_allows_idle_but_not_always_accelerate():
    # 60 m behind a 25 m/s car at 25 m/s: holding is safe
    snap = _road(("av", 0.0, 0.0, 25.0), ("hv", 65.0, 0.0, 25.0))
    assert safe_requests(snap, [0], LEVELS, 1.0)[0, IDLE]
    # one level up (35 m/s goal) reaches 28 m/s in 1 s and needs (28² - 25²) / 10 + 2 = 17.9 m
    assert safe_requests(snap, [0], LEVELS, 1.0)[0, ACCELERATE]
    close = _road(("av", 0.0, 0.0, 25.0), ("hv", 24.0, 0.0, 25.0))  # 19 m gap
    got = safe_requests(close, [0], LEVELS, 1.0)[0]
    assert got[IDLE] and not got[ACCELERATE]


def test_a_braking_leader_is_taken_to_keep_braking():
    calm = _road(("av", 0.0, 0.0, 25.0), ("hv", 30.0, 0.0, 25.0))  # 25 m gap
    braking = Snapshot.from_rows(**{**_columns(calm), "accel": [0.0, -5.0]})
    assert safe_requests(calm, [0], LEVELS, 1.0)[0, IDLE]
    assert not safe_requests(braking, [0], LEVELS, 1.0)[0, IDLE]


def _columns(snap):
    return dict(
        ids=snap.ids,
        s=snap.s,
        d=snap.d,
        speed=snap.speed,
        role=snap.role,
        speed_level=snap.speed_level,
        can_change_left=snap.can_change_left,
        can_change_right=snap.can_change_right,
    )


def test_a_lane_change_needs_room_ahead_and_behind_in_the_target_lane():
    alone = _road(("av", 100.0, 0.0, 25.0))
    fast_behind = _road(("av", 100.0, 0.0, 25.0), ("hv", 80.0, 4.0, 35.0))  # left lane, 15 m gap
    slow_ahead = _road(("av", 100.0, 0.0, 25.0), ("hv", 115.0, -4.0, 15.0))  # right lane, 10 m gap
    alongside = _road(("av", 100.0, 0.0, 25.0), ("hv", 101.0, 4.0, 35.0))  # overlapping, left
    assert safe_requests(alone, [0], LEVELS, 1.0)[0, [LANE_LEFT, LANE_RIGHT]].all()
    got = safe_requests(fast_behind, [0], LEVELS, 1.0)[0]
    assert not got[LANE_LEFT] and got[LANE_RIGHT] and got[IDLE]
    got = safe_requests(slow_ahead, [0], LEVELS, 1.0)[0]
    assert got[LANE_LEFT] and not got[LANE_RIGHT]
    assert not safe_requests(alongside, [0], LEVELS, 1.0)[0, LANE_LEFT]


def test_a_lane_change_that_is_no_change_is_judged_as_idle():
    snap = _road(("av", 100.0, 0.0, 25.0), ("hv", 80.0, 4.0, 35.0))
    snap.can_change_left[:] = False  # no lane there: the request keeps the lane
    got = safe_requests(snap, [0], LEVELS, 1.0)[0]
    assert got[LANE_LEFT] == got[IDLE] == True  # noqa: E712


def test_the_margin_and_the_vtype_limits_count():
    snap = _road(("av", 0.0, 0.0, 25.0), ("hv", 27.5, 0.0, 25.0))  # 22.5 m gap, same speed
    assert safe_requests(snap, [0], LEVELS, 1.0, margin_m=2.0)[0, IDLE]
    assert not safe_requests(snap, [0], LEVELS, 1.0, margin_m=25.0)[0, IDLE]
    # at the top level an Accelerate is an Idle
    top = Snapshot.from_rows(**{**_columns(snap), "speed_level_top": [1, 2]})
    assert (
        safe_requests(top, [0], LEVELS, 1.0)[0, ACCELERATE]
        == safe_requests(top, [0], LEVELS, 1.0)[0, IDLE]
    )
    weak = Snapshot.from_rows(
        **{
            **_columns(_road(("av", 0.0, 0.0, 25.0), ("hv", 45.0, 0.0, 15.0))),
            "max_decel_mps2": [2.0, 5.0],
        }
    )
    strong = Snapshot.from_rows(**{**_columns(weak), "max_decel_mps2": [9.0, 5.0]})
    assert not safe_requests(weak, [0], LEVELS, 1.0)[0, IDLE]  # (25² - 15²) / 4 = 100 m to match
    assert safe_requests(strong, [0], LEVELS, 1.0)[0, IDLE]


def test_the_lane_limit_caps_the_level_speed():
    # 80 km/h: the 25 m/s level drives 22.2 m/s, so holding 12 m behind a 22.2 m/s car is
    # safe; taken at 25 m/s it would close the gap to ~9 m and need (25² - 22.2²) / 10 + 2
    follow = _road(("av", 0.0, 0.0, 22.2), ("hv", 17.0, 0.0, 22.2))
    capped = Snapshot.from_rows(**{**_columns(follow), "speed_limit_mps": [80 / 3.6, np.nan]})
    assert not safe_requests(follow, [0], LEVELS, 1.0)[0, IDLE]  # no limit: 25 m/s
    assert safe_requests(capped, [0], LEVELS, 1.0)[0, IDLE]


def test_unsafe_requests_become_idle_or_decelerate():
    safe = np.array(
        [
            [True, True, True, True, True],  # all safe: unchanged
            [False, True, False, False, True],  # only idle and decelerate
            [False, False, False, False, True],
        ]
    )  # only decelerate
    for requested, want, replaced in (
        ([LANE_LEFT, LANE_LEFT, LANE_LEFT], [LANE_LEFT, IDLE, DECELERATE], [False, True, True]),
        ([ACCELERATE, ACCELERATE, IDLE], [ACCELERATE, IDLE, DECELERATE], [False, True, True]),
        ([DECELERATE, IDLE, DECELERATE], [DECELERATE, IDLE, DECELERATE], [False, False, False]),
    ):
        got, was = shield_actions(requested, safe)
        assert got.tolist() == want and was.tolist() == replaced


def test_config_validates_the_shield_fields():
    assert EnvConfig().shield is False
    with pytest.raises(ConfigError, match="shield: expected true or false"):
        EnvConfig(shield="yes")
    with pytest.raises(ConfigError, match="shield_margin_m: expected >= 0"):
        EnvConfig(shield_margin_m=-1.0)
    cfg = EnvConfig(shield=True, shield_margin_m=3.0)
    assert EnvConfig.from_dict(cfg.to_dict()).shield_margin_m == 3.0


def test_snapshots_carry_each_vehicles_vtype_limits(make_env):
    env = make_env(scenario="merge_paper")
    env.reset(seed=0)
    snap = env.snapshot
    rows = [snap.index(a) for a in env.agents]
    # routes/vtypes.add.xml: accel 3, decel 5 for every type
    assert snap.max_accel_mps2[rows].tolist() == [3.0] * len(rows)
    assert (snap.max_decel_mps2 == 5.0).all()


def _episodes(env, policy, seeds):
    out = []
    for seed in seeds:
        env.reset(seed=seed)
        replaced = 0
        while env.agents:
            actions = policy(env)
            _, _, _, _, infos = env.step(actions)
            for a, info in infos.items():
                if "applied_action" in info:
                    replaced += info["shielded"]
                    assert info["shielded"] == (info["applied_action"] != actions[a])
        assert env.last_metrics.get("shield_replaced", 0) == replaced
        assert ("shield_replaced" in env.last_metrics) == env.config.shield
        out.append((env.last_metrics["crashed"], replaced))
    return out


@pytest.mark.parametrize("scenario", ["merge_paper", "merge_2lane"])
def test_the_shield_stops_the_crashes_of_reckless_and_random_drivers(make_env, scenario):
    rng = np.random.default_rng(0)

    def reckless(env):  # always accelerate, then random actions
        return {a: ACCELERATE for a in env.agents}

    def random(env):
        return {a: int(rng.integers(N_ACTIONS)) for a in env.agents}

    for policy in (reckless, random):
        env = make_env(scenario=scenario)
        plain = _episodes(env, policy, range(3))
        env.close()  # libsumo: one simulation per process
        env = make_env(scenario=scenario, shield=True)
        shielded = _episodes(env, policy, range(3))
        env.close()
        assert all(crashed for crashed, _ in plain)  # without it, every one of them crashes
        assert not any(crashed for crashed, _ in shielded)
        assert all(replaced > 0 for _, replaced in shielded)
        assert all(replaced == 0 for _, replaced in plain)


def test_the_env_reports_shielded_actions_only_with_the_shield_on(make_env):
    env = make_env(scenario="merge_paper")
    env.reset(seed=0)
    _, _, _, _, infos = env.step({a: IDLE for a in env.agents})
    assert all("shielded" not in i and "applied_action" not in i for i in infos.values())
    env.close()
    env = make_env(scenario="merge_paper", shield=True)
    env.reset(seed=0)
    _, _, _, _, infos = env.step({a: IDLE for a in env.agents})
    assert all(
        isinstance(i["shielded"], bool) and 0 <= i["applied_action"] < N_ACTIONS
        for i in infos.values()
    )
    with pytest.raises(ValueError, match=r"actions\['av_0'\]: expected an integer in 0..4"):
        env.step({a: 7 for a in env.agents})


def test_cli_flags_reach_the_train_config_and_evaluate_follows_the_checkpoint(tmp_path):
    import argparse

    from symco_sumo.commands import build_parser
    from symco_sumo.commands.common import shield_options
    from symco_sumo.commands.train import config_from_args

    parser = build_parser()
    args = parser.parse_args(
        ["train", "--shield", "--shield-margin-m", "3", "--out", str(tmp_path / "r")]
    )
    env = config_from_args(args).env
    assert env.shield is True and env.shield_margin_m == 3.0
    assert (
        config_from_args(parser.parse_args(["train", "--out", str(tmp_path / "r")])).env.shield
        is False
    )
    trained = {"shield": True, "shield_margin_m": 3.0}
    ns = argparse.Namespace
    assert shield_options(ns(shield=None, shield_margin_m=None), trained) == trained
    assert shield_options(ns(shield=False, shield_margin_m=None), trained) == {
        "shield": False,
        "shield_margin_m": 3.0,
    }
    assert shield_options(ns(shield=None, shield_margin_m=1.0), None) == {"shield_margin_m": 1.0}
    assert (
        shield_options(ns(shield=None, shield_margin_m=None), trained | {"observation": "x"})
        == trained
    )


def test_gymnasium_env_takes_the_shield_too():
    import gymnasium as gym

    import symco_sumo  # noqa: F401  (registers symco_sumo/Merge-v0)

    env = gym.make("symco_sumo/Merge-v0", observation="kinematics", shield=True)
    try:
        env.reset(seed=0)
        _, _, _, _, info = env.step(ACCELERATE)
        assert "shielded" in info and "applied_action" in info
    finally:
        env.close()


def test_simulate_and_evaluate_say_when_the_shield_is_on(tmp_path):
    from tests.conftest import run_symco

    for cmd in ("simulate", "evaluate"):
        res = run_symco(
            cmd,
            "--policy",
            "idle",
            "--shield",
            "--episodes",
            "1",
            "--quiet",
            "--out",
            str(tmp_path / cmd),
        )
        assert res.returncode == 0, res.stderr
        assert "shield on (margin 2 m)" in res.stdout
        res = run_symco(
            cmd,
            "--policy",
            "idle",
            "--episodes",
            "1",
            "--quiet",
            "--out",
            str(tmp_path / f"{cmd}_off"),
        )
        assert res.returncode == 0 and "shield on" not in res.stdout
