"""Pictures of one episode (``symco render``, :mod:`symco_sumo.commands.render`) — VelocityMap channels and an animation.

For one episode with a scripted policy in every AV it writes, into ``--out DIR``:

* ``velocity_map_<agent>_step<k>.png`` for every agent at each ``--steps`` policy step:
  the agent's current VelocityMap frame, one panel per channel (layout, AVs, HVs,
  mission[, attention]), the road driving up the page;
* ``episode.gif`` (or ``episode.mp4``): per policy step, a top view of the road in the
  Frenet frame (HV blue, AV green, mission vehicle orange) above the chosen agent's
  VelocityMap as one colour image (layout grey, AVs green, HVs blue, mission red);
* ``preview.png``: the middle frame of that animation.

Files are written under a temporary name and renamed, so a run that fails half-way
never leaves a truncated picture that looks complete.

Example::

    symco render --scenario merge_paper --seed 0 --out runs/render --steps 0,4,8
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symco_sumo.errors import ConfigError
from symco_sumo.files import atomic_write
from symco_sumo.observe.velocity_map import MARK_CHANNEL_NAMES, channel_names
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot

CHANNEL_TITLES = {
    "layout": "layout",
    "av": "AVs",
    "hv": "HVs",
    "mission": "mission",
    "attention": "attention",
    "speed": "speed (own)",
}
ROLE_COLOURS = {HV: "#1f77b4", AV: "#2ca02c", MISSION: "#ff7f0e"}  # top view
# Composite VelocityMap: one RGB colour per channel (layout is grey, drawn first).
MAP_COLOURS = np.array(
    [
        [0.25, 0.25, 0.25],  # layout
        [0.15, 0.90, 0.15],  # AVs
        [0.25, 0.45, 1.00],  # HVs
        [1.00, 0.15, 0.15],  # mission
        [1.00, 1.00, 0.20],  # attention (the ego), when enabled
    ]
)
DEFAULT_STEPS = (0, 4, 8, 12)
# the quick rgb_array frame (EpisodeRenderer.quick_frame): pixels per metre along s and d,
# the VelocityMap strip's height, and the role colours as RGB
QUICK_PX_PER_M_S = 3.0
QUICK_PX_PER_M_D = 6.0
QUICK_MAP_HEIGHT_PX = 96
QUICK_ROLE_COLOURS = {HV: (31, 119, 180), AV: (44, 160, 44), MISSION: (255, 127, 14)}
COMPOSITE_MIN_BRIGHTNESS = 0.5  # of a vehicle pixel in the animation's composite map


# ---------------------------------------------------------------------- helpers
def guide_agent(snap: Snapshot, agents: list[str]) -> str:
    """The agent AV nearest behind the mission vehicle; else the AV nearest to it; else
    the first agent."""
    avs = [a for a in agents if snap.role[snap.index(a)] == AV]
    mission = np.flatnonzero(snap.role == MISSION)
    if not avs:
        return agents[0]
    if not len(mission):
        return avs[0]
    s_m = float(snap.s[mission[0]])
    behind = [a for a in avs if snap.s[snap.index(a)] < s_m]
    if behind:
        return max(behind, key=lambda a: snap.s[snap.index(a)])
    return min(avs, key=lambda a: abs(snap.s[snap.index(a)] - s_m))


def _unit(frame: np.ndarray) -> np.ndarray:
    """A frame as float32 in [0, 1] (uint8 observations are 0..255)."""
    frame = np.asarray(frame)
    if frame.dtype == np.uint8:
        return frame.astype(np.float32) / 255.0
    return frame.astype(np.float32, copy=False)


def composite(
    frame: np.ndarray,
    min_brightness: float = COMPOSITE_MIN_BRIGHTNESS,
    speed_channel: bool = False,
    beacons: int = 0,
) -> np.ndarray:
    """A ``(C, H, W)`` frame in [0, 1] as one RGB image ``(H, W, 3)``: per pixel the
    brightest of the channels' colours, scaled by ``b + (1 - b) * Z`` where a vehicle
    channel has value Z > 0 (``b = min_brightness``), so that a vehicle whose relative
    speed drives Z to the floor still shows. The speed channel (``speed_channel``) repeats
    the vehicles and the beacon channels (the last ``beacons``, the mission role among them)
    mark places or roles of vehicles; both are left out."""
    f = _unit(frame)
    rgb = f[0, :, :, None] * MAP_COLOURS[0]
    for c in range(1, f.shape[0] - int(speed_channel) - beacons):
        z = f[c]
        shown = np.where(z > 0, min_brightness + (1.0 - min_brightness) * z, 0.0)
        np.maximum(rgb, shown[:, :, None] * MAP_COLOURS[c], out=rgb)
    return np.clip(rgb, 0.0, 1.0)


def _lane_polygon(lane) -> np.ndarray:
    """Outline of a lane in (s, d); the half-width in d grows where the lane slants."""
    s = np.asarray(lane.s, dtype=float)
    d = np.asarray(lane.d, dtype=float)
    if s.size < 2:
        return np.empty((0, 2))
    slope = (
        np.gradient(d, s) if s.size > 2 else np.full(s.size, (d[1] - d[0]) / max(s[1] - s[0], 1e-9))
    )
    half = 0.5 * lane.width_m * np.sqrt(1.0 + slope**2)
    return np.concatenate([np.stack([s, d - half], 1), np.stack([s[::-1], (d + half)[::-1]], 1)])


def _atomic(path: Path, write) -> Path:
    """``write(binary file)``, replacing ``path`` atomically (:mod:`symco_sumo.files`)."""
    return atomic_write(path, write, binary=True)


class EpisodeRenderer:
    """Draws the pictures of one episode; matplotlib (Agg) only, no SUMO."""

    def __init__(self, network, rasterizer, dpi: int = 100):
        import matplotlib

        matplotlib.use("Agg")
        self.network = network
        self.raster = rasterizer
        self.cfg = rasterizer.config
        self._beacons = sum(n in MARK_CHANNEL_NAMES for n in channel_names(self.cfg))
        self.dpi = dpi
        self.lanes = [(lane, _lane_polygon(lane)) for lane in network.road.lanes]
        road = network.road
        d_all = (
            np.concatenate([p[:, 1] for _, p in self.lanes if len(p)])
            if self.lanes
            else np.zeros(1)
        )
        self.d_lim = (float(d_all.min()) - 2.0, float(d_all.max()) + 2.0)
        self.s_lim = (road.s_min, road.s_max)
        self._fig = None
        self._window: tuple[float, float, float, float] | None = None
        self._quick: list | None = None

    # ------------------------------------------------------------- frame geometry
    def frame_extent(self, snap: Snapshot, row: int) -> tuple[float, float, float, float]:
        """(s0, s1, d0, d1) [m] covered by the frame of the ego in ``row``."""
        s0, d0 = self.raster.frame_origin_m(float(snap.s[row]), float(snap.d[row]))
        return s0, s0 + self.cfg.length_m, d0, d0 + self.cfg.width_m

    def _view(
        self, snap: Snapshot, row: int | None
    ) -> tuple[tuple[float, float, float, float], tuple[float, float]]:
        """The agent's frame (s0, s1, d0, d1) and the s range a top view shows around it
        (a quarter of the frame's length on either side); where the agent has left, where
        it was last."""
        if row is not None:
            s0, s1, d0, d1 = self._window = self.frame_extent(snap, row)
        elif self._window is not None:  # the agent left: keep looking where it was
            s0, s1, d0, d1 = self._window
        else:
            s0, s1 = self.s_lim[0], self.s_lim[0] + self.cfg.length_m
            d0 = d1 = 0.0
        pad = 0.25 * (s1 - s0)
        lo = max(self.s_lim[0] - 5.0, s0 - pad)
        return (s0, s1, d0, d1), (lo, lo + (s1 - s0) + 2 * pad)

    # ------------------------------------------------------------- channel PNG
    def channels_png(
        self, frame: np.ndarray, snap: Snapshot, row: int, title: str, path: Path
    ) -> Path:
        """All channels of one frame side by side, the road driving up the page."""
        import matplotlib.pyplot as plt

        frame = _unit(frame)
        c, h, w = frame.shape
        s0, s1, d0, d1 = self.frame_extent(snap, row)
        s_ego, d_ego = float(snap.s[row]), float(snap.d[row])
        extent = (d0 - d_ego, d1 - d_ego, s0 - s_ego, s1 - s_ego)
        panel_w = max(1.3, 7.0 * w / h)
        fig, axes = plt.subplots(1, c, figsize=(c * panel_w + 0.8, 7.8), sharey=True, squeeze=False)
        names = channel_names(self.cfg)
        for k, ax in enumerate(axes[0]):
            im = ax.imshow(
                frame[k],
                origin="lower",
                cmap="gray",
                vmin=0.0,
                vmax=1.0,
                extent=extent,
                interpolation="nearest",
                aspect="auto",
            )
            ax.invert_xaxis()  # d grows to the left of the driving direction
            ax.set_title(CHANNEL_TITLES[names[k]], fontsize=10)
            ax.set_xlabel("d - d_ego [m]", fontsize=8)
            ax.tick_params(labelsize=7)
        axes[0][0].set_ylabel("s - s_ego [m]  (driving up)", fontsize=8)
        fig.colorbar(im, ax=axes[0].tolist(), fraction=0.05, pad=0.02, label="pixel value")
        fig.suptitle(title, fontsize=10)
        try:
            return _atomic(path, lambda p: fig.savefig(p, dpi=self.dpi, format="png"))
        finally:
            plt.close(fig)

    # ------------------------------------------------------------- animation frame
    def _figure(self):
        import matplotlib.pyplot as plt

        if self._fig is None:
            fig = plt.figure(figsize=(10.0, 5.0), dpi=self.dpi)
            grid = fig.add_gridspec(
                2,
                1,
                height_ratios=(1.5, 1.0),
                hspace=0.45,
                left=0.07,
                right=0.98,
                top=0.88,
                bottom=0.1,
            )
            self._fig = (fig, fig.add_subplot(grid[0]), fig.add_subplot(grid[1]))
        return self._fig

    def animation_frame(
        self, snap: Snapshot, agent: str, frame: np.ndarray | None, step: int, policy: str
    ) -> np.ndarray:
        """One animation frame as an RGB uint8 array ``(height, width, 3)``."""
        from matplotlib.patches import Polygon, Rectangle

        fig, top, bottom = self._figure()
        top.clear()
        bottom.clear()
        row = snap.index(agent) if agent in snap.ids else None
        (s0, s1, d0, d1), (lo, hi) = self._view(snap, row)

        for lane, poly in self.lanes:
            if len(poly):
                top.add_patch(
                    Polygon(
                        poly,
                        closed=True,
                        facecolor="#d9d9d9" if lane.is_main else "#e8e0cc",
                        edgecolor="#8c8c8c",
                        linewidth=0.6,
                        zorder=1,
                    )
                )
        top.axvline(self.network.merge_s, color="#8c8c8c", linestyle=":", linewidth=1.0, zorder=1)
        for i, vid in enumerate(snap.ids):
            s, d = float(snap.s[i]), float(snap.d[i])
            if not (lo - 10.0 <= s <= hi + 10.0):
                continue
            length, width = float(snap.length[i]), float(snap.width[i])
            is_agent = vid == agent
            top.add_patch(
                Rectangle(
                    (s - length / 2, d - width / 2),
                    length,
                    width,
                    angle=float(np.degrees(snap.heading[i])),
                    rotation_point="center",
                    facecolor=ROLE_COLOURS[int(snap.role[i])],
                    edgecolor="black" if is_agent or snap.collided[i] else "none",
                    linewidth=1.5 if is_agent else 0.8,
                    zorder=3,
                )
            )
            if snap.role[i] != HV:
                top.annotate(
                    vid,
                    (s, d + width / 2 + 0.4),
                    ha="center",
                    va="bottom",
                    fontsize=6,
                    zorder=4,
                    annotation_clip=True,
                )
        if row is not None:
            top.add_patch(
                Rectangle(
                    (s0, d0),
                    s1 - s0,
                    d1 - d0,
                    fill=False,
                    edgecolor="#2ca02c",
                    linestyle="--",
                    linewidth=1.0,
                    zorder=2,
                )
            )
        top.set_xlim(lo, hi)
        top.set_ylim(*self.d_lim)
        top.set_xlabel("s [m]", fontsize=8)
        top.set_ylabel("d [m]", fontsize=8)
        top.tick_params(labelsize=7)
        merged = (
            "merged"
            if snap.mission_merged
            else ("on the ramp" if snap.mission_present else "absent")
        )
        top.set_title(
            f"t = {snap.time_s:4.1f} s   step {step}   policy {policy}   mission vehicle {merged}",
            fontsize=10,
            loc="left",
        )
        handles = [Rectangle((0, 0), 1, 1, facecolor=ROLE_COLOURS[r]) for r in (HV, AV, MISSION)]
        top.legend(
            handles,
            ["HV", "AV", "mission"],
            loc="lower right",
            bbox_to_anchor=(1.0, 1.0),
            fontsize=7,
            ncol=3,
            frameon=False,
            borderaxespad=0.2,
        )

        if frame is not None and row is not None:
            rgb = composite(
                frame, speed_channel=self.cfg.speed_channel, beacons=self._beacons
            )  # (H, W, 3): rows along s, columns along d
            bottom.imshow(
                np.transpose(rgb, (1, 0, 2)),
                origin="lower",
                extent=(s0, s1, d0, d1),
                interpolation="nearest",
                aspect="auto",
            )
            bottom.set_xlim(s0, s1)
            bottom.set_title(
                f"{agent}'s VelocityMap: layout grey, AVs green, HVs blue, mission red; "
                f"brightness {COMPOSITE_MIN_BRIGHTNESS:g} + {1 - COMPOSITE_MIN_BRIGHTNESS:g} Z",
                fontsize=9,
            )
        else:
            bottom.set_facecolor("black")
            bottom.set_xticks([])
            bottom.set_yticks([])
            bottom.text(
                0.5,
                0.5,
                f"{agent} has left the network",
                color="white",
                ha="center",
                va="center",
                transform=bottom.transAxes,
            )
        bottom.set_xlabel("s [m]", fontsize=8)
        bottom.set_ylabel("d [m]", fontsize=8)
        bottom.tick_params(labelsize=7)
        fig.canvas.draw()
        return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()

    # ------------------------------------------------------------- quick frame
    def quick_frame(self, snap: Snapshot, agent: str, frame: np.ndarray | None) -> np.ndarray:
        """The top view and the agent's VelocityMap as one RGB uint8 array, drawn with
        numpy alone (no text): what ``render_mode="rgb_array"`` returns, in a few
        milliseconds (``scripts/bench_render.py``) where :meth:`animation_frame` takes
        matplotlib's second. Road grey (ramps beige), HV blue, AV green, mission orange,
        the agent outlined in black; the frame's window dashed green; below it the
        VelocityMap composite (:func:`composite`), aligned along s."""
        row = snap.index(agent) if agent in snap.ids else None
        (s0, s1, d0, d1), (lo, hi) = self._view(snap, row)
        dl, dh = self.d_lim
        width = int(round((hi - lo) * QUICK_PX_PER_M_S))
        height = max(1, int(round((dh - dl) * QUICK_PX_PER_M_D)))
        top = np.full((height, width, 3), 255, np.uint8)

        def col(s):
            return np.clip(((np.asarray(s) - lo) * QUICK_PX_PER_M_S).astype(int), 0, width - 1)

        def rowpx(d):  # d grows upwards: row 0 is the top
            return np.clip(((dh - np.asarray(d)) * QUICK_PX_PER_M_D).astype(int), 0, height - 1)

        ys = np.arange(height)
        for strip, colour in self._quick_lanes:
            keep = (strip[0] >= lo - 2.0) & (strip[0] <= hi + 2.0)
            if not keep.any():
                continue
            s, d, half = strip[0][keep], strip[1][keep], strip[2][keep]
            r0, r1 = rowpx(d + half), rowpx(d - half)
            inside = (ys[None, :] >= r0[:, None]) & (ys[None, :] <= r1[:, None])
            k, y = np.nonzero(inside)
            c = col(s)[k]
            for dx in range(int(np.ceil(QUICK_PX_PER_M_S)) + 1):  # 1 m samples, no gaps
                top[y, np.minimum(c + dx, width - 1)] = colour
        merge = int(col(self.network.merge_s))
        top[::4, merge] = (140, 140, 140)
        for i in np.flatnonzero((snap.s >= lo - 10.0) & (snap.s <= hi + 10.0)):
            half_l, half_w = 0.5 * float(snap.length[i]), 0.5 * float(snap.width[i])
            c0, c1 = col(snap.s[i] - half_l), col(snap.s[i] + half_l)
            r0, r1 = rowpx(snap.d[i] + half_w), rowpx(snap.d[i] - half_w)
            if snap.ids[i] == agent or snap.collided[i]:
                top[max(r0 - 1, 0) : r1 + 2, max(c0 - 1, 0) : c1 + 2] = 0
            top[r0 : r1 + 1, c0 : c1 + 1] = QUICK_ROLE_COLOURS[int(snap.role[i])]
        if row is not None:  # the frame's window, dashed
            c0, c1, r0, r1 = int(col(s0)), int(col(s1)), int(rowpx(d1)), int(rowpx(d0))
            top[r0, c0:c1:3] = top[r1, c0:c1:3] = (44, 160, 44)
            top[r0:r1:3, c0] = top[r0:r1:3, c1] = (44, 160, 44)
        if frame is None or row is None:
            bottom = np.zeros((QUICK_MAP_HEIGHT_PX, width, 3), np.uint8)
        else:
            rgb = composite(
                frame, speed_channel=self.cfg.speed_channel, beacons=self._beacons
            )  # (s, d, 3)
            image = (np.transpose(rgb, (1, 0, 2))[::-1] * 255).astype(np.uint8)  # (d up, s, 3)
            c0, c1 = int(col(s0)), int(col(s1))
            xs = np.linspace(0, image.shape[1] - 1, max(c1 - c0, 1)).astype(int)
            ys_map = np.linspace(0, image.shape[0] - 1, QUICK_MAP_HEIGHT_PX).astype(int)
            bottom = np.zeros((QUICK_MAP_HEIGHT_PX, width, 3), np.uint8)
            bottom[:, c0 : c0 + len(xs)] = image[ys_map][:, xs]
        return np.concatenate([top, np.full((2, width, 3), 255, np.uint8), bottom])

    @property
    def _quick_lanes(self) -> list[tuple[np.ndarray, tuple[int, int, int]]]:
        """Per lane: (s, d, half width) samples and its colour, computed once."""
        if self._quick is None:
            out = []
            for lane, _ in self.lanes:
                s, d = np.asarray(lane.s, float), np.asarray(lane.d, float)
                if s.size < 2:
                    continue
                half = np.full(s.size, 0.5 * lane.width_m)
                out.append(
                    (np.stack([s, d, half]), (217, 217, 217) if lane.is_main else (232, 224, 204))
                )
            self._quick = out
        return self._quick

    def close(self) -> None:
        if self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig[0])
            self._fig = None


def write_animation(frames: list[np.ndarray], path: Path, fps: float) -> Path:
    import imageio.v3 as iio

    if path.suffix == ".gif":
        return _atomic(
            path,
            lambda p: iio.imwrite(
                p, np.stack(frames), extension=".gif", duration=1000.0 / fps, loop=0
            ),
        )
    return _atomic(path, lambda p: iio.imwrite(p, np.stack(frames), extension=".mp4", fps=fps))


# ---------------------------------------------------------------------- episode
def render_episode(
    env,
    policy,
    out: Path,
    *,
    steps=DEFAULT_STEPS,
    agent: str | None = None,
    seed: int = 0,
    fmt: str = "gif",
    fps: float = 3.0,
    dpi: int = 100,
    progress: bool = True,
    policy_name: str = "",
) -> dict:
    """Run one episode of ``env`` (a velocity_map MergeParallelEnv) and write the pictures.
    ``policy`` is a rollout policy ``(env, observations) -> {agent: action}``
    (:mod:`symco_sumo.rollout`: a scripted policy wrapped by ``scripted``, or a checkpoint's
    ``greedy_policy``).

    Returns ``{"agent": ..., "pngs": [...], "animation": path, "preview": path,
    "steps_run": n, "missing_steps": [...]}``.
    """
    from tqdm.auto import tqdm

    if agent is not None and agent not in env.possible_agents:
        raise ConfigError(
            f"--agent: {agent!r} is not an agent of this environment; "
            f"choose from {', '.join(env.possible_agents)}"
        )
    last = env.max_policy_steps
    late = [k for k in steps if k > last]
    if late:
        raise ConfigError(
            f"--steps: {', '.join(map(str, late))} past the episode's last policy step {last} "
            f"(raise --episode-seconds)"
        )
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    anim_path = out / f"episode.{fmt}"
    preview_path = out / "preview.png"
    for stale in [anim_path, preview_path, *out.glob("velocity_map_*_step*.png")]:
        stale.unlink(missing_ok=True)

    obs, _ = env.reset(seed=seed)
    snap = env.snapshot
    if agent is None:
        agent = guide_agent(snap, list(env.agents))
    elif agent not in env.agents:
        raise ConfigError(f"--agent: {agent!r} is not in the simulation at t = 0 with seed {seed}")
    renderer = EpisodeRenderer(env.network, env.observer.rasterizer, dpi=dpi)
    wanted = set(steps)
    net_name = env.network.net_path.name.split(".")[0]
    pngs: list[Path] = []
    frames: list[np.ndarray] = []
    step = 0
    bar = tqdm(
        total=last,
        desc=f"render {policy_name or 'episode'}",
        unit="step",
        disable=not progress,
        dynamic_ncols=True,
    )
    try:
        while True:
            current = {
                a: o[:, -1] for a, o in obs.items() if a in snap.ids
            }  # newest frame (C, H, W)
            if step in wanted:
                for a in sorted(current):
                    title = (
                        f"{a}'s VelocityMap at step {step} (t = {snap.time_s:.1f} s), "
                        f"{net_name}, seed {seed}"
                    )
                    pngs.append(
                        renderer.channels_png(
                            current[a],
                            snap,
                            snap.index(a),
                            title,
                            out / f"velocity_map_{a}_step{step}.png",
                        )
                    )
            frames.append(
                renderer.animation_frame(snap, agent, current.get(agent), step, policy_name)
            )
            if not env.agents:
                break
            obs, _, _, _, _ = env.step(policy(env, obs))
            snap = env.snapshot
            step += 1
            bar.update(1)
    finally:
        bar.close()
        renderer.close()
    write_animation(frames, anim_path, fps)
    import imageio.v3 as iio

    _atomic(preview_path, lambda p: iio.imwrite(p, frames[len(frames) // 2], extension=".png"))
    return {
        "agent": agent,
        "pngs": pngs,
        "animation": anim_path,
        "preview": preview_path,
        "steps_run": step,
        "missing_steps": sorted(k for k in wanted if k > step),
    }
