"""Multi-agent DQN training on the merge env: semi-sequential or simultaneous.

One Q-network is trained offline and deployed in every AV (REFERENCE §1).

- ``semi-sequential`` (the paper): during a *phase* of ``k`` episodes one agent (AV
  ``phase mod n``) explores and learns with the online weights w⁺ while its allies act
  greedily with the frozen weights w⁻ of the previous phase; at the end of the phase w⁺
  is disseminated (w⁻ ← w⁺). Only the learning agent's transitions are stored.
- ``simultaneous`` (the authors' code): every AV acts ε-greedily with the online
  network and every AV's transition is stored separately.

Rollouts run in ``workers`` processes (libsumo runs one simulation per process) or as
Ray actors (``ray="auto"`` or an address); with ``workers=1`` and no Ray they run in
this process. The learner takes ``updates_per_step`` gradient steps per stored
transition batch of one env step, as the authors did (one per env step).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from symco_sumo.agents.dqn import DQNAgent, DQNConfig
from symco_sumo.errors import ConfigError

SCHEDULES = ("semi-sequential", "simultaneous")
# Episode seeds. Training episode e of a run with seed s: TRAIN_SEED + s * 1_000_003 + e;
# validation episode i: VALIDATION_SEED + i; `symco evaluate` starts at 10,000 by default.
# The three sets are disjoint for any run shorter than 500,000 episodes.
TRAIN_SEED = 1_000_000
VALIDATION_SEED = 500_000


def _replace_atomically(path: Path, write) -> None:
    """``write(tmp)`` into a temporary beside ``path``, then rename it over ``path``."""
    tmp = path.with_name(f".{path.name}.tmp")
    write(tmp)
    os.replace(tmp, path)


def _append_row(path: Path, row: dict) -> None:
    """One CSV row appended to ``path`` (header on the first)."""
    pd.DataFrame([row]).to_csv(path, mode="a", header=not path.exists(), index=False)


def validation_score(metrics: list[dict]) -> tuple[float, float]:
    """Model-selection key (smaller is better): crash rate + merge-failed rate, then minus
    the mean distance travelled."""
    crashed = float(np.mean([m["crashed"] for m in metrics]))
    failed = float(np.mean([m["merge_failed"] for m in metrics]))
    distance = float(np.mean([m["distance_travelled_m"] for m in metrics]))
    return crashed + failed, -distance


@dataclass(frozen=True)
class TrainConfig:
    """A training run; saved as ``config.json`` in the run directory."""

    episodes: int = 600
    schedule: str = "semi-sequential"
    phase_episodes: int = 20  # k: episodes per learning agent before w+ is disseminated
    setting: str = "SC"
    # optional overrides of the setting's λ weights (the SVO sweep sets lambda_s)
    lambda_e: float | None = None
    lambda_c: float | None = None
    lambda_s: float | None = None
    merge_reward: float | None = None  # override rM (paper: 1; the authors' code: 10)
    collision_reward: float | None = None  # override w_collision (default: the authors' -5)
    mission: str = "hv"
    scenario: str | None = "merge_paper"
    net_path: str | None = None
    randomness: float = 1.0  # training spread (the paper trains at low randomness)
    observation_preset: str = "cpu"  # VelocityMap preset: "cpu" or "paper"
    history: int = 10
    seed: int = 0
    workers: int = 1
    ray: str | None = None
    checkpoint_every: int = 50  # [episodes]
    updates_per_step: int = 1
    # model selection: every `validate_every` episodes (0 = never) the current network runs
    # greedily in every AV on `validate_episodes` validation seeds (VALIDATION_SEED + i, apart
    # from training and test seeds); the best one so far is kept as best.pt
    validate_every: int = 100
    validate_episodes: int = 30
    dqn: DQNConfig = field(default_factory=DQNConfig.cpu)

    def __post_init__(self):
        def need(ok, name, rule):
            if not ok:
                raise ConfigError(
                    f"TrainConfig.{name}: expected {rule}, got {getattr(self, name)!r}"
                )

        for name in ("episodes", "phase_episodes", "checkpoint_every", "workers", "history",
                     "validate_episodes"):
            v = getattr(self, name)
            need(isinstance(v, int) and not isinstance(v, bool) and v >= 1, name, "an integer >= 1")
        for name in ("updates_per_step", "validate_every"):
            v = getattr(self, name)
            need(isinstance(v, int) and not isinstance(v, bool) and v >= 0, name, "an integer >= 0")
        need(self.schedule in SCHEDULES, "schedule", f"one of {SCHEDULES}")
        need(self.setting in ("E", "C", "S", "SC"), "setting", "E, C, S or SC")
        need(self.mission in ("hv", "av"), "mission", "'hv' or 'av'")
        need(self.observation_preset in ("cpu", "paper"), "observation_preset", "'cpu' or 'paper'")
        need(isinstance(self.seed, int) and self.seed >= 0, "seed", "an integer >= 0")
        need(
            self.scenario is not None or self.net_path is not None,
            "scenario",
            "a scenario name or a net_path",
        )
        for name in ("lambda_e", "lambda_c", "lambda_s", "merge_reward", "collision_reward"):
            v = getattr(self, name)
            need(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)),
                 name, "a finite number or null")

    @classmethod
    def preset(cls, name: str, **overrides) -> TrainConfig:
        """``cpu``: learns on 2 cores within an hour; ``paper``: REFERENCE values."""
        if name == "cpu":
            base = cls()
        elif name == "paper":
            base = cls(
                episodes=15_000,
                observation_preset="paper",
                dqn=DQNConfig.paper(),
                phase_episodes=100,
                checkpoint_every=250,
                validate_every=500,
                validate_episodes=50,
            )
        else:
            raise ConfigError(f"preset: expected 'cpu' or 'paper', got {name!r}")
        return dataclasses.replace(base, **overrides)

    def env_options(self) -> dict:
        from symco_sumo.config import RewardConfig

        overrides = {k: getattr(self, k) for k in ("lambda_e", "lambda_c", "lambda_s", "merge_reward")
                     if getattr(self, k) is not None}
        if self.collision_reward is not None:
            overrides["w_collision"] = self.collision_reward
        return dict(
            scenario=None if self.net_path else self.scenario,
            net_path=self.net_path,
            mission=self.mission,
            randomness=self.randomness,
            reward=RewardConfig.preset(self.setting, **overrides),
            observation="velocity_map",
            observation_options={
                "preset": self.observation_preset,
                "dtype": "uint8",
                "history": self.history,
            },
        )

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["dqn"] = self.dqn.to_dict()
        return d

    @classmethod
    def from_dict(cls, data: dict) -> TrainConfig:
        data = dict(data)
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ConfigError(
                f"train config: unknown fields {sorted(unknown)}; expected some of {sorted(known)}"
            )
        if isinstance(data.get("dqn"), dict):
            data["dqn"] = DQNConfig.from_dict(data["dqn"])
        return cls(**data)


# ------------------------------------------------------------------ rollouts
class RolloutWorker:
    """Runs episodes in its own env (own process: libsumo allows one per process)."""

    def __init__(self, env_options: dict, network: str, obs_shape, n_actions: int, seed: int):
        import torch

        from symco_sumo.agents.networks import make_network
        from symco_sumo.env import MergeParallelEnv

        torch.set_num_threads(1)
        self.env = MergeParallelEnv(**env_options)
        self.net = make_network(network, tuple(obs_shape), n_actions).eval()
        self.frozen = make_network(network, tuple(obs_shape), n_actions).eval()
        self.base_seed = seed
        self.rng = np.random.default_rng(seed)

    def _q(self, net, obs: np.ndarray) -> np.ndarray:
        import torch

        with torch.no_grad():
            return net(torch.as_tensor(obs)).numpy()

    def run(self, weights, frozen_weights, epsilon: float, learner: int | None, seed: int) -> dict:
        """One episode. ``learner``: index of the exploring agent (semi-sequential) or
        None (every agent explores with the online weights). Returns its transitions."""
        import torch

        self.net.load_state_dict({k: torch.as_tensor(v) for k, v in weights.items()})
        if frozen_weights is not None:
            self.frozen.load_state_dict({k: torch.as_tensor(v) for k, v in frozen_weights.items()})
        env = self.env
        # exploration noise is a function of the episode seed alone, so a run is the same
        # whichever worker plays an episode, and a resumed run repeats an uninterrupted one
        self.rng = np.random.default_rng([self.base_seed, seed])
        obs, _ = env.reset(seed=seed)
        agents = list(env.possible_agents)
        transitions = []
        ret = {a: 0.0 for a in agents}
        steps = 0
        while env.agents:
            steps += 1
            live = list(env.agents)
            batch = np.stack([obs[a] for a in live])
            q_online = self._q(self.net, batch)
            q_frozen = self._q(self.frozen, batch) if learner is not None else q_online
            actions = {}
            for i, a in enumerate(live):
                learning = learner is None or agents.index(a) == learner
                q = q_online[i] if learning else q_frozen[i]
                if learning and self.rng.random() < epsilon:
                    actions[a] = int(self.rng.integers(0, q.shape[0]))
                else:
                    actions[a] = int(np.argmax(q))
            nxt, rewards, terms, truncs, infos = env.step(actions)
            for a in live:
                ret[a] += rewards[a]
                if learner is None or agents.index(a) == learner:
                    transitions.append(
                        (
                            agents.index(a),
                            obs[a],
                            actions[a],
                            rewards[a],
                            nxt[a],
                            bool(terms[a]),
                            float(infos[a].get("merge_distance_m", math.inf)),
                        )
                    )
            obs = nxt
        return {
            "transitions": transitions,
            "metrics": dict(env.last_metrics),
            "steps": steps,
            "return": float(np.mean(list(ret.values()))),
        }

    def close(self):
        self.env.close()


def _worker_loop(conn, args):
    worker = RolloutWorker(*args)
    try:
        while True:
            msg = conn.recv()
            if msg is None:
                break
            conn.send(worker.run(*msg))
    finally:
        worker.close()


class _ProcessPool:
    """``workers`` RolloutWorkers in spawned processes, fed one episode at a time."""

    def __init__(self, n: int, args):
        import multiprocessing as mp

        ctx = mp.get_context("spawn")
        self.pipes, self.procs = [], []
        for _i in range(n):
            parent, child = ctx.Pipe()
            wargs = args
            p = ctx.Process(target=_worker_loop, args=(child, wargs), daemon=True)
            p.start()
            self.pipes.append(parent)
            self.procs.append(p)

    def map(self, jobs):
        for pipe, job in zip(self.pipes, jobs, strict=False):
            pipe.send(job)
        return [pipe.recv() for pipe, _ in zip(self.pipes, jobs, strict=False)]

    def close(self):
        for pipe in self.pipes:
            try:
                pipe.send(None)
            except (BrokenPipeError, OSError):
                pass
        for p in self.procs:
            p.join(timeout=10)
            if p.is_alive():
                p.terminate()


class _RayPool:
    """The same RolloutWorkers as Ray actors (one process each)."""

    def __init__(self, n: int, args, address: str):
        try:
            import ray
        except ImportError:
            raise ConfigError("--ray needs Ray: pip install 'symco-sumo[ray]'") from None
        self.ray = ray
        if not ray.is_initialized():
            ray.init(
                address=None if address == "local" else address,
                include_dashboard=False,
                ignore_reinit_error=True,
                log_to_driver=False,
            )
        actor = ray.remote(num_cpus=1)(RolloutWorker)
        self.actors = [actor.remote(*args) for _ in range(n)]

    def map(self, jobs):
        return self.ray.get([a.run.remote(*job) for a, job in zip(self.actors, jobs, strict=False)])

    def close(self):
        for a in self.actors:
            self.ray.kill(a)


class _LocalPool:
    def __init__(self, args):
        self.worker = RolloutWorker(*args)

    def map(self, jobs):
        return [self.worker.run(*job) for job in jobs]

    def close(self):
        self.worker.close()


# ------------------------------------------------------------------ trainer
class Trainer:
    """Runs (or resumes) a training run in ``run_dir``."""

    def __init__(
        self,
        config: TrainConfig,
        run_dir,
        *,
        resume: bool = False,
        progress: bool = True,
        time_limit_s: float | None = None,
    ):
        """``time_limit_s``: stop (with a checkpoint, as on SIGTERM) once this much wall time
        has passed in this invocation; ``--resume`` continues from there."""
        self.config = config
        self.time_limit_s = time_limit_s
        self.run_dir = Path(run_dir)
        self.progress = progress
        self.ckpt_path = self.run_dir / "checkpoint.pt"
        self.log_path = self.run_dir / "train_log.csv"
        if resume:
            if not self.ckpt_path.exists():
                raise ConfigError(f"{self.run_dir}: nothing to resume (no checkpoint.pt)")
        elif self.ckpt_path.exists():
            raise ConfigError(
                f"{self.run_dir}: a run exists here; pass --resume to continue it or choose another --out"
            )
        self.resume = resume
        self._stop = False

    def _obs_shape(self):
        from symco_sumo.observe import VelocityMapConfig

        vm = getattr(VelocityMapConfig, self.config.observation_preset)(history=self.config.history)
        return vm.stack_shape

    def _save(self, agent: DQNAgent, state: dict, frozen: dict) -> None:
        """Atomic checkpoint: learner (with replay), frozen allies' weights w-, schedule."""
        import torch

        _replace_atomically(self.run_dir / "frozen.pt", lambda tmp: torch.save(frozen, tmp))
        agent.save(self.run_dir / "policy.pt", include_replay=False)
        # the last disseminated w+ (= the allies' w-): what semi-sequential training deploys
        deployed = agent.state_dict(include_replay=False)
        deployed["q"] = frozen
        _replace_atomically(self.run_dir / "disseminated.pt", lambda tmp: torch.save(deployed, tmp))
        agent.save(self.ckpt_path)
        _replace_atomically(self.run_dir / "trainer_state.json",
                            lambda tmp: tmp.write_text(json.dumps({"episode": state["episode"]})))

    def _validate(self, pool, agent: DQNAgent, episode: int, best: dict | None) -> dict | None:
        """Runs the current network greedily in every AV on the validation seeds; keeps
        it as best.pt (and best.json) when it beats ``best``. Returns the best record."""
        cfg = self.config
        weights = {k: v.detach().cpu() for k, v in agent.q_network.state_dict().items()}
        metrics = []
        seeds = [VALIDATION_SEED + i for i in range(cfg.validate_episodes)]
        for i in range(0, len(seeds), cfg.workers):
            jobs = [(weights, None, 0.0, None, s) for s in seeds[i : i + cfg.workers]]
            metrics += [res["metrics"] for res in pool.map(jobs)]
        score = validation_score(metrics)
        record = {
            "episode": episode,
            "score": list(score),
            "crashed": float(np.mean([m["crashed"] for m in metrics])),
            "merge_failed": float(np.mean([m["merge_failed"] for m in metrics])),
            "distance_travelled_m": -score[1],
            "episodes": cfg.validate_episodes,
        }
        self._log_validation(record)
        if best is None or tuple(score) < tuple(best["score"]):
            agent.save(self.run_dir / "best.pt", include_replay=False)
            _replace_atomically(self.run_dir / "best.json",
                                lambda tmp: tmp.write_text(json.dumps(record, indent=1)))
            return record
        return best

    def _log_validation(self, record: dict) -> None:
        _append_row(self.run_dir / "validation_log.csv", {k: v for k, v in record.items() if k != "score"})

    def _handle_signal(self, signum, frame):
        self._stop = True

    def run(self) -> dict:
        import torch
        from tqdm.auto import tqdm

        cfg = self.config
        self.run_dir.mkdir(parents=True, exist_ok=True)
        obs_shape = self._obs_shape()
        if self.resume:
            agent = DQNAgent.load(self.ckpt_path)
            state = json.loads((self.run_dir / "trainer_state.json").read_text())
            # drop log rows written after the checkpoint: they are replayed now
            if self.log_path.exists():
                log = pd.read_csv(self.log_path)
                log[log["episode"] < state["episode"]].to_csv(self.log_path, index=False)
        else:
            agent = DQNAgent(cfg.dqn, obs_shape, 5, seed=cfg.seed, obs_dtype=np.uint8)
            state = {"episode": 0}
            self._write_manifest()
        if self.resume and (self.run_dir / "frozen.pt").exists():
            frozen = torch.load(self.run_dir / "frozen.pt", weights_only=True)
        else:
            frozen = {k: v.detach().cpu().clone() for k, v in agent.q_network.state_dict().items()}

        args = (cfg.env_options(), cfg.dqn.network, obs_shape, 5, cfg.seed)
        if cfg.ray:
            pool = _RayPool(cfg.workers, args, cfg.ray)
        elif cfg.workers > 1:
            pool = _ProcessPool(cfg.workers, args)
        else:
            pool = _LocalPool(args)

        writer = None
        try:
            from torch.utils.tensorboard import SummaryWriter

            writer = SummaryWriter(str(self.run_dir / "tb"))
        except Exception:  # TensorBoard is optional at run time
            writer = None

        old = {s: signal.signal(s, self._handle_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        bar = tqdm(
            total=cfg.episodes,
            initial=state["episode"],
            desc="train",
            unit="ep",
            disable=not self.progress,
            dynamic_ncols=True,
        )
        n_agents = len(pool_agents(cfg))
        best_path = self.run_dir / "best.json"
        best = json.loads(best_path.read_text()) if self.resume and best_path.exists() else None
        if self.resume and (self.run_dir / "validation_log.csv").exists():
            vlog = pd.read_csv(self.run_dir / "validation_log.csv")
            vlog[vlog["episode"] <= state["episode"]].to_csv(
                self.run_dir / "validation_log.csv", index=False
            )
        recent: list[dict] = []
        t0 = time.perf_counter()
        try:
            while state["episode"] < cfg.episodes and not self._stop:
                if self.time_limit_s is not None and time.perf_counter() - t0 >= self.time_limit_s:
                    self._stop = True
                    break
                ep = state["episode"]
                n_jobs = min(max(1, cfg.workers), cfg.episodes - ep)
                weights = {k: v.detach().cpu() for k, v in agent.q_network.state_dict().items()}
                jobs = []
                for j in range(n_jobs):
                    e = ep + j
                    if cfg.schedule == "semi-sequential":
                        learner = (e // cfg.phase_episodes) % n_agents
                        fw = frozen
                    else:
                        learner, fw = None, None
                    jobs.append((weights, fw, agent.epsilon, learner, TRAIN_SEED + cfg.seed * 1_000_003 + e))
                results = pool.map(jobs)
                for j, res in enumerate(results):
                    e = ep + j
                    losses = []
                    for stream, o, a, r, o2, done, md in res["transitions"]:
                        agent.observe(
                            o, a, r, o2, done, merge_distance_m=md, stream=f"{e}:{stream}"
                        )
                        for _ in range(cfg.updates_per_step):
                            stats = agent.train_step()
                            if stats:
                                losses.append(stats["loss"])
                    m = res["metrics"]
                    row = {
                        "episode": e,
                        "return": res["return"],
                        "crashed": m["crashed"],
                        "merged": m["merged"],
                        "merge_failed": m["merge_failed"],
                        "distance_travelled_m": m["distance_travelled_m"],
                        "epsilon": agent.epsilon,
                        "loss": float(np.mean(losses)) if losses else math.nan,
                        "transitions": agent.steps,
                        "grad_steps": agent.grad_steps,
                        "wall_s": time.perf_counter() - t0,
                    }
                    self._log(row)
                    if writer is not None:
                        for k in (
                            "return",
                            "crashed",
                            "merged",
                            "epsilon",
                            "loss",
                            "distance_travelled_m",
                        ):
                            writer.add_scalar(f"train/{k}", float(row[k]), e)
                    recent = (recent + [row])[-50:]
                    state["episode"] = e + 1
                    if cfg.schedule == "semi-sequential" and (e + 1) % cfg.phase_episodes == 0:
                        # end of a phase: disseminate w+ to all allies
                        frozen = {
                            k: v.detach().cpu().clone()
                            for k, v in agent.q_network.state_dict().items()
                        }
                    bar.update(1)
                    bar.set_postfix(
                        ret=f"{np.mean([r['return'] for r in recent]):.2f}",
                        crash=f"{np.mean([r['crashed'] for r in recent]):.0%}",
                        merge=f"{np.mean([r['merged'] for r in recent]):.0%}",
                        eps=f"{agent.epsilon:.2f}",
                    )
                    if cfg.validate_every and state["episode"] % cfg.validate_every == 0:
                        best = self._validate(pool, agent, state["episode"], best)
                        bar.write(
                            f"validation @ {state['episode']}: best so far @ {best['episode']} "
                            f"(crashed {best['crashed']:.0%}, merge failed {best['merge_failed']:.0%})"
                        )
                    if state["episode"] % cfg.checkpoint_every == 0:
                        self._save(agent, state, frozen)
            self._save(agent, state, frozen)
        finally:
            bar.close()
            for s, h in old.items():
                signal.signal(s, h)
            pool.close()
            if writer is not None:
                writer.close()
        return {
            "episodes": state["episode"],
            "interrupted": self._stop,
            "checkpoint": str(self.ckpt_path),
        }

    def _log(self, row: dict) -> None:
        _append_row(self.log_path, row)

    def _write_manifest(self) -> None:
        import platform

        import gymnasium
        import torch

        import symco_sumo

        versions = {
            "symco_sumo": symco_sumo.__version__,
            "python": platform.python_version(),
            "torch": torch.__version__,
            "numpy": np.__version__,
            "gymnasium": gymnasium.__version__,
        }
        try:
            import libsumo

            versions["sumo"] = libsumo.getVersion()[1] if hasattr(libsumo, "getVersion") else "?"
        except Exception:  # version lookup only
            pass
        try:
            from importlib.metadata import version

            versions["eclipse-sumo"] = version("eclipse-sumo")
        except Exception:
            pass
        manifest = {
            "config": self.config.to_dict(),
            "seed": self.config.seed,
            "versions": versions,
            "device": str(torch.device("cuda" if torch.cuda.is_available() else "cpu")),
        }
        (self.run_dir / "config.json").write_text(json.dumps(manifest, indent=2, default=str))


def pool_agents(cfg: TrainConfig) -> list[str]:
    """The agent names of the env a config makes (without starting SUMO)."""
    from symco_sumo.config import TrafficConfig

    n = TrafficConfig().n_avs
    return [f"av_{i}" for i in range(n)] + (["mission"] if cfg.mission == "av" else [])


WEIGHTS = ("auto", "best", "latest", "disseminated")
_WEIGHT_FILES = {"best": "best.pt", "latest": "policy.pt", "disseminated": "disseminated.pt"}


def policy_file(run_or_file, weights: str = "auto") -> Path:
    """The weights file to deploy from a run directory (or a file, returned as is).

    ``latest``: ``policy.pt``, the learner's current w+. ``disseminated``:
    ``disseminated.pt``, the last w+ handed to all allies at a phase end — what the
    semi-sequential scheme deploys. ``best``: ``best.pt``, the network that scored best on
    the validation seeds (runs with ``validate_every``). ``auto``: best where the run has
    one, else disseminated for semi-sequential runs that have one, else latest.
    """
    path = Path(run_or_file)
    if not path.is_dir():
        return path
    if weights not in WEIGHTS:
        raise ConfigError(f"weights: expected one of {WEIGHTS}, got {weights!r}")
    if weights == "auto" and (path / "best.pt").exists():
        weights = "best"
    if weights == "auto":
        schedule = None
        if (path / "config.json").exists():
            schedule = json.loads((path / "config.json").read_text())["config"].get("schedule")
        use = schedule == "semi-sequential" and (path / "disseminated.pt").exists()
        weights = "disseminated" if use else "latest"
    file = path / _WEIGHT_FILES[weights]
    if not file.exists():
        raise ConfigError(f"{path}: no {file.name} for --weights {weights}")
    return file


def greedy_policy(agent_or_path, device: str | None = None):
    """A rollout policy (see :mod:`symco_sumo.rollout`) acting greedily in every AV."""
    agent = (
        DQNAgent.load(agent_or_path, device=device)
        if isinstance(agent_or_path, (str, Path))
        else agent_or_path
    )

    def act(env, observations: dict[str, Any]) -> dict:
        live = list(env.agents)
        batch = np.stack([observations[a] for a in live])
        return dict(zip(live, agent.act(batch, greedy=True).tolist(), strict=True))

    return act, agent
