"""Scripted policies over the snapshot: ``idle``, ``random``, ``cooperative``, and the
scenario probes ``careful`` and ``yield_K``.

They are baselines, data collectors and the probes of the scenario report
(:mod:`symco_sumo.scenario_report`); a policy maps ``(snapshot, agent rows, speed
levels)`` to one meta-action per agent (see :mod:`symco_sumo.sim.control` for the action
numbering). The rows follow ``env.agents`` (``av_0`` … front to back).
"""

from __future__ import annotations

import numpy as np

from symco_sumo.sim.control import ACCELERATE, DECELERATE, IDLE, LANE_LEFT, LANE_RIGHT, N_ACTIONS
from symco_sumo.snapshot import MISSION, Snapshot

# plus yield_K (K = an AV's index)
POLICIES = ("idle", "random", "cooperative", "cooperative_tight", "cooperative_view", "careful")
# the policies a network can imitate (TrainConfig.teacher): deterministic functions of the
# snapshot, so that a state has one label
TEACHERS = ("cooperative", "cooperative_tight", "cooperative_view", "careful")
# [s] the headway down to which cooperative_tight's AVs ahead of the mission close up
TIGHT_OPEN_HEADWAY_S = 0.2
# [m] how far behind and ahead of an AV cooperative_view's AVs see the mission vehicle: the
# default (cpu) VelocityMap's frame, 128 m with 30 % behind the ego's centre
VIEW_SIGHT_M = (38.4, 89.6)


SAME_LANE_M = 1.8  # [m] |Δd| under which two vehicles count as sharing a lane
LANE_OFFSET_M = 4.0  # [m] where a neighbouring lane's centre is looked for, left (+) or right (-)


def bumper_gap(snap: Snapshot, back: int, front: int) -> float:
    """Bumper-to-bumper gap [m] from ``back``'s front to ``front``'s rear, along ``s``."""
    return float(snap.s[front] - snap.s[back] - 0.5 * (snap.length[front] + snap.length[back]))


def leader_gap(
    snap: Snapshot, row: int, lane_halfwidth_m: float = SAME_LANE_M
) -> tuple[float, float]:
    """Bumper-to-bumper gap [m] to the nearest vehicle ahead in the same lane, and its
    Frenet speed; ``(inf, inf)`` when nobody is ahead."""
    same = np.abs(snap.d - snap.d[row]) < lane_halfwidth_m
    ahead = same & (snap.s > snap.s[row])
    if not ahead.any():
        return float("inf"), float("inf")
    j = np.flatnonzero(ahead)[np.argmin(snap.s[ahead])]
    return bumper_gap(snap, row, j), float(snap.v_s[j])


def _gap_and_need(snap: Snapshot, row: int, headway_s: float) -> tuple[float, float]:
    """The gap ahead of ``row`` [m] (inf with nobody ahead) and the gap the formation and
    the careful driver ask for: ``headway_s`` · speed + 2 m per m/s of closing speed + 2 m."""
    gap, v_lead = leader_gap(snap, row)
    closing = max(0.0, snap.v_s[row] - v_lead) if np.isfinite(v_lead) else 0.0
    return gap, headway_s * snap.speed[row] + 2.0 * closing + 2.0


def gap_allows(snap: Snapshot, row: int, headway_s: float) -> bool:
    """The formation's rule for holding or raising speed: the gap ahead is more than
    :func:`_gap_and_need`'s (true with nobody ahead)."""
    gap, need = _gap_and_need(snap, row, headway_s)
    return bool(gap > need)


def toward_level(level: int, middle_level: int, safe: bool) -> int:
    """The meta-action that moves a speed level to ``middle_level`` and holds it there,
    braking instead whenever the gap ahead is not ``safe``."""
    if not safe or level > middle_level:
        return DECELERATE
    return ACCELERATE if level < middle_level else IDLE


def keeps_distance(snap: Snapshot, row: int, headway_s: float) -> bool:
    """The careful driver's rule: the gap ahead is at least :func:`_gap_and_need`'s
    (always true with nobody ahead)."""
    gap, need = _gap_and_need(snap, row, headway_s)
    return bool(gap >= need)


