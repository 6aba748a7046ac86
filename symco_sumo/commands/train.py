"""``symco train``: train the AVs' shared DQN (headless, resumable)."""

from __future__ import annotations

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
from symco_sumo.training.config import PRESETS, SCHEDULES

SMOKE_EPISODES = 500  # below this a run cannot have learned to merge (docs/learning.md)


def register(sub) -> None:
    p = sub.add_parser(
        "train",
        help="train the shared DQN of the AVs (headless, resumable)",
        description="Train one Q-network deployed in every AV, with the paper's semi-sequential "
        "schedule (or simultaneous) and merge-aware replay. Writes config.json, "
        "train_log.csv, TensorBoard logs (tb/) and atomic checkpoints to --out; "
        "trainer_state.json says whether the run is complete.",
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument("--preset", choices=PRESETS, default="cpu",
                     help="cpu: small VelocityMaps, learns on 2 cores within an hour (default); "
                          "paper: REFERENCE values")
    src.add_argument("--config", default=None, metavar="FILE",
                     help="a TrainConfig as JSON/TOML (or a run's config.json)")
    p.add_argument("--observation", choices=tuple(OBSERVATIONS), default=None,
                   help="what each AV observes: velocity_map (the paper's; default), occupancy_grid "
                        "or kinematics (these two train the mlp network)")
    p.add_argument("--history", type=positive_int, default=None, metavar="T",
                   help="frames stacked in each observation (VelocityMap or occupancy grid; default: the "
                        "preset's, 10 for VelocityMaps); 5 makes the Conv3D's gradient step ~3x cheaper")
    p.add_argument("--speed-channel", dest="speed_channel", action="store_true", default=None,
                   help="add a VelocityMap channel with every vehicle's own speed, the ego's included "
                        "(not in the paper, whose pixels are speeds relative to the ego); a --init-from "
                        "network without it starts with zero weight on it")
    p.add_argument("--ramp-layout-value", dest="ramp_layout_value", type=unit_float, default=None, metavar="X",
                   help="VelocityMap layout value of the ramp and acceleration lane, in (0, 1] (default 1: "
                        "every lane alike, as in the paper); below 1, one main lane beside its acceleration "
                        "lane no longer looks like two")
    p.add_argument("--setting", type=str.upper, choices=tuple(SETTINGS), default=None,
                   help="reward setting (default SC)")
    p.add_argument("--mission", choices=MISSIONS, default=None, help="mission vehicle (default hv)")
    p.add_argument("--network", choices=sorted(NETWORK_NAMES), default=None,
                   help="Q-network (default conv3d for VelocityMaps, mlp otherwise)")
    x = p.add_mutually_exclusive_group()
    x.add_argument("--scenario", default=None, metavar="NAME", help="shipped scenario (default merge_paper)")
    x.add_argument("--net", default=None, metavar="PATH", help="any .net.xml with an on-ramp")
    x.add_argument("--networks", nargs="+", default=None, metavar="NET",
                   help="train over a pool of networks, each episode on one drawn from its seed: shipped "
                        "names, .net.xml or scenario.toml files, folders (a `symco generate` folder gives "
                        "its qualified networks; any other folder every .net.xml in it and its "
                        "subfolders) or gen:A-B (the generator's seeds A..B, built once, unchecked)")
    p.add_argument("--network-weights", dest="network_weights", nargs="+", type=positive_float, default=None,
                   metavar="W", help="with --networks: one draw weight per item, in order (every network "
                                     "an item names takes its weight; 3 1 draws the first item's networks "
                                     "three times as often); default: every network alike")
    p.add_argument("--validate-networks", dest="validate_networks", nargs="+", default=None, metavar="NET",
                   help="validation checks play these networks instead (the same forms as --networks; "
                        "none of them may be a training network); default: the training networks")
    p.add_argument("--generated-dir", dest="generated_dir", default="runs/generated", metavar="DIR",
                   help="where gen:A-B networks are built and found (default runs/generated, the default "
                        "of `symco generate --out`)")
    p.add_argument("--episodes", type=positive_int, default=None, metavar="N",
                   help="training episodes (preset's default)")
    p.add_argument("--schedule", choices=SCHEDULES, default=None,
                   help="multi-agent schedule (default semi-sequential)")
    p.add_argument("--phase-episodes", dest="phase_episodes", type=positive_int, default=None, metavar="K",
                   help="semi-sequential: episodes per learning agent before w+ is disseminated")
    p.add_argument("--workers", type=positive_int, default=None, metavar="N",
                   help="rollout processes (default 1)")
    p.add_argument("--ray", default=None, metavar="auto|ADDRESS|local",
                   help="run rollout workers as Ray tasks on a cluster (pip install 'symco-sumo[ray]')")
    p.add_argument("--seed", type=nonneg_int, default=None, metavar="S", help="run seed (default 0)")
    p.add_argument("--keep-every", dest="keep_every", type=nonneg_int, default=None, metavar="N",
                   help="also keep the network of every checkpoint at a multiple of N episodes, as "
                        "OUT/policies/policy_<episode>.pt (N a multiple of --checkpoint-every; default 0: "
                        "only the latest and the best); `symco evaluate --checkpoint` takes such a file")
    p.add_argument("--checkpoint-every", dest="checkpoint_every", type=positive_int, default=None, metavar="N",
                   help="episodes between checkpoints")
    p.add_argument("--collision-reward", dest="collision_reward", type=float, default=None, metavar="R",
                   help="collision weight w_collision of the egoistic reward (default -5, the authors')")
    p.add_argument("--reward-scale", dest="reward_scale", type=positive_float, default=None, metavar="K",
                   help="multiply rewards by K in the TD target only (default 1 = the paper)")
    p.add_argument("--validate-every", dest="validate_every", type=nonneg_int, default=None, metavar="N",
                   help="every N episodes run the current network greedily in every AV on the validation "
                        "seeds and keep the best so far as best.pt (0 = never; default: the preset's)")
    p.add_argument("--validate-episodes", dest="validate_episodes", type=positive_int, default=None,
                   metavar="M", help="validation episodes per check (default 30; seeds 500000.., apart "
                                     "from training and test seeds)")
    p.add_argument("--validate-screen", dest="validate_screen", type=nonneg_int, default=None, metavar="K",
                   help="a check first plays its first K episodes and stops there when their crash rate + "
                        "merge-failed rate is above --validate-screen-rate; a stopped check never replaces a "
                        "best network that played the full check (0 = off, the default)")
    p.add_argument("--validate-screen-rate", dest="validate_screen_rate", type=nonneg_float, default=None,
                   metavar="R", help="the screen's bar, crash rate + merge-failed rate over its K episodes "
                                     "(default 0.2)")
    p.add_argument("--validate-randomness", dest="validate_randomness", type=randomness_levels, default=None,
                   metavar="LEVELS", help="randomness levels of every validation check, M episodes at each, "
                                          "e.g. low,medium,high (default: the training level)")
    p.add_argument("--train-randomness", dest="train_randomness", type=randomness_levels, default=None,
                   metavar="LEVELS", help="randomness levels the training episodes cycle through, e.g. "
                                          "low,medium,high (default: the config's one level, low)")
    p.add_argument("--demo-every", dest="demo_every", type=nonneg_int, default=None, metavar="K",
                   help="every K-th training episode is driven by the scripted cooperative formation and "
                        "stored as a demonstration (0 = never; default: the preset's)")
    p.add_argument("--demo-policy", dest="demo_policy", choices=("formation", "search", "greedy_search"),
                   default=None,
                   help="who drives a demonstration: the scripted formation; 'search': the first of the "
                        "formation, noisy formations and fixed plans that merges that very episode, found by "
                        "replaying it; 'greedy_search': the first of the network's greedy policy and its noisy "
                        "copies that merges it (default formation)")
    p.add_argument("--demo-search-tries", dest="demo_search_tries", type=positive_int, default=None, metavar="N",
                   help="with --demo-policy search: candidates played at most per demonstration (default 100)")
    p.add_argument("--explorers", type=nonneg_int, default=None, metavar="K",
                   help="simultaneous schedule: K AVs explore in each training episode (rotating), the "
                        "others act greedily; every AV's transitions are stored (default 0 = all explore)")
    p.add_argument("--safe-exploration", dest="safe_exploration", action="store_true", default=None,
                   help="an exploring AV draws its random action among the actions that are safe in its "
                        "situation (no Accelerate, Idle or lane change into a short gap); the greedy action, "
                        "validation and evaluation stay unmasked (default: uniform over all five)")
    add_shield_args(p, "in training, validation and the run's checkpoints, which symco evaluate and render "
                       "then use by default; default off")
    p.add_argument("--crash-terminal", dest="crash_terminal", choices=("all", "involved"), default=None,
                   help="which AVs a crash is terminal for in the replay: all (the paper: the episode "
                        "ends, no AV's value goes on) or involved (only the AVs in the crash; for the "
                        "others the end is a cut like the time limit, their value bootstraps). The episode "
                        "ends either way (default: all)")
    p.add_argument("--return-bound", dest="return_bound", type=nonneg_float, default=None, metavar="W",
                   help="weight of a lower-bound penalty: a Q-value below the discounted return observed "
                        "after its step (in the replay) is pulled up to it (0 = off, the paper; default: "
                        "the preset's)")
    p.add_argument("--demo-margin-weight", dest="demo_margin_weight", type=nonneg_float, default=None, metavar="W",
                   help="weight of DQfD's large-margin loss on demonstration steps: the demonstrated action's "
                        "Q-value is pushed to lead every other by --demo-margin (0 = off, the default)")
    p.add_argument("--demo-margin", dest="demo_margin", type=positive_float, default=None, metavar="Q",
                   help="the lead [Q units] the margin loss asks of a demonstrated action (default 5)")
    p.add_argument("--value-init", dest="value_init", action="store_true", default=None,
                   help="start every Q-value at the warm-up data's mean reward / (1 - gamma) (the output "
                        "bias, at the first gradient step), so that a crash's lost future counts at once")
    p.add_argument("--updates-per-step", dest="updates_per_step", type=nonneg_float, default=None,
                   metavar="U", help="gradient steps per stored transition; a fraction spreads them "
                                     "(0.25 = one per policy step with 4 AVs; default 1)")
    p.add_argument("--network-width", dest="network_width", type=positive_float, default=None,
                   metavar="W", help="scale the network's channels and hidden layer (default 1 = the "
                                     "published sizes; 0.5 costs about a third per gradient step)")
    p.add_argument("--n-step", dest="n_step", type=positive_int, default=None, metavar="N",
                   help="n-step returns: each TD target sums up to N of the agent's rewards before "
                        "bootstrapping (default 1, the paper's one-step target)")
    p.add_argument("--dueling", action="store_true", default=None,
                   help="a dueling head: the hidden layer feeds a state value and per-action advantages "
                        "(Wang et al. 2016) instead of the Q-values directly")
    p.add_argument("--action-mask", dest="action_mask", action="store_true", default=None,
                   help="act and learn among the env's open actions only (info['action_mask']): a lane "
                        "change towards no usable lane or a speed step past the last level is never "
                        "chosen and is left out of the TD target's max (default: every action open, "
                        "the paper's)")
    p.add_argument("--target-tau", dest="target_tau", type=unit_float, default=None, metavar="TAU",
                   help="Polyak target updates: after every gradient step the target network moves TAU "
                        "of the way to the online one (default 0 = a hard copy every 200 steps, the paper)")
    p.add_argument("--init-from", dest="init_from", default=None, metavar="WEIGHTS",
                   help="warm start: the network starts from these weights, a run directory (its best.pt) "
                        "or a file (best.pt, checkpoint.pt, models/*.pt) of the same network, width and "
                        "observation preset; optimizer, exploration and replay start fresh")
    p.add_argument("--loss", choices=("mse", "huber"), default=None,
                   help="TD loss: mse (the authors' code) or huber (smooth L1, delta 1; the cpu preset's). "
                        "With Q-values far above 1 most TD errors lie beyond delta, where Huber fits the "
                        "median of the targets, not their mean (docs/learning.md)")
    p.add_argument("--replay-capacity", dest="replay_capacity", type=positive_int, default=None, metavar="N",
                   help="replay size in transitions (default: the preset's, cpu 5,000, paper 10,000; the "
                        "replay stores each frame once, ~4 KB at the cpu preset)")
    p.add_argument("--lr", type=positive_float, default=None, metavar="LR",
                   help="Adam learning rate (default: the preset's, 0.0005 as the paper)")
    p.add_argument("--lr-warmup-steps", dest="lr_warmup_steps", type=nonneg_int, default=None, metavar="N",
                   help="raise the learning rate linearly to --lr over the first N gradient steps (default 0: "
                        "the full rate at once); meant for --init-from, where a fresh Adam's first steps "
                        "move every weight by about --lr")
    p.add_argument("--lr-end", dest="lr_end", type=positive_float, default=None, metavar="LR",
                   help="with --lr-decay-steps: the learning rate falls linearly from --lr to LR over that "
                        "many gradient steps, then stays at LR (default: a constant --lr)")
    p.add_argument("--lr-decay-steps", dest="lr_decay_steps", type=nonneg_int, default=None, metavar="N",
                   help="gradient steps of the decay to --lr-end (both or neither)")
    p.add_argument("--learning-starts", dest="learning_starts", type=nonneg_int, default=None, metavar="N",
                   help="transitions stored before the first gradient step (default: the preset's, cpu 200, "
                        "paper 640; at most --replay-capacity)")
    p.add_argument("--eps-start", dest="eps_start", type=unit_float, default=None, metavar="E",
                   help="exploration rate at the first transition (default: the preset's, 1.0)")
    p.add_argument("--eps-end", dest="eps_end", type=unit_float, default=None, metavar="E",
                   help="exploration rate after the decay (default: the preset's, 0.1)")
    p.add_argument("--eps-decay-steps", dest="eps_decay_steps", type=positive_int, default=None, metavar="N",
                   help="transitions over which epsilon falls linearly from --eps-start to --eps-end "
                        "(default: the preset's; cpu 3,000)")
    p.add_argument("--device", choices=DEVICES, default=None, help="torch device (default auto)")
    p.add_argument("--out", required=True, metavar="DIR", help="run directory, e.g. runs/sc_hv")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its last checkpoint")
    p.add_argument("--time-limit", dest="time_limit", type=positive_float, default=None, metavar="MIN",
                   help="stop after MIN minutes of wall time (counted once the simulations are set up), "
                        "with a checkpoint (resume with --resume)")
    add_quiet(p)
    p.set_defaults(func=run)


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
    from symco_sumo.training.config import TrainConfig, default_network

    if args.config:
        data = load_config_file(args.config)
        if not isinstance(data, dict):
            raise ConfigError(f"{args.config}: expected a JSON object")
        try:
            cfg = TrainConfig.from_dict(data.get("config", data))  # a run's config.json too
        except ConfigError as exc:
            raise ConfigError(f"{args.config}: {exc}") from None
    else:
        cfg = TrainConfig.preset(args.preset)
    changes = {name: getattr(args, name) for name in
               ("episodes", "schedule", "phase_episodes", "workers", "ray", "seed", "checkpoint_every", "keep_every",
                "validate_every", "validate_episodes", "validate_screen", "validate_screen_rate",
                "validate_randomness", "train_randomness",
                "updates_per_step", "demo_every", "demo_policy", "demo_search_tries", "explorers", "safe_exploration", "crash_terminal") if getattr(args, name, None) is not None}
    env, dqn = cfg.env, cfg.dqn
    if args.network_weights and not args.networks:
        raise ConfigError("--network-weights: expected --networks too (one weight per --networks item)")
    if args.net:
        env = env.replace(net_path=args.net, scenario=None, networks=())
    elif args.scenario:
        env = env.replace(scenario=args.scenario, net_path=None, networks=())
    elif args.networks:
        from symco_sumo.scenarios import expand_networks

        if args.network_weights:
            from symco_sumo.scenarios import expand_weighted

            pool, changes["network_weights"] = expand_weighted(args.networks, args.network_weights,
                                                               args.generated_dir)
        else:
            pool = expand_networks(args.networks, args.generated_dir)
        env = env.replace(networks=pool, scenario=None, net_path=None)
    if args.validate_networks:
        from symco_sumo.scenarios import expand_networks

        changes["validate_networks"] = expand_networks(args.validate_networks, args.generated_dir)
    if args.mission:
        env = env.replace(mission=args.mission)
    env = env.replace(**shield_options(args))
    if args.setting:
        keep = {k: v for k, v in dataclasses.asdict(env.reward).items() if not k.startswith("lambda_")}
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
            raise ConfigError(f"--history: the {env.observation.kind} observation stacks no frames "
                              f"(use velocity_map or occupancy_grid)")
        env = env.replace(observation=dataclasses.replace(env.observation, history=args.history))
    for flag, field, value in (("--speed-channel", "speed_channel", args.speed_channel),
                               ("--ramp-layout-value", "ramp_layout_value", args.ramp_layout_value)):
        if value is None:
            continue
        if env.observation.kind != "velocity_map":
            raise ConfigError(f"{flag}: the {env.observation.kind} observation has no VelocityMap channels "
                              f"(use velocity_map)")
        env = env.replace(observation=dataclasses.replace(env.observation, **{field: value}))
    if args.network:
        dqn = dqn.replace(network=args.network)
    if args.device:
        dqn = dqn.replace(device=args.device)
    if args.network_width is not None:
        dqn = dqn.replace(network_width=args.network_width)
    if args.reward_scale is not None:
        dqn = dqn.replace(reward_scale=args.reward_scale)
    learner = {k: getattr(args, k) for k in ("eps_start", "eps_end", "eps_decay_steps", "n_step", "target_tau",
                                             "dueling", "value_init", "lr", "return_bound", "loss", "replay_capacity",
                                             "demo_margin_weight", "demo_margin", "lr_warmup_steps", "learning_starts", "lr_end", "lr_decay_steps",
                                             "action_mask")
               if getattr(args, k) is not None}
    if learner:
        dqn = dqn.replace(**learner)
    if args.init_from:
        from symco_sumo.training.selection import policy_file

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
    result = Trainer(cfg, out, resume=args.resume, progress=not args.quiet, time_limit_s=limit).run()
    state = "interrupted; resume with --resume" if result["interrupted"] else "done"
    print(f"trained {result['episodes']} episodes ({state}): {cfg.dqn.network} on "
          f"{cfg.env.observation.kind}, setting λ=({cfg.env.reward.lambda_e:g}, {cfg.env.reward.lambda_c:g}, "
          f"{cfg.env.reward.lambda_s:g}), mission {cfg.env.mission}; checkpoint {result['checkpoint']}")
    # the note is about the default recipe (docs/learning.md): other recipes learn sooner or later
    if cfg.episodes < SMOKE_EPISODES and not cfg.init_from and cfg.schedule == "semi-sequential":
        print(f"note: {cfg.episodes} episodes is a smoke run — an untrained policy that crashes or fails to "
              "merge; learning to merge took ≈ 600–1,100 episodes on scenario v1 (docs/learning.md). "
              "A real run: `symco train --preset cpu --episodes 20000 --time-limit 58 --out runs/NAME` "
              "(≈ 1 h on one core)")
    return EXIT_INTERRUPTED if result["signalled"] else 0  # a time limit is a planned stop
