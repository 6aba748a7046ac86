"""The decentralized social-value-orientation reward (Toghi et al. 2021, Eq. 2–4), pure
numpy.

For AV ``i`` (Toghi et al. 2021, Eq. 2–3)::

    R_i = λE·rE_i + λC·Σ_j rC_ij + λS·Σ_k rS_ik
    rS_ik = rM_k + u_k / (η · d_ik^ψ)

``j`` runs over the allies (AVs) that ``i`` sees except itself, ``k`` over the HVs it
sees and the mission vehicle unless the mission vehicle is itself an AV. Every term is
returned by name so experiments can log and plot them; see
:class:`~symco_sumo.config.RewardConfig` for each weight and its default.

When the mission vehicle is an AV it is an ally: its merge reward ``rM`` is then part of
its allies' cooperative term (``rC_ij = u_j + rM_j``), so AV+C agents are paid for
letting it in, and its own egoistic term (the paper's ``k`` excludes ``M ∈ I``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from symco_sumo.config import RewardConfig
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot

TERMS = (
    "speed",
    "collision",
    "lane_change",
    "accel_change",
    "egoistic",
    "cooperative",
    "sympathetic",
    "mission",
    "total",
)


def visibility(snap: Snapshot, agent_rows: Sequence[int], range_m: float, v2v: bool) -> np.ndarray:
    """What each agent sees: vehicles within ``range_m`` of itself, or of any AV (V2V).

    With V2V on, every AV shares its perception, so each agent sees the union of all
    AVs' ranges (the paper's Ĩ, Ṽ). Returns one bool mask of length N per agent, as
    the rows of an (A, N) array.
    """
    rows = list(agent_rows)
    dist = snap.distances()
    if v2v:
        is_sensor = snap.role == AV
        is_sensor[rows] = True
        union = (dist[is_sensor] <= range_m).any(axis=0)
        return np.repeat(union[None, :], len(rows), axis=0)
    return dist[rows] <= range_m


def utility(speed: np.ndarray, cfg: RewardConfig) -> np.ndarray:
    """Scaled speed on [speed_low, speed_high] -> [0, 1] (the authors' lmap)."""
    u = (speed - cfg.speed_low_mps) * (1.0 / (cfg.speed_high_mps - cfg.speed_low_mps))
    return np.minimum(np.maximum(u, 0.0, out=u), 1.0, out=u)  # ufuncs: cheaper than np.clip


def compute_rewards(
    snap: Snapshot,
    agent_rows: Sequence[int],
    visible: Sequence[np.ndarray] | np.ndarray,
    cfg: RewardConfig,
) -> list[dict[str, float]]:
    """Named reward terms and the weighted total for every agent row.

    Args:
        snap: the world after the policy step.
        agent_rows: rows of the learning AVs (the mission vehicle's row when it is an AV).
        visible: one bool mask per agent (see :func:`visibility`).
        cfg: weights.

    Everything comes from the snapshot: the acceleration change is ``accel - prev_accel``
    (the previous policy step's), the lane-change term reads ``lane_changed``.
    """
    n_agents = len(agent_rows)
    if n_agents == 0:
        return []
    n = len(snap)
    rows = np.fromiter(agent_rows, np.intp, n_agents)
    prev = snap.prev_accel[rows]
    changed = snap.lane_changed[rows]
    u = utility(snap.speed, cfg)
    role = snap.role
    mission_rows = np.flatnonzero(role == MISSION)
    mission_is_agent = bool(len(mission_rows)) and bool((rows == mission_rows[0]).any())
    r_m = np.zeros(n)
    if len(mission_rows) and snap.mission_merged:
        r_m[mission_rows[0]] = cfg.merge_reward
    is_mission = role == MISSION
    # the mission vehicle is an ally when it is an AV agent, else a human
    is_ally = ((role == AV) | is_mission) if mission_is_agent else (role == AV)
    is_human = (role == HV) if mission_is_agent else ((role == HV) | is_mission)

    vis = np.array(visible, bool).reshape(n_agents, n)
    vis[np.arange(n_agents), rows] = False  # nobody is its own ally or human
    dist = np.maximum(snap.distances()[rows], cfg.min_distance_m)
    cols = np.empty((9, n_agents))
    speed_t, collision_t, lane_t, accel_t, egoistic, cooperative, sympathy, mission_t, total = cols
    np.multiply(u[rows], cfg.w_speed, out=speed_t)
    np.multiply(snap.collided[rows], cfg.w_collision, out=collision_t)
    np.multiply(changed, cfg.w_lane_change, out=lane_t)
    np.multiply(
        np.abs(snap.accel[rows] - prev), cfg.w_accel_change / cfg.accel_range_mps2, out=accel_t
    )
    mission_t[:] = r_m[rows]  # the mission AV's own merge counts for itself (not in its own rS)
    egoistic[:] = speed_t + collision_t + lane_t + accel_t + mission_t
    cooperative[:] = (vis & is_ally) @ (u + r_m)
    # rS_ik = rM_k + u_k / (eta * d_ik^psi), summed over the visible humans k
    decay = dist if cfg.psi == 1.0 else dist**cfg.psi
    sympathy[:] = ((r_m + (u / cfg.eta) / decay) * (vis & is_human)).sum(axis=1)
    total[:] = cfg.lambda_e * egoistic + cfg.lambda_c * cooperative + cfg.lambda_s * sympathy
    return [dict(zip(TERMS, values, strict=True)) for values in cols.T.tolist()]
