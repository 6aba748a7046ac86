"""TrainConfig.crash_terminal: which AVs a crash is terminal for in the stored transitions."""

from __future__ import annotations

import numpy as np
import pytest

from symco_sumo.sim.control import ACCELERATE


def _accelerating_weights(worker) -> dict:
    """Weights whose greedy action is Accelerate in every state (last layer: bias only)."""
    state = {k: v.numpy().copy() for k, v in worker.net.state_dict().items()}
    last_w, last_b = [k for k in state if k.endswith("weight")][-1], [k for k in state if k.endswith("bias")][-1]
    state[last_w][:] = 0.0
    state[last_b][:] = 0.0
    state[last_b][ACCELERATE] = 1.0
    return state


@pytest.fixture()
def worker():
    from symco_sumo.training.config import TrainConfig
    from symco_sumo.training.trainer import env_spaces
    from symco_sumo.training.worker import RolloutWorker, WorkerSpec

    env = TrainConfig().env.replace(observation="kinematics")
    _, space, n = env_spaces(env)
    w = RolloutWorker(WorkerSpec(env.to_dict(), "mlp", tuple(space.shape), n, 0))
    yield w
    w.close()


def _crash(seed: int) -> tuple[int, list[str]]:
    """Every AV accelerating: the policy steps until the crash and the AVs in it."""
    from symco_sumo.environment import parallel_env

    env = parallel_env(observation="kinematics")
    try:
        env.reset(seed=seed)
        steps = 0
        while env.agents:
            _, _, terms, truncs, infos = env.step({a: ACCELERATE for a in env.agents})
            steps += 1
        assert all(terms.values()) and not any(truncs.values())  # it crashed
        collided = [a for a, i in infos.items() if i["collided"]]
        for a, i in infos.items():  # the flag is the collision term's
            assert (i["reward_terms"]["collision"] < 0) == (a in collided)
        return steps, collided
    finally:
        env.close()


def test_env_reports_each_agents_collision():
    _, collided = _crash(7)
    assert 0 < len(collided) < 4  # some AVs were in the crash, some were not


def test_involved_crash_is_terminal_only_for_the_avs_in_it(worker):
    from symco_sumo.training.worker import EpisodeJob

    steps, collided = _crash(7)
    in_crash = {int(a.split("_")[1]) for a in collided}
    weights = _accelerating_weights(worker)
    runs = {mode: worker.run(EpisodeJob(weights, None, 0.0, None, 7, crash_terminal=mode))["transitions"]
            for mode in ("all", "involved")}
    for ts in runs.values():
        assert len(ts) == 4 * steps  # the same crash as the env's own episode
    for a, b in zip(runs["all"], runs["involved"], strict=True):  # same episode, same data
        assert (a.stream, a.action, a.reward) == (b.stream, b.action, b.reward)
        np.testing.assert_array_equal(a.next_obs, b.next_obs)
    final = {mode: ts[-4:] for mode, ts in runs.items()}
    assert all(t.done for t in final["all"])
    assert {t.stream for t in final["involved"] if t.done} == in_crash
    assert not any(t.done for ts in runs.values() for t in ts[:-4])  # earlier steps are plain


def test_config_and_cli(tmp_path):
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args
    from symco_sumo.errors import ConfigError
    from symco_sumo.training.config import TrainConfig

    cfg = config_from_args(build_parser().parse_args(
        ["train", "--out", str(tmp_path / "r"), "--schedule", "simultaneous", "--crash-terminal", "involved"]))
    assert cfg.crash_terminal == "involved"
    assert TrainConfig.from_dict(cfg.to_dict()).crash_terminal == "involved"
    assert config_from_args(build_parser().parse_args(["train", "--out", str(tmp_path / "s")])).crash_terminal == "all"
    with pytest.raises(ConfigError, match="crash_terminal"):
        TrainConfig(crash_terminal="some")


def test_trainer_passes_crash_terminal_to_its_training_episodes(tmp_path, monkeypatch):
    import symco_sumo.training.trainer as trainer_mod
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer
    from symco_sumo.training.config import TrainConfig

    seen = []
    real = trainer_mod.play_episode
    monkeypatch.setattr(trainer_mod, "play_episode", lambda spec, job: seen.append(job.crash_terminal) or real(spec, job))
    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu", network="mlp")
    env = TrainConfig().env.replace(observation="kinematics")
    cfg = TrainConfig(episodes=2, checkpoint_every=2, validate_every=0, schedule="simultaneous",
                             crash_terminal="involved", dqn=dqn, env=env)
    Trainer(cfg, tmp_path / "run", progress=False).run()
    assert seen == ["involved", "involved"]
