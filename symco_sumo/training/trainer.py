"""Multi-agent DQN training on the merge env: semi-sequential or simultaneous.

One Q-network is trained offline and deployed in every AV
(Toghi et al. 2021, Sec. IV; docs/paper.md, "The paper").

- ``semi-sequential`` (the paper): during a *phase* of ``k`` episodes one agent (AV
  ``phase mod n``) explores and learns with the online weights w⁺ while its allies act
  greedily with the frozen weights w⁻ of the previous phase; at the end of the phase w⁺
  is disseminated (w⁻ ← w⁺). Only the learning agent's transitions are stored.
- ``simultaneous`` (the authors' code): every AV acts ε-greedily with the online
  network and every AV's transition is stored separately.

Rollouts run in a :class:`~symco_sumo.parallel.WorkerPool` (this process, ``workers``
spawned processes, or Ray). The learner takes ``updates_per_step`` gradient steps per
stored transition, as the authors did (one per env step).

The run directory (``--out``)::

    config.json          the resolved TrainConfig, seed, versions (written first)
    train_log.csv        one row per training episode
    validation_log.csv   one row per validation check
    checkpoint.pt        the learner with its replay, the episode counter and w-: ONE file,
                         replaced atomically, so network and counter never mix
    policy.pt            the learner's current w+ (no replay)
    disseminated.pt      the last w+ handed to all allies at a phase end
    best.pt, best.json   the best network on the validation seeds, and its record
    policies/            with keep_every: policy_<episode>.pt, the network of those checkpoints
    timing.json          where the wall time went: collect (acting + env, in the workers:
                         act_s, env_s), learn, validate, checkpoint; env and gradient steps
    trainer_state.json   written last at every checkpoint: episode and status
                         (running / interrupted / complete)
    tb/                  TensorBoard scalars against environment steps
"""

from __future__ import annotations

import contextlib
import math
import shutil
import signal
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from symco_sumo.agents.dqn import DQNAgent, read_checkpoint
from symco_sumo.config import randomness_name
from symco_sumo.errors import CheckpointError, ConfigError
from symco_sumo.files import (
    LOCK_FILE,
    append_csv_row,
    atomic_write,
    ensure_unlocked,
    locked_dir,
    read_csv_log,
    read_json,
    remove_stale_temporaries,
    write_csv,
    write_json,
    write_torch,
)
from symco_sumo.training.config import VALIDATION_SEED, TrainConfig, train_seed
from symco_sumo.training.selection import replaces_best, validation_score
from symco_sumo.training.worker import EpisodeJob, WorkerSpec, close_worker, play_episode

# every file a run writes; a fresh start clears the ones an unfinished start left behind
RUN_FILES = (
    "config.json",
    "train_log.csv",
    "validation_log.csv",
    "checkpoint.pt",
    "policy.pt",
    "disseminated.pt",
    "frozen.pt",
    "best.pt",
    "best.json",
    "trainer_state.json",
    "timing.json",
)
STATUSES = ("running", "interrupted", "complete")


def run_status(run_dir) -> dict | None:
    """A run directory's ``trainer_state.json`` (episode, status), or None if it has none."""
    path = Path(run_dir) / "trainer_state.json"
    if not path.exists():
        return None
    state = read_json(path, "trainer state")
    if not isinstance(state, dict) or not isinstance(state.get("episode"), int):
        raise CheckpointError(f"{path}: not a trainer state (expected an 'episode' count)")
    if state.get("status", "complete") not in STATUSES:
        raise CheckpointError(f"{path}: status {state.get('status')!r}; expected one of {STATUSES}")
    return state


