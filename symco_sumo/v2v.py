"""What each agent knows of the road: its own perception, and what the other AVs send it
over V2V (:class:`~symco_sumo.config.CommsConfig`: who is connected, how late, how lossy).

Every AV perceives the vehicles within ``perception_range_m`` of itself. With V2V, each
connected AV sends what it perceives every policy step; a connected agent receives the
other connected AVs' messages ``delay_steps`` policy steps after they were sent, each one
lost with probability ``loss``. An agent knows:

- the vehicles in its own range, as they are now;
- the vehicles a received message reports and it does not see itself, as they were when
  the message was sent (a vehicle that has left the road since is no longer drawn; one
  that entered since is not yet known). In the first ``delay_steps`` steps of an episode
  nothing has arrived yet.

Who is connected is drawn once per episode and vehicle (the first time it is seen), the
losses every step, from a generator seeded by the episode's seed: the same seed, the same
messages. With perfect sharing (the defaults) nothing is drawn and the view is
:func:`symco_sumo.reward.visibility`'s, to the bit: every AV's range, now.

The reward reads who an agent knows of (its mask), at their true state; the observation
draws the reported vehicles where the messages put them (:meth:`V2VChannel.views`).
"""

from __future__ import annotations

import dataclasses
from collections import deque
from collections.abc import Sequence

import numpy as np

from symco_sumo.config import CommsConfig
from symco_sumo.reward import visibility
from symco_sumo.snapshot import AV, Snapshot

# the columns a message reports: where a vehicle is and how it moves
REPORTED = ("x", "y", "s", "d", "speed", "v_s", "v_d", "heading", "accel", "lane_index")
_STREAM = 0x5602  # the V2V draws' own stream beside the episode's other draws


class V2VChannel:
    """One episode's V2V messages (module docstring)."""

    def __init__(self, range_m: float, v2v: bool, comms: CommsConfig) -> None:
        self.range_m = range_m
        self.v2v = v2v
        self.comms = comms
        self.perfect = not v2v or comms.perfect
        self._rng = np.random.default_rng()
        self._connected: dict[str, bool] = {}
        self._sent: deque[Snapshot] = deque(maxlen=comms.delay_steps + 1)

    def reset(self, seed: int) -> None:
        """A new episode: nothing sent yet, connectivity drawn afresh."""
        self._rng = np.random.default_rng([int(seed), _STREAM])
        self._connected.clear()
        self._sent.clear()

    def _is_connected(self, snap: Snapshot, rows: np.ndarray) -> np.ndarray:
        share = self.comms.share
        out = np.empty(len(rows), bool)
        for k, row in enumerate(rows.tolist()):
            vid = snap.ids[row]
            got = self._connected.get(vid)
            if got is None:
                got = self._connected[vid] = share >= 1.0 or bool(self._rng.random() < share)
            out[k] = got
        return out

    def views(
        self, snap: Snapshot, agent_rows: Sequence[int]
    ) -> tuple[np.ndarray, list[Snapshot] | None]:
        """``(masks, perceived)`` for this policy step: one bool mask over ``snap``'s rows
        per agent (who it knows of), and per agent the snapshot its observation is drawn
        from (``snap`` with the reported vehicles where their messages put them), or None
        where every agent's is ``snap`` itself (perfect sharing)."""
        rows = np.fromiter(agent_rows, np.intp, len(agent_rows))
        if self.perfect:
            return visibility(snap, rows.tolist(), self.range_m, self.v2v), None
        self._sent.append(snap)
        dist = snap.distances()
        local = dist[rows] <= self.range_m
        masks = local.copy()
        perceived: list[Snapshot] = [snap] * len(rows)
        is_av = snap.role == AV
        is_av[rows] = True
        connected = np.zeros(len(snap), bool)
        av_rows = np.flatnonzero(is_av)
        connected[av_rows] = self._is_connected(snap, av_rows)
        if len(self._sent) <= self.comms.delay_steps:
            return masks, None  # the first messages are still on their way
        then = self._sent[0]
        here = {vid: k for k, vid in enumerate(snap.ids)}
        there = {vid: j for j, vid in enumerate(then.ids)}
        # senders: the AVs connected (by id) that were on the road when the messages left
        then_av = np.flatnonzero(then.role == AV)
        then_agents = [there[snap.ids[r]] for r in rows if snap.ids[r] in there]
        senders = np.union1d(then_av, np.asarray(then_agents, np.intp))
        senders = np.array(
            [j for j in senders.tolist() if self._connected.get(then.ids[j], False)], np.intp
        )
        seen_then = then.distances()[senders] <= self.range_m if len(senders) else None
        for k, row in enumerate(rows.tolist()):
            if not connected[row] or seen_then is None:
                continue
            keep = senders != there.get(snap.ids[row], -1)
            if self.comms.loss > 0:
                keep &= self._rng.random(len(senders)) >= self.comms.loss
            if not keep.any():
                continue
            reported = np.flatnonzero(seen_then[keep].any(axis=0))  # rows of `then`
            now = np.fromiter((here.get(then.ids[j], -1) for j in reported.tolist()), np.intp)
            new = now >= 0  # still on the road, and not in its own range
            new[new] = ~local[k, now[new]]
            src, dst = reported[new], now[new]
            if not len(dst):
                continue
            masks[k, dst] = True
            if self.comms.delay_steps:
                perceived[k] = _with_reported(snap, then, src, dst)
        return masks, perceived if self.comms.delay_steps else None


def _with_reported(snap: Snapshot, then: Snapshot, src: np.ndarray, dst: np.ndarray) -> Snapshot:
    """``snap`` with rows ``dst`` moved to their state in ``then`` (rows ``src``)."""
    columns = {}
    for name in REPORTED:
        col = getattr(snap, name).copy()
        col[dst] = getattr(then, name)[src]
        columns[name] = col
    return dataclasses.replace(snap, extras={}, **columns)
