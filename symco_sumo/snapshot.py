"""The world as every consumer sees it: plain numpy arrays, no SUMO.

`symco_sumo.sim` reads SUMO once per policy step and fills a :class:`Snapshot`;
observations (`symco_sumo.observe`), rewards (`symco_sumo.reward`) and metrics
(`symco_sumo.metrics`) only ever read these arrays. The road geometry that the
layout channel and the Frenet frame need is a :class:`RoadGeometry`, built once per
network by `symco_sumo.sim.network`.

Frenet frame: ``s`` is the distance along the main road's reference line (the
through lane the platoon drives, upstream of the merge to the end of the road) and
``d`` is the signed lateral offset from it, positive to the left of the driving
direction. A vehicle on an on-ramp to the right of the highway has ``d < 0``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Vehicle roles, as stored in Snapshot.role (int8). The vType ids in routes/ carry the
# same names, so SUMO's FCD output is self-describing.
HV = 0
AV = 1
MISSION = 2
ROLE_NAMES = {HV: "HV", AV: "AV", MISSION: "mission"}


@dataclass(frozen=True)
class LaneStrip:
    """One lane's centre line in the Frenet frame, with its width."""

    lane_id: str
    s: np.ndarray  # [m] samples along the lane centre, increasing
    d: np.ndarray  # [m] lateral offset of the centre at each sample
    width_m: float
    is_main: bool  # a lane of the main road (not the ramp / acceleration lane)


@dataclass(frozen=True)
class RoadGeometry:
    """The road in the Frenet frame of its main reference line."""

    lanes: tuple[LaneStrip, ...]
    s_min: float  # [m] first s any lane reaches
    s_max: float  # [m] last s any lane reaches
    merge_s: float  # [m] where the ramp / acceleration lane first touches the main road
    merge_end_s: float  # [m] where the acceleration lane ends (== merge_s for a zipper)
    main_lane_width_m: float


