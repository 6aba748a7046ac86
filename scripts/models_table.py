"""The README's "Does it learn?" table, remade from the shipped weights under ``models/``.

    python scripts/models_table.py                # every models/*.pt, 200 episodes per level
    python scripts/models_table.py --model models/sc_hv_simultaneous_v2.pt --episodes 50 --levels low

Each model drives every AV greedily on the test seeds 10000.. (apart from the training and
validation seeds) at the randomness levels low, medium and high, beside the scripted
baselines ``idle`` and ``cooperative`` on the same seeds and levels. A model is evaluated
in the environment it was trained in (the training config it carries; its observation and
reward as ``symco evaluate`` reads them). Writes ``OUT/models_table.csv`` and
``OUT/models_table.md`` (default OUT: ``docs/results/models``), one row per policy and
randomness level: crashed % and merge failed % with 95 % Wilson intervals, mean distance
travelled.

Time: roughly 1 min per model per level at 200 episodes on one core, about as much again
for the two baselines (so ~5-10 min for one model at all three levels); scale linearly
with ``--episodes``. One row again: ``symco evaluate --checkpoint models/NAME.pt
--episodes 200 --randomness LEVEL --out DIR``.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LEVELS = ("low", "medium", "high")
BASELINES = (("idle", "idle (scripted)"), ("cooperative", "cooperative formation (scripted)"))
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


class BadInput(Exception):
    """A one-line error for the user (exit status 2)."""


def _levels(text: str) -> list[str]:
    out = [v.strip().lower() for v in text.split(",") if v.strip()]
    bad = [v for v in out if v not in LEVELS]
    if bad or not out:
        raise argparse.ArgumentTypeError(f"expected some of {', '.join(LEVELS)} (comma-separated), got {text!r}")
    return out


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return n


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python scripts/models_table.py",
        description="Evaluate every shipped model (greedy in every AV) and the scripted baselines at "
                    "each randomness level on the test seeds; write the README's 'Does it learn?' "
                    "table as CSV and Markdown, with 95 % Wilson intervals.",
        epilog="Takes roughly 1 min per model per level at 200 episodes on one core (plus about as "
               "much for the baselines). Bad input (a missing or unreadable model) prints one line "
               "and exits with status 2, writing nothing.")
    p.add_argument("--model", action="append", default=None, metavar="PATH",
                   help="a model file (models/NAME.pt, or a run's best.pt / policy.pt); repeatable. "
                        "Default: every models/*.pt of the repository")
    p.add_argument("--levels", type=_levels, default=list(LEVELS), metavar="LIST",
                   help="comma-separated randomness levels to test, of low, medium, high "
                        "(default: low,medium,high)")
    p.add_argument("--episodes", type=_positive_int, default=200, metavar="N",
                   help="test episodes per policy and level, seeds 10000..10000+N-1 (default 200)")
    p.add_argument("--no-baselines", action="store_true",
                   help="skip the scripted baselines idle and cooperative formation")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder of models_table.csv and models_table.md "
                        "(default: docs/results/models of the repository)")
    return p


def _row(label: str, level: str, df) -> dict:
    """One table row (as scripts/export_model.py writes its test table)."""
    from symco_sumo.rollout import mean_ci, wilson_pct

    c, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
    f, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
    return {"policy": label, "randomness": level, "episodes": len(df), "crashed_pct": c, "crashed_ci_low": c_lo,
            "crashed_ci_high": c_hi, "merge_failed_pct": f, "merge_failed_ci_low": f_lo,
            "merge_failed_ci_high": f_hi, "distance_travelled_m": mean_ci(df["distance_travelled_m"])[0]}


def _load(path: Path):
    """(greedy policy, env config it was trained in) of one model; BadInput names the file."""
    from symco_sumo.agents.dqn import read_checkpoint
    from symco_sumo.commands.evaluate import checkpoint_env
    from symco_sumo.config import EnvConfig
    from symco_sumo.errors import SymcoError
    from symco_sumo.training import TrainConfig, greedy_policy

    if not path.is_file():
        raise BadInput(f"{path}: no such model file" if not path.exists() else f"{path}: not a model file")
    try:
        policy, _ = greedy_policy(path, device="cpu")
        embedded = read_checkpoint(path).get("train_config")
        env = TrainConfig.from_dict(embedded).env if embedded is not None else EnvConfig()
        env = env.replace(**checkpoint_env(path), gui=False, fcd_dir=None)
    except SymcoError as exc:
        msg = str(exc)
        raise BadInput(msg if str(path) in msg else f"{path}: {msg}") from None
    return policy, env


def _evaluate(env_config, policy, label: str, level: str, episodes: int) -> dict:
    from symco_sumo.commands.evaluate import TEST_SEED
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.rollout import run_episodes

    env = MergeParallelEnv(env_config.replace(randomness=level))
    try:
        df = run_episodes(env, policy, episodes, TEST_SEED, progress=True, desc=f"{label} / {level}")
    finally:
        env.close()
    row = _row(label, level, df)
    print(f"{label} / {level}: crashed {row['crashed_pct']:.1f} %, merge failed {row['merge_failed_pct']:.1f} %, "
          f"distance {row['distance_travelled_m']:.0f} m", flush=True)
    return row


def _markdown(rows: list[dict], command: str, commit: str, episodes: int) -> str:
    from symco_sumo.commands.evaluate import TEST_SEED

    lines = [f"Made by `{command}` at commit `{commit}`.", "",
             f"Greedy network in every AV, {episodes} test episodes per row (seeds {TEST_SEED}–"
             f"{TEST_SEED + episodes - 1}, never trained or selected on); 95 % Wilson intervals.", "",
             "| policy | randomness | episodes | crashed % [95 % CI] | merge failed % [95 % CI] | distance m |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['policy']} | {r['randomness']} | {r['episodes']} | {r['crashed_pct']:.1f} "
                     f"[{r['crashed_ci_low']:.1f}, {r['crashed_ci_high']:.1f}] | {r['merge_failed_pct']:.1f} "
                     f"[{r['merge_failed_ci_low']:.1f}, {r['merge_failed_ci_high']:.1f}] | "
                     f"{r['distance_travelled_m']:.0f} |")
    return "\n".join(lines) + "\n"


def run(args, argv: list[str]) -> int:
    if args.model:
        paths = [Path(m) for m in args.model]
    else:
        paths = sorted((ROOT / "models").glob("*.pt"))
        if not paths:
            raise BadInput(f"{ROOT / 'models'}: no *.pt models; give --model PATH")
    out = Path(args.out) if args.out is not None else ROOT / "docs" / "results" / "models"
    if out.exists() and not out.is_dir():
        raise BadInput(f"{out}: not a directory (--out)")
    models = [(p.stem, *_load(p)) for p in paths]  # every model checked before any episode runs

    from symco_sumo.commands.evaluate import TEST_SEED
    from symco_sumo.files import git_commit

    commit = git_commit(ROOT)  # the code the episodes run on: read before a long run, not after
    from symco_sumo.config import RewardConfig
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import scripted

    # the baselines run in each distinct environment the models were trained in (reward and
    # observation do not change a scripted policy's metrics)
    scripted_envs: list[tuple[str, object]] = []
    if not args.no_baselines:
        for stem, _, env in models:
            base = env.replace(observation="kinematics", reward=RewardConfig())
            if all(base != b for _, b in scripted_envs):
                scripted_envs.append((stem, base))

    rows = []
    for level in args.levels:
        for stem, policy, env in models:
            rows.append(_evaluate(env, policy, stem, level, args.episodes))
        for stem, base in scripted_envs:
            for name, label in BASELINES:
                if len(scripted_envs) > 1:
                    label = f"{label[:-1]}, environment of {stem})"
                rows.append(_evaluate(base, scripted(make_policy(name, seed=TEST_SEED)), label, level,
                                      args.episodes))

    import pandas as pd

    from symco_sumo.files import write_csv, write_text

    command = shlex.join(["python", "scripts/models_table.py", *argv])
    csv = write_csv(out / "models_table.csv", pd.DataFrame(rows))
    md = write_text(out / "models_table.md", _markdown(rows, command, commit, args.episodes))
    print(f"wrote {csv} and {md}")
    return 0


def main(argv: list[str] | None = None) -> int:
    from symco_sumo.errors import SymcoError

    argv = sys.argv[1:] if argv is None else argv
    args = parser().parse_args(argv)
    try:
        return run(args, argv)
    except (BadInput, SymcoError) as exc:
        print(f"models_table: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("models_table: interrupted; nothing written", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"models_table: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
