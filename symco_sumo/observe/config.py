"""Typed, validated configuration of the observations.

Every config is a frozen dataclass checked on construction; an invalid value raises
:class:`~symco_sumo.errors.ConfigError` (a ``ValueError``) with the field and the
offending value in the message, so a typo in a run config fails
at start-up instead of producing a silently wrong observation.

Axis convention shared by every raster observation (VelocityMap and occupancy grid):
one frame is ``(C, H, W)`` with **H = longitudinal** (row index grows with Frenet ``s``,
row 0 is the rearmost edge of the frame) and **W = lateral** (column index grows with
Frenet ``d``, column 0 is the right-most edge, since ``d`` is positive to the left).
A stack of frames is ``(C, T, H, W)``, the layout ``torch.nn.Conv3d`` expects per
sample. Paper size: ``4 x 512 x 64`` per frame, as written in the paper, with the
512 pixels along the road.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, replace
from typing import Any, ClassVar, Literal

from symco_sumo.errors import ConfigError, is_int, is_real, must

_PIXEL_TOL = 1e-6  # how far length * resolution may be from an integer pixel count

#: Default log-map constants, see :class:`VelocityMapConfig`.
DEFAULT_V0_MPS = 1.0
DEFAULT_ALPHA = 1.0 / DEFAULT_V0_MPS
DEFAULT_ZERO_SPEED_MPS = 20.0
DEFAULT_BETA = 1.0 / math.log(DEFAULT_ALPHA * DEFAULT_ZERO_SPEED_MPS)


def _check_positive(name: str, value: float) -> None:
    must(is_real(value) and value > 0, name, "a finite number > 0", value)


def _check_non_negative(name: str, value: float) -> None:
    must(is_real(value) and value >= 0, name, "a finite number >= 0", value)


def _check_count(name: str, value: int, minimum: int = 1) -> None:
    must(is_int(value, numpy=False) and value >= minimum, name, f"an integer >= {minimum}", value)


def _pixels(name: str, extent_m: float, resolution: float) -> int:
    """Exact pixel count of ``extent_m`` at ``resolution``, as a Python int.

    The count stays a Python ``int`` on purpose: highway-env once cast grid sizes to
    ``uint8`` and wrapped 300 px silently to 44 px.
    """
    exact = extent_m * resolution
    count = int(round(exact))
    if abs(exact - count) > _PIXEL_TOL * max(1.0, exact) or count < 1:
        raise ConfigError(
            f"{name} x resolution must be a whole number of pixels >= 1, actual value: "
            f"{extent_m!r} x {resolution!r} = {exact!r}"
        )
    return count


@dataclass(frozen=True)
class VelocityMapConfig:
    """The VelocityMap of the paper: layout, AV, HV, mission [, attention] [, speed] channels.

    Pixel value of a vehicle (paper, VelocityMap equation)::

        Z = 1 - beta * log(alpha * |v|) * 1(|v| - v0),   clipped to [0, 1]

    with ``v = v_s[j] - v_s[ego]`` the longitudinal Frenet speed of vehicle j relative
    to the ego and ``1(x)`` the unit step (1 for x > 0). The defaults make the map
    continuous and span the speeds that matter on a merge:

    * ``v0 = 1 m/s``: a vehicle within 1 m/s of the ego moves with it (Z = 1);
    * ``alpha = 1 / v0``: then ``log(alpha * v0) = 0``, so Z has no jump at ``|v| = v0``;
    * ``beta = 1 / ln(20 alpha)`` ≈ 0.334: Z reaches 0 at ``|v| = 20 m/s``, the spread of
      the AV target speeds (15–35 m/s). Z(5 m/s) ≈ 0.46, Z(10 m/s) ≈ 0.23.

    ``value_map="linear"`` uses ``Z = clip(1 - |v| / linear_range_mps, 0, 1)`` instead.

    Every value above is relative to the ego, so the paper's map never shows how fast
    anyone drives, the ego included. ``speed_channel=True`` (not in the paper) adds one
    channel, after attention, where every drawn vehicle, the ego too, has its own
    longitudinal Frenet speed ``clip(v_s / speed_range_mps, vehicle_floor, 1)``: 30 m/s is
    0.75 at the default 40 m/s, and a stopped vehicle keeps the floor, so it does not vanish.

    ``mission_beacon_m > 0`` (not in the paper) adds one channel, last, that marks where
    the mission vehicle is when the frame cannot show it: one pixel at its centre, moved
    to the nearest pixel of the frame when it lies outside (ahead, behind, or beside on a
    ramp far to the side), with the value ``max(vehicle_floor, 1 - |s_m - s_ego| /
    mission_beacon_m)``; not drawn beyond ``mission_beacon_m`` along the road, when the
    ego does not know of it (V2V) or when the ego is the mission vehicle. ``av_beacon=True``
    adds one more, after it, that marks the AVs of the AV channel the same way (each at
    its clipped centre, the nearest one's value where two share a pixel), so that an AV
    can tell whether another one lies between it and a mission vehicle beyond its frame.
    ``mission_role=True`` adds one more, last, uniform over the frame, that says where the
    ego stands towards the nearest mission vehicle it knows of within ``mission_beacon_m``
    until that has merged (:data:`~symco_sumo.observe.velocity_map.ROLE_VALUES`): 1 when no
    other vehicle of the AV channel lies between them along the road (the *guide*), 0.25
    behind such a one, 0.5 ahead of the mission vehicle, 0 with none known, after the merge
    or as the mission vehicle. The same fact the beacons hold, said in every pixel rather
    than by where two beacon pixels lie.

    A vehicle 20 m/s faster than the ego would get Z = 0 and vanish from the image, so
    values drawn in the vehicle channels are raised to ``vehicle_floor`` (default 1/255:
    the smallest value that survives the ``uint8`` quantisation as 1, not 0). Presence
    is therefore never lost; speed resolution below the floor is.

    Frame geometry: ``length_m`` along the road (H pixels) by ``width_m`` across it
    (W pixels) at ``resolution_px_per_m``, ``behind_fraction`` of the length behind the
    ego's centre, centred laterally on the ego's ``d``.

    Attributes:
        length_m: longitudinal extent of the frame [m].
        width_m: lateral extent of the frame [m].
        resolution_px_per_m: pixels per metre on both axes [px/m].
        behind_fraction: share of the length behind the ego's centre (paper: 30 %).
        attention_channel: add the ego-attention channel (the ego is then drawn there
            only, not in the AV channel). The paper's final model drops it.
        speed_channel: add the absolute-speed channel (not in the paper).
        speed_range_mps: the speed drawn as 1 in the speed channel [m/s].
        mission_beacon_m: reach of the mission-beacon channel along the road [m]; 0 (the
            default) leaves the channel out.
        av_beacon: add the AV-beacon channel (needs ``mission_beacon_m > 0``: its reach).
        mission_role: add the mission-role channel (needs ``mission_beacon_m > 0``).
        ramp_layout_value: layout value of the lanes that are not the main road's (the
            ramp, the acceleration lane) [-]; 1 = every lane alike (the paper). Below 1,
            one main lane beside its acceleration lane no longer looks like two main lanes.
        background_avs: the channel of the AVs that are not agents (demand mode's
            SUMO-driven AVs, ``bg_av_K``: a snapshot row with ``speed_level`` -1):
            ``"av"`` (default) with the agents, ``"hv"`` with the humans, so an agent can
            tell the AVs that drive its policy from those that do not. In platoon mode
            every AV is an agent and the two are the same map.
        alpha: log-map scale [s/m].
        beta: log-map gain [-].
        v0_mps: relative speed below which Z = 1 [m/s].
        value_map: ``"log"`` (paper) or ``"linear"``.
        linear_range_mps: relative speed at which the linear map reaches 0 [m/s].
        vehicle_floor: smallest value drawn for a present vehicle [-].
        dtype: observation dtype, ``"float32"`` in [0, 1] or ``"uint8"`` in [0, 255].
        history: number of frames stacked (paper: 10).
    """

    kind: ClassVar[str] = "velocity_map"  # the observer that takes this config

    length_m: float = 256.0
    width_m: float = 32.0
    resolution_px_per_m: float = 2.0
    behind_fraction: float = 0.3
    attention_channel: bool = False
    speed_channel: bool = False
    speed_range_mps: float = 40.0
    mission_beacon_m: float = 0.0
    av_beacon: bool = False
    mission_role: bool = False
    ramp_layout_value: float = 1.0
    background_avs: Literal["av", "hv"] = "av"
    alpha: float = DEFAULT_ALPHA
    beta: float = DEFAULT_BETA
    v0_mps: float = DEFAULT_V0_MPS
    value_map: Literal["log", "linear"] = "log"
    linear_range_mps: float = DEFAULT_ZERO_SPEED_MPS
    vehicle_floor: float = 1.0 / 255.0
    dtype: Literal["float32", "uint8"] = "float32"
    history: int = 10

    def __post_init__(self) -> None:
        _check_positive("length_m", self.length_m)
        _check_positive("width_m", self.width_m)
        _check_positive("resolution_px_per_m", self.resolution_px_per_m)
        _pixels("length_m", self.length_m, self.resolution_px_per_m)
        _pixels("width_m", self.width_m, self.resolution_px_per_m)
        if not (0.0 <= self.behind_fraction <= 1.0):
            raise ConfigError(
                f"behind_fraction must lie in [0, 1], actual value: {self.behind_fraction!r}"
            )
        if not isinstance(self.attention_channel, bool):
            raise ConfigError(
                f"attention_channel must be a bool, actual value: {self.attention_channel!r}"
            )
        if not isinstance(self.speed_channel, bool):
            raise ConfigError(f"speed_channel must be a bool, actual value: {self.speed_channel!r}")
        _check_positive("speed_range_mps", self.speed_range_mps)
        _check_non_negative("mission_beacon_m", self.mission_beacon_m)
        for name in ("av_beacon", "mission_role"):  # channels that take the beacon's reach
            flag = getattr(self, name)
            if not isinstance(flag, bool):
                raise ConfigError(f"{name} must be a bool, actual value: {flag!r}")
            if flag and not self.mission_beacon_m > 0:
                raise ConfigError(
                    f"{name} needs mission_beacon_m > 0 (its reach), actual value: "
                    f"{self.mission_beacon_m!r}"
                )
        if not (
            isinstance(self.ramp_layout_value, numbers.Real) and 0.0 < self.ramp_layout_value <= 1.0
        ):
            raise ConfigError(
                f"ramp_layout_value must lie in (0, 1], actual value: {self.ramp_layout_value!r}"
            )
        if self.background_avs not in ("av", "hv"):
            raise ConfigError(
                f"background_avs must be 'av' or 'hv', actual value: {self.background_avs!r}"
            )
        _check_positive("alpha", self.alpha)
        _check_non_negative("beta", self.beta)
        _check_non_negative("v0_mps", self.v0_mps)
        if self.value_map not in ("log", "linear"):
            raise ConfigError(
                f"value_map must be 'log' or 'linear', actual value: {self.value_map!r}"
            )
        _check_positive("linear_range_mps", self.linear_range_mps)
        if not (0.0 < self.vehicle_floor <= 1.0):
            raise ConfigError(
                f"vehicle_floor must lie in (0, 1], actual value: {self.vehicle_floor!r}"
            )
        if self.dtype not in ("float32", "uint8"):
            raise ConfigError(f"dtype must be 'float32' or 'uint8', actual value: {self.dtype!r}")
        _check_count("history", self.history)

    @property
    def length_px(self) -> int:
        """H: pixels along the road."""
        return _pixels("length_m", self.length_m, self.resolution_px_per_m)

    @property
    def width_px(self) -> int:
        """W: pixels across the road."""
        return _pixels("width_m", self.width_m, self.resolution_px_per_m)

    @property
    def behind_px(self) -> int:
        """Rows behind the ego's centre: ``round(behind_fraction * H)`` (half up)."""
        return int(math.floor(self.behind_fraction * self.length_px + 0.5))

    @property
    def sight_m(self) -> tuple[float, float]:
        """``(behind, ahead)`` [m]: how far the frame reaches behind and ahead of the ego's
        centre (``behind_fraction`` of ``length_m`` behind, the rest ahead)."""
        behind = self.behind_fraction * self.length_m
        return behind, self.length_m - behind

    @property
    def mission_sight_m(self) -> tuple[float, float]:
        """``(behind, ahead)`` [m] along the road within which the map tells where the
        mission vehicle is: the frame (:attr:`sight_m`), each side widened to
        ``mission_beacon_m`` when the beacon is on (the formation limited to this view,
        ``cooperative_view``, is then a teacher the map can be copied from)."""
        behind, ahead = self.sight_m
        reach = self.mission_beacon_m
        return max(behind, reach), max(ahead, reach)

    @property
    def beacon_channel(self) -> bool:
        """Whether the frame has the mission-beacon channel (``mission_beacon_m > 0``)."""
        return self.mission_beacon_m > 0

    @property
    def n_channels(self) -> int:
        """C: layout, AVs, HVs, mission, then attention, speed, the beacons and the mission
        role when enabled."""
        optional = (
            self.attention_channel,
            self.speed_channel,
            self.beacon_channel,
            self.av_beacon,
            self.mission_role,
        )
        return 4 + sum(optional)

    @property
    def frame_shape(self) -> tuple[int, int, int]:
        """``(C, H, W)`` of one frame."""
        return (self.n_channels, self.length_px, self.width_px)

    @property
    def stack_shape(self) -> tuple[int, int, int, int]:
        """``(C, T, H, W)`` of one observation."""
        return (self.n_channels, self.history, self.length_px, self.width_px)

    @classmethod
    def paper(cls, **overrides) -> VelocityMapConfig:
        """The paper's size: 512 x 64 px per channel (256 m x 32 m at 2 px/m), T = 10.

        The authors' code used 250 m at 2 px/m (500 px); 256 m gives the paper's 512.
        32 m across covers the main road and the ramp beside it at the merge.
        """
        base = cls(length_m=256.0, width_m=32.0, resolution_px_per_m=2.0)
        return replace(base, **overrides)

    @classmethod
    def cpu(cls, **overrides) -> VelocityMapConfig:
        """A CPU-trainable size: 64 x 16 px (128 m x 32 m at 0.5 px/m), T = 10.

        Same field of view laterally as the paper and half of it longitudinally (90 m
        ahead, 38 m behind), 32 x fewer pixels. A car is 2.5 x 1 px; a 4 m lane 2 px.
        """
        base = cls(length_m=128.0, width_m=32.0, resolution_px_per_m=0.5)
        return replace(base, **overrides)

    @classmethod
    def from_pixels(
        cls, length_px: int, width_px: int, resolution_px_per_m: float, **overrides
    ) -> VelocityMapConfig:
        """Build a config from pixel counts instead of metres."""
        _check_count("length_px", length_px)
        _check_count("width_px", width_px)
        _check_positive("resolution_px_per_m", resolution_px_per_m)
        return cls(
            length_m=length_px / resolution_px_per_m,
            width_m=width_px / resolution_px_per_m,
            resolution_px_per_m=resolution_px_per_m,
            **overrides,
        )


