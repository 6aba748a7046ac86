"""Start, step and close SUMO; read one :class:`Snapshot` per policy step.

This module and :mod:`symco_sumo.sim.control` are the only code that talks to SUMO.
``libsumo`` (default) runs SUMO in this process; it allows **one simulation per
process** (docs/paper.md, "SUMO facts"), so a second live libsumo backend raises
:class:`SimulationError` instead of silently sharing the first one's state. ``traci``
runs SUMO (or sumo-gui) as a subprocess over a socket and allows several.

Each episode is a fresh ``load`` of the network with that episode's route file and a
concrete ``--seed``: same seed, same episode.

Vehicle state is read once per policy step (after the last of its SUMO steps), never on
the steps in between, by one of two readers (``reader``):

- ``"calls"``: one in-process getter per attribute and vehicle. With libsumo a getter is
  a direct C++ call (≈ 0.2 µs), and this measured the cheapest way to read here;
- ``"subscription"``: one libsumo/TraCI *context subscription* anchored on the merge
  junction and covering the network, armed (begin/end) for the last SUMO step of each
  policy step: one subscribe and one ``getContextSubscriptionResults`` call per policy
  step. Over TraCI's socket, where every call is a round trip, this is the way.

``"auto"`` (default) picks calls for libsumo and the subscription for traci. Measured
(``scripts/bench_breakdown.py``, docs/performance.md): SUMO's 10 steps plus one read of
every vehicle cost 1.1× raw stepping with calls, 1.3× with the armed context
subscription (SUMO searches the whole range for the context), and 1.5–1.8× with
per-vehicle subscriptions, which SUMO evaluates on every 0.1 s step.
"""

from __future__ import annotations

import contextlib
import io
import itertools
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from symco_sumo.config import SafetyConfig
from symco_sumo.errors import SimulationError
from symco_sumo.sim.control import AV_SPEED_MODE, YIELDING_SPEED_MODE, Controller, check_action
from symco_sumo.sim.network import ZIPPER, NetworkInfo
from symco_sumo.sim.traffic import MISSION_ID
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot

_ACTIVE_LIBSUMO: list = []  # the one live libsumo backend of this process, if any
_FELL_BACK: list = []  # a backend of this process has fallen back to TraCI (warned once)
_LABELS = itertools.count()


def _sumo_module(backend: str):
    if backend == "libsumo":
        import libsumo

        return libsumo
    import traci

    return traci


def _role(vtype: str) -> int:
    if vtype.startswith("mission"):
        return MISSION
    if vtype == "AV":
        return AV
    return HV


def _require_display() -> None:
    """sumo-gui on Linux/BSD draws through X11 or Wayland. Without a display it dies at
    start-up, and TraCI notices only after its connection retries run out; say so at
    once instead."""
    import sys

    if not sys.platform.startswith(("linux", "freebsd", "openbsd", "netbsd", "dragonfly")):
        return  # macOS and Windows have their own window systems
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise SimulationError(
            "sumo-gui needs a display: DISPLAY is not set "
            "(run headless without --gui, or under xvfb-run)"
        )


