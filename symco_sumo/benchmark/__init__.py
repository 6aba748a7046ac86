"""``symco benchmark``: real roads × traffic density × AV share × randomness, for any list
of policies, with the humans' safety and time cost (docs/benchmark.md).

- :mod:`.suite`: what a suite declares, and the shipped ones;
- :mod:`.contenders`: the policies it compares (scripted, shipped models, checkpoints,
  Stable-Baselines3 models);
- :mod:`.runner`: one job per policy and cell, resumable, in workers or on Ray;
- :mod:`.report`: the tables, the paired comparison and the heat maps.
"""

from symco_sumo.benchmark.suite import SUITES, Suite, load_suite

__all__ = ["SUITES", "Suite", "load_suite"]
