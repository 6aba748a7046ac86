"""Merge search: replay one episode under candidate policies until one merges.

An episode is fixed by its seed (and its randomness and network), so it can be played
again and again. :func:`find_merge` plays it under a sequence of candidates and returns
the first that merges the mission vehicle with no crash. :func:`candidates` is the
scripted sequence: the cooperative formation, noisy copies of it
(:class:`~symco_sumo.policies.PerturbedPolicy`), then every
:func:`~symco_sumo.policies.plan_family` plan. (Noise before the plans: at high randomness
on merge_paper, 300 noisy formations merged 15 of the formation's 27 failures, the 180
plans 1; docs/results/learning/feasibility_high.md.) :func:`noisy_candidates` is the same idea
around any policy, e.g. a network's greedy one.

The search knows the episode's future, so it is not a policy: it is an estimate of what
can be done (``scripts/probe_feasibility.py``): the floor of merge failures no driving
avoids, against which a learned policy's are measured.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from symco_sumo.policies import CooperativePolicy, PerturbedPolicy, plan_family, speed_noise
from symco_sumo.rollout import Policy, scripted

NOISE_EPSILON = 0.2  # a noisy try's chance per AV and step of a random speed action
NOISY_TRIES = 100  # noisy copies tried after the policy itself


@dataclass(frozen=True)
class Candidate:
    """A named rollout policy (:data:`symco_sumo.rollout.Policy`), made fresh for each
    play: a noisy one has its own generator."""

    name: str
    make: Callable[[], Policy]


def candidates(n_avs: int, noisy_tries: int = NOISY_TRIES) -> Iterator[Candidate]:
    """The formation, ``noisy_tries`` noisy formations (seeds 0, 1, …), then every plan
    of :func:`plan_family`, in this order."""
    yield Candidate("formation", lambda: scripted(CooperativePolicy()))
    for k in range(noisy_tries):
        yield Candidate(
            f"formation+noise{NOISE_EPSILON:g}#{k}", functools.partial(_noisy_formation, k)
        )
    for plan in plan_family(n_avs):
        yield Candidate(plan.name, functools.partial(scripted, plan))


def _noisy_formation(seed: int) -> Policy:
    return scripted(PerturbedPolicy(CooperativePolicy(), NOISE_EPSILON, seed))


def noisy(act: Policy, epsilon: float, seed: int) -> Policy:
    """``act`` with :func:`~symco_sumo.policies.speed_noise` on its actions, from a
    generator seeded with ``seed``."""
    rng = np.random.default_rng(seed)

    def wrapped(env, observations):
        actions = act(env, observations)
        agents = list(actions)
        return dict(
            zip(agents, speed_noise(rng, [actions[a] for a in agents], epsilon), strict=True)
        )

    return wrapped


def noisy_candidates(name: str, act: Policy, noisy_tries: int = NOISY_TRIES) -> Iterator[Candidate]:
    """``act`` itself, then ``noisy_tries`` noisy copies of it (seeds 0, 1, …). ``act``
    must not keep state between episodes."""
    yield Candidate(name, lambda: act)
    for k in range(noisy_tries):
        yield Candidate(
            f"{name}+noise{NOISE_EPSILON:g}#{k}", functools.partial(noisy, act, NOISE_EPSILON, k)
        )


def play(env, act: Policy, seed: int, options: dict | None = None) -> tuple[bool, bool]:
    """Play episode ``seed`` under a rollout policy: (crashed, merge_failed)."""
    obs, _ = env.reset(seed=seed, options=options)
    while env.agents:
        obs, *_ = env.step(act(env, obs))
    m = env.last_metrics
    return bool(m["crashed"]), bool(m["merge_failed"])


def find_merge(
    env,
    seed: int,
    options: dict | None = None,
    max_tries: int | None = None,
    tries: Iterable[Candidate] | None = None,
) -> tuple[Candidate | None, int]:
    """The first candidate of ``tries`` (default :func:`candidates`) that merges episode
    ``seed`` with no crash, and how many were played (``None`` when none of the first
    ``max_tries`` did). ``options``: the reset options (randomness, network) that fix the
    episode with its seed."""
    tries = candidates(len(env.possible_agents)) if tries is None else tries
    played = 0
    for cand in tries:
        if max_tries is not None and played >= max_tries:
            break
        played += 1
        crashed, failed = play(env, cand.make(), seed, options)
        if not (crashed or failed):
            return cand, played
    return None, played


__all__ = ["Candidate", "candidates", "find_merge", "noisy", "noisy_candidates", "play"]
