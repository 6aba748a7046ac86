"""The paper's experiments as grids of resumable trials (Toghi et al. 2021; docs/paper.md, "The paper").

A *trial* is one training run followed by its evaluation at each randomness level,
in its own directory ``OUT/trials/<name>/``::

    trial.json                 the trial's definition (a plain dict)
    train/                     a :class:`~symco_sumo.training.Trainer` run dir
    eval_<level>/episodes.csv  one metrics row per test episode (written complete)
    eval_low/fcd/              SUMO FCD of the first few low-randomness test episodes (.xml.gz)
    DONE.json                  written last: the trial is complete

Re-running the same command skips trials with ``DONE.json``, resumes training from
``train/checkpoint.pt`` and only evaluates the levels whose ``episodes.csv`` is missing.

Experiments:

- ``settings``: mission {hv, av} × setting {E, C, S, SC} × seeds.
- ``architectures``: the four Q-networks on one setting (default HV+SC), and a fully
  connected network on the occupancy grid (``occupancy_mlp``).
- ``svo``: λE = λC = 1 and λS = ratio · (λC + λE) for a sweep of ratios (mission hv).

:func:`run_trial` takes and returns plain dicts, so it runs unchanged in this process,
in a fresh spawned process or as a Ray task of a :class:`~symco_sumo.parallel.WorkerPool`.
"""

from __future__ import annotations

import dataclasses
import multiprocessing as mp
import os
import shutil
import signal
import time
from pathlib import Path

from symco_sumo.agents.config import IMAGE_NETWORKS
from symco_sumo.config import MISSIONS, RewardConfig
from symco_sumo.config import SETTINGS as _SETTING_WEIGHTS
from symco_sumo.errors import ConfigError, SymcoError
from symco_sumo.files import git_commit, read_json, write_csv, write_json
from symco_sumo.observe.config import observation_config
from symco_sumo.seeds import TEST_SEED
from symco_sumo.training.config import TrainConfig

EXPERIMENTS = ("settings", "architectures", "svo")
SETTINGS: tuple[str, ...] = tuple(_SETTING_WEIGHTS)  # E, C, S, SC
NETWORK_NAMES = IMAGE_NETWORKS  # Q-networks on the VelocityMap
# the architectures experiment's groups: the four VelocityMap networks, and the paper's
# other representation, the occupancy grid, through a fully connected network
OCCUPANCY_GROUP = "occupancy_mlp"
ARCHITECTURES = (*IMAGE_NETWORKS, OCCUPANCY_GROUP)
SVO_RATIOS = (0.0, 0.25, 0.5, 1.0, 2.0, 4.0)
LEVELS = ("low", "medium", "high")
FCD_EPISODES = 5  # low-randomness test episodes with FCD, for trajectory figures

# budget -> (train episodes, test episodes per randomness level, TrainConfig preset); every
# budget but the paper's trains the default recipe (symco_sumo/presets/default.toml)
BUDGETS = {
    "paper": (15_000, 3_000, "paper"),
    "full-cpu": (
        600,
        200,
        "default",
    ),  # the recipe's own 600 episodes: ~23 min per trial on one core
    "cpu": (300, 100, "default"),
    "tiny": (3, 2, "default"),
}
# Trials committed before the presets became files name the base config "cpu" and carry the
# default recipe as a dict of changes ("recipe"); they resolve to the same TrainConfig.
_BASE_PRESET = "cpu"
MODEL_FILE = "model.pt"  # a finished trial's deployed network (half precision, with its config)


def _ratio_label(r: float) -> str:
    return f"{r:g}"


DEFAULT_SCENARIO = "merge_paper"


