"""Imitation (DAgger): a scripted teacher labels the states the AVs reach; the network learns
the labels with the cross-entropy loss."""

import numpy as np
import pandas as pd
import pytest

from symco_sumo.agents.dqn import DQNAgent, DQNConfig
from symco_sumo.config import EnvConfig
from symco_sumo.errors import ConfigError
from symco_sumo.observe.config import VelocityMapConfig
from symco_sumo.training import TrainConfig
from symco_sumo.training.worker import EpisodeJob, RolloutWorker, WorkerSpec
from tests.conftest import run_symco

ENV = EnvConfig(observation=VelocityMapConfig.cpu(dtype="uint8"))


def _worker(teacher="cooperative", env=ENV):
    from symco_sumo.agents.networks import make_network, stack_shape
    from symco_sumo.environment import MergeParallelEnv

    probe = MergeParallelEnv(env)
    shape = probe.observation_space(probe.possible_agents[0]).shape
    n_actions = probe.action_space(probe.possible_agents[0]).n
    probe.close()
    spec = WorkerSpec(env.to_dict(), "conv3d", tuple(shape), n_actions, 0, 0.5, teacher=teacher)
    weights = {
        k: v.numpy()
        for k, v in make_network("conv3d", stack_shape(shape), n_actions, width=0.5)
        .state_dict()
        .items()
    }
    return RolloutWorker(spec), weights


def test_the_labels_are_the_teachers_actions_whoever_drives(monkeypatch):
    import symco_sumo.policies as policies

    given = []

    class Recording(policies.CooperativePolicy):
        def __call__(self, snap, rows, levels=None):
            out = super().__call__(snap, rows, levels)
            given.extend(out)
            return out

    monkeypatch.setattr(policies, "make_policy", lambda name, seed=None, sight_m=None: Recording())
    worker, weights = _worker()
    try:
        # the network drives, exploring at random: the labels are still the teacher's
        res = worker.run(EpisodeJob(weights, None, 1.0, None, 5))
        labels = [t.action for t in res["transitions"]]
        assert labels == given and len(labels) > 8
        # the teacher drives: the episode is the scripted formation's own
        given.clear()
        taught = worker.run(EpisodeJob(weights, None, 1.0, None, 5, teacher_drives=True))
        assert [t.action for t in taught["transitions"]] == given
    finally:
        worker.close()
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.rollout import run_episodes, scripted

    env = MergeParallelEnv(ENV)
    try:
        formation = run_episodes(env, scripted(policies.CooperativePolicy()), 1, 5, progress=False)
    finally:
        env.close()
    row = formation.iloc[0]
    assert taught["metrics"]["merged"] == row["merged"]
    assert taught["metrics"]["distance_travelled_m"] == pytest.approx(row["distance_travelled_m"])
    assert res["metrics"]["distance_travelled_m"] != pytest.approx(row["distance_travelled_m"])


def test_the_view_teacher_sees_the_runs_own_frame():
    worker, _ = _worker("cooperative_view")
    try:
        assert worker.teacher.name == "cooperative_view"
        assert worker.teacher.sight_m == pytest.approx((38.4, 89.6))  # the cpu map's frame
    finally:
        worker.close()


def test_the_view_teacher_sees_as_far_as_the_beacon():
    beacons = VelocityMapConfig.cpu(dtype="uint8", mission_beacon_m=512.0, av_beacon=True)
    worker, _ = _worker("cooperative_view", EnvConfig(observation=beacons))
    try:
        assert worker.teacher.sight_m == pytest.approx((512.0, 512.0))
    finally:
        worker.close()


def test_the_imitation_loss_learns_the_labels():
    """On a fixed batch of teacher-labelled observations the agreement of the network's
    argmax with the labels rises from chance to nearly all."""
    rng = np.random.default_rng(0)
    shape = (2, 2, 8, 4)
    cfg = DQNConfig.cpu().replace(
        loss="imitation", learning_starts=32, batch_size=32, device="cpu", network_width=0.5
    )
    agent = DQNAgent(cfg, shape, 5, seed=0)
    from symco_sumo.agents.replay import Transition

    obs = rng.integers(0, 256, size=(64, *shape), dtype=np.uint8)
    labels = rng.integers(0, 5, size=64)
    for o, a in zip(obs, labels, strict=True):
        agent.observe(Transition(o, int(a), 0.0, o, False, 10.0, stream=0))
    before = float(np.mean(agent.act(obs, greedy=True) == labels))
    stats = [agent.train_step() for _ in range(300)]
    after = float(np.mean(agent.act(obs, greedy=True) == labels))
    assert before < 0.5 and after > 0.9
    assert stats[-1]["loss"] < stats[0]["loss"]
    assert stats[-1]["target_mean"] > 0.9  # the batch's agreement


