"""SUMO-backed integration tests of the merge environment."""

import numpy as np
import pytest

import symco_sumo
from symco_sumo.errors import ConfigError
from symco_sumo.sim.control import ACCELERATE, IDLE, LANE_LEFT, LANE_RIGHT
from symco_sumo.snapshot import AV, MISSION


def run(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    while env.agents:
        obs, *_ = env.step({a: policy(a) for a in env.agents})
    return env.last_metrics


def test_pettingzoo_parallel_api(make_env):
    from pettingzoo.test import parallel_api_test

    parallel_api_test(make_env(), num_cycles=30)


@pytest.mark.parametrize("observation", ["kinematics", "velocity_map"])
def test_gymnasium_checker(observation):
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    env = gymnasium.make("symco_sumo/Merge-v0", observation=observation, disable_env_checker=True)
    try:
        # with its defaults: the render check opens a second env in this process (TraCI)
        check_env(env.unwrapped)
    finally:
        env.close()


def test_pettingzoo_seed_test():
    """Two envs of one seed in one process give the same episode, infos included."""
    from pettingzoo.test import parallel_seed_test, seed_test

    seed_test(lambda: symco_sumo.env(observation="kinematics"), num_cycles=20)  # the AEC view
    parallel_seed_test(lambda: symco_sumo.parallel_env(observation="kinematics"), num_cycles=20)


def test_same_seed_same_episode(make_env):
    env = make_env()
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 5, size=(18, 4))

    def trace(seed):
        obs, _ = env.reset(seed=seed)
        out = [np.concatenate([obs[a].ravel() for a in sorted(obs)])]
        t = 0
        while env.agents:
            obs, rew, *_ = env.step({a: int(actions[t, i]) for i, a in enumerate(env.agents)})
            out.append(
                np.concatenate(
                    [obs[a].ravel() for a in sorted(obs)] + [np.array(list(rew.values()))]
                )
            )
            t += 1
        return out, env.last_metrics

    a, ma = trace(7)
    b, mb = trace(7)
    c, _ = trace(8)
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b, strict=False))
    import pandas as pd

    assert pd.Series(ma).equals(pd.Series(mb))  # NaN (e.g. time to merge) equals NaN
    assert not np.array_equal(a[0], c[0])


@pytest.mark.parametrize("scenario", ["merge_paper", "merge_2lane", "merge_curve"])
def test_idle_fails_and_cooperative_merges(make_env, scenario):
    from symco_sumo.policies import CooperativePolicy
    from symco_sumo.rollout import run_episodes, scripted

    env = make_env(scenario=scenario)
    idle = run_episodes(env, lambda e, o: {a: IDLE for a in e.agents}, 6, seed=100, progress=False)
    coop = run_episodes(env, scripted(CooperativePolicy()), 6, seed=100, progress=False)
    # both shipped scenarios are competitive: idle AVs block the merge, cooperative ones open it
    assert idle["merge_failed"].mean() >= 0.8
    assert coop["merged"].mean() >= 0.8


def test_merged_means_driving_on_a_main_lane(make_env):
    from symco_sumo.policies import CooperativePolicy
    from symco_sumo.rollout import scripted

    env = make_env()
    policy = scripted(CooperativePolicy())
    env.reset(seed=1)
    seen_merged = False
    while env.agents:
        env.step(policy(env, None))
        snap = env.snapshot
        m = snap.index("mission")
        lane = env.backend.conn.vehicle.getLaneID("mission")
        assert snap.mission_merged == (lane in env.network.main_lanes_downstream)
        if snap.mission_merged:
            seen_merged = True
            assert snap.s[m] >= env.network.merge_s - 5.0
    assert seen_merged


def test_reckless_avs_can_crash(make_env):
    env = make_env()
    crashed = [run(env, lambda a: ACCELERATE, seed)["crashed"] for seed in range(3)]
    assert any(crashed)
    assert env.last_metrics["episode_length_s"] < 18.0  # a crash ends the episode


def test_impossible_lane_change_is_a_no_op(make_env):
    env = make_env()
    env.reset(seed=0)
    conn = env.backend.conn
    assert conn.vehicle.getLaneID("av_3") == "main_in_0"
    env.step({a: LANE_LEFT for a in env.agents})  # 1-lane road: no lane to the left
    env.step({a: LANE_RIGHT for a in env.agents})  # nor to the right
    assert conn.vehicle.getLaneID("av_3") == "main_in_0"
    assert env.backend.controller.states["av_3"].lane_changes == 0
    assert not env.snapshot.lane_changed.any()  # and the snapshot says so


def test_rewards_carry_named_terms(make_env):
    env = make_env(setting="SC")
    env.reset(seed=0)
    _, rewards, _, _, infos = env.step({a: IDLE for a in env.agents})
    for a in rewards:
        terms = infos[a]["reward_terms"]
        assert set(terms) >= {"egoistic", "cooperative", "sympathetic", "total"}
        assert rewards[a] == pytest.approx(terms["total"])


