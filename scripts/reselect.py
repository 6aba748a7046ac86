"""Re-select a run's deployed network on a wider validation set than its in-run checks.

A run's ``best.pt`` is the best of its in-run validation checks (a few networks, tens of
episodes). When those checks cannot tell its networks apart, this script takes the run's
``--top`` checks by the same score, replays each kept network (``policies/``, a run with
``--keep-every``) on more networks and episodes, and names the best by the same rule
(crash rate + merge-failed rate over all its episodes, then the longer distance).
``--candidates`` adds checked episodes chosen on other grounds, e.g. where the training
episodes merged best (training data, not test data). ``--rule targets`` ranks instead by
how far each network is over the generalization targets (crashed ≤ 5 %, merge failed ≤ 10 %
on each network), averaged over the networks: failures under a network's target count for
nothing, so a candidate is not paid for being perfect on the roads it already holds while it
misses another, and the targets hold per network. ``--rule within`` counts the networks within both targets first
(the targets' pass or fail, network by network), then breaks ties as ``targets``:

    python scripts/reselect.py --run runs/fix_s0 \\
        --networks gen:10-12 gen:18-20 gen:22 gen:24-26 --episodes 20 --top 6 --out DIR

The episodes use seeds ``--seed + i`` (default 600,000: apart from training seeds, the
in-run validation seeds from 500,000 and the test seeds from 10,000), the same on every
network and for every candidate. None of ``--networks`` may be one the run trained on
unless ``--with-training-networks`` (on these seeds they are training data the run never
played), and a held-out test network should not be among them: choosing on it would
choose on the test set. Each network plays with the shield, observation and reward the run trained with.

Writes OUT/reselect.csv (one row per candidate and network, rewritten after every row; a
rerun with the same OUT skips the rows it holds) and OUT/reselect.md (one row per
candidate, the winner first).

``--weights FILE [FILE ...]`` replays these files instead of a run's checks (an ensemble
made by ``scripts/make_ensemble.py``, shipped models), each one candidate; with several,
they must share the observation, reward and shield.

``--combine DIR [DIR ...]`` plays nothing: it ranks the candidates of earlier OUT folders
(one per run, say) together by ``--rule``, so that the choice across runs is one command.
Each candidate must have been replayed on the same networks with the same episode count;
the folders' own reselect.md say with which seeds.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import pandas as pd

from symco_sumo.commands.evaluate import checkpoint_env, checkpoint_networks
from symco_sumo.environment import MergeParallelEnv
from symco_sumo.errors import SymcoError
from symco_sumo.files import write_csv, write_text
from symco_sumo.rollout import run_episodes
from symco_sumo.scenarios import expand_networks, same_network
from symco_sumo.training import greedy_policy
from symco_sumo.training.selection import validation_score

RESELECT_SEED = 600_000
TARGETS = {"crashed": 0.05, "merge_failed": 0.10}  # the generalization targets: each network at most these
RULES = ("pooled", "targets", "within")


def short(net: str) -> str:
    """A network's name for the table: ``gen_18`` for ``runs/generated/gen_18/gen_18.net.xml``."""
    return Path(net).name.removesuffix(".net.xml")


def candidates(run: Path, top: int, extra: tuple[int, ...] = ()) -> list[tuple[int, Path, dict]]:
    """The run's ``top`` validation checks by its own score whose network was kept, then
    the checks of episodes ``extra`` (each must be kept): ``(episode, weights file, check
    record)``."""
    log_path = run / "validation_log.csv"
    if not log_path.is_file():
        raise SymcoError(f"--run {run}: no validation_log.csv (a run trained with --validate-every)")
    log = pd.read_csv(log_path)
    if log.empty:
        raise SymcoError(f"--run {run}: validation_log.csv has no checks yet")
    log["key"] = [validation_score([r]) for r in log.to_dict("records")]

    def kept(episode) -> Path:  # where --keep-every saved the network of that episode
        return run / "policies" / f"policy_{int(episode):06d}.pt"

    out = []
    for rec in sorted(log.to_dict("records"), key=lambda r: (r["key"], r["episode"])):
        if len(out) == top:
            break
        if kept(rec["episode"]).is_file():
            out.append((int(rec["episode"]), kept(rec["episode"]), rec))
    records = {int(r["episode"]): r for r in log.to_dict("records")}
    for episode in extra:
        if episode not in records or not kept(episode).is_file():
            raise SymcoError(f"--candidates {episode}: the run has no check of that episode with its network "
                             f"kept ({kept(episode)})")
        if episode not in [e for e, _, _ in out]:
            out.append((episode, kept(episode), records[episode]))
    if not out:
        raise SymcoError(f"--run {run}: none of its checked networks was kept under policies/ "
                         "(train with --keep-every a multiple of --validate-every)")
    return out


