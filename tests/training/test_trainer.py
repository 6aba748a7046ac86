"""End-to-end: a tiny-budget `symco train` + `symco evaluate`, resume, bad configs."""

import json

import pandas as pd
import pytest

from symco_sumo.errors import CheckpointError, ConfigError
from symco_sumo.training import TrainConfig
from tests.conftest import run_symco


def symco(*args):
    return run_symco(*args)


def test_train_evaluate_and_resume(tmp_path):
    run = tmp_path / "run"
    r = symco(
        "train",
        "--schedule",
        "semi-sequential",
        "--episodes",
        3,
        "--phase-episodes",
        2,
        "--checkpoint-every",
        2,
        "--collision-reward",
        -20,
        "--reward-scale",
        0.1,
        "--out",
        run,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    for f in (
        "config.json",
        "train_log.csv",
        "checkpoint.pt",
        "policy.pt",
        "disseminated.pt",
        "trainer_state.json",
    ):
        assert (run / f).exists(), f
    import torch

    from symco_sumo.training import policy_file

    assert policy_file(run).name == "disseminated.pt"  # semi-sequential deploys w-
    assert policy_file(run, "latest").name == "policy.pt"
    frozen = torch.load(run / "checkpoint.pt", weights_only=True)["trainer"][
        "frozen"
    ]  # w- in the checkpoint
    deployed = torch.load(run / "disseminated.pt", weights_only=True)["q"]
    assert all(torch.equal(frozen[k], deployed[k]) for k in frozen)
    manifest = json.loads((run / "config.json").read_text())
    reward = manifest["config"]["env"]["reward"]
    assert (reward["lambda_e"], reward["lambda_c"], reward["lambda_s"]) == (
        1,
        1,
        1,
    ) and "torch" in manifest["versions"]
    assert reward["w_collision"] == -20 and manifest["config"]["dqn"]["reward_scale"] == 0.1
    assert json.loads((run / "trainer_state.json").read_text())["status"] == "complete"
    assert len(pd.read_csv(run / "train_log.csv")) == 3
    # a second train into the same directory without --resume is refused
    r = symco("train", "--episodes", 3, "--out", run, "--quiet")
    assert r.returncode == 2 and "--resume" in r.stderr and "Traceback" not in r.stderr
    r = symco("train", "--episodes", 5, "--out", run, "--resume", "--quiet")
    assert r.returncode == 0, r.stderr
    log = pd.read_csv(run / "train_log.csv")
    assert list(log["episode"]) == [0, 1, 2, 3, 4]  # nothing lost, nothing repeated
    assert json.loads((run / "trainer_state.json").read_text())["episode"] == 5

    out = tmp_path / "eval"
    r = symco(
        "evaluate",
        "--checkpoint",
        run,
        "--weights",
        "latest",
        "--episodes",
        2,
        "--randomness",
        "high",
        "--out",
        out,
        "--quiet",
    )
    assert r.returncode == 0 and "policy.pt" in r.stdout, r.stderr
    r = symco(
        "evaluate",
        "--checkpoint",
        run,
        "--episodes",
        2,
        "--randomness",
        "high",
        "--out",
        out,
        "--quiet",
    )
    assert "disseminated.pt" in r.stdout
    assert r.returncode == 0, r.stderr
    assert len(pd.read_csv(out / "episodes.csv")) == 2
    summary = pd.read_csv(out / "summary.csv")
    assert {"crashed %", "merge failed %", "distance travelled m"} <= set(summary["metric"])
    assert {"ci95_low", "ci95_high"} <= set(summary.columns)


def test_evaluate_scripted_and_bad_inputs(tmp_path):
    r = symco("evaluate", "--policy", "idle", "--episodes", 2, "--out", tmp_path / "e", "--quiet")
    assert r.returncode == 0, r.stderr
    r = symco("evaluate", "--checkpoint", tmp_path / "none.pt", "--out", tmp_path / "x")
    assert r.returncode == 2 and "none.pt" in r.stderr and "Traceback" not in r.stderr
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"episodes": -4}))
    r = symco("train", "--config", bad, "--out", tmp_path / "y")
    assert r.returncode == 2 and "episodes" in r.stderr and "Traceback" not in r.stderr