def test_mission_av_is_an_agent(make_env):
    env = make_env(mission="av")
    obs, _ = env.reset(seed=0)
    assert "mission" in obs and env.snapshot.role[env.snapshot.index("mission")] == MISSION
    assert sum(env.snapshot.role == AV) == 4


def test_a_second_simulation_in_a_process_runs_over_traci(make_env, recwarn):
    """libsumo runs one simulation per process: a second env open at the same time falls
    back to TraCI with one warning per process, and plays the same episode."""
    import symco_sumo.sim.backend as backend

    backend._FELL_BACK.clear()
    a = make_env()
    a.reset(seed=0)
    b, c = make_env(), make_env()
    b.reset(seed=0)
    c.reset(seed=0)
    assert (a.backend.backend, b.backend.backend, c.backend.backend) == (
        "libsumo",
        "traci",
        "traci",
    )
    assert [str(w.message) for w in recwarn if "TraCI instead" in str(w.message)] and len(
        [w for w in recwarn if "TraCI instead" in str(w.message)]
    ) == 1
    while a.agents:
        a.step({x: IDLE for x in a.agents})
        b.step({x: IDLE for x in b.agents})
    assert a.last_metrics == b.last_metrics
    c.close()
    a.close()
    a.close()  # twice is fine
    b.close()


def test_traci_backend_runs_beside_libsumo(make_env):
    a = make_env()
    a.reset(seed=3)
    b = make_env(backend="traci")
    b.reset(seed=3)
    for _ in range(3):
        a.step({x: IDLE for x in a.agents})
        b.step({x: IDLE for x in b.agents})
    sa = dict(zip(a.snapshot.ids, a.snapshot.s, strict=False))
    sb = dict(zip(b.snapshot.ids, b.snapshot.s, strict=False))
    assert sa.keys() == sb.keys()
    np.testing.assert_allclose([sa[k] for k in sa], [sb[k] for k in sa], atol=1e-6)


def test_both_sumo_readers_see_the_same_world(make_env):
    a = make_env(sumo_reader="subscription")
    assert (
        a.backend.reader == "subscription" and make_env().backend.reader == "calls"
    )  # auto + libsumo
    a.reset(seed=5)
    for _ in range(4):
        a.step({x: IDLE for x in a.agents})
    snap_a = a.snapshot
    a.close()
    b = make_env(sumo_reader="calls")
    b.reset(seed=5)
    for _ in range(4):
        b.step({x: IDLE for x in b.agents})
    snap_b = b.snapshot
    assert set(snap_a.ids) == set(snap_b.ids)
    for vid in snap_a.ids:
        i, j = snap_a.index(vid), snap_b.index(vid)
        assert snap_a.s[i] == pytest.approx(snap_b.s[j]) and snap_a.speed[i] == pytest.approx(
            snap_b.speed[j]
        )
        assert snap_a.role[i] == snap_b.role[j] and snap_a.on_main[i] == snap_b.on_main[j]
        assert snap_a.accel[i] == pytest.approx(snap_b.accel[j]) and snap_a.d[i] == pytest.approx(
            snap_b.d[j]
        )
        assert snap_a.lane_index[i] == snap_b.lane_index[j] and snap_a.length[i] == snap_b.length[j]
        assert snap_a.odometer_m[i] == pytest.approx(snap_b.odometer_m[j])
        assert snap_a.speed_level[i] == snap_b.speed_level[j]


def test_render_mode_rgb_array_gives_the_top_view():
    import gymnasium

    env = gymnasium.make(
        "symco_sumo/Merge-v0",
        observation="kinematics",
        render_mode="rgb_array",
        disable_env_checker=True,
    )
    try:
        env.reset(seed=0)
        frame = env.render()
        assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
        assert frame.shape[0] > 100 and frame.shape[1] > 100 and frame.std() > 0  # a picture
    finally:
        env.close()
    with pytest.raises(ConfigError, match="render_mode"):
        symco_sumo.parallel_env(render_mode="ascii")
    with pytest.raises(ConfigError, match="unknown"):  # other unknown keywords stay errors
        symco_sumo.parallel_env(render_mod="rgb_array")


def test_any_64_bit_seed_works_and_repeats(make_env):
    from symco_sumo.environment import SUMO_SEED_LIMIT, sumo_seed

    big = 2**63 + 12345
    assert 0 <= sumo_seed(big) < SUMO_SEED_LIMIT and sumo_seed(7) == 7
    env = make_env()
    runs = []
    for _ in range(2):
        env.reset(seed=big)
        while env.agents:
            env.step({a: 1 for a in env.agents})
        runs.append(env.last_metrics)
    assert runs[0] == pytest.approx(runs[1], nan_ok=True)
    with pytest.raises(ConfigError, match="seed"):
        env.reset(seed=-1)


def test_episode_metrics_live_under_their_own_info_key():
    import gymnasium
    from gymnasium.wrappers import RecordEpisodeStatistics

    env = RecordEpisodeStatistics(
        gymnasium.make("symco_sumo/Merge-v0", observation="kinematics", disable_env_checker=True)
    )
    try:
        for seed in (0, 1):  # two episode ends through Gymnasium's own wrapper
            env.reset(seed=seed)
            done = False
            while not done:
                _, _, term, trunc, info = env.step(1)
                done = term or trunc
            assert {"r", "l", "t"} <= set(info["episode"]) and "merge_failed" in info["metrics"]
    finally:
        env.close()