def test_the_balanced_imitation_loss_weighs_each_label_alike():
    import torch
    import torch.nn.functional as F

    from symco_sumo.agents.dqn import imitation_loss

    logits = torch.tensor(np.random.default_rng(1).normal(size=(4, 5)), dtype=torch.float32)
    labels = torch.tensor([1, 1, 1, 4])  # three idle rows, one braking
    per_row = F.cross_entropy(logits, labels, reduction="none")
    assert imitation_loss(logits, labels) == F.cross_entropy(logits, labels)  # 0: the plain mean
    # 1: the mean over the idle rows and the braking row, each label half the weight
    balanced = (per_row[:3].mean() + per_row[3]) / 2
    assert float(imitation_loss(logits, labels, 1.0)) == pytest.approx(float(balanced))
    half = (per_row[:3].sum() / 3**0.5 + per_row[3]) / (3 / 3**0.5 + 1)
    assert float(imitation_loss(logits, labels, 0.5)) == pytest.approx(float(half))
    with pytest.raises(ConfigError, match="imitation_balance"):
        DQNConfig.cpu().replace(imitation_balance=1.5)


def test_the_teacher_drives_fewer_episodes_as_training_goes_on():
    cfg = TrainConfig(
        teacher="cooperative", teacher_episodes=400, dqn=DQNConfig.cpu().replace(loss="imitation")
    )
    drives = np.array([cfg.teacher_drives(e) for e in range(600)])
    assert drives[:100].mean() > 0.6 and drives[300:400].mean() < 0.4 and not drives[400:].any()
    assert [cfg.teacher_drives(e) for e in range(100)] == drives[:100].tolist()  # from the seed
    assert not any(TrainConfig().teacher_drives(e) for e in range(10))


@pytest.mark.parametrize(
    "changes, match",
    [
        ({"teacher": "cooperative"}, "only with it"),
        ({"dqn": DQNConfig.cpu().replace(loss="imitation")}, "teacher None"),
        ({"teacher": "idle", "dqn": DQNConfig.cpu().replace(loss="imitation")}, "teacher"),
        ({"teacher_episodes": -1}, "teacher_episodes"),
        ({"dqn": DQNConfig.cpu().replace(imitation_balance=0.5)}, "imitation_balance"),
    ],
)
def test_a_teacher_goes_with_the_imitation_loss(changes, match):
    with pytest.raises(ConfigError, match=match):
        TrainConfig(**changes)


def test_train_cli_imitates_a_teacher(tmp_path):
    run = tmp_path / "run"
    r = run_symco(
        "train", "--scenario", "merge_paper", "--teacher", "cooperative",
        "--teacher-episodes", "2", "--episodes", "3", "--learning-starts", "16",
        "--validate-every", "0", "--quiet", "--out", str(run),
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    import json

    saved = json.loads((run / "config.json").read_text())
    saved = saved.get("config", saved)
    assert saved["teacher"] == "cooperative" and saved["dqn"]["loss"] == "imitation"
    log = pd.read_csv(run / "train_log.csv")
    assert len(log) == 3 and log["grad_steps"].iloc[-1] > 0
    for args, msg in (
        (["--teacher-episodes", "5"], "expected --teacher too"),
        (["--teacher", "cooperative", "--loss", "huber"], "--loss"),
        (["--teacher", "idle"], "invalid choice"),
    ):
        bad = run_symco("train", *args, "--episodes", "1", "--out", str(tmp_path / "bad"))
        assert bad.returncode == 2 and msg in bad.stderr, bad.stderr
        assert not (tmp_path / "bad").exists()


def test_a_recipes_teacher_takes_teacher_episodes(tmp_path):
    """A recipe that names its teacher needs no --teacher beside --teacher-episodes."""
    recipe = tmp_path / "recipe.toml"
    recipe.write_text('extends = "default"\nteacher = "cooperative"\n[dqn]\nloss = "imitation"\n')
    run = tmp_path / "run"
    r = run_symco(
        "train", "--config", str(recipe), "--scenario", "merge_paper", "--teacher-episodes", "2",
        "--episodes", "2", "--learning-starts", "16", "--validate-every", "0", "--quiet",
        "--out", str(run),
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    import json

    saved = json.loads((run / "config.json").read_text())
    saved = saved.get("config", saved)
    assert saved["teacher"] == "cooperative" and saved["teacher_episodes"] == 2
