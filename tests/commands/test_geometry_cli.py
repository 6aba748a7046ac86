"""Networks that are not ours, through the `symco` command: they run, or they are
refused with one line (exit status 2, no traceback)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from tests.conftest import NETS, run_symco
from tests.sim.netbuild import merge_net


def symco(*args):
    return run_symco(*args)


@pytest.fixture(scope="module")
def nets(tmp_path_factory):
    root = tmp_path_factory.mktemp("cli_nets")
    return {
        "slow_ramp": merge_net(root, "slow_ramp", ramp_speed_mps=22.22),
        "ramp2": merge_net(root, "ramp2", ramp_lanes=2, accel_lanes=2),
        "stub": merge_net(root, "stub", ramp_len_m=40.0),
    }


def test_scenarios_lists_the_third_network():
    r = symco("scenarios")
    assert r.returncode == 0, r.stderr
    row = next(line for line in r.stdout.splitlines() if line.startswith("merge_curve"))
    assert "ramp:exit-9" in row and " 2 " in row and "201.3" in row


def test_slow_and_two_lane_ramps_simulate(tmp_path, nets):
    """The 80 km/h ramp used to stop SUMO at t = 0; the two-lane ramp used to crash every
    idle episode at ~8 s."""
    for name in ("slow_ramp", "ramp2"):
        out = tmp_path / name
        r = symco(
            "simulate",
            "--net",
            nets[name],
            "--policy",
            "idle",
            "--episodes",
            2,
            "--out",
            out,
            "--quiet",
        )
        assert r.returncode == 0, r.stderr
        df = pd.read_csv(out / "episodes.csv")
        assert len(df) == 2 and not df["crashed"].any()


def _refused(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    for needle in needles:
        assert needle in r.stderr, r.stderr


def test_contradictions_and_short_episodes_are_one_line(tmp_path, nets):
    out = tmp_path / "out"
    _refused(
        symco("simulate", "--net", nets["ramp2"], "--ramp-edge", "main_in", "--out", out),
        "ramp edge 'main_in' is an edge of the main road",
        "expected an on-ramp (r1)",
    )
    _refused(
        symco("simulate", "--episode-seconds", 3, "--episodes", 1, "--out", out, "--quiet"),
        "EnvConfig.episode_s: 3 s ends before the mission vehicle reaches the merge point of "
        "merge_paper.net.xml (at 3.7 s",
        "expected more than 3.7 s, or leave it unset (18 s",
    )
    assert not (out / "episodes.csv").exists()
    # a ramp too short for the mission's approach at t = 0 is played: it enters later
    r = symco("simulate", "--net", nets["stub"], "--episodes", 1, "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr


def test_a_platoon_speed_no_vehicle_can_drive_is_refused(tmp_path):
    r = symco("simulate", "--platoon-speed", "60", "--episodes", "1", "--out", tmp_path, "--quiet")
    assert r.returncode == 2 and "platoon_speed_mps: expected <= 35" in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_a_policy_trained_on_one_network_is_evaluated_on_another(tmp_path):
    run = tmp_path / "run"
    r = symco("train", "--episodes", "1", "--validate-every", "0", "--out", run, "--quiet")
    assert r.returncode == 0, r.stderr
    for where in (["--scenario", "merge_curve"], ["--net", str(NETS["merge_2lane"])]):
        out = tmp_path / Path(where[1]).name
        r = symco(
            "evaluate", "--checkpoint", run, *where, "--episodes", "2", "--out", out, "--quiet"
        )
        assert r.returncode == 0, r.stderr
        assert len(pd.read_csv(out / "episodes.csv")) == 2


def test_a_shipped_model_file_carries_its_training_config(tmp_path):
    """models/NAME.pt needs no run directory: evaluate reads the observation it was
    trained on from the file itself (here kinematics + mlp, not the default VelocityMap)."""
    import torch

    from symco_sumo.agents.dqn import DQNAgent, DQNConfig
    from symco_sumo.config import EnvConfig
    from symco_sumo.training import TrainConfig

    cfg = TrainConfig(
        env=EnvConfig(observation="kinematics"), dqn=DQNConfig.cpu().replace(network="mlp")
    )
    agent = DQNAgent(cfg.dqn, (1, 1, 16, 8), 5, seed=0, obs_dtype="float32", quantize_obs=False)
    torch.save(agent.deployable_state() | {"train_config": cfg.to_dict()}, tmp_path / "model.pt")
    r = symco(
        "evaluate",
        "--checkpoint",
        tmp_path / "model.pt",
        "--episodes",
        "1",
        "--out",
        tmp_path / "e",
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