#: Feature names of the occupancy grid, in channel order (paper, Sec. state representations).
OCCUPANCY_FEATURES: tuple[str, ...] = ("p", "l", "d", "v_l", "v_d", "sin_h", "cos_h")


@dataclass(frozen=True)
class OccupancyGridConfig:
    """An ego-centred occupancy grid in the Frenet frame, features ``[p, l, d, v_l, v_d,
    sin δ, cos δ]`` per cell.

    Each visible vehicle (the ego included) marks the cell holding its centre; when two
    share a cell the one nearer the ego wins. Features of an occupied cell:

    * ``p`` = 1;
    * ``l`` = (s_j - s_ego) / max(ahead_m, behind_m), ``d`` = (d_j - d_ego) / lateral_m,
      both in [-1, 1] inside the grid;
    * ``v_l`` = (v_s[j] - v_s[ego]) / speed_range_mps, ``v_d`` = (v_d[j] - v_d[ego]) /
      lateral_speed_range_mps, clipped to [-1, 1];
    * ``sin δ``, ``cos δ`` of the heading relative to the reference line.

    Empty cells are all zero. Values lie in [-1, 1] (float32 only: they are signed).

    Attributes:
        cell_length_m: cell size along the road [m].
        cell_width_m: cell size across the road [m].
        ahead_m: extent ahead of the ego's centre [m].
        behind_m: extent behind the ego's centre [m].
        lateral_m: extent to each side of the ego's centre [m].
        speed_range_mps: relative longitudinal speed mapped to ±1 [m/s].
        lateral_speed_range_mps: relative lateral speed mapped to ±1 [m/s].
        include_ego: mark the ego's own cell.
        history: number of grids stacked (1: a single grid, as in highway-env).
    """

    kind: ClassVar[str] = "occupancy_grid"  # the observer that takes this config

    cell_length_m: float = 5.0
    cell_width_m: float = 2.0
    ahead_m: float = 70.0
    behind_m: float = 30.0
    lateral_m: float = 8.0
    speed_range_mps: float = 20.0
    lateral_speed_range_mps: float = 5.0
    include_ego: bool = True
    history: int = 1

    def __post_init__(self) -> None:
        _check_positive("cell_length_m", self.cell_length_m)
        _check_positive("cell_width_m", self.cell_width_m)
        _check_non_negative("ahead_m", self.ahead_m)
        _check_non_negative("behind_m", self.behind_m)
        _check_positive("lateral_m", self.lateral_m)
        if self.ahead_m + self.behind_m <= 0:
            raise ConfigError(
                f"ahead_m + behind_m must be > 0, actual value: {self.ahead_m + self.behind_m!r}"
            )
        _pixels("ahead_m + behind_m", self.ahead_m + self.behind_m, 1.0 / self.cell_length_m)
        _pixels("2 * lateral_m", 2.0 * self.lateral_m, 1.0 / self.cell_width_m)
        _check_positive("speed_range_mps", self.speed_range_mps)
        _check_positive("lateral_speed_range_mps", self.lateral_speed_range_mps)
        _check_count("history", self.history)

    @property
    def rows(self) -> int:
        """Hc: cells along the road."""
        return _pixels("ahead_m + behind_m", self.ahead_m + self.behind_m, 1.0 / self.cell_length_m)

    @property
    def cols(self) -> int:
        """Wc: cells across the road."""
        return _pixels("2 * lateral_m", 2.0 * self.lateral_m, 1.0 / self.cell_width_m)

    @property
    def n_features(self) -> int:
        """F = 7."""
        return len(OCCUPANCY_FEATURES)

    @property
    def frame_shape(self) -> tuple[int, int, int]:
        """``(F, Hc, Wc)`` of one grid."""
        return (self.n_features, self.rows, self.cols)

    @property
    def stack_shape(self) -> tuple[int, int, int, int]:
        """``(F, T, Hc, Wc)`` of one observation."""
        return (self.n_features, self.history, self.rows, self.cols)


