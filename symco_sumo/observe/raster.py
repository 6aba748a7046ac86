"""The rasterizers' shared shape: one frame per ego, drawn from a snapshot into an array.

A rasterizer is pure numpy (no SUMO): :meth:`Rasterizer.render_batch` draws the frames of
several egos at once into ``(A, *frame_shape)`` float32, :meth:`Rasterizer.render` one ego's.
Subclasses say what a frame is (:attr:`frame_shape`) and how to draw it (:meth:`_draw`):
:class:`~symco_sumo.observe.velocity_map.VelocityMapRasterizer` and
:class:`~symco_sumo.observe.occupancy.OccupancyGridRasterizer`.
"""

from __future__ import annotations

import abc
from collections.abc import Sequence

import numpy as np

from symco_sumo.snapshot import Snapshot

Masks = Sequence[np.ndarray] | np.ndarray | None


class Rasterizer(abc.ABC):
    """Frames around egos from a snapshot (float32, values the subclass documents)."""

    @property
    @abc.abstractmethod
    def frame_shape(self) -> tuple[int, ...]:
        """``(C, H, W)`` of one frame."""

    @abc.abstractmethod
    def _draw(
        self, snapshot: Snapshot, ego_indices: Sequence[int], visible_masks: Masks, out: np.ndarray
    ) -> None:
        """Draw the egos' frames into ``out`` ``(A, *frame_shape)`` (overwritten)."""

    def render(
        self,
        snapshot: Snapshot,
        ego_index: int,
        visible_mask: np.ndarray | None = None,
        out: np.ndarray | None = None,
    ) -> np.ndarray:
        """One frame around the vehicle in row ``ego_index``.

        Args:
            snapshot: the world.
            ego_index: snapshot row of the ego.
            visible_mask: bool (N,), vehicles the ego may see; None: all of them.
            out: optional float32 ``frame_shape`` array to draw into (overwritten).

        Returns:
            float32 ``frame_shape`` (``out`` when given).
        """
        masks = None if visible_mask is None else np.asarray(visible_mask, dtype=bool)[None]
        if out is None:
            out = np.empty(self.frame_shape, dtype=np.float32)
        self._draw(snapshot, [ego_index], masks, out[None])
        return out

    def render_batch(
        self,
        snapshot: Snapshot,
        ego_indices: Sequence[int],
        visible_masks: Masks = None,
        out: np.ndarray | None = None,
    ) -> np.ndarray:
        """Frames around several egos at once.

        Args:
            snapshot: the world.
            ego_indices: snapshot rows of the egos (A of them).
            visible_masks: bool (A, N) or A masks of length N; None: all visible.
            out: optional float32 ``(A, *frame_shape)`` array to draw into (overwritten).

        Returns:
            float32 ``(A, *frame_shape)``.
        """
        if out is None:
            out = np.empty((len(ego_indices), *self.frame_shape), dtype=np.float32)
        self._draw(snapshot, ego_indices, visible_masks, out)
        return out
