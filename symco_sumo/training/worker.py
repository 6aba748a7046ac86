"""Rollout workers: play one training (or validation) episode with given weights.

A worker owns one environment (libsumo: one per process) and two copies of the
Q-network: the online weights w⁺ and the allies' frozen weights w⁻. :func:`play_episode`
is the job that :class:`~symco_sumo.parallel.WorkerPool` runs; each process builds its
worker once (:func:`worker_for`) and keeps it between episodes.

An episode depends only on its seed and the weights: the exploration noise is drawn from
a generator seeded with ``(run seed, episode seed)``, so a run is the same whichever
process plays an episode, and a resumed run repeats an uninterrupted one.
"""

from __future__ import annotations

import atexit
import json
import math
import multiprocessing.util
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from symco_sumo.agents.dqn import epsilon_greedy, masked_q
from symco_sumo.agents.networks import make_network, stack_shape
from symco_sumo.agents.replay import Transition


@dataclass(frozen=True)
class WorkerSpec:
    """What a worker is built from (plain values, so that it pickles to any process)."""

    env: dict  # EnvConfig.to_dict()
    network: str
    obs_shape: tuple[int, ...]  # the env's observation shape
    n_actions: int
    seed: int  # the run seed
    network_width: float = 1.0  # DQNConfig.network_width
    dueling: bool = False  # DQNConfig.dueling
    action_mask: bool = False  # DQNConfig.action_mask: act among the env's open actions only
    teacher: str | None = None  # TrainConfig.teacher: its actions are the transitions' labels

    @property
    def key(self) -> str:
        return json.dumps(
            [
                self.env,
                self.network,
                list(self.obs_shape),
                self.n_actions,
                self.seed,
                self.network_width,
                self.dueling,
                self.action_mask,
                self.teacher,
            ],
            sort_keys=True,
            default=str,
        )


@dataclass(frozen=True)
class EpisodeJob:
    """One episode to play. ``learner``: index of the exploring agent (semi-sequential),
    or None (every agent explores with the online weights; ``epsilon`` 0 = greedy).
    ``randomness``: the episode's randomness level (None: the env config's); ``network``:
    a name of the env's pool (None: the env's one network)."""

    weights: dict
    frozen_weights: dict | None
    epsilon: float
    learner: int | None
    seed: int
    randomness: float | None = None
    network: str | None = None
    teacher_drives: bool = False  # the spec's teacher drives every AV (imitation)
    flow: float | None = None  # demand mode: the episode's veh/h per main lane (None: the env's)


