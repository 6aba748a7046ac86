"""``symco train``: train the AVs' shared DQN (headless, resumable)."""

from __future__ import annotations

import argparse
import dataclasses
import tomllib
from pathlib import Path

from symco_sumo.agents.config import NETWORK_NAMES
from symco_sumo.commands import EXIT_INTERRUPTED
from symco_sumo.commands.common import (
    DEVICES,
    add_quiet,
    add_shield_args,
    nonneg_float,
    nonneg_int,
    positive_float,
    positive_int,
    randomness_levels,
    shield_options,
    unit_float,
)
from symco_sumo.config import MISSIONS, SETTINGS, RewardConfig
from symco_sumo.errors import ConfigError
from symco_sumo.observe.config import OBSERVATIONS
from symco_sumo.policies import TEACHERS
from symco_sumo.presets import DEFAULT_PRESET, PRESETS
from symco_sumo.training.config import SCHEDULES

SMOKE_EPISODES = (
    300  # the default recipe first met the competence bar at episode 420 (docs/training.md)
)


def register(sub) -> None:
    p = sub.add_parser(
        "train",
        help="train the shared DQN of the AVs (headless, resumable)",
        usage="symco train [--preset NAME | --config FILE] [options] --out DIR",
        # option names up to 28 characters share the line of their help: a shorter --help
        formatter_class=lambda prog: argparse.HelpFormatter(prog, max_help_position=30),
        description="Train one Q-network deployed in every AV, with merge-aware replay. With no options "
        "it trains the best-known recipe (preset 'default': simultaneous schedule, squared loss, "
        "half-width Conv3D, Polyak targets, 5 frames; 600 episodes, about 25 min on one core); every "
        "option below changes the preset. Writes config.json, train_log.csv, validation_log.csv, "
        "TensorBoard logs (tb/) and atomic checkpoints to --out; trainer_state.json says whether the "
        "run is complete. Defaults not stated below are the preset's (docs/training.md).",
    )
    g = p.add_argument_group("recipe")
    src = g.add_mutually_exclusive_group()
    src.add_argument(
        "--preset",
        choices=PRESETS,
        default=DEFAULT_PRESET,
        help=f"a shipped recipe, symco_sumo/presets/NAME.toml: {DEFAULT_PRESET} (the "
        "best-known; default) or paper (the paper's sizes and budget)",
    )
    src.add_argument(
        "--config",
        default=None,
        metavar="FILE",
        help="your own preset (TOML, as symco_sumo/presets/*.toml; may say "
        'extends = "default") or a run\'s config.json',
    )

    g = p.add_argument_group("scenario and reward")
    x = g.add_mutually_exclusive_group()
    x.add_argument(
        "--scenario", default=None, metavar="NAME", help="shipped scenario (default merge_paper)"
    )
    x.add_argument(
        "--net",
        default=None,
        metavar="PATH",
        help="any .net.xml with an on-ramp, or a scenario.toml",
    )
    x.add_argument(
        "--networks",
        nargs="+",
        default=None,
        metavar="NET",
        help="a pool, one drawn per episode: names, files, folders or gen:A-B (generated)",
    )
    g.add_argument(
        "--network-weights",
        dest="network_weights",
        nargs="+",
        type=positive_float,
        default=None,
        metavar="W",
        help="one draw weight per --networks item (default all alike)",
    )
    g.add_argument(
        "--validate-networks",
        dest="validate_networks",
        nargs="+",
        default=None,
        metavar="NET",
        help="checks play these networks instead (the forms of --networks)",
    )
    g.add_argument(
        "--generated-dir",
        dest="generated_dir",
        default="runs/generated",
        metavar="DIR",
        help="where gen:A-B networks are built (default runs/generated)",
    )
    g.add_argument("--mission", choices=MISSIONS, default=None, help="mission vehicle (default hv)")
    g.add_argument(
        "--demand",
        choices=("platoon", "flow"),
        default=None,
        help="traffic: the paper's platoon (default) or traffic on every lane (flow; "
        'docs/scenario.md, "Demand mode")',
    )
    g.add_argument(
        "--flow",
        type=positive_float,
        default=None,
        metavar="VEH_H",
        help="flow: vehicles per hour on each main lane (default 1200)",
    )
    g.add_argument(
        "--av-share",
        dest="av_share",
        type=unit_float,
        default=None,
        metavar="P",
        help="flow: the AV share of the traffic, the agents aside (default 0.2)",
    )
    g.add_argument(
        "--setting",
        type=str.upper,
        choices=tuple(SETTINGS),
        default=None,
        help="reward setting (default SC)",
    )
    g.add_argument(
        "--collision-reward",
        dest="collision_reward",
        type=float,
        default=None,
        metavar="R",
        help="collision weight of the egoistic reward (default -5)",
    )
    g.add_argument(
        "--train-randomness",
        dest="train_randomness",
        type=randomness_levels,
        default=None,
        metavar="LEVELS",
        help="levels training episodes cycle through (default low)",
    )
    g.add_argument(
        "--train-flows",
        dest="train_flows",
        type=flow_list,
        default=None,
        metavar="F,...",
        help="demand mode: veh/h/lane the episodes cycle",
    )
    add_shield_args(g, "default off", short=True)

    g = p.add_argument_group("observation and network")
    g.add_argument(
        "--observation",
        choices=tuple(OBSERVATIONS),
        default=None,
        metavar="KIND",
        help="velocity_map (default), occupancy_grid or kinematics (mlp network)",
    )
    g.add_argument(
        "--history",
        type=positive_int,
        default=None,
        metavar="T",
        help="frames stacked in each observation (default 5)",
    )
    g.add_argument(
        "--speed-channel",
        dest="speed_channel",
        action="store_true",
        default=None,
        help="a VelocityMap channel of absolute speeds (not in the paper)",
    )
    g.add_argument(
        "--ramp-layout-value",
        dest="ramp_layout_value",
        type=unit_float,
        default=None,
        metavar="X",
        help="VelocityMap layout value of the ramp, in (0, 1] (default 1)",
    )
    g.add_argument(
        "--network",
        choices=sorted(NETWORK_NAMES),
        default=None,
        metavar="NAME",
        help=f"Q-network: {', '.join(sorted(NETWORK_NAMES))} (default conv3d; mlp off VelocityMaps)",
    )
    g.add_argument(
        "--network-width",
        dest="network_width",
        type=positive_float,
        default=None,
        metavar="W",
        help="channel scale (default 0.5; 1 = the published sizes)",
    )
    g.add_argument(
        "--dueling", action="store_true", default=None, help="a dueling head (Wang et al. 2016)"
    )
    g.add_argument(
        "--action-mask",
        dest="action_mask",
        action="store_true",
        default=None,
        help="act and learn among info['action_mask']'s open actions only",
    )

    g = p.add_argument_group("learning")
    g.add_argument(
        "--episodes",
        type=positive_int,
        default=None,
        metavar="N",
        help="training episodes (default 600)",
    )
    g.add_argument(
        "--schedule",
        choices=SCHEDULES,
        default=None,
        metavar="NAME",
        help="simultaneous (default) or semi-sequential (the paper's)",
    )
    g.add_argument(
        "--phase-episodes",
        dest="phase_episodes",
        type=positive_int,
        default=None,
        metavar="K",
        help="semi-sequential: episodes per learner (default 20)",
    )
    g.add_argument(
        "--init-from",
        dest="init_from",
        default=None,
        metavar="WEIGHTS",
        help="warm start from a run directory or weights file (same network)",
    )
    g.add_argument("--loss", choices=("mse", "huber"), default=None, help="TD loss (default mse)")
    g.add_argument(
        "--teacher",
        choices=TEACHERS,
        default=None,
        metavar="POLICY",
        help="imitate: cooperative[_tight|_view] or careful",
    )
    g.add_argument(
        "--teacher-episodes",
        dest="teacher_episodes",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="teacher drives episode e w.p. 1-e/N (def. 200)",
    )
    g.add_argument(
        "--lr",
        type=positive_float,
        default=None,
        metavar="LR",
        help="Adam learning rate (default 5e-4)",
    )
    g.add_argument(
        "--lr-warmup-steps",
        dest="lr_warmup_steps",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="linear warm-up of the learning rate (default 0)",
    )
    g.add_argument(
        "--lr-end",
        dest="lr_end",
        type=positive_float,
        default=None,
        metavar="LR",
        help="decay linearly to LR over --lr-decay-steps (default none)",
    )
    g.add_argument(
        "--lr-decay-steps",
        dest="lr_decay_steps",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="gradient steps of the decay to --lr-end",
    )
    g.add_argument(
        "--target-tau",
        dest="target_tau",
        type=unit_float,
        default=None,
        metavar="TAU",
        help="Polyak target step (default 0.005; 0: copy every 200)",
    )
    g.add_argument(
        "--n-step",
        dest="n_step",
        type=positive_int,
        default=None,
        metavar="N",
        help="n-step TD targets (default 1, the paper's)",
    )
    g.add_argument(
        "--replay-capacity",
        dest="replay_capacity",
        type=positive_int,
        default=None,
        metavar="N",
        help="replay size in transitions (default 50,000)",
    )
    g.add_argument(
        "--learning-starts",
        dest="learning_starts",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="transitions before the first update (default 200)",
    )
    g.add_argument(
        "--updates-per-step",
        dest="updates_per_step",
        type=nonneg_float,
        default=None,
        metavar="U",
        help="gradient steps per transition (default 1)",
    )
    g.add_argument(
        "--reward-scale",
        dest="reward_scale",
        type=positive_float,
        default=None,
        metavar="K",
        help="reward scale in the TD target (default 1)",
    )
    g.add_argument(
        "--eps-start",
        dest="eps_start",
        type=unit_float,
        default=None,
        metavar="E",
        help="first exploration rate (default 1.0)",
    )
    g.add_argument(
        "--eps-end",
        dest="eps_end",
        type=unit_float,
        default=None,
        metavar="E",
        help="last exploration rate (default 0.1)",
    )
    g.add_argument(
        "--eps-decay-steps",
        dest="eps_decay_steps",
        type=positive_int,
        default=None,
        metavar="N",
        help="transitions of its decay (default 3,000)",
    )

    g = p.add_argument_group("checks and checkpoints")
    g.add_argument(
        "--validate-every",
        dest="validate_every",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="a check every N episodes, its best kept as best.pt (default 10)",
    )
    g.add_argument(
        "--validate-episodes",
        dest="validate_episodes",
        type=positive_int,
        default=None,
        metavar="M",
        help="episodes per check (default 50)",
    )
    g.add_argument(
        "--validate-screen",
        dest="validate_screen",
        type=nonneg_int,
        default=None,
        metavar="K",
        help="stop a check failing its first K episodes (default 10)",
    )
    g.add_argument(
        "--validate-screen-rate",
        dest="validate_screen_rate",
        type=nonneg_float,
        default=None,
        metavar="R",
        help="the screen's crash + merge-failed bar (default 0.2)",
    )
    g.add_argument(
        "--validate-randomness",
        dest="validate_randomness",
        type=randomness_levels,
        default=None,
        metavar="LEVELS",
        help="levels every check plays (default low)",
    )
    g.add_argument(
        "--checkpoint-every",
        dest="checkpoint_every",
        type=positive_int,
        default=None,
        metavar="N",
        help="episodes between checkpoints (default 50)",
    )
    g.add_argument(
        "--keep-every",
        dest="keep_every",
        type=nonneg_int,
        default=None,
        metavar="N",
        help="keep every N-th episode's network in policies/ (default 0)",
    )

    g = p.add_argument_group("run")
    g.add_argument("--out", required=True, metavar="DIR", help="run directory, e.g. runs/sc_hv")
    g.add_argument("--resume", action="store_true", help="continue the run in --out")
    g.add_argument(
        "--time-limit",
        dest="time_limit",
        type=positive_float,
        default=None,
        metavar="MIN",
        help="stop after MIN minutes, with a checkpoint",
    )
    g.add_argument(
        "--seed", type=nonneg_int, default=None, metavar="S", help="run seed (default 0)"
    )
    g.add_argument(
        "--workers",
        type=positive_int,
        default=None,
        metavar="N",
        help="rollout processes (default 1)",
    )
    g.add_argument(
        "--ray",
        default=None,
        metavar="auto|ADDRESS|local",
        help="rollout workers on Ray (symco-sumo[ray])",
    )
    g.add_argument("--device", choices=DEVICES, default=None, help="torch device (default auto)")
    add_quiet(g)
    p.set_defaults(func=run)


