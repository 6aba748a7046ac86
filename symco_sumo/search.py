"""Merge search: replay one episode under scripted candidates until one merges.

An episode is fixed by its seed (and its randomness and network), so it can be played
again and again. :func:`find_merge` plays it under the cooperative formation, then under
noisy copies of the formation (:class:`~symco_sumo.policies.PerturbedPolicy`), then under
every :func:`~symco_sumo.policies.plan_family` plan, and returns the first that merges the
mission vehicle with no crash. (Noise first: at high randomness on merge_paper the noisy
formations merged 8 of the formation's 27 failures, the 180 plans 1;
docs/results/learning/feasibility_high.md.) It knows the episode's future, so it is not a
policy: it is an estimate of what can be done (``scripts/probe_feasibility.py``) and a
teacher for demonstrations (``TrainConfig.demo_policy = "search"``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

from symco_sumo.policies import CooperativePolicy, PerturbedPolicy, plan_family
from symco_sumo.rollout import scripted

NOISE_EPSILON = 0.2  # a noisy try's chance per AV and step of a random speed action
NOISY_TRIES = 100  # noisy formations before the plans


@dataclass(frozen=True)
class Candidate:
    """A named scripted policy, made fresh for each play (a noisy one has a generator)."""

    name: str
    make: Callable[[], object]  # -> a snapshot policy (symco_sumo.policies)


def candidates(n_avs: int, noisy_tries: int = NOISY_TRIES) -> Iterator[Candidate]:
    """The formation, ``noisy_tries`` noisy formations (seeds 0, 1, …), then every plan
    of :func:`plan_family`, in this order."""
    yield Candidate("formation", CooperativePolicy)
    for k in range(noisy_tries):
        yield Candidate(f"formation+noise{NOISE_EPSILON:g}#{k}",
                        lambda k=k: PerturbedPolicy(CooperativePolicy(), NOISE_EPSILON, k))
    for plan in plan_family(n_avs):
        yield Candidate(plan.name, lambda plan=plan: plan)


def play(env, policy, seed: int, options: dict | None = None) -> tuple[bool, bool]:
    """Play episode ``seed`` under a snapshot policy in every AV: (crashed, merge_failed)."""
    act = scripted(policy)
    obs, _ = env.reset(seed=seed, options=options)
    while env.agents:
        obs, *_ = env.step(act(env, obs))
    m = env.last_metrics
    return bool(m["crashed"]), bool(m["merge_failed"])


def find_merge(env, seed: int, options: dict | None = None, max_tries: int | None = None,
               noisy_tries: int = NOISY_TRIES) -> tuple[Candidate | None, int]:
    """The first candidate that merges episode ``seed`` with no crash, and how many were
    played (``None`` when none of the first ``max_tries`` did). ``options``: the reset
    options (randomness, network) that fix the episode with its seed."""
    tries = 0
    for cand in candidates(len(env.possible_agents), noisy_tries):
        if max_tries is not None and tries >= max_tries:
            break
        tries += 1
        crashed, failed = play(env, cand.make(), seed, options)
        if not (crashed or failed):
            return cand, tries
    return None, tries


__all__ = ["Candidate", "candidates", "find_merge", "play"]
