"""The policies a benchmark compares, named on the command line (docs/benchmark.md):

- a scripted policy of :mod:`symco_sumo.policies` (``idle``, ``cooperative`` — the
  formation —, ``careful``, ``random``): it observes the kinematics table, no shield;
- a shipped model by name (``generalist_shield_v3``: ``models/NAME.pt``), a run folder or
  a weights file: greedy in every AV, with the observation, shield and mission it was
  trained with (the cell's traffic, not its own);
- ``sb3:ALGO:FILE.zip``: a Stable-Baselines3 model (``DQN``, ``PPO``, ``A2C``, …, saved
  by ``model.save``) trained on ``symco_sumo/Merge-v0`` (docs/sb3.md), deterministic in
  every AV, on the default observation (the VelocityMap stack).

:func:`contender` checks a name (what it is, that it loads) without playing; a worker
builds the policy itself with :func:`make_player`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from symco_sumo.errors import ConfigError
from symco_sumo.policies import POLICIES
from symco_sumo.resources import CHECKOUT_DIR


@dataclass(frozen=True)
class Contender:
    """One policy of a benchmark: its label (as given), kind and what plays it."""

    label: str
    kind: str  # "scripted", "checkpoint", "sb3"
    source: str  # the policy name, the weights file, or ALGO:FILE
    env: dict  # EnvConfig fields it plays with (observation, shield, mission)


def _models_dir() -> Path:
    return CHECKOUT_DIR / "models"


def contender(label: str) -> Contender:
    """What ``label`` names (module docstring); a ConfigError saying what was expected
    when it names nothing."""
    text = label.strip()
    if text in POLICIES:
        return Contender(text, "scripted", text, {"observation": "kinematics", "shield": False})
    if text.startswith("sb3:"):
        algo, sep, file = text[4:].partition(":")
        if not sep or not algo or not file:
            raise ConfigError(
                f"--policies: {text!r}: expected sb3:ALGO:FILE.zip (e.g. sb3:DQN:model.zip)"
            )
        _sb3_class(algo, text)
        if not Path(file).is_file():
            raise ConfigError(f"--policies: {text!r}: {file}: no such file")
        return Contender(text, "sb3", f"{algo}:{file}", {})
    from symco_sumo.training import policy_file
    from symco_sumo.training.checkpoints import checkpoint_env

    shipped = _models_dir() / f"{text}.pt"
    path = shipped if shipped.is_file() and not Path(text).exists() else Path(text)
    if not path.exists():
        raise ConfigError(
            f"--policies: {text!r} is no scripted policy ({', '.join(POLICIES)}), shipped model "
            f"(models/*.pt), run folder, weights file or sb3:ALGO:FILE.zip"
        )
    ckpt = policy_file(path, "auto")
    trained = checkpoint_env(ckpt)
    env = {k: trained[k] for k in ("observation", "shield", "shield_margin_m", "mission", "reward")}
    return Contender(text, "checkpoint", str(ckpt), env)


def _sb3_class(algo: str, label: str):
    try:
        import stable_baselines3
    except ImportError:
        raise ConfigError(
            f"--policies: {label!r} needs Stable-Baselines3: pip install 'symco-sumo[sb3]'"
        ) from None
    cls = getattr(stable_baselines3, algo, None)
    if cls is None:
        try:
            import sb3_contrib

            cls = getattr(sb3_contrib, algo, None)
        except ImportError:
            cls = None
    if cls is None or not isinstance(cls, type):
        raise ConfigError(
            f"--policies: {label!r}: {algo!r} is no Stable-Baselines3 algorithm (DQN, PPO, A2C, ...)"
        )
    return cls


@functools.lru_cache(maxsize=8)
def _loaded(kind: str, source: str):
    """The policy object of a contender, loaded once per process."""
    if kind == "checkpoint":
        from symco_sumo.training import greedy_policy

        return greedy_policy(Path(source), device="cpu")
    algo, _, file = source.partition(":")
    return _sb3_class(algo, f"sb3:{source}").load(file, device="cpu")


def make_player(c: Contender, env) -> Any:
    """A rollout policy (:mod:`symco_sumo.rollout`) of ``c`` on ``env``; a ConfigError when
    what ``c`` observes does not fit ``env``'s observation."""
    from symco_sumo.rollout import scripted

    if c.kind == "scripted":
        from symco_sumo.policies import make_policy

        return scripted(make_policy(c.source))
    space = env.observation_space(env.possible_agents[0])
    if c.kind == "checkpoint":
        from symco_sumo.agents.networks import stack_shape

        policy, agent = _loaded(c.kind, c.source)
        if tuple(stack_shape(space.shape)) != tuple(agent.obs_shape):
            raise ConfigError(
                f"--policies: {c.label}: its network observes {tuple(agent.obs_shape)}, the "
                f"benchmark env gives {tuple(space.shape)}"
            )
        return policy
    model = _loaded(c.kind, c.source)
    if tuple(model.observation_space.shape) != tuple(space.shape):
        raise ConfigError(
            f"--policies: {c.label}: the model observes {tuple(model.observation_space.shape)}, "
            f"the benchmark env gives {tuple(space.shape)} (the default observation)"
        )

    def act(env, observations):
        return {a: int(model.predict(observations[a], deterministic=True)[0]) for a in env.agents}

    return act
