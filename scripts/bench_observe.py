"""Micro-benchmark of the observations (pure numpy, no SUMO).

Times, as the median over many repetitions (``time.perf_counter``):

* one paper-size VelocityMap frame (4 x 512 x 64) for one AV among 16 vehicles
  (target <= 0.2 ms), drawn into a preallocated frame and into a fresh one;
* the full paper-size observation (10-frame stack) for 4 AVs, one ``observe`` call;
* the same for the CPU preset (4 x 64 x 16), with the speed channel with and without the
  mission and AV beacons (and the mission role), and the occupancy grid and kinematics.

Usage: ``python scripts/bench_observe.py [--reps 2000]``
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time
from collections.abc import Callable

import numpy as np

from symco_sumo.observe import (
    VelocityMapConfig,
    VelocityMapRasterizer,
    make_observer,
)
from symco_sumo.snapshot import AV, HV, MISSION, LaneStrip, RoadGeometry, Snapshot


def paper_like_road() -> RoadGeometry:
    """A 1-lane main road with a ramp: 100 m straight, 120 m sine, 110 m merge lane."""
    main = LaneStrip("main_0", np.array([0.0, 1430.0]), np.zeros(2), 4.0, True)
    # Ramp centre 12 m right of the main lane, joining the merge lane (d = -4 m) along a
    # half cosine, like the authors' sine-shaped converging segment.
    s_curve = np.linspace(100.0, 220.0, 61)
    d_curve = -8.0 - 4.0 * np.cos((s_curve - 100.0) / 120.0 * np.pi)
    ramp_s = np.concatenate([[0.0], s_curve, [330.0]])
    ramp_d = np.concatenate([[-12.0], d_curve, [-4.0]])
    ramp = LaneStrip("ramp_0", ramp_s, ramp_d, 4.0, False)
    return RoadGeometry((main, ramp), 0.0, 1430.0, 220.0, 330.0, 4.0)


def paper_like_snapshot(rng: np.random.Generator) -> Snapshot:
    """16 vehicles: 11 HVs, 4 AVs ahead of them, the mission HV on the ramp."""
    hv_s = 10.0 + 9.0 * np.arange(11) + rng.uniform(-2, 2, 11)
    av_s = hv_s[-1] + 30.0 * (1 + np.arange(4))
    s = np.concatenate([hv_s, av_s, [92.0]])
    d = np.concatenate([np.zeros(15), [-12.0]])
    role = [HV] * 11 + [AV] * 4 + [MISSION]
    speed = np.concatenate([np.full(11, 25.0), np.full(4, 30.0), [25.0]]) + rng.normal(0, 1, 16)
    ids = [f"hv{i}" for i in range(11)] + [f"av{i}" for i in range(4)] + ["mission"]
    return Snapshot.from_rows(ids=ids, s=s, d=d, role=role, speed=speed)


def median_ms(fn: Callable[[], object], reps: int) -> float:
    for _ in range(min(50, reps)):
        fn()
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=2000, help="repetitions per figure")
    args = parser.parse_args()
    reps = args.reps

    rng = np.random.default_rng(0)
    road = paper_like_road()
    snap = paper_like_snapshot(rng)
    av_rows = [11, 12, 13, 14]
    masks = [np.ones(len(snap), dtype=bool) for _ in av_rows]

    paper = VelocityMapConfig.paper()
    raster = VelocityMapRasterizer(paper, road)
    frame = np.empty(paper.frame_shape, dtype=np.float32)
    print(f"paper frame {paper.frame_shape}, {len(snap)} vehicles, 1 AV:")
    print(
        f"  render(out=preallocated)   {median_ms(lambda: raster.render(snap, 12, masks[0], out=frame), reps):8.4f} ms  (target <= 0.2)"
    )
    print(
        f"  render(fresh array)        {median_ms(lambda: raster.render(snap, 12, masks[0]), reps):8.4f} ms"
    )
    batch = np.empty((4, *paper.frame_shape), dtype=np.float32)
    print(
        f"  render_batch(4 AVs, out=)  {median_ms(lambda: raster.render_batch(snap, av_rows, masks, out=batch), reps):8.4f} ms"
    )

    for dtype in ("float32", "uint8"):
        obs = make_observer("velocity_map", road, preset="paper", dtype=dtype)
        obs.reset(snap, av_rows, masks)
        ms = median_ms(lambda obs=obs: obs.observe(snap, av_rows, masks), max(reps // 10, 20))
        print(f"paper observe, 4 AVs, stack {obs.space().shape} {dtype}: {ms:8.3f} ms")

    cpu = VelocityMapConfig.cpu()
    raster_cpu = VelocityMapRasterizer(cpu, road)
    frame_cpu = np.empty(cpu.frame_shape, dtype=np.float32)
    print(
        f"cpu frame {cpu.frame_shape}, 1 AV: render(out=) "
        f"{median_ms(lambda: raster_cpu.render(snap, 12, masks[0], out=frame_cpu), reps):8.4f} ms"
    )
    obs_cpu = make_observer("velocity_map", road, preset="cpu")
    obs_cpu.reset(snap, av_rows, masks)
    print(
        f"cpu observe, 4 AVs, stack {obs_cpu.space().shape}: "
        f"{median_ms(lambda: obs_cpu.observe(snap, av_rows, masks), reps):8.4f} ms"
    )

    beacons = VelocityMapConfig.cpu(speed_channel=True, mission_beacon_m=512.0, av_beacon=True)
    for label, cfg in (
        ("speed channel", VelocityMapConfig.cpu(speed_channel=True)),
        ("+ beacons", beacons),
        ("+ mission role", dataclasses.replace(beacons, mission_role=True)),
    ):
        o = make_observer(cfg, road)
        o.reset(snap, av_rows, masks)
        print(
            f"cpu observe, 4 AVs, {label}, stack {o.space().shape}: "
            f"{median_ms(lambda o=o: o.observe(snap, av_rows, masks), reps):8.4f} ms"
        )

    for name in ("occupancy_grid", "kinematics"):
        o = make_observer(name, road)
        o.reset(snap, av_rows, masks)
        print(
            f"{name} observe, 4 AVs, {o.space().shape}: "
            f"{median_ms(lambda o=o: o.observe(snap, av_rows, masks), reps):8.4f} ms"
        )


if __name__ == "__main__":
    main()
