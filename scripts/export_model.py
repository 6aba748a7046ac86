"""Ship a trained network: ``models/NAME.pt`` (the online network in half precision, with
the training config it needs) and its card ``models/NAME.md`` (command, commit, seed,
scenario, validation history, test table at the three randomness levels).

    python scripts/export_model.py runs/sc_hv_v2_simul --name sc_hv_simultaneous_v2 \\
        --command "symco train --preset cpu --schedule simultaneous --episodes 20000 --time-limit 40 --out runs/sc_hv_v2_simul" \\
        --commit 1d4891a --episodes 200

The test table is measured here, on seeds 10000.. (apart from the training and validation
seeds), and also written to ``docs/results/models/NAME_test.csv``. A reader reruns one row
with ``symco evaluate --checkpoint models/NAME.pt --episodes 200 --randomness LEVEL --out DIR``.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import pandas as pd

from symco_sumo.agents.dqn import DQNAgent, read_checkpoint
from symco_sumo.commands.evaluate import TEST_SEED
from symco_sumo.environment import MergeParallelEnv
from symco_sumo.files import read_json, write_csv, write_text, write_torch
from symco_sumo.policies import make_policy
from symco_sumo.rollout import mean_ci, run_episodes, scripted, wilson_pct
from symco_sumo.training import TrainConfig, greedy_policy, policy_file
from symco_sumo.training.config import WEIGHTS

ROOT = Path(__file__).resolve().parents[1]


def _shown(path: str) -> str:
    """A path as the card shows it: relative to the repository when it lies inside."""
    try:
        return str(Path(path).resolve().relative_to(ROOT))
    except ValueError:
        return path


def _row(label: str, level: str, df: pd.DataFrame) -> dict:
    c, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
    f, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
    return {"policy": label, "randomness": level, "episodes": len(df), "crashed_pct": c, "crashed_ci_low": c_lo,
            "crashed_ci_high": c_hi, "merge_failed_pct": f, "merge_failed_ci_low": f_lo,
            "merge_failed_ci_high": f_hi, "distance_travelled_m": mean_ci(df["distance_travelled_m"])[0]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", help="a training run directory")
    p.add_argument("--name", required=True, help="model name: models/NAME.pt and models/NAME.md")
    p.add_argument("--weights", default="auto",
                   help="which weights of the run: auto (= best.pt), best, latest, disseminated, or a file of the "
                        "run such as policies/policy_000650.pt (a network kept by --keep-every)")
    p.add_argument("--selection", metavar="MD", default=None,
                   help="the re-selection table (scripts/reselect.py's reselect.md) that chose --weights, for the card")
    p.add_argument("--command", required=True, help="the command that trained the run (for the card)")
    p.add_argument("--commit", required=True, help="the commit the run was trained on (for the card)")
    p.add_argument("--episodes", type=int, default=200, help="test episodes per randomness level")
    p.add_argument("--levels", default="low,medium,high",
                   help="randomness levels of the test table, comma-separated (default low,medium,high)")
    p.add_argument("--networks-table", default=None, metavar="MD",
                   help="a per-network test table (scripts/cross_scenario.py's cross_scenario.md) to put in "
                        "the card, for a model trained over a pool of networks")
    p.add_argument("--models", default="models", help="output folder (default models)")
    p.add_argument("--results", default="docs/results/models", help="folder of the test CSV")
    args = p.parse_args()

    run = Path(args.run)
    kept = run / args.weights
    src = kept if args.weights not in WEIGHTS and kept.is_file() else policy_file(run, args.weights)
    manifest = read_json(run / "config.json", "run config")
    cfg = TrainConfig.from_dict(manifest["config"])
    agent = DQNAgent.load(src, device="cpu")
    members = read_checkpoint(src).get("members")  # an ensemble (scripts/make_ensemble.py)
    state = agent.deployable_state(half=True) | {
        "train_config": manifest["config"], "source": {"run": str(run), "file": src.name, "commit": args.commit}} | (
        {"members": members, "combine": agent.config.ensemble_combine} if members else {})
    model = write_torch(Path(args.models) / f"{args.name}.pt", state)

    policy, _ = greedy_policy(model, device="cpu")
    rows = []
    for level in [lv.strip() for lv in args.levels.split(",") if lv.strip()]:
        env = MergeParallelEnv(cfg.env.replace(randomness=level))
        try:
            rows.append(_row(f"learned ({args.name})", level,
                             run_episodes(env, policy, args.episodes, TEST_SEED, progress=False)))
        finally:
            env.close()
        for name in ("idle", "cooperative"):
            env = MergeParallelEnv(cfg.env.replace(randomness=level, observation="kinematics"))
            try:
                rows.append(_row(f"{name} (scripted)", level,
                                 run_episodes(env, scripted(make_policy(name)), args.episodes, TEST_SEED,
                                              progress=False)))
            finally:
                env.close()
        print(rows[-3]["policy"], level, f"crashed {rows[-3]['crashed_pct']:.1f} %",
              f"merge failed {rows[-3]['merge_failed_pct']:.1f} %", flush=True)
    table = pd.DataFrame(rows)
    write_csv(Path(args.results) / f"{args.name}_test.csv", table)

    vlog = pd.read_csv(run / "validation_log.csv") if (run / "validation_log.csv").exists() else pd.DataFrame()
    best = read_json(run / "best.json", "best record") if (run / "best.json").exists() else {}
    status = read_json(run / "trainer_state.json", "trainer state") if (run / "trainer_state.json").exists() else {}
    r = cfg.env.reward
    lines = [
        f"# Model `{args.name}`", "",
        f"- file: `models/{args.name}.pt` ({model.stat().st_size / 1e6:.1f} MB): "
        f"{f'the ensemble of {len(members)} Q-networks' if members else 'the online Q-network'} in half "
        f"precision with the training config; from `{src.name}` of the run",
        f"- command: `{args.command}`",
        (f"- commit: `{args.commit}` (the ensemble made); the lines below, to the deployed network, are its first "
         f"member's run (seed {cfg.seed})" if members else
         f"- commit: `{args.commit}`; seed {cfg.seed}; trained {status.get('episode', '?')} episodes "
         f"({status.get('status', '?')})"),
        (f"- networks: trained over {len(cfg.train_networks)} ({', '.join(f'`{n}`' for n in cfg.train_networks)}), "
         f"one drawn per episode; validated on {', '.join(f'`{n}`' for n in cfg.validate_networks) or 'the same'} "
         "(docs/generator.md); mission " if cfg.env.networks else
         f"- scenario: `{cfg.env.scenario or cfg.env.net_path}` (scenario v2, docs/scenario.md), mission ")
        + f"{cfg.env.mission.upper()}, training randomness "
        f"{' / '.join(f'{v:g}×' for v in cfg.train_randomness) + ' (cycled per episode)' if cfg.train_randomness else f'{cfg.env.randomness:g}×'}",
        f"- network {cfg.dqn.network} on {cfg.env.observation.kind} {tuple(cfg.env.observation.stack_shape)}, "
        f"schedule {cfg.schedule}, λ = ({r.lambda_e:g}, {r.lambda_c:g}, {r.lambda_s:g}), "
        f"DQN: double {cfg.dqn.double_dqn}, loss {cfg.dqn.loss}, replay {cfg.dqn.replay}, network width "
        f"{cfg.dqn.network_width:g}, {cfg.updates_per_step:g} gradient step(s) per transition",
        f"- DQN extras: n-step {cfg.dqn.n_step}, target tau {cfg.dqn.target_tau:g}, dueling {cfg.dqn.dueling}, "
        f"lr {cfg.dqn.lr:g}"
        + (f", warm start from `{_shown(cfg.init_from)}`" if cfg.init_from else ""),
        *([f"- safety shield on (`--shield`, margin {cfg.env.shield_margin_m:g} m; docs/scenario.md): in training, "
           "validation and every test below, the scripted rows too; `symco evaluate` and `render` use it by default, "
           "`--no-shield` turns it off"] if cfg.env.shield else []),
        _ensemble(members, agent.config.ensemble_combine, args.selection) if members else
        _deployed(src, best, vlog, args.selection),
        "", "## Test (seeds 10000.., never trained or selected on)", "",
        *(["On the pool of training networks (each episode's network drawn from its seed, as in training; "
           "`symco evaluate --networks` plays each network on its own instead, as in the per-network table).", ""]
          if cfg.env.networks else []),
        f"Made by `python scripts/export_model.py` (this card); one row again: `symco evaluate --checkpoint "
        f"models/{args.name}.pt --episodes {args.episodes} --randomness LEVEL --out DIR`.", "",
        "| policy | randomness | crashed % [95 % CI] | merge failed % [95 % CI] | distance m |", "|---|---|---|---|---|"]
    for row in rows:
        lines.append(f"| {row['policy']} | {row['randomness']} | {row['crashed_pct']:.1f} [{row['crashed_ci_low']:.1f}, "
                     f"{row['crashed_ci_high']:.1f}] | {row['merge_failed_pct']:.1f} [{row['merge_failed_ci_low']:.1f}, "
                     f"{row['merge_failed_ci_high']:.1f}] | {row['distance_travelled_m']:.0f} |")
    if args.selection:
        lines += ["", "## Selection", "", f"From `{args.selection}` (scripts/reselect.py).", "",
                  Path(args.selection).read_text(encoding="utf-8").strip()]
    if args.networks_table:
        lines += ["", "## Test per network", "", f"From `{args.networks_table}` (scripts/cross_scenario.py).", "",
                  Path(args.networks_table).read_text(encoding="utf-8").strip()]
    if not vlog.empty:
        levels = [c[len("crashed_"):] for c in vlog.columns if c.startswith("crashed_")]
        per_level = "".join(f" {lv}: crashed / merge failed % |" for lv in levels)
        lines += ["", "## Validation history (greedy, every AV, validation seeds 500000..)", "",
                  f"| episode | crashed % | merge failed % | distance m |{per_level}",
                  "|---|---|---|---|" + "---|" * len(levels)]
        for v in vlog.to_dict("records"):
            cells = "".join(f" {100 * v[f'crashed_{lv}']:.0f} / {100 * v[f'merge_failed_{lv}']:.0f} |"
                            for lv in levels)
            lines.append(f"| {int(v['episode'])} | {100 * v['crashed']:.0f} | {100 * v['merge_failed']:.0f} | "
                         f"{v['distance_travelled_m']:.0f} |{cells}")
    write_text(Path(args.models) / f"{args.name}.md", "\n".join(lines) + "\n")
    print(f"wrote {model} and {Path(args.models) / f'{args.name}.md'}")


def _deployed(src: Path, best: dict, vlog: pd.DataFrame, selection: str | None) -> str:
    """The card's line on which network of the run is shipped, and why."""
    kept = re.fullmatch(r"policy_(\d+)\.pt", src.name)
    if not kept:
        return (f"- deployed network: the best validation check, episode {best.get('episode', '?')} "
                f"(crashed {100 * best.get('crashed', float('nan')):.0f} %, merge failed "
                f"{100 * best.get('merge_failed', float('nan')):.0f} % on {best.get('episodes', '?')} validation episodes)")
    episode = int(kept.group(1))
    check = vlog[vlog["episode"] == episode] if not vlog.empty else vlog
    own = (f"; its own validation check: crashed {100 * check['crashed'].iloc[0]:.0f} %, merge failed "
           f"{100 * check['merge_failed'].iloc[0]:.0f} % on {int(check['episodes'].iloc[0])} episodes" if len(check) else "")
    why = (f", chosen by re-selection on more networks (`{selection}`, the Selection section below)" if selection
           else "")
    return f"- deployed network: the network of episode {episode:,} (`{src.parent.name}/{src.name}`){why}{own}"


def _ensemble(members: list[dict], combine: str, selection: str | None) -> str:
    """The card's line on an ensemble's members (``scripts/make_ensemble.py``)."""
    listed = "; ".join(f"`{_shown(m['file'])}` (trained over {len(m['train_networks'])} networks)" for m in members)
    why = f", chosen by re-selection (`{selection}`, the Selection section below)" if selection else ""
    return (f"- deployed network: an ensemble of {len(members)} networks acting on their {combine} Q-values "
            f"(symco_sumo/agents/ensemble.py){why}: {listed}")


if __name__ == "__main__":
    main()
