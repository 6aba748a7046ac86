"""``symco train`` and ``symco evaluate`` (registered by :mod:`symco_sumo.cli`)."""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

from symco_sumo.errors import ConfigError, SymcoError


def _load_config_file(path: str) -> dict:
    p = Path(path)
    try:
        text = p.read_text()
    except FileNotFoundError:
        raise ConfigError(f"{p}: config file not found") from None
    try:
        if p.suffix == ".toml":
            import tomllib

            return tomllib.loads(text)
        return json.loads(text)
    except Exception as exc:
        raise ConfigError(
            f"{p}: not a valid {p.suffix.lstrip('.') or 'JSON'} config ({exc})"
        ) from None


def train_config_from_args(args):
    from symco_sumo.agents.trainer import TrainConfig

    if args.config:
        data = _load_config_file(args.config)
        data = data.get("config", data)  # accept a run's config.json
        try:
            cfg = TrainConfig.from_dict(data)
        except TypeError as exc:
            raise ConfigError(f"{args.config}: {exc}") from None
    else:
        cfg = TrainConfig.preset(args.preset)
    changes = {}
    for name in (
        "setting",
        "mission",
        "episodes",
        "schedule",
        "phase_episodes",
        "workers",
        "ray",
        "seed",
        "checkpoint_every",
        "validate_every",
        "validate_episodes",
        "collision_reward",
    ):
        v = getattr(args, name, None)
        if v is not None:
            changes[name] = v
    if args.net:
        changes.update(net_path=args.net, scenario=None)
    elif args.scenario:
        changes["scenario"] = args.scenario
    if args.network:
        changes["dqn"] = cfg.dqn.replace(network=args.network)
    if args.device:
        changes["dqn"] = changes.get("dqn", cfg.dqn).replace(device=args.device)
    if args.reward_scale is not None:
        changes["dqn"] = changes.get("dqn", cfg.dqn).replace(reward_scale=args.reward_scale)
    try:
        return dataclasses.replace(cfg, **changes)
    except (TypeError, ValueError) as exc:
        raise ConfigError(str(exc)) from None


def cmd_train(args) -> int:
    from symco_sumo.agents.trainer import Trainer

    cfg = train_config_from_args(args)
    out = Path(args.out)
    if args.resume and (out / "config.json").exists() and not args.config:
        from symco_sumo.agents.trainer import TrainConfig

        saved = TrainConfig.from_dict(json.loads((out / "config.json").read_text())["config"])
        cfg = dataclasses.replace(saved, episodes=args.episodes or saved.episodes)
    limit = None if args.time_limit is None else 60.0 * args.time_limit
    result = Trainer(cfg, out, resume=args.resume, progress=not args.quiet, time_limit_s=limit).run()
    state = "interrupted; resume with --resume" if result["interrupted"] else "done"
    print(f"trained {result['episodes']} episodes ({state}); checkpoint {result['checkpoint']}")
    return 0