def test_config_validation():
    with pytest.raises(ConfigError, match="schedule"):
        TrainConfig(schedule="chaotic")
    with pytest.raises(ConfigError, match="unknown fields"):
        TrainConfig.from_dict({"episods": 3})
    assert TrainConfig.preset("paper").episodes == 15_000


def test_resumed_run_equals_uninterrupted_run(tmp_path):
    """Train 4 episodes straight vs 2 + resume 2 (same seed): identical parameters."""
    import torch

    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer

    cfg = TrainConfig(
        episodes=4,
        phase_episodes=2,
        checkpoint_every=2,
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu"),
    )
    Trainer(cfg, tmp_path / "a", progress=False).run()
    Trainer(
        TrainConfig.from_dict(cfg.to_dict() | {"episodes": 2}), tmp_path / "b", progress=False
    ).run()
    Trainer(cfg, tmp_path / "b", resume=True, progress=False).run()
    a = torch.load(tmp_path / "a" / "policy.pt", weights_only=True)
    b = torch.load(tmp_path / "b" / "policy.pt", weights_only=True)
    qa, qb = a["q"], b["q"]
    assert a["steps"] == b["steps"] and a["grad_steps"] == b["grad_steps"] > 0
    assert all(torch.equal(qa[k], qb[k]) for k in qa)


@pytest.mark.parametrize("pool", ["processes", "ray"])
def test_parallel_rollouts_feed_one_learner(tmp_path, pool):
    """Two rollout workers (spawned processes, or Ray actors in local mode) through the
    same code path as one; the run is the same whichever worker plays an episode."""
    from symco_sumo.training import Trainer

    if pool == "ray":
        pytest.importorskip("ray")
    cfg = TrainConfig(
        episodes=4,
        workers=2,
        ray="local" if pool == "ray" else None,
        schedule="simultaneous",
        checkpoint_every=2,
    )
    result = Trainer(cfg, tmp_path / "run", progress=False).run()
    assert result["episodes"] == 4 and not result["interrupted"]
    log = pd.read_csv(tmp_path / "run" / "train_log.csv")
    assert list(log["episode"]) == [0, 1, 2, 3]
    serial = TrainConfig.from_dict(cfg.to_dict() | {"workers": 1, "ray": None})
    Trainer(serial, tmp_path / "serial", progress=False).run()
    log1 = pd.read_csv(tmp_path / "serial" / "train_log.csv")
    # the learner sees the same transitions in the same order only when the schedule of
    # weights matches; per-episode outcomes with weights fixed before learning starts match
    assert list(log1["transitions"])[:2] == list(log["transitions"])[:2]


def test_reward_overrides_reach_the_env():
    cfg = TrainConfig().with_changes(
        {"env": {"reward": {"lambda_s": 0.5, "merge_reward": 10.0, "w_collision": -50.0}}}
    )
    reward = cfg.env.reward
    assert (reward.lambda_e, reward.lambda_c, reward.lambda_s, reward.merge_reward) == (
        1.0,
        1.0,
        0.5,
        10.0,
    )
    assert reward.w_collision == -50.0
    assert TrainConfig().env.reward.w_collision == -5.0
    assert TrainConfig.from_dict({}) == TrainConfig()
    with pytest.raises(ConfigError, match="merge_reward"):
        TrainConfig().with_changes({"env": {"reward": {"merge_reward": "big"}}})
    with pytest.raises(ConfigError, match="unknown fields"):
        TrainConfig.from_dict(
            {"setting": "C"}
        )  # the flat layout of the first run directories is gone
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg


