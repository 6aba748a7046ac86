"""``symco evaluate``: a checkpoint (greedy in every AV) or a scripted policy, with 95 % CIs;
``--baselines``: the cross-network table (:func:`symco_sumo.evaluation.cross_network`)."""

from __future__ import annotations

from pathlib import Path

from symco_sumo.commands.common import (
    DEVICES,
    add_fcd_args,
    add_quiet,
    add_reward_args,
    add_scenario_args,
    env_options,
    fcd_options,
    nonneg_int,
    positive_int,
    prepare_out,
    print_summary,
    remove_partial_fcd,
    shield_note,
    shield_options,
    trained_scenario,
)
from symco_sumo.errors import ConfigError, SymcoError
from symco_sumo.policies import POLICIES
from symco_sumo.seeds import TEST_SEED
from symco_sumo.training.config import WEIGHTS

WEIGHT_NOTES = {
    "best.pt": "the network that scored best on the validation seeds",
    "policy.pt": "the learner's network when training stopped",
    "disseminated.pt": "the last network handed to all AVs at a phase end; the run has no best.pt",
}


def register(sub) -> None:
    p = sub.add_parser(
        "evaluate",
        help="evaluate a checkpoint or a scripted policy; metrics with 95%% CIs",
        description="Greedy policy (or a scripted one) in every AV; writes episodes.csv, summary.csv "
        "and summary.md (crash %, merge-failed %, distance travelled, with 95 % CIs). With --baselines: "
        "the cross-network table instead, each --checkpoint beside idle AVs and the scripted cooperative "
        "formation on each network, the same seeds (OUT/cross_scenario.csv and cross_scenario.md).",
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--checkpoint",
        action="append",
        default=None,
        metavar="PATH",
        help="a run directory, or a weights file (best.pt, policy.pt, checkpoint.pt, models/*.pt); "
        "repeat it with --baselines for several policies in one table",
    )
    src.add_argument("--policy", choices=POLICIES, default=None, help="a scripted policy")
    add_scenario_args(
        p,
        networks_help=(
            "evaluate on each of these networks in turn, --episodes each on the same seeds (shipped names, "
            ".net.xml or scenario.toml files, folders, gen:A-B; see `symco train --help`); writes networks.csv "
            "and networks.md, one row per network with its role for a checkpoint: train, validate or held out"
        ),
        shield_note="default: as the checkpoint was trained (off for a scripted policy)",
    )
    add_reward_args(p)
    p.set_defaults(setting=None)
    p.add_argument(
        "--weights",
        choices=WEIGHTS,
        default="auto",
        help="with a run directory: best = best.pt (the network that scored best on "
        "the validation seeds); latest = policy.pt (the learner's current w+); "
        "disseminated = the last w+ given to all AVs at a phase end (what "
        "semi-sequential training deploys); auto (default): best where the run "
        "has it, else disseminated for semi-sequential runs, else latest",
    )
    p.add_argument(
        "--episodes", type=positive_int, default=200, metavar="N", help="episodes (default 200)"
    )
    p.add_argument(
        "--seed",
        type=nonneg_int,
        default=TEST_SEED,
        metavar="S",
        help=f"first episode seed (default {TEST_SEED}, apart from training and validation seeds)",
    )
    p.add_argument("--device", choices=DEVICES, default=None, help="torch device")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    add_fcd_args(p)
    add_quiet(p)
    g = p.add_argument_group("cross-network table (--baselines)")
    g.add_argument(
        "--baselines",
        action="store_true",
        help="write the cross-network table: each --checkpoint (greedy, its observation and shield "
        "as trained) beside idle AVs and the scripted cooperative formation on each network of "
        "--networks (or the --scenario / --net given; default: every shipped scenario), "
        "--episodes each on the same seeds, with 95 %% CIs, each network's role for the "
        "checkpoint's run and a generated network's premise verdict; OUT/cross_scenario.csv is "
        "rewritten after every row and a rerun with the same --out skips the rows it holds",
    )
    g.add_argument(
        "--no-scripted",
        action="store_true",
        help="with --baselines: leave out the idle and cooperative rows (the checkpoints alone)",
    )
    g.add_argument(
        "--scripted-shield",
        action="store_true",
        help="with --baselines: run the idle and cooperative rows with the safety shield too "
        "(docs/scenario.md; default off); --shield / --no-shield set the checkpoints' shield",
    )
    p.set_defaults(func=run)