def scenario_fields(scenario: str | None = None, net=None) -> dict:
    """The trial fields that name its network: ``{}`` for the default scenario (so the
    grids made before this option existed stay the same trials), ``{"scenario": NAME}`` or
    ``{"net_path": PATH}``. The network is read here, before any trial starts: a missing
    file, an unknown name or a network without an on-ramp is one error naming it."""
    from symco_sumo.scenarios import resolve
    from symco_sumo.sim.network import analyze_network

    if scenario is not None and net is not None:
        raise ConfigError("give --scenario or --net, not both")
    if net is not None and not Path(net).is_file():
        raise ConfigError(
            f"--net: {net}: no such file (expected a SUMO .net.xml or a scenario .toml)"
        )
    if net is None and scenario in (None, DEFAULT_SCENARIO):
        return {}
    source = resolve(scenario=scenario, net_path=net)
    analyze_network(source.net_path, source.main_route, source.ramp_edge)  # raises ScenarioError
    return {"scenario": scenario} if net is None else {"net_path": str(net)}


def build_trials(
    experiment: str,
    out,
    *,
    budget: str = "full-cpu",
    episodes: int | None = None,
    test_episodes: int | None = None,
    seeds: int = 1,
    levels=("low", "medium", "high"),
    settings=None,
    networks=None,
    ratios=None,
    setting: str = "SC",
    mission: str = "hv",
    network: str = "conv3d",
    scenario: str | None = None,
    net=None,
) -> list[dict]:
    """The trials of one experiment, as dicts for :func:`run_trial`.

    ``settings`` filters the settings grid by labels such as ``HV+SC``; ``networks`` and
    ``ratios`` choose the architectures and λS/(λC+λE) ratios; ``scenario`` (a shipped
    name) or ``net`` (a ``.net.xml`` / scenario ``.toml``) the network every trial trains
    and tests on (default merge_paper), see :func:`scenario_fields`.
    """
    if experiment not in EXPERIMENTS:
        raise ConfigError(f"experiment: expected one of {EXPERIMENTS}, got {experiment!r}")
    if budget not in BUDGETS:
        raise ConfigError(f"--budget: expected one of {sorted(BUDGETS)}, got {budget!r}")
    n_train, n_test, preset = BUDGETS[budget]
    n_train = episodes or n_train
    n_test = test_episodes or n_test
    levels = tuple(levels)
    for lv in levels:
        if lv not in LEVELS:
            raise ConfigError(f"--randomness-levels: expected some of {LEVELS}, got {lv!r}")
    if not levels:
        raise ConfigError("--randomness-levels: give at least one level")
    if seeds < 1:
        raise ConfigError(f"--seeds: expected >= 1, got {seeds}")
    setting, mission = setting.upper(), mission.lower()
    if setting not in SETTINGS:
        raise ConfigError(f"--setting: expected one of {SETTINGS}, got {setting!r}")
    if mission not in MISSIONS:
        raise ConfigError(f"--mission: expected one of {MISSIONS}, got {mission!r}")

    where = scenario_fields(scenario, net)
    cells: list[dict] = []  # one per group, before seeds
    if experiment == "settings":
        wanted = None
        if settings:
            wanted = [s.strip().upper() for s in settings if s.strip()]
            valid = [f"{m.upper()}+{s}" for m in MISSIONS for s in SETTINGS]
            bad = [w for w in wanted if w not in valid]
            if bad:
                raise ConfigError(f"--settings: unknown {bad}; expected some of {valid}")
        for m in MISSIONS:
            for s in SETTINGS:
                label = f"{m.upper()}+{s}"
                if wanted is None or label in wanted:
                    cells.append(dict(group=label, mission=m, setting=s, network=network))
        if wanted:  # keep the user's order
            cells.sort(key=lambda c: wanted.index(c["group"]))
    elif experiment == "architectures":
        nets = list(networks) if networks else list(ARCHITECTURES)
        bad = [n for n in nets if n not in ARCHITECTURES]
        if bad:
            raise ConfigError(f"--networks: unknown {bad}; expected some of {list(ARCHITECTURES)}")
        for n in nets:
            if n == OCCUPANCY_GROUP:  # the occupancy grid's defaults (one frame, as highway-env)
                cells.append(
                    dict(
                        group=n,
                        mission=mission,
                        setting=setting,
                        network="mlp",
                        observation="occupancy_grid",
                    )
                )
            else:
                cells.append(dict(group=n, mission=mission, setting=setting, network=n))
    else:
        rs = list(ratios) if ratios is not None and len(ratios) else list(SVO_RATIOS)
        for r in rs:
            if not r >= 0:
                raise ConfigError(f"--ratios: expected numbers >= 0, got {r!r}")
            # λE = λC = 1, λS = ratio · (λC + λE)
            cells.append(
                dict(
                    group=_ratio_label(r),
                    ratio=float(r),
                    lambda_s=float(r) * 2.0,
                    mission=mission,
                    setting="SC",
                    network=network,
                )
            )
    root = Path(out) / "trials"
    trials = []
    # seed-major: a grid stopped part-way (or shared across sessions) covers every cell
    # with seed 0 before any cell gets seed 1
    for seed in range(seeds):
        for cell in cells:
            prefix = "svo" if experiment == "svo" else ""
            name = f"{prefix}{cell['group']}-s{seed}".replace("+", "_")
            trials.append(
                dict(
                    experiment=experiment,
                    name=name,
                    seed=seed,
                    budget=budget,
                    preset=preset,
                    train_episodes=n_train,
                    test_episodes=n_test,
                    levels=list(levels),
                    dir=str(root / name),
                    **cell,
                    **where,
                )
            )
    return trials


