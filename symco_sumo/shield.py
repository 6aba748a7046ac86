"""The safety shield (``EnvConfig.shield``): which meta-actions leave an AV able to brake
behind whoever will be ahead of it, and what an unsafe request becomes.

With the shield on, the env checks every AV's requested meta-action against the
snapshot before it reaches SUMO. An unsafe request is replaced: an unsafe IDLE by
DECELERATE, any other unsafe action by IDLE when that is safe, else by DECELERATE.
``info["shielded"]`` says when it happened, ``info["applied_action"]`` what was driven.
For a learner the shielded env is one more MDP: an action's effect is the replacement's.

The rule, for AV ``i`` and meta-action ``a`` over one policy period ``T``:

* ``v_goal``: the target speed after ``a`` (one level up or down for a speed step, never
  past ``speed_level_top``; the current level otherwise), capped at the lane's
  ``speed_limit_mps`` as the controller caps what it sends;
* ``v1``, ``x1``: the AV's speed and distance after ``T``, moving towards ``v_goal`` at
  its vType's ``max_accel_mps2`` / ``max_decel_mps2`` (what SUMO's speed mode 6 keeps);
* every leader ``L`` it must stay behind (its own lane's; for a lane change the target
  lane's too) keeps its current deceleration (a braking leader keeps braking, to a
  stop; an accelerating one is taken at constant speed), reaching ``vL1`` after ``x_L``;
* safe when the gap is at least ``margin_m`` now and
  ``gap + x_L - x1 >= margin_m + max(0, v1² - vL1²) / (2 · max_decel_i)`` after ``T``:
  braking from the next step on, the AV can still match the leader's speed behind it
  (a vehicle alongside, overlapping in ``s``, has a negative gap: no change beside it);
* a lane change also needs the target lane's follower ``F``, not reacting during ``T``,
  to keep ``margin_m + max(0, vF² - v1²) / (2 · max_decel_F)`` behind the AV.

DECELERATE is always allowed: it is the fallback, even where it is not enough.
It reads the snapshot only (SUMO → Snapshot → shield → actions → SUMO).
"""

from __future__ import annotations

import numpy as np

from symco_sumo.policies import LANE_OFFSET_M, SAME_LANE_M, bumper_gap
from symco_sumo.sim.control import ACCELERATE, DECELERATE, IDLE, LANE_LEFT, LANE_RIGHT, N_ACTIONS
from symco_sumo.snapshot import Snapshot


def travel(v: float, a: float, period_s: float) -> tuple[float, float]:
    """Distance [m] and final speed [m/s] after ``period_s`` at constant acceleration ``a``
    from speed ``v``, stopping at 0 rather than reversing."""
    if a < 0 and v + a * period_s < 0:
        return v * v / (-2.0 * a), 0.0
    return v * period_s + 0.5 * a * period_s**2, v + a * period_s


def approach(
    v: float, goal: float, accel: float, decel: float, period_s: float
) -> tuple[float, float]:
    """Distance [m] and speed [m/s] after ``period_s`` of moving from ``v`` towards
    ``goal`` at ``accel`` (up) or ``decel`` (down), then holding ``goal``."""
    rate = accel if goal > v else -decel
    t = min(period_s, abs(goal - v) / abs(rate)) if rate else 0.0
    x, v1 = travel(v, rate, t)
    return x + v1 * (period_s - t), v1


def _neighbours(snap: Snapshot, rows: np.ndarray) -> dict[tuple[float, bool], list[int | None]]:
    """For each of ``rows``: the nearest vehicle ahead in its own lane, and ahead and
    behind (overlapping included) in the lanes ``LANE_OFFSET_M`` to its left and right, by
    Frenet ``s``; keyed ``(offset_m, ahead)``, None where there is none."""
    ds = snap.s[None, :] - snap.s[rows, None]
    dd = snap.d[None, :] - snap.d[rows, None]
    dd[np.arange(len(rows)), rows] = np.inf  # never one's own neighbour
    out = {}
    for offset, ahead in (
        (0.0, True),
        (LANE_OFFSET_M, True),
        (LANE_OFFSET_M, False),
        (-LANE_OFFSET_M, True),
        (-LANE_OFFSET_M, False),
    ):
        key = np.where(
            (np.abs(dd - offset) < SAME_LANE_M) & ((ds > 0) if ahead else (ds <= 0)),
            ds if ahead else -ds,
            np.inf,
        )
        nearest = key.argmin(axis=1)
        found = np.isfinite(key.min(axis=1))
        out[offset, ahead] = [
            int(j) if f else None for j, f in zip(nearest.tolist(), found.tolist(), strict=True)
        ]
    return out