def test_aec_view_passes_pettingzoo_api_test():
    from pettingzoo.test import api_test

    env = symco_sumo.env(observation="kinematics")
    try:
        api_test(env, num_cycles=30)
    finally:
        env.close()


def test_render_mode_human_means_sumo_gui():
    env = symco_sumo.parallel_env(observation="kinematics", render_mode="human")
    try:  # sumo-gui runs over TraCI; starting it needs a display, which reset() checks
        assert env.render_mode == "human" and env.config.gui and env.config.backend == "traci"
        assert env.render() is None
    finally:
        env.close()


def test_snapshot_carries_speed_levels_lane_changes_and_odometer(make_env):
    env = make_env()
    env.reset(seed=0)
    snap = env.snapshot
    rows = [snap.index(a) for a in env.agents]
    assert (snap.speed_level[rows] == 1).all() and (snap.target_speed_mps[rows] == 25.0).all()
    hv = int(np.flatnonzero(snap.role == 0)[0])
    assert snap.speed_level[hv] == -1 and np.isnan(snap.target_speed_mps[hv])  # not controlled
    env.step({a: ACCELERATE for a in env.agents})
    snap2 = env.snapshot
    rows2 = [snap2.index(a) for a in env.agents]
    assert (snap2.speed_level[rows2] == 2).all() and (snap2.target_speed_mps[rows2] == 35.0).all()
    assert not snap2.lane_changed.any() and (snap2.odometer_m[rows2] > snap.odometer_m[rows]).all()
    np.testing.assert_array_equal(snap2.prev_accel[rows2], snap.accel[rows])  # Δa for the reward


def test_gym_episode_metrics_are_whole_when_the_learning_av_leaves_first():
    import gymnasium

    # merge_2lane: 150 m of road after the merge, so av_0 (near the head) leaves the network
    # while the others still drive
    env = gymnasium.make(
        "symco_sumo/Merge-v0",
        agent="av_0",
        scenario="merge_2lane",
        observation="kinematics",
        disable_env_checker=True,
    )
    try:
        env.reset(seed=0)
        done, info = False, {}
        while not done:
            _, _, term, trunc, info = env.step(1)
            done = term or trunc
        assert info.get("left_network") and "merge_failed" in info["metrics"]
        assert info["metrics"]["episode_length_s"] == pytest.approx(18.0)  # the others drove on
    finally:
        env.close()


def test_episode_rows_carry_the_raw_reward_terms_that_make_up_the_return(make_env):
    """``return_<term>`` are the unweighted episode sums: the λ-weighted egoistic,
    cooperative and sympathetic sums give back ``mean_return``; the egoistic sum is its
    parts' sum, and a sympathetic AV's humans count even when λS is 0."""
    from symco_sumo.config import RewardConfig
    from symco_sumo.policies import CooperativePolicy
    from symco_sumo.rollout import TERM_COLUMNS, run_episodes, scripted

    reward = RewardConfig(lambda_e=1.0, lambda_c=0.5, lambda_s=0.0)
    env = make_env(mission="av", reward=reward)
    df = run_episodes(env, scripted(CooperativePolicy()), 3, seed=7, progress=False)
    assert set(TERM_COLUMNS) <= set(df.columns)
    weighted = (
        df["return_egoistic"] + 0.5 * df["return_cooperative"] + 0.0 * df["return_sympathetic"]
    )
    assert np.allclose(weighted, df["mean_return"])
    parts = df[
        [
            "return_speed",
            "return_collision",
            "return_lane_change",
            "return_accel_change",
            "return_mission",
        ]
    ]
    assert np.allclose(parts.sum(axis=1), df["return_egoistic"])
    assert (df["return_sympathetic"] > 0).all() and (df["return_cooperative"] > 0).all()


_ACCELERATE = 3  # sim.control's meta-action


def _crash(seed: int) -> tuple[int, list[str]]:
    """Every AV accelerating: the policy steps until the crash and the AVs in it."""
    from symco_sumo.environment import parallel_env

    env = parallel_env(observation="kinematics")
    try:
        env.reset(seed=seed)
        steps = 0
        while env.agents:
            _, _, terms, truncs, infos = env.step({a: _ACCELERATE for a in env.agents})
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


def test_the_gymnasium_view_renders_its_own_agent():
    """The Gymnasium env's frame follows its agent (av_2 here), not the guide AV, and is
    the quick numpy frame (a uint8 RGB array)."""
    from symco_sumo.environment import MergeGymEnv

    env = MergeGymEnv(agent="av_2", render_mode="rgb_array", observation="kinematics")
    try:
        env.reset(seed=0)
        frame = env.render()
        renderer, snap = env.parallel._renderer, env.parallel.snapshot
        assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
        assert renderer._window == renderer.frame_extent(snap, snap.index("av_2"))
    finally:
        env.close()
