"""What every command shares: argument types, the scenario and reward options, and the
translation of those options into :class:`~symco_sumo.config.EnvConfig` fields."""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

from symco_sumo.config import FCD_FORMATS, MISSIONS, SETTINGS, TrafficConfig
from symco_sumo.errors import ConfigError

BACKENDS = ("libsumo", "traci")
DEVICES = ("auto", "cpu", "cuda")


# ---------------------------------------------------------------------- arg types
def _int_at_least(minimum: int, rule: str):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {rule}, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected {rule}, got {value}")
        return value

    return parse


positive_int = _int_at_least(1, "a positive integer")
nonneg_int = _int_at_least(0, "an integer >= 0")

_TRAFFIC = TrafficConfig()  # the defaults the help texts quote (one source: TrafficConfig)


def finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def positive_float(text: str) -> float:
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {value}")
    return value


def nonneg_float(text: str) -> float:
    value = finite_float(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got {value}")
    return value


def sight_pair(text: str) -> tuple[float, float]:
    """``BEHIND:AHEAD`` [m], two distances >= 0 (a formation's sight, ``cooperative_view``)."""
    behind, _, ahead = text.partition(":")
    try:
        b, a = float(behind), float(ahead)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected BEHIND:AHEAD in metres, got {text!r}") from None
    if not (0 <= b < math.inf and 0 <= a < math.inf):
        raise argparse.ArgumentTypeError(f"expected finite distances >= 0, got {text!r}")
    return b, a


def unit_float(text: str) -> float:
    value = finite_float(text)
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError(f"expected a number in [0, 1], got {value}")
    return value


def randomness_levels(text: str) -> tuple[float, ...]:
    """``low,medium,high`` (or numbers, comma separated) as spread factors."""
    from symco_sumo.config import parse_randomness

    parts = [p for p in text.replace(",", " ").split() if p]
    if not parts:
        raise argparse.ArgumentTypeError("expected randomness levels such as low,medium,high")
    try:
        return tuple(parse_randomness(p) for p in parts)
    except ConfigError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def edge_list(text: str) -> tuple[str, ...]:
    edges = tuple(e for e in text.replace(",", " ").split() if e)
    if not edges:
        raise argparse.ArgumentTypeError("expected one or more edge ids")
    return edges


# ---------------------------------------------------------------------- shared options
def add_scenario_args(
    p: argparse.ArgumentParser, networks_help: str | None = None, shield_note: str = "default off"
) -> None:
    """The scenario options; ``networks_help`` adds ``--networks`` (a pool) with that help,
    ``shield_note`` ends ``--shield``'s help (what its default is)."""
    g = p.add_argument_group("scenario")
    x = g.add_mutually_exclusive_group()
    x.add_argument(
        "--scenario",
        default=None,
        metavar="NAME",
        help="a shipped scenario (see `symco scenarios`); default merge_paper",
    )
    x.add_argument(
        "--net",
        default=None,
        metavar="PATH",
        help="any SUMO .net.xml with an on-ramp (or a scenario .toml)",
    )
    if networks_help:
        x.add_argument("--networks", nargs="+", default=None, metavar="NET", help=networks_help)
        g.add_argument(
            "--generated-dir",
            dest="generated_dir",
            default="runs/generated",
            metavar="DIR",
            help="where gen:A-B networks are built and found (default runs/generated)",
        )
    g.add_argument(
        "--routes",
        default=None,
        metavar="FILE",
        help="extra background demand (.rou.xml) loaded beside the episode's vehicles",
    )
    g.add_argument(
        "--main-route",
        type=edge_list,
        default=None,
        metavar="EDGES",
        help="override the detected main road: edge ids, comma- or space-separated",
    )
    g.add_argument(
        "--ramp-edge", default=None, metavar="EDGE", help="override the detected on-ramp edge"
    )
    g.add_argument(
        "--mission",
        choices=MISSIONS,
        default=None,
        help="mission vehicle human-driven (hv) or autonomous (av); default hv, or the "
        "mission a --checkpoint was trained with",
    )
    g.add_argument(
        "--randomness",
        default="low",
        metavar="LEVEL",
        help="spawn spread: low (1x), medium (2x), high (4x) or a positive number; default low",
    )
    g.add_argument(
        "--episode-seconds",
        type=positive_float,
        default=None,
        metavar="S",
        help="episode length in simulated seconds; default: what the network needs "
        "(until the mission can have driven its acceleration lane, + 10 s; at least 18)",
    )
    g.add_argument(
        "--platoon",
        default=None,
        metavar="PATTERN",
        help=f"platoon front to back, A = AV, H = HV (default {_TRAFFIC.platoon})",
    )
    g.add_argument(
        "--mission-slot",
        type=nonneg_int,
        default=None,
        metavar="I",
        help="platoon slot (0 = head) the mission vehicle meets at the merge point "
        f"(default {_TRAFFIC.mission_slot})",
    )
    g.add_argument(
        "--spacing-m",
        type=positive_float,
        default=None,
        metavar="M",
        help=f"platoon centre-to-centre spacing in metres (default {_TRAFFIC.spacing_m:g})",
    )
    g.add_argument(
        "--platoon-speed",
        type=positive_float,
        default=None,
        metavar="MPS",
        help=f"initial platoon speed in m/s (default {_TRAFFIC.platoon_speed_mps:g})",
    )
    g.add_argument(
        "--demand",
        choices=("platoon", "flow"),
        default=None,
        help="traffic: the paper's platoon on the lane the ramp joins (platoon, the default), "
        "or human traffic on every main lane and the ramp with AVs among it (flow; "
        "docs/scenario.md)",
    )
    g.add_argument(
        "--flow",
        type=positive_float,
        default=None,
        metavar="VEH_H",
        help=f"flow: vehicles per hour on each main lane (default {_TRAFFIC.flow_veh_h_lane:g})",
    )
    g.add_argument(
        "--ramp-flow",
        type=nonneg_float,
        default=None,
        metavar="VEH_H",
        help=f"flow: vehicles per hour behind the mission vehicle on the ramp (default "
        f"{_TRAFFIC.ramp_flow_veh_h:g})",
    )
    g.add_argument(
        "--av-share",
        type=unit_float,
        default=None,
        metavar="P",
        help=f"flow: the share of AVs in the traffic, the agents aside (default {_TRAFFIC.av_share:g})",
    )
    g.add_argument(
        "--perception-range-m",
        type=positive_float,
        default=100.0,
        metavar="M",
        help="V2V perception range of each AV in metres (default 100)",
    )
    g.add_argument(
        "--no-v2v", action="store_true", help="each AV sees only its own perception range"
    )
    g.add_argument(
        "--v2v-share",
        type=unit_float,
        default=None,
        metavar="P",
        help="V2V: the share of AVs that are connected, drawn per episode (default 1: all)",
    )
    g.add_argument(
        "--v2v-delay",
        type=nonneg_int,
        default=None,
        metavar="STEPS",
        help="V2V: messages arrive this many policy steps late (default 0)",
    )
    g.add_argument(
        "--v2v-loss",
        type=unit_float,
        default=None,
        metavar="P",
        help="V2V: each message is lost with this probability (default 0)",
    )
    g.add_argument(
        "--no-ssm",
        action="store_true",
        help="no SUMO SSM device: the TTC, DRAC and PET metrics stay empty (a little faster)",
    )
    g.add_argument(
        "--backend",
        choices=BACKENDS,
        default="libsumo",
        help="libsumo (in-process, fast; default) or traci (socket; needed for --gui)",
    )
    g.add_argument(
        "--gui", action="store_true", help="run sumo-gui (needs --backend traci and a display)"
    )
    add_shield_args(g, shield_note)


def add_shield_args(g, default_note: str = "default off", short: bool = False) -> None:
    """``--shield`` / ``--no-shield`` and ``--shield-margin-m`` (EnvConfig.shield, shield_margin_m)."""
    what = (
        "the safety shield: unsafe AV requests become Idle or Decelerate (docs/scenario.md)"
        if short
        else "the safety shield: an AV request that would leave it unable to brake behind its "
        "leader (or, for a lane change, its new follower unable to brake behind it) is "
        "replaced by Idle or Decelerate before it reaches SUMO (docs/scenario.md)"
    )
    g.add_argument(
        "--shield",
        action=argparse.BooleanOptionalAction,
        default=None,
        help=f"{what}; {default_note}",
    )
    g.add_argument(
        "--shield-margin-m",
        dest="shield_margin_m",
        type=nonneg_float,
        default=None,
        metavar="M",
        help="gap in metres the shield keeps (default 2)",
    )


def shield_note(config) -> str:
    """``", shield on (margin M m)"`` for a summary line when the env's shield is on, else ''."""
    return f", shield on (margin {config.shield_margin_m:g} m)" if config.shield else ""


def shield_options(args, default: dict | None = None) -> dict:
    """The EnvConfig shield fields of a command line, over those of ``default`` (e.g. a
    checkpoint's :func:`~symco_sumo.training.checkpoints.checkpoint_env`; other keys ignored)."""
    out = {k: default[k] for k in ("shield", "shield_margin_m") if default and k in default}
    if args.shield is not None:
        out["shield"] = args.shield
    if args.shield_margin_m is not None:
        out["shield_margin_m"] = args.shield_margin_m
    return out


def add_reward_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("reward (Toghi et al. 2021, Eq. 2-4)")
    g.add_argument(
        "--setting",
        type=str.upper,
        choices=tuple(SETTINGS),
        default="SC",
        help="reward preset: egoistic, cooperative, sympathetic, sympathetic-cooperative; default SC",
    )
    g.add_argument(
        "--lambda-e", type=finite_float, default=None, metavar="X", help="override lambda_E"
    )
    g.add_argument(
        "--lambda-c", type=finite_float, default=None, metavar="X", help="override lambda_C"
    )
    g.add_argument(
        "--lambda-s", type=finite_float, default=None, metavar="X", help="override lambda_S"
    )
    g.add_argument(
        "--eta",
        type=positive_float,
        default=None,
        metavar="X",
        help="override eta (sympathy distance scale)",
    )
    g.add_argument(
        "--psi",
        type=finite_float,
        default=None,
        metavar="X",
        help="override psi (sympathy distance exponent)",
    )


def trained_scenario(args, trained: dict) -> dict:
    """The EnvConfig fields a checkpoint was trained with that its command line does not
    override: its mission (unless ``--mission``) and its traffic (unless a platoon option
    is given), so that a network is played in the episodes it learned."""
    out = {}
    if getattr(args, "mission", None) is None:
        out["mission"] = trained["mission"]
    flags = (
        "platoon",
        "mission_slot",
        "spacing_m",
        "platoon_speed",
        "demand",
        "flow",
        "ramp_flow",
        "av_share",
    )
    if all(getattr(args, f, None) is None for f in flags):
        out["traffic"] = trained["traffic"]
    return out


def env_options(args) -> dict:
    """EnvConfig fields from the scenario (and reward) options of a command."""
    from symco_sumo.config import (
        CommsConfig,
        RewardConfig,
        SafetyConfig,
        TrafficConfig,
        parse_randomness,
    )

    if args.gui and args.backend != "traci":
        raise ConfigError("--gui needs --backend traci")
    overrides = {
        k: getattr(args, a)
        for k, a in (
            ("lambda_e", "lambda_e"),
            ("lambda_c", "lambda_c"),
            ("lambda_s", "lambda_s"),
            ("eta", "eta"),
            ("psi", "psi"),
        )
        if getattr(args, a, None) is not None
    }
    traffic = {
        k: v
        for k, v in (
            ("platoon", args.platoon),
            ("mission_slot", args.mission_slot),
            ("spacing_m", args.spacing_m),
            ("platoon_speed_mps", args.platoon_speed),
            ("demand", getattr(args, "demand", None)),
            ("flow_veh_h_lane", getattr(args, "flow", None)),
            ("ramp_flow_veh_h", getattr(args, "ramp_flow", None)),
            ("av_share", getattr(args, "av_share", None)),
        )
        if v is not None
    }
    networks = getattr(args, "networks", None)
    if networks:
        from symco_sumo.scenarios import expand_networks

        if args.routes or args.main_route or args.ramp_edge:
            raise ConfigError(
                "--networks: --routes, --main-route and --ramp-edge apply to one network; put "
                "them in a scenario.toml beside each .net.xml instead"
            )
        networks = expand_networks(networks, args.generated_dir)
    opts = dict(
        networks=networks or (),
        traffic=TrafficConfig.from_dict(traffic),
        perception_range_m=args.perception_range_m,
        v2v=not args.no_v2v,
        comms=CommsConfig(
            **{
                k: v
                for k, v in (
                    ("share", getattr(args, "v2v_share", None)),
                    ("delay_steps", getattr(args, "v2v_delay", None)),
                    ("loss", getattr(args, "v2v_loss", None)),
                )
                if v is not None
            }
        ),
        safety=SafetyConfig(ssm=not getattr(args, "no_ssm", False)),
        scenario=None if (args.net or networks) else (args.scenario or "merge_paper"),
        net_path=args.net,
        routes_path=args.routes,
        main_route=args.main_route,
        ramp_edge=args.ramp_edge,
        mission=args.mission or "hv",
        randomness=parse_randomness(args.randomness),
        episode_s=args.episode_seconds,
        backend=args.backend,
        gui=args.gui,
        **shield_options(args),
    )
    if getattr(args, "setting", None) is not None:
        opts["reward"] = RewardConfig.preset(args.setting, **overrides)
    return opts


def add_fcd_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fcd-output",
        default=None,
        metavar="DIR",
        help="write SUMO's FCD trajectories, one file per episode (DIR/episode_00000.xml, ...)",
    )
    p.add_argument(
        "--fcd-format",
        choices=FCD_FORMATS,
        default=None,
        help="the format SUMO writes each FCD file in: xml (default), xml.gz (the same XML, "
        "~1/10 of the size), csv or parquet (SUMO's tabular output, columns named as the "
        "XML attributes; symco_sumo.fcd.read_fcd reads all four); needs --fcd-output",
    )


