"""Demand-mode training over several densities: ``--train-flows`` and ``reset(options={"flow"})``."""

import pytest

from symco_sumo.config import EnvConfig, TrafficConfig
from symco_sumo.errors import ConfigError
from symco_sumo.training import TrainConfig
from tests.conftest import run_symco

DEMAND = TrafficConfig(demand="flow", flow_veh_h_lane=1200.0, av_share=0.25)


def test_a_reset_option_sets_the_episodes_flow():
    from symco_sumo.environment import MergeParallelEnv

    env = MergeParallelEnv(EnvConfig(traffic=DEMAND))
    try:
        counts = {}
        for flow in (600.0, 1800.0):
            env.reset(seed=3, options={"flow": flow})
            for _ in range(3):
                env.step({a: 1 for a in env.agents})
            counts[flow] = len(env.snapshot.ids)
        assert counts[1800.0] > counts[600.0]
        env.reset(seed=3)  # without the option: the config's own flow again
        for bad in (0, -5.0, "fast", True):
            with pytest.raises(ConfigError, match="flow"):
                env.reset(seed=3, options={"flow": bad})
    finally:
        env.close()
    platoon = MergeParallelEnv(EnvConfig())
    try:
        with pytest.raises(ConfigError, match="demand 'flow'"):
            platoon.reset(seed=0, options={"flow": 600.0})
    finally:
        platoon.close()


def test_training_episodes_cycle_through_the_flows():
    cfg = TrainConfig(env=EnvConfig(traffic=DEMAND), train_flows=(600, 1200, 1800))
    assert [cfg.episode_flow(e) for e in range(4)] == [600.0, 1200.0, 1800.0, 600.0]
    assert TrainConfig().episode_flow(5) is None
    with pytest.raises(ConfigError, match="demand mode"):
        TrainConfig(train_flows=(600,))
    for bad in ((0,), (float("nan"),), "600", (True,)):
        with pytest.raises(ConfigError, match="train_flows"):
            TrainConfig(env=EnvConfig(traffic=DEMAND), train_flows=bad)


def test_train_cli_cycles_the_flows(tmp_path):
    run = tmp_path / "run"
    r = run_symco(
        "train", "--scenario", "merge_paper", "--demand", "flow", "--train-flows", "600,1800",
        "--episodes", "2", "--learning-starts", "16", "--validate-every", "0", "--quiet",
        "--out", str(run),
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    import json

    saved = json.loads((run / "config.json").read_text())
    assert saved.get("config", saved)["train_flows"] == [600.0, 1800.0]
    for args, msg in (
        (["--train-flows", "600,x"], "comma-separated flows"),
        (["--train-flows", "600"], "demand mode"),
    ):
        bad = run_symco("train", *args, "--episodes", "1", "--out", str(tmp_path / "bad"))
        assert bad.returncode == 2 and msg in bad.stderr, bad.stderr
        assert not (tmp_path / "bad").exists()
