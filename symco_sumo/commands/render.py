"""``symco render``: pictures of one episode — VelocityMap channels and an animation
(the drawing is :mod:`symco_sumo.render`)."""

from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path
from typing import cast

from symco_sumo.commands.common import (
    add_quiet,
    add_scenario_args,
    env_options,
    make_dir,
    nonneg_int,
    positive_float,
    positive_int,
    shield_options,
    trained_scenario,
)
from symco_sumo.errors import SymcoError
from symco_sumo.observe.config import VELOCITY_MAP_PRESETS, VelocityMapConfig, observation_config
from symco_sumo.policies import POLICIES
from symco_sumo.render import DEFAULT_STEPS


def step_list(text: str) -> tuple[int, ...]:
    """``"0,5,10"`` -> ``(0, 5, 10)``: sorted, unique, each >= 0."""
    parts = [p for p in text.replace(",", " ").split() if p]
    if not parts:
        raise argparse.ArgumentTypeError("expected policy steps such as 0,4,8")
    steps = []
    for p in parts:
        try:
            k = int(p)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected integers >= 0, got {p!r}") from None
        if k < 0:
            raise argparse.ArgumentTypeError(f"expected integers >= 0, got {k}")
        steps.append(k)
    return tuple(sorted(set(steps)))


def register(sub) -> None:
    p = sub.add_parser(
        "render",
        help="pictures of one episode: VelocityMap channels and an animation",
        description="Run one episode with a scripted policy (or a trained checkpoint, greedy in every AV) "
        "and write every agent's VelocityMap "
        "channels at chosen steps (DIR/velocity_map_<agent>_step<k>.png), an animation "
        "of the road beside one agent's VelocityMap (DIR/episode.gif) and its middle "
        "frame (DIR/preview.png).",
    )
    add_scenario_args(
        p, shield_note="default: as the checkpoint was trained (off for a scripted policy)"
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--policy",
        choices=POLICIES,
        default=None,
        help="scripted policy of every AV; default cooperative",
    )
    src.add_argument(
        "--checkpoint",
        default=None,
        metavar="PATH",
        help="a trained network instead, greedy in every AV: a run directory (its best.pt, "
        "as symco evaluate picks) or a weights file such as models/NAME.pt",
    )
    p.add_argument(
        "--seed", type=nonneg_int, default=0, metavar="S", help="episode seed; default 0"
    )
    p.add_argument(
        "--out", default="runs/render", metavar="DIR", help="output directory; default runs/render"
    )
    p.add_argument(
        "--steps",
        type=step_list,
        default=DEFAULT_STEPS,
        metavar="K,K,...",
        help="policy steps at which to write channel PNGs; default 0,4,8,12",
    )
    p.add_argument(
        "--agent",
        default=None,
        metavar="AGENT",
        help="whose VelocityMap the animation shows (e.g. av_2); default the guide AV, "
        "the nearest AV behind the mission vehicle at t = 0",
    )
    p.add_argument(
        "--preset",
        choices=VELOCITY_MAP_PRESETS,
        default=None,
        help="VelocityMap size: paper (512 x 64 px) or cpu (64 x 16 px); default paper, "
        "or with --checkpoint the size the network was trained on",
    )
    p.add_argument(
        "--format",
        choices=("gif", "mp4"),
        default="gif",
        help="animation format; mp4 needs imageio-ffmpeg; default gif",
    )
    p.add_argument(
        "--fps",
        type=positive_float,
        default=3.0,
        metavar="N",
        help="animation frames (policy steps) per second; default 3",
    )
    p.add_argument(
        "--dpi",
        type=positive_int,
        default=100,
        metavar="N",
        help="resolution of every picture; default 100",
    )
    add_quiet(p)
    p.set_defaults(func=run)


def render_outputs(out: Path, fmt: str) -> list[Path]:
    """The files a render writes in ``out``."""
    return [out / f"episode.{fmt}", out / "preview.png", *out.glob("velocity_map_*_step*.png")]


def run(args) -> int:
    from symco_sumo.environment import MergeParallelEnv
    from symco_sumo.policies import make_policy
    from symco_sumo.render import render_episode
    from symco_sumo.rollout import scripted

    if args.format == "mp4" and not any(
        importlib.util.find_spec(m) for m in ("imageio_ffmpeg", "av")
    ):
        raise SymcoError(
            "--format mp4 needs imageio-ffmpeg (pip install imageio-ffmpeg); or use --format gif"
        )
    opts = env_options(args)
    if args.checkpoint:
        from symco_sumo.training import greedy_policy, policy_file
        from symco_sumo.training.checkpoints import checkpoint_env

        ckpt = policy_file(args.checkpoint)
        trained = checkpoint_env(ckpt)
        observation = trained["observation"]
        opts |= shield_options(args, trained) | trained_scenario(args, trained)
        if observation.kind != "velocity_map":
            raise SymcoError(
                f"--checkpoint {args.checkpoint}: render draws VelocityMaps; this network "
                f"observes {observation.kind} (use symco simulate --fcd for its trajectories)"
            )
        wanted = (
            args.preset
            and cast(
                VelocityMapConfig, observation_config("velocity_map", preset=args.preset)
            ).stack_shape
        )
        if wanted and wanted != observation.stack_shape:
            raise SymcoError(
                f"--preset {args.preset}: the checkpoint was trained on VelocityMaps of "
                f"{observation.stack_shape} (C, T, H, W), not {wanted}; leave --preset out"
            )
        policy, _ = greedy_policy(ckpt)
        policy_name = f"checkpoint {ckpt.name}"
    else:
        observation = observation_config("velocity_map", preset=args.preset or "paper")
        policy_name = args.policy or "cooperative"
        policy = scripted(make_policy(policy_name, seed=args.seed))
    env = MergeParallelEnv(observation=observation, **opts)
    try:
        out = make_dir(args.out, "--out")
        res = render_episode(
            env,
            policy,
            out,
            steps=args.steps,
            agent=args.agent,
            seed=args.seed,
            fmt=args.format,
            fps=args.fps,
            dpi=args.dpi,
            progress=not args.quiet,
            policy_name=policy_name,
        )
    except BaseException:
        # an interrupted or failed episode's pictures are not a result (an earlier run's
        # were removed when this one started)
        if Path(args.out).is_dir():
            for f in render_outputs(Path(args.out), args.format):
                f.unlink(missing_ok=True)
        raise
    finally:
        env.close()
    print(
        f"episode of {res['steps_run']} policy steps on {env.network.net_path.name}, policy={policy_name}, "
        f"seed={args.seed}, animation shows {res['agent']}"
    )
    if res["missing_steps"]:
        print(
            f"note: the episode ended at step {res['steps_run']}; no PNGs for steps "
            f"{', '.join(map(str, res['missing_steps']))}"
        )
    print(f"wrote {len(res['pngs'])} channel PNGs, {res['animation']} and {res['preview']}")
    return 0
