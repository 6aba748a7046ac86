"""``symco simulate``: scripted policies, headless; metrics and SUMO FCD logs."""

from __future__ import annotations

from symco_sumo.commands.common import (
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
)
from symco_sumo.policies import POLICIES


def register(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="run scripted policies headlessly; metrics and FCD logs",
        description="Run episodes with a scripted policy in every AV and write DIR/episodes.csv "
        "(one row of metrics per episode), DIR/summary.csv, DIR/config.json and "
        "optional SUMO FCD logs. Results are written only when every episode ran.",
    )
    add_scenario_args(p)
    add_reward_args(p)
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=10,
        metavar="N",
        help="number of episodes; default 10",
    )
    p.add_argument(
        "--policy",
        choices=POLICIES,
        default="idle",
        help="scripted policy of every AV; default idle",
    )
    p.add_argument(
        "--seed",
        type=nonneg_int,
        default=0,
        metavar="S",
        help="seed of the first episode (episode k uses S+k); default 0",
    )
    p.add_argument(
        "--out",
        default="runs/simulate",
        metavar="DIR",
        help="output directory; default runs/simulate",
    )
    add_fcd_args(p)
    add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from symco_sumo.config import randomness_name
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.files import write_csv, write_json
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import run_episodes, scripted, summarize

    policy = make_policy(args.policy, seed=args.seed)
    opts = env_options(args)
    fcd_dir, fcd_format = fcd_options(args)
    env = MergeParallelEnv(observation="kinematics", fcd_dir=fcd_dir, fcd_format=fcd_format, **opts)
    try:
        out = prepare_out(args.out, ["episodes.csv", "summary.csv", "config.json"])
        df = run_episodes(
            env,
            scripted(policy),
            args.episodes,
            args.seed,
            progress=not args.quiet,
            desc=f"simulate {args.policy}",
        )
    finally:
        env.close()
        remove_partial_fcd(fcd_dir)
    summary = summarize(df)
    write_csv(out / "summary.csv", summary)
    write_json(
        out / "config.json",
        {
            "command": "simulate",
            "policy": args.policy,
            "seed": args.seed,
            "episodes": args.episodes,
            "env": env.config.to_dict(),
        },
    )
    write_csv(out / "episodes.csv", df)
    print_summary(
        summary,
        f"{args.episodes} episodes on {env.network.net_path.name}, policy={args.policy}, "
        f"mission={opts['mission']}, randomness={randomness_name(opts['randomness'])}"
        + shield_note(env.config),
    )
    print(f"wrote {out / 'episodes.csv'}" + (f" and FCD in {fcd_dir}" if fcd_dir else ""))
    return 0
