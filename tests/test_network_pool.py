"""Pools of networks: ``--networks`` entries, an env that draws one
network per episode, training over a pool with validation networks apart, and evaluation
per network."""

from __future__ import annotations

import json
import os
import warnings

import numpy as np
import pandas as pd
import pytest

from symco_sumo.config import EnvConfig
from symco_sumo.errors import ConfigError, ScenarioError
from symco_sumo.scenarios import NETWORKS_DIR, draw_network, expand_networks
from tests.conftest import run_symco, squash

PAPER = str(NETWORKS_DIR / "merge_paper" / "merge_paper.net.xml")


def test_entries_expand_to_names_and_files_in_order_without_repeats(tmp_path):
    assert expand_networks(["merge_2lane", "merge_paper", "merge_2lane"]) == (
        "merge_2lane",
        "merge_paper",
    )
    assert expand_networks([PAPER]) == (PAPER,)
    # any folder: every .net.xml in it and one level below, sorted
    (tmp_path / "a").mkdir()
    for p in (tmp_path / "b.net.xml", tmp_path / "a" / "c.net.xml"):
        p.write_text("<net/>")
    (tmp_path / "a" / "notes.txt").write_text("")
    assert expand_networks([tmp_path]) == tuple(
        sorted([str(tmp_path / "b.net.xml"), str(tmp_path / "a" / "c.net.xml")])
    )
    # a `symco generate` folder: its qualified networks only
    gen = tmp_path / "gen"
    gen.mkdir()
    pd.DataFrame(
        {
            "seed": [1, 2, 3],
            "net": ["gen_1/gen_1.net.xml", "gen_2/gen_2.net.xml", "gen_3/gen_3.net.xml"],
            "status": ["qualified", "rejected", "qualified"],
        }
    ).to_csv(gen / "generated.csv", index=False)
    assert expand_networks([gen]) == (
        str(gen / "gen_1/gen_1.net.xml"),
        str(gen / "gen_3/gen_3.net.xml"),
    )


@pytest.mark.parametrize(
    ("entry", "needle"),
    [
        ("no_such_scenario", "is not a shipped scenario"),
        ("gen:5-2", "expected gen:A-B with generator seeds 0 <= A <= B"),
        ("gen:x", "expected gen:A-B"),
        ("", "an empty entry"),
    ],
)
def test_bad_entries_say_what_was_expected(entry, needle):
    with pytest.raises(ScenarioError, match=needle):
        expand_networks([entry])


def test_folders_without_networks_are_refused(tmp_path):
    with pytest.raises(ScenarioError, match="no .net.xml"):
        expand_networks([tmp_path])
    pd.DataFrame({"net": ["g/g.net.xml"], "status": ["rejected"]}).to_csv(
        tmp_path / "generated.csv", index=False
    )
    with pytest.raises(ScenarioError, match="no network there qualified"):
        expand_networks([tmp_path])


def test_generator_seeds_are_built_once_and_reused(tmp_path):
    nets = expand_networks(["gen:3-4"], generated_dir=tmp_path)
    assert nets == (
        str(tmp_path / "gen_3" / "gen_3.net.xml"),
        str(tmp_path / "gen_4" / "gen_4.net.xml"),
    )
    stamp = os.stat(nets[0]).st_mtime_ns
    assert expand_networks(["gen:3"], generated_dir=tmp_path) == nets[:1]
    assert os.stat(nets[0]).st_mtime_ns == stamp  # not rebuilt


def test_a_pool_excludes_single_network_overrides():
    with pytest.raises(ConfigError, match="either a pool of networks or net_path"):
        EnvConfig(networks=("merge_paper",), net_path=PAPER)
    with pytest.raises(ConfigError, match="networks: expected a list"):
        EnvConfig(networks="merge_paper")
    assert EnvConfig.from_dict(EnvConfig(networks=("merge_paper",)).to_dict()).networks == (
        "merge_paper",
    )