def _behind_ok(
    snap: Snapshot,
    row: int,
    leader: int | None,
    x1: float,
    v1: float,
    period_s: float,
    margin_m: float,
) -> bool:
    """Whether ``row``, driving ``x1`` to speed ``v1`` over the period, can still brake
    behind ``leader`` (see the module's rule)."""
    if leader is None:
        return True
    x_l, v_l1 = travel(float(snap.v_s[leader]), min(0.0, float(snap.accel[leader])), period_s)
    need = margin_m + max(0.0, v1 * v1 - v_l1 * v_l1) / (2.0 * float(snap.max_decel_mps2[row]))
    gap = bumper_gap(snap, row, leader)
    return gap >= margin_m and gap + x_l - x1 >= need


def _follower_ok(
    snap: Snapshot,
    row: int,
    follower: int | None,
    x1: float,
    v1: float,
    period_s: float,
    margin_m: float,
) -> bool:
    """Whether ``follower`` (not reacting during the period) can brake behind ``row``
    after ``row`` drove ``x1`` to ``v1``."""
    if follower is None:
        return True
    v_f = float(snap.v_s[follower])
    need = margin_m + max(0.0, v_f * v_f - v1 * v1) / (2.0 * float(snap.max_decel_mps2[follower]))
    gap = bumper_gap(snap, follower, row)
    return gap >= margin_m and gap + x1 - v_f * period_s >= need


def safe_requests(
    snap: Snapshot, rows, levels_mps, period_s: float, margin_m: float = 2.0
) -> np.ndarray:
    """Which meta-actions the shield lets through for each controlled vehicle ``rows``:
    bool ``(len(rows), N_ACTIONS)``; DECELERATE is always True. ``levels_mps``: the
    controller's speed levels; ``period_s``: the policy period."""
    levels = np.asarray(levels_mps, float)
    rows = np.asarray(rows, dtype=np.int64)
    out = np.zeros((len(rows), N_ACTIONS), dtype=bool)
    out[:, DECELERATE] = True
    if not len(rows):
        return out
    near = _neighbours(snap, rows)
    own = near[0.0, True]
    left = snap.left_d * LANE_OFFSET_M  # where a LANE_LEFT change goes, in d
    sides = {
        LANE_LEFT: (snap.can_change_left, near[left, True], near[left, False]),
        LANE_RIGHT: (snap.can_change_right, near[-left, True], near[-left, False]),
    }
    for k, row in enumerate(rows):
        v = max(0.0, float(snap.v_s[row]))
        accel, decel = float(snap.max_accel_mps2[row]), float(snap.max_decel_mps2[row])
        top, limit = int(snap.speed_level_top[row]), float(snap.speed_limit_mps[row])
        level = max(0, min(int(snap.speed_level[row]), top))
        hold = approach(v, min(float(levels[level]), limit), accel, decel, period_s)
        idle = out[k, IDLE] = _behind_ok(snap, row, own[k], *hold, period_s, margin_m)
        up = approach(v, min(float(levels[min(level + 1, top)]), limit), accel, decel, period_s)
        out[k, ACCELERATE] = _behind_ok(snap, row, own[k], *up, period_s, margin_m)
        for action, (can, leaders, followers) in sides.items():
            # a change that is carried out needs the target lane's leader and follower too
            out[k, action] = idle and (
                not can[row]
                or (
                    _behind_ok(snap, row, leaders[k], *hold, period_s, margin_m)
                    and _follower_ok(snap, row, followers[k], *hold, period_s, margin_m)
                )
            )
    return out


def shield_actions(requested, safe: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The actions driven for ``requested`` (one per row of ``safe``, from
    :func:`safe_requests`) and which were replaced: an unsafe IDLE becomes DECELERATE,
    any other unsafe request IDLE when that is safe, else DECELERATE."""
    requested = np.asarray(requested, dtype=np.int64)
    rows = np.arange(len(requested))
    replaced = ~safe[rows, requested]
    fallback = np.where(safe[:, IDLE] & (requested != IDLE), IDLE, DECELERATE)
    return np.where(replaced, fallback, requested), replaced
