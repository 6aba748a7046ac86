"""Observations from a :class:`~symco_sumo.snapshot.Snapshot`: pure numpy, no SUMO.

Three observers share one interface, :class:`Observer`:

* :class:`VelocityMapObserver`: the paper's stack of VelocityMaps, ``(C, T, H, W)``
  (paper size ``(4, 10, 512, 64)``), float32 in [0, 1] or uint8 in [0, 255];
* :class:`OccupancyGridObserver`: a stack of Frenet occupancy grids ``(F, T, Hc, Wc)``,
  float32 in [-1, 1];
* :class:`KinematicsObserver`: the nearest visible vehicles as a ``(rows, 8)`` table,
  float32 in [-1, 1].

The environment builds one with :func:`make_observer`, calls ``reset`` at the start of an
episode and ``observe`` at every policy step. Both take the snapshot, the snapshot rows
of the agents and one visibility mask per agent, and return ``{row: observation}``.
Histories are kept per vehicle id (``snapshot.ids[row]``), so rows may change between
steps.

Example:
    >>> import numpy as np
    >>> from symco_sumo.snapshot import AV, LaneStrip, RoadGeometry, Snapshot
    >>> lane = LaneStrip("main_0", np.array([0.0, 1000.0]), np.zeros(2), 4.0, True)
    >>> road = RoadGeometry((lane,), 0.0, 1000.0, 300.0, 400.0, 4.0)
    >>> obs = make_observer("velocity_map", road, preset="cpu", history=4)
    >>> obs.space()
    Box(0.0, 1.0, (4, 4, 64, 16), float32)
    >>> snap = Snapshot.from_rows(ids=["av0"], s=[100.0], role=[AV], speed=[25.0])
    >>> obs.reset(snap, [0], [np.ones(1, bool)])[0].shape
    (4, 4, 64, 16)
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Callable, Sequence
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces

from symco_sumo.errors import ConfigError
from symco_sumo.observe.config import (
    KINEMATICS_FEATURES,
    OBSERVATIONS,
    OCCUPANCY_FEATURES,
    KinematicsConfig,
    ObservationConfig,
    OccupancyGridConfig,
    VelocityMapConfig,
    observation_config,
    observation_from_dict,
    observation_to_dict,
)
from symco_sumo.observe.occupancy import OccupancyGridRasterizer
from symco_sumo.observe.stack import FrameStack
from symco_sumo.observe.velocity_map import (
    CHANNEL_NAMES,
    VelocityMapRasterizer,
    _as_masks,
    channel_names,
    velocity_value,
)
from symco_sumo.snapshot import AV, HV, MISSION, RoadGeometry, Snapshot

__all__ = [
    "CHANNEL_NAMES",
    "channel_names",
    "KINEMATICS_FEATURES",
    "OCCUPANCY_FEATURES",
    "FrameStack",
    "KinematicsConfig",
    "KinematicsObserver",
    "OBSERVATIONS",
    "ObservationConfig",
    "Observer",
    "OccupancyGridConfig",
    "OccupancyGridObserver",
    "OccupancyGridRasterizer",
    "VelocityMapConfig",
    "VelocityMapObserver",
    "VelocityMapRasterizer",
    "make_observer",
    "observation_config",
    "observation_from_dict",
    "observation_to_dict",
    "velocity_value",
]

Masks = Sequence[np.ndarray] | np.ndarray | None


class Observer(abc.ABC):
    """What the environment needs from an observation."""

    name: ClassVar[str]

    @abc.abstractmethod
    def space(self, n: int | None = None) -> spaces.Box:
        """The exact space of one agent's observation, or of ``n`` stacked along axis 0."""

    @abc.abstractmethod
    def reset(
        self, snapshot: Snapshot, agent_rows: Sequence[int], visible_masks: Masks = None
    ) -> dict[int, np.ndarray]:
        """Start an episode: forget all histories, return ``{row: observation}``.

        Args:
            snapshot: the world at the start of the episode.
            agent_rows: snapshot rows of the agents.
            visible_masks: one bool mask of length N per agent (what it may see, e.g.
                the union of its allies' perception); None: everything is visible.
        """

    @abc.abstractmethod
    def observe(
        self, snapshot: Snapshot, agent_rows: Sequence[int], visible_masks: Masks = None
    ) -> dict[int, np.ndarray]:
        """One policy step: advance the histories, return ``{row: observation}``.

        An agent whose vehicle id was not seen since ``reset`` starts a fresh history.
        """

    def forget(self, vehicle_id: str) -> None:  # noqa: B027 - stateless observers keep nothing
        """Drop the history of a vehicle that left the episode."""

    @staticmethod
    def _batched(box: spaces.Box, n: int | None) -> spaces.Box:
        if n is None:
            return box
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"n must be an integer >= 1 or None, actual value: {n!r}")
        return spaces.Box(
            low=np.broadcast_to(box.low, (n, *box.shape)).copy(),
            high=np.broadcast_to(box.high, (n, *box.shape)).copy(),
            dtype=box.dtype,
        )