def train_config(trial: dict) -> TrainConfig:
    """The TrainConfig of a trial."""
    preset = trial["preset"]
    base = TrainConfig() if preset == _BASE_PRESET else TrainConfig.preset(preset)
    base = base.with_changes(trial.get("recipe") or {}, f"trial {trial.get('name')}: recipe")
    dqn = base.dqn.replace(network=trial["network"])
    overrides = {"lambda_s": float(trial["lambda_s"])} if "lambda_s" in trial else {}
    env = base.env.replace(
        mission=trial["mission"], reward=RewardConfig.preset(trial["setting"], **overrides)
    )
    if "observation" in trial:
        env = env.replace(observation=observation_config(trial["observation"]))
    if "scenario" in trial:
        env = env.replace(scenario=trial["scenario"], net_path=None)
    elif "net_path" in trial:
        env = env.replace(net_path=trial["net_path"], scenario=None)
    return dataclasses.replace(
        base,
        env=env,
        episodes=trial["train_episodes"],
        seed=trial["seed"],
        workers=1,
        ray=None,
        checkpoint_every=min(base.checkpoint_every, trial["train_episodes"]),
        dqn=dqn,
    )


# keys whose change makes a finished trial a different trial (besides its TrainConfig, which
# the preset and recipe make)
_IDENTITY = (
    "experiment",
    "mission",
    "setting",
    "network",
    "observation",
    "seed",
    "train_episodes",
    "test_episodes",
    "lambda_s",
    "scenario",
    "net_path",
)


def _check_same(trial: dict, path: Path) -> None:
    old = read_json(path, "trial definition")
    diff = [k for k in _IDENTITY if old.get(k) != trial.get(k)]
    if not diff and train_config(old).to_dict() != train_config(trial).to_dict():
        diff = ["preset"]  # another recipe: the same cell, trained another way
    if diff:
        raise SymcoError(
            f"{path.parent}: holds a trial with other {', '.join(diff)} "
            f"({', '.join(f'{k}={old.get(k)!r}' for k in diff)}); use another --out"
        )


def _network_label(fields: dict) -> str:
    return fields["net_path"] or fields["scenario"] or DEFAULT_SCENARIO


def _check_same_network(trial: dict) -> None:
    """Every trial of one folder ran on one road network: a results table that pooled two
    would compare nothing. Refuses a trial whose network differs from any trial already
    under its ``trials/``, naming one."""
    mine = {k: trial.get(k) for k in ("scenario", "net_path")}
    for path in sorted(Path(trial["dir"]).parent.glob("*/trial.json")):
        old = read_json(path, "trial definition")
        theirs = {k: old.get(k) for k in ("scenario", "net_path")}
        if theirs != mine:
            raise SymcoError(
                f"{path.parent}: trained on {_network_label(theirs)}, not {_network_label(mine)}: "
                "one folder holds the trials of one network; use another --out"
            )


