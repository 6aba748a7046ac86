"""Meta-actions -> SUMO commands: where an AV's action reaches the simulation.

The five meta-actions of the paper (Toghi et al. 2021, Sec. V-A) are, in this order::

    0 LANE_LEFT   1 IDLE   2 LANE_RIGHT   3 ACCELERATE   4 DECELERATE

Accelerate / decelerate move the AV's *target speed* one level in
``speed_levels_mps`` (default 15 / 25 / 35 m/s, the authors' target-speed set), up to the
first level at or above the lane's limit (:meth:`Controller.top_level`); SUMO
then reaches it with the vType's acceleration limits (speed mode 6: max accel and max
decel respected, **safe-speed check off**, so an AV can rear-end). The speed sent is the
level's, capped at the AV's lane speed limit (``vehicle.getAllowedSpeed``, refreshed every
policy step): TraCI's ``setSpeed`` would otherwise drive past the limit that every SUMO
driver keeps, and on an 80 km/h road the 25 m/s level would run the AVs into the
22.2 m/s traffic ahead. Lane changes use
SUMO's ``changeLane`` with lane-change mode 0 (no autonomous changes, others not
respected when following the request), so an AV can cut in unsafely. A change towards a
lane that does not exist, or into a lane that ends (the acceleration lane), is no
change: the AV stays where it is, without error. The same rule
(:func:`lane_change_target`) fills the snapshot's ``can_change_left`` /
``can_change_right`` columns, from which the envs' action masks are made.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

LANE_LEFT, IDLE, LANE_RIGHT, ACCELERATE, DECELERATE = range(5)
ACTION_NAMES = ("lane_left", "idle", "lane_right", "accelerate", "decelerate")
N_ACTIONS = 5

# SUMO TraCI speed mode bits: 1 regard safe speed, 2 max accel, 4 max decel,
# 8 right of way at junctions, 16 brake hard for red lights. 6 = accel limits only.
AV_SPEED_MODE = 6
# An autonomous mission vehicle on a ramp that meets a main lane at a zipper junction keeps
# bit 8: it takes its turn there as a human driver would, instead of driving into the
# traffic with the right of way (its actions still set its speed).
YIELDING_SPEED_MODE = AV_SPEED_MODE | 8
# Lane-change mode 0: no strategic / cooperative / speed-gain / keep-right changes of
# SUMO's own, and TraCI requests carried out without respecting others' safe gaps.
AV_LANE_CHANGE_MODE = 0


def check_action(vid: str, action) -> int:
    """``action`` as an int, or a ValueError naming ``vid`` when it is not one of the
    meta-actions ``0 .. N_ACTIONS-1``."""
    scalar = bool(np.isscalar(action))  # a plain bool: numpy's TypeGuard narrows too far for int()
    if not (scalar and float(action) == int(action) and 0 <= int(action) < N_ACTIONS):
        raise ValueError(
            f"actions[{vid!r}]: expected an integer in 0..{N_ACTIONS - 1}, got {action!r}"
        )
    return int(action)


def lane_change_target(
    lane_id: str, lane_count: int, dead_end_lanes: frozenset[str], action: int
) -> int | None:
    """The lane index a ``LANE_LEFT`` / ``LANE_RIGHT`` request from ``lane_id`` goes to,
    or None when it is no change: inside a junction (``:`` lanes), past the edge's
    ``lane_count`` lanes, or into a lane that ends (``dead_end_lanes``)."""
    if not lane_id or lane_id.startswith(":"):
        return None
    edge, _, index = lane_id.rpartition("_")  # SUMO lane ids are <edge>_<index>
    target = int(index) + (1 if action == LANE_LEFT else -1)
    if not 0 <= target < lane_count or f"{edge}_{target}" in dead_end_lanes:
        return None
    return target


@dataclass
class AVState:
    """What the controller remembers of one AV between policy steps."""

    level: int
    lane_changes: int = 0
    last_changed: bool = False
    sent_mps: float = -1.0  # the speed last sent to SUMO (the level's, capped at the limit)


@dataclass
class Controller:
    """Applies meta-actions of the learning vehicles through a SUMO connection.

    The backend (:class:`symco_sumo.sim.backend.SumoBackend`) owns one and passes it its
    connection; each controlled vehicle's speed level and last lane change reach the
    consumers through the :class:`~symco_sumo.snapshot.Snapshot`.
    """

    speed_levels_mps: tuple[float, ...]
    dead_end_lanes: frozenset[str]
    hold_s: float = 1.0  # [s] how long SUMO keeps a lane-change request
    states: dict[str, AVState] = field(default_factory=dict)
    # lane id -> the lane indices a change left / right goes to (None: no change); the
    # network's, so fixed for the controller's life
    _targets: dict[str, tuple[int | None, int | None]] = field(default_factory=dict, repr=False)

    def take_control(
        self, conn, vid: str, speed_mps: float, speed_mode: int = AV_SPEED_MODE
    ) -> None:
        """Switch off SUMO's safety checks for ``vid`` (``speed_mode``: SUMO's speed-mode
        bits it keeps) and hold its current speed level."""
        conn.vehicle.setSpeedMode(vid, speed_mode)
        conn.vehicle.setLaneChangeMode(vid, AV_LANE_CHANGE_MODE)
        level = min(
            range(len(self.speed_levels_mps)),
            key=lambda i: abs(self.speed_levels_mps[i] - speed_mps),
        )
        limit = conn.vehicle.getAllowedSpeed(vid)
        self.states[vid] = AVState(min(level, self.top_level(limit)))
        self._send(conn, vid, self.states[vid], limit)

    def _send(self, conn, vid: str, st: AVState, limit_mps: float) -> None:
        """Command the level's speed, capped at the lane's speed limit ``limit_mps`` (sent
        when it changes)."""
        speed = min(self.speed_levels_mps[st.level], limit_mps)
        if speed != st.sent_mps:
            conn.vehicle.setSpeed(vid, speed)
            st.sent_mps = speed

    def top_level(self, limit_mps: float) -> int:
        """The highest speed level worth stepping up to under a speed limit of
        ``limit_mps``: the first level at or above it (every level past that one would
        drive the limit too), else the last."""
        levels = self.speed_levels_mps
        return next((i for i, v in enumerate(levels) if v >= limit_mps), len(levels) - 1)

    def reset(self) -> None:
        self.states.clear()

    def target_speed(self, vid: str) -> float:
        return self.speed_levels_mps[self.states[vid].level]

    def apply(self, conn, vid: str, action: int) -> None:
        """Send one meta-action of AV ``vid`` to SUMO.

        A speed step goes one level up or down, never past the lane limit's level
        (:meth:`top_level`): on an 80 km/h road the 25 and 35 m/s levels both drive
        22.2 m/s, so there 25 m/s is the top, and one Decelerate from it always slows down.
        """
        st = self.states[vid]
        st.last_changed = False
        action = int(action)
        limit = conn.vehicle.getAllowedSpeed(vid)  # read once: the step and the speed sent
        if action in (ACCELERATE, DECELERATE):
            top = self.top_level(limit)
            st.level = min(st.level, top)  # a lower limit ahead: the same speed, one level
            if action == ACCELERATE and st.level < top:
                st.level += 1
            elif action == DECELERATE and st.level > 0:
                st.level -= 1
        elif action in (LANE_LEFT, LANE_RIGHT):
            self._change_lane(conn, vid, st, action)
        elif action != IDLE:
            raise ValueError(f"action: expected an integer in 0..4, got {action}")
        self._send(conn, vid, st, limit)  # a new level, or a new lane's limit

    def lane_targets(self, conn, lane_id: str) -> tuple[int | None, int | None]:
        """Where a change left, and one right, from ``lane_id`` goes (a lane index), or
        None for no change (:func:`lane_change_target`); read from SUMO once per lane."""
        targets = self._targets.get(lane_id)
        if targets is None:
            count = (
                0
                if not lane_id or lane_id.startswith(":")
                else conn.edge.getLaneNumber(lane_id.rpartition("_")[0])
            )
            left, right = (
                lane_change_target(lane_id, count, self.dead_end_lanes, a)
                for a in (LANE_LEFT, LANE_RIGHT)
            )
            targets = self._targets[lane_id] = (left, right)
        return targets

    def _change_lane(self, conn, vid: str, st: AVState, action: int) -> None:
        """Request a change one lane left or right, when there is a lane to go to."""
        target = self.lane_targets(conn, conn.vehicle.getLaneID(vid))[
            0 if action == LANE_LEFT else 1
        ]
        if target is None:
            return
        conn.vehicle.changeLane(vid, target, self.hold_s)
        st.lane_changes += 1
        st.last_changed = True
