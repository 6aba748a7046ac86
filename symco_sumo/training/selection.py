"""Which network a run deploys, and a greedy rollout policy from it.

Every ``validate_every`` episodes the trainer runs the current network greedily in every
AV on the validation seeds (:func:`validation_score`); the best network so far is
``best.pt``. :func:`policy_file` picks the weights file to deploy from a run directory.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from symco_sumo.agents.dqn import DQNAgent
from symco_sumo.agents.networks import stack_shape
from symco_sumo.errors import CheckpointError, ConfigError
from symco_sumo.files import read_json
from symco_sumo.training.config import WEIGHTS

_WEIGHT_FILES = {"best": "best.pt", "latest": "policy.pt", "disseminated": "disseminated.pt"}
# a competent network (the learning benchmark's bar, and the experiments' checks.md): a
# full validation check with crashed <= 5 % and merge failed <= 5 %
COMPETENT_CRASHED = 0.05
COMPETENT_MERGE_FAILED = 0.05


def validation_score(metrics: list[dict]) -> tuple[float, float]:
    """Model-selection key (smaller is better): crash rate + merge-failed rate, then minus
    the mean distance travelled."""
    crashed = float(np.mean([m["crashed"] for m in metrics]))
    failed = float(np.mean([m["merge_failed"] for m in metrics]))
    distance = float(np.mean([m["distance_travelled_m"] for m in metrics]))
    return crashed + failed, -distance


def replaces_best(record: dict, best: dict | None) -> bool:
    """Whether a validation check's ``record`` becomes the new best network: a lower
    :func:`validation_score`, except that a screened check (``record["screened"]``: it
    stopped after its first episodes, ``TrainConfig.validate_screen``) never replaces a
    best that played the full check."""
    if best is None:
        return True
    if record.get("screened") and not best.get("screened"):
        return False
    if best.get("screened") and not record.get("screened"):
        return True
    return tuple(record["score"]) < tuple(best["score"])


def policy_file(run_or_file, weights: str = "auto") -> Path:
    """The weights file to deploy from a run directory (or a file, returned as is).

    ``latest``: ``policy.pt``, the learner's current w+. ``disseminated``:
    ``disseminated.pt``, the last w+ handed to all allies at a phase end — what the
    semi-sequential scheme deploys. ``best``: ``best.pt``, the network that scored best on
    the validation seeds (runs with ``validate_every``). ``auto``: best where the run has
    one, else disseminated for semi-sequential runs that have one, else latest.
    """
    path = Path(run_or_file)
    if weights not in WEIGHTS:
        raise ConfigError(f"weights: expected one of {WEIGHTS}, got {weights!r}")
    if not path.exists():
        raise CheckpointError(f"{path}: no such checkpoint or run directory")
    if not path.is_dir():
        return path
    if weights == "auto" and (path / "best.pt").exists():
        weights = "best"
    if weights == "auto":
        schedule = None
        if (path / "config.json").exists():
            schedule = (
                read_json(path / "config.json", "run config").get("config", {}).get("schedule")
            )
        use = schedule == "semi-sequential" and (path / "disseminated.pt").exists()
        weights = "disseminated" if use else "latest"
    file = path / _WEIGHT_FILES[weights]
    if not file.exists():
        raise CheckpointError(f"{path}: no {file.name} for --weights {weights}")
    return file


def greedy_policy(agent_or_path, device: str | None = None):
    """A rollout policy (see :mod:`symco_sumo.rollout`) acting greedily in every AV, and
    its agent. Observations are reshaped to the network's ``(C, T, H, W)``."""
    agent = (
        DQNAgent.load(agent_or_path, device=device)
        if isinstance(agent_or_path, (str, Path))
        else agent_or_path
    )
    shape = stack_shape(agent.obs_shape)

    def act(env, observations: dict[str, Any]) -> dict:
        live = list(env.agents)
        batch = np.stack([observations[a].reshape(shape) for a in live])
        mask = None
        if agent.config.action_mask:  # a network trained on masks acts on them
            masks = env.action_masks()
            mask = np.stack([masks[a] for a in live])
        return dict(zip(live, agent.act(batch, greedy=True, mask=mask).tolist(), strict=True))

    return act, agent
