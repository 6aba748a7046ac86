"""``symco experiment settings|architectures|svo`` and ``symco plot``: thin shells over
:mod:`symco_sumo.experiments`."""

from __future__ import annotations

import argparse
from pathlib import Path

from symco_sumo.commands.common import add_quiet, make_dir, positive_int
from symco_sumo.errors import SymcoError
from symco_sumo.experiments.grid import ARCHITECTURES, BUDGETS, MISSIONS, NETWORK_NAMES, SETTINGS


def _csv_list(text: str) -> list[str]:
    items = [t.strip() for t in text.split(",") if t.strip()]
    if not items:
        raise argparse.ArgumentTypeError("expected a comma-separated list")
    return items


def _float_list(text: str) -> list[float]:
    try:
        return [float(t) for t in _csv_list(text)]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated numbers, got {text!r}"
        ) from None


def run_experiment(args) -> int:
    from symco_sumo.experiments.figures import make_figures
    from symco_sumo.experiments.grid import build_trials, finished_trials, reuse_trials, run_trials
    from symco_sumo.experiments.tables import write_results

    if args.ray and args.workers > 1:
        raise SymcoError("give --workers or --ray, not both")
    trials = build_trials(
        args.experiment,
        args.out,
        budget=args.budget,
        episodes=args.episodes,
        test_episodes=args.test_episodes,
        seeds=args.seeds,
        levels=args.randomness_levels,
        settings=getattr(args, "settings", None),
        networks=getattr(args, "networks", None),
        ratios=getattr(args, "ratios", None),
        setting=getattr(args, "setting", "SC"),
        mission=getattr(args, "mission", "hv"),
        network=getattr(args, "network", "conv3d"),
        scenario=args.scenario,
        net=args.net,
    )
    if not trials:
        raise SymcoError("no trials: the filters select nothing")
    finished = finished_trials(args.reuse)
    make_dir(args.out, "--out")
    for trial, src in reuse_trials(trials, finished):
        print(f"{trial['name']}: the same run as finished {src}, copied")
    results = run_trials(
        trials,
        workers=args.workers,
        ray=args.ray,
        progress=not args.quiet,
        trial_progress=args.verbose,
    )
    skipped = sum(bool(r.get("skipped")) for r in results)
    interrupted = [r["name"] for r in results if r.get("interrupted")]
    print(
        f"{len(trials)} trials: {len(results) - skipped - len(interrupted)} run, "
        f"{skipped} already done"
        + (f", interrupted: {', '.join(interrupted)}" if interrupted else "")
    )
    try:
        write_results(args.out)
    except SymcoError:
        if not interrupted:
            raise
        print("no trial has been evaluated yet: no results written; rerun the command to continue")
        return 130
    for p in make_figures(args.out):
        if p.suffix == ".png":
            print(f"wrote {p}")
    print(f"wrote {Path(args.out) / 'results.csv'} and results.md")
    return 130 if interrupted else 0


def unfinished_trials(out: Path) -> list[str]:
    """Names of the trials under ``out/trials/`` that have no ``DONE.json``."""
    return sorted(
        d.name for d in (out / "trials").iterdir() if d.is_dir() and not (d / "DONE.json").exists()
    )


def run_plot(args) -> int:
    from symco_sumo.experiments.figures import make_figures
    from symco_sumo.experiments.tables import write_results

    out = Path(args.dir)
    if (out / "benchmark.json").is_file():  # a `symco benchmark` folder
        from symco_sumo.benchmark.report import write_report

        for p in write_report(out):
            print(f"wrote {p}")
        return 0
    if not (out / "trials").is_dir():
        raise SymcoError(
            f"{out}: not an experiment directory (no trials/) nor a benchmark folder "
            "(no benchmark.json)"
        )
    unfinished = unfinished_trials(out)
    if unfinished:
        print(
            f"note: {len(unfinished)} unfinished trial(s) (no DONE.json; their results are partial "
            f"or missing): {', '.join(unfinished)}"
        )
    write_results(out, echo=not args.quiet)
    paths = make_figures(out)
    if args.models:
        from symco_sumo.experiments.models import export_models

        make_dir(args.models, "--models")
        paths += export_models(out, args.models)
    for p in paths:
        print(f"wrote {p}")
    return 0


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--budget",
        choices=tuple(BUDGETS),
        default="full-cpu",
        help="train / test episodes per randomness level, and the training preset: "
        "full-cpu: 600 / 200, the default recipe (~25 min a trial on one core; the default); "
        "cpu: 300 / 100, the default recipe cut short; tiny: 3 / 2 (a smoke test); "
        "paper: 15,000 / 3,000 with the paper preset (the paper's protocol)",
    )
    x = p.add_mutually_exclusive_group()
    x.add_argument(
        "--scenario",
        default=None,
        metavar="NAME",
        help="the shipped scenario every trial trains and tests on (see `symco scenarios`; "
        "default merge_paper)",
    )
    x.add_argument(
        "--net",
        default=None,
        metavar="PATH",
        help="or any SUMO .net.xml with an on-ramp (or a scenario .toml); read before any trial "
        "starts, and part of each trial's definition",
    )
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=None,
        metavar="N",
        help="training episodes per trial (overrides the budget)",
    )
    p.add_argument(
        "--test-episodes",
        dest="test_episodes",
        type=positive_int,
        default=None,
        metavar="N",
        help="test episodes per randomness level (overrides the budget)",
    )
    p.add_argument(
        "--seeds",
        type=positive_int,
        default=1,
        metavar="N",
        help="training seeds per configuration: 0..N-1 (default 1)",
    )
    p.add_argument(
        "--randomness-levels",
        dest="randomness_levels",
        type=_csv_list,
        default=["low", "medium", "high"],
        metavar="LEVELS",
        help="test randomness levels, comma-separated from low,medium,high (default all)",
    )
    p.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        metavar="N",
        help="trials run in parallel, each in its own spawned process (default 1: "
        "one after another in this process)",
    )
    p.add_argument(
        "--ray",
        default=None,
        metavar="auto|ADDRESS|local",
        help="run trials as Ray tasks: auto (running cluster), an address, or local "
        "(start Ray here); needs pip install 'symco-sumo[ray]'",
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="experiment directory: trials/, results.csv, results.md, figures/",
    )
    p.add_argument(
        "--reuse",
        action="append",
        default=[],
        metavar="DIR",
        help="another experiment directory (repeatable): a trial here that is the same "
        "run as one finished there (same training config, seed and test episodes, e.g. the "
        "sweep's ratio 0.5 and the settings grid's HV+SC) is copied, relabelled, instead of "
        "trained again; its cost is counted once",
    )
    add_quiet(p)
    p.add_argument(
        "--verbose",
        action="store_true",
        help="also show each trial's training/evaluation progress (workers=1)",
    )
    p.set_defaults(func=run_experiment)


