"""scripts/bench_learning.py: the competence check and the median / speed-up table."""

from pathlib import Path

import pandas as pd
import pytest

from symco_sumo.training.config import TrainConfig
from tests.scripts.run_script import ROOT, load_script

_PATH = ROOT / "scripts" / "bench_learning.py"
bench = load_script(_PATH.name)


def _run(tmp_path: Path, name: str, vlog: list[dict], episodes: int = 6) -> Path:
    run = tmp_path / name
    run.mkdir()
    pd.DataFrame(
        {"episode": range(episodes), "wall_s": [60.0 * (e + 1) for e in range(episodes)]}
    ).to_csv(run / "train_log.csv", index=False)
    pd.DataFrame(vlog).to_csv(run / "validation_log.csv", index=False)
    return run


def test_competence_is_the_first_check_under_both_thresholds_at_low(tmp_path):
    # a multi-level check: the low columns decide, not the pooled ones
    run = _run(
        tmp_path,
        "multi",
        [
            {
                "episode": 2,
                "crashed": 0.5,
                "merge_failed": 0.5,
                "crashed_low": 0.06,
                "merge_failed_low": 0.0,
            },
            {
                "episode": 4,
                "crashed": 0.3,
                "merge_failed": 0.3,
                "crashed_low": 0.04,
                "merge_failed_low": 0.05,
            },
        ],
    )
    row = bench.summarize(run, "robust", 0)
    assert row["competent_at_episode"] == 4
    assert row["minutes_to_competence"] == pytest.approx(4.0)  # wall time after episode 3
    run = _run(
        tmp_path,
        "plain",
        [
            {"episode": 2, "crashed": 0.0, "merge_failed": 0.1},
            {"episode": 4, "crashed": 0.1, "merge_failed": 0.0},
        ],
    )
    assert bench.summarize(run, "today", 0)["competent_at_episode"] is None


def test_median_and_speedup_are_lower_bounds_when_a_run_never_got_there():
    table = pd.DataFrame(
        [
            {"recipe": "new", "seed": 0, "minutes_to_competence": 10.0, "limit_min": 30},
            {"recipe": "new", "seed": 1, "minutes_to_competence": 14.0, "limit_min": 30},
            {"recipe": "new", "seed": 2, "minutes_to_competence": None, "limit_min": 30},
            {"recipe": "today", "seed": 0, "minutes_to_competence": None, "limit_min": 40},
        ]
    )
    res = bench.median_table(table, "today").set_index("recipe")
    assert res.loc["new", "median_minutes"] == "14.0" and res.loc["new", "reached"] == 2
    assert res.loc["today", "median_minutes"] == "> 40.0"
    assert res.loc["new", "speedup"] == "> 2.86"  # 40 / 14, the baseline's time being a lower bound
    one_of_three = table.assign(minutes_to_competence=[10.0, None, None, 20.0])
    res = bench.median_table(one_of_three, "today").set_index("recipe")
    assert res.loc["new", "median_minutes"] == "> 30.0" and res.loc["new", "speedup"] == "n/a"
    assert res.loc["today", "speedup"] == "1.00"


def test_recipes_are_valid_train_configs():
    for name in bench.RECIPES:
        cfg = bench.config(name, seed=3, validate_every=50)
        assert cfg.seed == 3 and cfg.validate_episodes == 50
    assert bench.config("semi_sequential", 0, 50).schedule == "semi-sequential"
    # "base" is the base TrainConfig() the presets change, at the bench's budget
    budget = dict(episodes=1_000_000, validate_every=50, validate_episodes=50, checkpoint_every=50)
    assert bench.config("base", 0, 50) == TrainConfig(**budget)
    assert bench.config("default", 0, 50) == TrainConfig.preset("default", **budget)
    robust = bench.config("robust_ft", 0, 50)
    assert robust.train_randomness == (1.0, 2.0, 4.0, 4.0) and robust.dqn.network_width == 0.5
    assert robust.init_from.endswith("models/archive/sc_hv_sim_w05_polyak_t5_v2.pt")


def test_robust_is_the_first_check_under_the_bar_at_every_level(tmp_path):
    # crashed <= 5 % and merge failed <= 2 % at low, medium and high in one check
    levels = ("low", "medium", "high")

    def check(episode, crashed, failed):
        return {
            "episode": episode,
            "crashed": 0.0,
            "merge_failed": 0.0,
            **{f"crashed_{lv}": c for lv, c in zip(levels, crashed, strict=True)},
            **{f"merge_failed_{lv}": f for lv, f in zip(levels, failed, strict=True)},
        }

    run = _run(
        tmp_path, "ft", [check(2, (0, 0, 0), (0, 0, 0.04)), check(4, (0, 0.05, 0), (0.02, 0, 0))]
    )
    row = bench.summarize(run, "robust_ft", 0)
    assert row["robust_at_episode"] == 4 and row["minutes_to_robust"] == pytest.approx(4.0)
    assert row["competent_at_episode"] == 2
    run = _run(tmp_path, "low_only", [{"episode": 2, "crashed": 0.0, "merge_failed": 0.0}])
    assert "robust_at_episode" not in bench.summarize(run, "sim_w05", 0)