class SumoBackend:
    """One SUMO simulation that is reloaded for every episode.

    It also sends the learning vehicles' meta-actions (:meth:`take_control`,
    :meth:`apply`) through its :class:`~symco_sumo.sim.control.Controller`, whose speed
    levels ``speed_levels_mps`` they move between.
    """

    def __init__(
        self,
        info: NetworkInfo,
        *,
        vtypes: Path,
        more_vtypes: tuple[Path, ...] = (),
        step_length_s: float = 0.1,
        backend: str = "libsumo",
        gui: bool = False,
        extra_routes: Path | None = None,
        fcd_period_s: float = 0.1,
        reader: str = "auto",
        speed_levels_mps: tuple[float, ...] = (15.0, 25.0, 35.0),
        hold_s: float = 1.0,
        safety: SafetyConfig | None = None,
    ):
        self.info = info
        # SUMO's SSM device (TTC, DRAC, PET) and the hard-braking count; None: neither
        self.safety = safety
        # where the SSM device writes its conflicts (None: nowhere; the metrics read the device)
        self.ssm_file: Path | None = None
        self._ssm_ids: tuple[str, ...] = ()  # the vehicles that carry it this episode
        self.controller = Controller(
            tuple(speed_levels_mps), frozenset(info.dead_end_lanes), hold_s=hold_s
        )
        self.vtypes = Path(vtypes)
        self.more_vtypes = tuple(Path(p) for p in more_vtypes)  # e.g. the demand mode's drivers
        self.step_length_s = step_length_s
        self.backend = backend
        self.gui = gui
        self.extra_routes = Path(extra_routes) if extra_routes else None
        self.fcd_period_s = fcd_period_s
        self._mod = _sumo_module(backend)
        self._conn: Any = None  # libsumo module or a traci Connection
        self._label: str | None = None
        self._static_ids: tuple[str, ...] | None = None
        # role, length, width, max accel, max decel per row of _static_ids
        self._static_cols: tuple[np.ndarray, ...] | None = None
        self._mission_row: int | None = None  # row of the mission vehicle in _static_ids
        self._collided: set[str] = set()
        self.collisions: list[tuple[str, str]] = []
        self._reader_auto = reader == "auto"
        self.reader = reader
        self._set_module(backend)
        self._armed = False
        self._type_cache: dict[str, tuple] = {}
        self._vtype: dict[str, str] = {}  # vehicle id -> vType id, this episode
        # a context subscription anchored on the merge junction reaches every vehicle
        self._anchor: str | None = None
        self._ctx_range = info.frame.length + 1000.0
        self._last_accel: dict[str, float] = {}  # acceleration at the previous snapshot
        self._last_snapshot: Snapshot | None = None
        self._braking: set[str] = set()  # vehicles braking beyond the threshold on the last step
        self._hard_brakes: dict[str, int] = {}  # vehicle id -> hard-braking onsets this episode

    def _set_module(self, backend: str) -> None:
        self.backend = backend
        self._mod = _sumo_module(backend)
        m = self._mod if backend == "libsumo" else self._mod.constants
        self._const = m
        self._vars = (
            m.VAR_POSITION,
            m.VAR_ANGLE,
            m.VAR_SPEED,
            m.VAR_ACCELERATION,
            m.VAR_LANE_ID,
            m.VAR_LANE_INDEX,
            m.VAR_DISTANCE,
            m.VAR_TYPE,
        )
        # "auto": getter calls in process (libsumo), one subscription over a socket (traci)
        if self._reader_auto:
            self.reader = "calls" if backend == "libsumo" else "subscription"

    def _fall_back_to_traci(self) -> None:
        """libsumo runs one simulation per process: a second one open at the same time
        (a Gymnasium checker's second env, a DummyVecEnv, an in-process eval env) runs
        SUMO over TraCI instead, the same simulation through a socket. Warned once per
        process."""
        import warnings

        if not _FELL_BACK:
            warnings.warn(
                "libsumo runs one simulation per process and one is already open here: this "
                "environment runs SUMO over TraCI instead (the same episodes, slower per step); for "
                "speed give each environment its own process (SubprocVecEnv, AsyncVectorEnv)",
                RuntimeWarning,
                stacklevel=4,
            )
            _FELL_BACK.append(True)
        self._set_module("traci")

    def use_network(self, info: NetworkInfo, extra_routes: Path | None = None) -> None:
        """Run the next episodes on another analysed network (a pool's draw): the next
        :meth:`reset` loads it into the same SUMO. The same network again changes nothing."""
        if info is self.info:
            return
        self.info = info
        self.extra_routes = Path(extra_routes) if extra_routes else None
        levels, hold = self.controller.speed_levels_mps, self.controller.hold_s
        self.controller = Controller(levels, frozenset(info.dead_end_lanes), hold_s=hold)
        self._anchor = None  # the merge junction of the new network
        self._ctx_range = info.frame.length + 1000.0

    # ------------------------------------------------------------------ lifecycle
    def _args(self, seed: int, routes: Path, fcd_path: Path | None) -> list[str]:
        """SUMO's command line for one episode."""
        route_files = [str(routes)] + ([str(self.extra_routes)] if self.extra_routes else [])
        args = [
            "-n",
            str(self.info.net_path),
            "-a",
            ",".join(str(p) for p in (self.vtypes, *self.more_vtypes)),
            "-r",
            ",".join(route_files),
            "--step-length",
            f"{self.step_length_s}",
            "--seed",
            str(int(seed)),
            "--begin",
            "0",
            # A stuck mission vehicle must stay stuck (merge failed), not teleport away.
            "--time-to-teleport",
            "-1",
            # Physical contact ends an episode: report it, keep vehicles in place.
            "--collision.action",
            "warn",
            "--collision.check-junctions",
            "true",
            "--collision.mingap-factor",
            "0",
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--duration-log.disable",
            "true",
            "--xml-validation",
            "never",
        ]
        if fcd_path is not None:
            args += [
                "--fcd-output",
                str(fcd_path),
                "--device.fcd.period",
                f"{self.fcd_period_s}",
                "--fcd-output.acceleration",
                "true",
            ]
            tabular = next(
                (f for f in ("csv", "parquet") if fcd_path.name.split(".")[1:2] == [f]), None
            )
            if tabular:
                # SUMO's tabular output (SUMO 1.24+; the file's own suffix is .part): columns
                # named as the XML attributes (time, id, x, ...), comma-separated
                args += [
                    "--output.format",
                    tabular,
                    "--output.column-header",
                    "plain",
                    "--output.column-separator",
                    ",",
                ]
        if self._ssm_ids:
            args += self._ssm_args()
        return args

    def _ssm_args(self) -> list[str]:
        """SUMO's SSM device (a passive device: the traffic is the same with it or without;
        the route file equips the vehicles, sim/traffic.write_routes): TTC, DRAC and PET at
        SUMO's thresholds; its conflict file ``ssm_file`` (None: discarded, the metrics read
        the device itself)."""
        cfg = self.safety
        assert cfg is not None  # only called with safety metrics on
        return [
            "--device.ssm.measures",
            "TTC DRAC PET",
            "--device.ssm.thresholds",
            f"{cfg.ttc_threshold_s:g} {cfg.drac_threshold_mps2:g} {cfg.pet_threshold_s:g}",
            "--device.ssm.range",
            f"{cfg.ssm_range_m:g}",
            "--device.ssm.file",
            str(self.ssm_file) if self.ssm_file is not None else os.devnull,
        ]

    def reset(
        self,
        seed: int,
        routes: Path,
        fcd_path: Path | None = None,
        ssm_ids: tuple[str, ...] = (),
    ) -> None:
        """Load a fresh episode: the network, ``routes`` and a concrete seed; ``ssm_ids``:
        the vehicles of ``routes`` that carry SUMO's SSM device (with ``safety``)."""
        self._ssm_ids = tuple(ssm_ids) if self.safety is not None and self.safety.ssm else ()
        args = self._args(seed, routes, fcd_path)
        try:
            if self._conn is None:
                self._start(args)
            else:
                self._conn.load(args)
        except SimulationError:
            raise
        except Exception as exc:
            self.close()
            raise SimulationError(
                f"SUMO could not load {self.info.net_path} with {routes}: {exc}"
            ) from None
        self._static_ids = None
        self._type_cache.clear()
        self._vtype.clear()
        if self._anchor is None:
            self._anchor = self._conn.edge.getFromJunction(self.info.merge_edge)
        if self.safety is not None and self.reader == "subscription":
            # every vehicle's acceleration on every SUMO step, for the hard-braking count: one
            # context subscription (anchored on the merge edge, not the junction whose context
            # the snapshot arms) read once per step, not a socket round trip per vehicle
            self._conn.edge.subscribeContext(
                self.info.merge_edge,
                self._const.CMD_GET_VEHICLE_VARIABLE,
                self._ctx_range,
                (self._const.VAR_ACCELERATION,),
            )
        self._collided.clear()
        self.collisions = []
        self._last_accel = {}
        self._last_snapshot = None
        self._braking.clear()
        self._hard_brakes.clear()
        self.controller.reset()
        self.advance(1)  # inserts the t = 0 vehicles

    def _start(self, args: list[str]) -> None:
        if self.gui:
            _require_display()  # before anything starts: fail fast, not after TraCI's retries
        import sumolib

        if self.backend == "libsumo" and _ACTIVE_LIBSUMO and _ACTIVE_LIBSUMO[0] is not self:
            self._fall_back_to_traci()
        if self.backend == "libsumo":
            binary = sumolib.checkBinary("sumo")
            self._mod.start([binary, *args])
            self._conn = self._mod
            _ACTIVE_LIBSUMO[:] = [self]
        else:
            binary = sumolib.checkBinary("sumo-gui" if self.gui else "sumo")
            self._label = f"symco-{os.getpid()}-{next(_LABELS)}"
            extra = ["--start", "--quit-on-end"] if self.gui else []
            # traci prints " Retrying in 1 seconds" while SUMO starts up: not the user's output
            with contextlib.redirect_stdout(io.StringIO()):
                self._mod.start([binary, *args, *extra], label=self._label)
            self._conn = self._mod.getConnection(self._label)

    def close(self) -> None:
        """End the simulation; safe to call twice."""
        if self._conn is None:
            return
        try:
            self._conn.close()
        except Exception:  # already closed by SUMO itself, e.g. after an error
            pass
        finally:
            self._conn = None
            if _ACTIVE_LIBSUMO and _ACTIVE_LIBSUMO[0] is self:
                _ACTIVE_LIBSUMO.clear()

    @property
    def is_open(self) -> bool:
        return self._conn is not None

    @property
    def conn(self):
        if self._conn is None:
            raise SimulationError("the simulation is closed; call reset() first")
        return self._conn

    # ------------------------------------------------------------------ control
    def take_control(self, vid: str, speed_mps: float) -> None:
        """Hand vehicle ``vid`` to the meta-actions (SUMO's safety checks off for it), at
        the speed level nearest ``speed_mps``; the current snapshot's control columns
        (``speed_level``, ``target_speed_mps``, ``can_change_left`` / ``_right``,
        ``speed_level_top``) are updated to say so."""
        ctl = self.controller
        gives_way = vid == MISSION_ID and self.info.ramp_kind == ZIPPER
        ctl.take_control(
            self.conn, vid, speed_mps, YIELDING_SPEED_MODE if gives_way else AV_SPEED_MODE
        )
        snap = self._last_snapshot
        if snap is not None and vid in snap.ids:
            row = snap.ids.index(vid)
            level = ctl.states[vid].level
            snap.speed_level[row] = level
            (
                snap.can_change_left[row],
                snap.can_change_right[row],
                snap.speed_level_top[row],
                snap.speed_limit_mps[row],
            ) = self._options(vid, self.conn.vehicle.getLaneID(vid))
            snap.target_speed_mps[row] = min(ctl.speed_levels_mps[level], snap.speed_limit_mps[row])

    def _options(self, vid: str, lane_id: str) -> tuple[bool, bool, int, float]:
        """What a controlled vehicle's meta-actions can do now: a change left, a change
        right (sim/control.py's rule), the top speed level under its lane's limit, and
        that limit [m/s]."""
        ctl = self.controller
        left, right = ctl.lane_targets(self.conn, lane_id)
        limit = self.conn.vehicle.getAllowedSpeed(vid)
        return left is not None, right is not None, ctl.top_level(limit), limit

    def apply(self, actions: dict[str, int]) -> None:
        """Send one meta-action per controlled vehicle (``0 .. N_ACTIONS-1``)."""
        conn = self.conn
        for vid, a in actions.items():
            self.controller.apply(conn, vid, check_action(vid, a))

    # ------------------------------------------------------------------ stepping
    def advance(self, substeps: int) -> set[str]:
        """Run ``substeps`` SUMO steps, stopping early after a collision.

        Returns the ids of vehicles that collided during these steps.
        """
        c = self.conn
        sim = c.simulation
        hit: set[str] = set()
        if self.reader == "subscription":
            self._arm(sim.getTime() + substeps * self.step_length_s)
        self._armed = True
        for _ in range(substeps):
            try:
                sim.step()
            except Exception as exc:  # libsumo / traci fatal errors: no half-run episode
                raise SimulationError(f"SUMO stopped at t={self._safe_time()} s: {exc}") from None
            if self.safety is not None:
                self._count_hard_braking()
            if sim.getCollidingVehiclesNumber():
                for col in sim.getCollisions():
                    hit.update((col.collider, col.victim))
                    self.collisions.append((col.collider, col.victim))
                self._armed = False  # stopped before the subscribed step: read by calls
                break
        self._collided |= hit
        return hit

    def _count_hard_braking(self) -> None:
        """After one SUMO step: count each vehicle's onsets of braking harder than the
        threshold (a step below ``-hard_braking_mps2`` after a step above it). Read on every
        SUMO step, not only on policy steps: a brake lasts less than a policy step."""
        assert self.safety is not None  # only called with safety metrics on
        limit = -self.safety.hard_braking_mps2
        if self.reader == "subscription":
            accel = self._const.VAR_ACCELERATION
            got = self.conn.edge.getContextSubscriptionResults(self.info.merge_edge)
            now = {vid for vid, r in got.items() if r[accel] < limit}
        else:
            v = self.conn.vehicle
            now = {vid for vid in v.getIDList() if v.getAcceleration(vid) < limit}
        for vid in now - self._braking:
            self._hard_brakes[vid] = self._hard_brakes.get(vid, 0) + 1
        self._braking = now

    def _safety_columns(self, ids, role) -> tuple[np.ndarray, ...]:
        """(min TTC [s], max DRAC [m/s²], min PET [s], time loss [s], hard brakes) per row,
        for the humans and the mission vehicle: SUMO's SSM device over its encounters active
        now (NaN: none, or it carries no device), its time loss since departure, and its
        hard-braking onsets this episode; NaN / 0 for AVs."""
        n = len(ids)
        ttc, drac, pet = (np.full(n, math.nan) for _ in range(3))
        loss = np.full(n, math.nan)
        brakes = np.zeros(n, np.int32)
        v = self.conn.vehicle
        equipped = self._ssm_ids
        for row in np.flatnonzero(role != AV).tolist():
            vid = ids[row]
            loss[row] = v.getTimeLoss(vid)
            brakes[row] = self._hard_brakes.get(vid, 0)
            if vid in equipped:
                for out, key in ((ttc, "minTTC"), (drac, "maxDRAC"), (pet, "minPET")):
                    value = v.getParameter(vid, f"device.ssm.{key}")
                    if value:
                        out[row] = float(value)
        return ttc, drac, pet, loss, brakes

    def _safe_time(self) -> str:
        try:
            return f"{self.time_s():.1f}"
        except Exception:
            return "?"

    def time_s(self) -> float:
        return float(self.conn.simulation.getTime())

    def _arm(self, t_end: float) -> None:
        """Subscribe (one context subscription on the merge junction, covering the whole
        network) for the single SUMO step that ends at ``t_end``: SUMO then collects the
        vehicle variables only when the policy reads them, not on the 9 steps between."""
        half = 0.5 * self.step_length_s
        self.conn.junction.subscribeContext(
            self._anchor,
            self._const.CMD_GET_VEHICLE_VARIABLE,
            self._ctx_range,
            self._vars,
            t_end - half,
            t_end + half,
        )

    def _read_calls(self) -> dict:
        """The subscribed variables by one getter call each, as a subscription-results dict
        (the subscription reader's fallback when a collision stopped the policy step before
        the subscribed step)."""
        v = self.conn.vehicle
        m = self._const
        return {
            vid: {
                m.VAR_POSITION: v.getPosition(vid),
                m.VAR_ANGLE: v.getAngle(vid),
                m.VAR_SPEED: v.getSpeed(vid),
                m.VAR_ACCELERATION: v.getAcceleration(vid),
                m.VAR_LANE_ID: v.getLaneID(vid),
                m.VAR_LANE_INDEX: v.getLaneIndex(vid),
                m.VAR_DISTANCE: v.getDistance(vid),
                m.VAR_TYPE: v.getTypeID(vid),
            }
            for vid in v.getIDList()
        }

    def _columns(self):
        """(ids, position (N, 2), angle, speed, acceleration, lane ids, lane index, odometer)
        of every vehicle, by the configured reader."""
        c = self.conn
        if self.reader == "calls":
            # in-process getters (libsumo): one comprehension per variable; the vType is
            # read only for vehicles not seen before (see snapshot())
            v = c.vehicle
            ids = v.getIDList()
            n = len(ids)
            return (
                ids,
                np.array([v.getPosition(x) for x in ids], float).reshape(n, 2),
                np.array([v.getAngle(x) for x in ids], float).reshape(n),
                np.array([v.getSpeed(x) for x in ids], float).reshape(n),
                np.array([v.getAcceleration(x) for x in ids], float).reshape(n),
                [v.getLaneID(x) for x in ids],
                np.array([v.getLaneIndex(x) for x in ids], np.int16).reshape(n),
                [v.getDistance(x) for x in ids],
            )
        m = self._const
        if self._armed:
            results = c.junction.getContextSubscriptionResults(self._anchor)
        else:
            results = self._read_calls()
        ids = tuple(results)
        n = len(ids)
        vals = list(results.values())
        for vid, r in zip(ids, vals, strict=True):  # the type comes with the subscription
            self._vtype.setdefault(vid, r[m.VAR_TYPE])
        return (
            ids,
            np.array([r[m.VAR_POSITION] for r in vals], float).reshape(n, 2),
            np.fromiter((r[m.VAR_ANGLE] for r in vals), float, n),
            np.fromiter((r[m.VAR_SPEED] for r in vals), float, n),
            np.fromiter((r[m.VAR_ACCELERATION] for r in vals), float, n),
            [r[m.VAR_LANE_ID] for r in vals],
            np.fromiter((r[m.VAR_LANE_INDEX] for r in vals), np.int16, n),
            [r[m.VAR_DISTANCE] for r in vals],
        )

    def _type_info(self, vtype: str) -> tuple:
        info = self._type_cache.get(vtype)
        if info is None:
            vt = self.conn.vehicletype
            info = self._type_cache[vtype] = (
                _role(vtype),
                vt.getLength(vtype),
                vt.getWidth(vtype),
                vt.getAccel(vtype),
                vt.getDecel(vtype),
            )
        return info

    def snapshot(self) -> Snapshot:
        """Read every vehicle once and map it into the Frenet frame.

        Called again at the same simulation time, it returns the same snapshot (so
        ``prev_accel`` always refers to the previous policy step)."""
        now = self.time_s()
        last = self._last_snapshot
        if last is not None and last.time_s == now:
            return last
        ids, pos, angle, speed, accel, lanes, lane_index, odometer = self._columns()
        n = len(ids)
        main_lanes = self.info.main_lanes_downstream
        on_main = np.fromiter((lane in main_lanes for lane in lanes), bool, n)
        last_accel = self._last_accel
        prev_accel = np.fromiter(
            (last_accel.get(vid, a) for vid, a in zip(ids, accel.tolist(), strict=True)), float, n
        )
        self._last_accel = dict(zip(ids, accel.tolist(), strict=True))
        states = self.controller.states
        levels_mps = self.controller.speed_levels_mps
        speed_level = np.fromiter((states[v].level if v in states else -1 for v in ids), np.int8, n)
        changed = np.fromiter((v in states and states[v].last_changed for v in ids), bool, n)
        can_left, can_right = np.zeros(n, bool), np.zeros(n, bool)
        top = np.full(n, -1, np.int8)
        limit = np.full(n, math.nan)
        for row, vid in enumerate(ids):
            if vid in states:
                can_left[row], can_right[row], top[row], limit[row] = self._options(vid, lanes[row])
        # the level's speed, capped at the lane's limit (what Controller._send drives); index -1: NaN
        target = np.fmin(np.append(np.asarray(levels_mps, float), math.nan)[speed_level], limit)
        if ids != self._static_ids:  # vehicles came or went: rebuild the static columns
            vtype = self._vtype
            for vid in ids:
                if vid not in vtype:
                    vtype[vid] = self.conn.vehicle.getTypeID(vid)
            static = [self._type_info(vtype[vid]) for vid in ids]
            self._static_cols = (
                np.array([s[0] for s in static], np.int8).reshape(n),
                np.array([s[1] for s in static], float).reshape(n),
                np.array([s[2] for s in static], float).reshape(n),
                np.array([s[3] for s in static], float).reshape(n),
                np.array([s[4] for s in static], float).reshape(n),
            )
            self._static_ids = ids
            mission_rows = np.flatnonzero(self._static_cols[0] == MISSION)
            self._mission_row = int(mission_rows[0]) if len(mission_rows) else None
        assert self._static_cols is not None  # built above on the first snapshot of an episode
        role, length, width, max_accel, max_decel = self._static_cols
        # SUMO: position = front bumper; angle in degrees, 0 = north, clockwise.
        heading_world = np.radians(90.0 - angle)
        cx = pos[:, 0] - 0.5 * length * np.cos(heading_world)
        cy = pos[:, 1] - 0.5 * length * np.sin(heading_world)
        if n:
            s, d, road_angle = self.info.frame.project(cx, cy)
        else:
            s = d = road_angle = np.empty(0)
        rel = (heading_world - road_angle + math.pi) % (2 * math.pi) - math.pi
        collided = (
            np.fromiter((vid in self._collided for vid in ids), bool, n)
            if self._collided
            else np.zeros(n, bool)
        )
        mission_present = self._mission_row is not None
        merged = bool(mission_present and on_main[self._mission_row])
        ttc, drac, pet, time_loss, hard_brakes = self._safety_columns(ids, role)
        snap = Snapshot(
            time_s=now,
            ids=ids,
            role=role,
            x=cx,
            y=cy,
            s=s,
            d=d,
            speed=speed,
            v_s=speed * np.cos(rel),
            v_d=speed * np.sin(rel),
            heading=rel,
            accel=accel,
            length=length.copy(),
            width=width.copy(),
            max_accel_mps2=max_accel.copy(),
            max_decel_mps2=max_decel.copy(),
            on_main=on_main,
            lane_index=lane_index,
            collided=collided,
            odometer_m=np.array(odometer, float).reshape(n),
            prev_accel=prev_accel,
            speed_level=speed_level,
            target_speed_mps=target,
            lane_changed=changed,
            can_change_left=can_left,
            can_change_right=can_right,
            speed_level_top=top,
            speed_limit_mps=limit,
            ssm_min_ttc_s=ttc,
            ssm_max_drac_mps2=drac,
            ssm_min_pet_s=pet,
            time_loss_s=time_loss,
            hard_brakes=hard_brakes,
            mission_merged=merged,
            mission_present=mission_present,
            ramp_left=self.info.ramp_side == "left",
            left_d=-1.0 if self.info.lefthand else 1.0,
        )
        self._last_snapshot = snap
        return snap

    def __del__(self):  # pragma: no cover - best effort at interpreter exit
        try:
            self.close()
        except Exception:
            pass