def lane_gaps(snap: Snapshot, row: int, offset_m: float) -> tuple[float, float, float, float]:
    """Gaps [m] ahead and behind ``row`` in the lane ``offset_m`` to its left, with the
    Frenet speeds of that leader and follower (inf when there is none)."""
    target = snap.d[row] + offset_m
    lane = np.abs(snap.d - target) < SAME_LANE_M
    lane[row] = False
    ahead = lane & (snap.s >= snap.s[row])
    behind = lane & (snap.s < snap.s[row])
    gap_a = gap_b = v_a = v_b = float("inf")
    if ahead.any():
        j = np.flatnonzero(ahead)[np.argmin(snap.s[ahead])]
        gap_a, v_a = bumper_gap(snap, row, j), snap.v_s[j]
    if behind.any():
        j = np.flatnonzero(behind)[np.argmax(snap.s[behind])]
        gap_b, v_b = bumper_gap(snap, j, row), snap.v_s[j]
    return float(gap_a), float(gap_b), float(v_a), float(v_b)


def _lane_room(
    gap_a: float, gap_b: float, v: float, v_a: float, v_b: float, headway_s: float
) -> tuple[bool, bool]:
    """Whether the gaps ahead and behind in a target lane allow a change at speed ``v``:
    ``headway_s`` of the changer's speed (ahead) or the follower's (behind, at most 40 m/s)
    plus 2 m and 2 m per m/s of closing speed. A side with no vehicle (gap inf) has room."""
    ok_ahead = not np.isfinite(gap_a) or gap_a > headway_s * v + 2.0 + 2.0 * max(0.0, v - v_a)
    ok_behind = not np.isfinite(gap_b) or gap_b > headway_s * min(v_b, 40.0) + 2.0 + 2.0 * max(
        0.0, v_b - v
    )
    return ok_ahead, ok_behind


def mission_merge_action(snap: Snapshot, row: int, safe: bool) -> int:
    """An autonomous mission vehicle on the ramp: change towards the main road (left, or
    right where the ramp joins on the left: ``snap.ramp_left``) as soon as the gaps in the
    main lane are safe (0.5 s headway plus a closing-speed term each way), else hold (or
    brake when its own gap ahead is not ``safe``)."""
    change, towards = (LANE_RIGHT, -1.0) if snap.ramp_left else (LANE_LEFT, 1.0)
    gap_a, gap_b, v_a, v_b = lane_gaps(snap, row, towards * snap.left_d * LANE_OFFSET_M)
    v = snap.v_s[row]
    ok_ahead, ok_behind = _lane_room(gap_a, gap_b, v, v_a, v_b, 0.5)
    return change if ok_ahead and ok_behind else (IDLE if safe else DECELERATE)


def action_masks(snap: Snapshot, rows) -> np.ndarray:
    """Which meta-actions would change something for each controlled vehicle ``rows``:
    bool ``(len(rows), N_ACTIONS)``, the envs' ``info["action_mask"]``.

    * IDLE: always.
    * LANE_LEFT / LANE_RIGHT: when the request would be carried out
      (``snap.can_change_left`` / ``can_change_right``: sim/control.py's rule; no lane
      there, a lane that ends, or a junction make it a no-op).
    * ACCELERATE: below the top level under the lane's limit (``speed_level_top``);
      DECELERATE: above the bottom level (as highway-env's ``get_available_actions``).
    """
    rows = np.asarray(rows, dtype=np.int64)
    level, top = snap.speed_level[rows], snap.speed_level_top[rows]
    mask = np.ones((len(rows), N_ACTIONS), dtype=bool)
    mask[:, LANE_LEFT] = snap.can_change_left[rows]
    mask[:, LANE_RIGHT] = snap.can_change_right[rows]
    mask[:, ACCELERATE] = level < top
    mask[:, DECELERATE] = np.minimum(level, top) > 0  # a level past the top counts as the top
    return mask


class IdlePolicy:
    """Keep lane and speed level (meta-action 1) — the egoistic do-nothing baseline."""

    name = "idle"

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        return [IDLE] * len(rows)


class RandomPolicy:
    """Uniformly random meta-actions, from its own seeded generator."""

    name = "random"

    def __init__(self, seed: int | None = None):
        self.rng = np.random.default_rng(seed)

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        return [int(a) for a in self.rng.integers(0, N_ACTIONS, size=len(rows))]


