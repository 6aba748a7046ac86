"""VelocityMaps of a live SUMO episode: every drawn vehicle sits where SUMO says it is.

The expected pixel of a vehicle is computed from SUMO directly (``getPosition`` is the
front bumper, ``getAngle`` its heading), projected into the Frenet frame with the
network's own :class:`FrenetFrame` and mapped into the ego's frame with the
rasterizer's origin helpers; it is compared with the centre of the vehicle's footprint
as found in the observation the environment returned.
"""

from __future__ import annotations

import math

import numpy as np

from symco_sumo.environment import MergeParallelEnv
from symco_sumo.observe.velocity_map import AV_CHANNEL, HV_CHANNEL, MISSION_CHANNEL
from symco_sumo.reward import visibility
from symco_sumo.snapshot import AV, HV, MISSION

ROLE_CHANNEL = {HV: HV_CHANNEL, AV: AV_CHANNEL, MISSION: MISSION_CHANNEL}


def sumo_centre(conn, frame, vid: str) -> tuple[float, float]:
    """Frenet (s, d) of a vehicle's centre, from SUMO's front bumper and angle."""
    x, y = conn.vehicle.getPosition(vid)
    heading = math.radians(90.0 - conn.vehicle.getAngle(vid))  # SUMO: 0 = north, clockwise
    half = 0.5 * conn.vehicle.getLength(vid)
    s, d, _ = frame.project(x - half * math.cos(heading), y - half * math.sin(heading))
    return float(s[0]), float(d[0])


def component(channel: np.ndarray, seed: tuple[int, int]) -> np.ndarray:
    """Pixels (i, k) of the 4-connected non-zero region of ``channel`` around ``seed``."""
    h, w = channel.shape
    seen = {seed}
    todo = [seed]
    while todo:
        i, k = todo.pop()
        for p in ((i + 1, k), (i - 1, k), (i, k + 1), (i, k - 1)):
            if p not in seen and 0 <= p[0] < h and 0 <= p[1] < w and channel[p] > 0:
                seen.add(p)
                todo.append(p)
    return np.array(sorted(seen))


def test_drawn_vehicles_match_sumo_positions():
    env = MergeParallelEnv(
        scenario="merge_paper", observation="velocity_map", observation_options={"preset": "paper"}
    )
    try:
        raster = env.observer.rasterizer
        res = raster.config.resolution_px_per_m
        h, w = raster.config.length_px, raster.config.width_px
        frame_fn = env.network.frame
        obs, _ = env.reset(seed=0)
        conn = env.backend.conn
        checked = {HV: 0, AV: 0, MISSION: 0}
        ramp_checks = 0
        for _ in range(5):
            snap = env.snapshot
            agents = list(env.agents)
            rows = [snap.index(a) for a in agents]
            masks = visibility(snap, rows, env.config.perception_range_m, env.config.v2v)
            for agent, mask in zip(agents, masks, strict=True):
                frame = obs[agent][:, -1]  # newest frame, (C, H, W)
                row0, col0 = raster.frame_origin_px(*sumo_centre(conn, frame_fn, agent))
                s0, d0 = raster.frame_origin_m(*sumo_centre(conn, frame_fn, agent))
                assert (s0, d0) == (row0 / res, col0 / res)
                for j, vid in enumerate(snap.ids):
                    if not (mask[j] or vid == agent):
                        continue
                    s, d = sumo_centre(conn, frame_fn, vid)
                    ci, ck = (s - s0) * res, (d - d0) * res  # expected centre, frame pixels
                    half_l = 0.5 * conn.vehicle.getLength(vid) * res
                    half_w = 0.5 * conn.vehicle.getWidth(vid) * res
                    if not (
                        half_l + 1 <= ci <= h - half_l - 1 and half_w + 1 <= ck <= w - half_w - 1
                    ):
                        continue  # clipped by the frame edge (or outside it)
                    role = int(snap.role[j])
                    channel = frame[AV_CHANNEL if vid == agent else ROLE_CHANNEL[role]]
                    seed = (int(math.floor(ci)), int(math.floor(ck)))
                    assert channel[seed] > 0, (
                        f"{agent}: {vid} not drawn at its SUMO position {seed}"
                    )
                    pix = component(channel, seed)
                    centre = pix.mean(axis=0) + 0.5
                    assert np.all(np.abs(centre - (ci, ck)) <= 1.0), (agent, vid, centre, (ci, ck))
                    # one vehicle, not two merged ones: the footprint's size is the vehicle's
                    extent = pix.max(axis=0) - pix.min(axis=0) + 1
                    assert np.all(np.abs(extent - (2 * half_l, 2 * half_w)) <= 1.0), (vid, extent)
                    checked[role] += 1
                    if role == MISSION and abs(snap.heading[j]) > 0.02 and d < -4.5:
                        ramp_checks += 1  # on the ramp's curve, slanted in (s, d)
            if not env.agents:
                break
            obs, *_ = env.step({a: 1 for a in env.agents})
        assert min(checked.values()) > 0, checked
        assert ramp_checks > 0, "the mission vehicle was never checked on the curved ramp"
    finally:
        env.close()
