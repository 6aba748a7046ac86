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

The cost to the humans (:class:`~symco_sumo.config.SafetyConfig`; docs/benchmark.md has
SUMO's definitions). ``mission_*`` is the mission vehicle; ``hv_*`` the humans that came
within ``near_merge_m`` of the merge area (merge point to the end of the acceleration lane):

- ``{mission,hv}_min_ttc_s``, ``_max_drac_mps2``, ``_min_pet_s``: the extremes over the
  episode of SUMO's SSM device (read every policy step over the encounters then active,
  which the device keeps 5 s after they end); empty where no encounter had one;
- ``ttc_conflicts``: how many of those vehicles had a TTC below the threshold (SUMO's
  conflict);
- ``hv_hard_brakes``: onsets of braking beyond ``hard_braking_mps2``, every SUMO step;
- ``hv_time_loss_s``: the mean of SUMO's time loss (time behind driving at the allowed
  speed, tripinfo's ``timeLoss``) at each human's last policy step;
- ``throughput_veh`` / ``throughput_vph``: vehicles that crossed the end of the merge area,
  and that count per hour of the episode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from symco_sumo.config import SafetyConfig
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
    "mission_min_ttc_s",
    "mission_max_drac_mps2",
    "mission_min_pet_s",
    "hv_min_ttc_s",
    "hv_max_drac_mps2",
    "hv_min_pet_s",
    "ttc_conflicts",
    "hv_hard_brakes",
    "hv_time_loss_s",
    "throughput_veh",
    "throughput_vph",
)
SSM = (
    ("ssm_min_ttc_s", "min_ttc_s", np.fmin),
    ("ssm_max_drac_mps2", "max_drac_mps2", np.fmax),
    ("ssm_min_pet_s", "min_pet_s", np.fmin),
)


@dataclass
class EpisodeMetrics:
    """Accumulates one episode from its snapshots."""

    merge_crash_window_s: float = 3.0
    start_time_s: float = 0.0
    merge_s: float = 0.0  # [m] the merge area, from the merge point ...
    merge_end_s: float = 0.0  # [m] ... to the end of the acceleration lane (Frenet s)
    policy_period_s: float = 1.0  # [s] time between snapshots (a vehicle gone within one crossed)
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    crash_time_s: float | None = None
    merge_time_s: float | None = None
    last_time_s: float = 0.0
    _speeds: dict = field(default_factory=lambda: {AV: [], HV: [], MISSION: []})
    _odometer_m: dict = field(default_factory=dict)  # vehicle id -> last odometer reading
    _ssm: dict = field(default_factory=dict)  # vehicle id -> [min TTC, max DRAC, min PET]
    _human: dict = field(default_factory=dict)  # HV id near the merge -> [time loss, hard brakes]
    _mission: str | None = None
    _upstream: dict = field(default_factory=dict)  # id -> (s, speed) last seen before merge_end_s
    _passed: set = field(default_factory=set)  # ids that crossed merge_end_s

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
        self._update_safety(snap)

    def _update_safety(self, snap: Snapshot) -> None:
        role, s = snap.role, snap.s
        near = self.safety.near_merge_m
        for row in np.flatnonzero(role != AV).tolist():
            vid = snap.ids[row]
            if role[row] == MISSION:
                self._mission = vid
            elif vid not in self._human and not (
                self.merge_s - near <= s[row] <= self.merge_end_s + near
            ):
                continue
            values = [getattr(snap, column)[row] for column, _, _ in SSM]
            seen = self._ssm.get(vid)
            self._ssm[vid] = (
                values
                if seen is None
                else [f(a, b) for (_, _, f), a, b in zip(SSM, seen, values, strict=True)]
            )
            if role[row] == HV:
                self._human[vid] = [float(snap.time_loss_s[row]), int(snap.hard_brakes[row])]
        # throughput: crossings of the end of the merge area (a vehicle that vanished within
        # one policy step's drive of it left the road there)
        here = dict(zip(snap.ids, range(len(snap)), strict=True))
        for vid, (s_then, v_then) in list(self._upstream.items()):
            at = here.get(vid)
            if at is None:
                if s_then + v_then * self.policy_period_s >= self.merge_end_s:
                    self._passed.add(vid)
                del self._upstream[vid]
            elif s[at] >= self.merge_end_s:
                self._passed.add(vid)
                del self._upstream[vid]
        for row in np.flatnonzero(s < self.merge_end_s).tolist():
            self._upstream[snap.ids[row]] = (float(s[row]), float(snap.speed[row]))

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

        length = self.last_time_s - self.start_time_s

        def extreme(vids, k):
            values = [self._ssm[v][k] for v in vids if v in self._ssm]
            got = SSM[k][2].reduce(values) if values else math.nan
            return None if math.isnan(got) else float(got)

        humans = list(self._human)
        mission = [self._mission] if self._mission is not None else []
        threshold = self.safety.ttc_threshold_s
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
            "episode_length_s": length,
            **{f"mission_{name}": extreme(mission, k) for k, (_, name, _) in enumerate(SSM)},
            **{f"hv_{name}": extreme(humans, k) for k, (_, name, _) in enumerate(SSM)},
            "ttc_conflicts": sum(
                1 for v in mission + humans if v in self._ssm and self._ssm[v][0] < threshold
            ),
            "hv_hard_brakes": sum(b for _, b in self._human.values()),
            "hv_time_loss_s": mean([loss for loss, _ in self._human.values() if loss == loss]),
            "throughput_veh": len(self._passed),
            "throughput_vph": len(self._passed) * 3600.0 / length if length > 0 else None,
        }
