"""``symco evaluate``: a checkpoint (greedy in every AV) or a scripted policy, with 95 % CIs."""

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
)
from symco_sumo.errors import SymcoError
from symco_sumo.policies import POLICIES
from symco_sumo.training.config import WEIGHTS

TEST_SEED = 10_000  # first test seed: apart from the training and validation seeds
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
        "and summary.md (crash %%, merge-failed %%, distance travelled, with 95%% CIs).",
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument("--checkpoint", default=None, metavar="PATH",
                     help="a run directory, or a weights file (best.pt, policy.pt, checkpoint.pt, models/*.pt)")
    src.add_argument("--policy", choices=POLICIES, default=None, help="a scripted policy")
    add_scenario_args(p)
    add_reward_args(p)
    p.set_defaults(setting=None)
    p.add_argument("--weights", choices=WEIGHTS, default="auto",
                   help="with a run directory: best = best.pt (the network that scored best on "
                        "the validation seeds); latest = policy.pt (the learner's current w+); "
                        "disseminated = the last w+ given to all AVs at a phase end (what "
                        "semi-sequential training deploys); auto (default): best where the run "
                        "has it, else disseminated for semi-sequential runs, else latest")
    p.add_argument("--episodes", type=positive_int, default=200, metavar="N", help="episodes (default 200)")
    p.add_argument("--seed", type=nonneg_int, default=TEST_SEED, metavar="S",
                   help=f"first episode seed (default {TEST_SEED}, apart from training and validation seeds)")
    p.add_argument("--device", choices=DEVICES, default=None, help="torch device")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    add_fcd_args(p)
    add_quiet(p)
    p.set_defaults(func=run)


def checkpoint_env(ckpt: Path) -> dict:
    """The observation and reward a checkpoint was trained with: the training config a
    shipped model carries (``models/*.pt``), else its run's config.json, else the default
    training config."""
    from symco_sumo.agents.dqn import read_checkpoint
    from symco_sumo.files import read_json
    from symco_sumo.training import TrainConfig

    embedded = read_checkpoint(ckpt).get("train_config")
    run_cfg = ckpt.parent / "config.json"
    if embedded is not None:
        train = TrainConfig.from_dict(embedded)
    elif run_cfg.exists():
        data = read_json(run_cfg, "run config")
        train = TrainConfig.from_dict(data.get("config", {}) if isinstance(data, dict) else data)
    else:
        train = TrainConfig()
    return {"observation": train.env.observation, "reward": train.env.reward}


def run(args) -> int:
    from symco_sumo.config import randomness_name
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.files import write_csv, write_text
    from symco_sumo.rollout import run_episodes, scripted, summarize, summary_markdown

    if bool(args.checkpoint) == bool(args.policy):
        raise SymcoError("give exactly one of --checkpoint PATH or --policy NAME")
    opts = env_options(args)
    fcd_dir, fcd_format = fcd_options(args)
    if args.checkpoint:
        from symco_sumo.training import greedy_policy, policy_file, run_status

        ckpt = policy_file(args.checkpoint, args.weights)
        trained = checkpoint_env(ckpt)
        opts["observation"] = trained["observation"]
        if args.setting is None:
            opts["reward"] = trained["reward"]
        policy, _ = greedy_policy(ckpt, device=args.device)
        name = f"checkpoint {ckpt}" + (f" ({WEIGHT_NOTES[ckpt.name]})" if ckpt.name in WEIGHT_NOTES else "")
        state = run_status(ckpt.parent) if Path(args.checkpoint).is_dir() else None
        if state is not None and state.get("status", "complete") != "complete":
            print(f"note: {ckpt.parent} is an unfinished run ({state.get('status')} at episode "
                  f"{state['episode']} of {state.get('episodes', '?')}); evaluating {ckpt.name}")
    else:
        from symco_sumo.policies import make_policy

        opts["observation"] = "kinematics"
        policy = scripted(make_policy(args.policy, seed=args.seed))
        name = f"policy {args.policy}"
    env = MergeParallelEnv(fcd_dir=fcd_dir, **opts)
    try:
        out = prepare_out(args.out, ["episodes.csv", "summary.csv", "summary.md"])
        df = run_episodes(env, policy, args.episodes, args.seed, progress=not args.quiet,
                          desc="evaluate", fcd_format=fcd_format)
    finally:
        env.close()
        remove_partial_fcd(fcd_dir)
    summary = summarize(df)
    write_csv(out / "summary.csv", summary)
    write_text(out / "summary.md", summary_markdown(summary))
    write_csv(out / "episodes.csv", df)
    print_summary(summary, f"{args.episodes} episodes, {name}, mission={args.mission}, "
                           f"randomness={randomness_name(opts['randomness'])}")
    print("crashed %: episodes with any collision; merge failed %: the mission vehicle never reached a "
          "main lane, or crashed within 3 s of it; 95 % Wilson / normal intervals over episodes")
    print(f"wrote {out / 'episodes.csv'}, summary.csv and summary.md")
    return 0
