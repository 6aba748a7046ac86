"""``symco inspect``: the scenario report — detected geometry and the premise probes."""

from __future__ import annotations

from symco_sumo.commands.common import (
    add_quiet,
    add_scenario_args,
    env_options,
    nonneg_int,
    positive_int,
)


def register(sub) -> None:
    p = sub.add_parser(
        "inspect",
        help="scenario report: detected geometry and whether the merge needs cooperation",
        description="Print what was detected in a network (main road and its lanes, every on-ramp and "
        "the one used, acceleration lane, merge point, speed limits) and a competitiveness "
        "table measured with scripted probes on the same seeds: idle AVs; each single AV "
        "yielding while the others drive carefully without cooperating; the cooperative "
        "formation — merged %, merge failed %, crashed % with 95 % CIs. The paper's "
        "premise holds when idle and every single yield fail and the formation merges.",
    )
    add_scenario_args(p)
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=30,
        metavar="N",
        help="episodes per probe; default 30",
    )
    p.add_argument(
        "--seed", type=nonneg_int, default=0, metavar="S", help="first episode seed; default 0"
    )
    p.add_argument(
        "--out", default=None, metavar="DIR", help="also write DIR/report.json and DIR/report.md"
    )
    add_quiet(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from symco_sumo.commands.common import prepare_out
    from symco_sumo.environment import make_config
    from symco_sumo.scenario_report import report_markdown, scenario_report, write_report

    config = make_config(**env_options(args))
    out = prepare_out(args.out, ["report.json", "report.md"]) if args.out else None
    report = scenario_report(config, args.episodes, args.seed, progress=not args.quiet)
    print(report_markdown(report), end="")
    if out is not None:
        json_path, md_path = write_report(report, out)
        print(f"wrote {json_path} and {md_path}")
    return 0