def test_draws_depend_on_the_seed_only():
    draws = [draw_network(s, 3) for s in range(60)]
    assert draws == [draw_network(s, 3) for s in range(60)] and set(draws) == {0, 1, 2}
    assert {draw_network(s, 1) for s in range(10)} == {0}


def _episode(env, seed, options=None):
    obs, infos = env.reset(seed=seed, options=options)
    frames, rewards = [next(iter(obs.values()))], []
    while env.agents:
        obs, rew, _, _, _ = env.step({a: 1 for a in env.agents})
        rewards.append(sorted(rew.items()))
        if obs:
            frames.append(next(iter(obs.values())))
    return infos, frames, rewards, dict(env.last_metrics)


def test_a_pooled_episode_equals_the_same_episode_on_its_own_network(make_env):
    """After an episode on another network, the pool's episode on merge_2lane (SUMO
    reloaded, its own road frame and observer) is the one a merge_2lane env plays."""
    pool = make_env(networks=("merge_paper", "merge_2lane"), observation="velocity_map")
    _episode(pool, 1, {"network": "merge_paper"})
    infos, frames, rewards, metrics = _episode(pool, 4, {"network": 1})
    pool.close()
    assert infos["av_0"]["network"] == "merge_2lane" and pool.network_name == "merge_2lane"
    single = make_env(scenario="merge_2lane", observation="velocity_map")
    _, frames1, rewards1, metrics1 = _episode(single, 4)
    assert rewards == rewards1 and metrics == metrics1
    assert all(np.array_equal(a, b) for a, b in zip(frames, frames1, strict=True))


def test_reset_draws_or_takes_the_network(make_env):
    env = make_env(networks=("merge_paper", "merge_2lane", "merge_curve"))
    seen = {}
    for seed in range(8):
        _, infos = env.reset(seed=seed)
        seen[seed] = infos["av_0"]["network"]
        assert seen[seed] == env.network_names[draw_network(seed, 3)]
    assert len(set(seen.values())) >= 2
    with pytest.raises(ConfigError, match="'merge_x' is not in this env's networks"):
        env.reset(seed=0, options={"network": "merge_x"})
    with pytest.raises(ConfigError, match=r"expected an index in \[0, 3\)"):
        env.reset(seed=0, options={"network": 3})


def test_a_pool_env_draws_by_its_weights(make_env):
    """EnvConfig.network_weights weight the env's own draw (as --network-weights does the
    trainer's), and training adopts them; a wrong count or value says which field."""
    from symco_sumo.training import TrainConfig

    weights = (1.0, 9.0)
    env = make_env(networks=("merge_paper", "merge_2lane"), network_weights=weights)
    for seed in range(6):
        _, infos = env.reset(seed=seed)
        assert infos["av_0"]["network"] == env.network_names[draw_network(seed, 2, weights)]
    draws = [draw_network(s, 2, weights) for s in range(400)]
    assert draws.count(1) > 300  # 9 : 1; uniform would give about 200
    cfg = EnvConfig(networks=("merge_paper", "merge_2lane"), network_weights=weights, scenario=None)
    assert EnvConfig.from_dict(cfg.to_dict()) == cfg
    assert TrainConfig(env=cfg).network_weights == weights
    with pytest.raises(ConfigError, match="not two different lists"):
        TrainConfig(env=cfg, network_weights=(2.0, 1.0))
    with pytest.raises(
        ConfigError,
        match=r"EnvConfig.network_weights: expected one weight per entry of networks \(2\), got 1",
    ):
        EnvConfig(networks=("merge_paper", "merge_2lane"), network_weights=(1.0,))
    with pytest.raises(
        ConfigError, match="EnvConfig.network_weights: expected a list of finite numbers > 0"
    ):
        EnvConfig(networks=("merge_paper",), network_weights=(0.0,))


