"""Model cards: the one writer of a shipped model's card and of the shipped models' table.

- :func:`card_text`: a card's layout (``# title``, its facts, ``## sections``); the cards
  of ``symco export`` and the folder cards of ``symco plot --models``
  (:mod:`symco_sumo.experiments.models`) are written through it;
- :func:`card_rows` and :func:`~symco_sumo.evaluation.outcome_table`: a model's test table,
  greedy in every AV on the test seeds 10000.. at each randomness level, beside the
  scripted idle and cooperative rows;
- :func:`export_model` (``symco export RUN``): ``models/NAME.pt`` (the online network in
  half precision with the training config it needs) and its card ``models/NAME.md``;
- :func:`models_table` (``symco export --table``): every shipped model's test table in
  one file (``docs/results/models/models_table.md``).

Every result is measured before any file is written: an interrupted or failed export
leaves no model without its card.
"""

from __future__ import annotations

import re
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from symco_sumo.errors import CheckpointError, ConfigError
from symco_sumo.evaluation import outcome_row, outcome_table
from symco_sumo.seeds import TEST_SEED

LEVELS = ("low", "medium", "high")
#: the shipped models' table's scripted rows: (policy, label)
BASELINES = (("idle", "idle (scripted)"), ("cooperative", "cooperative formation (scripted)"))
Log = Callable[[str], None] | None


def shown(path: str) -> str:
    """A path as a card shows it: relative to the repository checkout when it lies inside
    (a card must not carry this machine's checkout), else as given."""
    from symco_sumo.resources import CHECKOUT_DIR

    try:
        return str(Path(path).resolve().relative_to(CHECKOUT_DIR.resolve()))
    except ValueError:
        return path


def card_text(
    title: str, facts: Sequence[str], sections: Sequence[tuple[str, Sequence[str]]] = ()
) -> str:
    """A card: ``# title``, a blank line, the ``facts`` lines (bullets, a paragraph, a
    table), then each ``(heading, lines)`` section as ``## heading``."""
    lines = [f"# {title}", "", *facts]
    for heading, body in sections:
        lines += ["", f"## {heading}", "", *body]
    return "\n".join(lines).rstrip("\n") + "\n"


def _read_text(path: Path, option: str) -> str:
    try:
        return Path(path).read_text(encoding="utf-8").strip()
    except FileNotFoundError:
        raise ConfigError(f"{path}: {option} file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not a readable {option} file ({type(exc).__name__})") from None


def play(
    env_config,
    policy,
    label: str,
    level: str,
    episodes: int,
    *,
    progress: bool = False,
    seed: int = TEST_SEED,
) -> dict[str, Any]:
    """One test row: ``policy`` in every AV for ``episodes`` episodes of ``env_config`` at
    randomness ``level``, seeds ``seed``.. (:func:`~symco_sumo.evaluation.outcome_row`)."""
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.rollout import run_episodes

    env = MergeParallelEnv(env_config.replace(randomness=level))
    try:
        df = run_episodes(env, policy, episodes, seed, progress=progress, desc=f"{label} / {level}")
    finally:
        env.close()
    return outcome_row(label, level, df)


def card_rows(
    env_config, policy, label: str, levels: Sequence[str], episodes: int, log: Log = None
) -> list[dict[str, Any]]:
    """A card's test table: at each level, the learned row (``policy`` in ``env_config``,
    as trained) and the scripted idle and cooperative rows (kinematics observation, the
    same shield)."""
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import scripted

    rows = []
    for level in levels:
        rows.append(play(env_config, policy, f"learned ({label})", level, episodes))
        for name in ("idle", "cooperative"):
            rows.append(
                play(
                    env_config.replace(observation="kinematics"),
                    scripted(make_policy(name)),
                    f"{name} (scripted)",
                    level,
                    episodes,
                )
            )
        if log is not None:
            log(
                f"{rows[-3]['policy']} {level} crashed {rows[-3]['crashed_pct']:.1f} % "
                f"merge failed {rows[-3]['merge_failed_pct']:.1f} %"
            )
    return rows