@dataclass
class Snapshot:
    """All vehicles at one instant; every array has one row per vehicle (length N).

    Positions are the vehicle's *centre* (SUMO reports the front bumper; the backend
    converts), in world metres (x, y) and in the Frenet frame (s, d).
    """

    time_s: float
    ids: tuple[str, ...]
    role: np.ndarray  # int8, HV / AV / MISSION
    x: np.ndarray  # [m] world
    y: np.ndarray  # [m] world
    s: np.ndarray  # [m] Frenet longitudinal
    d: np.ndarray  # [m] Frenet lateral (+ left)
    speed: np.ndarray  # [m/s] scalar speed
    v_s: np.ndarray  # [m/s] Frenet longitudinal speed
    v_d: np.ndarray  # [m/s] Frenet lateral speed
    heading: np.ndarray  # [rad] yaw relative to the reference line (0 = along the road)
    accel: np.ndarray  # [m/s^2] SUMO's current acceleration
    length: np.ndarray  # [m]
    width: np.ndarray  # [m]
    max_accel_mps2: np.ndarray  # [m/s^2] its vType's accel (what speed mode 6 keeps to)
    max_decel_mps2: np.ndarray  # [m/s^2] its vType's decel
    on_main: np.ndarray  # bool: on a main-road lane downstream of the merge point
    lane_index: np.ndarray  # int16: SUMO lane index (0 = rightmost)
    collided: np.ndarray  # bool: involved in a collision since the previous snapshot
    odometer_m: np.ndarray  # [m] distance driven since departure (SUMO's odometer)
    prev_accel: np.ndarray  # [m/s^2] acceleration at the previous snapshot (own value if new)
    speed_level: np.ndarray  # int8: index into speed_levels_mps of a controlled vehicle, -1 else
    # [m/s] a controlled vehicle's target speed: its level's, capped at its lane's limit
    # (what SUMO is told to drive, sim/control.py); NaN else
    target_speed_mps: np.ndarray
    lane_changed: np.ndarray  # bool: its last meta-action requested a lane change
    # bool: a controlled vehicle's LANE_LEFT / LANE_RIGHT now would change lanes (a lane
    # there that does not end, not inside a junction: sim/control.py's rule); False else
    can_change_left: np.ndarray
    can_change_right: np.ndarray
    # int8: the highest speed level a controlled vehicle's Accelerate reaches under its
    # lane's limit (Controller.top_level); -1 else
    speed_level_top: np.ndarray
    speed_limit_mps: (
        np.ndarray
    )  # [m/s] a controlled vehicle's lane speed limit (SUMO's allowed speed); NaN else
    # Safety, humans and the mission vehicle only (NaN / 0 for AVs), read from SUMO: its SSM
    # device's extremes over the encounters active now (NaN: none, or the device is off;
    # symco_sumo.config.SafetyConfig) ...
    ssm_min_ttc_s: np.ndarray  # [s] time-to-collision
    ssm_max_drac_mps2: np.ndarray  # [m/s^2] deceleration rate to avoid a crash
    ssm_min_pet_s: np.ndarray  # [s] post-encroachment time
    time_loss_s: np.ndarray  # [s] SUMO's time loss since departure (against free flow)
    hard_brakes: np.ndarray  # int32: its hard-braking onsets this episode, every SUMO step
    mission_merged: bool = False  # the mission vehicle drives on a main lane past merge_s
    mission_present: bool = True  # the mission vehicle is in the simulation
    # the ramp joins the main road at its higher lane indices: merging is a LANE_RIGHT change
    ramp_left: bool = False
    # the sign of d towards higher lane indices (a LANE_LEFT change): +1, or -1 in a
    # left-hand-traffic network (SUMO's lefthand="true": lane 0 is the left one)
    left_d: float = 1.0
    extras: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.ids)

    def distances(self) -> np.ndarray:
        """(N, N) Euclidean distances [m] between vehicle centres, computed once per
        snapshot (perception and reward both need them). Read-only."""
        d = self.extras.get("_distances")
        if d is None:
            d = np.hypot(self.x[:, None] - self.x[None, :], self.y[:, None] - self.y[None, :])
            d.flags.writeable = False
            self.extras["_distances"] = d
        return d

    def index(self, vehicle_id: str) -> int:
        """Row of ``vehicle_id``; raises KeyError if it is not in this snapshot."""
        try:
            return self.ids.index(vehicle_id)
        except ValueError:
            raise KeyError(vehicle_id) from None

    @classmethod
    def from_rows(cls, time_s: float = 0.0, **columns) -> Snapshot:
        """Build a snapshot from per-vehicle lists; unspecified columns get defaults.

        Meant for tests and hand-made states: ``Snapshot.from_rows(ids=["a"], s=[10.0],
        role=[AV], ...)``. ``x``/``y`` default to ``s``/``d`` (a straight road), lengths
        to 5 m and widths to 1.8 m, accel / decel to 3 / 5 m/s² (routes/vtypes.add.xml's);
        no vehicle is controlled (``speed_level`` -1) and no lane has a limit
        (``speed_limit_mps`` inf).
        """
        ids = tuple(columns.pop("ids"))
        n = len(ids)

        def col(name, default, dtype=np.float64):
            value = columns.pop(name, None)
            if value is None:
                value = np.full(n, default)
            return np.asarray(value, dtype=dtype).reshape(n)

        s = col("s", 0.0)
        d = col("d", 0.0)
        speed = col("speed", 0.0)
        snap = cls(
            time_s=time_s,
            ids=ids,
            role=col("role", HV, np.int8),
            x=col("x", 0.0) if "x" in columns else s.copy(),
            y=col("y", 0.0) if "y" in columns else d.copy(),
            s=s,
            d=d,
            speed=speed,
            v_s=col("v_s", 0.0) if "v_s" in columns else speed.copy(),
            v_d=col("v_d", 0.0),
            heading=col("heading", 0.0),
            accel=col("accel", 0.0),
            length=col("length", 5.0),
            width=col("width", 1.8),
            max_accel_mps2=col("max_accel_mps2", 3.0),
            max_decel_mps2=col("max_decel_mps2", 5.0),
            on_main=col("on_main", True, bool),
            lane_index=col("lane_index", 0, np.int16),
            collided=col("collided", False, bool),
            odometer_m=col("odometer_m", 0.0),
            prev_accel=col("prev_accel", 0.0),
            speed_level=col("speed_level", -1, np.int8),
            target_speed_mps=col("target_speed_mps", np.nan),
            lane_changed=col("lane_changed", False, bool),
            can_change_left=col("can_change_left", False, bool),
            can_change_right=col("can_change_right", False, bool),
            speed_level_top=col("speed_level_top", 2, np.int8),
            speed_limit_mps=col("speed_limit_mps", np.inf),
            ssm_min_ttc_s=col("ssm_min_ttc_s", np.nan),
            ssm_max_drac_mps2=col("ssm_max_drac_mps2", np.nan),
            ssm_min_pet_s=col("ssm_min_pet_s", np.nan),
            time_loss_s=col("time_loss_s", np.nan),
            hard_brakes=col("hard_brakes", 0, np.int32),
            mission_merged=bool(columns.pop("mission_merged", False)),
            mission_present=bool(columns.pop("mission_present", True)),
            ramp_left=bool(columns.pop("ramp_left", False)),
            left_d=float(columns.pop("left_d", 1.0)),
        )
        if columns:
            raise TypeError(f"unknown snapshot columns: {sorted(columns)}")
        return snap