def test_training_draws_from_the_pool_and_validates_apart(tmp_path):
    from symco_sumo.agents.dqn import DQNConfig
    from symco_sumo.training import TrainConfig, Trainer

    env = EnvConfig(networks=("merge_paper", "merge_2lane"), scenario=None)
    dqn = DQNConfig.cpu().replace(learning_starts=8, batch_size=8, device="cpu", network_width=0.25)
    cfg = TrainConfig(
        env=env,
        dqn=dqn,
        episodes=6,
        checkpoint_every=6,
        validate_every=6,
        validate_episodes=2,
        schedule="simultaneous",
        validate_networks=("merge_curve",),
    )
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.worker_env.networks == ("merge_paper", "merge_2lane", "merge_curve")
    Trainer(cfg, tmp_path / "run", progress=False).run()
    log = pd.read_csv(tmp_path / "run" / "train_log.csv")
    assert set(log["network"]) <= {"merge_paper", "merge_2lane"}
    from symco_sumo.training.config import train_seed

    assert list(log["network"]) == [cfg.episode_network(train_seed(0, e)) for e in range(6)]
    vlog = pd.read_csv(tmp_path / "run" / "validation_log.csv")
    assert list(vlog["networks"]) == ["merge_curve"]
    # a validation network that is also a training network is refused
    with pytest.raises(ConfigError, match="merge_2lane is also a training network"):
        Trainer(cfg.replace(validate_networks=("merge_2lane",)), tmp_path / "other", progress=False)
    assert not (tmp_path / "other").exists()


def test_cli_trains_over_networks_and_evaluates_each(tmp_path):
    run = tmp_path / "run"
    r = run_symco(
        "train",
        "--schedule",
        "simultaneous",
        "--network-width",
        "0.25",
        "--networks",
        "merge_paper",
        "merge_2lane",
        "--validate-networks",
        "merge_curve",
        "--episodes",
        "2",
        "--validate-every",
        "2",
        "--validate-episodes",
        "1",
        "--out",
        run,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    config = json.loads((run / "config.json").read_text())
    config = config.get("config", config)
    assert config["env"]["networks"] == ["merge_paper", "merge_2lane"] and config[
        "validate_networks"
    ] == ["merge_curve"]
    out = tmp_path / "eval"
    r = run_symco(
        "evaluate",
        "--checkpoint",
        run,
        "--networks",
        "merge_2lane",
        "merge_curve",
        PAPER,
        "--episodes",
        "2",
        "--out",
        out,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(out / "networks.csv")
    assert list(table["role"]) == ["train", "validate", "train"] and list(table["episodes"]) == [
        2,
        2,
        2,
    ]
    episodes = pd.read_csv(out / "episodes.csv")
    assert list(episodes["seed"]) == [10000, 10001] * 3
    assert "| merge_curve | validate | 2 |" in squash((out / "networks.md").read_text())
    # bad input: one line, exit 2, nothing written
    for args, needle in (
        (("--networks", "nowhere"), "'nowhere' is not a shipped scenario"),
        (("--networks", "merge_paper", "--ramp-edge", "x"), "--networks: --routes"),
    ):
        r = run_symco(
            "evaluate", "--policy", "idle", *args, "--episodes", "1", "--out", tmp_path / "bad"
        )
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "bad").exists()


def test_cross_scenario_table_has_a_row_per_network_and_policy_and_resumes(tmp_path):
    """`symco evaluate --baselines`: the learned policy beside the idle and cooperative rows
    on each network; a rerun with the same --out plays nothing."""
    from pathlib import Path

    from tests.markdown_rows import md_rows

    model = (
        Path(__file__).resolve().parents[1] / "models" / "archive" / "sc_hv_sim_w05_polyak_v2.pt"
    )
    args = (
        "evaluate",
        "--baselines",
        "--checkpoint",
        model,
        "--networks",
        "merge_2lane",
        "merge_paper",
        "--episodes",
        "1",
        "--out",
        tmp_path,
    )
    r = run_symco(*args)
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(tmp_path / "cross_scenario.csv")
    assert list(table["network"]) == ["merge_2lane"] * 3 + ["merge_paper"] * 3
    assert list(table["role"].fillna("")) == ["", "", "held out", "", "", "train"]
    assert list(table.columns) == [
        "network",
        "premise",
        "policy",
        "shield",
        "role",
        "episodes",
        "crashed_pct",
        "crashed_ci_low",
        "crashed_ci_high",
        "merge_failed_pct",
        "merge_failed_ci_low",
        "merge_failed_ci_high",
        "distance_travelled_m",
        "shield_replaced_per_episode",
    ]
    rows = md_rows((tmp_path / "cross_scenario.md").read_text())
    assert [(row["network"], row["policy"], row["role"]) for row in rows] == [
        (net, policy, role)
        for net, role in (("merge_2lane", "held out"), ("merge_paper", "train"))
        for policy, role in (
            ("idle", ""),
            ("cooperative (scripted)", ""),
            ("learned sc_hv_sim_w05_polyak_v2.pt", role),
        )
    ]
    assert list(rows[0]) == [
        "network",
        "premise",
        "policy",
        "shield",
        "role",
        "crashed % [95 % CI]",
        "merge failed % [95 % CI]",
        "distance m",
        "replaced",
    ]
    r = run_symco(*args)  # every row is there: nothing is rerun
    assert r.returncode == 0, r.stderr
    assert "crashed" not in r.stdout.replace("crashed %", "")
    assert len(pd.read_csv(tmp_path / "cross_scenario.csv")) == 6
    # bad input: one line, exit 2, nothing written
    for extra, needle in (
        (("--policy", "idle"), "not allowed with argument --checkpoint"),
        (("--fcd-output", tmp_path / "fcd"), "--fcd-output"),
        (("--networks", "nowhere"), "nowhere"),
    ):
        r = run_symco(
            "evaluate",
            "--baselines",
            "--checkpoint",
            model,
            *extra,
            "--episodes",
            "1",
            "--out",
            tmp_path / "bad",
        )
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "bad").exists()
    r = run_symco("evaluate", "--baselines", "--policy", "idle", "--out", tmp_path / "bad")
    assert r.returncode == 2 and "--baselines: give one or more --checkpoint" in r.stderr
    r = run_symco(
        "evaluate", "--checkpoint", model, "--checkpoint", model, "--out", tmp_path / "bad"
    )
    assert r.returncode == 2 and "--checkpoint: one without --baselines" in r.stderr
    assert not (tmp_path / "bad").exists()