#: Column names of the kinematics observation, in order.
KINEMATICS_FEATURES: tuple[str, ...] = (
    "present", "ds", "dd", "dv_s", "dv_d", "is_av", "is_hv", "is_mission",
)  # fmt: skip


@dataclass(frozen=True)
class KinematicsConfig:
    """A table of the nearest visible vehicles, one row each, shape ``(rows, 8)``.

    Columns ``[present, ds, dd, dv_s, dv_d, is_av, is_hv, is_mission]``: Frenet offsets
    and speeds relative to the ego, divided by the scales below and clipped to [-1, 1].
    With ``include_ego`` the first row is the ego itself, carrying what the relative rows
    cannot: ``dd`` = d_ego / lateral_scale_m (its offset from the main reference line,
    negative on the ramp), ``dv_s`` = v_s[ego] / ego_speed_scale_mps, ``dv_d`` =
    v_d[ego] / lateral_speed_scale_mps. The other rows are sorted nearest first (Euclidean
    distance in (s, d)); missing rows are zero.

    Attributes:
        vehicles_count: number of other vehicles listed (K).
        include_ego: prepend the ego's own row.
        distance_scale_m: ds mapped to ±1 [m].
        lateral_scale_m: dd mapped to ±1 [m].
        speed_scale_mps: dv_s mapped to ±1 [m/s].
        lateral_speed_scale_mps: dv_d mapped to ±1 [m/s].
        ego_speed_scale_mps: the ego's absolute v_s mapped to 1 [m/s].
    """

    kind: ClassVar[str] = "kinematics"  # the observer that takes this config

    vehicles_count: int = 15
    include_ego: bool = True
    distance_scale_m: float = 100.0
    lateral_scale_m: float = 10.0
    speed_scale_mps: float = 20.0
    lateral_speed_scale_mps: float = 5.0
    ego_speed_scale_mps: float = 40.0

    def __post_init__(self) -> None:
        _check_count("vehicles_count", self.vehicles_count, minimum=0)
        if self.vehicles_count + int(self.include_ego) < 1:
            raise ConfigError(
                "vehicles_count must be >= 1 when include_ego is False, actual value: "
                f"{self.vehicles_count!r}"
            )
        _check_positive("distance_scale_m", self.distance_scale_m)
        _check_positive("lateral_scale_m", self.lateral_scale_m)
        _check_positive("speed_scale_mps", self.speed_scale_mps)
        _check_positive("lateral_speed_scale_mps", self.lateral_speed_scale_mps)
        _check_positive("ego_speed_scale_mps", self.ego_speed_scale_mps)

    @property
    def shape(self) -> tuple[int, int]:
        """``(rows, 8)`` with rows = vehicles_count (+1 with the ego)."""
        return (self.vehicles_count + int(self.include_ego), len(KINEMATICS_FEATURES))