def is_done(trial: dict) -> bool:
    """``DONE.json`` exists and covers every randomness level the trial asks for."""
    done = Path(trial["dir"]) / "DONE.json"
    if not done.exists():
        return False
    evaluated = read_json(done, "trial record").get("evaluations", {})
    return set(trial["levels"]) <= set(evaluated)


def _same_run(trial: dict, other: dict) -> bool:
    """Would ``trial`` train and test exactly as the finished ``other`` did? The same
    TrainConfig (network, reward weights, seed, recipe, road network...) and the same
    test episodes; the experiment, the group's name and the folder may differ."""
    return (
        train_config(trial).to_dict() == train_config(other).to_dict()
        and trial["test_episodes"] == other["test_episodes"]
    )


def finished_trials(sources) -> list[tuple[dict, Path]]:
    """(definition, dir) of every finished trial under the experiment folders ``sources``;
    a folder without ``trials/`` is an error naming it."""
    finished = []
    for src in sources or ():
        root = Path(src) / "trials"
        if not root.is_dir():
            raise SymcoError(f"--reuse {src}: not an experiment directory (no trials/)")
        for path in sorted(root.glob("*/DONE.json")):
            finished.append(
                (read_json(path.parent / "trial.json", "trial definition"), path.parent)
            )
    return finished


def reuse_trials(trials: list[dict], finished: list[tuple[dict, Path]]) -> list[tuple[dict, Path]]:
    """Fill each unfinished trial with a trial of :func:`finished_trials` that is the same
    run (:func:`_same_run`) and has evaluated every level it asks for, so a run shared by
    two experiments is trained once: the sweep's λS = 0.5·(λC + λE) is the settings grid's
    SC, its λS = 0 is C, and the architectures' Conv3D is HV+SC.

    The copy's ``trial.json`` is this trial's definition plus ``reused_from``, its
    ``DONE.json`` the original record (commit, minutes) relabelled, and each
    ``episodes.csv`` row carries this trial's labels. Returns (trial, source dir) pairs."""
    reused = []
    for trial in trials:
        if is_done(trial):
            continue
        for old, src_dir in finished:
            if Path(src_dir).resolve() == Path(trial["dir"]).resolve():
                continue
            if not (
                _same_run(trial, old)
                and is_done({**old, "levels": trial["levels"], "dir": str(src_dir)})
            ):
                continue
            _copy_trial(trial, old, src_dir)
            reused.append((trial, src_dir))
            break
    return reused


def _copy_trial(trial: dict, old: dict, src_dir: Path) -> None:
    """Copy a finished trial into ``trial['dir']``, relabelled; built beside it and renamed."""
    import pandas as pd

    d = Path(trial["dir"])
    part = d.with_name(d.name + ".reuse.part")
    if part.exists():
        shutil.rmtree(part)
    # what a results folder keeps of a trial (train/'s checkpoints stay where they are)
    shutil.copytree(
        src_dir,
        part,
        ignore=shutil.ignore_patterns(
            "checkpoint.pt", "replay*", "tb", "*.part", "trial.json", "DONE.json"
        ),
    )
    origin = {"dir": str(src_dir), "experiment": old["experiment"], "name": old["name"]}
    for csv in part.glob("eval_*/episodes.csv"):
        write_csv(csv, _label(pd.read_csv(csv), trial))
    record = read_json(Path(src_dir) / "DONE.json", "trial record")
    record |= {
        "name": trial["name"],
        "group": trial["group"],
        "experiment": trial["experiment"],
        "evaluations": {lv: str(d / f"eval_{lv}" / "episodes.csv") for lv in record["evaluations"]},
        "reused_from": origin,
    }
    write_json(part / "trial.json", {**trial, "reused_from": origin})
    write_json(part / "DONE.json", record)
    if d.exists():  # an unfinished start of the same run: the finished one supersedes it
        shutil.rmtree(d)
    os.replace(part, d)


def _label(df, trial: dict):
    """The trial's identity beside each test episode's row; ``network`` stays the road
    network the episode ran on (run_episodes), the Q-network is ``q_network``."""
    for k, col in (
        ("group", "group"),
        ("experiment", "experiment"),
        ("mission", "mission"),
        ("setting", "setting"),
        ("network", "q_network"),
        ("seed", "trial_seed"),
    ):
        df[col] = trial[k]
    if "ratio" in trial:
        df["ratio"] = trial["ratio"]
    elif "ratio" in df:
        df = df.drop(columns="ratio")
    return df


