"""Per-episode metrics (Toghi et al. 2021, Sec. V-D; the authors' post-processing:
docs/paper.md, "The authors' code").

- ``crashed``: any collision in the episode.
- ``merged``: the mission vehicle *drives* on a main-road lane downstream of the merge
  point at some policy step (not a lane-change intention, as in the authors' code).
- ``merge_failed``: never merged, or crashed within ``merge_crash_window_s`` (3 s) after
  merging.
- ``time_to_merge_s``: simulated time of the first merged step (NaN if never).
- ``distance_travelled_m``: mean over all vehicles of the episode (those that left the
  network included) of SUMO's odometer at their last snapshot.
- ``mean_speed_{av,hv,mission}_mps``: time-average over policy steps of the mean speed
  of the vehicles of that role.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from symco_sumo.snapshot import AV, HV, MISSION, Snapshot

METRIC_COLUMNS = (
    "crashed",
    "merged",
    "merge_failed",
    "time_to_merge_s",
    "distance_travelled_m",
    "mean_speed_av_mps",
    "mean_speed_hv_mps",
    "mean_speed_mission_mps",
    "episode_length_s",
)


@dataclass
class EpisodeMetrics:
    """Accumulates one episode from its snapshots."""

    merge_crash_window_s: float = 3.0
    start_time_s: float = 0.0
    crash_time_s: float | None = None
    merge_time_s: float | None = None
    last_time_s: float = 0.0
    _speeds: dict = field(default_factory=lambda: {AV: [], HV: [], MISSION: []})
    _odometer_m: dict = field(default_factory=dict)  # vehicle id -> last odometer reading

    def update(self, snap: Snapshot) -> None:
        """Record one policy step's snapshot."""
        self.last_time_s = snap.time_s
        self._odometer_m.update(zip(snap.ids, snap.odometer_m.tolist(), strict=True))
        if self.crash_time_s is None and bool(np.any(snap.collided)):
            self.crash_time_s = snap.time_s
        if self.merge_time_s is None and snap.mission_merged:
            self.merge_time_s = snap.time_s
        n_roles = len(self._speeds)
        counts = np.bincount(snap.role, minlength=n_roles)
        sums = np.bincount(snap.role, weights=snap.speed, minlength=n_roles)
        for role, values in self._speeds.items():
            if counts[role]:
                values.append(float(sums[role] / counts[role]))

    def result(self) -> dict:
        """The metrics row of the snapshots seen so far."""
        crashed = self.crash_time_s is not None
        merged = self.merge_time_s is not None
        crashed_after_merge = (
            self.crash_time_s is not None
            and self.merge_time_s is not None
            and self.crash_time_s - self.merge_time_s <= self.merge_crash_window_s
        )
        dist = list(self._odometer_m.values())

        # None where a metric is undefined (no merge, no vehicle of a role): a value that
        # equals itself, so infos compare (PettingZoo's seed_test), and NaN in a DataFrame
        def mean(values):
            return float(np.mean(values)) if values else None

        return {
            "crashed": crashed,
            "merged": merged,
            "merge_failed": (not merged) or crashed_after_merge,
            "time_to_merge_s": (self.merge_time_s - self.start_time_s)
            if self.merge_time_s is not None
            else None,
            "distance_travelled_m": mean(dist),
            "mean_speed_av_mps": mean(self._speeds[AV]),
            "mean_speed_hv_mps": mean(self._speeds[HV]),
            "mean_speed_mission_mps": mean(self._speeds[MISSION]),
            "episode_length_s": self.last_time_s - self.start_time_s,
        }