def _folder(path: Path, option: str) -> Path:
    """The output folder ``path`` of ``option`` (made when the first file is written); a
    file there, or above it, is a ConfigError naming it."""
    path = Path(path)
    for p in (path, *path.parents):
        if p.exists():
            if not p.is_dir():
                raise ConfigError(
                    f"{path}: {option} is a file, or lies under one ({p})"
                    if p != path
                    else f"{path}: {option} is a file, not a directory"
                )
            break
    return path


# ---------------------------------------------------------------------- symco export RUN
def source_file(run: Path, weights: str = "auto") -> Path:
    """The weights file of ``run`` to export: ``auto``, ``best``, ``latest``,
    ``disseminated`` (:func:`~symco_sumo.training.policy_file`) or a file of the run such
    as ``policies/policy_000650.pt``."""
    from symco_sumo.training import policy_file
    from symco_sumo.training.config import WEIGHTS

    run = Path(run)
    if not run.is_dir():
        raise CheckpointError(
            f"{run}: not a run directory (the --out of symco train, or of symco ensemble)"
        )
    kept = run / weights
    if weights not in WEIGHTS:
        if not kept.is_file():
            raise CheckpointError(
                f"{kept}: no such weights file in the run (--weights: auto, best, latest, "
                "disseminated or a file of the run such as policies/policy_000650.pt)"
            )
        return kept
    return policy_file(run, weights)


def _run_config(run: Path) -> dict:
    from symco_sumo.files import read_json

    manifest = read_json(run / "config.json", "run config")
    config = manifest.get("config", manifest) if isinstance(manifest, dict) else None
    if not isinstance(config, dict):
        raise CheckpointError(f"{run / 'config.json'}: holds no training config")
    return config


def export_model(
    run: Path,
    name: str,
    *,
    command: str,
    commit: str,
    weights: str = "auto",
    selection: Path | None = None,
    networks_table: Path | None = None,
    episodes: int = 200,
    levels: Sequence[str] = LEVELS,
    models: Path = Path("models"),
    results: Path = Path("docs/results/models"),
    log: Log = None,
) -> tuple[Path, Path, Path]:
    """Ship a run's network as ``models/NAME.pt`` (half precision, with the run's training
    config and where it came from) with its card ``models/NAME.md`` (command, commit, seed,
    scenario or networks, validation history, the test table at ``levels``) and the test
    table as ``results/NAME_test.csv``. ``selection``: the re-selection table that chose
    the network (``symco select``'s reselect.md); ``networks_table``: a per-network test
    table (``symco evaluate --baselines``' cross_scenario.md); both are copied into the
    card. Returns (model, card, csv)."""
    import pandas as pd

    from symco_sumo.agents.dqn import DQNAgent, read_checkpoint
    from symco_sumo.files import read_json, write_csv, write_text, write_torch
    from symco_sumo.training import TrainConfig, greedy_policy

    if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]*", name):
        raise ConfigError(
            f"--name {name!r}: expected a file name of letters, digits, '.', '_' and '-'"
        )
    run = Path(run)
    src = source_file(run, weights)
    train_config = _run_config(run)
    cfg = TrainConfig.from_dict(train_config)
    selection_text = _read_text(selection, "--selection") if selection else None
    networks_text = _read_text(networks_table, "--networks-table") if networks_table else None
    agent = DQNAgent.load(src, device="cpu")
    members = read_checkpoint(src).get("members")  # an ensemble (symco ensemble)
    state = (
        agent.deployable_state(half=True)
        | {
            "train_config": train_config,
            "source": {"run": str(run), "file": src.name, "commit": commit},
        }
        | ({"members": members, "combine": agent.config.ensemble_combine} if members else {})
    )
    _folder(models, "--models")  # checked before the episodes run, not after
    _folder(results, "--results")
    vlog = (
        pd.read_csv(run / "validation_log.csv")
        if (run / "validation_log.csv").exists()
        else pd.DataFrame()
    )
    best = read_json(run / "best.json", "best record") if (run / "best.json").exists() else {}
    status = (
        read_json(run / "trainer_state.json", "trainer state")
        if (run / "trainer_state.json").exists()
        else {}
    )
    # the test plays the exported file's network (half precision), read back as symco evaluate reads it
    with tempfile.TemporaryDirectory() as scratch:
        exported = write_torch(Path(scratch) / f"{name}.pt", state)
        size = exported.stat().st_size
        policy, _ = greedy_policy(exported, device="cpu")
    rows = card_rows(cfg.env, policy, name, levels, episodes, log)
    text = card(
        name,
        cfg,
        src=src,
        size=size,
        shape=tuple(agent.obs_shape),
        members=members,
        combine=agent.config.ensemble_combine,
        command=command,
        commit=commit,
        status=status,
        best=best,
        vlog=vlog,
        rows=rows,
        episodes=episodes,
        selection=(selection, selection_text) if selection and selection_text is not None else None,
        networks_table=(networks_table, networks_text)
        if networks_table and networks_text is not None
        else None,
    )
    model = write_torch(Path(models) / f"{name}.pt", state)  # every result measured: now the files
    csv = write_csv(Path(results) / f"{name}_test.csv", pd.DataFrame(rows))
    return model, write_text(Path(models) / f"{name}.md", text), csv