class CooperativePolicy:
    """The hand-written altruistic formation the paper's agents learn
    (docs/paper.md, "The paper").

    While the mission vehicle has not merged: the AV nearest behind it (the *guide AV*)
    decelerates and so slows the vehicles behind it; the AVs ahead of it accelerate to
    open the gap, as long as their own gap ahead allows (``headway_s`` plus a term for
    closing speed; ``open_headway_s``, default the same); AVs further back only keep a
    safe distance. An autonomous mission
    vehicle changes left as soon as the gaps in the main lane are safe. Once the mission
    vehicle has merged, every AV returns to the middle speed level.

    ``sight_m = (behind, ahead)`` limits the formation to what each AV's frame shows: an
    AV counts the mission vehicle only while it lies between ``behind`` metres behind and
    ``ahead`` metres ahead of it (along ``s``), and the guide is the nearest AV behind the
    mission among those; an AV that does not see it drives as after the merge (middle
    level, safe distance). Every AV between a guide and the mission is then in the guide's
    frame too, so each role is a function of what the AV's VelocityMap draws
    (``cooperative_view``, a teacher a network can copy from its own view).
    """

    name = "cooperative"

    # headway 0.5 s: the platoon drives 0.66 s apart; with 1 s the AVs ahead would brake at
    # t = 0 instead of opening the gap (measured: 8 % merged on merge_paper, docs/scenario.md)
    def __init__(
        self,
        headway_s: float = 0.5,
        middle_level: int = 1,
        open_headway_s: float | None = None,
        sight_m: tuple[float, float] | None = None,
    ):
        self.headway_s = headway_s
        self.middle_level = middle_level
        # the headway the AVs ahead of the mission keep while they open its gap
        self.open_headway_s = headway_s if open_headway_s is None else open_headway_s
        self.sight_m = None if sight_m is None else (float(sight_m[0]), float(sight_m[1]))

    def counts(self, snap: Snapshot, row: int, s_m: float) -> bool:
        """Whether the AV ``row`` counts the mission vehicle at ``s_m`` (always, unsighted)."""
        if self.sight_m is None:
            return True
        behind, ahead = self.sight_m
        return bool(-behind <= s_m - snap.s[row] <= ahead)

    def guide_among(
        self, snap: Snapshot, rows: list[int], s_m: float | None
    ) -> tuple[dict[int, bool], int | None]:
        """``(sees, guide)``: whether each of ``rows`` counts the mission vehicle at ``s_m``
        (None: no mission, none does), and the guide AV, the nearest behind it among those
        that count it (None when there is none)."""
        sees = {r: s_m is not None and self.counts(snap, r, s_m) for r in rows}
        behind = [r for r in rows if sees[r] and snap.s[r] < s_m]
        return sees, max(behind, key=lambda r: snap.s[r]) if behind else None

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        levels = levels if levels is not None else [self.middle_level] * len(rows)
        mission = np.flatnonzero(snap.role == MISSION)
        s_m = snap.s[mission[0]] if len(mission) else None
        sees, guide = self.guide_among(snap, rows, s_m)
        actions = []
        for r, level in zip(rows, levels, strict=True):
            safe = gap_allows(snap, r, self.headway_s)
            if snap.role[r] == MISSION and not snap.on_main[r]:
                a = mission_merge_action(snap, r, safe)
            elif s_m is None or snap.mission_merged or not sees[r]:
                a = toward_level(level, self.middle_level, safe)
            elif r == guide:
                a = DECELERATE
            elif snap.role[r] == MISSION:
                a = IDLE if safe else DECELERATE
            elif snap.s[r] > s_m:
                if self.open_headway_s != self.headway_s:
                    safe = gap_allows(snap, r, self.open_headway_s)
                a = ACCELERATE if safe else DECELERATE
            else:
                a = IDLE if safe else DECELERATE
            actions.append(int(a))
        return actions


class TightCooperativePolicy(CooperativePolicy):
    """The formation whose AVs ahead of the mission close up to
    :data:`TIGHT_OPEN_HEADWAY_S` (0.2 s) to open its gap, the rest as
    :class:`CooperativePolicy`. It merges where the formation does not when the mission
    vehicle arrives off its slot (docs/scenario.md, "The tight formation")."""

    name = "cooperative_tight"

    def __init__(self, headway_s: float = 0.5, middle_level: int = 1):
        super().__init__(headway_s, middle_level, open_headway_s=TIGHT_OPEN_HEADWAY_S)


