"""Re-select a run's deployed network on a wider validation set than its in-run checks
(``symco select``).

A run's ``best.pt`` is the best of its in-run validation checks (a few networks, tens of
episodes). When those checks cannot tell its networks apart, :func:`replay` takes the
run's ``top`` checks by the same score, replays each kept network (``policies/``, a run
with ``--keep-every``) on more networks and episodes, and names the best by the same rule
(crash rate + merge-failed rate over all its episodes, then the longer distance).
``candidates`` adds checked episodes chosen on other grounds, e.g. where the training
episodes merged best (training data, not test data). Rule ``targets`` ranks instead by
how far each network is over the generalization targets (crashed ≤ 5 %, merge failed ≤ 10 %
on each network), averaged over the networks: failures under a network's target count for
nothing, so a candidate is not paid for being perfect on the roads it already holds while
it misses another, and the targets hold per network. Rule ``within`` counts the networks
within both targets first (the targets' pass or fail, network by network), then breaks
ties as ``targets``.

The episodes use seeds ``seed + i`` (default 600,000: apart from training seeds, the
in-run validation seeds from 500,000 and the test seeds from 10,000), the same on every
network and for every candidate. None of the networks may be one the run trained on
unless ``with_training_networks`` (on these seeds they are training data the run never
played), and a held-out test network should not be among them: choosing on it would
choose on the test set. Each network plays with the shield, observation and reward the
run trained with.

Writes OUT/reselect.csv (one row per candidate and network, rewritten after every row; a
rerun with the same OUT skips the rows it holds) and OUT/reselect.md (one row per
candidate, the winner first). ``weights`` replays these files instead of a run's checks
(an ensemble made by ``symco ensemble``, shipped models), each one candidate; several
must share the observation, reward and shield. :func:`combine` plays nothing: it ranks
the candidates of earlier OUT folders (one per run, say) together.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from symco_sumo.errors import ConfigError, SymcoError
from symco_sumo.markdown import table as markdown_table
from symco_sumo.seeds import RESELECT_SEED
from symco_sumo.training.selection import validation_score

TARGETS = {
    "crashed": 0.05,
    "merge_failed": 0.10,
}  # the generalization targets: each network at most these
RULES = ("pooled", "targets", "within")
CSV, MD = "reselect.csv", "reselect.md"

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


@dataclass(frozen=True)
class Selection:
    """What one re-selection replays: a run's kept checks (``run``) or weights files
    (``weights``), on ``networks``; the options of ``symco select``."""

    out: Path
    networks: tuple[str, ...] = ()
    run: Path | None = None
    weights: tuple[Path, ...] = ()
    episodes: int = 20
    top: int = 6
    candidates: tuple[int, ...] = ()
    with_training_networks: bool = False
    rule: str = "pooled"
    seed: int = RESELECT_SEED
    randomness: str = "low"

    def __post_init__(self):
        if (self.run is None) == (not self.weights):
            raise ConfigError("give either a run (--run DIR) or weights files (--weights FILE ...)")
        if self.rule not in RULES:
            raise ConfigError(f"--rule: expected one of {', '.join(RULES)}, got {self.rule!r}")
        for name in ("episodes", "top"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ConfigError(f"--{name}: expected a positive integer, got {value!r}")

    def replace(self, **changes) -> Selection:
        return dataclasses.replace(self, **changes)


def short(net: str) -> str:
    """A network's name for the table: ``gen_18`` for ``runs/generated/gen_18/gen_18.net.xml``,
    ``a4`` for ``roads/a4/scenario.toml`` (a scenario file is named by its folder)."""
    path = Path(net)
    return path.parent.name if path.suffix == ".toml" else path.name.removesuffix(".net.xml")


def candidates(run: Path, top: int, extra: tuple[int, ...] = ()) -> list[tuple[int, Path, dict]]:
    """The run's ``top`` validation checks by its own score whose network was kept, then
    the checks of episodes ``extra`` (each must be kept): ``(episode, weights file, check
    record)``."""
    log_path = Path(run) / "validation_log.csv"
    if not log_path.is_file():
        raise SymcoError(
            f"--run {run}: no validation_log.csv (a run trained with --validate-every)"
        )
    log = _read_csv(
        log_path, ("episode", "crashed", "merge_failed", "distance_travelled_m"), "validation log"
    )
    if log.empty:
        raise SymcoError(f"--run {run}: validation_log.csv has no checks yet")
    log["key"] = [validation_score([r]) for r in log.to_dict("records")]

    def kept(episode) -> Path:  # where --keep-every saved the network of that episode
        return Path(run) / "policies" / f"policy_{int(episode):06d}.pt"

    out: list[tuple[int, Path, dict]] = []
    for rec in sorted(log.to_dict("records"), key=lambda r: (r["key"], r["episode"])):
        if len(out) == top:
            break
        if kept(rec["episode"]).is_file():
            out.append((int(rec["episode"]), kept(rec["episode"]), rec))
    records = {int(r["episode"]): r for r in log.to_dict("records")}
    for episode in extra:
        if episode not in records or not kept(episode).is_file():
            raise SymcoError(
                f"--candidates {episode}: the run has no check of that episode with its network "
                f"kept ({kept(episode)})"
            )
        if episode not in [e for e, _, _ in out]:
            out.append((episode, kept(episode), records[episode]))
    if not out:
        raise SymcoError(
            f"--run {run}: none of its checked networks was kept under policies/ "
            "(train with --keep-every a multiple of --validate-every)"
        )
    return out


def file_episode(weights: Path) -> int:
    """The episode a kept network's file names (``policy_000650.pt``: 650); -1 for any other file."""
    kept = re.fullmatch(r"policy_(\d+)\.pt", Path(weights).name)
    if not Path(weights).is_file():
        raise SymcoError(f"--weights {weights}: no such file")
    return int(kept.group(1)) if kept else -1


