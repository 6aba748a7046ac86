"""The VelocityMap (paper, Sec. state representations) as a pure numpy rasterizer.

Frame geometry, in the Frenet frame of the main reference line (see
:mod:`symco_sumo.snapshot`):

* one frame is ``(C, H, W)``: H rows along the road (row index grows with ``s``), W
  columns across it (column index grows with ``d``, i.e. from the right edge to the
  left edge). ``plt.imshow(frame[c].T, origin="lower")`` shows the road driving to the
  right with the ramp below it;
* channels, in order: layout, AVs, HVs, mission, then attention, speed and the mission
  beacon when enabled (:func:`channel_names`);
* pixels lie on one global grid of pitch ``1 / resolution``: pixel ``k`` along ``s``
  covers ``[k, k + 1) / resolution`` metres. A frame is a window of that grid placed so
  that ``behind_px`` rows lie behind the ego's centre and the ego's ``d`` sits in the
  middle column boundary, both rounded to the nearest pixel. Snapping the window to the
  grid is what lets the layout be cropped by slicing from a canvas rasterized once per
  network, and keeps vehicles and layout exactly aligned; the price is that the ego's
  centre moves by up to half a pixel inside its frame;
* a pixel belongs to a footprint when its *centre* lies inside it (half-open), so a
  footprint exactly n pixels long covers exactly n pixels. A footprint thinner than one
  pixel still covers the pixel under its centre, so low resolutions never lose a vehicle;
* vehicles are axis-aligned ``length x width`` rectangles in (s, d): heading is ignored.
  At the yaw angles of a merge (a few degrees) the rotated footprint differs by less
  than a pixel at 2 px/m, and axis alignment keeps drawing to one slice per vehicle;
* a vehicle is drawn with the value :func:`velocity_value` of its longitudinal Frenet
  speed relative to the ego, raised to ``config.vehicle_floor``; overlapping vehicles in
  one channel keep the maximum. Vehicles partly outside the frame are clipped, vehicles
  wholly outside are dropped, vehicles whose visibility flag is False are not drawn;
* the layout is 1 on the main road's lanes and ``ramp_layout_value`` (1 by default, as
  in the paper) on the ramp and the acceleration lane;
* the ego is always drawn (an agent knows where it is): in the attention channel when
  enabled, otherwise in the AV channel, with value 1 (its relative speed is 0). An ego
  that is the mission vehicle is drawn in the mission channel too, so that it can tell.
  Other mission vehicles appear in the mission channel only;
* ``background_avs="hv"`` draws the AVs that are not agents (``speed_level`` -1) in the
  HV channel;
* the speed channel, when enabled, draws every vehicle of the other channels, the ego
  included, with its own speed ``clip(v_s / speed_range_mps, vehicle_floor, 1)``;
* the mission-beacon channel, when enabled (``mission_beacon_m > 0``), has one pixel per
  mission vehicle the ego knows of within ``mission_beacon_m`` along the road: the pixel
  under its centre, clipped into the frame on both axes, with the value
  ``max(vehicle_floor, 1 - |Δs| / mission_beacon_m)``. A mission vehicle ahead of the
  frame, or on a ramp beyond its side, still shows where and how far it is;
* the AV-beacon channel, when enabled (``av_beacon``), marks the other vehicles of the AV
  channel the same way (the nearest one's value where two share a pixel);
* the mission-role channel, when enabled (``mission_role``), is one value over the whole
  frame: the ego's place towards the nearest mission vehicle it knows of within
  ``mission_beacon_m``, while none has merged (:data:`ROLE_VALUES`). The *guide* is an
  ego behind it with no other vehicle of the AV channel it knows of in between; an ego
  ahead of it is an *opener*; one behind a guide a *follower*.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from symco_sumo.observe.config import VelocityMapConfig
from symco_sumo.observe.raster import Rasterizer
from symco_sumo.snapshot import AV, HV, MISSION, RoadGeometry, Snapshot

#: Channel indices of a frame.
LAYOUT_CHANNEL = 0
AV_CHANNEL = 1
HV_CHANNEL = 2
MISSION_CHANNEL = 3
ATTENTION_CHANNEL = 4
CHANNEL_NAMES = ("layout", "av", "hv", "mission", "attention")  # without speed and beacon
SPEED_CHANNEL_NAME = "speed"
BEACON_CHANNEL_NAME = "mission_beacon"
AV_BEACON_CHANNEL_NAME = "av_beacon"
ROLE_CHANNEL_NAME = "mission_role"
#: The channels, last in a frame, that mark places or roles rather than draw vehicles.
MARK_CHANNEL_NAMES = (BEACON_CHANNEL_NAME, AV_BEACON_CHANNEL_NAME, ROLE_CHANNEL_NAME)

#: The mission-role channel's value per role (none: no mission vehicle known within reach,
#: after the merge, or the ego is the mission vehicle).
ROLE_VALUES = {"none": 0.0, "follower": 0.25, "opener": 0.5, "guide": 1.0}

# Role (Snapshot.role) -> channel of a vehicle that is not the ego.
_ROLE_CHANNEL = np.zeros(max(HV, AV, MISSION) + 1, dtype=np.intp)
_ROLE_CHANNEL[HV] = HV_CHANNEL
_ROLE_CHANNEL[AV] = AV_CHANNEL
_ROLE_CHANNEL[MISSION] = MISSION_CHANNEL

# Pixels of canvas kept around the road on every side beyond one frame extent, so that
# a frame around any ego on the road is a plain slice of the canvas.
_CANVAS_PAD_PX = 2


def channel_names(config: VelocityMapConfig) -> tuple[str, ...]:
    """The names of a frame's channels, in order.

    Example:
        >>> channel_names(VelocityMapConfig(speed_channel=True, mission_beacon_m=512.0))
        ('layout', 'av', 'hv', 'mission', 'speed', 'mission_beacon')
    """
    names = CHANNEL_NAMES[: 5 if config.attention_channel else 4]
    names += (SPEED_CHANNEL_NAME,) if config.speed_channel else ()
    names += (BEACON_CHANNEL_NAME,) if config.beacon_channel else ()
    names += (AV_BEACON_CHANNEL_NAME,) if config.av_beacon else ()
    return names + ((ROLE_CHANNEL_NAME,) if config.mission_role else ())


def velocity_value(rel_speed: np.ndarray | float, config: VelocityMapConfig) -> np.ndarray:
    """Pixel value of a relative longitudinal speed, before the vehicle floor.

    ``"log"``: ``Z = 1 - beta * log(alpha * |v|) * 1(|v| - v0)``; ``"linear"``:
    ``Z = 1 - |v| / linear_range_mps``; both clipped to [0, 1].

    Args:
        rel_speed: ``v_s[j] - v_s[ego]`` [m/s], any shape.
        config: the map's constants.

    Returns:
        float64 array of the same shape, in [0, 1].

    Example:
        >>> cfg = VelocityMapConfig()
        >>> velocity_value([0.0, 1.0, 20.0, -40.0], cfg).round(3).tolist()
        [1.0, 1.0, 0.0, 0.0]
    """
    v = np.abs(np.asarray(rel_speed, dtype=np.float64))
    if config.value_map == "linear":
        z = 1.0 - v / config.linear_range_mps
    else:
        # The floor inside the log only keeps log(0) out of the masked-away branch.
        log_term = np.log(config.alpha * np.maximum(v, 1e-300))
        z = np.where(v > config.v0_mps, 1.0 - config.beta * log_term, 1.0)
    # ufuncs rather than np.clip: np.clip's Python wrapper costs more than the maths here.
    return np.minimum(np.maximum(z, 0.0, out=z), 1.0, out=z)


def _centre_rule(
    lo: np.ndarray, hi: np.ndarray, centre: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Global pixel range ``[start, stop)`` of intervals given in pixel units.

    A pixel k (centre k + 0.5) is covered when ``lo <= k + 0.5 < hi``; an interval that
    covers no centre gets the pixel under its centre.
    """
    start = np.ceil(lo - 0.5).astype(np.int64)
    stop = np.ceil(hi - 0.5).astype(np.int64)
    empty = stop <= start
    if empty.any():
        start = np.where(empty, np.floor(centre).astype(np.int64), start)
        stop = np.where(empty, start + 1, stop)
    return start, stop