def env_spaces(env_config):
    """``(possible agents, observation space, number of actions)`` of an env config, read
    from the environment itself (the network is analysed; SUMO is not started)."""
    from symco_sumo.environment import MergeParallelEnv

    env = MergeParallelEnv(env_config)
    try:
        agents = list(env.possible_agents)
        return agents, env.observation_space(agents[0]), int(env.action_space(agents[0]).n)
    finally:
        env.close()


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
        has passed in this invocation's training loop (counted once the workers and their
        simulations are set up, so a limit shorter than the setup still trains a first batch);
        ``--resume`` continues from there."""
        self.config = config
        self.time_limit_s = time_limit_s
        self.run_dir = Path(run_dir)
        self.progress = progress
        self.ckpt_path = self.run_dir / "checkpoint.pt"
        self.log_path = self.run_dir / "train_log.csv"
        self.vlog_path = self.run_dir / "validation_log.csv"
        if self.run_dir.exists() and not self.run_dir.is_dir():
            raise ConfigError(f"{self.run_dir}: --out is a file, not a directory")
        ensure_unlocked(self.run_dir)  # another run writing here: say so before anything else
        if resume:
            if not self.ckpt_path.exists():
                raise ConfigError(f"{self.run_dir}: nothing to resume (no checkpoint.pt)")
            run_status(self.run_dir)  # a state file that is there must be readable
        elif self.ckpt_path.exists():
            raise ConfigError(
                f"{self.run_dir}: a run exists here; pass --resume to continue it or choose another --out"
            )
        self.resume = resume
        self._stop = False
        self._signalled = False
        # what the env says about itself: agents, shapes and the action count
        self.agents, space, self.n_actions = env_spaces(config.env)
        self.obs_shape = tuple(space.shape)
        self.obs_dtype = np.dtype(space.dtype)
        if config.validate_networks:
            from symco_sumo.scenarios import same_network

            shared = [
                v
                for v in config.validate_networks
                for t in config.train_networks
                if same_network(v, t)
            ]
            if shared:
                raise ConfigError(
                    f"validate networks: {shared[0]} is also a training network; validation "
                    "needs networks apart from the training ones"
                )
        self.spec_pooled = bool(config.worker_env.networks)
        self.spec = WorkerSpec(
            config.worker_env.to_dict(),
            config.dqn.network,
            self.obs_shape,
            self.n_actions,
            config.seed,
            float(config.dqn.network_width),
            config.dqn.dueling,
            config.dqn.action_mask,
            config.teacher,
        )

    # ------------------------------------------------------------------ the loop
    def run(self) -> dict:
        """Train until ``episodes`` (or a stop: SIGINT, SIGTERM, the time limit), with a
        checkpoint at the end; returns ``{"episodes", "interrupted", "signalled",
        "checkpoint"}`` (``signalled``: a signal, not the time limit, stopped it)."""
        fresh, made = self._prepare_directory()
        try:
            return self._train(fresh, made)
        finally:
            self._lock.close()  # the run folder is free for the next command

    def _train(self, fresh: bool, made: bool) -> dict:
        try:
            agent, episode, frozen, best = self._restore()
            env_steps = self._env_steps
            with (
                self._signals(),
                self._workers() as pool,
                self._board() as board,
                self._progress(episode) as bar,
            ):
                t0 = time.perf_counter()  # the time limit counts from here, the simulations set up
                while episode < self.config.episodes and not self._should_stop(t0):
                    with self._timed("collect_s"):
                        batch = self._collect(pool, agent, frozen, episode)
                    for e, result in enumerate(batch, start=episode):
                        for k, v in result.get("timing", {}).items():
                            self.timing[k] = self.timing.get(k, 0.0) + v
                        with self._timed("learn_s"):
                            losses = self._learn(agent, e, result)
                        env_steps += result["steps"]
                        self._log_episode(agent, e, result, losses, time.perf_counter() - t0)
                        board.episode(e, env_steps, result, losses, agent)
                        episode = e + 1
                        frozen = self._disseminate(agent, episode, frozen)
                        bar.episode(result, agent)
                        if self.config.validate_every and episode % self.config.validate_every == 0:
                            with self._timed("validate_s"):
                                best = self._validate(pool, agent, episode, best)
                            board.validation(env_steps, best["last"])
                            bar.write(
                                f"validation @ {episode}: best so far @ {best['episode']} "
                                f"(crashed {best['crashed']:.0%}, merge failed {best['merge_failed']:.0%})"
                            )
                        if episode % self.config.checkpoint_every == 0:
                            with self._timed("checkpoint_s"):
                                self._checkpoint(agent, episode, frozen, best, env_steps, "running")
                status = "complete" if episode >= self.config.episodes else "interrupted"
                self._checkpoint(agent, episode, frozen, best, env_steps, status)
        except BaseException:
            if fresh and not self.ckpt_path.exists():
                self._remove_run_files()  # a start that failed leaves nothing behind
                with contextlib.suppress(OSError):
                    (
                        self.run_dir / LOCK_FILE
                    ).unlink()  # held until the run returns: no one waits on it
                    if made:
                        self.run_dir.rmdir()
            raise
        return {
            "episodes": episode,
            "interrupted": episode < self.config.episodes,
            "signalled": self._signalled and episode < self.config.episodes,
            "checkpoint": str(self.ckpt_path),
        }

    # ------------------------------------------------------------------ steps
    def _prepare_directory(self) -> tuple[bool, bool]:
        """Create the run directory; a fresh start clears what an earlier start that never
        checkpointed left behind. Returns (a fresh start, this call made the directory)."""
        made = not self.run_dir.exists()
        try:
            self.run_dir.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryFile(
                dir=self.run_dir
            ):  # writable? (root passes os.access in /proc)
                pass
        except OSError as exc:
            raise ConfigError(
                f"{self.run_dir}: cannot write the run directory ({exc.strerror})"
            ) from None
        # one writer per run folder: a second symco train into it exits naming this one
        self._lock = contextlib.ExitStack()
        try:
            self._lock.enter_context(locked_dir(self.run_dir, f"symco train --out {self.run_dir}"))
        except ConfigError:
            if made:
                with contextlib.suppress(OSError):
                    (self.run_dir / LOCK_FILE).unlink()
                    self.run_dir.rmdir()
            raise
        # temporary files of a write that a kill -9 cut short: no writer is alive now
        remove_stale_temporaries(self.run_dir)
        if not self.resume:
            self._remove_run_files()
            self._write_manifest()
        return not self.resume, made

    def _remove_run_files(self) -> None:
        for name in RUN_FILES:
            with contextlib.suppress(FileNotFoundError):
                (self.run_dir / name).unlink()
        shutil.rmtree(self.run_dir / "tb", ignore_errors=True)
        shutil.rmtree(self.run_dir / "policies", ignore_errors=True)

    def _restore(self):
        """``(agent, episode, frozen w-, best record)`` of a new run or the checkpoint."""
        cfg = self.config
        self._env_steps = 0
        self.timing: dict[str, float] = {}  # where the wall time went, summed over the run
        if not self.resume:
            agent = DQNAgent(
                cfg.dqn,
                _net_shape(self.obs_shape),
                self.n_actions,
                seed=cfg.seed,
                obs_dtype=self.obs_dtype,
                quantize_obs=cfg.env.observation.kind == "velocity_map",
            )
            if cfg.init_from:
                agent.warm_start(read_checkpoint(cfg.init_from), where=cfg.init_from)
            return agent, 0, _weights(agent), None
        state = read_checkpoint(self.ckpt_path)
        agent = DQNAgent.from_state(state, device=cfg.dqn.device, where=str(self.ckpt_path))
        if agent.obs_shape != _net_shape(self.obs_shape) or agent.n_actions != self.n_actions:
            raise CheckpointError(
                f"{self.ckpt_path}: made for observations {agent.obs_shape} / {agent.n_actions} "
                f"actions, but this run's env gives {_net_shape(self.obs_shape)} / {self.n_actions}"
            )
        _check_same_learner(self.ckpt_path, agent.config, cfg.dqn)

        trainer = state.get("trainer")
        if trainer is None:
            raise CheckpointError(
                f"{self.ckpt_path}: not a checkpoint of this trainer (it holds no episode counter)"
            )
        episode, frozen, best = trainer["episode"], trainer["frozen"], trainer.get("best")
        self._env_steps = int(trainer.get("env_steps", 0))
        self.timing = {k: float(v) for k, v in (trainer.get("timing") or {}).items()}
        # log rows written after the checkpoint are replayed now
        for path, keep in (
            (self.log_path, lambda df: df["episode"] < episode),
            (self.vlog_path, lambda df: df["episode"] <= episode),
        ):
            if path.exists():
                try:
                    df = read_csv_log(path)
                except ConfigError as exc:
                    raise CheckpointError(str(exc)) from None
                if df.empty:
                    path.unlink()  # no row made it: the next one writes the header again
                    continue
                if "episode" not in df:
                    raise CheckpointError(f"{path}: not a training log (no 'episode' column)")
                write_csv(path, df[keep(df)])
        return agent, episode, frozen, best

    def _should_stop(self, t0: float) -> bool:
        if self.time_limit_s is not None and time.perf_counter() - t0 >= self.time_limit_s:
            self._stop = True
        return self._stop

    def _collect(self, pool, agent: DQNAgent, frozen: dict, episode: int) -> list[dict]:
        """Play the next ``workers`` episodes with the current weights (in parallel)."""
        cfg = self.config
        weights = _weights(agent, clone=False)
        jobs = []
        for e in range(episode, min(episode + cfg.workers, cfg.episodes)):
            semi = cfg.schedule == "semi-sequential"
            learner = (e // cfg.phase_episodes) % len(self.agents) if semi else None
            seed = train_seed(cfg.seed, e)
            jobs.append(
                (
                    self.spec,
                    EpisodeJob(
                        weights,
                        frozen if semi else None,
                        agent.epsilon,
                        learner,
                        seed,
                        cfg.episode_randomness(e),
                        cfg.episode_network(seed),
                        cfg.teacher_drives(e),
                        cfg.episode_flow(e),
                    ),
                )
            )
        return pool.map(play_episode, jobs)

    def _learn(self, agent: DQNAgent, episode: int, result: dict) -> list[float]:
        """Store the episode's transitions, each followed by its share of gradient steps:
        after the n-th transition of the run, floor(n u) - floor((n-1) u) of them for
        ``u = updates_per_step`` (a function of the checkpointed counter, so a resumed run
        takes the same steps). Returns the losses."""
        losses = []
        u = self.config.updates_per_step
        for t in result["transitions"]:
            agent.observe(t, stream_prefix=f"{episode}:")
            n = agent.steps
            for _ in range(math.floor(n * u) - math.floor((n - 1) * u)):
                stats = agent.train_step()
                if stats:
                    losses.append(stats["loss"])
        return losses

    def _log_episode(
        self, agent: DQNAgent, episode: int, result: dict, losses: list[float], wall_s: float
    ) -> None:
        m = result["metrics"]
        pooled = (
            {"network": result["network"]} if self.spec_pooled else {}
        )  # which network of the pool
        append_csv_row(
            self.log_path,
            {
                "episode": episode,
                **pooled,
                "return": result["return"],
                "crashed": m["crashed"],
                "merged": m["merged"],
                "merge_failed": m["merge_failed"],
                "distance_travelled_m": m["distance_travelled_m"],
                "epsilon": agent.epsilon,
                "loss": float(np.mean(losses)) if losses else math.nan,
                "transitions": agent.steps,
                "grad_steps": agent.grad_steps,
                "wall_s": wall_s,
            },
        )

    def _disseminate(self, agent: DQNAgent, episode: int, frozen: dict) -> dict:
        """At a phase end (semi-sequential), w+ becomes every ally's w-."""
        cfg = self.config
        if cfg.schedule == "semi-sequential" and episode % cfg.phase_episodes == 0:
            return _weights(agent)
        return frozen

    def _validate(self, pool, agent: DQNAgent, episode: int, best: dict | None) -> dict:
        """Runs the current network greedily in every AV on the validation seeds; keeps
        it as best.pt (and best.json) when it beats ``best``. Returns the best record,
        with the check just made under ``"last"``."""
        cfg = self.config
        weights = _weights(agent, clone=False)
        levels = cfg.validation_levels
        jobs = [
            (
                self.spec,
                EpisodeJob(
                    weights, None, 0.0, None, VALIDATION_SEED + i, level, cfg.validation_network(i)
                ),
            )
            for level in levels
            for i in range(cfg.validate_episodes)
        ]
        screen = min(cfg.validate_screen, len(jobs))
        results = pool.map(play_episode, jobs[:screen]) if screen else []
        # crash rate + merge-failed rate of the first episodes (the score's first key)
        screened = (
            bool(screen)
            and validation_score([r["metrics"] for r in results])[0] > cfg.validate_screen_rate
        )
        if not screened:
            results += pool.map(play_episode, jobs[screen:])
        metrics = [res["metrics"] for res in results]
        score = validation_score(metrics)
        record = {
            "episode": episode,
            "score": list(score),
            "crashed": float(np.mean([m["crashed"] for m in metrics])),
            "merge_failed": float(np.mean([m["merge_failed"] for m in metrics])),
            "distance_travelled_m": -score[1],
            "episodes": len(metrics),
        }
        if cfg.validate_screen:
            record["screened"] = screened
        if self.spec_pooled:  # the networks the check played
            record["networks"] = ";".join(dict.fromkeys(res["network"] for res in results))
        if len(levels) > 1 and not screened:  # and each level's own rates
            n = cfg.validate_episodes
            for j, level in enumerate(levels):
                part = metrics[j * n : (j + 1) * n]
                name = randomness_name(level)
                record[f"crashed_{name}"] = float(np.mean([m["crashed"] for m in part]))
                record[f"merge_failed_{name}"] = float(np.mean([m["merge_failed"] for m in part]))
        # rare and short: rewritten whole (atomically) at every check
        row = pd.DataFrame([{k: v for k, v in record.items() if k != "score"}])
        if self.vlog_path.exists():
            row = pd.concat(
                [read_csv_log(self.vlog_path, "validation log"), row], ignore_index=True
            )
        write_csv(self.vlog_path, row)
        if replaces_best(record, best):
            state = agent.state_dict(include_replay=False) | {"selection": record}
            write_torch(self.run_dir / "best.pt", state)
            write_json(self.run_dir / "best.json", record, indent=1)
            best = record
        assert best is not None  # replaces_best takes the first check
        return {k: v for k, v in best.items() if k != "last"} | {"last": record}

    def _checkpoint(
        self,
        agent: DQNAgent,
        episode: int,
        frozen: dict,
        best: dict | None,
        env_steps: int,
        status: str,
    ) -> None:
        """The deployable files, then the one-file checkpoint (learner, replay, counter,
        w-, best record), then the status file: each replaced atomically."""
        self._env_steps = env_steps
        atomic_write(
            self.run_dir / "policy.pt", lambda f: agent.save(f, include_replay=False), binary=True
        )
        keep = self.config.keep_every
        if keep and episode % keep == 0 and episode > 0:
            (self.run_dir / "policies").mkdir(exist_ok=True)
            atomic_write(
                self.run_dir / "policies" / f"policy_{episode:06d}.pt",
                lambda f: agent.save(f, include_replay=False),
                binary=True,
            )
        # the last disseminated w+ (= the allies' w-): what semi-sequential training deploys
        deployed = agent.state_dict(include_replay=False)
        deployed["q"] = frozen
        write_torch(self.run_dir / "disseminated.pt", deployed)
        best = None if best is None else {k: v for k, v in best.items() if k != "last"}
        state = agent.state_dict(include_replay=True)
        state["trainer"] = {
            "episode": episode,
            "frozen": frozen,
            "best": best,
            "env_steps": env_steps,
            "timing": dict(self.timing),
        }
        write_torch(self.ckpt_path, state)
        write_json(
            self.run_dir / "timing.json",
            {
                "episodes": episode,
                "env_steps": env_steps,
                "grad_steps": agent.grad_steps,
                **self.timing,
            },
        )
        write_json(
            self.run_dir / "trainer_state.json",
            {"episode": episode, "status": status, "episodes": self.config.episodes},
        )

    # ------------------------------------------------------------------ context
    @contextlib.contextmanager
    def _timed(self, key: str):
        """Add the block's wall time to ``self.timing[key]`` (written to timing.json)."""
        t = time.perf_counter()
        try:
            yield
        finally:
            self.timing[key] = self.timing.get(key, 0.0) + time.perf_counter() - t

    @contextlib.contextmanager
    def _signals(self):
        """SIGINT and SIGTERM stop the loop after the current episode, with a checkpoint."""

        def stop(signum, frame):
            self._stop = self._signalled = True

        old = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield
        finally:
            for s, h in old.items():
                signal.signal(s, h)

    @contextlib.contextmanager
    def _workers(self):
        from symco_sumo.parallel import WorkerPool

        pool = WorkerPool(self.config.workers, ray=self.config.ray)
        try:
            yield pool
        finally:
            pool.close()
            if pool.in_process:
                close_worker()  # this process's SUMO run must end with the run

    @contextlib.contextmanager
    def _board(self):
        board = _Board(self.run_dir / "tb")
        try:
            yield board
        finally:
            board.close()

    @contextlib.contextmanager
    def _progress(self, episode: int):
        bar = _Progress(self.config.episodes, episode, self.progress)
        try:
            yield bar
        finally:
            bar.close()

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
            from importlib.metadata import version

            versions["eclipse-sumo"] = version("eclipse-sumo")
        except Exception:  # version lookup only
            pass
        manifest = {
            "config": self.config.to_dict(),
            "seed": self.config.seed,
            "versions": versions,
            "device": str(torch.device("cuda" if torch.cuda.is_available() else "cpu")),
        }
        write_json(self.run_dir / "config.json", manifest)


