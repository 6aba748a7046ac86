"""DQN learner: config validation, schedules, learning a toy MDP, exact save/resume."""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

import numpy as np
import pytest
import torch

from symco_sumo.agents.dqn import DQNAgent, DQNConfig, epsilon_at, epsilon_greedy
from symco_sumo.agents.replay import Transition
from symco_sumo.errors import ConfigError

# Toy MDP with image-like observations of shape (C, T, H, W) = (1, 2, 4, 4): two states
# that alternate whatever the agent does; action == state earns 1, anything else 0.
# With discount g, Q*(s, right) = 1 / (1 - g) and Q*(s, wrong) = g / (1 - g).
SHAPE = (1, 2, 4, 4)
N_ACTIONS = 3


def render(state: int) -> np.ndarray:
    obs = np.zeros(SHAPE, np.uint8)
    obs[0, :, :, 2 * state : 2 * state + 2] = 255
    return obs


def toy_config(**changes: object) -> DQNConfig:
    base = DQNConfig(
        network="mnih2013",
        lr=1e-3,
        gamma=0.5,
        replay="uniform",
        replay_capacity=2_000,
        learning_starts=64,
        eps_decay_steps=400,
        eps_end=0.05,
        target_period=25,
        device="cpu",
    )
    return base.replace(**changes)


def run_toy(agent: DQNAgent, steps: int, state: int = 0) -> int:
    for _ in range(steps):
        action = int(agent.act(render(state)[None])[0])
        reward = 1.0 if action == state else 0.0
        agent.observe(
            Transition(
                render(state),
                action,
                reward,
                render(1 - state),
                False,
                merge_distance_m=10.0 * state,
                stream="av0",
            )
        )
        agent.train_step()
        state = 1 - state
    return state