def file_episode(weights: Path) -> int:
    """The episode a kept network's file names (``policy_000650.pt``: 650); -1 for any other file."""
    kept = re.fullmatch(r"policy_(\d+)\.pt", weights.name)
    if not weights.is_file():
        raise SymcoError(f"--weights {weights}: no such file")
    return int(kept.group(1)) if kept else -1


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument("--run", type=Path, help="a run directory with validation_log.csv and policies/")
    which.add_argument("--weights", type=Path, nargs="+", metavar="FILE",
                       help="instead of a run's checks: replay these weights files (say, an ensemble made by "
                            "scripts/make_ensemble.py, or shipped models), each one candidate")
    which.add_argument("--combine", type=Path, nargs="+", metavar="DIR",
                       help="instead of replaying: rank together the candidates of these earlier --out folders "
                            "(say, one per run) by --rule; each must hold every network of the others")
    p.add_argument("--networks", nargs="+", metavar="NET",
                   help="with --run (required): the selection networks, the forms of `symco train --networks`; "
                        "none of the run's training networks")
    p.add_argument("--episodes", type=int, default=20, help="episodes per network and candidate (default 20)")
    p.add_argument("--top", type=int, default=6, help="how many of the run's best checks to replay (default 6)")
    p.add_argument("--candidates", type=int, nargs="+", default=(), metavar="EPISODE",
                   help="replay these checked episodes too (say, the peak of the training episodes' merges)")
    p.add_argument("--with-training-networks", action="store_true",
                   help="allow the run's training networks among --networks (training data, on seeds it never "
                        "trained on): a network that forgot one of them shows it")
    p.add_argument("--rule", choices=RULES, default="pooled",
                   help="pooled: crash rate + merge-failed rate over all episodes, then the longer distance (the "
                        "in-run rule; default); targets: the mean over networks of each one's excess over crashed "
                        f"{TARGETS['crashed']:.0%} and merge failed {TARGETS['merge_failed']:.0%}, then as pooled; "
                        "within: the most networks within both targets, then as targets")
    p.add_argument("--seed", type=int, default=RESELECT_SEED, help=f"first episode seed (default {RESELECT_SEED:,})")
    p.add_argument("--randomness", default="low", help="low, medium, high or a number (default low)")
    p.add_argument("--out", required=True, type=Path, help="directory for reselect.csv and reselect.md")
    args = p.parse_args()
    try:
        combine(args) if args.combine else run(args)
    except SymcoError as e:
        sys.exit(f"error: {e}")