def test_validation_keeps_the_best_network(tmp_path):
    """validate_every: validation rows are logged, best.pt holds the best-scoring network
    (its record is the minimum of the log), `auto` deploys it, resume keeps the record."""
    import torch

    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer, policy_file, validation_score

    cfg = TrainConfig(
        episodes=4,
        phase_episodes=1,
        checkpoint_every=2,
        validate_every=1,
        validate_episodes=2,
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu"),
    )
    Trainer(
        TrainConfig.from_dict(cfg.to_dict() | {"episodes": 2}), tmp_path / "run", progress=False
    ).run()
    Trainer(cfg, tmp_path / "run", resume=True, progress=False).run()
    vlog = pd.read_csv(tmp_path / "run" / "validation_log.csv")
    assert list(vlog["episode"]) == [1, 2, 3, 4] and (vlog["episodes"] == 2).all()
    best = json.loads((tmp_path / "run" / "best.json").read_text())
    keys = [
        (c + f, -d)
        for c, f, d in zip(
            vlog["crashed"], vlog["merge_failed"], vlog["distance_travelled_m"], strict=True
        )
    ]
    assert tuple(best["score"]) == min(keys)
    first_best = vlog.iloc[keys.index(min(keys))]["episode"]
    assert best["episode"] == first_best  # ties keep the earlier network
    assert policy_file(tmp_path / "run").name == "best.pt"
    state = torch.load(tmp_path / "run" / "best.pt", weights_only=True)
    assert set(state["q"]) == set(
        torch.load(tmp_path / "run" / "policy.pt", weights_only=True)["q"]
    )
    # best.pt is the learner as it was at the chosen check: its transition count is the
    # log's after the episode that ended just before that check
    log = pd.read_csv(tmp_path / "run" / "train_log.csv")
    assert state["steps"] == int(
        log.loc[log["episode"] == best["episode"] - 1, "transitions"].iloc[0]
    )
    metrics = [
        {"crashed": True, "merge_failed": True, "distance_travelled_m": 10.0},
        {"crashed": False, "merge_failed": False, "distance_travelled_m": 30.0},
    ]
    assert validation_score(metrics) == (1.0, -20.0)
    with pytest.raises(ConfigError, match="validate_every"):
        TrainConfig(validate_every=-1)


def test_weights_choice_must_exist(tmp_path):
    from symco_sumo.training import policy_file

    (tmp_path / "policy.pt").write_bytes(b"")
    assert policy_file(tmp_path).name == "policy.pt"
    with pytest.raises(CheckpointError, match="best.pt"):
        policy_file(tmp_path, "best")


def test_time_limit_stops_with_a_checkpoint_and_resumes(tmp_path):
    from symco_sumo.training import Trainer

    cfg = TrainConfig(episodes=2, checkpoint_every=1, validate_every=0)
    result = Trainer(cfg, tmp_path / "run", progress=False, time_limit_s=0.0).run()
    assert result["interrupted"] and result["episodes"] == 0
    assert (tmp_path / "run" / "checkpoint.pt").exists()
    result = Trainer(cfg, tmp_path / "run", resume=True, progress=False).run()
    assert result["episodes"] == 2 and not result["interrupted"]
    assert list(pd.read_csv(tmp_path / "run" / "train_log.csv")["episode"]) == [0, 1]


def test_a_positive_time_limit_counts_from_the_training_loop(tmp_path):
    """Setting up the simulations takes longer than 50 ms (SUMO, the network); the limit
    starts after it, so a 50 ms limit still trains the first episode (counted from the
    start of ``run`` it trained none)."""
    from symco_sumo.training import Trainer

    cfg = TrainConfig(episodes=2, checkpoint_every=1, validate_every=0)
    result = Trainer(cfg, tmp_path / "run", progress=False, time_limit_s=0.05).run()
    assert result["interrupted"] and result["episodes"] == 1