# --------------------------------------------------------------------------- config
def test_paper_preset_values() -> None:
    cfg = DQNConfig.paper()
    assert cfg == DQNConfig()
    assert (cfg.lr, cfg.gamma, cfg.batch_size, cfg.replay_capacity, cfg.target_period) == (
        5e-4,
        0.95,
        32,
        10_000,
        200,
    )
    assert (cfg.eps_start, cfg.eps_end, cfg.eps_decay_steps, cfg.learning_starts) == (
        1.0,
        0.1,
        20_000,
        640,
    )
    assert (cfg.network, cfg.loss, cfg.grad_clip_mode, cfg.grad_clip) == (
        "conv3d",
        "mse",
        "value",
        1.0,
    )
    cpu = DQNConfig.cpu()
    assert (cpu.learning_starts, cpu.eps_decay_steps, cpu.replay_capacity) == (200, 3_000, 5_000)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"lr": 0.0}, "DQNConfig.lr: expected > 0, got 0.0"),
        ({"gamma": 1.0}, r"DQNConfig.gamma: expected in \[0, 1\), got 1.0"),
        ({"batch_size": 0}, "DQNConfig.batch_size: expected an int > 0, got 0"),
        ({"batch_size": 2.5}, "DQNConfig.batch_size: expected an int > 0, got 2.5"),
        ({"target_period": -1}, "DQNConfig.target_period: expected an int > 0, got -1"),
        ({"eps_start": 1.5}, r"DQNConfig.eps_start: expected in \[0, 1\], got 1.5"),
        (
            {"loss": "l1"},
            r"DQNConfig.loss: expected one of \('mse', 'huber', 'imitation'\), got 'l1'",
        ),
        ({"replay": "per"}, "DQNConfig.replay: expected one of .*got 'per'"),
        ({"network": "resnet"}, "DQNConfig.network: expected one of .*got 'resnet'"),
        ({"grad_clip_mode": "max"}, "DQNConfig.grad_clip_mode: expected one of .*got 'max'"),
        ({"device": "tpu"}, "DQNConfig.device: expected one of .*got 'tpu'"),
        ({"merge_beta": 2.0}, r"DQNConfig.merge_beta: expected in \[0, 1\], got 2.0"),
        ({"merge_scale_m": 0.0}, "DQNConfig.merge_scale_m: expected > 0, got 0.0"),
        ({"lr": float("nan")}, "DQNConfig.lr: expected > 0, got nan"),
        ({"learning_starts": 20_000}, "learning_starts: expected <= replay_capacity"),
        ({"double_dqn": 1}, "DQNConfig.double_dqn: expected a bool, got 1"),
        ({"lr_warmup_steps": -1}, "DQNConfig.lr_warmup_steps: expected an int >= 0, got -1"),
    ],
)
def test_bad_config_rejected(changes: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        DQNConfig(**changes)


def test_config_dict_round_trip() -> None:
    cfg = DQNConfig.cpu().replace(loss="huber", double_dqn=True)
    assert DQNConfig.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(ValueError, match=r"DQNConfig: unknown fields \['learning_rate'\]"):
        DQNConfig.from_dict({"learning_rate": 1e-3})
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.lr = 1.0  # type: ignore[misc]


def test_epsilon_schedule() -> None:
    cfg = DQNConfig.paper()
    assert epsilon_at(cfg, 0) == 1.0
    assert epsilon_at(cfg, 10_000) == pytest.approx(0.55)
    assert epsilon_at(cfg, 20_000) == pytest.approx(0.1)
    assert epsilon_at(cfg, 50_000) == pytest.approx(0.1)
    agent = DQNAgent(toy_config(eps_decay_steps=10, eps_start=1.0, eps_end=0.0), SHAPE, 3)
    seen = []
    for _ in range(12):
        seen.append(agent.epsilon)
        agent.observe(Transition(render(0), 0, 0.0, render(1), False))
    np.testing.assert_allclose(seen, [1.0 - 0.1 * k for k in range(11)] + [0.0], atol=1e-12)


# --------------------------------------------------------------------------- acting
def test_act_batched_and_greedy() -> None:
    agent = DQNAgent(toy_config(), SHAPE, N_ACTIONS, seed=0)
    obs = np.stack([render(0), render(1), render(0), render(1)])
    actions = agent.act(obs)
    assert actions.shape == (4,) and actions.dtype == np.int64
    assert ((0 <= actions) & (actions < N_ACTIONS)).all()
    greedy = agent.act(obs, greedy=True)
    np.testing.assert_array_equal(greedy, agent.q_values(obs).argmax(1))
    np.testing.assert_array_equal(agent.act(obs.astype(np.float32) / 255, greedy=True), greedy)
    with pytest.raises(ValueError, match="expected a batch"):
        agent.act(render(0))


def test_same_seed_same_agent() -> None:
    a, b = (DQNAgent(toy_config(), SHAPE, N_ACTIONS, seed=3) for _ in range(2))
    c = DQNAgent(toy_config(), SHAPE, N_ACTIONS, seed=4)
    for pa, pb in zip(a.q_network.parameters(), b.q_network.parameters(), strict=True):
        assert torch.equal(pa, pb)
    assert not all(
        torch.equal(pa, pc)
        for pa, pc in zip(a.q_network.parameters(), c.q_network.parameters(), strict=True)
    )
    before = torch.get_rng_state()
    DQNAgent(toy_config(), SHAPE, N_ACTIONS, seed=5)
    assert torch.equal(before, torch.get_rng_state())  # global RNG untouched


# ------------------------------------------------------------------------- learning
@pytest.mark.parametrize(
    "changes",
    [
        {},  # MSE, value clipping, uniform replay (the authors' code)
        {
            "network": "conv3d",
            "loss": "huber",
            "double_dqn": True,
            "replay": "merge_aware",
            "grad_clip_mode": "norm",
            "grad_clip": 10.0,
        },
    ],
    ids=["mnih-mse-uniform", "conv3d-huber-double-merge"],
)
def test_learns_toy_mdp(changes: dict) -> None:
    cfg = toy_config(**changes)
    agent = DQNAgent(cfg, SHAPE, N_ACTIONS, seed=0)
    run_toy(agent, 600)
    obs = np.stack([render(0), render(1)])
    np.testing.assert_array_equal(agent.act(obs, greedy=True), [0, 1])
    g = cfg.gamma
    expected = np.full((2, N_ACTIONS), g / (1 - g))
    expected[0, 0] = expected[1, 1] = 1 / (1 - g)
    np.testing.assert_allclose(agent.q_values(obs), expected, atol=0.05)


def test_terminal_transitions_do_not_bootstrap() -> None:
    agent = DQNAgent(toy_config(gamma=0.9, learning_starts=32), SHAPE, N_ACTIONS, seed=1)
    for i in range(400):
        a = i % N_ACTIONS
        agent.observe(Transition(render(0), a, float(a), render(1), True))
        agent.train_step()
    np.testing.assert_allclose(agent.q_values(render(0)[None])[0], [0.0, 1.0, 2.0], atol=0.1)


def test_train_step_waits_for_learning_starts() -> None:
    agent = DQNAgent(toy_config(learning_starts=10, batch_size=4), SHAPE, N_ACTIONS)
    for _ in range(9):
        agent.observe(Transition(render(0), 0, 1.0, render(1), False))
        assert agent.train_step() == {}
    agent.observe(Transition(render(0), 0, 1.0, render(1), False))
    stats = agent.train_step()
    assert set(stats) >= {"loss", "q_mean", "q_max", "target_mean", "td_abs_mean", "grad_norm"}
    assert stats["grad_steps"] == 1 and all(np.isfinite(list(stats.values())))


def _filled(agent: DQNAgent) -> DQNAgent:
    """``agent`` with 8 toy transitions stored (enough for a batch of 8)."""
    for i in range(8):
        agent.observe(Transition(render(i % 2), i % 3, float(i % 2), render(1 - i % 2), False))
    return agent


def _lrs_across_a_resume(cfg: DQNConfig, tmp_path: Path) -> list[float]:
    """The learning rates of 3 gradient steps, a save and load, and 3 more steps."""
    agent = _filled(DQNAgent(cfg, SHAPE, 3))
    used = []
    for _ in range(3):
        agent.train_step()
        used.append(agent.optimizer.param_groups[0]["lr"])
    agent.save(tmp_path / "a.pt")
    resumed = DQNAgent.load(tmp_path / "a.pt")
    for _ in range(3):
        resumed.train_step()
        used.append(resumed.optimizer.param_groups[0]["lr"])
    return used


def test_lr_warmup_rises_linearly_to_the_learning_rate_and_resumes(tmp_path: Path) -> None:
    """lr_warmup_steps 4: gradient steps 1..4 use lr/4, 2lr/4, 3lr/4, lr, then lr; a
    resumed agent goes on from its step count; without warm-up every step uses lr."""
    used = _lrs_across_a_resume(
        toy_config(learning_starts=8, batch_size=8, lr_warmup_steps=4), tmp_path
    )
    assert used == pytest.approx([1e-3 * k / 4 for k in (1, 2, 3, 4, 4, 4)])
    plain = _filled(DQNAgent(toy_config(learning_starts=8, batch_size=8), SHAPE, 3))
    plain.train_step()
    assert plain.optimizer.param_groups[0]["lr"] == 1e-3


def test_target_network_period() -> None:
    agent = DQNAgent(toy_config(target_period=5, learning_starts=8, batch_size=8), SHAPE, 3)
    for i in range(8):
        agent.observe(Transition(render(i % 2), i % 3, float(i % 2), render(1 - i % 2), False))

    def target() -> list[torch.Tensor]:
        return [p.detach().clone() for p in agent.target_network.parameters()]

    prev = target()
    changed_at = []
    for step in range(1, 13):
        agent.train_step()
        now = target()
        if not all(torch.equal(a, b) for a, b in zip(prev, now, strict=True)):
            changed_at.append(step)
            for a, b in zip(now, agent.q_network.parameters(), strict=True):
                assert torch.equal(a, b)  # synced to the online weights
        prev = now
    assert changed_at == [5, 10]


def test_polyak_target_moves_tau_of_the_way_after_every_step() -> None:
    agent = DQNAgent(
        toy_config(target_tau=0.25, target_period=5, learning_starts=8, batch_size=8), SHAPE, 3
    )
    for i in range(8):
        agent.observe(Transition(render(i % 2), i % 3, float(i % 2), render(1 - i % 2), False))
    for _ in range(6):  # past target_period: no hard copy either
        before = [p.detach().clone() for p in agent.target_network.parameters()]
        agent.train_step()
        for old, new, online in zip(
            before, agent.target_network.parameters(), agent.q_network.parameters(), strict=True
        ):
            torch.testing.assert_close(new, 0.75 * old + 0.25 * online.detach())
    assert not all(
        torch.equal(a, b)
        for a, b in zip(
            agent.target_network.parameters(), agent.q_network.parameters(), strict=True
        )
    )
    with pytest.raises(ConfigError, match="target_tau"):
        toy_config(target_tau=1.5)


def _assert_same_agent(a: DQNAgent, b: DQNAgent) -> None:
    for net_a, net_b in ((a.q_network, b.q_network), (a.target_network, b.target_network)):
        for (na, pa), (nb, pb) in zip(
            net_a.state_dict().items(), net_b.state_dict().items(), strict=True
        ):
            assert na == nb and torch.equal(pa, pb), na
    sa, sb = a.optimizer.state_dict(), b.optimizer.state_dict()
    for k in sa["state"]:
        for name in sa["state"][k]:
            assert torch.equal(sa["state"][k][name], sb["state"][k][name])
    assert (a.steps, a.grad_steps) == (b.steps, b.grad_steps)


def test_save_load_round_trip(tmp_path: Path) -> None:
    agent = DQNAgent(toy_config(replay="merge_aware", learning_starts=32), SHAPE, N_ACTIONS, 4)
    run_toy(agent, 60)
    path = agent.save(tmp_path / "ckpt" / "agent.pt")
    agent.save(path)  # overwriting is fine
    assert os.listdir(path.parent) == ["agent.pt"]  # no temporary files left behind
    loaded = DQNAgent.load(path, device="cpu")
    _assert_same_agent(agent, loaded)
    obs = np.stack([render(0), render(1)])
    np.testing.assert_array_equal(agent.q_values(obs), loaded.q_values(obs))
    np.testing.assert_array_equal(agent.act(np.repeat(obs, 8, 0)), loaded.act(np.repeat(obs, 8, 0)))
    assert len(loaded.replay) == len(agent.replay) == 60

    light = tmp_path / "light.pt"
    agent.save(light, include_replay=False)
    assert light.stat().st_size < path.stat().st_size
    assert len(DQNAgent.load(light).replay) == 0


def test_load_rejects_other_config() -> None:
    agent = DQNAgent(toy_config(), SHAPE, N_ACTIONS)
    other = DQNAgent(toy_config(lr=1e-2), SHAPE, N_ACTIONS)
    with pytest.raises(ValueError, match=r"checkpoint config differs.*'lr': \(0.001, 0.01\)"):
        other.load_state_dict(agent.state_dict())
    with pytest.raises(ValueError, match="checkpoint is for obs_shape"):
        DQNAgent(toy_config(), SHAPE, N_ACTIONS + 1).load_state_dict(agent.state_dict())


@pytest.mark.parametrize("replay", ["uniform", "merge_aware"])
def test_resume_is_exact(tmp_path: Path, replay: str) -> None:
    """2N steps in one go == N steps, save, load in a fresh process-like agent, N steps."""
    cfg = toy_config(replay=replay, learning_starts=32, target_period=7, eps_decay_steps=200)
    n = 100
    straight = DQNAgent(cfg, SHAPE, N_ACTIONS, seed=11)
    run_toy(straight, 2 * n)

    first = DQNAgent(cfg, SHAPE, N_ACTIONS, seed=11)
    state = run_toy(first, n)
    first.save(tmp_path / "mid.pt")
    del first
    resumed = DQNAgent.load(tmp_path / "mid.pt")
    run_toy(resumed, n, state=state)
    _assert_same_agent(straight, resumed)


def test_unquantized_agent_round_trip(tmp_path: Path) -> None:
    cfg = toy_config(learning_starts=8, batch_size=8)
    agent = DQNAgent(cfg, SHAPE, N_ACTIONS, seed=0, obs_dtype=np.float32, quantize_obs=False)
    obs = -np.ones((1, *SHAPE), np.float32)  # outside [0, 1]
    for _ in range(8):
        agent.observe(Transition(obs[0], 0, 1.0, obs[0], False))
    assert agent.train_step()
    assert agent.replay.sample(1).obs.dtype == np.float32
    loaded = DQNAgent.load(agent.save(tmp_path / "f.pt"))
    assert loaded.quantize_obs is False
    np.testing.assert_array_equal(loaded.q_values(obs), agent.q_values(obs))


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")
def test_cuda_agent_trains_and_loads_on_cpu(tmp_path: Path) -> None:
    agent = DQNAgent(toy_config(device="cuda", learning_starts=32), SHAPE, N_ACTIONS)
    run_toy(agent, 40)
    assert next(agent.q_network.parameters()).is_cuda
    agent.save(tmp_path / "gpu.pt")
    cpu = DQNAgent.load(tmp_path / "gpu.pt", device="cpu")
    obs = np.stack([render(0), render(1)])
    np.testing.assert_allclose(cpu.q_values(obs), agent.q_values(obs), atol=1e-5)


def test_reward_scale_scales_the_td_target() -> None:
    """reward_scale = k on rewards r trains exactly like reward_scale = 1 on k * r."""
    scaled = DQNAgent(
        toy_config(reward_scale=0.25, learning_starts=16, batch_size=8), SHAPE, N_ACTIONS, seed=2
    )
    plain = DQNAgent(toy_config(learning_starts=16, batch_size=8), SHAPE, N_ACTIONS, seed=2)
    for t in range(16):
        s = t % 2
        scaled.observe(Transition(render(s), s, 4.0, render(1 - s), False))
        plain.observe(Transition(render(s), s, 1.0, render(1 - s), False))
    a, b = scaled.train_step(), plain.train_step()
    assert a["target_mean"] == pytest.approx(b["target_mean"])
    pa, pb = scaled.q_network.state_dict(), plain.q_network.state_dict()
    assert all(torch.allclose(pa[k], pb[k]) for k in pa)
    with pytest.raises(ValueError, match="reward_scale"):
        toy_config(reward_scale=0.0)


def test_checkpoint_from_before_a_new_config_field_loads(tmp_path: Path) -> None:
    """A checkpoint written before a DQNConfig field existed loads with its default."""
    agent = DQNAgent(toy_config(), SHAPE, N_ACTIONS, seed=0)
    path = agent.save(tmp_path / "a.pt", include_replay=False)
    state = torch.load(path, weights_only=True)
    del state["config"]["reward_scale"]
    torch.save(state, path)
    loaded = DQNAgent.load(path)
    assert loaded.config.reward_scale == 1.0
    assert all(
        torch.equal(v, loaded.q_network.state_dict()[k])
        for k, v in agent.q_network.state_dict().items()
    )


def test_deployable_state_is_small_and_acts_like_the_agent(tmp_path: Path) -> None:
    cfg = DQNConfig.cpu().replace(network="mnih2013", learning_starts=2, batch_size=2)
    agent = DQNAgent(cfg, obs_shape=(1, 2, 8, 8), n_actions=5, seed=0)
    state = agent.deployable_state(half=True)
    assert state["deployed"] and "optimizer" not in state and "target" not in state
    assert all(v.dtype == torch.float16 for v in state["q"].values() if v.is_floating_point())
    torch.save(state, tmp_path / "model.pt")
    full = tmp_path / "full.pt"
    agent.save(full, include_replay=False)
    assert (
        tmp_path / "model.pt"
    ).stat().st_size < full.stat().st_size / 3  # no target, no Adam moments
    shipped = DQNAgent.load(tmp_path / "model.pt")
    obs = np.random.default_rng(0).integers(0, 256, (6, 1, 2, 8, 8), dtype=np.uint8)
    np.testing.assert_allclose(shipped.q_values(obs), agent.q_values(obs), rtol=1e-2, atol=1e-3)


def test_network_width_travels_with_the_checkpoint(tmp_path):
    cfg = DQNConfig.cpu().replace(network="mnih2013", network_width=0.5, device="cpu")
    agent = DQNAgent(cfg, obs_shape=(4, 10, 64, 16), n_actions=5, seed=0)
    full = DQNAgent(cfg.replace(network_width=1.0), obs_shape=(4, 10, 64, 16), n_actions=5, seed=0)
    assert agent.q_network.parameter_count() < full.q_network.parameter_count() / 2.5
    agent.save(tmp_path / "a.pt")
    back = DQNAgent.load(tmp_path / "a.pt")
    assert back.config.network_width == 0.5
    assert back.q_network.parameter_count() == agent.q_network.parameter_count()
    with pytest.raises(ConfigError, match="network_width"):
        DQNConfig(network_width=-1)


def test_n_step_targets_sum_the_agents_rewards_to_the_termination() -> None:
    """n_step 2 on two-step episodes whose second reward, 2a, depends on the first action a
    (which s1 does not show): the first step's target is a + g * 2a (terminal, no
    bootstrap), so Q(s0, a) -> a (1 + 2g); one-step DQN would bootstrap from Q(s1) -> 2 on
    average and give a + 2g. The second step's target is its own reward."""
    g = 0.9
    agent = DQNAgent(toy_config(gamma=g, learning_starts=32, n_step=2), SHAPE, N_ACTIONS, seed=1)
    assert agent.replay.n_step == 2 and agent.replay.gamma == g
    for i in range(600):
        a = i % N_ACTIONS
        agent.observe(Transition(render(0), a, float(a), render(1), False, stream=i))
        agent.observe(Transition(render(1), 0, 2.0 * a, render(0), True, stream=i))
        agent.train_step()
    np.testing.assert_allclose(
        agent.q_values(render(0)[None])[0], [0.0, 1 + 2 * g, 2 + 4 * g], atol=0.15
    )
    assert agent.q_values(render(1)[None])[0, 0] == pytest.approx(2.0, abs=0.15)
    with pytest.raises(ConfigError, match="n_step"):
        toy_config(n_step=0)


def test_dueling_agent_learns_the_toy_mdp_and_travels_in_its_checkpoint(tmp_path: Path) -> None:
    cfg = toy_config(dueling=True)
    agent = DQNAgent(cfg, SHAPE, N_ACTIONS, seed=0)
    run_toy(agent, 600)
    obs = np.stack([render(0), render(1)])
    np.testing.assert_array_equal(agent.act(obs, greedy=True), [0, 1])
    agent.save(tmp_path / "a.pt")
    back = DQNAgent.load(tmp_path / "a.pt")
    assert back.q_network.dueling
    np.testing.assert_array_equal(back.q_values(obs), agent.q_values(obs))
    with pytest.raises(ConfigError, match="dueling"):
        toy_config(dueling=1)


@pytest.mark.parametrize("network", ["conv3d", "mnih2013"])
def test_warm_start_onto_added_channels_acts_as_the_saved_network(network: str) -> None:
    """A network for one more input channel (the speed channel) warm-starts from one
    without it: the added channel's first-layer weights are zero, so its Q-values equal
    the saved network's whatever the new channel holds; any other change of observation
    is refused."""
    from symco_sumo.errors import CheckpointError

    old, new = (2, 2, 16, 16), (3, 2, 16, 16)
    saved = DQNAgent(toy_config(network=network), old, N_ACTIONS, seed=0)
    warm = DQNAgent(toy_config(network=network), new, N_ACTIONS, seed=1)
    warm.warm_start(saved.deployable_state(half=False), where="saved.pt")
    x = torch.rand(4, *old)
    extra = torch.rand(4, 1, *old[1:])
    with torch.no_grad():
        np.testing.assert_allclose(
            warm.q_network(torch.cat([x, extra], 1)).numpy(),
            saved.q_network(x).numpy(),
            rtol=1e-5,
            atol=1e-6,
        )
        assert torch.equal(
            warm.target_network(torch.cat([x, extra], 1)), warm.q_network(torch.cat([x, extra], 1))
        )
    for shape in ((1, 2, 16, 16), (3, 3, 16, 16), (2, 2, 16, 8)):
        with pytest.raises(CheckpointError, match="saved.pt.*only channels may be added"):
            DQNAgent(toy_config(network=network), shape, N_ACTIONS).warm_start(
                saved.deployable_state(), "saved.pt"
            )


# --------------------------------------------------------------------------- action masks
def test_masked_acting_never_picks_a_closed_action() -> None:
    agent = DQNAgent(
        toy_config(action_mask=True, eps_start=1.0, eps_end=1.0), SHAPE, N_ACTIONS, seed=0
    )
    obs = np.stack([render(0), render(1)] * 50)
    mask = np.zeros((100, N_ACTIONS), bool)
    mask[:, 1] = True  # one open action: every draw, greedy or random, must take it
    mask[::2, 2] = True
    for greedy in (True, False):
        actions = agent.act(obs, greedy=greedy, mask=mask)
        assert mask[np.arange(100), actions].all()
    random = agent.act(obs, mask=mask)
    assert set(random[::2].tolist()) == {1, 2}  # ε = 1: the random draws cover the open actions
    # without DQNConfig.action_mask the mask is ignored: the plain greedy choice
    plain = DQNAgent(toy_config(), SHAPE, N_ACTIONS, seed=0)
    np.testing.assert_array_equal(
        plain.act(obs, greedy=True, mask=mask), plain.q_values(obs).argmax(1)
    )


@pytest.mark.parametrize("double_dqn", [False, True])
def test_masked_td_target_bootstraps_from_the_best_open_action(double_dqn: bool) -> None:
    """The TD target's max over s' runs over the actions open there (Batch.next_masks)."""
    masked = DQNAgent(
        toy_config(action_mask=True, double_dqn=double_dqn, batch_size=4, learning_starts=4),
        SHAPE,
        N_ACTIONS,
        seed=3,
    )
    for t in range(4):
        masked.observe(
            Transition(
                render(t % 2),
                0,
                1.0,
                render(1 - t % 2),
                False,
                next_mask=np.array([False, True, False]),
            )
        )
    batch = masked.replay.sample(4)
    q_next = masked.target_network(torch.from_numpy(batch.next_obs).float() / 255).detach()
    np.testing.assert_allclose(
        masked.td_target(batch).numpy(), 1.0 + 0.5 * q_next[:, 1].numpy(), rtol=1e-6
    )
    # the same batch unmasked bootstraps from the max over all actions
    plain = DQNAgent(toy_config(double_dqn=False), SHAPE, N_ACTIONS, seed=3)
    plain.target_network.load_state_dict(masked.target_network.state_dict())
    np.testing.assert_allclose(
        plain.td_target(batch).numpy(), 1.0 + 0.5 * q_next.max(1).values.numpy(), rtol=1e-6
    )


def test_lr_decays_linearly_to_lr_end_and_resumes(tmp_path: Path) -> None:
    """lr 1e-3 to 1e-4 over 4 steps: steps 0..4 use 1e-3, 7.75e-4, 5.5e-4, 3.25e-4, 1e-4,
    then 1e-4; a resumed agent goes on from its step count; with a warm-up both apply."""
    from symco_sumo.agents.dqn import lr_at

    cfg = toy_config(learning_starts=8, batch_size=8, lr_end=1e-4, lr_decay_steps=4)
    want = [1e-3, 7.75e-4, 5.5e-4, 3.25e-4, 1e-4, 1e-4]
    assert [lr_at(cfg, k) for k in range(6)] == pytest.approx(want)
    assert _lrs_across_a_resume(cfg, tmp_path) == pytest.approx(want)
    both = cfg.replace(lr_warmup_steps=2)
    assert lr_at(both, 0) == pytest.approx(0.5e-3) and lr_at(both, 1) == pytest.approx(7.75e-4)
    with pytest.raises(ConfigError, match="lr_decay_steps"):
        toy_config(lr_end=1e-4)
    with pytest.raises(ConfigError, match="lr_decay_steps"):
        toy_config(lr_decay_steps=10)
    with pytest.raises(ConfigError, match="lr_end"):
        toy_config(lr_end=-1.0, lr_decay_steps=10)


def test_epsilon_greedy_draws_among_allowed_actions_only():
    """The env's action mask narrows a random action, never the greedy one."""
    _LANE_RIGHT, _IDLE, _DECELERATE, _N = 2, 1, 4, 5  # sim.control's meta-actions
    q = np.tile(np.arange(_N, dtype=float), (200, 1))  # argmax: _DECELERATE (4)
    allowed = np.zeros((200, _N), dtype=bool)
    allowed[:, [_IDLE, _LANE_RIGHT]] = True
    allowed[0] = False  # none allowed: falls back to all five
    a = epsilon_greedy(q, 1.0, np.random.default_rng(0), allowed=allowed)
    assert set(a[1:].tolist()) == {_IDLE, _LANE_RIGHT}
    greedy = epsilon_greedy(q, 0.0, np.random.default_rng(0), allowed=allowed)
    assert (greedy == _DECELERATE).all()  # the greedy action is never masked
    # without a mask the draws are the unmasked rule's, one integers(0, 5) per explored row
    plain = epsilon_greedy(q, 1.0, np.random.default_rng(3))
    rng = np.random.default_rng(3)
    expected = []
    for _ in range(200):
        rng.random()
        expected.append(int(rng.integers(0, _N)))
    assert plain.tolist() == expected
