"""Trained policies on many networks, beside idle AVs and the scripted formation on the same
seeds (the paper's limitation: a single geometry; the table of the generalization targets:
crashed ≤ 5 %, merge failed ≤ 10 % on each network).

    python scripts/cross_scenario.py --checkpoint runs/sc_hv_v2 --episodes 200 \\
        --out docs/results/cross_scenario
    python scripts/cross_scenario.py --checkpoint models/sc_hv_sim_w05_polyak_v2.pt \\
        --checkpoint models/generalist_v1.pt --networks merge_paper merge_2lane merge_curve gen:13-17 \\
        --episodes 200 --out docs/results/generalization

Writes OUT/cross_scenario.csv (one row per network and policy, with 95 % CIs, the
network's role for each checkpoint's run: train, validate or held out, and a generated
network's premise verdict when its qualification.json is there, and whether the safety
shield was on: a checkpoint's as it was trained unless --no-shield, the scripted rows' with
--scripted-shield) and OUT/cross_scenario.md.
The CSV is rewritten after every row, and a rerun with the same OUT skips the rows it
holds. The same evaluation one network at a time is
``symco evaluate --checkpoint RUN --scenario NAME`` (or ``--net FILE``, or ``--networks``).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from symco_sumo.commands.evaluate import (
    TEST_SEED,
    checkpoint_env,
    checkpoint_networks,
    network_role,
)
from symco_sumo.environment import MergeParallelEnv
from symco_sumo.files import write_csv, write_text
from symco_sumo.policies import make_policy
from symco_sumo.rollout import mean_ci, run_episodes, scripted, wilson_pct
from symco_sumo.scenarios import expand_networks, shipped_scenarios
from symco_sumo.training import greedy_policy, policy_file


def premise(net: str) -> str:
    """A generated network's verdict (qualification.json beside it), else ''."""
    q = Path(net).parent / "qualification.json"
    if not q.is_file():
        return ""
    return "qualified" if json.loads(q.read_text()).get("qualified") else "rejected"


def _count(value) -> str:
    """A per-episode mean for the table ('' where the shield was off)."""
    try:
        return f"{float(value):.1f}"
    except (TypeError, ValueError):
        return ""


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", action="append", required=True,
                   help="a run directory or weights file; repeat for several policies")
    p.add_argument("--networks", nargs="+", default=None,
                   help="--networks entries (default: the shipped networks)")
    p.add_argument("--episodes", type=int, default=200)
    p.add_argument("--seed", type=int, default=TEST_SEED)
    p.add_argument("--randomness", default="low")
    p.add_argument("--no-scripted", action="store_true", help="skip the idle and formation rows")
    p.add_argument("--scripted-shield", action="store_true",
                   help="run the idle and formation rows with the safety shield too (docs/scenario.md)")
    p.add_argument("--no-shield", action="store_true",
                   help="run every checkpoint without the safety shield, even one trained with it")
    p.add_argument("--out", required=True)
    args = p.parse_args()

    nets = expand_networks(args.networks) if args.networks else tuple(shipped_scenarios())
    out = Path(args.out)
    csv = out / "cross_scenario.csv"
    done = pd.read_csv(csv) if csv.exists() else pd.DataFrame(columns=["network", "policy", "shield"])
    if "shield" not in done:  # a table from before the shield: every row ran without it
        done["shield"] = "off"
    rows = done.to_dict("records")
    have = set(zip(done["network"], done["policy"], done["shield"], strict=True))
    learned = []
    for c in args.checkpoint:
        ckpt = policy_file(c)
        learned.append((ckpt, checkpoint_env(ckpt) | checkpoint_networks(ckpt)))
    reward = learned[0][1]["reward"]
    scripted_shield = {"shield": args.scripted_shield}
    policies = [] if args.no_scripted else [
        ("idle", lambda: scripted(make_policy("idle")), "kinematics", None, scripted_shield),
        ("cooperative (scripted)", lambda: scripted(make_policy("cooperative")), "kinematics", None, scripted_shield)]
    for ckpt, trained in learned:
        policies.append((f"learned {ckpt.parent.name + '/' if ckpt.name.endswith('best.pt') else ''}{ckpt.name}",
                         lambda ckpt=ckpt: greedy_policy(ckpt, device="cpu")[0], trained["observation"], trained,
                         {"shield": trained["shield"] and not args.no_shield,
                          "shield_margin_m": trained["shield_margin_m"]}))
    for net in nets:
        for label, make, obs, trained, shield in policies:
            on = "on" if shield["shield"] else "off"
            if (net, label, on) in have:
                continue
            env = MergeParallelEnv(networks=(net,), scenario=None, observation=obs, reward=reward,
                                   randomness=args.randomness, **shield)
            try:
                df = run_episodes(env, make(), args.episodes, args.seed, progress=False)
            finally:
                env.close()
            crashed, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
            failed, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
            dist, _, _ = mean_ci(df["distance_travelled_m"])
            rows.append({"network": net, "premise": premise(net), "policy": label, "shield": on,
                         "role": "" if trained is None else network_role(net, trained),
                         "episodes": len(df), "crashed_pct": crashed,
                         "crashed_ci_low": c_lo, "crashed_ci_high": c_hi, "merge_failed_pct": failed,
                         "merge_failed_ci_low": f_lo, "merge_failed_ci_high": f_hi,
                         "distance_travelled_m": dist,
                         "shield_replaced_per_episode": df["shield_replaced"].mean() if "shield_replaced" in df else ""})
            write_csv(csv, pd.DataFrame(rows))
            print(f"{Path(net).name:22s} {label:36s} shield {on:3s} crashed {crashed:5.1f} %  merge failed {failed:5.1f} %",
                  flush=True)
    table = pd.DataFrame(rows).astype(object).fillna("")
    names = ", ".join(f"`{c}`" for c in args.checkpoint)
    lines = [f"Policies {names} on each network, {args.episodes} episodes each (seeds "
             f"{args.seed}–{args.seed + args.episodes - 1}), {args.randomness} randomness, HV mission. "
             "Role: what the policy's training run did with the network; shield: the safety shield "
             "(docs/scenario.md) on or off; replaced: the requests it replaced per episode.", "",
             "| network | premise | policy | shield | role | crashed % [95 % CI] | merge failed % [95 % CI] | distance m "
             "| replaced |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in table.to_dict("records"):
        lines.append(f"| {Path(str(r['network'])).name.removesuffix('.net.xml')} | {r['premise']} | {r['policy']} | {r['shield']} | "
                     f"{r['role']} | {r['crashed_pct']:.1f} [{r['crashed_ci_low']:.1f}, {r['crashed_ci_high']:.1f}] | "
                     f"{r['merge_failed_pct']:.1f} [{r['merge_failed_ci_low']:.1f}, {r['merge_failed_ci_high']:.1f}] | "
                     f"{r['distance_travelled_m']:.0f} | {_count(r.get('shield_replaced_per_episode', ''))} |")
    write_text(out / "cross_scenario.md", "\n".join(lines) + "\n")
    print(f"wrote {csv} and cross_scenario.md")


if __name__ == "__main__":
    main()
