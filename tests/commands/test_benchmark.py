"""``symco benchmark``: a declared suite for a list of policies, paired on the same seeds,
resumable, in workers; its tables and heat maps, remade by ``symco plot``."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from symco_sumo.benchmark import SUITES, Suite, load_suite
from symco_sumo.errors import ConfigError
from tests.conftest import run_symco

TINY = """
networks = ["merge_paper"]
flows_veh_h_lane = [600, 1800]
av_shares = [0.0, 0.5]
episodes = 2
"""


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY)
    return path


def bench(*args):
    r = run_symco("benchmark", "--quiet", *map(str, args))
    assert r.returncode == 0, r.stderr
    return r


def test_a_suite_for_two_policies_on_the_same_episodes(tiny, tmp_path):
    out = tmp_path / "b"
    bench("--suite", tiny, "--policies", "idle", "cooperative", "--out", out)
    df = pd.read_csv(out / "episodes.csv")
    assert len(df) == 2 * 2 * 2 * 2  # policies x densities x shares x episodes
    for _, cell in df.groupby(["flow_veh_h_lane", "av_share"]):
        assert sorted(cell[cell.policy == "idle"].seed) == sorted(
            cell[cell.policy == "cooperative"].seed
        )
    assert set(df.seed) == {10000, 10001}
    for col in ("hv_min_ttc_s", "hv_hard_brakes", "hv_time_loss_s", "throughput_vph"):
        assert col in df
    paired = pd.read_csv(out / "paired.csv")
    assert list(paired.policy) == ["idle"] and paired.reference.iloc[0] == "cooperative"
    assert paired.pairs.iloc[0] == 8
    # the formation merges where idle AVs do not: a paired difference with its interval
    assert paired.d_merge_failed.iloc[0] > 0
    for name in ("policies.csv", "cells.csv", "networks.csv", "results.md", "timing.csv"):
        assert (out / name).is_file()
    assert (out / "figures" / "heatmap_idle.png").stat().st_size > 1000
    md = (out / "results.md").read_text()
    assert "Paired against `cooperative`" in md and "symco benchmark" in md
    # symco plot remakes the tables from episodes.csv alone
    (out / "results.md").unlink()
    r = run_symco("plot", str(out))
    assert r.returncode == 0, r.stderr
    assert (out / "results.md").read_text() == md


def test_a_rerun_plays_only_what_the_folder_lacks(tiny, tmp_path):
    out = tmp_path / "b"
    bench("--suite", tiny, "--policies", "idle", "--out", out)
    first = pd.read_csv(out / "episodes.csv")
    bench("--suite", tiny, "--policies", "idle", "careful", "--out", out)
    manifest = json.loads((out / "benchmark.json").read_text())
    assert [s["cells"] for s in manifest["sittings"]] == [4, 4]  # careful's cells only
    df = pd.read_csv(out / "episodes.csv")
    assert len(df) == 16
    pd.testing.assert_frame_equal(df[df.policy == "idle"].reset_index(drop=True), first)
    # another suite into the same folder is refused
    other = tmp_path / "other.toml"
    other.write_text(TINY.replace("episodes = 2", "episodes = 3"))
    r = run_symco(
        "benchmark", "--quiet", "--suite", str(other), "--policies", "idle", "--out", str(out)
    )
    assert r.returncode == 2 and "another --out" in r.stderr


def test_workers_play_the_same_episodes(tiny, tmp_path):
    bench("--suite", tiny, "--policies", "cooperative", "--out", tmp_path / "one")
    bench("--suite", tiny, "--policies", "cooperative", "--out", tmp_path / "two", "--workers", "2")
    keys = ["flow_veh_h_lane", "av_share", "seed"]
    a = pd.read_csv(tmp_path / "one" / "episodes.csv").sort_values(keys).reset_index(drop=True)
    b = pd.read_csv(tmp_path / "two" / "episodes.csv").sort_values(keys).reset_index(drop=True)
    pd.testing.assert_frame_equal(a, b)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--suite", "nosuch"], "no shipped suite"),
        (["--policies", "nosuch"], "is no scripted policy"),
        (["--policies", "idle", "idle"], "repeats"),
        (["--policies", "idle", "--reference", "careful"], "is not one of"),
        (["--policies", "sb3:NOPE:x.zip"], "Stable-Baselines3"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, args, message):
    r = run_symco("benchmark", "--out", str(tmp_path / "b"), *args)
    assert r.returncode == 2 and message in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "b").exists()


def test_an_empty_axis_or_a_bad_field_is_refused(tmp_path):
    for text, message in (
        (TINY.replace("av_shares = [0.0, 0.5]", "av_shares = []"), "an empty axis"),
        (TINY.replace("episodes = 2", "episodes = 0"), "episodes"),
        (TINY + "\nspeed = 3\n", "unknown fields"),
        (TINY.replace("[600, 1800]", "[600, 9000]"), "at most"),
    ):
        path = tmp_path / "s.toml"
        path.write_text(text)
        with pytest.raises(ConfigError, match=message):
            load_suite(str(path))
    path.write_text(TINY.replace("av_shares = [0.0, 0.5]", "av_shares = []"))
    r = run_symco(
        "benchmark", "--suite", str(path), "--policies", "idle", "--out", str(tmp_path / "b")
    )
    assert r.returncode == 2 and "empty axis" in r.stderr


def test_an_sb3_policy_that_does_not_fit_the_observation_is_refused(tiny, tmp_path):
    sb3 = pytest.importorskip("stable_baselines3")
    import gymnasium as gym
    import numpy as np

    class Small(gym.Env):
        observation_space = gym.spaces.Box(0, 1, (3,), np.float32)
        action_space = gym.spaces.Discrete(5)

        def reset(self, seed=None, options=None):
            return np.zeros(3, np.float32), {}

        def step(self, action):
            return np.zeros(3, np.float32), 0.0, True, False, {}

    model = sb3.DQN("MlpPolicy", Small(), learning_starts=0, buffer_size=10)
    model.save(tmp_path / "small.zip")
    r = run_symco(
        "benchmark",
        "--suite",
        str(tiny),
        "--policies",
        f"sb3:DQN:{tmp_path / 'small.zip'}",
        "--out",
        str(tmp_path / "b"),
        "--quiet",
    )
    assert r.returncode == 2 and "observes (3,)" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_the_shipped_suites_hold_three_densities_and_three_shares():
    for name in ("standard", "real"):
        s = SUITES[name]
        assert len(s.flows_veh_h_lane) >= 3 and len(s.av_shares) >= 3
    standard = SUITES["standard"].networks
    assert "merge_paper" in standard and any(n.startswith("gen:") for n in standard)
    assert sum("networks/real/" in n for n in standard) == 5
    assert isinstance(SUITES["quick"], Suite)


def test_an_sb3_policy_plays_every_av(tiny, tmp_path):
    sb3 = pytest.importorskip("stable_baselines3")
    import gymnasium as gym

    import symco_sumo  # noqa: F401  (registers symco_sumo/Merge-v0)

    env = gym.make("symco_sumo/Merge-v0")
    model = sb3.DQN(
        "MlpPolicy", env, buffer_size=10, learning_starts=10**6, policy_kwargs={"net_arch": [8]}
    )
    env.close()
    model.save(tmp_path / "dqn.zip")
    out = tmp_path / "b"
    bench(
        "--suite",
        tiny,
        "--policies",
        "idle",
        f"sb3:DQN:{tmp_path / 'dqn.zip'}",
        "--out",
        out,
        "--episodes",
        1,
    )
    df = pd.read_csv(out / "episodes.csv")
    assert sorted(df.policy.unique()) == sorted(["idle", f"sb3:DQN:{tmp_path / 'dqn.zip'}"])
    assert len(df) == 8


def test_ray_local_plays_the_same_episodes(tiny, tmp_path):
    pytest.importorskip("ray")
    import subprocess
    import sys

    bench("--suite", tiny, "--policies", "idle", "--out", tmp_path / "here", "--episodes", 1)
    r = subprocess.run(
        [sys.executable, "-m", "symco_sumo.commands", "benchmark", "--suite", str(tiny),
         "--policies", "idle", "--episodes", "1", "--ray", "local", "--quiet",
         "--out", str(tmp_path / "ray")],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    keys = ["flow_veh_h_lane", "av_share", "seed"]
    a = pd.read_csv(tmp_path / "here" / "episodes.csv").sort_values(keys).reset_index(drop=True)
    b = pd.read_csv(tmp_path / "ray" / "episodes.csv").sort_values(keys).reset_index(drop=True)
    pd.testing.assert_frame_equal(a, b)
    assert (
        json.loads((tmp_path / "ray" / "benchmark.json").read_text())["sittings"][0]["ray"]
        == "local"
    )


def test_a_worker_keeps_torch_to_one_thread():
    import torch

    from symco_sumo.benchmark.contenders import contender
    from symco_sumo.benchmark.runner import play_cell

    cell = {
        "flow_veh_h_lane": 1200.0,
        "av_share": 0.0,
        "randomness": "low",
        "ramp_flow_veh_h": 300.0,
    }
    before = torch.get_num_threads()
    try:
        rows, _ = play_cell(
            contender("idle"),
            "merge_paper",
            cell | {"network": "merge_paper"},
            1,
            10000,
            False,
            True,
        )
        assert torch.get_num_threads() == 1 and len(rows) == 1
    finally:
        torch.set_num_threads(before)
