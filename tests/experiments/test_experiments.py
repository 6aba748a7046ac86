"""`symco experiment` / `symco plot` end to end at the tiny budget, and resuming."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from tests.conftest import ROOT, run_symco, squash

TINY = ("--budget", "tiny", "--seeds", "1", "--randomness-levels", "low", "--quiet")


def symco(*args):
    return run_symco(*args, env={"SYMCO_TRIAL_THREADS": "1"})


def symco_process(*args):
    """In a subprocess of its own: Ray's local mode started inside the test process took
    minutes (and stays initialised for the tests after it)."""
    env = dict(os.environ, SYMCO_TRIAL_THREADS="1")
    return subprocess.run(
        [sys.executable, "-m", "symco_sumo.commands", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
    )


def figures(d: Path) -> set[str]:
    return {p.name for p in (d / "figures").glob("*")}


@pytest.fixture(scope="module")
def settings_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("settings")
    r = symco("experiment", "settings", *TINY, "--settings", "HV+E,HV+SC", "--out", out)
    assert r.returncode == 0, r.stderr
    return out, r


def test_settings_end_to_end(settings_run):
    out, r = settings_run
    table = pd.read_csv(out / "results.csv")
    assert list(table["group"]) == ["HV+E", "HV+SC"]
    assert set(table["randomness"]) == {"low"}
    for col in ("C %", "C % lo", "C % hi", "MF %", "DT m", "DT m lo", "DT m hi"):
        assert col in table and table[col].notna().all()
    assert (table["episodes"] == 2).all()
    assert set(table["MF % per seed"].astype(str)) <= {
        "0.0",
        "50.0",
        "100.0",
    }  # one seed, 2 episodes
    assert "| HV+SC | low |" in squash((out / "results.md").read_text())
    cost = pd.read_csv(out / "cost.csv")  # every finished trial's minutes, and their sum
    assert list(cost["trial"]) == ["HV_E-s0", "HV_SC-s0"] and (cost["train_min"] > 0).all()
    assert (cost["eval_min"] > 0).all() and "training episodes" in (out / "cost.md").read_text()
    terms = pd.read_csv(out / "terms.csv")  # the raw reward terms of the same rows
    assert list(terms["group"]) == ["HV+E", "HV+SC"] and terms["sympathetic"].notna().all()
    assert "| HV+SC | low |" in squash((out / "terms.md").read_text())
    done = json.loads((out / "trials" / "HV_SC-s0" / "DONE.json").read_text())
    assert set(done["eval_s"]) == {"low"} and done["train_s"] > 0 and done["commit"]
    assert "HV+SC" in r.stdout
    for name in ("trajectories", "distance", "guide_speed", "training"):
        assert {f"{name}.png", f"{name}.pdf"} <= figures(out)
    trial = out / "trials" / "HV_SC-s0"
    assert (trial / "DONE.json").exists() and (trial / "train" / "policy.pt").exists()
    eps = pd.read_csv(trial / "eval_low" / "episodes.csv")
    assert len(eps) == 2 and eps["fcd_file"].notna().all()
    assert len(list((trial / "eval_low" / "fcd").glob("episode_*.xml.gz"))) == 2
    assert not list(out.glob("trials/*/eval_*.part"))


def test_architectures_and_plot(tmp_path):
    r = symco(
        "experiment",
        "architectures",
        *TINY,
        "--networks",
        "conv3d,occupancy_mlp",
        "--out",
        tmp_path,
    )
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(tmp_path / "results.csv")
    assert list(table["group"]) == ["conv3d", "occupancy_mlp"]
    assert (table["experiment"] == "architectures").all()
    md = (
        tmp_path / "results.md"
    ).read_text()  # the paper's row beside ours; it has no occupancy row
    assert (
        "paper C / MF / DT" in md and "| 3.3 / 0.2 / 334 |" in squash(md) and "| — |" in squash(md)
    )
    cfg = json.loads(
        (tmp_path / "trials" / "occupancy_mlp-s0" / "train" / "config.json").read_text()
    )
    assert cfg["config"]["dqn"]["network"] == "mlp"
    assert cfg["config"]["env"]["observation"]["kind"] == "occupancy_grid"
    pdf = (tmp_path / "figures" / "distance.pdf").read_bytes()
    shutil.rmtree(tmp_path / "figures")
    (tmp_path / "results.csv").unlink()
    models = tmp_path / "models" / "architectures"
    r = symco("plot", tmp_path, "--quiet", "--models", models)
    assert r.returncode == 0, r.stderr
    assert {"training.png", "training.pdf", "distance.png"} <= figures(tmp_path)
    assert (
        tmp_path / "figures" / "distance.pdf"
    ).read_bytes() == pdf  # the same results, the same bytes
    assert (tmp_path / "results.csv").exists()
    # each group's lowest-seed network, with a card naming its trial and test results
    assert sorted(p.name for p in models.iterdir()) == [
        "README.md",
        "conv3d_seed0.pt",
        "occupancy_mlp_seed0.pt",
    ]
    card = (models / "README.md").read_text()
    assert (
        "| `occupancy_mlp_seed0.pt` | occupancy_mlp seed 0 | 3 |" in squash(card)
        and "low 0.0 / " in card
    )
    r = symco(
        "evaluate",
        "--checkpoint",
        models / "occupancy_mlp_seed0.pt",
        "--episodes",
        1,
        "--out",
        tmp_path / "e",
        "--quiet",
    )
    assert r.returncode == 0, r.stderr


def test_svo_sweep(tmp_path):
    r = symco("experiment", "svo", *TINY, "--ratios", "0,4", "--out", tmp_path)
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(tmp_path / "results.csv")
    assert list(table["ratio"]) == [0.0, 4.0]
    assert {"svo.png", "svo.pdf", "guide_speed.png"} <= figures(tmp_path)
    cfg = json.loads((tmp_path / "trials" / "svo4-s0" / "train" / "config.json").read_text())
    assert cfg["config"]["env"]["reward"]["lambda_s"] == 8.0  # λS = 4 · (λC + λE)


def test_rerun_recomputes_only_what_is_missing(settings_run, tmp_path):
    src, _ = settings_run
    out = tmp_path / "exp"
    shutil.copytree(src, out)
    keep, redo = out / "trials" / "HV_E-s0", out / "trials" / "HV_SC-s0"
    kept_files = [p for p in keep.rglob("*") if p.is_file()]
    before = {p: p.stat().st_mtime_ns for p in kept_files}
    ckpt_before = (redo / "train" / "checkpoint.pt").stat().st_mtime_ns
    (redo / "DONE.json").unlink()
    shutil.rmtree(redo / "eval_low")
    r = symco("experiment", "settings", *TINY, "--settings", "HV+E,HV+SC", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "1 run, 1 already done" in r.stdout
    assert {p: p.stat().st_mtime_ns for p in kept_files} == before
    assert (redo / "DONE.json").exists() and (redo / "eval_low" / "episodes.csv").exists()
    # finished training is not repeated
    assert (redo / "train" / "checkpoint.pt").stat().st_mtime_ns == ckpt_before

    # an interrupted training run (checkpoint, no DONE) resumes from its checkpoint
    (redo / "DONE.json").unlink()
    shutil.rmtree(redo / "eval_low")
    state = redo / "train" / "trainer_state.json"
    state.write_text(json.dumps({"episode": 2}))
    r = symco("experiment", "settings", *TINY, "--settings", "HV+SC", "--out", out)
    assert r.returncode == 0, r.stderr
    assert json.loads(state.read_text())["episode"] == 3
    log = pd.read_csv(redo / "train" / "train_log.csv")
    assert list(log["episode"]) == [0, 1, 2]


def test_a_run_shared_by_two_experiments_is_trained_once(settings_run, tmp_path):
    """The sweep's λS = 0.5·(λC + λE) is the settings grid's HV+SC: --reuse copies the
    finished trial, relabelled, and trains only what is new."""
    src, _ = settings_run
    out = tmp_path / "svo"
    r = symco("experiment", "svo", *TINY, "--ratios", "0.5,0.25", "--reuse", src, "--out", out)
    assert r.returncode == 0, r.stderr
    assert "svo0.5-s0: the same run as finished" in r.stdout and "1 run, 1 already done" in r.stdout
    copy, orig = out / "trials" / "svo0.5-s0", src / "trials" / "HV_SC-s0"
    assert json.loads((copy / "trial.json").read_text())["reused_from"]["name"] == "HV_SC-s0"
    assert (copy / "model.pt").read_bytes() == (orig / "model.pt").read_bytes()
    done, done0 = (json.loads((d / "DONE.json").read_text()) for d in (copy, orig))
    assert done["train_s"] == done0["train_s"] and done["experiment"] == "svo"
    assert done["evaluations"] == {"low": str(copy / "eval_low" / "episodes.csv")}
    eps, eps0 = (pd.read_csv(d / "eval_low" / "episodes.csv") for d in (copy, orig))
    assert (eps["ratio"] == 0.5).all() and (eps["experiment"] == "svo").all()
    assert eps["crashed"].tolist() == eps0["crashed"].tolist()
    assert not (out / "trials" / "svo0.25-s0" / "trial.json").read_text().count("reused_from")
    table = pd.read_csv(out / "results.csv")
    assert sorted(table["ratio"]) == [0.25, 0.5]
    cost = (out / "cost.md").read_text()  # counted once: in the folder that trained it
    assert "svo0.5-s0 (run once, in" in cost and "\n1 trials," in cost
    # a rerun finds both finished and copies nothing again
    r = symco("experiment", "svo", *TINY, "--ratios", "0.5,0.25", "--reuse", src, "--out", out)
    assert r.returncode == 0 and "0 run, 2 already done" in r.stdout and "copied" not in r.stdout
    # the whole reproduction's cost counts the shared run once
    r = subprocess.run(
        [sys.executable, "scripts/reproduce_paper.py", "--cost-of", src, out, "--out", tmp_path],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    total = pd.read_csv(tmp_path / "cost.csv").set_index("experiment")
    assert total.loc["all", "trials"] == 4 and total.loc["all", "trained here"] == 3
    assert total.loc["svo", "trained here"] == 1 and total.loc["settings", "trained here"] == 2
    assert "3 trainings of 4 trials" in (tmp_path / "cost.md").read_text()
    r = subprocess.run(
        [
            sys.executable,
            "scripts/reproduce_paper.py",
            "--cost-of",
            src,
            "--cores",
            "0",
            "--out",
            tmp_path / "c0",
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2 and "--cores" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "c0").exists()


def test_training_curves_leave_out_unfinished_trials(settings_run, tmp_path):
    from symco_sumo.experiments.figures import _trials, training_logs

    src, _ = settings_run
    out = tmp_path / "exp"
    shutil.copytree(src, out)
    assert sorted(training_logs(_trials(out))) == ["HV+E", "HV+SC"]
    (out / "trials" / "HV_SC-s0" / "DONE.json").unlink()  # training or evaluating still
    assert sorted(training_logs(_trials(out))) == ["HV+E"]


def test_reuse_matches_the_whole_run():
    from symco_sumo.experiments.grid import _same_run, build_trials

    sett = {t["name"]: t for t in build_trials("settings", "s", budget="tiny", seeds=2)}
    arch = {t["name"]: t for t in build_trials("architectures", "a", budget="tiny", seeds=2)}
    svo = {t["name"]: t for t in build_trials("svo", "v", budget="tiny", seeds=1)}
    assert _same_run(arch["conv3d-s1"], sett["HV_SC-s1"]) and not _same_run(
        arch["conv3d-s1"], sett["HV_SC-s0"]
    )
    assert _same_run(svo["svo0-s0"], sett["HV_C-s0"]) and not _same_run(
        svo["svo0.25-s0"], sett["HV_SC-s0"]
    )
    assert not _same_run(arch["mnih2013-s0"], sett["HV_SC-s0"])
    other = build_trials("settings", "s", budget="tiny", seeds=1, test_episodes=5)
    assert not _same_run(other[3], sett["HV_SC-s0"])  # same training, other test episodes


def test_reuse_of_a_folder_without_trials_is_a_clear_error(tmp_path):
    r = symco(
        "experiment",
        "svo",
        *TINY,
        "--ratios",
        "0.5",
        "--reuse",
        tmp_path / "nope",
        "--out",
        tmp_path / "o",
    )
    assert r.returncode == 2 and "--reuse" in r.stderr and "no trials/" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "o").exists()


def test_changed_budget_is_refused(settings_run):
    out, _ = settings_run
    r = symco(
        "experiment", "settings", *TINY, "--episodes", "5", "--settings", "HV+E", "--out", out
    )
    assert r.returncode == 2
    assert "train_episodes" in r.stderr and "Traceback" not in r.stderr


def test_help_lists_every_option():
    for sub, extra in (
        ("settings", ["--settings", "--network"]),
        ("architectures", ["--networks", "--setting", "--mission"]),
        ("svo", ["--ratios", "--mission", "--network"]),
    ):
        r = symco("experiment", sub, "--help")
        assert r.returncode == 0
        for opt in (
            "--budget",
            "--episodes",
            "--test-episodes",
            "--seeds",
            "--randomness-levels",
            "--workers",
            "--ray",
            "--out",
            "--scenario",
            "--net",
            *extra,
        ):
            assert opt in r.stdout, (sub, opt)
    r = symco("plot", "--help")
    assert r.returncode == 0 and "DIR" in r.stdout


def test_bad_input_exits_2(tmp_path):
    r = symco("experiment", "settings", *TINY, "--settings", "HV+X", "--out", tmp_path)
    assert r.returncode == 2 and "--settings" in r.stderr
    r = symco("plot", tmp_path / "nothing")
    assert r.returncode == 2 and "not an experiment directory" in r.stderr


def test_grid_definitions(tmp_path):
    from symco_sumo.experiments.grid import build_trials, train_config

    assert len(build_trials("settings", tmp_path, seeds=2)) == 16
    arch = build_trials("architectures", tmp_path)
    assert [t["network"] for t in arch] == ["conv3d", "mnih2013", "egorov2016", "toghi2021", "mlp"]
    assert arch[-1]["group"] == "occupancy_mlp" and arch[-1]["observation"] == "occupancy_grid"
    seed_major = build_trials("settings", tmp_path, seeds=2)
    assert [t["name"] for t in seed_major[7:9]] == [
        "AV_SC-s0",
        "HV_E-s1",
    ]  # every cell's seed 0 first
    assert {(t["mission"], t["setting"]) for t in arch} == {("hv", "SC")}
    svo = build_trials("svo", tmp_path, budget="paper")
    assert [t["ratio"] for t in svo] == [0, 0.25, 0.5, 1, 2, 4]
    assert svo[0]["train_episodes"] == 15_000 and svo[0]["test_episodes"] == 3_000
    reward = train_config(svo[2]).env.reward
    assert (reward.lambda_e, reward.lambda_c, reward.lambda_s) == (1.0, 1.0, 1.0)
    reward = train_config(svo[4]).env.reward  # ratio 2: λS = 2 · (λC + λE)
    assert (reward.lambda_e, reward.lambda_c, reward.lambda_s) == (1.0, 1.0, 4.0)
    assert train_config(arch[1]).dqn.network == "mnih2013"
    # full-cpu: the learning recipe rides on every trial and reaches its TrainConfig
    full = build_trials("settings", tmp_path, budget="full-cpu", settings=["AV+C"])[0]
    assert (full["train_episodes"], full["test_episodes"]) == (600, 200)
    cfg = train_config(full)
    assert (
        cfg.schedule == "simultaneous" and cfg.dqn.network_width == 0.5 and cfg.validate_every == 10
    )
    assert (
        cfg.dqn.loss == "mse"
        and cfg.dqn.replay_capacity == 50_000
        and cfg.env.observation.history == 5
    )
    assert cfg.validate_screen == 10
    assert cfg.env.mission == "av" and cfg.episodes == 600


def test_another_network_is_part_of_every_trial(tmp_path):
    """--scenario / --net: the network every trial trains and tests on, read before any
    trial starts; the default leaves the trial definitions as they were."""
    from symco_sumo.errors import SymcoError
    from symco_sumo.experiments.grid import build_trials, train_config
    from tests.conftest import NETS

    default = build_trials("settings", tmp_path, settings=["HV+SC"])[0]
    assert "scenario" not in default and "net_path" not in default
    assert build_trials("settings", tmp_path, settings=["HV+SC"], scenario="merge_paper") == [
        default
    ]
    t = build_trials("settings", tmp_path, settings=["HV+SC"], scenario="merge_2lane")[0]
    assert train_config(t).env.scenario == "merge_2lane"
    t = build_trials("svo", tmp_path, ratios=[1.0], net=str(NETS["merge_curve"]))[0]
    env = train_config(t).env
    assert env.net_path == str(NETS["merge_curve"]) and env.scenario is None
    with pytest.raises(SymcoError, match="merge_nowhere"):
        build_trials("settings", tmp_path, scenario="merge_nowhere")
    with pytest.raises(SymcoError, match="no such file"):
        build_trials("settings", tmp_path, net=str(tmp_path / "missing.net.xml"))


def test_a_trial_on_another_network(tmp_path):
    r = symco(
        "experiment",
        "settings",
        *TINY,
        "--settings",
        "HV+SC",
        "--scenario",
        "merge_2lane",
        "--out",
        tmp_path,
    )
    assert r.returncode == 0, r.stderr
    rows = pd.read_csv(tmp_path / "trials" / "HV_SC-s0" / "eval_low" / "episodes.csv")
    assert set(rows["network"]) == {"merge_2lane"} and set(rows["q_network"]) == {"conv3d"}
    # the same folder on the default network is another trial: refused, naming the field
    r = symco("experiment", "settings", *TINY, "--settings", "HV+SC", "--out", tmp_path)
    assert r.returncode == 2 and "scenario" in r.stderr and "Traceback" not in r.stderr
    # and so is another cell there: one folder, one network
    r = symco("experiment", "settings", *TINY, "--settings", "HV+E", "--out", tmp_path)
    assert r.returncode == 2 and "trained on merge_2lane, not merge_paper" in r.stderr
    assert not (tmp_path / "trials" / "HV_E-s0").exists()
    not_a_merge = tmp_path / "plain.net.xml"
    not_a_merge.write_text("<net/>")
    r = symco("experiment", "settings", *TINY, "--net", not_a_merge, "--out", tmp_path / "x")
    assert r.returncode == 2 and "plain.net.xml" in r.stderr and not (tmp_path / "x").exists()


def test_a_finished_trial_needs_only_its_committed_files(settings_run, tmp_path):
    """What a results folder keeps of a trial (trial.json, DONE.json, eval_*/ and the
    half-precision model.pt; train/ is left out) is a finished trial: a rerun skips it,
    and model.pt evaluates on its own."""
    src, _ = settings_run
    out = tmp_path / "committed"
    shutil.copytree(src, out, ignore=shutil.ignore_patterns("train"))
    trial = out / "trials" / "HV_SC-s0"
    assert not (trial / "train").exists() and (trial / "model.pt").exists()
    assert json.loads((trial / "DONE.json").read_text())["model"] == "model.pt"
    r = symco("experiment", "settings", *TINY, "--settings", "HV+E,HV+SC", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "0 run, 2 already done" in r.stdout and not (trial / "train").exists()
    r = symco(
        "evaluate",
        "--checkpoint",
        trial / "model.pt",
        "--episodes",
        1,
        "--out",
        tmp_path / "e",
        "--quiet",
    )
    assert r.returncode == 0, r.stderr


def test_ray_local_mode(tmp_path):
    pytest.importorskip("ray")
    r = symco_process(
        "experiment", "settings", *TINY, "--settings", "HV+E", "--ray", "local", "--out", tmp_path
    )
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "trials" / "HV_E-s0" / "DONE.json").exists()


def test_missing_ray_is_a_clear_error(tmp_path):
    try:
        import ray  # noqa: F401

        pytest.skip("ray is installed")
    except ImportError:
        pass
    r = symco(
        "experiment", "settings", *TINY, "--settings", "HV+E", "--ray", "local", "--out", tmp_path
    )
    assert r.returncode == 2 and "pip install 'symco-sumo[ray]'" in r.stderr