def fcd_options(args) -> tuple[str | None, str]:
    """``(fcd dir, format)``; a format without a directory is an error, not ignored."""
    if args.fcd_format is not None and args.fcd_output is None:
        raise ConfigError("--fcd-format needs --fcd-output DIR (where the FCD files go)")
    if args.fcd_output is not None:
        make_dir(args.fcd_output, "--fcd-output")
        clear_fcd_dir(args.fcd_output)
    return args.fcd_output, args.fcd_format or "xml"


def make_dir(path, option: str = "--out") -> Path:
    """Create the directory ``path`` of ``option``; a path that is a file, lies under a
    file, cannot be created or is not writable is a ConfigError naming it."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ConfigError(f"{path}: {option} is a file, not a directory")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(
            f"{path}: cannot create the {option} directory ({exc.strerror})"
        ) from None
    try:  # root passes os.access everywhere, /proc included: try a real file
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError as exc:
        raise ConfigError(
            f"{path}: cannot write in the {option} directory ({exc.strerror})"
        ) from None
    return path


def clear_fcd_dir(path) -> None:
    """Remove an earlier run's episode files (``episode_*.xml|xml.gz|csv|parquet``, finished
    or not) so that a rerun with fewer episodes leaves only its own."""
    path = Path(path)
    if not path.is_dir():
        return
    for f in path.iterdir():
        if f.name.startswith("episode_") and f.name.endswith(
            (".xml", ".xml.gz", ".csv", ".parquet", ".part")
        ):
            f.unlink()


def remove_partial_fcd(path) -> None:
    """Remove unfinished FCD files (``episode_K.<format>.part``): after an env is closed,
    any left is an episode cut short (e.g. SIGTERM while SUMO was starting), never a result."""
    if path is not None and Path(path).is_dir():
        for f in Path(path).glob("episode_*.part"):
            f.unlink(missing_ok=True)


def add_quiet(p: argparse.ArgumentParser) -> None:
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def prepare_out(out, files: list[str]) -> Path:
    """Make the output directory ``out`` and remove the results of an earlier run in it
    (a stale result must not survive a failed run). A path that is a file, lies under a
    file or cannot be created is an error naming it."""
    out = make_dir(out, "--out")
    for f in files:
        p = out / f
        if p.exists():
            p.unlink()
    return out


def print_summary(summary, header: str) -> None:
    print(header)
    print(summary.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