def run(args) -> None:
    if not args.networks:
        raise SymcoError("--networks: required with --run (the selection networks)")
    if args.episodes < 1 or args.top < 1:
        raise SymcoError(f"--episodes and --top: expected positive integers, got {args.episodes} and {args.top}")
    picks = (candidates(args.run, args.top, tuple(args.candidates)) if args.run is not None
             else [(file_episode(w), w, {"crashed": float("nan"), "merge_failed": float("nan")}) for w in args.weights])
    pool = expand_networks(args.networks)
    trained = checkpoint_env(picks[0][1])
    for _, path, _ in picks[1:]:
        if args.run is None and checkpoint_env(path) != trained:
            raise SymcoError(f"--weights {path}: trained with another observation, reward or shield than "
                             f"{picks[0][1]}; replay them apart")
    train_networks = [t for _, path, _ in (picks if args.run is None else picks[:1])
                      for t in checkpoint_networks(path)["train_networks"]]
    for net in pool:
        clash = next((t for t in train_networks if same_network(net, t)), None)
        if clash is not None and not args.with_training_networks:
            raise SymcoError(f"--networks: {net} is one of the run's training networks ({clash})")
    csv = args.out / "reselect.csv"
    done = pd.read_csv(csv) if csv.exists() else pd.DataFrame(columns=["weights", "network"])
    have = set(zip(done["weights"].astype(str), done["network"], strict=True))
    rows = done.to_dict("records")
    env = MergeParallelEnv(networks=pool, randomness=args.randomness, **trained)  # as the networks were trained
    try:
        for episode, path, rec in picks:
            policy, _ = greedy_policy(path, device="cpu")
            for net in pool:
                if (str(path), net) in have:
                    continue
                df = run_episodes(env, policy, args.episodes, args.seed, randomness=args.randomness, network=net,
                                  desc=f"{path.parent.name}/{path.name} on {short(net)}")
                rows.append({"episode": episode, "weights": str(path), "network": net, "episodes": len(df),
                             "crashed": df["crashed"].mean(), "merge_failed": df["merge_failed"].mean(),
                             "distance_travelled_m": df["distance_travelled_m"].mean(),
                             "run_check_crashed": rec["crashed"], "run_check_merge_failed": rec["merge_failed"]})
                write_csv(csv, pd.DataFrame(rows), index=False)
    finally:
        env.close()
    write_text(args.out / "reselect.md", table(pd.DataFrame(rows), args))
    print(f"wrote {csv} and {args.out / 'reselect.md'}")


RULE_TEXT = {
    "pooled": "Rule: crash rate + merge-failed rate over all episodes, then the longer distance "
              "(the in-run rule, training/selection.py).",
    "targets": "Rule (`--rule targets`): the mean over networks of each network's excess over crashed "
               f"{TARGETS['crashed']:.0%} and merge failed {TARGETS['merge_failed']:.0%} (the generalization targets), "
               "then crash rate + merge-failed rate over all episodes, then the longer distance.",
    "within": "Rule (`--rule within`): the most networks within both generalization targets (crashed "
              f"{TARGETS['crashed']:.0%}, merge failed {TARGETS['merge_failed']:.0%}), then the mean excess over "
              "them, then crash rate + merge-failed rate over all episodes, then the longer distance.",
}


def _rule_flag(rule: str) -> str:
    return "" if rule == "pooled" else f" --rule {rule}"


def target_excess(part: pd.DataFrame) -> pd.Series:
    """Per network (row), how far its crash and merge-failed rates are over :data:`TARGETS`."""
    return sum((part[c] - limit).clip(lower=0.0) for c, limit in TARGETS.items())


def ranked(df: pd.DataFrame, rule: str) -> list[dict]:
    """One record per candidate (weights file) of a reselect.csv table, by ``rule``, the
    winner first; a tie goes to the earlier episode."""
    rows = []
    for weights, part in df.groupby("weights", sort=False):
        n = part["episodes"]  # every network weighs its episodes
        metrics = {c: float((part[c] * n).sum() / n.sum()) for c in ("crashed", "merge_failed", "distance_travelled_m")}
        excess = target_excess(part)
        pooled = validation_score([metrics])
        rows.append({"episode": int(part["episode"].iloc[0]), "weights": weights, **metrics,
                     "worst_merge_failed": float(part["merge_failed"].max()),
                     "worst_network": short(part.loc[part["merge_failed"].idxmax(), "network"]),
                     "within": int((excess == 0).sum()), "excess": float(excess.mean()),
                     "run_check": ("—" if pd.isna(part["run_check_crashed"].iloc[0]) else
                                   f"{100 * part['run_check_crashed'].iloc[0]:.1f} / "
                                   f"{100 * part['run_check_merge_failed'].iloc[0]:.1f}"),
                     "key": {"pooled": pooled, "targets": (round(float(excess.mean()), 12), *pooled),
                             "within": (-int((excess == 0).sum()), round(float(excess.mean()), 12), *pooled)}[rule]})
    rows.sort(key=lambda r: (r["key"], r["episode"], r["weights"]))
    return rows