def card(
    name: str,
    cfg,
    *,
    src: Path,
    size: int,
    shape: tuple[int, ...],
    members: list[dict] | None,
    combine: str,
    command: str,
    commit: str,
    status: dict,
    best: dict,
    vlog,
    rows: Sequence[dict],
    episodes: int,
    selection: tuple[Path, str] | None = None,
    networks_table: tuple[Path, str] | None = None,
) -> str:
    """The card of model ``name`` (:func:`export_model`): its facts, the test table, the
    selection and per-network tables it was given, the run's validation history."""
    from symco_sumo.markdown import table

    r = cfg.env.reward
    randomness = (
        " / ".join(f"{v:g}×" for v in cfg.train_randomness) + " (cycled per episode)"
        if cfg.train_randomness
        else f"{cfg.env.randomness:g}×"
    )
    facts = [
        f"- file: `models/{name}.pt` ({size / 1e6:.1f} MB): "
        f"{f'the ensemble of {len(members)} Q-networks' if members else 'the online Q-network'} in half "
        f"precision with the training config; from `{src.name}` of the run",
        f"- command: `{command}`",
        (
            f"- commit: `{commit}` (the ensemble made); the lines below, to the deployed network, are its first "
            f"member's run (seed {cfg.seed})"
            if members
            else f"- commit: `{commit}`; seed {cfg.seed}; trained {status.get('episode', '?')} episodes "
            f"({status.get('status', '?')})"
        ),
        (
            f"- networks: trained over {len(cfg.train_networks)} ({', '.join(f'`{n}`' for n in cfg.train_networks)}), "
            f"one drawn per episode; validated on {', '.join(f'`{n}`' for n in cfg.validate_networks) or 'the same'} "
            "(docs/generator.md); mission "
            if cfg.env.networks
            else f"- scenario: `{cfg.env.scenario or cfg.env.net_path}` (scenario v2, docs/scenario.md), mission "
        )
        + f"{cfg.env.mission.upper()}, training randomness {randomness}",
        f"- network {cfg.dqn.network} on {cfg.env.observation.kind} "
        f"{tuple(getattr(cfg.env.observation, 'stack_shape', shape))}, "
        f"schedule {cfg.schedule}, λ = ({r.lambda_e:g}, {r.lambda_c:g}, {r.lambda_s:g}), "
        f"DQN: double {cfg.dqn.double_dqn}, loss {cfg.dqn.loss}, replay {cfg.dqn.replay}, network width "
        f"{cfg.dqn.network_width:g}, {cfg.updates_per_step:g} gradient step(s) per transition",
        f"- DQN extras: n-step {cfg.dqn.n_step}, target tau {cfg.dqn.target_tau:g}, dueling {cfg.dqn.dueling}, "
        f"lr {cfg.dqn.lr:g}"
        + (f", warm start from `{shown(cfg.init_from)}`" if cfg.init_from else ""),
        *(
            [
                f"- imitation (DAgger, docs/training.md): the labels are the scripted `{cfg.teacher}`'s "
                f"actions, the teacher drove episode e with probability 1 − e/{cfg.teacher_episodes}; "
                "no reward was learned (λ plays no part)"
            ]
            if cfg.teacher
            else []
        ),
        *(
            [
                f"- safety shield on (`--shield`, margin {cfg.env.shield_margin_m:g} m; docs/scenario.md): in training, "
                "validation and every test below, the scripted rows too; `symco evaluate` and `render` use it by default, "
                "`--no-shield` turns it off"
            ]
            if cfg.env.shield
            else []
        ),
        ensemble_line(members, combine, str(selection[0]) if selection else None)
        if members
        else deployed_line(src, best, vlog, str(selection[0]) if selection else None),
    ]
    sections: list[tuple[str, Sequence[str]]] = [
        (
            "Test (seeds 10000.., never trained or selected on)",
            [
                *(
                    [
                        "On the pool of training networks (each episode's network drawn from its seed, as in training; "
                        "`symco evaluate --networks` plays each network on its own instead, as in the per-network table).",
                        "",
                    ]
                    if cfg.env.networks
                    else []
                ),
                f"Made by `symco export` (this card); one row again: `symco evaluate --checkpoint "
                f"models/{name}.pt --episodes {episodes} --randomness LEVEL --out DIR`.",
                "",
                outcome_table(rows),
            ],
        )
    ]
    if selection:
        sections.append(("Selection", [f"From `{selection[0]}` (symco select).", "", selection[1]]))
    if networks_table:
        sections.append(
            (
                "Test per network",
                [
                    f"From `{networks_table[0]}` (symco evaluate --baselines).",
                    "",
                    networks_table[1],
                ],
            )
        )
    if not vlog.empty:
        levels = [c[len("crashed_") :] for c in vlog.columns if c.startswith("crashed_")]
        history = [
            {
                "episode": str(int(v["episode"])),
                "crashed %": f"{100 * v['crashed']:.0f}",
                "merge failed %": f"{100 * v['merge_failed']:.0f}",
                "distance m": f"{v['distance_travelled_m']:.0f}",
                **{
                    f"{lv}: crashed / merge failed %": f"{100 * v[f'crashed_{lv}']:.0f} / {100 * v[f'merge_failed_{lv}']:.0f}"
                    for lv in levels
                },
            }
            for v in vlog.to_dict("records")
        ]
        sections.append(
            ("Validation history (greedy, every AV, validation seeds 500000..)", [table(history)])
        )
    return card_text(f"Model `{name}`", facts, sections)