def run_baselines(args) -> int:
    """``--baselines``: the cross-network table."""
    import functools

    from symco_sumo.evaluation import cross_network
    from symco_sumo.scenarios import expand_networks, shipped_scenarios

    if not args.checkpoint:
        raise ConfigError(
            "--baselines: give one or more --checkpoint PATH (the policies beside the scripted rows)"
        )
    if args.fcd_output or args.fcd_format:
        raise ConfigError(
            "--baselines: --fcd-output and --fcd-format are for one policy's episodes; "
            "drop --baselines to record them"
        )
    if args.routes or args.main_route or args.ramp_edge:
        raise ConfigError(
            "--baselines: --routes, --main-route and --ramp-edge apply to one network; put them "
            "in a scenario.toml beside its .net.xml and give that file"
        )
    opts = env_options(args)
    if opts["networks"]:
        networks = opts["networks"]
    elif args.net or args.scenario:
        networks = expand_networks([args.net or args.scenario], args.generated_dir)
    else:
        networks = tuple(shipped_scenarios())
    env = {
        k: v
        for k, v in opts.items()
        if k
        not in (
            "networks",
            "scenario",
            "net_path",
            "routes_path",
            "main_route",
            "ramp_edge",
            "randomness",
            "reward",
            "shield",
            "shield_margin_m",
        )
    }
    if args.mission is None:
        del env["mission"]  # each table plays the checkpoint's own mission
    csv, md = cross_network(
        args.checkpoint,
        networks,
        Path(args.out),
        episodes=args.episodes,
        seed=args.seed,
        randomness=args.randomness,
        weights=args.weights,
        env=env,
        reward=opts.get("reward"),
        scripted_rows=not args.no_scripted,
        scripted_shield=args.scripted_shield,
        shield=args.shield,
        shield_margin_m=args.shield_margin_m,
        log=functools.partial(print, flush=True),
    )
    print(f"wrote {csv} and {md}")
    return 0


def run(args) -> int:
    from symco_sumo.config import randomness_name
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.files import write_csv, write_text
    from symco_sumo.rollout import run_episodes, scripted, summarize, summary_markdown

    if args.baselines:
        return run_baselines(args)
    if args.no_scripted or args.scripted_shield:
        raise ConfigError("--no-scripted and --scripted-shield: only with --baselines")
    if bool(args.checkpoint) == bool(args.policy):
        raise SymcoError("give exactly one of --checkpoint PATH or --policy NAME")
    if args.checkpoint and len(args.checkpoint) > 1:
        raise ConfigError(f"--checkpoint: one without --baselines, got {len(args.checkpoint)}")
    opts = env_options(args)
    fcd_dir, fcd_format = fcd_options(args)
    trained = None
    if args.checkpoint:
        from symco_sumo.training import greedy_policy, policy_file, run_status
        from symco_sumo.training.checkpoints import (
            check_shapes,
            checkpoint_env,
            checkpoint_networks,
        )

        (checkpoint,) = args.checkpoint
        ckpt = policy_file(checkpoint, args.weights)
        trained = checkpoint_env(ckpt) | checkpoint_networks(ckpt)
        opts["observation"] = trained["observation"]
        if args.setting is None:
            opts["reward"] = trained["reward"]
        opts |= shield_options(args, trained) | trained_scenario(args, trained)
        policy, agent = greedy_policy(ckpt, device=args.device)
        name = f"checkpoint {ckpt}" + (
            f" ({WEIGHT_NOTES[ckpt.name]})" if ckpt.name in WEIGHT_NOTES else ""
        )
        state = run_status(ckpt.parent) if Path(checkpoint).is_dir() else None
        if state is not None and state.get("status", "complete") != "complete":
            print(
                f"note: {ckpt.parent} is an unfinished run ({state.get('status')} at episode "
                f"{state['episode']} of {state.get('episodes', '?')}); evaluating {ckpt.name}"
            )
    else:
        from symco_sumo.policies import make_policy

        opts["observation"] = "kinematics"
        policy = scripted(make_policy(args.policy, seed=args.seed))
        name = f"policy {args.policy}"
    env = MergeParallelEnv(fcd_dir=fcd_dir, fcd_format=fcd_format, **opts)
    if trained is not None:
        check_shapes(env, agent, ckpt)
    pool = opts["networks"] or (None,)
    files = ["episodes.csv", "summary.csv", "summary.md"] + (
        ["networks.csv", "networks.md"] if opts["networks"] else []
    )
    try:
        out = prepare_out(args.out, files)
        parts = [
            run_episodes(
                env,
                policy,
                args.episodes,
                args.seed,
                network=net,
                progress=not args.quiet,
                desc="evaluate" if net is None else f"evaluate {Path(net).name}",
            )
            for net in pool
        ]
    finally:
        env.close()
        remove_partial_fcd(fcd_dir)
    import pandas as pd

    df = pd.concat(parts, ignore_index=True)
    summary = summarize(df)
    write_csv(out / "summary.csv", summary)
    write_text(out / "summary.md", summary_markdown(summary))
    write_csv(out / "episodes.csv", df)
    if opts["networks"]:
        from symco_sumo.evaluation import per_network, per_network_markdown

        table = per_network(df, trained)
        write_csv(out / "networks.csv", table)
        write_text(out / "networks.md", per_network_markdown(table))
        print(per_network_markdown(table))
    print_summary(
        summary,
        f"{args.episodes} episodes, {name}, mission={opts['mission']}"
        + (" (as trained)" if trained is not None and args.mission is None else "")
        + ", "
        f"randomness={randomness_name(opts['randomness'])}" + shield_note(env.config),
    )
    print(
        "crashed %: episodes with any collision; merge failed %: the mission vehicle never reached a "
        "main lane, or crashed within 3 s of it; 95 % Wilson / normal intervals over episodes"
    )
    print(f"wrote {out / 'episodes.csv'}, summary.csv and summary.md")
    return 0
