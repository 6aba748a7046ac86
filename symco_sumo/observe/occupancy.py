"""An ego-centred occupancy grid in the Frenet frame (paper, Sec. state representations).

Same axis convention as the VelocityMap: one grid is ``(F, Hc, Wc)``, rows along ``s``
(row 0 the rearmost, ``behind_m`` behind the ego's centre), columns along ``d`` (column 0
the right-most, ``lateral_m`` to the ego's right). Unlike the VelocityMap the grid is
placed exactly on the ego (no snapping): it has no layout to stay aligned with. Features
per cell are listed in :data:`~symco_sumo.observe.config.OCCUPANCY_FEATURES` and defined
in :class:`~symco_sumo.observe.config.OccupancyGridConfig`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from symco_sumo.observe.config import OccupancyGridConfig
from symco_sumo.observe.raster import Rasterizer
from symco_sumo.observe.velocity_map import _as_masks
from symco_sumo.snapshot import RoadGeometry, Snapshot


class OccupancyGridRasterizer(Rasterizer):
    """Fills ``(F, Hc, Wc)`` grids around egos from a snapshot.

    Args:
        config: cell sizes, extents and normalisation.
        road: unused (the grid carries no layout); accepted so that every rasterizer
            is built the same way.

    Example:
        >>> from symco_sumo.snapshot import Snapshot
        >>> grid = OccupancyGridRasterizer(OccupancyGridConfig())
        >>> snap = Snapshot.from_rows(ids=["ego", "b"], s=[100.0, 112.0], d=[0.0, 0.0])
        >>> g = grid.render(snap, 0)
        >>> g.shape, float(g[0].sum())
        ((7, 20, 8), 2.0)
    """

    def __init__(self, config: OccupancyGridConfig, road: RoadGeometry | None = None) -> None:
        self.config = config
        self.road = road
        self._rows = config.rows
        self._cols = config.cols
        self._long_scale = max(config.ahead_m, config.behind_m)

    @property
    def frame_shape(self) -> tuple[int, ...]:
        """``(F, Hc, Wc)`` of one grid."""
        return self.config.frame_shape

    def _draw(
        self,
        snap: Snapshot,
        ego_indices: Sequence[int],
        visible_masks: Sequence[np.ndarray] | np.ndarray | None,
        out: np.ndarray,
    ) -> None:
        cfg = self.config
        n = len(snap)
        egos = np.asarray(ego_indices, dtype=np.intp).reshape(-1)
        n_egos = egos.size
        if out.shape != (n_egos, *cfg.frame_shape):
            raise ValueError(
                f"out must have shape {(n_egos, *cfg.frame_shape)}, actual shape: {out.shape}"
            )
        visible = _as_masks(visible_masks, n_egos, n).copy()
        out[...] = 0.0
        if n_egos == 0 or n == 0:
            return
        ar = np.arange(n_egos)
        visible[ar, egos] = cfg.include_ego

        ds = snap.s[None, :] - snap.s[egos][:, None]
        dd = snap.d[None, :] - snap.d[egos][:, None]
        row = np.floor((ds + cfg.behind_m) / cfg.cell_length_m).astype(np.int64)
        col = np.floor((dd + cfg.lateral_m) / cfg.cell_width_m).astype(np.int64)
        keep = visible & (row >= 0) & (row < self._rows) & (col >= 0) & (col < self._cols)
        a_idx, j_idx = np.nonzero(keep)
        if a_idx.size == 0:
            return
        r, c = row[a_idx, j_idx], col[a_idx, j_idx]
        dist = np.hypot(ds[a_idx, j_idx], dd[a_idx, j_idx])
        # One vehicle per cell: the nearest to the ego (ties: the lower snapshot row).
        order = np.lexsort((j_idx, dist, c, r, a_idx))
        a_idx, j_idx, r, c = a_idx[order], j_idx[order], r[order], c[order]
        cell = (a_idx * self._rows + r) * self._cols + c
        first = np.ones(cell.size, dtype=bool)
        first[1:] = cell[1:] != cell[:-1]
        a_idx, j_idx, r, c = a_idx[first], j_idx[first], r[first], c[first]

        e = egos[a_idx]
        heading = snap.heading[j_idx]
        feats = np.stack(
            [
                np.ones(a_idx.size),
                ds[a_idx, j_idx] / self._long_scale,
                dd[a_idx, j_idx] / cfg.lateral_m,
                np.clip((snap.v_s[j_idx] - snap.v_s[e]) / cfg.speed_range_mps, -1.0, 1.0),
                np.clip((snap.v_d[j_idx] - snap.v_d[e]) / cfg.lateral_speed_range_mps, -1.0, 1.0),
                np.sin(heading),
                np.cos(heading),
            ],
            axis=1,
        )
        # Inside the grid l and d are within ±1 already; the clip only guards rounding.
        np.clip(feats, -1.0, 1.0, out=feats)
        out[a_idx, :, r, c] = feats