def deployed_line(src: Path, best: dict, vlog, selection: str | None) -> str:
    """The card's line on which network of the run is shipped, and why."""
    kept = re.fullmatch(r"policy_(\d+)\.pt", src.name)
    if not kept:
        return (
            f"- deployed network: the best validation check, episode {best.get('episode', '?')} "
            f"(crashed {100 * best.get('crashed', float('nan')):.0f} %, merge failed "
            f"{100 * best.get('merge_failed', float('nan')):.0f} % on {best.get('episodes', '?')} validation episodes)"
        )
    episode = int(kept.group(1))
    check = vlog[vlog["episode"] == episode] if not vlog.empty else vlog
    own = (
        f"; its own validation check: crashed {100 * check['crashed'].iloc[0]:.0f} %, merge failed "
        f"{100 * check['merge_failed'].iloc[0]:.0f} % on {int(check['episodes'].iloc[0])} episodes"
        if len(check)
        else ""
    )
    why = (
        f", chosen by re-selection on more networks (`{selection}`, the Selection section below)"
        if selection
        else ""
    )
    return f"- deployed network: the network of episode {episode:,} (`{src.parent.name}/{src.name}`){why}{own}"


def ensemble_line(members: list[dict], combine: str, selection: str | None) -> str:
    """The card's line on an ensemble's members (``symco ensemble``)."""
    listed = "; ".join(
        f"`{shown(m['file'])}` (trained over {len(m['train_networks'])} networks)" for m in members
    )
    why = (
        f", chosen by re-selection (`{selection}`, the Selection section below)"
        if selection
        else ""
    )
    return (
        f"- deployed network: an ensemble of {len(members)} networks acting on their {combine} Q-values "
        f"(symco_sumo/agents/ensemble.py){why}: {listed}"
    )