def flow_list(text: str) -> tuple[float, ...]:
    """``--train-flows``: comma-separated flows in veh/h per lane, each > 0."""
    try:
        flows = tuple(float(v) for v in text.split(","))
    except ValueError:
        flows = ()
    if not flows or not all(0 < f < float("inf") for f in flows):
        raise argparse.ArgumentTypeError(
            f"expected comma-separated flows in veh/h per lane > 0, e.g. 600,1200,1800; got {text!r}"
        )
    return flows


def load_config_file(path: str) -> dict:
    """A JSON or TOML file as a dict; a missing, binary or malformed file is a ConfigError."""
    from symco_sumo.files import read_json

    p = Path(path)
    if p.suffix != ".toml":
        return read_json(p, "config file")
    try:
        return tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError(f"{p}: config file not found") from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, IsADirectoryError) as exc:
        raise ConfigError(f"{p}: not a valid TOML config ({type(exc).__name__})") from None


def config_from_args(args):
    """The TrainConfig of a ``symco train`` command line."""
    from symco_sumo.presets import resolve_changes
    from symco_sumo.training.config import TrainConfig, default_network

    if args.config:
        data = load_config_file(args.config)
        if not isinstance(data, dict):
            raise ConfigError(f"{args.config}: expected a JSON object")
        try:
            if Path(args.config).suffix == ".toml":  # a preset: changes to the base TrainConfig
                cfg = TrainConfig().with_changes(resolve_changes(data, args.config), args.config)
            else:
                cfg = TrainConfig.from_dict(data.get("config", data))  # a run's config.json too
        except ConfigError as exc:
            msg = str(exc)
            raise ConfigError(
                msg if msg.startswith(args.config) else f"{args.config}: {msg}"
            ) from None
    else:
        cfg = TrainConfig.preset(args.preset)
    changes = {
        name: getattr(args, name)
        for name in (
            "episodes",
            "schedule",
            "phase_episodes",
            "workers",
            "ray",
            "seed",
            "checkpoint_every",
            "keep_every",
            "validate_every",
            "validate_episodes",
            "validate_screen",
            "validate_screen_rate",
            "validate_randomness",
            "train_randomness",
            "updates_per_step",
            "teacher",
            "teacher_episodes",
            "train_flows",
        )
        if getattr(args, name, None) is not None
    }
    env, dqn = cfg.env, cfg.dqn
    if args.network_weights and not args.networks:
        raise ConfigError(
            "--network-weights: expected --networks too (one weight per --networks item)"
        )
    if args.net:
        env = env.replace(net_path=args.net, scenario=None, networks=())
    elif args.scenario:
        env = env.replace(scenario=args.scenario, net_path=None, networks=())
    elif args.networks:
        from symco_sumo.scenarios import expand_networks

        if args.network_weights:
            from symco_sumo.scenarios import expand_weighted

            pool, changes["network_weights"] = expand_weighted(
                args.networks, args.network_weights, args.generated_dir
            )
        else:
            pool = expand_networks(args.networks, args.generated_dir)
        env = env.replace(networks=pool, scenario=None, net_path=None)
    if args.validate_networks:
        from symco_sumo.scenarios import expand_networks

        changes["validate_networks"] = expand_networks(args.validate_networks, args.generated_dir)
    if args.mission:
        env = env.replace(mission=args.mission)
    traffic = {
        k: v
        for k, v in (
            ("demand", args.demand),
            ("flow_veh_h_lane", args.flow),
            ("av_share", args.av_share),
        )
        if v is not None
    }
    if traffic:
        env = env.replace(traffic=dataclasses.replace(env.traffic, **traffic))
    env = env.replace(**shield_options(args))
    if args.setting:
        keep = {
            k: v for k, v in dataclasses.asdict(env.reward).items() if not k.startswith("lambda_")
        }
        env = env.replace(reward=RewardConfig.preset(args.setting, **keep))
    if args.collision_reward is not None:
        env = env.replace(reward=dataclasses.replace(env.reward, w_collision=args.collision_reward))
    if args.observation and args.observation != env.observation.kind:
        from symco_sumo.config import default_observation

        env = env.replace(observation=default_observation(args.observation))
        if args.network is None:
            dqn = dqn.replace(network=default_network(args.observation))
    if args.history is not None:
        if not hasattr(env.observation, "history"):
            raise ConfigError(
                f"--history: the {env.observation.kind} observation stacks no frames "
                f"(use velocity_map or occupancy_grid)"
            )
        env = env.replace(observation=dataclasses.replace(env.observation, history=args.history))
    for flag, field, value in (
        ("--speed-channel", "speed_channel", args.speed_channel),
        ("--ramp-layout-value", "ramp_layout_value", args.ramp_layout_value),
    ):
        if value is None:
            continue
        if env.observation.kind != "velocity_map":
            raise ConfigError(
                f"{flag}: the {env.observation.kind} observation has no VelocityMap channels "
                f"(use velocity_map)"
            )
        env = env.replace(observation=dataclasses.replace(env.observation, **{field: value}))
    if args.network:
        dqn = dqn.replace(network=args.network)
    if args.device:
        dqn = dqn.replace(device=args.device)
    if args.network_width is not None:
        dqn = dqn.replace(network_width=args.network_width)
    if args.reward_scale is not None:
        dqn = dqn.replace(reward_scale=args.reward_scale)
    learner = {
        k: getattr(args, k)
        for k in (
            "eps_start",
            "eps_end",
            "eps_decay_steps",
            "n_step",
            "target_tau",
            "dueling",
            "lr",
            "loss",
            "replay_capacity",
            "lr_warmup_steps",
            "learning_starts",
            "lr_end",
            "lr_decay_steps",
            "action_mask",
        )
        if getattr(args, k) is not None
    }
    if args.teacher is not None:
        if args.loss is not None:
            raise ConfigError("--loss: a --teacher's labels are learned with their own loss")
        learner["loss"] = "imitation"
    elif args.teacher_episodes is not None and cfg.teacher is None:
        raise ConfigError("--teacher-episodes: expected --teacher too (or a recipe's teacher)")
    if learner:
        dqn = dqn.replace(**learner)
    if args.init_from is not None:
        from symco_sumo.training.selection import policy_file

        if not args.init_from.strip():
            raise ConfigError("--init-from: expected a run directory or a weights file, got ''")
        changes["init_from"] = str(policy_file(args.init_from))
    return dataclasses.replace(cfg, env=env, dqn=dqn, **changes)


