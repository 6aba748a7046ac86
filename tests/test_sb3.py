"""Stable-Baselines3 on symco_sumo/Merge-v0 with the project's networks (symco_sumo.sb3).

Every test but the import-error one needs SB3 (``pip install 'symco-sumo[sb3]'``) and
skips cleanly without it. libsumo runs one simulation per process: each test closes its
env before the next one starts.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

VM_CPU_UINT8 = dict(
    observation="velocity_map", observation_options={"preset": "cpu", "dtype": "uint8"}
)
IMAGE_NETWORKS = ("conv3d", "mnih2013", "egorov2016", "toghi2021")


@pytest.fixture(scope="module")
def sb3():
    return pytest.importorskip("stable_baselines3")


@pytest.fixture(scope="module", autouse=True)
def one_torch_thread():
    """Two threads on a shared 2-core machine spin against SUMO and each other."""
    import torch

    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


@pytest.fixture
def gym_env():
    """Factory of gymnasium.make("symco_sumo/Merge-v0", ...) envs, all closed at the end."""
    import gymnasium

    import symco_sumo  # noqa: F401  (registers the env)

    made = []

    def factory(wrapper=None, **options):
        env = gymnasium.make("symco_sumo/Merge-v0", **options)
        env = wrapper(env) if wrapper else env
        made.append(env)
        return env

    yield factory
    for env in made:
        env.close()


def _policy_kwargs(network="conv3d"):
    from symco_sumo.sb3 import QNetworkExtractor

    return dict(
        features_extractor_class=QNetworkExtractor,
        features_extractor_kwargs=dict(network=network),
        net_arch=[],
    )


def test_import_without_sb3_says_how_to_install():
    code = "import sys; sys.modules['stable_baselines3'] = None; import symco_sumo.sb3"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode != 0
    assert "ImportError" in r.stderr and "pip install 'symco-sumo[sb3]'" in r.stderr


@pytest.mark.parametrize("network", IMAGE_NETWORKS)
def test_extractor_is_the_networks_trunk(sb3, network):
    """Features of a uint8 space fed as SB3 feeds it (float 0..255) = the project's network
    without its last layer fed the uint8 tensor; a float32 space is used unscaled."""
    import torch
    from gymnasium import spaces

    from symco_sumo.agents.networks import make_network
    from symco_sumo.sb3 import QNetworkExtractor

    shape = (4, 10, 64, 16)
    ex8 = QNetworkExtractor(spaces.Box(0, 255, shape, np.uint8), network=network)
    ex32 = QNetworkExtractor(spaces.Box(0.0, 1.0, shape, np.float32), network=network)
    ex32.load_state_dict(ex8.state_dict())
    full = make_network(network, shape, n_actions=5)
    assert ex8.features_dim == full.head[1].out_features
    full.load_state_dict(ex8.network.state_dict(), strict=False)  # all but the last layer
    x = torch.randint(
        0, 256, (3, *shape), dtype=torch.uint8, generator=torch.Generator().manual_seed(0)
    )
    with torch.no_grad():
        f = ex8(x.float())  # SB3's preprocess_obs: a 4-D uint8 Box is cast, not scaled
        np.testing.assert_allclose(f, ex8(x), rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(f, ex32(x.float() / 255.0), rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(full.head[-1](f), full(x), rtol=1e-5, atol=1e-5)
    assert f.shape == (3, ex8.features_dim) and (f >= 0).all()  # after the hidden ReLU
    assert ex8(x.float()).abs().sum() != ex8(x.float() * 255).abs().sum()  # scaling is real


def test_extractor_rejects_non_stack_spaces(sb3):
    from gymnasium import spaces

    from symco_sumo.sb3 import QNetworkExtractor

    with pytest.raises(ValueError, match=r"\(16, 8\)"):
        QNetworkExtractor(spaces.Box(-1.0, 1.0, (16, 8), np.float32))
    with pytest.raises(ValueError, match="int16"):
        QNetworkExtractor(spaces.Box(0, 9, (4, 10, 64, 16), np.int16))
    with pytest.raises(ValueError, match="'resnet'"):
        QNetworkExtractor(spaces.Box(0, 255, (4, 10, 64, 16), np.uint8), network="resnet")


def test_ppo_learns_on_velocity_maps(sb3, gym_env):
    from stable_baselines3 import PPO

    env = gym_env(**VM_CPU_UINT8)
    assert (
        env.observation_space.shape == (4, 10, 64, 16) and env.observation_space.dtype == np.uint8
    )
    model = PPO(
        "CnnPolicy",
        env,
        n_steps=128,
        batch_size=64,
        n_epochs=1,
        device="cpu",
        seed=0,
        policy_kwargs=_policy_kwargs("conv3d"),
    )
    before = [p.detach().clone() for p in model.policy.features_extractor.parameters()]
    model.learn(total_timesteps=256)
    assert model.num_timesteps == 256
    after = list(model.policy.features_extractor.parameters())
    assert any(not np.allclose(a.detach(), b) for a, b in zip(after, before, strict=True))
    action, _ = model.predict(env.observation_space.sample(), deterministic=True)
    assert env.action_space.contains(int(action))


def test_dqn_learns_on_velocity_maps(sb3, gym_env):
    from stable_baselines3 import DQN

    env = gym_env(**VM_CPU_UINT8)
    model = DQN(
        "CnnPolicy",
        env,
        buffer_size=512,
        learning_starts=64,
        batch_size=32,
        train_freq=4,
        target_update_interval=100,
        device="cpu",
        seed=0,
        policy_kwargs=_policy_kwargs("conv3d"),
        optimize_memory_usage=True,
        replay_buffer_kwargs=dict(handle_timeout_termination=False),
    )
    model.learn(total_timesteps=256)
    assert model.num_timesteps == 256
    assert model._n_updates == (256 - 64) // 4  # gradient steps happened
    # the SB3 Q-network is the project's Conv3D: trunk + Linear(512, 5)
    assert [type(m).__name__ for m in model.q_net.q_net] == ["Linear"]
    assert model.q_net.q_net[0].in_features == 512 and model.q_net.q_net[0].out_features == 5
    assert model.replay_buffer.observations.dtype == np.uint8


def test_replay_bytes_per_transition_match_sb3(sb3):
    from gymnasium import spaces
    from stable_baselines3.common.buffers import ReplayBuffer

    from symco_sumo.observe.config import VelocityMapConfig
    from symco_sumo.sb3 import replay_bytes_per_transition

    actions = spaces.Discrete(5)
    cpu = spaces.Box(0, 255, VelocityMapConfig.cpu().stack_shape, np.uint8)
    assert cpu.shape == (4, 10, 64, 16)
    for optimize in (False, True):
        buf = ReplayBuffer(
            16,
            cpu,
            actions,
            device="cpu",
            optimize_memory_usage=optimize,
            handle_timeout_termination=not optimize,
        )
        arrays = [buf.observations, buf.actions, buf.rewards, buf.dones, buf.timeouts]
        arrays += [] if optimize else [buf.next_observations]
        assert sum(a.nbytes for a in arrays) == 16 * replay_bytes_per_transition(
            cpu, actions, optimize
        )
    # the figures docs/sb3.md quotes
    assert replay_bytes_per_transition(cpu, actions) == 2 * 40_960 + 20
    paper = spaces.Box(0, 255, VelocityMapConfig.paper().stack_shape, np.uint8)
    assert paper.shape == (4, 10, 512, 64)
    assert replay_bytes_per_transition(paper, actions) == 2 * 1_310_720 + 20
    assert replay_bytes_per_transition(paper, actions, optimize_memory_usage=True) == 1_310_720 + 20


@pytest.mark.parametrize("wrapper", ["RecordEpisodeStatistics", "Monitor"])
def test_episode_statistics_wrappers_run_to_two_episode_ends(gym_env, wrapper):
    import gymnasium

    if wrapper == "Monitor":
        wrap = pytest.importorskip("stable_baselines3.common.monitor").Monitor
    else:
        wrap = gymnasium.wrappers.RecordEpisodeStatistics
    env = gym_env(wrapper=wrap, observation="kinematics")
    env.reset(seed=0)
    ends = []
    steps = total = 0
    while len(ends) < 2:
        _, reward, terminated, truncated, info = env.step(1)
        steps += 1
        total += reward
        if terminated or truncated:
            assert "metrics" in info and "crashed" in info["metrics"]  # the env's own key
            assert info["episode"]["l"] == steps
            assert info["episode"]["r"] == pytest.approx(total, abs=1e-5)
            ends.append(info["episode"])
            steps = total = 0
            env.reset()
    if wrapper == "Monitor":
        assert env.get_episode_lengths() == [int(e["l"]) for e in ends]


def test_dummy_vec_env_holds_two_envs_in_one_process(sb3):
    """A DummyVecEnv of two: the second env runs SUMO over TraCI (libsumo: one simulation
    per process), and both step."""
    from stable_baselines3.common.env_util import make_vec_env

    def make_env():
        import gymnasium

        import symco_sumo  # noqa: F401

        return gymnasium.make("symco_sumo/Merge-v0", observation="kinematics")

    vec = make_vec_env(make_env, n_envs=2)
    try:
        obs = vec.reset()
        assert obs.shape[0] == 2
        _, rewards, _, _ = vec.step(np.array([1, 1]))
        assert rewards.shape == (2,)
    finally:
        vec.close()


# the recipe of docs/sb3.md, sized down: PPO over two SUMO processes
SUBPROC_SCRIPT = textwrap.dedent(
    """
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    import symco_sumo  # registers symco_sumo/Merge-v0
    from symco_sumo.sb3 import QNetworkExtractor


    if __name__ == "__main__":
        torch.set_num_threads(1)
        # the plain id, as SB3 users write it (make_vec_env adds render_mode="rgb_array")
        env = make_vec_env("symco_sumo/Merge-v0", n_envs=2, vec_env_cls=SubprocVecEnv,
                           env_kwargs=dict(observation="velocity_map",
                                           observation_options={"preset": "cpu", "dtype": "uint8"}))
        model = PPO("CnnPolicy", env, n_steps=128, batch_size=64, n_epochs=1, device="cpu", seed=0,
                    policy_kwargs=dict(features_extractor_class=QNetworkExtractor,
                                       features_extractor_kwargs=dict(network="conv3d"), net_arch=[]))
        model.learn(total_timesteps=256)
        print("timesteps", model.num_timesteps, "episodes", len(model.ep_info_buffer))
        env.close()
    """
)


def test_ppo_on_subproc_vec_env(sb3, tmp_path):
    script = tmp_path / "train.py"
    script.write_text(SUBPROC_SCRIPT)
    r = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=240
    )
    assert r.returncode == 0, r.stderr[-3000:]
    words = r.stdout.split()
    assert words[:2] == ["timesteps", "256"]  # 2 envs x 128 steps
    assert int(words[3]) >= 2 * 2  # 128 steps per env, <= 18 per episode: Monitor saw many ends


@pytest.mark.filterwarnings("ignore:.*render_mode")
def test_make_accepts_render_mode(gym_env):
    gym_env(observation="kinematics", render_mode="rgb_array")


def test_maskable_ppo_reads_the_envs_action_masks(sb3, gym_env):
    """sb3-contrib's MaskablePPO finds MergeGymEnv.action_masks() through gymnasium.make's
    wrappers, learns, and predicts only open actions (on merge_paper no lane change is)."""
    contrib = pytest.importorskip("sb3_contrib")
    from sb3_contrib.common.maskable.utils import get_action_masks

    env = gym_env(observation="kinematics")
    model = contrib.MaskablePPO(
        "MlpPolicy", env, n_steps=64, batch_size=32, n_epochs=1, device="cpu", seed=0
    )
    model.learn(total_timesteps=64)
    assert model.num_timesteps == 64
    obs, info = env.reset(seed=0)
    masks = get_action_masks(model.get_env())[0]
    np.testing.assert_array_equal(masks, info["action_mask"].astype(bool))
    assert not masks[0] and not masks[2]  # LANE_LEFT, LANE_RIGHT
    for _ in range(20):
        action, _ = model.predict(obs, action_masks=masks, deterministic=False)
        assert masks[int(action)]


SUBPROC_PREFIX_SCRIPT = textwrap.dedent(
    """
    import numpy as np
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    if __name__ == "__main__":  # no `import symco_sumo` here: the id's prefix imports it
        env = make_vec_env("symco_sumo:symco_sumo/Merge-v0", n_envs=2, vec_env_cls=SubprocVecEnv,
                           env_kwargs=dict(observation="kinematics"))
        obs = env.reset()
        env.step(np.array([1, 1]))
        print("envs", obs.shape[0])
        env.close()
    """
)


def test_subproc_vec_env_with_the_module_prefixed_id(sb3, tmp_path):
    """A worker process knows a Gymnasium id only once `symco_sumo` is imported there; the
    `module:id` form makes Gymnasium import it, from a script that does not (docs/sb3.md)."""
    script = tmp_path / "plain.py"
    script.write_text(SUBPROC_PREFIX_SCRIPT)
    r = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=240
    )
    assert r.returncode == 0, r.stderr[-3000:]
    assert "envs 2" in r.stdout