def test_avs_keep_the_lane_speed_limit_on_a_slow_network(tmp_path, make_env):
    """On an 80 km/h network (generator seed 13) the 25 m/s level is capped at 22.22 m/s:
    idle AVs follow the traffic instead of rear-ending it."""
    from symco_sumo.sim.generate import MergeSpec

    assert MergeSpec.sample(13).main_speed_kmh == 80
    (net,) = expand_networks(["gen:13"], generated_dir=tmp_path)
    env = make_env(networks=(net,))
    env.reset(seed=10000)
    limit = 80 / 3.6
    while env.agents:
        env.step({a: 1 for a in env.agents})
        snap = env.snapshot
        assert (snap.speed[snap.role == 1] <= limit + 0.05).all()
    assert not env.last_metrics["crashed"]


def test_pool_bad_input_is_one_line(tmp_path):
    """Huge draw weights are their ratios; a gen:A-B of more than 1,000 networks and an
    empty --init-from are one-line errors, with nothing built or written."""
    from symco_sumo.scenarios import draw_network

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow warning either
        draws = [draw_network(s, 2, [1e308, 1e308]) for s in range(200)]
    assert draws == [draw_network(s, 2, [1.0, 1.0]) for s in range(200)]
    r = run_symco(
        "train",
        "--networks",
        "gen:0-100000000",
        "--out",
        tmp_path / "r",
        "--generated-dir",
        tmp_path / "g",
    )
    assert (
        r.returncode == 2
        and "at most 1,000" in r.stderr
        and len(r.stderr.strip().splitlines()) == 1
    )
    assert not (tmp_path / "g").exists() and not (tmp_path / "r").exists()
    r = run_symco("train", "--init-from", "", "--out", tmp_path / "r")
    assert r.returncode == 2 and "--init-from" in r.stderr and not (tmp_path / "r").exists()