def run(args) -> int:
    from symco_sumo.files import read_json
    from symco_sumo.training import TrainConfig, Trainer

    cfg = config_from_args(args)
    out = Path(args.out)
    if args.resume and (out / "config.json").exists() and not args.config:
        data = read_json(out / "config.json", "run config")
        if not isinstance(data, dict) or not isinstance(data.get("config", {}), dict):
            raise ConfigError(f"{out / 'config.json'}: not a run config (expected a JSON object)")
        try:
            saved = TrainConfig.from_dict(data.get("config", {}))
        except ConfigError as exc:
            raise ConfigError(f"{out / 'config.json'}: {exc}") from None
        dqn = saved.dqn.replace(device=args.device) if args.device else saved.dqn
        cfg = dataclasses.replace(saved, episodes=args.episodes or saved.episodes, dqn=dqn)
    limit = None if args.time_limit is None else 60.0 * args.time_limit
    result = Trainer(
        cfg, out, resume=args.resume, progress=not args.quiet, time_limit_s=limit
    ).run()
    state = "interrupted; resume with --resume" if result["interrupted"] else "done"
    print(
        f"trained {result['episodes']} episodes ({state}): {cfg.dqn.network} on "
        f"{cfg.env.observation.kind}, setting λ=({cfg.env.reward.lambda_e:g}, {cfg.env.reward.lambda_c:g}, "
        f"{cfg.env.reward.lambda_s:g}), mission {cfg.env.mission}; checkpoint {result['checkpoint']}"
    )
    if cfg.episodes < SMOKE_EPISODES and not cfg.init_from:
        print(
            f"note: {cfg.episodes} episodes is a smoke run: the policy has not learned to merge yet. "
            "A real run is the default recipe, `symco train --out runs/NAME` (600 episodes, about "
            "25 min on one core; docs/training.md)"
        )
    return EXIT_INTERRUPTED if result["signalled"] else 0  # a time limit is a planned stop