def _read_csv(path: Path, columns, what: str) -> pd.DataFrame:
    """A CSV table that must hold ``columns``; anything else is a ConfigError naming it."""
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not a readable {what} ({type(exc).__name__})") from None
    if missing := [c for c in columns if c not in df]:
        raise ConfigError(f"{path}: not a {what} (no column {missing[0]!r})")
    return df


def replay(
    sel: Selection, *, progress: bool = True, log: Callable[[str], None] | None = None
) -> tuple[Path, Path]:
    """Replay the candidates of ``sel`` on its networks and rank them: writes
    ``sel.out/reselect.csv`` (after every row) and ``sel.out/reselect.md``; returns both."""
    from symco_sumo.config import parse_randomness
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.files import write_csv, write_text
    from symco_sumo.rollout import run_episodes
    from symco_sumo.scenarios import expand_networks, same_network
    from symco_sumo.training import greedy_policy
    from symco_sumo.training.checkpoints import checkpoint_env, checkpoint_networks

    if not sel.networks:
        raise SymcoError(
            "--networks: required with --run (the selection networks)"
            if sel.run is not None
            else "--networks: required (the selection networks)"
        )
    parse_randomness(sel.randomness)  # a bad level is refused before anything plays
    picks = (
        candidates(sel.run, sel.top, tuple(sel.candidates))
        if sel.run is not None
        else [
            (file_episode(w), Path(w), {"crashed": float("nan"), "merge_failed": float("nan")})
            for w in sel.weights
        ]
    )
    pool = expand_networks(sel.networks)
    trained = checkpoint_env(picks[0][1])
    for _, path, _ in picks[1:]:
        if sel.run is None and checkpoint_env(path) != trained:
            raise SymcoError(
                f"--weights {path}: trained with another observation, reward or shield than "
                f"{picks[0][1]}; replay them apart"
            )
    train_networks = [
        t
        for _, path, _ in (picks if sel.run is None else picks[:1])
        for t in checkpoint_networks(path)["train_networks"]
    ]
    for net in pool:
        clash = next((t for t in train_networks if same_network(net, t)), None)
        if clash is not None and not sel.with_training_networks:
            raise SymcoError(f"--networks: {net} is one of the run's training networks ({clash})")
    out = Path(sel.out)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{out}: --out is a file, not a directory")
    csv = out / CSV
    done = (
        _read_csv(csv, ("weights", "network", "episode", "episodes"), "reselect.csv table")
        if csv.exists()
        else pd.DataFrame(columns=["weights", "network"])
    )
    have = set(zip(done["weights"].astype(str), done["network"], strict=True))
    rows = done.to_dict("records")
    out.mkdir(parents=True, exist_ok=True)
    env = MergeParallelEnv(
        networks=pool, randomness=sel.randomness, **trained
    )  # as the networks were trained
    try:
        for episode, path, rec in picks:
            policy, _ = greedy_policy(path, device="cpu")
            for net in pool:
                if (str(path), net) in have:
                    continue
                desc = f"{path.parent.name}/{path.name} on {short(net)}"
                df = run_episodes(
                    env,
                    policy,
                    sel.episodes,
                    sel.seed,
                    randomness=sel.randomness,
                    network=net,
                    progress=progress,
                    desc=desc,
                )
                rows.append(
                    {
                        "episode": episode,
                        "weights": str(path),
                        "network": net,
                        "episodes": len(df),
                        "crashed": df["crashed"].mean(),
                        "merge_failed": df["merge_failed"].mean(),
                        "distance_travelled_m": df["distance_travelled_m"].mean(),
                        "run_check_crashed": rec["crashed"],
                        "run_check_merge_failed": rec["merge_failed"],
                    }
                )
                write_csv(csv, pd.DataFrame(rows), index=False)
                if log is not None:
                    log(
                        f"{desc}: crashed {100 * rows[-1]['crashed']:.1f} %, "
                        f"merge failed {100 * rows[-1]['merge_failed']:.1f} %"
                    )
    finally:
        env.close()
    return csv, write_text(out / MD, table(pd.DataFrame(rows), sel))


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
        metrics = {
            c: float((part[c] * n).sum() / n.sum())
            for c in ("crashed", "merge_failed", "distance_travelled_m")
        }
        excess = target_excess(part)
        pooled = validation_score([metrics])
        rows.append(
            {
                "episode": int(part["episode"].iloc[0]),
                "weights": weights,
                **metrics,
                "worst_merge_failed": float(part["merge_failed"].max()),
                "worst_network": short(part.loc[part["merge_failed"].idxmax(), "network"]),
                "within": int((excess == 0).sum()),
                "excess": float(excess.mean()),
                "run_check": (
                    "—"
                    if pd.isna(part["run_check_crashed"].iloc[0])
                    else f"{100 * part['run_check_crashed'].iloc[0]:.1f} / "
                    f"{100 * part['run_check_merge_failed'].iloc[0]:.1f}"
                ),
                "key": {
                    "pooled": pooled,
                    "targets": (round(float(excess.mean()), 12), *pooled),
                    "within": (-int((excess == 0).sum()), round(float(excess.mean()), 12), *pooled),
                }[rule],
            }
        )
    rows.sort(key=lambda r: (r["key"], r["episode"], r["weights"]))
    return rows


