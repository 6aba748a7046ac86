"""What `render_mode="rgb_array"` costs beside a step (Gymnasium's RecordVideo calls it
every step).

    python scripts/bench_render.py [--frames 50]

Figures (same process, same episode): one env step, one `env.render()` (the quick numpy
frame), and one labelled matplotlib frame of `symco render` (EpisodeRenderer.animation_frame)
as the baseline.
"""

from __future__ import annotations

import argparse
import time
import warnings


def main(argv=None) -> int:
    from symco_sumo.environment import MergeGymEnv

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=50, help="frames (and steps) timed (default 50)")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    env = MergeGymEnv(render_mode="rgb_array")
    env.reset(seed=0)
    env.render()  # the renderer's one-time set-up
    step = quick = 0.0
    n = 0
    while n < args.frames:
        t = time.perf_counter()
        _, _, term, trunc, _ = env.step(1)
        step += time.perf_counter() - t
        t = time.perf_counter()
        env.render()
        quick += time.perf_counter() - t
        n += 1
        if term or trunc:
            env.reset(seed=n)
    renderer, snap = env.parallel._renderer, env.parallel.snapshot
    slow_n = max(1, min(5, args.frames))
    t = time.perf_counter()
    for _ in range(slow_n):
        renderer.animation_frame(snap, "av_0", None, 0, "")
    slow = (time.perf_counter() - t) / slow_n
    env.close()
    print(f"env.step:                     {1000 * step / n:8.2f} ms")
    print(f"env.render() (quick frame):   {1000 * quick / n:8.2f} ms  ({quick / step:.2f}x a step)")
    print(
        f"labelled matplotlib frame:    {1000 * slow:8.2f} ms  (baseline; {slow / (quick / n):.0f}x the quick frame)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
