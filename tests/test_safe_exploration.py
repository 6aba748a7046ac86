"""Safe exploration: the mask of safe meta-actions, the ε-greedy draw among them, and a
training episode whose random actions all come from it."""

import numpy as np
import pytest

from symco_sumo.agents.dqn import epsilon_greedy
from symco_sumo.policies import safe_actions
from symco_sumo.sim.control import ACCELERATE, DECELERATE, IDLE, LANE_LEFT, LANE_RIGHT, N_ACTIONS
from symco_sumo.snapshot import AV, HV, Snapshot


def _road(ego_s=0.0, ego_speed=25.0, others=()):
    """The ego AV at d = 0 and HVs given as (s, d, speed)."""
    s = [ego_s] + [o[0] for o in others]
    d = [0.0] + [o[1] for o in others]
    v = [ego_speed] + [o[2] for o in others]
    return Snapshot.from_rows(ids=["av"] + [f"h{i}" for i in range(len(others))],
                              role=[AV] + [HV] * len(others), s=s, d=d, speed=v)


def test_open_road_allows_every_action():
    assert safe_actions(_road(), 0).all()


def test_mask_follows_the_careful_rule():
    """1 s headway at 25 m/s + 2 m: a leader 40 m ahead (gap 35 m) at the same speed is far
    enough, one 20 m ahead (gap 15 m) is not; a slower leader adds 2 m per m/s closing."""
    far = safe_actions(_road(others=[(40.0, 0.0, 25.0)]), 0)
    assert far.dtype == bool and far.shape == (N_ACTIONS,) and far.all()
    near = safe_actions(_road(others=[(20.0, 0.0, 25.0)]), 0)
    assert near.tolist() == [i == DECELERATE for i in range(N_ACTIONS)]
    closing = safe_actions(_road(others=[(40.0, 0.0, 20.0)]), 0)  # 35 m < 25 + 10 + 2
    assert not closing[IDLE] and not closing[ACCELERATE] and closing[DECELERATE]


def test_lane_change_needs_room_in_the_target_lane():
    """A vehicle 3 m behind in the lane to the left forbids LANE_LEFT only; an empty side
    (no lane there) is a no-op and allowed like IDLE."""
    mask = safe_actions(_road(others=[(-3.0, 4.0, 25.0)]), 0)
    assert not mask[LANE_LEFT] and mask[LANE_RIGHT] and mask[IDLE] and mask[ACCELERATE]
    fast_behind = safe_actions(_road(others=[(-40.0, -4.0, 35.0)]), 0)  # 35 m < 35 + 20 + 2
    assert not fast_behind[LANE_RIGHT] and fast_behind[LANE_LEFT]


def test_epsilon_greedy_draws_among_allowed_actions_only():
    q = np.tile(np.arange(N_ACTIONS, dtype=float), (200, 1))  # argmax: DECELERATE (4)
    allowed = np.zeros((200, N_ACTIONS), dtype=bool)
    allowed[:, [IDLE, LANE_RIGHT]] = True
    allowed[0] = False  # none allowed: falls back to all five
    a = epsilon_greedy(q, 1.0, np.random.default_rng(0), allowed=allowed)
    assert set(a[1:].tolist()) == {IDLE, LANE_RIGHT}
    greedy = epsilon_greedy(q, 0.0, np.random.default_rng(0), allowed=allowed)
    assert (greedy == DECELERATE).all()  # the greedy action is never masked
    # without a mask the draws are the unmasked rule's, one integers(0, 5) per explored row
    plain = epsilon_greedy(q, 1.0, np.random.default_rng(3))
    rng = np.random.default_rng(3)
    expected = []
    for _ in range(200):
        rng.random()
        expected.append(int(rng.integers(0, N_ACTIONS)))
    assert plain.tolist() == expected


def test_training_episode_explores_only_among_safe_actions(monkeypatch):
    """At epsilon 1 every stored action is in the mask computed for that AV at that step,
    and some masks did restrict (so the test would see an unmasked draw)."""
    import symco_sumo.policies as policies
    from symco_sumo.training.config import TrainConfig
    from symco_sumo.training.trainer import env_spaces
    from symco_sumo.training.worker import EpisodeJob, RolloutWorker, WorkerSpec

    masks = []
    real = policies.safe_actions

    def spy(snap, row, *args, **kwargs):
        m = real(snap, row, *args, **kwargs)
        masks.append(m)
        return m

    monkeypatch.setattr(policies, "safe_actions", spy)
    cfg = TrainConfig(schedule="simultaneous", safe_exploration=True)
    env = cfg.env.replace(observation="kinematics")
    _, space, n = env_spaces(env)
    worker = RolloutWorker(WorkerSpec(env.to_dict(), "mlp", tuple(space.shape), n, 0))
    try:
        weights = {k: v.numpy() for k, v in worker.net.state_dict().items()}
        res = worker.run(EpisodeJob(weights, None, 1.0, None, 7, safe_exploration=True))
        assert len(masks) == len(res["transitions"])  # one mask per AV per step, in order
        for t, m in zip(res["transitions"], masks, strict=True):
            assert m[int(t.action)], (t.action, m)
        assert any(not m.all() for m in masks)
        masks.clear()
        worker.run(EpisodeJob(weights, None, 0.0, None, 7, safe_exploration=True))
        assert masks == []  # greedy episodes (validation) compute no mask
    finally:
        worker.close()


def test_config_and_cli_flag(tmp_path):
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args
    from symco_sumo.errors import ConfigError
    from symco_sumo.training.config import TrainConfig

    cfg = config_from_args(build_parser().parse_args(
        ["train", "--out", str(tmp_path / "r"), "--schedule", "simultaneous", "--safe-exploration"]))
    assert cfg.safe_exploration
    assert not config_from_args(build_parser().parse_args(["train", "--out", str(tmp_path / "s")])).safe_exploration
    assert TrainConfig.from_dict(cfg.to_dict()).safe_exploration
    with pytest.raises(ConfigError, match="safe_exploration"):
        TrainConfig(safe_exploration="yes")


def test_trainer_passes_safe_exploration_to_its_episodes(tmp_path, monkeypatch):
    """A training run with safe_exploration computes the masks in its training episodes
    (in process, one worker), and a run without it computes none."""
    import symco_sumo.policies as policies
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import Trainer
    from symco_sumo.training.config import TrainConfig

    calls = []
    real = policies.safe_actions
    monkeypatch.setattr(policies, "safe_actions", lambda snap, row, *a, **k: calls.append(row) or real(snap, row))
    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu", network="mlp")
    for safe, out in ((False, "plain"), (True, "safe")):
        calls.clear()
        env = TrainConfig().env.replace(observation="kinematics")
        cfg = TrainConfig(episodes=1, checkpoint_every=1, validate_every=0, schedule="simultaneous",
                                 safe_exploration=safe, dqn=dqn, env=env)
        Trainer(cfg, tmp_path / out, progress=False).run()
        assert bool(calls) == safe