def cmd_evaluate(args) -> int:
    from symco_sumo.cli import _prepare_out, env_options
    from symco_sumo.env import MergeParallelEnv
    from symco_sumo.rollout import run_episodes, scripted, summarize, write_csv_atomic

    if bool(args.checkpoint) == bool(args.policy):
        raise SymcoError("give exactly one of --checkpoint PATH or --policy NAME")
    opts = env_options(args)
    if args.checkpoint:
        from symco_sumo.agents.trainer import TrainConfig, greedy_policy, policy_file

        ckpt = policy_file(args.checkpoint, args.weights)
        if not ckpt.exists():
            raise SymcoError(f"{ckpt}: checkpoint not found")
        run_cfg = ckpt.parent / "config.json"
        train_cfg = (
            TrainConfig.from_dict(json.loads(run_cfg.read_text())["config"])
            if run_cfg.exists()
            else TrainConfig()
        )
        env_opts = train_cfg.env_options()
        env_opts.pop("randomness")
        opts.update(
            {k: v for k, v in env_opts.items() if k in ("observation", "observation_options")}
        )
        if args.setting is None:
            opts["reward"] = env_opts["reward"]
        try:
            policy, _ = greedy_policy(ckpt, device=args.device)
        except Exception as exc:
            raise SymcoError(
                f"{ckpt}: not a readable checkpoint ({type(exc).__name__}: {exc})"
            ) from None
        name = f"checkpoint {ckpt}"
    else:
        from symco_sumo.policies import make_policy

        opts["observation"] = "kinematics"
        policy = scripted(make_policy(args.policy, seed=args.seed))
        name = f"policy {args.policy}"
    out = Path(args.out)
    env = MergeParallelEnv(fcd_dir=args.fcd_output, **opts)
    _prepare_out(out, ["episodes.csv", "summary.csv", "summary.md"])
    try:
        df = run_episodes(
            env,
            policy,
            args.episodes,
            args.seed,
            progress=not args.quiet,
            desc="evaluate",
            fcd_format=args.fcd_format,
        )
    finally:
        env.close()
    summary = summarize(df)
    write_csv_atomic(summary, out / "summary.csv")
    (out / "summary.md").write_text(
        summary.to_markdown(index=False, floatfmt=".2f")
        if _has_tabulate()
        else summary.to_string(index=False)
    )
    write_csv_atomic(df, out / "episodes.csv")
    print(
        f"{args.episodes} episodes, {name}, mission={args.mission}, randomness={opts['randomness']:g}"
    )
    print(summary.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print(f"wrote {out / 'episodes.csv'}")
    return 0


def _has_tabulate() -> bool:
    try:
        import tabulate  # noqa: F401
    except ImportError:
        return False
    return True


def register(sub) -> None:
    from symco_sumo.agents.networks import NETWORKS
    from symco_sumo.cli import (
        add_reward_args,
        add_scenario_args,
        nonneg_int,
        positive_float,
        positive_int,
    )

    p = sub.add_parser(
        "train",
        help="train the shared DQN of the AVs (headless, resumable)",
        description="Train one Q-network deployed in every AV, with the paper's semi-sequential "
        "schedule (or simultaneous) and merge-aware replay. Writes config.json, "
        "train_log.csv, TensorBoard logs (tb/) and atomic checkpoints to --out.",
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--preset",
        choices=("cpu", "paper"),
        default="cpu",
        help="cpu: small VelocityMaps, learns on 2 cores within an hour (default); paper: REFERENCE values",
    )
    src.add_argument(
        "--config",
        default=None,
        metavar="FILE",
        help="a TrainConfig as JSON/TOML (or a run's config.json)",
    )
    p.add_argument(
        "--setting",
        type=str.upper,
        choices=("E", "C", "S", "SC"),
        default=None,
        help="reward setting (default SC)",
    )
    p.add_argument(
        "--mission", choices=("hv", "av"), default=None, help="mission vehicle (default hv)"
    )
    p.add_argument(
        "--network", choices=sorted(NETWORKS), default=None, help="Q-network (default conv3d)"
    )
    x = p.add_mutually_exclusive_group()
    x.add_argument(
        "--scenario", default=None, metavar="NAME", help="shipped scenario (default merge_paper)"
    )
    x.add_argument("--net", default=None, metavar="PATH", help="any .net.xml with an on-ramp")
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=None,
        metavar="N",
        help="training episodes (preset's default)",
    )
    p.add_argument(
        "--schedule",
        choices=("semi-sequential", "simultaneous"),
        default=None,
        help="multi-agent schedule (default semi-sequential)",
    )
    p.add_argument(
        "--phase-episodes",
        dest="phase_episodes",
        type=positive_int,
        default=None,
        metavar="K",
        help="semi-sequential: episodes per learning agent before w+ is disseminated",
    )
    p.add_argument(
        "--workers",
        type=positive_int,
        default=None,
        metavar="N",
        help="rollout processes (default 1)",
    )
    p.add_argument(
        "--ray",
        default=None,
        metavar="auto|ADDRESS|local",
        help="run rollout workers as Ray actors on a cluster (pip install 'symco-sumo[ray]')",
    )
    p.add_argument(
        "--seed", type=nonneg_int, default=None, metavar="S", help="run seed (default 0)"
    )
    p.add_argument(
        "--checkpoint-every",
        dest="checkpoint_every",
        type=positive_int,
        default=None,
        metavar="N",
        help="episodes between checkpoints",
    )
    p.add_argument(
        "--collision-reward",
        dest="collision_reward",
        type=float,
        default=None,
        metavar="R",
        help="collision weight w_collision of the egoistic reward (default -5, the authors')",
    )
    p.add_argument(
        "--reward-scale",
        dest="reward_scale",
        type=positive_float,
        default=None,
        metavar="K",
        help="multiply rewards by K in the TD target only (default 1 = the paper)",
    )
    p.add_argument(
        "--validate-every",
        dest="validate_every",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="every N episodes run the current network greedily in every AV on the validation "
        "seeds and keep the best so far as best.pt (0 = never; default: the preset's)",
    )
    p.add_argument(
        "--validate-episodes",
        dest="validate_episodes",
        type=positive_int,
        default=None,
        metavar="M",
        help="validation episodes per check (default 30; seeds 500000.., apart from training "
        "and test seeds)",
    )
    p.add_argument(
        "--device",
        choices=("auto", "cpu", "cuda"),
        default=None,
        help="torch device (default auto)",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="run directory, e.g. runs/sc_hv")
    p.add_argument(
        "--resume", action="store_true", help="continue the run in --out from its last checkpoint"
    )
    p.add_argument(
        "--time-limit",
        dest="time_limit",
        type=positive_float,
        default=None,
        metavar="MIN",
        help="stop after MIN minutes of wall time, with a checkpoint (resume with --resume)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_train)

    p = sub.add_parser(
        "evaluate",
        help="evaluate a checkpoint or a scripted policy; metrics with 95%% CIs",
        description="Greedy policy (or a scripted one) in every AV; writes episodes.csv, summary.csv "
        "and summary.md (crash %%, merge-failed %%, distance travelled, with 95%% CIs).",
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--checkpoint",
        default=None,
        metavar="PATH",
        help="policy.pt / checkpoint.pt or a run directory",
    )
    src.add_argument(
        "--policy",
        choices=("idle", "random", "cooperative"),
        default=None,
        help="a scripted policy",
    )
    add_scenario_args(p)
    add_reward_args(p)
    p.set_defaults(setting=None)
    p.add_argument("--weights", choices=("auto", "best", "latest", "disseminated"), default="auto",
                   help="with a run directory: best = best.pt (the network that scored best on "
                        "the validation seeds); latest = policy.pt (the learner's current w+); "
                        "disseminated = the last w+ given to all AVs at a phase end (what "
                        "semi-sequential training deploys); auto (default): best where the run "
                        "has it, else disseminated for semi-sequential runs, else latest")
    p.add_argument(
        "--episodes", type=positive_int, default=200, metavar="N", help="episodes (default 200)"
    )
    p.add_argument(
        "--seed",
        type=nonneg_int,
        default=10_000,
        metavar="S",
        help="first episode seed (default 10000, apart from training seeds)",
    )
    p.add_argument("--device", choices=("auto", "cpu", "cuda"), default=None, help="torch device")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument(
        "--fcd-output",
        default=None,
        metavar="DIR",
        help="write SUMO FCD logs, one file per episode",
    )
    p.add_argument(
        "--fcd-format",
        choices=("xml", "csv", "parquet"),
        default="xml",
        help="FCD format (default xml)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_evaluate)
    _ = argparse  # keep the import for type references in docs
