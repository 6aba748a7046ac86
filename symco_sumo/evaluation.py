"""What a test of trained networks reports: outcome rows with 95 % intervals, the
per-network table of ``symco evaluate --networks``, and the cross-network table of
``symco evaluate --baselines`` (each checkpoint beside the scripted idle and cooperative
rows on each network).

Every Markdown table here goes through :func:`symco_sumo.markdown.table`. The module
imports neither pandas nor SUMO until a function runs.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from symco_sumo.errors import ConfigError
from symco_sumo.seeds import (
    TEST_SEED,  # first test seed: apart from the training and validation seeds
)


def ci_cell(pct: float, low: float, high: float) -> str:
    """``12.5 [8.6, 17.8]``: a percentage and its 95 % interval, as every table writes it."""
    return f"{pct:.1f} [{low:.1f}, {high:.1f}]"


def outcome_row(label: str, randomness: str, df) -> dict[str, Any]:
    """One test row of episodes ``df``: crashed and merge-failed % with 95 % Wilson
    intervals, the mean distance travelled (the columns of a card's test table and of the
    models table)."""
    from symco_sumo.rollout import mean_ci, wilson_pct

    c, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
    f, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
    return {
        "policy": label,
        "randomness": randomness,
        "episodes": len(df),
        "crashed_pct": c,
        "crashed_ci_low": c_lo,
        "crashed_ci_high": c_hi,
        "merge_failed_pct": f,
        "merge_failed_ci_low": f_lo,
        "merge_failed_ci_high": f_hi,
        "distance_travelled_m": mean_ci(df["distance_travelled_m"])[0],
    }


def outcome_table(rows: Sequence[dict], *, episodes: bool = False) -> str:
    """The Markdown table of :func:`outcome_row` rows: policy, randomness (``episodes``: and
    the episode count), crashed % and merge failed % with their intervals, distance."""
    from symco_sumo.markdown import table

    return table(
        [
            {
                "policy": r["policy"],
                "randomness": r["randomness"],
                **({"episodes": str(int(r["episodes"]))} if episodes else {}),
                "crashed % [95 % CI]": ci_cell(
                    r["crashed_pct"], r["crashed_ci_low"], r["crashed_ci_high"]
                ),
                "merge failed % [95 % CI]": ci_cell(
                    r["merge_failed_pct"], r["merge_failed_ci_low"], r["merge_failed_ci_high"]
                ),
                "distance m": f"{r['distance_travelled_m']:.0f}",
            }
            for r in rows
        ]
    )


# ---------------------------------------------------------------------- per network
def network_role(name: str, trained: dict | None) -> str:
    """``train``, ``validate`` or ``held out``: what a checkpoint's run did with a network
    (``trained``: :func:`~symco_sumo.training.checkpoints.checkpoint_networks`); '' without one."""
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
    """One row per network of episodes ``df``: crashed and merge-failed % with 95 %
    intervals, and its role."""
    import pandas as pd

    from symco_sumo.rollout import wilson_pct

    rows = []
    for name, part in df.groupby("network", sort=False):
        row = {"network": name, "role": network_role(name, trained), "episodes": len(part)}
        for col in ("crashed", "merge_failed"):
            row[f"{col}_pct"], row[f"{col}_ci95_low"], row[f"{col}_ci95_high"] = wilson_pct(
                part[col].astype(float)
            )
        rows.append(row)
    return pd.DataFrame(rows)


def per_network_markdown(rows) -> str:
    """The Markdown table of :func:`per_network`."""
    from symco_sumo.markdown import table

    return (
        table(
            [
                {
                    "network": r.network,
                    "role": r.role,
                    "episodes": str(r.episodes),
                    "crashed % [95 % CI]": ci_cell(
                        r.crashed_pct, r.crashed_ci95_low, r.crashed_ci95_high
                    ),
                    "merge failed % [95 % CI]": ci_cell(
                        r.merge_failed_pct, r.merge_failed_ci95_low, r.merge_failed_ci95_high
                    ),
                }
                for r in rows.itertuples(index=False)
            ]
        )
        + "\n"
    )


# ---------------------------------------------------------------------- cross-network table
CROSS_CSV, CROSS_MD = "cross_scenario.csv", "cross_scenario.md"
_ROW_KEY = ["network", "policy", "shield"]


def premise(net: str) -> str:
    """A generated network's verdict (qualification.json beside it), else ''."""
    q = Path(net).parent / "qualification.json"
    if not q.is_file():
        return ""
    try:
        return (
            "qualified"
            if json.loads(q.read_text(encoding="utf-8")).get("qualified")
            else "rejected"
        )
    except (OSError, ValueError, AttributeError):
        return ""