def train_seconds(run_dir) -> float | None:
    """Training wall time summed over resumes (the trainer's timing.json), or None."""
    timing = Path(run_dir) / "timing.json"
    if not timing.exists():
        return None
    data = read_json(timing, "training timing")  # act_s and env_s are parts of collect_s
    return float(
        sum(data.get(k, 0.0) for k in ("collect_s", "learn_s", "validate_s", "checkpoint_s"))
    )


def run_trial(trial: dict, progress: bool = False) -> dict:
    """Train (or resume) and evaluate one trial; returns its DONE record.

    Only one SUMO simulation is alive at a time in this process.
    """
    if mp.parent_process() is not None:  # a spawned trial: SIGTERM as Ctrl-C, as in the CLI
        signal.signal(signal.SIGTERM, signal.default_int_handler)
    d = Path(trial["dir"])
    done = d / "DONE.json"
    if (d / "trial.json").exists():
        _check_same(trial, d / "trial.json")
    if is_done(trial):
        return {**read_json(done, "trial record"), "skipped": True}
    d.mkdir(parents=True, exist_ok=True)
    write_json(d / "trial.json", trial)
    threads = os.environ.get("SYMCO_TRIAL_THREADS")
    if threads:  # set by run_trials for parallel trials (cores / workers), or by the user
        import torch

        torch.set_num_threads(max(1, int(threads)))
    t0 = time.time()
    cfg = train_config(trial)
    policy_path = _train(cfg, d / "train", progress)
    if policy_path is None:
        return {"name": trial["name"], "interrupted": True}
    evals = {}
    if done.exists():  # asked for more levels than an earlier run evaluated
        evals = read_json(done, "trial record").get("evaluations", {})
        done.unlink()
    eval_s = {}
    for level in trial["levels"]:
        t = time.time()
        evals[level] = str(_evaluate(trial, cfg, policy_path, level, d, progress))
        eval_s[level] = time.time() - t  # ~0 for a level evaluated by an earlier invocation
    _deploy(cfg, policy_path, d / MODEL_FILE)
    record = {
        "name": trial["name"],
        "group": trial["group"],
        "experiment": trial["experiment"],
        "train_episodes": trial["train_episodes"],
        "test_episodes": trial["test_episodes"],
        "evaluations": evals,
        "model": MODEL_FILE,
        "wall_s": time.time() - t0,  # this invocation's (a resumed trial's is partial)
        "train_s": train_seconds(d / "train"),  # summed over every invocation
        "eval_s": eval_s,
        "commit": git_commit(),  # of the code that finished the trial
        "finished": time.strftime("%Y-%m-%dT%H:%M:%S"),
    }
    write_json(done, record)
    return {**record, "skipped": False}


def _deploy(cfg: TrainConfig, policy_path: Path, dst: Path) -> None:
    """The deployed network in half precision with its training config, as models/*.pt
    are: with DONE.json and eval_*/, all of a trial worth keeping (train/ is not)."""
    import torch

    from symco_sumo.agents.dqn import DQNAgent
    from symco_sumo.files import atomic_write

    agent = DQNAgent.load(policy_path, device="cpu")
    state = agent.deployable_state(half=True) | {"train_config": cfg.to_dict()}
    atomic_write(dst, lambda f: torch.save(state, f), binary=True)


def _train(cfg: TrainConfig, run_dir: Path, progress: bool) -> Path | None:
    from symco_sumo.training import Trainer, policy_file, run_status

    state = run_status(run_dir) if (run_dir / "checkpoint.pt").exists() else None
    if state is not None:
        if state["episode"] >= cfg.episodes:
            return policy_file(run_dir)  # training finished earlier
        result = Trainer(cfg, run_dir, resume=True, progress=progress).run()
    else:
        if run_dir.exists():  # a start that never reached a checkpoint: start over
            shutil.rmtree(run_dir)
        result = Trainer(cfg, run_dir, resume=False, progress=progress).run()
    if result["interrupted"]:
        return None
    return policy_file(run_dir)