def _check_same_learner(path: Path, saved, wanted) -> None:
    """A checkpoint continues only the learner it was made by: same network, same DQN
    settings (the device may differ)."""
    if saved.network != wanted.network:
        raise CheckpointError(
            f"{path}: a {saved.network} checkpoint, but this run trains "
            f"{wanted.network}; resume it from its own run directory"
        )
    a, b = saved.to_dict(), wanted.to_dict()
    diff = sorted(k for k in a.keys() | b.keys() if k != "device" and a.get(k) != b.get(k))
    if diff:
        raise CheckpointError(
            f"{path}: made with other DQN settings: "
            + ", ".join(f"{k}={a.get(k)!r} (this run: {b.get(k)!r})" for k in diff)
        )


def _net_shape(obs_shape) -> tuple[int, int, int, int]:
    from symco_sumo.agents.networks import stack_shape

    return stack_shape(obs_shape)


def _weights(agent: DQNAgent, clone: bool = True) -> dict:
    """The online network's weights on the CPU (a copy unless ``clone=False``)."""
    return {
        k: (v.detach().cpu().clone() if clone else v.detach().cpu())
        for k, v in agent.q_network.state_dict().items()
    }


class _Progress:
    """The tqdm bar of a run: return, crash and merge rates of the last 50 episodes."""

    def __init__(self, total: int, initial: int, enabled: bool):
        from tqdm.auto import tqdm

        self.bar = tqdm(
            total=total,
            initial=initial,
            desc="train",
            unit="ep",
            disable=not enabled,
            dynamic_ncols=True,
        )
        self.recent: list[dict] = []

    def episode(self, result: dict, agent: DQNAgent) -> None:
        self.recent = (self.recent + [{"return": result["return"], **result["metrics"]}])[-50:]
        self.bar.update(1)
        self.bar.set_postfix(
            ret=f"{np.mean([r['return'] for r in self.recent]):.2f}",
            crash=f"{np.mean([r['crashed'] for r in self.recent]):.0%}",
            merge=f"{np.mean([r['merged'] for r in self.recent]):.0%}",
            eps=f"{agent.epsilon:.2f}",
        )

    def write(self, text: str) -> None:
        self.bar.write(text)

    def close(self) -> None:
        self.bar.close()


