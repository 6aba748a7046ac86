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
    shield_note,
    shield_options,
)
from symco_sumo.errors import CheckpointError, SymcoError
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
        "and summary.md (crash %, merge-failed %, distance travelled, with 95 % CIs).",
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument("--checkpoint", default=None, metavar="PATH",
                     help="a run directory, or a weights file (best.pt, policy.pt, checkpoint.pt, models/*.pt)")
    src.add_argument("--policy", choices=POLICIES, default=None, help="a scripted policy")
    add_scenario_args(p, networks_help=(
        "evaluate on each of these networks in turn, --episodes each on the same seeds (shipped names, "
        ".net.xml or scenario.toml files, folders, gen:A-B; see `symco train --help`); writes networks.csv "
        "and networks.md, one row per network with its role for a checkpoint: train, validate or held out"),
        shield_note="default: as the checkpoint was trained (off for a scripted policy)")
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


def checkpoint_train_config(ckpt: Path):
    """The training config a checkpoint was made with: the one a shipped model carries
    (``models/*.pt``), else its run's config.json (beside it, or one folder up for a kept
    ``policies/policy_<episode>.pt``), else the default training config."""
    from symco_sumo.agents.dqn import read_checkpoint
    from symco_sumo.files import read_json
    from symco_sumo.training import TrainConfig

    embedded = read_checkpoint(ckpt).get("train_config")
    run_cfg = ckpt.parent / "config.json"
    if ckpt.parent.name == "policies" and not run_cfg.exists():
        run_cfg = ckpt.parent.parent / "config.json"
    if embedded is not None:
        return TrainConfig.from_dict(embedded)
    if run_cfg.exists():
        data = read_json(run_cfg, "run config")
        return TrainConfig.from_dict(data.get("config", {}) if isinstance(data, dict) else data)
    return TrainConfig()


def checkpoint_env(ckpt: Path) -> dict:
    """The observation, reward and shield a checkpoint was trained with, as EnvConfig
    fields: ``MergeParallelEnv(networks=..., randomness=..., **checkpoint_env(ckpt))`` plays
    the network in the env it learned in."""
    env = checkpoint_train_config(ckpt).env
    return {"observation": env.observation, "reward": env.reward, "shield": env.shield,
            "shield_margin_m": env.shield_margin_m}


def checkpoint_networks(ckpt: Path) -> dict:
    """The networks a checkpoint's run trained (``train``) and validated (``validate``) on;
    for an ensemble (``scripts/make_ensemble.py``), those of any of its members."""
    from symco_sumo.agents.dqn import read_checkpoint

    members = read_checkpoint(ckpt).get("members")
    if members:
        return {key: tuple(dict.fromkeys(n for m in members for n in m[key]))
                for key in ("train_networks", "validate_networks")}
    train = checkpoint_train_config(ckpt)
    return {"train_networks": train.train_networks, "validate_networks": train.validate_networks}


def network_role(name: str, trained: dict | None) -> str:
    """``train``, ``validate`` or ``held out``: what a checkpoint's run did with a network."""
    if trained is None:
        return ""
    from symco_sumo.errors import ScenarioError
    from symco_sumo.scenarios import same_network

    def among(names) -> bool:
        for other in names:
            try:
                if same_network(name, other):
                    return True
            except ScenarioError:  # a network of the run that is not on this machine
                continue
        return False

    if among(trained["train_networks"]):
        return "train"
    if among(trained["validate_networks"]):
        return "validate"
    return "held out"


def per_network(df, trained: dict | None):
    """One row per network: crashed and merge-failed % with 95 % intervals, and its role."""
    import pandas as pd

    from symco_sumo.rollout import wilson_pct

    rows = []
    for name, part in df.groupby("network", sort=False):
        row = {"network": name, "role": network_role(name, trained), "episodes": len(part)}
        for col in ("crashed", "merge_failed"):
            row[f"{col}_pct"], row[f"{col}_ci95_low"], row[f"{col}_ci95_high"] = wilson_pct(part[col].astype(float))
        rows.append(row)
    return pd.DataFrame(rows)


def per_network_markdown(table) -> str:
    lines = ["| network | role | episodes | crashed % [95 % CI] | merge failed % [95 % CI] |",
             "|---|---|---|---|---|"]
    for r in table.itertuples(index=False):
        lines.append(f"| {r.network} | {r.role} | {r.episodes} | {r.crashed_pct:.1f} [{r.crashed_ci95_low:.1f}, "
                     f"{r.crashed_ci95_high:.1f}] | {r.merge_failed_pct:.1f} [{r.merge_failed_ci95_low:.1f}, "
                     f"{r.merge_failed_ci95_high:.1f}] |")
    return "\n".join(lines) + "\n"


def _check_shapes(env, agent, ckpt: Path) -> None:
    """A network that observes another shape than the env gives is refused, naming the file
    (say a weights file copied away from the run whose config.json says how it observed)."""
    from symco_sumo.agents.networks import stack_shape

    env_shape = stack_shape(env.observation_space(env.possible_agents[0]).shape)
    if tuple(env_shape) != tuple(agent.obs_shape):
        env.close()
        raise CheckpointError(f"{ckpt}: its network observes {tuple(agent.obs_shape)}, the evaluation env "
                              f"gives {tuple(env_shape)}; the file carries no training config and no run "
                              "config.json is beside it (keep it in its run directory, or in its policies/)")


def run(args) -> int:
    from symco_sumo.config import randomness_name
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.files import write_csv, write_text
    from symco_sumo.rollout import run_episodes, scripted, summarize, summary_markdown

    if bool(args.checkpoint) == bool(args.policy):
        raise SymcoError("give exactly one of --checkpoint PATH or --policy NAME")
    opts = env_options(args)
    fcd_dir, fcd_format = fcd_options(args)
    trained = None
    if args.checkpoint:
        from symco_sumo.training import greedy_policy, policy_file, run_status

        ckpt = policy_file(args.checkpoint, args.weights)
        trained = checkpoint_env(ckpt) | checkpoint_networks(ckpt)
        opts["observation"] = trained["observation"]
        if args.setting is None:
            opts["reward"] = trained["reward"]
        opts |= shield_options(args, trained)
        policy, agent = greedy_policy(ckpt, device=args.device)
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
    if trained is not None:
        _check_shapes(env, agent, ckpt)
    pool = opts["networks"] or (None,)
    files = ["episodes.csv", "summary.csv", "summary.md"] + (["networks.csv", "networks.md"] if opts["networks"] else [])
    try:
        out = prepare_out(args.out, files)
        parts = [run_episodes(env, policy, args.episodes, args.seed, network=net, progress=not args.quiet,
                              desc="evaluate" if net is None else f"evaluate {Path(net).name}",
                              fcd_format=fcd_format) for net in pool]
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
        table = per_network(df, trained)
        write_csv(out / "networks.csv", table)
        write_text(out / "networks.md", per_network_markdown(table))
        print(per_network_markdown(table))
    print_summary(summary, f"{args.episodes} episodes, {name}, mission={args.mission}, "
                           f"randomness={randomness_name(opts['randomness'])}"
                           + shield_note(env.config))
    print("crashed %: episodes with any collision; merge failed %: the mission vehicle never reached a "
          "main lane, or crashed within 3 s of it; 95 % Wilson / normal intervals over episodes")
    print(f"wrote {out / 'episodes.csv'}, summary.csv and summary.md")
    return 0