def markdown(df: pd.DataFrame, rule: str, header: str) -> str:
    """``header``, then one table row per candidate of ``df``, ranked by ``rule``."""
    within = f"networks within targets (of {df['network'].nunique()})"
    cells = [
        {
            "rank": str(k),
            "episode": str(r["episode"]) if r["episode"] >= 0 else "—",
            "weights": f"`{r['weights']}`",
            "crashed %": f"{100 * r['crashed']:.1f}",
            "merge failed %": f"{100 * r['merge_failed']:.1f}",
            "worst network (merge failed %)": f"{r['worst_network']} ({100 * r['worst_merge_failed']:.0f})",
            within: str(r["within"]),
            "mean excess over targets (points)": f"{100 * r['excess']:.1f}",
            "distance m": f"{r['distance_travelled_m']:.0f}",
            "run's own check (crashed / merge failed %)": r["run_check"],
        }
        for k, r in enumerate(ranked(df, rule), 1)
    ]
    return f"{header}\n\n{markdown_table(cells)}\n"


def _nets(df: pd.DataFrame) -> str:
    return ", ".join(sorted({short(n) for n in df["network"]}))


def command(sel: Selection) -> str:
    """The ``symco select`` command line that replays ``sel``."""
    source = (
        f"--run {sel.run}"
        if sel.run is not None
        else f"--weights {' '.join(map(str, sel.weights))}"
    )
    flags = "".join(
        [
            f" --top {sel.top}" if sel.run is not None else "",
            f" --candidates {' '.join(map(str, sel.candidates))}" if sel.candidates else "",
            " --with-training-networks" if sel.with_training_networks else "",
            _rule_flag(sel.rule),
            f" --randomness {sel.randomness}" if sel.randomness != "low" else "",
        ]
    )
    return (
        f"symco select {source} --networks {' '.join(sel.networks)} --episodes {sel.episodes}{flags} "
        f"--seed {sel.seed} --out {sel.out}"
    )