class _Board:
    """TensorBoard scalars (optional at run time) against environment steps — policy steps
    summed over episodes — with the episode count as a second axis (``by_episode/``).
    Only finite values are written (no loss before learning starts)."""

    def __init__(self, path: Path):
        self.writer: Any = None  # a SummaryWriter; None without TensorBoard
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.writer = SummaryWriter(str(path))
        except Exception:  # TensorBoard is optional at run time
            self.writer = None
        self._t = time.perf_counter()
        self._steps: int | None = None  # env and gradient steps at the last episode
        self._grads: int | None = None

    def _add(self, tag: str, value, step: int, episode: int | None = None) -> None:
        value = float(value)
        if self.writer is None or not math.isfinite(value):
            return
        self.writer.add_scalar(tag, value, step)
        if episode is not None:
            self.writer.add_scalar(f"by_episode/{tag}", value, episode)

    def episode(
        self, e: int, env_steps: int, result: dict, losses: list[float], agent: DQNAgent
    ) -> None:
        if self.writer is None:
            return
        m = result["metrics"]
        for tag, value in (
            ("train/return", result["return"]),
            ("train/crashed", m["crashed"]),
            ("train/merged", m["merged"]),
            ("train/merge_failed", m["merge_failed"]),
            ("train/distance_travelled_m", m["distance_travelled_m"]),
            ("train/epsilon", agent.epsilon),
            ("train/loss", np.mean(losses) if losses else math.nan),
        ):
            self._add(tag, value, env_steps, e + 1)
        now = time.perf_counter()
        if self._steps is not None and self._grads is not None and now > self._t:
            dt = now - self._t
            self._add("speed/env_steps_per_s", (env_steps - self._steps) / dt, env_steps)
            self._add("speed/grad_steps_per_s", (agent.grad_steps - self._grads) / dt, env_steps)
        self._t, self._steps, self._grads = now, env_steps, agent.grad_steps

    def validation(self, env_steps: int, record: dict) -> None:
        for k in ("crashed", "merge_failed", "distance_travelled_m"):
            self._add(f"validation/{k}", record[k], env_steps, record["episode"])

    def close(self) -> None:
        if self.writer is not None:
            self.writer.close()