def _evaluate(
    trial: dict, cfg: TrainConfig, policy_path: Path, level: str, d: Path, progress: bool
) -> Path:
    """``eval_<level>/episodes.csv``; built in ``eval_<level>.part/`` and renamed."""
    import pandas as pd

    from symco_sumo.config import parse_randomness
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.rollout import run_episodes
    from symco_sumo.training import greedy_policy

    final = d / f"eval_{level}"
    if (final / "episodes.csv").exists():
        return final / "episodes.csv"
    part = d / f"eval_{level}.part"
    if part.exists():
        shutil.rmtree(part)
    part.mkdir(parents=True)
    env_cfg = cfg.env.replace(randomness=parse_randomness(level))
    policy, _ = greedy_policy(policy_path)
    n = trial["test_episodes"]
    n_fcd = min(FCD_EPISODES, n) if level == "low" else 0
    frames = []
    desc = f"{trial['name']} {level}"
    # FCD for the first few episodes, then plain episodes: one env alive at a time
    for count, first, fcd in ((n_fcd, 0, True), (n - n_fcd, n_fcd, False)):
        if count <= 0:
            continue
        fcd_options = {"fcd_dir": str(part / "fcd"), "fcd_format": "xml.gz"} if fcd else {}
        env = MergeParallelEnv(env_cfg, **fcd_options)
        try:
            df = run_episodes(env, policy, count, TEST_SEED + first, progress=progress, desc=desc)
        finally:
            env.close()
        df["episode"] += first
        frames.append(df)
    df = pd.concat(frames, ignore_index=True)
    if "fcd_file" in df:  # the directory is renamed below: keep paths relative
        df["fcd_file"] = df["fcd_file"].map(
            lambda p: os.path.relpath(p, part) if isinstance(p, str) else p
        )
    df = _label(df, trial)
    df["randomness"] = level
    write_csv(part / "episodes.csv", df)
    if final.exists():
        shutil.rmtree(final)
    os.replace(part, final)
    return final / "episodes.csv"


def run_trials(
    trials: list[dict],
    *,
    workers: int = 1,
    ray: str | None = None,
    progress: bool = True,
    trial_progress: bool = False,
) -> list[dict]:
    """Run every trial that has no ``DONE.json``; finished ones are reported as skipped.
    In this process (``workers=1``, no Ray) an interrupted trial stops the grid."""
    from tqdm.auto import tqdm

    from symco_sumo.parallel import WorkerPool, interrupt_children

    results = []
    pending = []
    for t in trials:  # a changed trial definition is an error before any work starts
        if (Path(t["dir"]) / "trial.json").exists():
            _check_same(t, Path(t["dir"]) / "trial.json")
    if trials:
        _check_same_network(trials[0])
    for t in trials:
        if is_done(t):
            results.append(
                {**read_json(Path(t["dir"]) / "DONE.json", "trial record"), "skipped": True}
            )
        else:
            pending.append(t)
    if workers > 1 and not ray:
        # spawned children inherit it: share the cores instead of oversubscribing them
        os.environ.setdefault("SYMCO_TRIAL_THREADS", str(max(1, (os.cpu_count() or 1) // workers)))
    bar = tqdm(
        total=len(trials),
        initial=len(results),
        desc="trials",
        unit="trial",
        disable=not progress,
        dynamic_ncols=True,
    )
    # libsumo runs one simulation per process: every parallel trial gets a fresh process
    pool = WorkerPool(workers, ray=ray, fresh_process=True)
    try:
        jobs = [(t, trial_progress and pool.in_process) for t in pending]
        for i, res in pool.as_completed(run_trial, jobs):
            results.append(res)
            bar.set_postfix_str(pending[i]["name"])
            bar.update(1)
            if res.get("interrupted") and pool.in_process:
                break
    except KeyboardInterrupt:
        interrupt_children()  # every trial checkpoints and stops before the pool closes
        raise
    finally:
        pool.close()
        bar.close()
    return results