ObservationConfig = VelocityMapConfig | OccupancyGridConfig | KinematicsConfig
#: Observation kinds, each with its config class.
OBSERVATIONS: dict[str, type] = {
    c.kind: c for c in (VelocityMapConfig, OccupancyGridConfig, KinematicsConfig)
}
VELOCITY_MAP_PRESETS = ("cpu", "paper")


def observation_config(kind: str, preset: str | None = None, **fields: Any) -> ObservationConfig:
    """A validated observation config by kind (``velocity_map``, ``occupancy_grid``,
    ``kinematics``), from a VelocityMap ``preset`` (``cpu`` or ``paper``) and/or fields.

    Example:
        >>> observation_config("velocity_map", preset="cpu", dtype="uint8").stack_shape
        (4, 10, 64, 16)
    """
    if kind not in OBSERVATIONS:
        raise ConfigError(f"observation: expected one of {sorted(OBSERVATIONS)}, got {kind!r}")
    cls = OBSERVATIONS[kind]
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(fields) - known)
    if unknown:
        raise ConfigError(
            f"{cls.__name__}: unknown fields {unknown}; expected some of {sorted(known)}"
        )
    if preset is None:
        return cls(**fields)
    if cls is not VelocityMapConfig or preset not in VELOCITY_MAP_PRESETS:
        raise ConfigError(
            f"observation preset: expected one of {VELOCITY_MAP_PRESETS} (VelocityMap only), "
            f"got {preset!r} for {kind}"
        )
    return getattr(VelocityMapConfig, preset)(**fields)


def observation_to_dict(config: ObservationConfig) -> dict[str, Any]:
    """``{"kind": ..., **fields}``: the JSON form saved in run directories."""
    return {"kind": config.kind, **dataclasses.asdict(config)}


def observation_from_dict(data: dict[str, Any]) -> ObservationConfig:
    """Inverse of :func:`observation_to_dict`."""
    if not isinstance(data, dict) or "kind" not in data:
        raise ConfigError(f"observation: expected a dict with a 'kind', got {data!r}")
    fields = dict(data)
    return observation_config(fields.pop("kind"), **fields)
