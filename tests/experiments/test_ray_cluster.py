"""A real two-node Ray cluster on this machine (ray.cluster_utils.Cluster: a head and a
second node, each a raylet of its own with one CPU): the experiment's trials run on both
nodes; the second node is stopped while its trial trains, Ray runs that trial again on the
head, where it resumes from its last checkpoint, and every result equals an undisturbed
run's. Slow (two Ray nodes and four short trainings): `pytest -m slow`."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pandas as pd
import pytest

pytestmark = pytest.mark.slow


def _trials(out: Path) -> list[dict]:
    from symco_sumo.experiments.grid import build_trials

    trials = build_trials(
        "settings",
        out,
        budget="tiny",
        episodes=24,
        test_episodes=3,
        levels=("low",),
        settings=["HV+E", "HV+C"],
    )
    for t in trials:  # a checkpoint every 4 episodes, no validation: a short trial to cut
        t["recipe"] = {"checkpoint_every": 4, "validate_every": 0}
    return trials


def _results(out: Path) -> dict:
    return {
        p.parent.parent.name: pd.read_csv(p).drop(columns=["wall_s"], errors="ignore")
        for p in sorted(out.glob("trials/*/eval_low/episodes.csv"))
    }


def test_a_node_that_dies_mid_trial_loses_nothing(tmp_path, monkeypatch):
    ray = pytest.importorskip("ray")
    from ray.cluster_utils import Cluster

    from symco_sumo.experiments.grid import run_trials

    monkeypatch.setenv("SYMCO_TRIAL_THREADS", "1")  # the same float sums in every process
    calm = tmp_path / "calm"
    run_trials(_trials(calm), progress=False)  # undisturbed, in this process

    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1})
    try:
        second = cluster.add_node(num_cpus=1)
        cluster.wait_for_nodes()
        ray.init(address=cluster.address, include_dashboard=False, log_to_driver=False)
        assert len([n for n in ray.nodes() if n["Alive"]]) == 2
        cut = tmp_path / "cut"
        trials = _trials(cut)
        done: dict = {}
        runner = threading.Thread(
            target=lambda: done.setdefault(
                "results", run_trials(trials, ray="auto", progress=False)
            )
        )
        runner.start()
        # both trials train at once (one per node); stop the second node once each has
        # a checkpoint: the trial there dies mid-training
        deadline = time.time() + 600
        while time.time() < deadline and not all(
            (cut / "trials" / t["name"] / "train" / "checkpoint.pt").exists() for t in trials
        ):
            time.sleep(0.5)
        assert all(
            (cut / "trials" / t["name"] / "train" / "checkpoint.pt").exists() for t in trials
        )
        assert not any((cut / "trials" / t["name"] / "DONE.json").exists() for t in trials)
        cluster.remove_node(second)
        runner.join(timeout=900)
        assert not runner.is_alive() and len(done["results"]) == 2
        assert all("interrupted" not in r for r in done["results"])
    finally:
        ray.shutdown()
        cluster.shutdown()
    calm_results, cut_results = _results(calm), _results(cut)
    assert set(calm_results) == set(cut_results) == {t["name"] for t in trials}
    for name, df in calm_results.items():
        pd.testing.assert_frame_equal(df, cut_results[name])
