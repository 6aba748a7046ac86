"""Episode seeds: one seed is one episode, and the sets never overlap.

- training episode ``e`` of a run with seed ``s``: :func:`train_seed` (1,000,000 + s ·
  1,000,003 + e);
- validation episode ``i`` of every check: ``VALIDATION_SEED + i`` (500,000..);
- re-selection (``symco select``): ``RESELECT_SEED + i`` (600,000..);
- test episode ``i`` (``symco evaluate``, the experiments, the model cards):
  ``TEST_SEED + i`` (10,000..), never trained or selected on.

The sets are disjoint for any run shorter than 100,000 episodes and any check or test
shorter than 100,000 episodes. Imports nothing (``symco --help`` reads it).

Example:
    >>> train_seed(0, 0), train_seed(1, 0)
    (1000000, 2000003)
"""

TEST_SEED = 10_000
VALIDATION_SEED = 500_000
RESELECT_SEED = 600_000
TRAIN_SEED = 1_000_000


def train_seed(run_seed: int, episode: int) -> int:
    """The episode seed of training episode ``episode`` of a run with seed ``run_seed``."""
    return TRAIN_SEED + run_seed * 1_000_003 + episode