# ---------------------------------------------------------------------- symco export --table
def load_model(path: Path) -> tuple[Any, Any]:
    """(greedy policy, the env config it was trained in) of one model file; a missing or
    unreadable file, or one without a training config, is a CheckpointError naming it."""
    from symco_sumo.errors import SymcoError
    from symco_sumo.training import greedy_policy
    from symco_sumo.training.checkpoints import checkpoint_train_config

    path = Path(path)
    if not path.is_file():
        raise CheckpointError(
            f"{path}: no such model file" if not path.exists() else f"{path}: not a model file"
        )
    try:
        policy, _ = greedy_policy(path, device="cpu")
        env = checkpoint_train_config(path).env.replace(gui=False, fcd_dir=None)
    except SymcoError as exc:
        msg = str(exc)
        raise CheckpointError(msg if str(path) in msg else f"{path}: {msg}") from None
    return policy, env


def models_table(
    paths: Sequence[Path],
    out: Path,
    *,
    command: str,
    levels: Sequence[str] = LEVELS,
    episodes: int = 200,
    baselines: bool = True,
    log: Log = None,
) -> tuple[Path, Path]:
    """Every model of ``paths`` greedy in every AV on the test seeds at each randomness
    level, in the env it was trained in, beside the scripted idle and cooperative rows
    (``baselines``; once per distinct env of the models): ``out/models_table.csv`` and
    ``out/models_table.md`` (its first line names ``command`` and the commit). Every model
    is read before any episode runs; nothing is written until every row is measured."""
    import pandas as pd

    from symco_sumo.config import RewardConfig
    from symco_sumo.files import git_commit, write_csv, write_text
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import scripted

    if not paths:
        raise ConfigError("no models to tabulate; give --model PATH")
    out = _folder(out, "--results")
    models: list[tuple[str, Any, Any]] = [(Path(p).stem, *load_model(Path(p))) for p in paths]
    commit = git_commit()  # the code the episodes run on: read before a long run, not after
    # the baselines run in each distinct environment the models were trained in (reward and
    # observation do not change a scripted policy's metrics)
    scripted_envs: list[tuple[str, Any]] = []
    if baselines:
        for stem, _, env in models:
            base = env.replace(observation="kinematics", reward=RewardConfig())
            if all(base != b for _, b in scripted_envs):
                scripted_envs.append((stem, base))

    def measured(env, policy, label, level) -> dict:
        row = play(env, policy, label, level, episodes, progress=log is not None)
        if log is not None:
            log(
                f"{label} / {level}: crashed {row['crashed_pct']:.1f} %, merge failed {row['merge_failed_pct']:.1f} %, "
                f"distance {row['distance_travelled_m']:.0f} m"
            )
        return row

    rows = []
    for level in levels:
        for stem, policy, env in models:
            rows.append(measured(env, policy, stem, level))
        for stem, base in scripted_envs:
            for name, label in BASELINES:
                if len(scripted_envs) > 1:
                    label = f"{label[:-1]}, environment of {stem})"
                rows.append(
                    measured(base, scripted(make_policy(name, seed=TEST_SEED)), label, level)
                )
    text = (
        f"Made by `{command}` at commit `{commit}`.\n\n"
        f"Greedy network in every AV, {episodes} test episodes per row (seeds {TEST_SEED}–"
        f"{TEST_SEED + episodes - 1}, never trained or selected on); 95 % Wilson intervals.\n\n"
        f"{outcome_table(rows, episodes=True)}\n"
    )
    return write_csv(out / "models_table.csv", pd.DataFrame(rows)), write_text(
        out / "models_table.md", text
    )
