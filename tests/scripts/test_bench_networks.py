"""`scripts/bench_networks.py`'s copies arm: a pool of copies of merge_paper plays merge_paper's
own episodes, so its per-episode ratio holds episode lengths equal."""

from pathlib import Path

import numpy as np

from symco_sumo.environment import MergeParallelEnv
from tests.scripts.run_script import load_script


def _bench():
    return load_script("bench_networks.py")


def _trace(env, seed, steps=6):
    obs, _ = env.reset(seed=seed)
    frames = [np.stack([obs[a] for a in sorted(obs)])]
    for _ in range(steps):
        obs, *_ = env.step({a: 1 for a in env.agents})
        frames.append(np.stack([obs[a] for a in sorted(obs)]))
    return frames


def test_copies_are_distinct_files_that_play_as_merge_paper(tmp_path):
    copies = _bench().copies_of_merge_paper(2, tmp_path)
    assert len(set(copies)) == 2 and all(Path(c).is_file() for c in copies)
    traces = {}
    for label, kwargs in (
        ("single", {"scenario": "merge_paper"}),
        ("copies", {"networks": copies, "scenario": None}),
    ):
        env = MergeParallelEnv(
            observation="kinematics", **kwargs
        )  # libsumo: one simulation at a time
        try:
            traces[label] = [_trace(env, seed) for seed in (0, 1)]
            if label == "copies":
                assert (
                    env.source.net_path.parent.parent == tmp_path
                )  # a copy was drawn, not the shipped file
        finally:
            env.close()
    for expected, got in zip(traces["single"], traces["copies"], strict=True):
        assert len(expected) == len(got)
        for e, g in zip(expected, got, strict=True):
            np.testing.assert_array_equal(e, g)