class RolloutWorker:
    """Runs episodes in its own env."""

    def __init__(self, spec: WorkerSpec):
        import torch

        from symco_sumo.config import EnvConfig
        from symco_sumo.environment import MergeParallelEnv

        torch.set_num_threads(1)
        self.spec = spec
        self.env = MergeParallelEnv(EnvConfig.from_dict(spec.env))
        self.net_shape = stack_shape(spec.obs_shape)
        self.net, self.frozen = (
            make_network(
                spec.network,
                self.net_shape,
                spec.n_actions,
                width=spec.network_width,
                dueling=spec.dueling,
            ).eval()
            for _ in range(2)
        )
        self.teacher = None
        if spec.teacher is not None:
            from symco_sumo.observe.config import VelocityMapConfig
            from symco_sumo.policies import make_policy

            view = self.env.config.observation  # cooperative_view sees what the map shows
            sight = view.mission_sight_m if isinstance(view, VelocityMapConfig) else None
            self.teacher = make_policy(spec.teacher, sight_m=sight)

    def _q(self, net, batch: np.ndarray) -> np.ndarray:
        import torch

        with torch.no_grad():
            return net(torch.as_tensor(batch)).numpy()

    def run(self, job: EpisodeJob) -> dict[str, Any]:
        """Play one episode; returns the learning agents' transitions, the episode's
        metrics, its policy steps, the agents' mean return and its timing. With the spec's
        teacher each transition's action is the teacher's in that state (whoever drove)."""
        import torch

        self.net.load_state_dict({k: torch.as_tensor(v) for k, v in job.weights.items()})
        if job.frozen_weights is not None:
            self.frozen.load_state_dict(
                {k: torch.as_tensor(v) for k, v in job.frozen_weights.items()}
            )
        env = self.env
        rng = np.random.default_rng([self.spec.seed, job.seed])
        options = {
            k: v
            for k, v in (
                ("randomness", job.randomness),
                ("network", job.network),
                ("flow", job.flow),
            )
            if v is not None
        }
        t0 = time.perf_counter()
        env_s = 0.0  # SUMO and the env's per-step work (reset, step); the rest is acting
        obs, infos = env.reset(seed=job.seed, options=options or None)
        env_s += time.perf_counter() - t0
        obs = {a: o.reshape(self.net_shape) for a, o in obs.items()}
        agents = list(env.possible_agents)
        transitions: list[Transition] = []
        ret = {a: 0.0 for a in agents}
        steps = 0
        while env.agents:
            steps += 1
            live = list(env.agents)
            index = [agents.index(a) for a in live]
            learning = [job.learner is None or i == job.learner for i in index]
            batch = np.stack([obs[a] for a in live])
            q = self._q(self.net, batch)
            if job.learner is not None:  # the allies drive greedily with w-
                q = np.where(np.array(learning)[:, None], q, self._q(self.frozen, batch))
            allowed = None
            if self.spec.action_mask:
                allowed = np.stack([infos[a]["action_mask"] for a in live]).astype(bool)
                q = masked_q(q, allowed)
            chosen = epsilon_greedy(q, job.epsilon, rng, explore=learning, allowed=allowed)
            actions = dict(zip(live, chosen.tolist(), strict=True))
            labels = actions
            if self.teacher is not None:  # imitation: the teacher's action is the label
                snap = env.snapshot
                assert snap is not None  # the episode is running
                rows = [snap.index(a) for a in live]
                taught = self.teacher(snap, rows, snap.speed_level[rows].tolist())
                labels = dict(zip(live, taught, strict=True))
                if job.teacher_drives:
                    actions = labels
            t_env = time.perf_counter()
            nxt, rewards, terms, _, infos = env.step(actions)
            env_s += time.perf_counter() - t_env
            nxt = {a: o.reshape(self.net_shape) for a, o in nxt.items()}
            for a, i, learns in zip(live, index, learning, strict=True):
                ret[a] += rewards[a]
                if learns:
                    transitions.append(
                        Transition(
                            obs[a],
                            labels[a],
                            rewards[a],
                            nxt[a],
                            bool(terms[a]),
                            float(infos[a].get("merge_distance_m", math.inf)),
                            stream=i,
                            next_mask=infos[a].get("action_mask"),
                        )
                    )
            obs = nxt
        assert env.last_metrics is not None  # the episode has ended
        return {
            "transitions": transitions,
            "metrics": dict(env.last_metrics),
            "network": env.network_name,
            "steps": steps,
            "timing": {"env_s": env_s, "act_s": time.perf_counter() - t0 - env_s},
            "return": float(np.mean(list(ret.values()))),
        }

    def close(self) -> None:
        self.env.close()


_WORKER: RolloutWorker | None = None


def worker_for(spec: WorkerSpec) -> RolloutWorker:
    """This process's worker for ``spec``, built on first use (a worker for another spec
    is closed first: one SUMO simulation per process)."""
    global _WORKER
    if _WORKER is not None and _WORKER.spec.key != spec.key:
        close_worker()
    if _WORKER is None:
        _WORKER = RolloutWorker(spec)
        # spawned pool processes skip atexit; multiprocessing's finalizers do run
        multiprocessing.util.Finalize(None, close_worker, exitpriority=10)
        atexit.register(close_worker)
    return _WORKER


def close_worker() -> None:
    """Close this process's worker, if any (its SUMO run and scratch files)."""
    global _WORKER
    if _WORKER is not None:
        _WORKER.close()
        _WORKER = None


def play_episode(spec: WorkerSpec, job: EpisodeJob) -> dict[str, Any]:
    """The pool job: play ``job`` in this process's worker for ``spec``."""
    return worker_for(spec).run(job)