def table(df: pd.DataFrame, sel: Selection) -> str:
    """The table of one re-selection, its command in the header."""
    where = (
        f"on {_nets(df)}, {int(df['episodes'].iloc[0])} episodes each (seeds {sel.seed:,}..), randomness "
        f"{sel.randomness}. {RULE_TEXT[sel.rule]} Command: `{command(sel)}`."
    )
    if sel.run is None:
        header = f"Re-selection of {', '.join(f'`{w}`' for w in sel.weights)} {where}"
    else:
        picked = f"its {sel.top} best kept checks" + (
            f" and episodes {', '.join(map(str, sel.candidates))}" if sel.candidates else ""
        )
        header = f"Re-selection of `{sel.run}`: {picked} ({df['weights'].nunique()} networks) replayed {where}"
    return markdown(df, sel.rule, header)


def combine(folders: list[Path], rule: str, out: Path) -> tuple[Path, Path]:
    """Rank the candidates of several ``symco select`` folders together (say, one per run)
    by one rule; each must have replayed every network of the others, with one episode
    count. Writes ``out/reselect.csv`` (the rows of all) and ``out/reselect.md``."""
    from symco_sumo.files import write_csv, write_text

    if rule not in RULES:
        raise ConfigError(f"--rule: expected one of {', '.join(RULES)}, got {rule!r}")
    parts = []
    for folder in folders:
        if not (Path(folder) / CSV).is_file():
            raise SymcoError(
                f"--combine {folder}: no reselect.csv (a folder that symco select --out wrote)"
            )
        parts.append(
            _read_csv(
                Path(folder) / CSV,
                (
                    "weights",
                    "network",
                    "episode",
                    "episodes",
                    "crashed",
                    "merge_failed",
                    "distance_travelled_m",
                ),
                "reselect.csv table",
            )
        )
    df = pd.concat(parts, ignore_index=True).drop_duplicates(["weights", "network"])
    nets = set(df["network"])
    for weights, part in df.groupby("weights"):
        if missing := nets - set(part["network"]):
            raise SymcoError(
                f"--combine: {weights} was not replayed on {', '.join(sorted(map(short, missing)))} "
                "(rerun its symco select with those --networks and the same --out)"
            )
    if df["episodes"].nunique() > 1:
        raise SymcoError(
            f"--combine: the folders played different episode counts per network "
            f"({sorted(df['episodes'].unique())}); rerun them with one --episodes"
        )
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{out}: --out is a file, not a directory")
    sources = " ".join(map(str, folders))
    header = (
        f"Re-selection across {', '.join(f'`{f}`' for f in folders)}: {df['weights'].nunique()} "
        f"candidates (each folder's reselect.md gives the command that replayed them) on {_nets(df)}, "
        f"{int(df['episodes'].iloc[0])} episodes each. {RULE_TEXT[rule]} Command: `symco select "
        f"--combine {sources}{_rule_flag(rule)} --out {out}`."
    )
    text = markdown(df, rule, header)
    out.mkdir(parents=True, exist_ok=True)
    return write_csv(out / CSV, df, index=False), write_text(out / MD, text)