@pytest.mark.parametrize("observation", ["velocity_map", "occupancy_grid", "kinematics"])
def test_each_observation_kind_trains(tmp_path, observation):
    """`symco train --observation KIND` trains 3 episodes; the network fits the observation
    (conv3d for VelocityMaps, mlp for the grid and the table) and gradient steps happen."""
    import torch

    from symco_sumo.agents.dqn import DQNConfig

    run = tmp_path / observation
    small = TrainConfig(
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8), validate_every=0
    )
    (tmp_path / "small.json").write_text(json.dumps(small.to_dict()))
    r = symco(
        "train",
        "--config",
        tmp_path / "small.json",
        "--observation",
        observation,
        "--episodes",
        3,
        "--out",
        run,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    cfg = TrainConfig.from_dict(json.loads((run / "config.json").read_text())["config"])
    assert cfg.env.observation.kind == observation
    assert cfg.dqn.network == ("conv3d" if observation == "velocity_map" else "mlp")
    state = torch.load(run / "checkpoint.pt", weights_only=True)
    assert state["steps"] > cfg.dqn.learning_starts and state["grad_steps"] > 0
    assert len(pd.read_csv(run / "train_log.csv")) == 3
    out = tmp_path / "eval"
    r = symco("evaluate", "--checkpoint", run, "--episodes", 1, "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr


def test_a_network_that_does_not_fit_the_observation_is_refused():
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.config import EnvConfig

    with pytest.raises(ConfigError, match="does not fit the kinematics"):
        TrainConfig(env=EnvConfig(observation="kinematics"), dqn=DQNConfig.cpu())


def test_two_runs_with_one_seed_give_identical_train_logs(tmp_path):
    """Reproducible from the seed: the same config trained twice logs the same episodes,
    returns, losses and counters (wall time aside)."""
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer

    cfg = TrainConfig(
        episodes=3,
        checkpoint_every=3,
        validate_every=0,
        schedule="simultaneous",
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu"),
    )
    for name in ("a", "b"):
        Trainer(cfg, tmp_path / name, progress=False).run()
    a, b = (pd.read_csv(tmp_path / n / "train_log.csv").drop(columns="wall_s") for n in ("a", "b"))
    assert a["grad_steps"].iloc[-1] > 0 and a.equals(b)


def test_timing_says_where_the_wall_time_went(tmp_path):
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer

    cfg = TrainConfig(
        episodes=2,
        checkpoint_every=2,
        validate_every=2,
        validate_episodes=1,
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu"),
    )
    Trainer(cfg, tmp_path / "run", progress=False).run()
    timing = json.loads((tmp_path / "run" / "timing.json").read_text())
    assert timing["episodes"] == 2 and timing["env_steps"] >= 2 and timing["grad_steps"] > 0
    for key in ("collect_s", "env_s", "act_s", "learn_s", "validate_s"):
        assert timing[key] > 0, key
    assert (
        timing["env_s"] + timing["act_s"] <= timing["collect_s"] * 1.05 + 0.05
    )  # in process: inside collect


def test_fractional_updates_spread_gradient_steps_over_transitions(tmp_path):
    """updates_per_step 0.25: after n stored transitions the learner has taken
    floor(n / 4) minus the steps skipped before learning_starts."""
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer

    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu")
    cfg = TrainConfig(
        episodes=3,
        checkpoint_every=3,
        validate_every=0,
        schedule="simultaneous",
        updates_per_step=0.25,
        dqn=dqn,
    )
    Trainer(cfg, tmp_path / "quarter", progress=False).run()
    log = pd.read_csv(tmp_path / "quarter" / "train_log.csv")
    n = int(log["transitions"].iloc[-1])
    # transitions 8.. (ready) take a step when their index is a multiple of 4
    assert int(log["grad_steps"].iloc[-1]) == sum(1 for k in range(8, n + 1) if k % 4 == 0) > 0
    Trainer(cfg.replace(updates_per_step=2), tmp_path / "two", progress=False).run()
    log2 = pd.read_csv(tmp_path / "two" / "train_log.csv")
    assert int(log2["grad_steps"].iloc[-1]) == 2 * (int(log2["transitions"].iloc[-1]) - 7)
    for bad in (-1, float("nan"), True, "1"):
        with pytest.raises(ConfigError, match="updates_per_step"):
            TrainConfig(updates_per_step=bad)


def test_training_and_validation_cycle_through_randomness_levels(tmp_path):
    """train_randomness: episode e plays levels[e % n]; validate_randomness: every check
    plays its episodes at each level and logs each level's rates."""
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer

    cfg = TrainConfig(
        episodes=2,
        checkpoint_every=2,
        validate_every=2,
        validate_episodes=2,
        schedule="simultaneous",
        train_randomness=("low", "high"),
        validate_randomness="low,high".split(","),
        dqn=DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu"),
    )
    assert cfg.train_randomness == (1.0, 4.0) and cfg.validation_levels == (1.0, 4.0)
    assert [cfg.episode_randomness(e) for e in range(3)] == [1.0, 4.0, 1.0]
    assert TrainConfig().episode_randomness(7) == 1.0 and TrainConfig().validation_levels == (1.0,)
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg
    Trainer(cfg, tmp_path / "run", progress=False).run()
    vlog = pd.read_csv(tmp_path / "run" / "validation_log.csv")
    assert int(vlog["episodes"].iloc[0]) == 4
    for col in ("crashed_low", "merge_failed_low", "crashed_high", "merge_failed_high"):
        assert col in vlog
    assert vlog["crashed"].iloc[0] == pytest.approx(
        (vlog["crashed_low"] + vlog["crashed_high"]).iloc[0] / 2
    )
    with pytest.raises(ConfigError, match="train_randomness"):
        TrainConfig(train_randomness=("low", "extreme"))


def test_train_cli_takes_the_recipe_options(tmp_path):
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args

    args = build_parser().parse_args(
        [
            "train",
            "--out",
            str(tmp_path / "r"),
            "--updates-per-step",
            "0.25",
            "--network-width",
            "0.5",
            "--train-randomness",
            "low,medium,high",
            "--validate-randomness",
            "low,high",
            "--n-step",
            "3",
            "--target-tau",
            "0.005",
            "--dueling",
            "--schedule",
            "simultaneous",
            "--lr",
            "1e-4",
            "--lr-warmup-steps",
            "500",
            "--learning-starts",
            "1000",
            "--lr-end",
            "1e-5",
            "--lr-decay-steps",
            "20000",
        ]
    )
    cfg = config_from_args(args)
    assert cfg.dqn.lr_warmup_steps == 500 and cfg.dqn.learning_starts == 1000
    assert cfg.dqn.lr_end == 1e-5 and cfg.dqn.lr_decay_steps == 20000
    r = symco("train", "--out", tmp_path / "bad_lr", "--lr-end", "1e-5")
    assert r.returncode == 2 and "lr_decay_steps" in r.stderr and not (tmp_path / "bad_lr").exists()
    assert cfg.updates_per_step == 0.25 and cfg.dqn.network_width == 0.5
    assert cfg.dqn.lr == 1e-4
    assert cfg.dqn.n_step == 3 and cfg.dqn.target_tau == 0.005 and cfg.dqn.dueling
    assert cfg.train_randomness == (1.0, 2.0, 4.0) and cfg.validate_randomness == (1.0, 4.0)
    r = symco(
        "train", "--out", tmp_path / "bad_ls", "--learning-starts", "99999"
    )  # > the replay's 50,000
    assert r.returncode == 2 and "learning_starts" in r.stderr and "50000" in r.stderr
    r = symco("train", "--out", tmp_path / "bad", "--train-randomness", "low,wild")
    assert r.returncode == 2 and "Traceback" not in r.stderr and "wild" in r.stderr
    cfg = config_from_args(
        build_parser().parse_args(["train", "--out", str(tmp_path / "h"), "--history", "3"])
    )
    assert cfg.env.observation.stack_shape == (4, 3, 64, 16)
    r = symco("train", "--out", tmp_path / "bad_h", "--observation", "kinematics", "--history", "5")
    assert r.returncode == 2 and "--history" in r.stderr and not (tmp_path / "bad_h").exists()
    cfg = config_from_args(
        build_parser().parse_args(
            ["train", "--out", str(tmp_path / "v"), "--speed-channel", "--ramp-layout-value", "0.5"]
        )
    )
    assert cfg.env.observation.speed_channel and cfg.env.observation.stack_shape == (5, 5, 64, 16)
    assert cfg.env.observation.ramp_layout_value == 0.5
    r = symco("train", "--out", tmp_path / "bad_r", "--ramp-layout-value", "0")
    assert r.returncode == 2 and "ramp_layout_value" in r.stderr and "Traceback" not in r.stderr
    r = symco(
        "train", "--out", tmp_path / "bad_v", "--observation", "kinematics", "--speed-channel"
    )
    assert r.returncode == 2 and "--speed-channel" in r.stderr and not (tmp_path / "bad_v").exists()


def test_paper_preset_maps_the_papers_iterations_onto_its_episodes():
    """720,000 gradient steps over 15,000 full episodes of 4 AVs x 18 policy steps, with the
    DQN variant and schedule that learn here (docs/training.md names each deviation)."""
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.training.config import PAPER_ITERATIONS

    cfg = TrainConfig.preset("paper")
    env = MergeParallelEnv(cfg.env.replace(observation="kinematics"))  # the network's 18 s
    per_episode = cfg.env.traffic.n_avs * env.max_policy_steps
    env.close()
    assert cfg.episodes * per_episode * cfg.updates_per_step == pytest.approx(PAPER_ITERATIONS)
    assert cfg.schedule == "simultaneous" and cfg.dqn.double_dqn and cfg.dqn.loss == "huber"
    assert cfg.env.observation.stack_shape == (4, 10, 512, 64) and cfg.dqn.batch_size == 32


def test_warm_start_begins_from_the_given_weights(tmp_path):
    """init_from: a new run's online and target networks start from another run's weights
    (a deployed fp16 model too); counters and exploration start fresh; another width is
    refused naming the file, and nothing is left behind."""
    import torch

    from symco_sumo.agents.dqn import DQNAgent, DQNConfig
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args
    from symco_sumo.training import Trainer

    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu", network_width=0.5)
    cfg = TrainConfig(
        episodes=1, checkpoint_every=1, validate_every=0, schedule="simultaneous", dqn=dqn
    )
    Trainer(cfg, tmp_path / "src", progress=False).run()
    source = DQNAgent.load(tmp_path / "src" / "policy.pt")
    deployed = tmp_path / "deployed.pt"
    torch.save(source.deployable_state(half=True), deployed)
    # no gradient step in the new run: its weights are the warm start's, as saved
    Trainer(
        cfg.replace(init_from=str(deployed), updates_per_step=0), tmp_path / "warm", progress=False
    ).run()
    warm = DQNAgent.load(tmp_path / "warm" / "checkpoint.pt")
    for name, w in source.q_network.state_dict().items():
        assert torch.equal(warm.q_network.state_dict()[name], w.half().float()), name
        assert torch.equal(warm.target_network.state_dict()[name], w.half().float()), name
    assert warm.grad_steps == 0 and 0 < warm.steps <= source.steps + 100
    with pytest.raises(CheckpointError, match="deployed.pt.*network_width 0.5"):
        Trainer(
            cfg.replace(init_from=str(deployed), dqn=dqn.replace(network_width=1.0)),
            tmp_path / "wide",
            progress=False,
        ).run()
    assert not (tmp_path / "wide").exists()
    # the command line: a run directory means its deployable weights; epsilon is settable
    args = build_parser().parse_args(
        [
            "train",
            "--out",
            str(tmp_path / "r"),
            "--init-from",
            str(tmp_path / "src"),
            "--eps-start",
            "0.2",
            "--eps-end",
            "0.05",
            "--eps-decay-steps",
            "500",
        ]
    )
    got = config_from_args(args)
    assert got.init_from == str(tmp_path / "src" / "policy.pt")
    assert (got.dqn.eps_start, got.dqn.eps_end, got.dqn.eps_decay_steps) == (0.2, 0.05, 500)
    assert TrainConfig.from_dict(got.to_dict()) == got
    r = symco("train", "--out", tmp_path / "bad", "--eps-end", "1.5")
    assert r.returncode == 2 and "Traceback" not in r.stderr and "[0, 1]" in r.stderr


def test_a_dueling_n_step_polyak_learner_trains_through_the_rollout_workers(tmp_path):
    """The workers act with the learner's network, dueling head included."""
    from symco_sumo.agents.dqn import DQNAgent, DQNConfig
    from symco_sumo.training import Trainer

    dqn = DQNConfig.cpu().replace(
        learning_starts=8,
        batch_size=8,
        device="cpu",
        network_width=0.25,
        dueling=True,
        n_step=3,
        target_tau=0.01,
    )
    cfg = TrainConfig(
        episodes=2,
        checkpoint_every=2,
        validate_every=2,
        validate_episodes=1,
        schedule="simultaneous",
        dqn=dqn,
    )
    Trainer(cfg, tmp_path / "run", progress=False).run()
    agent = DQNAgent.load(tmp_path / "run" / "best.pt")
    assert agent.q_network.dueling and agent.grad_steps > 0 and agent.config.n_step == 3


def test_keep_every_keeps_the_network_of_those_checkpoints(tmp_path):
    """keep_every 2 with a checkpoint every episode: policies/policy_000002.pt and _000004.pt,
    each the network policy.pt held at that checkpoint (the last equals policy.pt); a fresh
    start in a directory without a checkpoint clears them with the other run files; a
    keep_every that is no multiple of checkpoint_every is refused."""
    import torch

    from symco_sumo.agents.dqn import DQNAgent, DQNConfig
    from symco_sumo.errors import ConfigError
    from symco_sumo.training import Trainer
    from symco_sumo.training.config import TrainConfig

    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu", network="mlp")
    env = TrainConfig().env.replace(observation="kinematics")
    cfg = TrainConfig(
        episodes=4,
        checkpoint_every=1,
        keep_every=2,
        validate_every=0,
        schedule="simultaneous",
        dqn=dqn,
        env=env,
    )
    out = tmp_path / "run"
    Trainer(cfg, out, progress=False).run()
    kept = sorted(p.name for p in (out / "policies").iterdir())
    assert kept == ["policy_000002.pt", "policy_000004.pt"]
    last, latest = DQNAgent.load(out / "policies" / kept[-1]), DQNAgent.load(out / "policy.pt")
    first = DQNAgent.load(out / "policies" / kept[0])
    a, b, c = (x.q_network.state_dict() for x in (last, latest, first))
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert not all(torch.equal(a[k], c[k]) for k in a)  # gradient steps between episodes 2 and 4
    (
        out / "checkpoint.pt"
    ).unlink()  # as if no start had checkpointed: a fresh start clears the run files
    Trainer(cfg.replace(keep_every=0), out, progress=False).run()
    assert not (out / "policies").exists()
    with pytest.raises(ConfigError, match="keep_every"):
        TrainConfig(checkpoint_every=50, keep_every=75)


def test_evaluate_reads_a_kept_policys_run_config_and_refuses_a_stray_file(tmp_path):
    """`symco evaluate` on OUT/policies/policy_<episode>.pt observes as the run did (its
    config.json one folder up: here kinematics, where the default is a VelocityMap); the same
    file copied out of the run is a one-line error naming it and both shapes."""
    import shutil

    out = tmp_path / "run"
    r = symco(
        "train",
        "--observation",
        "kinematics",
        "--schedule",
        "simultaneous",
        "--episodes",
        "2",
        "--checkpoint-every",
        "1",
        "--keep-every",
        "2",
        "--validate-every",
        "0",
        "--quiet",
        "--out",
        out,
    )
    assert r.returncode == 0, r.stderr
    kept = out / "policies" / "policy_000002.pt"
    r = symco(
        "evaluate", "--checkpoint", kept, "--episodes", "2", "--quiet", "--out", tmp_path / "ev"
    )
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "ev" / "summary.csv").exists()
    stray = tmp_path / "stray.pt"
    shutil.copy(kept, stray)
    r = symco(
        "evaluate", "--checkpoint", stray, "--episodes", "2", "--quiet", "--out", tmp_path / "ev2"
    )
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert str(stray) in r.stderr and "observes" in r.stderr and not (tmp_path / "ev2").exists()


def test_removed_options_read_at_their_old_defaults_and_refused_otherwise():
    """Configs saved before the options that did not pay were removed (the shipped models'
    among them) still load; one that used such an option is refused, naming the commit."""
    from symco_sumo.agents.config import DQNConfig

    old = TrainConfig().to_dict() | {"demo_every": 0, "explorers": 0, "crash_terminal": "all"}
    old["dqn"] = old["dqn"] | {
        "value_init": False,
        "return_bound": 0.0,
        "demo_margin_weight": 0.0,
        "demo_margin": 5.0,
    }
    assert TrainConfig.from_dict(old) == TrainConfig()
    with pytest.raises(
        ConfigError, match=r"TrainConfig.explorers: removed after commit bf3fda1.*sets it to 2"
    ):
        TrainConfig.from_dict(old | {"explorers": 2})
    with pytest.raises(ConfigError, match="DQNConfig.return_bound: removed"):
        DQNConfig.from_dict(old["dqn"] | {"return_bound": 1.0})
    r = symco("train", "--out", "unused", "--explorers", "1")
    assert r.returncode == 2 and "--explorers" in r.stderr


def test_train_in_demand_mode(tmp_path):
    run = tmp_path / "run"
    r = symco(
        "train",
        "--demand",
        "flow",
        "--flow",
        900,
        "--av-share",
        0.1,
        "--episodes",
        1,
        "--out",
        run,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    traffic = json.loads((run / "config.json").read_text())["config"]["env"]["traffic"]
    assert (traffic["demand"], traffic["flow_veh_h_lane"], traffic["av_share"]) == (
        "flow",
        900,
        0.1,
    )
    log = pd.read_csv(run / "train_log.csv")
    assert len(log) == 1