def _count(value) -> str:
    """A per-episode mean for the table ('' where the shield was off)."""
    try:
        return f"{float(value):.1f}" if value != "" else ""
    except (TypeError, ValueError):
        return ""


def learned_label(ckpt: Path) -> str:
    """A checkpoint's policy label: ``learned RUN/best.pt`` for a run's best network,
    ``learned FILE`` for any other file."""
    return f"learned {ckpt.parent.name + '/' if ckpt.name.endswith('best.pt') else ''}{ckpt.name}"


def _read_rows(csv: Path) -> list[dict]:
    """The rows an earlier run left in ``csv`` (none when there is no file)."""
    import pandas as pd

    if not csv.exists():
        return []
    try:
        done = pd.read_csv(csv)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ConfigError(
            f"{csv}: not a cross-network table ({type(exc).__name__}); move it away"
        ) from None
    if "shield" not in done:  # a table from before the shield: every row ran without it
        done["shield"] = "off"
    if missing := [c for c in _ROW_KEY if c not in done]:
        raise ConfigError(
            f"{csv}: not a cross-network table (no column {missing[0]!r}); move it away"
        )
    return done.to_dict("records")


def cross_network(
    checkpoints: Sequence[str],
    networks: Sequence[str],
    out: Path,
    *,
    episodes: int = 200,
    seed: int = TEST_SEED,
    randomness: str = "low",
    weights: str = "auto",
    env: dict | None = None,
    reward=None,
    scripted_rows: bool = True,
    scripted_shield: bool = False,
    shield: bool | None = None,
    shield_margin_m: float | None = None,
    log: Callable[[str], None] | None = None,
) -> tuple[Path, Path]:
    """Each checkpoint (a run directory or weights file, ``weights`` picking a run's file)
    greedy in every AV on each network, beside idle AVs and the scripted cooperative
    formation (``scripted_rows``) on the same seeds: ``out/cross_scenario.csv`` (one row per
    network and policy with 95 % intervals, the network's role for the checkpoint's run,
    a generated network's premise verdict, the shield on or off and the requests it
    replaced per episode) and ``out/cross_scenario.md``. Returns their paths.

    The CSV is rewritten after every row; a rerun with the same ``out`` skips the rows it
    holds. A checkpoint plays with the observation and shield it was trained with
    (``shield`` / ``shield_margin_m`` override them), every row with the first
    checkpoint's reward unless ``reward``; the scripted rows observe kinematics and use
    the shield only with ``scripted_shield``. ``env``: further EnvConfig fields (mission,
    traffic, episode length, ...), the same for every row.
    """
    import pandas as pd

    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.files import write_csv, write_text
    from symco_sumo.markdown import table
    from symco_sumo.policies import make_policy
    from symco_sumo.rollout import mean_ci, run_episodes, scripted, wilson_pct
    from symco_sumo.training import greedy_policy, policy_file
    from symco_sumo.training.checkpoints import checkpoint_env, checkpoint_networks

    env = dict(env or {})
    learned = []
    for c in checkpoints:
        ckpt = policy_file(c, weights)
        learned.append((ckpt, checkpoint_env(ckpt) | checkpoint_networks(ckpt)))
    if not learned:
        raise ConfigError(
            "the cross-network table needs at least one checkpoint (--checkpoint PATH)"
        )
    reward = learned[0][1]["reward"] if reward is None else reward
    # the mission the (first) checkpoint trained with, unless the caller names one: the
    # scripted rows and every learned row play the same episodes
    mission = env.pop("mission", None) or learned[0][1]["mission"]
    if Path(out).exists() and not Path(out).is_dir():
        raise ConfigError(f"{out}: --out is a file, not a directory")
    csv = Path(out) / CROSS_CSV
    rows = _read_rows(csv)
    have = {(r["network"], r["policy"], r["shield"]) for r in rows}
    scripted_env = {"shield": scripted_shield} | (
        {"shield_margin_m": shield_margin_m} if shield_margin_m is not None else {}
    )
    policies: list[tuple[str, Callable, Any, dict | None, dict]] = (
        []
        if not scripted_rows
        else [
            ("idle", lambda: scripted(make_policy("idle")), "kinematics", None, scripted_env),
            (
                "cooperative (scripted)",
                lambda: scripted(make_policy("cooperative")),
                "kinematics",
                None,
                scripted_env,
            ),
        ]
    )
    for ckpt, trained in learned:
        on = trained["shield"] if shield is None else shield
        margin = trained["shield_margin_m"] if shield_margin_m is None else shield_margin_m
        policies.append(
            (
                learned_label(ckpt),
                lambda ckpt=ckpt: greedy_policy(ckpt, device="cpu")[0],
                trained["observation"],
                trained,
                {"shield": on, "shield_margin_m": margin},
            )
        )
    Path(out).mkdir(parents=True, exist_ok=True)
    for net in networks:
        for label, make, obs, run_networks, shielding in policies:
            on = "on" if shielding["shield"] else "off"
            if (net, label, on) in have:
                continue
            fields: dict[str, Any] = env | {
                "networks": (net,),
                "scenario": None,
                "net_path": None,
                "observation": obs,
                "reward": reward,
                "randomness": randomness,
                "mission": mission,
            }
            play = MergeParallelEnv(**(fields | shielding))
            try:
                df = run_episodes(play, make(), episodes, seed, progress=False)
            finally:
                play.close()
            crashed, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
            failed, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
            dist, _, _ = mean_ci(df["distance_travelled_m"])
            rows.append(
                {
                    "network": net,
                    "premise": premise(net),
                    "policy": label,
                    "shield": on,
                    "role": "" if run_networks is None else network_role(net, run_networks),
                    "episodes": len(df),
                    "crashed_pct": crashed,
                    "crashed_ci_low": c_lo,
                    "crashed_ci_high": c_hi,
                    "merge_failed_pct": failed,
                    "merge_failed_ci_low": f_lo,
                    "merge_failed_ci_high": f_hi,
                    "distance_travelled_m": dist,
                    "shield_replaced_per_episode": df["shield_replaced"].mean()
                    if "shield_replaced" in df
                    else "",
                }
            )
            write_csv(csv, pd.DataFrame(rows))
            if log is not None:
                log(
                    f"{Path(net).name:22s} {label:36s} shield {on:3s} crashed {crashed:5.1f} %  "
                    f"merge failed {failed:5.1f} %"
                )
    cells = pd.DataFrame(rows).astype(object).fillna("").to_dict("records")
    names = ", ".join(f"`{c}`" for c in checkpoints)
    header = (
        f"Policies {names} on each network, {episodes} episodes each (seeds {seed}–{seed + episodes - 1}), "
        f"{randomness} randomness, {str(env.get('mission', 'hv')).upper()} mission. "
        "Role: what the policy's training run did with the network; shield: the safety shield "
        "(docs/scenario.md) on or off; replaced: the requests it replaced per episode."
    )
    md = table(
        [
            {
                "network": Path(str(r["network"])).name.removesuffix(".net.xml"),
                "premise": str(r["premise"]),
                "policy": str(r["policy"]),
                "shield": str(r["shield"]),
                "role": str(r["role"]),
                "crashed % [95 % CI]": ci_cell(
                    r["crashed_pct"], r["crashed_ci_low"], r["crashed_ci_high"]
                ),
                "merge failed % [95 % CI]": ci_cell(
                    r["merge_failed_pct"], r["merge_failed_ci_low"], r["merge_failed_ci_high"]
                ),
                "distance m": f"{r['distance_travelled_m']:.0f}",
                "replaced": _count(r.get("shield_replaced_per_episode", "")),
            }
            for r in cells
        ]
    )
    return csv, write_text(Path(out) / CROSS_MD, f"{header}\n\n{md}\n")