class ViewCooperativePolicy(CooperativePolicy):
    """The formation limited to each AV's frame (``sight_m``, default
    :data:`VIEW_SIGHT_M`, the default VelocityMap's): see :class:`CooperativePolicy`."""

    name = "cooperative_view"

    def __init__(
        self,
        headway_s: float = 0.5,
        middle_level: int = 1,
        sight_m: tuple[float, float] | None = None,
    ):
        super().__init__(headway_s, middle_level, sight_m=sight_m or VIEW_SIGHT_M)


class CarefulPolicy:
    """A careful driver that does not cooperate: brake (DECELERATE) when the gap to the
    vehicle ahead falls below ``headway_s`` · speed + 2 · closing speed + 2 m, else move
    towards the middle speed level (25 m/s) and hold it. The scenario probes' "other AVs".
    An autonomous mission vehicle merges as in the cooperative formation
    (:func:`mission_merge_action`)."""

    name = "careful"

    def __init__(self, headway_s: float = 1.0, middle_level: int = 1):
        self.headway_s = headway_s
        self.middle_level = middle_level

    def action(self, snap: Snapshot, row: int, level: int) -> int:
        safe = keeps_distance(snap, row, self.headway_s)
        if snap.role[row] == MISSION and not snap.on_main[row]:  # an autonomous mission vehicle
            return mission_merge_action(snap, row, safe)
        return toward_level(level, self.middle_level, safe)

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        levels = levels if levels is not None else [self.middle_level] * len(rows)
        return [int(self.action(snap, r, lv)) for r, lv in zip(rows, levels, strict=True)]


class SingleYieldPolicy(CarefulPolicy):
    """One AV (the ``k``-th agent, ``av_k``) only decelerates until the mission vehicle has
    merged; every other AV is a :class:`CarefulPolicy` driver. The premise probe: one
    yielding AV should not be enough for the mission vehicle to merge."""

    def __init__(self, k: int, headway_s: float = 1.0, middle_level: int = 1):
        super().__init__(headway_s, middle_level)
        self.k = int(k)
        self.name = f"yield_{self.k}"

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        actions = super().__call__(snap, rows, levels)
        if not snap.mission_merged and self.k < len(rows):
            actions[self.k] = int(DECELERATE)
        return actions


class PlanPolicy:
    """One fixed cooperative plan, a member of the family the merge search tries
    (:mod:`symco_sumo.search`): agent ``guide`` (``av_<guide>``, front to back)
    decelerates from simulation time ``start_s`` on until the mission vehicle has merged;
    ``behind``: which AVs behind the guide decelerate with it (``keep``: none, ``next``:
    the one just behind, ``all``); ``ahead``: what the AVs ahead of the mission vehicle do
    (``accelerate`` while their gap allows, as the formation does; ``idle``: hold the
    middle speed; ``decelerate``: slow the vehicles ahead of the mission so it can pass
    them). Every other AV holds the middle speed level, braking when its gap is short
    (``headway_s``), as every AV does once the mission vehicle has merged. Unlike
    :class:`CooperativePolicy`'s rear AVs, they return to the middle level after a brake.
    """

    BEHIND = ("keep", "next", "all")
    AHEAD = ("accelerate", "idle", "decelerate")

    def __init__(
        self,
        guide: int,
        start_s: float = 0.0,
        behind: str = "keep",
        ahead: str = "accelerate",
        headway_s: float = 0.5,
        middle_level: int = 1,
    ):
        from symco_sumo.errors import ConfigError

        if behind not in self.BEHIND:
            raise ConfigError(
                f"PlanPolicy.behind: expected one of {', '.join(self.BEHIND)}, got {behind!r}"
            )
        if ahead not in self.AHEAD:
            raise ConfigError(
                f"PlanPolicy.ahead: expected one of {', '.join(self.AHEAD)}, got {ahead!r}"
            )
        self.guide, self.start_s, self.behind, self.ahead = (
            int(guide),
            float(start_s),
            behind,
            ahead,
        )
        self.headway_s, self.middle_level = headway_s, middle_level
        self.name = f"av_{self.guide}@{self.start_s:g}s,behind={behind},ahead={ahead}"

    def yields(self, i: int) -> bool:
        """Whether agent ``i`` (front to back) is one of the plan's decelerating AVs."""
        return (
            i == self.guide
            or (self.behind == "next" and i == self.guide + 1)
            or (self.behind == "all" and i > self.guide)
        )

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        levels = levels if levels is not None else [self.middle_level] * len(rows)
        mission = np.flatnonzero(snap.role == MISSION)
        s_m = float(snap.s[mission[0]]) if len(mission) else None
        mid = self.middle_level
        actions = []
        for i, (r, level) in enumerate(zip(rows, levels, strict=True)):
            safe = gap_allows(snap, r, self.headway_s)
            hold = toward_level(level, mid, safe)
            if snap.role[r] == MISSION and not snap.on_main[r]:
                a = mission_merge_action(snap, r, safe)
            elif s_m is None or snap.mission_merged or snap.role[r] == MISSION:
                a = hold
            elif self.yields(i) and snap.time_s >= self.start_s - 1e-6:
                a = DECELERATE
            elif snap.s[r] > s_m and self.ahead == "accelerate":
                a = ACCELERATE if safe else DECELERATE
            elif snap.s[r] > s_m and self.ahead == "decelerate":
                a = DECELERATE
            else:
                a = hold
            actions.append(int(a))
        return actions