class _StackedRasterObserver(Observer):
    """A rasterizer's frames kept in one :class:`FrameStack` per vehicle id."""

    def __init__(
        self,
        rasterizer: VelocityMapRasterizer | OccupancyGridRasterizer,
        frame_shape: tuple[int, int, int],
        history: int,
        dtype: np.dtype,
        box: spaces.Box,
    ) -> None:
        self.rasterizer = rasterizer
        self._frame_shape = frame_shape
        self._history = history
        self._dtype = np.dtype(dtype)
        self._box = box
        self._stacks: dict[str, FrameStack] = {}
        self._spare: list[FrameStack] = []  # buffers of past episodes, reused
        self._scratch = np.empty((0, *frame_shape), dtype=np.float32)

    def space(self, n: int | None = None) -> spaces.Box:
        return self._batched(self._box, n)

    def _frames(self, snapshot: Snapshot, rows: Sequence[int], masks: Masks) -> np.ndarray:
        if self._scratch.shape[0] != len(rows):
            self._scratch = np.empty((len(rows), *self._frame_shape), dtype=np.float32)
        return self.rasterizer.render_batch(snapshot, rows, masks, out=self._scratch)

    def _new_stack(self) -> FrameStack:
        if self._spare:
            return self._spare.pop()
        return FrameStack(self._history, self._frame_shape, self._dtype)

    def reset(
        self, snapshot: Snapshot, agent_rows: Sequence[int], visible_masks: Masks = None
    ) -> dict[int, np.ndarray]:
        self._spare.extend(self._stacks.values())
        self._stacks.clear()
        return self.observe(snapshot, agent_rows, visible_masks)

    def observe(
        self, snapshot: Snapshot, agent_rows: Sequence[int], visible_masks: Masks = None
    ) -> dict[int, np.ndarray]:
        rows = [int(r) for r in agent_rows]
        frames = self._frames(snapshot, rows, visible_masks)
        result: dict[int, np.ndarray] = {}
        for k, row in enumerate(rows):
            vid = snapshot.ids[row]
            stack = self._stacks.get(vid)
            if stack is None:
                stack = self._stacks[vid] = self._new_stack()
                stack.reset(frames[k])
            else:
                stack.push(frames[k])
            result[row] = stack.stacked()
        return result

    def forget(self, vehicle_id: str) -> None:
        stack = self._stacks.pop(vehicle_id, None)
        if stack is not None:
            self._spare.append(stack)


class VelocityMapObserver(_StackedRasterObserver):
    """The paper's observation: the last T VelocityMaps, ``(C, T, H, W)``.

    Args:
        road: the network (its lanes make the layout channel).
        config: map geometry, value map, dtype and history.
    """

    name = "velocity_map"

    def __init__(self, road: RoadGeometry, config: VelocityMapConfig | None = None) -> None:
        self.config = config or VelocityMapConfig.paper()
        cfg = self.config
        box: spaces.Box
        if cfg.dtype == "uint8":
            box = spaces.Box(0, 255, cfg.stack_shape, dtype=np.uint8)
        else:
            box = spaces.Box(0.0, 1.0, cfg.stack_shape, dtype=np.float32)
        super().__init__(
            VelocityMapRasterizer(cfg, road), cfg.frame_shape, cfg.history, np.dtype(cfg.dtype), box
        )


class OccupancyGridObserver(_StackedRasterObserver):
    """A stack of Frenet occupancy grids, ``(F, T, Hc, Wc)``, float32 in [-1, 1].

    Args:
        road: the network (unused by the grid; kept for a uniform factory).
        config: cells, extents, normalisation and history.
    """

    name = "occupancy_grid"

    def __init__(
        self, road: RoadGeometry | None = None, config: OccupancyGridConfig | None = None
    ) -> None:
        self.config = config or OccupancyGridConfig()
        cfg = self.config
        box = spaces.Box(-1.0, 1.0, cfg.stack_shape, dtype=np.float32)
        super().__init__(
            OccupancyGridRasterizer(cfg, road),
            cfg.frame_shape,
            cfg.history,
            np.dtype(np.float32),
            box,
        )