def markdown(df: pd.DataFrame, rule: str, header: str) -> str:
    """``header``, then one table row per candidate of ``df``, ranked by ``rule``."""
    lines = [header, "",
             "| rank | episode | weights | crashed % | merge failed % | worst network (merge failed %) "
             f"| networks within targets (of {df['network'].nunique()}) | mean excess over targets (points) "
             "| distance m | run's own check (crashed / merge failed %) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for k, r in enumerate(ranked(df, rule), 1):
        lines.append(f"| {k} | {r['episode'] if r['episode'] >= 0 else '—'} | `{r['weights']}` | {100 * r['crashed']:.1f} | "
                     f"{100 * r['merge_failed']:.1f} | {r['worst_network']} ({100 * r['worst_merge_failed']:.0f}) | "
                     f"{r['within']} | {100 * r['excess']:.1f} | "
                     f"{r['distance_travelled_m']:.0f} | {r['run_check']} |")
    return "\n".join(lines) + "\n"


def _nets(df: pd.DataFrame) -> str:
    return ", ".join(sorted({short(n) for n in df["network"]}))


def table(df: pd.DataFrame, args) -> str:
    """The table of one run's re-selection, its command in the header."""
    if args.run is None:
        header = (f"Re-selection of {', '.join(f'`{w}`' for w in args.weights)} on {_nets(df)}, "
                  f"{int(df['episodes'].iloc[0])} episodes each (seeds {args.seed:,}..), randomness {args.randomness}. "
                  f"{RULE_TEXT[args.rule]} Command: `python scripts/reselect.py --weights "
                  f"{' '.join(map(str, args.weights))} --networks {' '.join(args.networks)} --episodes {args.episodes}"
                  f"{' --with-training-networks' if args.with_training_networks else ''}"
                  f"{_rule_flag(args.rule)} --seed {args.seed} --out {args.out}`.")
        return markdown(df, args.rule, header)
    picked = f"its {args.top} best kept checks" + (f" and episodes {', '.join(map(str, args.candidates))}"
                                                    if args.candidates else "")
    flags = "".join([f" --candidates {' '.join(map(str, args.candidates))}" if args.candidates else "",
                     " --with-training-networks" if args.with_training_networks else "",
                     _rule_flag(args.rule)])
    header = (f"Re-selection of `{args.run}`: {picked} ({df['weights'].nunique()} networks) replayed on "
              f"{_nets(df)}, {int(df['episodes'].iloc[0])} episodes each (seeds {args.seed:,}..), randomness "
              f"{args.randomness}. {RULE_TEXT[args.rule]} Command: `python scripts/reselect.py --run {args.run} "
              f"--networks {' '.join(args.networks)} --episodes {args.episodes} --top {args.top}{flags} "
              f"--seed {args.seed} --out {args.out}`.")
    return markdown(df, args.rule, header)


def combine(args) -> None:
    """Rank the candidates of several reselect.py folders together (say, one per run) by one
    rule; each must have replayed every network of the others, with one episode count."""
    parts = []
    for folder in args.combine:
        if not (folder / "reselect.csv").is_file():
            raise SymcoError(f"--combine {folder}: no reselect.csv (a folder that reselect.py --out wrote)")
        parts.append(pd.read_csv(folder / "reselect.csv"))
    df = pd.concat(parts, ignore_index=True).drop_duplicates(["weights", "network"])
    nets = set(df["network"])
    for weights, part in df.groupby("weights"):
        if missing := nets - set(part["network"]):
            raise SymcoError(f"--combine: {weights} was not replayed on {', '.join(sorted(map(short, missing)))} "
                             "(rerun its reselect.py with those --networks and the same --out)")
    if df["episodes"].nunique() > 1:
        raise SymcoError(f"--combine: the folders played different episode counts per network "
                         f"({sorted(df['episodes'].unique())}); rerun them with one --episodes")
    sources = " ".join(map(str, args.combine))
    header = (f"Re-selection across {', '.join(f'`{f}`' for f in args.combine)}: {df['weights'].nunique()} "
              f"candidates (each folder's reselect.md gives the command that replayed them) on {_nets(df)}, "
              f"{int(df['episodes'].iloc[0])} episodes each. {RULE_TEXT[args.rule]} Command: `python "
              f"scripts/reselect.py --combine {sources}{_rule_flag(args.rule)} "
              f"--out {args.out}`.")
    write_csv(args.out / "reselect.csv", df, index=False)
    write_text(args.out / "reselect.md", markdown(df, args.rule, header))
    print(f"wrote {args.out / 'reselect.csv'} and {args.out / 'reselect.md'}")


if __name__ == "__main__":
    main()
