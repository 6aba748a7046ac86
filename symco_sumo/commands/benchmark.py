"""``symco benchmark``: a declared suite for a list of policies (symco_sumo.benchmark)."""

from __future__ import annotations

from pathlib import Path

from symco_sumo.commands.common import add_quiet, positive_int
from symco_sumo.errors import ConfigError

DEFAULT_OUT = "docs/results/benchmark"


def _default_policies() -> list[str]:
    """The two scripted baselines and every shipped model (models/*.pt)."""
    from symco_sumo.benchmark.contenders import _models_dir

    return ["idle", "cooperative", *sorted(p.stem for p in _models_dir().glob("*.pt"))]


def register(sub) -> None:
    from symco_sumo.benchmark import SUITES

    p = sub.add_parser(
        "benchmark",
        help="run a benchmark suite (networks x density x AV share x randomness) for policies",
        description="Play every cell of a suite (each network in demand mode at each density, AV "
        "share and randomness level, the same seeds for every policy) with each policy, and write "
        "episodes.csv, policies.csv (crashed, merge failed, TTC conflicts, HV hard braking and "
        "time loss, throughput, with 95 %% CIs), paired.csv (each policy against the reference on "
        "the same episodes), cells.csv, networks.csv, results.md and heat maps to OUT. Resumable: "
        "a rerun into OUT plays only what it lacks. docs/benchmark.md.",
    )
    p.add_argument(
        "--suite",
        default="standard",
        metavar="NAME|FILE",
        help=f"a shipped suite ({', '.join(SUITES)}; default standard) or a .toml file "
        "declaring one (docs/benchmark.md)",
    )
    p.add_argument(
        "--policies",
        nargs="+",
        default=None,
        metavar="P",
        help="scripted policies (idle, cooperative, careful, random), shipped model names, run "
        "folders, weights files or sb3:ALGO:FILE.zip; default: idle, cooperative and every "
        "shipped model",
    )
    p.add_argument(
        "--reference",
        default=None,
        metavar="P",
        help="the policy the others are paired against (default cooperative, the scripted "
        "formation, when it is listed; else the first)",
    )
    p.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help=f"output folder (default {DEFAULT_OUT}/SUITE)",
    )
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=None,
        metavar="N",
        help="episodes per cell (default: the suite's)",
    )
    p.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        metavar="N",
        help="cells played at once, each in its own process (default 1)",
    )
    p.add_argument(
        "--ray",
        default=None,
        metavar="ADDRESS",
        help="play the cells as Ray tasks: auto (a running cluster), an address, or local "
        "(start Ray here); needs pip install 'symco-sumo[ray]'",
    )
    p.add_argument(
        "--generated-dir",
        default="runs/generated",
        metavar="DIR",
        help="where gen:A-B and import: networks are built and found (default runs/generated)",
    )
    p.add_argument(
        "--no-ssm",
        action="store_true",
        help="no SUMO SSM device: TTC, DRAC and PET stay empty (about 1.15x faster per step)",
    )
    p.add_argument("--list", action="store_true", help="list the shipped suites and exit")
    add_quiet(p)
    p.set_defaults(func=run)


def _command(args, labels: list[str], out: Path) -> str:
    """The command line that plays this sitting, written out in full."""
    import shlex

    parts = ["symco", "benchmark", "--suite", args.suite, "--policies", *labels]
    for flag, value in (
        ("--reference", args.reference),
        ("--episodes", args.episodes),
        ("--ray", args.ray),
    ):
        if value is not None:
            parts += [flag, str(value)]
    if args.workers > 1:
        parts += ["--workers", str(args.workers)]
    if args.no_ssm:
        parts.append("--no-ssm")
    return shlex.join([*parts, "--out", str(out)])


def run(args) -> int:
    import dataclasses

    from symco_sumo.benchmark import SUITES, load_suite
    from symco_sumo.benchmark.contenders import contender
    from symco_sumo.benchmark.report import write_report
    from symco_sumo.benchmark.runner import resolve_networks, run_benchmark

    if args.list:
        for s in SUITES.values():
            cells = len(s.networks) * len(s.flows_veh_h_lane) * len(s.av_shares) * len(s.randomness)
            print(f"{s.name}: {s.description} ({cells}+ cells x {s.episodes} episodes)")
        return 0
    if args.ray and args.workers > 1:
        raise ConfigError("give --workers or --ray, not both")
    suite = load_suite(args.suite)
    if args.episodes is not None:
        suite = dataclasses.replace(suite, episodes=args.episodes)
    labels = args.policies if args.policies is not None else _default_policies()
    if not labels:
        raise ConfigError("--policies: give at least one policy")
    if len(set(labels)) != len(labels):
        raise ConfigError(f"--policies: a policy repeats in {labels}")
    contenders = [contender(label) for label in labels]
    if args.reference is not None and args.reference not in labels:
        raise ConfigError(f"--reference: {args.reference!r} is not one of --policies {labels}")
    out = Path(args.out or f"{DEFAULT_OUT}/{suite.name}")
    networks = resolve_networks(suite.networks, args.generated_dir)
    run_benchmark(
        suite,
        contenders,
        out,
        networks=networks,
        reference=args.reference,
        workers=args.workers,
        ray=args.ray,
        ssm=not args.no_ssm,
        progress=not args.quiet,
        command=_command(args, labels, out),
    )
    for path in write_report(out):
        print(f"wrote {path}")
    return 0