class KinematicsObserver(Observer):
    """The nearest visible vehicles as a table, ``(rows, 8)`` float32 in [-1, 1].

    Columns and scaling are documented in :class:`KinematicsConfig`. It keeps no history.

    Args:
        road: unused; kept for a uniform factory.
        config: number of rows and scales.
    """

    name = "kinematics"

    def __init__(
        self, road: RoadGeometry | None = None, config: KinematicsConfig | None = None
    ) -> None:
        self.config = config or KinematicsConfig()
        self.road = road
        self._box = spaces.Box(-1.0, 1.0, self.config.shape, dtype=np.float32)

    def space(self, n: int | None = None) -> spaces.Box:
        return self._batched(self._box, n)

    def reset(
        self, snapshot: Snapshot, agent_rows: Sequence[int], visible_masks: Masks = None
    ) -> dict[int, np.ndarray]:
        return self.observe(snapshot, agent_rows, visible_masks)

    def observe(
        self, snapshot: Snapshot, agent_rows: Sequence[int], visible_masks: Masks = None
    ) -> dict[int, np.ndarray]:
        rows = [int(r) for r in agent_rows]
        table = self.table(snapshot, rows, visible_masks)
        return {row: table[k] for k, row in enumerate(rows)}

    def table(self, snap: Snapshot, rows: Sequence[int], visible_masks: Masks = None) -> np.ndarray:
        """Tables of all agents at once: float32 ``(A, rows, 8)``."""
        cfg = self.config
        n = len(snap)
        egos = np.asarray(rows, dtype=np.intp).reshape(-1)
        n_egos = egos.size
        visible = _as_masks(visible_masks, n_egos, n).copy()
        out = np.zeros((n_egos, *cfg.shape), dtype=np.float32)
        if n_egos == 0:
            return out
        ar = np.arange(n_egos)
        visible[ar, egos] = False
        role = snap.role

        def roles(j: np.ndarray) -> np.ndarray:
            r = role[j]
            return np.stack([r == AV, r == HV, r == MISSION], axis=-1)

        k0 = 0
        if cfg.include_ego:
            out[:, 0, 0] = 1.0
            out[:, 0, 2] = snap.d[egos] / cfg.lateral_scale_m
            out[:, 0, 3] = snap.v_s[egos] / cfg.ego_speed_scale_mps
            out[:, 0, 4] = snap.v_d[egos] / cfg.lateral_speed_scale_mps
            out[:, 0, 5:8] = roles(egos)
            k0 = 1
        k = min(cfg.vehicles_count, n)
        if k > 0:
            ds = snap.s[None, :] - snap.s[egos][:, None]
            dd = snap.d[None, :] - snap.d[egos][:, None]
            dist = np.where(visible, np.hypot(ds, dd), np.inf)
            order = np.argsort(dist, axis=1, kind="stable")[:, :k]
            present = np.isfinite(np.take_along_axis(dist, order, axis=1))
            block = out[:, k0 : k0 + k]
            block[..., 0] = present
            block[..., 1] = np.take_along_axis(ds, order, axis=1) / cfg.distance_scale_m
            block[..., 2] = np.take_along_axis(dd, order, axis=1) / cfg.lateral_scale_m
            block[..., 3] = (snap.v_s[order] - snap.v_s[egos][:, None]) / cfg.speed_scale_mps
            block[..., 4] = (
                snap.v_d[order] - snap.v_d[egos][:, None]
            ) / cfg.lateral_speed_scale_mps
            block[..., 5:8] = roles(order)
            block *= present[..., None]  # absent rows are all zero
        np.clip(out, -1.0, 1.0, out=out)
        return out


# name -> (observer class, taking (road, config); its config class)
_OBSERVERS: dict[str, tuple[Callable[[RoadGeometry, Any], Observer], type]] = {
    VelocityMapObserver.name: (VelocityMapObserver, VelocityMapConfig),
    OccupancyGridObserver.name: (OccupancyGridObserver, OccupancyGridConfig),
    KinematicsObserver.name: (KinematicsObserver, KinematicsConfig),
}


def make_observer(
    name: str | ObservationConfig,
    road: RoadGeometry,
    *,
    config: ObservationConfig | None = None,
    preset: str | None = None,
    **fields: Any,
) -> Observer:
    """Build an observer from its config (or by name).

    Args:
        name: a config (:data:`ObservationConfig`), or ``"velocity_map"``,
            ``"occupancy_grid"`` or ``"kinematics"``.
        road: the network geometry.
        config: a ready config of the matching type (fields then override it).
        preset: ``"paper"`` (default) or ``"cpu"``, VelocityMap only.
        **fields: config fields to override, e.g. ``history=4``.

    Returns:
        The observer.

    Raises:
        ConfigError: unknown name, preset or field, or a config of the wrong type.
    """
    if not isinstance(name, str):
        config, name = name, name.kind
    if name not in _OBSERVERS:
        raise ConfigError(f"observation: expected one of {sorted(_OBSERVERS)}, got {name!r}")
    cls, config_cls = _OBSERVERS[name]
    if config is not None and not isinstance(config, config_cls):
        raise ConfigError(
            f"{name} needs a {config_cls.__name__}, actual value: {type(config).__name__}"
        )
    if config is not None and preset is not None:
        raise ConfigError("give either config or preset, not both")
    if config is None:
        config = observation_config(name, preset, **fields)
    elif fields:
        config = observation_config(name, **(dataclasses.asdict(config) | fields))
    return cls(road, config)