def test_symco_train_with_no_options_is_the_benchmarked_default_recipe(tmp_path):
    """`symco train --out DIR` builds the bench's "default" recipe (its budget aside)."""
    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args

    cfg = config_from_args(build_parser().parse_args(["train", "--out", str(tmp_path / "run")]))
    assert cfg.dqn.loss == "mse" and cfg.dqn.replay_capacity == 50_000 and cfg.validate_screen == 10
    assert (
        cfg.schedule == "simultaneous" and cfg.env.observation.history == 5 and cfg.episodes == 600
    )
    bench_cfg = bench.config("default", 0, 10)
    assert cfg == bench_cfg.replace(episodes=600, checkpoint_every=50)


def test_the_full_cpu_budget_trains_the_default_recipe():
    """``symco experiment --budget full-cpu`` trains HV+SC exactly as `symco train` does, and
    the committed full-cpu trials (written when the recipe was a dict of changes to the base
    config) resolve to the same config: they are trials of today's default."""
    from symco_sumo.experiments.grid import build_trials, train_config
    from symco_sumo.files import read_json

    trial = next(
        t for t in build_trials("settings", "unused", budget="full-cpu") if t["group"] == "HV+SC"
    )
    assert train_config(trial) == TrainConfig.preset("default")
    committed = read_json(
        _PATH.parents[1] / "docs/results/settings_full_cpu/trials/HV_SC-s0/trial.json", "trial"
    )
    assert committed["preset"] == "cpu" and committed["recipe"]
    assert train_config(committed) == train_config(trial)


def test_two_runs_at_once_each_in_its_own_process(tmp_path):
    """--jobs 2 trains two runs side by side (a few seconds each) and tables both; a
    second invocation resumes what is there instead of starting over."""
    import subprocess
    import sys

    cmd = [
        sys.executable,
        str(_PATH),
        "--recipe",
        "base",
        "--recipe",
        "default",
        "--seed",
        "0",
        "--time-limit",
        "0.05",
        "--validate-every",
        "50",
        "--jobs",
        "2",
        "--out",
        str(tmp_path),
    ]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    table = pd.read_csv(tmp_path / "bench.csv")
    assert sorted(table["recipe"]) == ["base", "default"] and (table["episodes"] >= 1).all()
    logs = {
        name: len(pd.read_csv(tmp_path / f"{name}_s0" / "train_log.csv"))
        for name in ("base", "default")
    }
    r = subprocess.run([*cmd, "--summarize-only"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert {
        name: len(pd.read_csv(tmp_path / f"{name}_s0" / "train_log.csv")) for name in logs
    } == logs


def test_sigterm_to_the_bench_stops_every_run_with_a_checkpoint(tmp_path):
    """A kill of the bench process alone (not its process group) reaches the runs it
    started: each stops after its episode with a checkpoint, and none trains on."""
    import signal
    import subprocess
    import sys
    import time

    cmd = [
        sys.executable,
        str(_PATH),
        "--recipe",
        "base",
        "--recipe",
        "default",
        "--seed",
        "0",
        "--time-limit",
        "10",
        "--validate-every",
        "50",
        "--jobs",
        "2",
        "--out",
        str(tmp_path),
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    logs = [tmp_path / f"{name}_s0" / "train_log.csv" for name in ("base", "default")]
    try:
        deadline = time.monotonic() + 240
        while not all(log.exists() and len(log.read_text().splitlines()) > 2 for log in logs):
            assert proc.poll() is None and time.monotonic() < deadline, "the runs did not start"
            time.sleep(0.5)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=240)
    finally:
        proc.kill()
    assert proc.returncode == 130, err[-2000:]
    assert "interrupted" in err
    lengths = [len(log.read_text().splitlines()) for log in logs]
    for log in logs:
        assert (log.parent / "checkpoint.pt").exists()
    time.sleep(3)
    assert [len(log.read_text().splitlines()) for log in logs] == lengths  # nothing trains on


def test_the_robust_models_card_command_is_its_training_config(tmp_path, monkeypatch):
    """The `symco train` line of models/sc_hv_robust_ft_v2.md builds the bench's `robust_ft`
    recipe, and both are the config the shipped model was trained with (episodes, output
    and how the warm start is spelled aside)."""
    import re
    import shlex

    import torch

    from symco_sumo.commands import build_parser
    from symco_sumo.commands.train import config_from_args

    root = _PATH.parents[1]
    monkeypatch.chdir(root)
    card = (root / "models/sc_hv_robust_ft_v2.md").read_text()
    line = re.search(r"`symco (train [^`]*)`", card).group(1)
    args = shlex.split(line)
    args[args.index("--out") + 1] = str(tmp_path / "r")
    cli = config_from_args(build_parser().parse_args(args)).to_dict()
    ref = bench.config("robust_ft", 1, 50).replace(episodes=20_000).to_dict()
    shipped = TrainConfig.from_dict(
        torch.load(root / "models/sc_hv_robust_ft_v2.pt", map_location="cpu", weights_only=False)[
            "train_config"
        ]
    ).to_dict()
    for d in (cli, ref, shipped):
        d["init_from"] = Path(d["init_from"]).name
        d["episodes"] = 20_000
    assert cli["train_randomness"] == [1.0, 2.0, 4.0, 4.0]
    assert cli == ref == shipped