def _as_masks(masks: Sequence[np.ndarray] | np.ndarray | None, n_egos: int, n: int) -> np.ndarray:
    """Visibility masks as one ``(A, N)`` bool array; ``None`` means all visible."""
    if masks is None:
        return np.ones((n_egos, n), dtype=bool)
    arr = np.asarray(masks, dtype=bool)
    if arr.shape != (n_egos, n):
        raise ValueError(
            f"visible masks must have shape (n_egos, N) = {(n_egos, n)}, actual shape: {arr.shape}"
        )
    return arr


class VelocityMapRasterizer(Rasterizer):
    """Draws VelocityMap frames around egos; the layout is rasterized once per network.

    Args:
        config: frame size, resolution and value map.
        road: the network in the Frenet frame; its lanes make the layout channel.

    Example:
        >>> from symco_sumo.snapshot import LaneStrip, RoadGeometry, Snapshot, AV
        >>> lane = LaneStrip("main_0", np.array([0.0, 1000.0]), np.zeros(2), 4.0, True)
        >>> road = RoadGeometry((lane,), 0.0, 1000.0, 300.0, 400.0, 4.0)
        >>> raster = VelocityMapRasterizer(VelocityMapConfig.cpu(), road)
        >>> snap = Snapshot.from_rows(ids=["a"], s=[100.0], role=[AV], speed=[25.0])
        >>> raster.render(snap, 0).shape
        (4, 64, 16)
    """

    def __init__(self, config: VelocityMapConfig, road: RoadGeometry) -> None:
        self.config = config
        self.road = road
        self._res = float(config.resolution_px_per_m)
        self._h = config.length_px
        self._w = config.width_px
        self._behind = config.behind_px
        self._half_w = self._w / 2.0
        self._self_channel = ATTENTION_CHANNEL if config.attention_channel else AV_CHANNEL
        names = channel_names(config)
        self._speed_channel = names.index(SPEED_CHANNEL_NAME) if config.speed_channel else None
        self._beacon_channel = names.index(BEACON_CHANNEL_NAME) if config.beacon_channel else None
        self._av_beacon_channel = names.index(AV_BEACON_CHANNEL_NAME) if config.av_beacon else None
        self._role_channel = names.index(ROLE_CHANNEL_NAME) if config.mission_role else None
        self._frame_shape = config.frame_shape
        # Frame origin = ego position (in px) minus this, per axis (s, d).
        self._origin_offset = np.array([[self._behind], [self._half_w]], dtype=np.float64)
        self._limits = np.array([[[self._h]], [[self._w]]], dtype=np.int64)
        self._build_canvas(road)

    # ------------------------------------------------------------------ layout canvas
    def _lane_rows(self, lane) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Global rows of a lane with its centre ``d`` and half-width in ``d`` at each."""
        s = np.asarray(lane.s, dtype=np.float64)
        d = np.asarray(lane.d, dtype=np.float64)
        if s.size < 2 or s[-1] <= s[0]:
            return None
        res = self._res
        rows = np.arange(np.ceil(s[0] * res - 0.5), np.floor(s[-1] * res - 0.5) + 1, dtype=np.int64)
        if rows.size == 0:
            return None
        s_centre = (rows + 0.5) / res
        d_centre = np.interp(s_centre, s, d)
        ds = np.diff(s)
        slope = np.diff(d) / np.where(ds > 0, ds, np.inf)
        seg = np.clip(np.searchsorted(s, s_centre, side="right") - 1, 0, slope.size - 1)
        # A lane's width is measured across the lane; where its centre line slants in
        # (s, d) (the ramp's curve) the same width spans more d at a fixed s.
        half = 0.5 * float(lane.width_m) * np.sqrt(1.0 + slope[seg] ** 2)
        return rows, d_centre, half

    def _build_canvas(self, road: RoadGeometry) -> None:
        res = self._res
        found = [(lane, self._lane_rows(lane)) for lane in road.lanes]
        lanes = [(lane, r) for lane, r in found if r is not None]
        if lanes:
            d_lo = min(float(np.min(dc - hw)) for _, (_, dc, hw) in lanes)
            d_hi = max(float(np.max(dc + hw)) for _, (_, dc, hw) in lanes)
        else:
            d_lo = d_hi = 0.0
        self._row0 = int(np.floor(road.s_min * res)) - self._h - _CANVAS_PAD_PX
        row_end = int(np.ceil(road.s_max * res)) + self._h + _CANVAS_PAD_PX
        self._col0 = int(np.floor(d_lo * res)) - self._w - _CANVAS_PAD_PX
        col_end = int(np.ceil(d_hi * res)) + self._w + _CANVAS_PAD_PX
        canvas = np.zeros((row_end - self._row0, col_end - self._col0), dtype=np.float32)
        cols = np.arange(canvas.shape[1], dtype=np.int64)
        for lane, (rows, d_centre, half) in lanes:
            c_start, c_stop = _centre_rule(
                (d_centre - half) * res, (d_centre + half) * res, d_centre * res
            )
            inside = (cols >= (c_start - self._col0)[:, None]) & (
                cols < (c_stop - self._col0)[:, None]
            )
            value = 1.0 if lane.is_main else self.config.ramp_layout_value
            block = canvas[rows - self._row0]
            canvas[rows - self._row0] = np.maximum(block, inside * np.float32(value))
        self._canvas = canvas

    @property
    def layout_canvas(self) -> np.ndarray:
        """The whole network's layout, rows along ``s``, columns along ``d`` (read-only view)."""
        view = self._canvas.view()
        view.flags.writeable = False
        return view

    # ------------------------------------------------------------------ frames
    def frame_origin_px(self, s_ego: float, d_ego: float) -> tuple[int, int]:
        """Global pixel indices of a frame's row 0 and column 0 for an ego at (s, d)."""
        row = int(np.floor(s_ego * self._res - self._behind + 0.5))
        col = int(np.floor(d_ego * self._res - self._half_w + 0.5))
        return row, col

    def frame_origin_m(self, s_ego: float, d_ego: float) -> tuple[float, float]:
        """Frenet ``(s, d)`` of the rear-right corner of the frame of an ego at (s, d)."""
        row, col = self.frame_origin_px(s_ego, d_ego)
        return row / self._res, col / self._res

    def _crop_layout(self, dst: np.ndarray, row: int, col: int) -> None:
        """Copy the canvas window at global ``(row, col)`` into ``dst`` (H, W)."""
        i0, j0 = row - self._row0, col - self._col0
        h, w = self._h, self._w
        ch, cw = self._canvas.shape
        if 0 <= i0 and i0 + h <= ch and 0 <= j0 and j0 + w <= cw:
            dst[...] = self._canvas[i0 : i0 + h, j0 : j0 + w]
            return
        # Only an ego far off the road gets here: the part off the canvas is not road.
        dst[...] = 0.0
        a0, a1 = max(i0, 0), min(i0 + h, ch)
        b0, b1 = max(j0, 0), min(j0 + w, cw)
        if a0 < a1 and b0 < b1:
            dst[a0 - i0 : a1 - i0, b0 - j0 : b1 - j0] = self._canvas[a0:a1, b0:b1]

    @property
    def frame_shape(self) -> tuple[int, ...]:
        """``(C, H, W)`` of one VelocityMap."""
        return self._frame_shape

    def _draw(
        self,
        snap: Snapshot,
        ego_indices: Sequence[int],
        visible_masks: Sequence[np.ndarray] | np.ndarray | None,
        out: np.ndarray,
    ) -> None:
        n = len(snap)
        egos = np.asarray(ego_indices, dtype=np.intp).reshape(-1)
        n_egos = egos.size
        if out.shape != (n_egos, *self._frame_shape):
            raise ValueError(
                f"out must have shape {(n_egos, *self._frame_shape)}, actual shape: {out.shape}"
            )
        visible = _as_masks(visible_masks, n_egos, n)
        res = self._res
        out[:, 1:] = 0.0
        if n_egos == 0:
            return

        # Footprints in global pixels, once per snapshot; per ego only a shift and a
        # clip. Axis 0 is (s, d) throughout, so each step is one numpy call for both.
        pos = np.empty((2, n))
        np.multiply(snap.s, res, out=pos[0])
        np.multiply(snap.d, res, out=pos[1])
        half = np.empty((2, n))
        np.multiply(snap.length, 0.5 * res, out=half[0])
        np.multiply(snap.width, 0.5 * res, out=half[1])
        start, stop = _centre_rule(pos - half, pos + half, pos)
        origin = np.floor(pos[:, egos] - self._origin_offset + 0.5).astype(np.int64)  # (2, A)
        for a in range(n_egos):
            self._crop_layout(out[a, LAYOUT_CHANNEL], int(origin[0, a]), int(origin[1, a]))

        # (2, A, N) pixel bounds inside each frame. Clipping each bound on one side is
        # enough: a footprint wholly outside ends up with stop <= start and is dropped.
        lo = start[:, None, :] - origin[:, :, None]
        hi = stop[:, None, :] - origin[:, :, None]
        np.maximum(lo, 0, out=lo)
        np.minimum(hi, self._limits, out=hi)

        ar = np.arange(n_egos)
        is_ego = np.zeros((n_egos, n), dtype=bool)
        is_ego[ar, egos] = True
        inside = (hi[0] > lo[0]) & (hi[1] > lo[1])
        draw = (visible | is_ego) & inside

        channel = np.empty((n_egos, n), dtype=np.intp)
        channel[...] = _ROLE_CHANNEL[snap.role]
        if self.config.background_avs == "hv":  # AVs no agent drives look like humans
            channel[:, (snap.role == AV) & (snap.speed_level < 0)] = HV_CHANNEL
        channel[ar, egos] = self._self_channel
        v_s = snap.v_s
        value = velocity_value(v_s[None, :] - v_s[egos][:, None], self.config)
        np.maximum(value, self.config.vehicle_floor, out=value)
        value[ar, egos] = 1.0

        a_idx, j_idx = np.nonzero(draw)
        if self._speed_channel is not None:
            self._draw_speeds(snap, out, a_idx, j_idx, lo, hi)
        boxes = zip(
            a_idx.tolist(),
            channel[a_idx, j_idx].tolist(),
            lo[0, a_idx, j_idx].tolist(),
            hi[0, a_idx, j_idx].tolist(),
            lo[1, a_idx, j_idx].tolist(),
            hi[1, a_idx, j_idx].tolist(),
            value[a_idx, j_idx].tolist(),
            strict=True,
        )
        # One slice per vehicle (<= ~20): cheaper than any whole-frame vectorised mask.
        for a, c, i0, i1, k0, k1, z in boxes:
            view = out[a, c, i0:i1, k0:k1]
            np.maximum(view, z, out=view)

        # An ego that is the mission vehicle also marks itself in the mission channel.
        mission_ego = inside[ar, egos] & (snap.role[egos] == MISSION)
        if mission_ego.any():
            for a in np.nonzero(mission_ego)[0].tolist():
                j = int(egos[a])
                out[a, MISSION_CHANNEL, lo[0, a, j] : hi[0, a, j], lo[1, a, j] : hi[1, a, j]] = 1.0
        known = visible & ~is_ego
        if self._beacon_channel is not None:
            marked = known & (snap.role == MISSION)[None, :]
            self._draw_beacons(snap, egos, marked, pos, origin, out[:, self._beacon_channel])
        if self._av_beacon_channel is not None:
            marked = known & (channel == AV_CHANNEL)
            self._draw_beacons(snap, egos, marked, pos, origin, out[:, self._av_beacon_channel])
        if self._role_channel is not None and not snap.mission_merged:
            missions = known & (snap.role == MISSION)[None, :]
            agents = known & (channel == AV_CHANNEL)
            out[:, self._role_channel] = self._roles(snap, egos, missions, agents)[:, None, None]

    def _roles(
        self, snap: Snapshot, egos: np.ndarray, missions: np.ndarray, agents: np.ndarray
    ) -> np.ndarray:
        """Each ego's :data:`ROLE_VALUES` value ``(A,)`` towards the nearest of the
        ``missions`` it knows of (``(A, N)``) within ``mission_beacon_m``, the ``agents``
        (``(A, N)``) it knows of deciding whether it is the guide."""
        ahead = snap.s[None, :] - snap.s[egos][:, None]  # (A, N): > 0 ahead of the ego
        near = missions & (np.abs(ahead) <= self.config.mission_beacon_m)
        values = np.zeros(egos.size, dtype=np.float32)
        for a in np.flatnonzero(near.any(axis=1) & (snap.role[egos] != MISSION)).tolist():
            rows = np.flatnonzero(near[a])
            gap = ahead[a, rows[np.argmin(np.abs(ahead[a, rows]))]]
            if gap <= 0:
                role = "opener"
            elif (agents[a] & (ahead[a] > 0) & (ahead[a] < gap)).any():
                role = "follower"
            else:
                role = "guide"
            values[a] = ROLE_VALUES[role]
        return values

    def _draw_beacons(
        self,
        snap: Snapshot,
        egos: np.ndarray,
        marked: np.ndarray,
        pos: np.ndarray,
        origin: np.ndarray,
        out: np.ndarray,
    ) -> None:
        """A beacon channel ``out`` ``(A, H, W)``: each vehicle ``marked`` for an ego
        (``(A, N)``) within ``mission_beacon_m`` of it along the road, one pixel at its
        centre (``pos``, global px) clipped into the frame (``origin``, ``(2, A)``), valued
        by its closeness along the road; the largest value where two share a pixel."""
        reach = self.config.mission_beacon_m
        gap = np.abs(snap.s[None, :] - snap.s[egos][:, None])  # (A, N)
        a_idx, j_idx = np.nonzero(marked & (gap <= reach))
        if a_idx.size == 0:
            return
        centre = np.floor(pos[:, j_idx]).astype(np.int64) - origin[:, a_idx]  # (2, K)
        i = np.clip(centre[0], 0, self._h - 1)
        k = np.clip(centre[1], 0, self._w - 1)
        z = np.maximum(1.0 - gap[a_idx, j_idx] / reach, self.config.vehicle_floor)
        np.maximum.at(out, (a_idx, i, k), z.astype(out.dtype))

    def _draw_speeds(
        self,
        snap: Snapshot,
        out: np.ndarray,
        a_idx: np.ndarray,
        j_idx: np.ndarray,
        lo: np.ndarray,
        hi: np.ndarray,
    ) -> None:
        """The speed channel: the drawn vehicles (egos ``a_idx``, rows ``j_idx``) again,
        each with its own speed over ``speed_range_mps``, raised to the vehicle floor."""
        speed = np.minimum(
            np.maximum(snap.v_s / self.config.speed_range_mps, self.config.vehicle_floor), 1.0
        )
        c = self._speed_channel
        for a, j, i0, i1, k0, k1 in zip(
            a_idx.tolist(),
            j_idx.tolist(),
            lo[0, a_idx, j_idx].tolist(),
            hi[0, a_idx, j_idx].tolist(),
            lo[1, a_idx, j_idx].tolist(),
            hi[1, a_idx, j_idx].tolist(),
            strict=True,
        ):
            view = out[a, c, i0:i1, k0:k1]
            np.maximum(view, speed[j], out=view)
