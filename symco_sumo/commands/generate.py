"""``symco generate``: random merge networks, each checked for the paper's premise."""

from __future__ import annotations

from symco_sumo.commands.common import add_quiet, make_dir, nonneg_int, positive_int

CSV_NAME = "generated.csv"


def register(sub) -> None:
    p = sub.add_parser(
        "generate",
        help="generate random on-ramp networks and check that their merge needs cooperation",
        description="Draw one on-ramp network per seed (symco_sumo.sim.generate.MergeSpec.sample: main and "
        "ramp lanes, acceleration-lane length, ramp angle, length and curve, main-road curve, "
        "speed limits, lane width, road before and after the merge, edge-id style; "
        "docs/generator.md), build it with netconvert and, unless --no-check, check it with "
        "the probes of `symco inspect`: it qualifies when idle AVs and every single yielding "
        "AV fail to merge the mission vehicle while the cooperative formation merges it "
        "safely. Writes DIR/gen_<seed>/ (gen_<seed>.net.xml, its .nod/.edg/.con.xml sources, "
        "spec.json with every drawn parameter, and qualification.json when checked) and "
        "DIR/generated.csv, one row per seed (parameters, qualified, reasons; rows of "
        "other seeds from earlier runs are kept). A rejected network stays on disk: it is "
        "marked rejected in the CSV with the reasons. The same seed gives the same "
        "network, byte for byte. Exit status 0 whether networks qualify or not.",
    )
    p.add_argument(
        "--seed",
        type=nonneg_int,
        required=True,
        metavar="S",
        help="seed of the first network (numpy.random.default_rng(S) draws all its parameters)",
    )
    p.add_argument(
        "--count",
        type=positive_int,
        default=1,
        metavar="N",
        help="how many networks: seeds S, S+1, ..., S+N-1; default 1",
    )
    p.add_argument(
        "--out",
        default="runs/generated",
        metavar="DIR",
        help="folder of the networks and generated.csv; an earlier network of the same seed is "
        "replaced; default runs/generated",
    )
    p.add_argument(
        "--episodes",
        type=positive_int,
        default=30,
        metavar="M",
        help="episodes per probe of the check (idle, each single yield, the formation; episode "
        "seeds 0..M-1); default 30; ignored with --no-check",
    )
    p.add_argument(
        "--no-check",
        action="store_true",
        help="only write the networks: no probes; the CSV's qualified column stays empty "
        "(status 'unchecked')",
    )
    add_quiet(p)
    p.set_defaults(func=run)


def _row(seed: int, name: str, spec, verdict: dict | None) -> dict:
    row = {"seed": seed, "name": name, "net": f"{name}/{name}.net.xml"}
    if verdict is None:
        row |= {"status": "unchecked", "qualified": "", "reasons": ""}
    else:
        row |= {
            "status": "qualified" if verdict["qualified"] else "rejected",
            "qualified": verdict["qualified"],
            "reasons": "; ".join(verdict["reasons"]),
        }
    row |= spec.to_dict()
    if verdict is not None and verdict["measured"]:
        m = verdict["measured"]
        row["idle_merge_failed_pct"] = m["idle_merge_failed_pct"]
        row |= {f"{k}_merge_failed_pct": v for k, v in m["yield_merge_failed_pct"].items()}
        row["cooperative_merge_failed_pct"] = m["cooperative_merge_failed_pct"]
        row["cooperative_crashed_pct"] = m["cooperative_crashed_pct"]
    if verdict is not None:
        row["episodes"] = verdict["episodes"]
    return row


def run(args) -> int:
    from symco_sumo.files import locked_dir

    out = make_dir(args.out, "--out")
    # one writer per folder: a second generate into it would drop the first's rows
    with locked_dir(out, f"symco generate --out {args.out}"):
        return _generate(args, out)


def _generate(args, out) -> int:
    import pandas as pd
    from tqdm.auto import tqdm

    from symco_sumo.files import read_csv_log, write_csv, write_json
    from symco_sumo.sim.generate import MergeSpec, qualify, write_network

    csv = out / CSV_NAME
    seeds = list(range(args.seed, args.seed + args.count))
    earlier = read_csv_log(csv, "generated-networks CSV") if csv.exists() else pd.DataFrame()
    if len(earlier) and "seed" not in earlier.columns:
        from symco_sumo.errors import ConfigError

        raise ConfigError(
            f"{csv}: not a generated-networks CSV (no 'seed' column); remove it or choose another --out"
        )
    if len(earlier):
        earlier = earlier[~earlier["seed"].isin(seeds)]

    rows: list[dict] = []
    qualified = 0
    bar = tqdm(seeds, desc="networks", unit="net", disable=args.quiet, dynamic_ncols=True)
    for seed in bar:
        name = f"gen_{seed}"
        bar.set_postfix_str(name)
        spec = MergeSpec.sample(seed)
        net = write_network(spec, out, name, seed=seed)
        verdict = None
        if args.no_check:
            outcome = "written (not checked)"
        else:
            verdict = qualify(net, episodes=args.episodes, seed=0, progress=False)
            write_json(net.parent / "qualification.json", verdict)
            qualified += verdict["qualified"]
            outcome = (
                "qualified"
                if verdict["qualified"]
                else "rejected: " + "; ".join(verdict["reasons"])
            )
        rows.append(_row(seed, name, spec, verdict))
        table = (
            pd.concat([earlier, pd.DataFrame(rows)], ignore_index=True)
            if len(earlier)
            else pd.DataFrame(rows)
        )
        write_csv(
            csv, table.sort_values("seed", kind="stable")
        )  # after each network: a stop keeps the rows done
        tqdm.write(f"{name}: {spec.summary()} -> {outcome}")
    bar.close()
    if args.no_check:
        print(f"wrote {len(seeds)} network(s) under {out} and {csv}")
    else:
        print(f"{qualified} of {len(seeds)} network(s) qualified; wrote {csv}")
    return 0