PLAN_STARTS_S = (0.0, 1.0, 2.0, 3.0, 4.0, 6.0)  # [s] when a plan's guide may start to brake


def plan_family(n_avs: int, starts_s: tuple[float, ...] = PLAN_STARTS_S) -> list[PlanPolicy]:
    """Every :class:`PlanPolicy` over ``n_avs`` guides, the start times, ``behind`` and
    ``ahead``, in the order the merge search tries them: single guides and early starts
    first. A ``behind`` that names no AV (the last AV as guide) is left out: it repeats
    ``keep``."""
    return [
        PlanPolicy(g, t, behind, ahead)
        for behind in PlanPolicy.BEHIND
        for t in starts_s
        for g in range(n_avs)
        for ahead in PlanPolicy.AHEAD
        if behind == "keep" or g + 1 < n_avs
    ]


SPEED_ACTIONS = (ACCELERATE, IDLE, DECELERATE)


def speed_noise(rng: np.random.Generator, actions: list[int], epsilon: float) -> list[int]:
    """``actions`` with each one, with probability ``epsilon``, replaced by a random speed
    action (Accelerate, Idle or Decelerate; never a lane change). Two draws per call, in
    this order: the flips, then the replacements."""
    flip = rng.random(len(actions)) < epsilon
    noise = rng.choice(SPEED_ACTIONS, size=len(actions))
    return [int(n) if f else int(a) for a, f, n in zip(actions, flip, noise, strict=True)]


class PerturbedPolicy:
    """``base`` with noise: each AV's action is, with probability ``epsilon``, replaced by
    a random speed action (Accelerate, Idle or Decelerate; no lane change), from its own
    seeded generator. The merge search's random tries around the formation."""

    def __init__(self, base, epsilon: float, seed: int):
        self.base, self.epsilon = base, float(epsilon)
        self.rng = np.random.default_rng(seed)
        self.name = f"{base.name}+noise{self.epsilon:g}#{seed}"

    def __call__(
        self, snap: Snapshot, rows: list[int], levels: list[int] | None = None
    ) -> list[int]:
        return speed_noise(self.rng, self.base(snap, rows, levels), self.epsilon)


def make_policy(name: str, seed: int | None = None, sight_m: tuple[float, float] | None = None):
    """A scripted policy by name (``idle``, ``random``, ``cooperative``,
    ``cooperative_tight``, ``cooperative_view``, ``careful`` or ``yield_K``); ``sight_m``:
    ``cooperative_view``'s frame (behind, ahead) [m], default :data:`VIEW_SIGHT_M`."""
    from symco_sumo.errors import ConfigError

    if name == "idle":
        return IdlePolicy()
    if name == "random":
        return RandomPolicy(seed)
    if name == "cooperative":
        return CooperativePolicy()
    if name == "cooperative_tight":
        return TightCooperativePolicy()
    if name == "cooperative_view":
        return ViewCooperativePolicy(sight_m=sight_m)
    if name == "careful":
        return CarefulPolicy()
    if name.startswith("yield_") and name[6:].isdigit():
        return SingleYieldPolicy(int(name[6:]))
    raise ConfigError(f"policy: expected one of {', '.join(POLICIES)} or yield_K, got {name!r}")
