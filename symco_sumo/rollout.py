"""Run whole episodes with a policy in every AV and collect their metrics."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pandas as pd

from symco_sumo.metrics import METRIC_COLUMNS
from symco_sumo.reward import TERMS

# raw (unweighted) reward terms, summed over an episode's steps like mean_return
RAW_TERMS = tuple(t for t in TERMS if t != "total")
TERM_COLUMNS = tuple(f"return_{t}" for t in RAW_TERMS)

# A policy sees the env (for its snapshot / observations) and returns {agent: action}.
Policy = Callable[["object", dict], dict]


def scripted(policy) -> Policy:
    """Adapt a snapshot policy (``symco_sumo.policies``) to :data:`Policy`."""

    def act(env, observations):
        snap = env.snapshot
        agents = list(env.agents)
        rows = [snap.index(a) for a in agents]
        levels = snap.speed_level[rows].tolist()
        return dict(zip(agents, policy(snap, rows, levels), strict=True))

    return act


def run_episodes(
    env,
    policy: Policy,
    episodes: int,
    seed: int,
    *,
    randomness=None,
    network=None,
    progress: bool = True,
    desc: str = "episodes",
) -> pd.DataFrame:
    """``episodes`` episodes with seeds ``seed, seed + 1, …``; one metrics row each, with
    the network it ran on. ``network``: a name of the env's pool for every episode (None:
    each episode's draw).

    ``mean_return`` is the episode's reward (each step's mean over the AVs, summed);
    :data:`TERM_COLUMNS` are the same sums of each raw reward term before the λ weights
    (``return_sympathetic``: how well the humans near the AVs fared, whatever the AVs
    were paid for), so a table can show why one setting beats another. With the env's
    ``fcd_dir`` each row names the episode's FCD file (``fcd_file``), written by SUMO in
    the env's ``fcd_format``."""
    from tqdm.auto import tqdm

    rows = []
    bar = tqdm(range(episodes), desc=desc, disable=not progress, unit="ep", dynamic_ncols=True)
    merges = crashes = 0
    for k in bar:
        options = {
            k: v for k, v in (("randomness", randomness), ("network", network)) if v is not None
        } or None
        obs, _ = env.reset(seed=seed + k, options=options)
        ret = 0.0
        terms = np.zeros(len(TERM_COLUMNS))
        while env.agents:
            obs, rewards, _, _, infos = env.step(policy(env, obs))
            ret += float(np.mean(list(rewards.values()))) if rewards else 0.0
            for info in infos.values():  # an AV that left the road counts as 0, as in ``rewards``
                if "reward_terms" in info:
                    terms += [info["reward_terms"][t] / len(rewards) for t in RAW_TERMS]
        m = dict(env.last_metrics)
        if env.config.fcd_dir is not None:
            m["fcd_file"] = str(env.flush_fcd())
        row = {
            "episode": k,
            "seed": seed + k,
            "network": env.network_name,
            **m,
            "mean_return": ret,
            **dict(zip(TERM_COLUMNS, terms.tolist(), strict=True)),
        }
        rows.append(row)
        merges += not m["merge_failed"]
        crashes += m["crashed"]
        bar.set_postfix(merged=f"{merges / (k + 1):.0%}", crashed=f"{crashes / (k + 1):.0%}")
    return pd.DataFrame(rows)


def wilson_pct(x: pd.Series) -> tuple[float, float, float]:
    """A rate in % with its 95 % Wilson interval: (value, low, high)."""
    n = len(x)
    if n == 0:
        return math.nan, math.nan, math.nan
    p = float(x.mean())
    z = 1.96
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return 100 * p, 100 * max(0.0, centre - half), 100 * min(1.0, centre + half)


def mean_ci(x: pd.Series) -> tuple[float, float, float]:
    """A mean with its 95 % normal interval, NaNs dropped: (value, low, high)."""
    x = x.dropna()
    if len(x) == 0:
        return math.nan, math.nan, math.nan
    m = float(x.mean())
    half = 1.96 * float(x.std(ddof=1)) / math.sqrt(len(x)) if len(x) > 1 else math.nan
    return m, m - half, m + half


_SUMMARY = (
    ("crashed", "crashed %", True),
    ("merge_failed", "merge failed %", True),
    ("merged", "merged %", True),
    ("distance_travelled_m", "distance travelled m", False),
    ("time_to_merge_s", "time to merge s", False),
    ("mean_speed_av_mps", "AV speed m/s", False),
    ("mean_speed_hv_mps", "HV speed m/s", False),
    ("mean_speed_mission_mps", "mission speed m/s", False),
    ("mission_min_ttc_s", "mission min TTC s", False),
    ("hv_min_ttc_s", "HV min TTC s", False),
    ("hv_max_drac_mps2", "HV max DRAC m/s²", False),
    ("ttc_conflicts", "TTC conflicts", False),
    ("hv_hard_brakes", "HV hard brakes", False),
    ("hv_time_loss_s", "HV time loss s", False),
    ("throughput_vph", "throughput veh/h", False),
)


def summarize(df: pd.DataFrame) -> pd.DataFrame:
    """Crash %, merge-failed %, distance travelled, speeds and the safety metrics
    (symco_sumo.metrics), with 95 % CIs; a mean over the episodes that have the value."""
    out = []
    for col, label, pct in _SUMMARY:
        if col not in df:
            continue
        x = df[col].astype(float).dropna()
        out.append((label, *(wilson_pct(x) if pct else mean_ci(x)), len(x)))
    return pd.DataFrame(out, columns=["metric", "value", "ci95_low", "ci95_high", "n"])


def summary_markdown(summary: pd.DataFrame) -> str:
    """The :func:`summarize` table as Markdown (numbers to 2 decimals)."""
    from symco_sumo.markdown import table

    cells = summary.astype(object).map(
        lambda v: ("" if math.isnan(v) else f"{v:.2f}") if isinstance(v, float) else str(v)
    )
    return table(cells) + "\n"


__all__ = [
    "METRIC_COLUMNS",
    "TERM_COLUMNS",
    "run_episodes",
    "scripted",
    "summarize",
    "summary_markdown",
]