def register(sub) -> None:
    p = sub.add_parser(
        "experiment",
        help="run the paper's experiments as resumable grids of train+evaluate trials",
        description="Train and evaluate a grid of trials (one dir each under OUT/trials/), then "
        "write OUT/results.csv, OUT/results.md and OUT/figures/. Re-running the same command "
        "skips finished trials (DONE.json), resumes interrupted training from its checkpoint "
        "and recomputes nothing that is complete.",
    )
    esub = p.add_subparsers(dest="experiment", required=True, metavar="EXPERIMENT")

    e = esub.add_parser(
        "settings",
        help="mission hv/av × reward setting E/C/S/SC × seeds",
        description="Mission vehicle {HV, AV} × AV reward setting {E, C, S, SC} × seeds "
        "(hypotheses H1, H2).",
    )
    e.add_argument(
        "--settings",
        type=_csv_list,
        default=None,
        metavar="LIST",
        help="only these settings, e.g. HV+SC,HV+E (default all eight)",
    )
    e.add_argument(
        "--network", choices=NETWORK_NAMES, default="conv3d", help="Q-network (default conv3d)"
    )
    _common(e)

    e = esub.add_parser(
        "architectures",
        help="the four Q-networks (and the occupancy grid) on one setting",
        description="conv3d, mnih2013, egorov2016 and toghi2021 on the VelocityMap, and an "
        "MLP on the occupancy grid (occupancy_mlp), trained and tested on one setting "
        "(default HV+SC): the paper's architecture and representation tables.",
    )
    e.add_argument(
        "--networks",
        type=_csv_list,
        default=None,
        metavar="LIST",
        help=f"only these groups (default all: {','.join(ARCHITECTURES)}; occupancy_mlp is a "
        "fully connected network on the occupancy grid, the others read the VelocityMap)",
    )
    e.add_argument(
        "--setting",
        type=str.upper,
        choices=SETTINGS,
        default="SC",
        help="reward setting (default SC)",
    )
    e.add_argument("--mission", choices=MISSIONS, default="hv", help="mission vehicle (default hv)")
    _common(e)

    e = esub.add_parser(
        "svo",
        help="sweep of λS/(λC+λE) (hypothesis H3)",
        description="λE = λC = 1 and λS = ratio·(λC+λE) for each ratio (hypothesis "
        "H3: too much altruism hurts).",
    )
    e.add_argument(
        "--ratios",
        type=_float_list,
        default=None,
        metavar="LIST",
        help="λS/(λC+λE) ratios (default 0,0.25,0.5,1,2,4)",
    )
    e.add_argument("--mission", choices=MISSIONS, default="hv", help="mission vehicle (default hv)")
    e.add_argument(
        "--network", choices=NETWORK_NAMES, default="conv3d", help="Q-network (default conv3d)"
    )
    _common(e)

    p = sub.add_parser(
        "plot",
        help="remake results.csv/md and figures of an experiment directory or a benchmark folder",
        description="Rebuild OUT/results.csv, OUT/results.md, OUT/verdicts.md (H1-H3, when "
        "their groups are there), OUT/cost.csv|md and OUT/figures/*.png|pdf from the trials "
        "found in DIR (figures whose data is missing are skipped). A `symco benchmark` folder (DIR/"
        "benchmark.json): its tables, results.md and heat maps, from its episodes.csv.",
    )
    p.add_argument(
        "dir",
        metavar="DIR",
        help="an experiment directory (the --out of `symco experiment`) or a benchmark folder",
    )
    p.add_argument("--quiet", action="store_true", help="do not print the table")
    p.add_argument(
        "--models",
        default=None,
        metavar="DEST",
        help="also copy each group's lowest-seed deployed network (model.pt, half precision) "
        "to DEST/<trial>_seed<k>.pt, e.g. models/settings/hv_sc_seed0.pt, with a "
        "DEST/README.md card of their trials, commits and test results",
    )
    p.set_defaults(func=run_plot)
