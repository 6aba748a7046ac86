"""One trained policy on every shipped network, beside idle AVs and the scripted formation
on the same seeds (the paper's limitation: a single geometry).

    python scripts/cross_scenario.py --checkpoint runs/sc_hv_v2 --episodes 200 \\
        --out docs/results/cross_scenario

Writes OUT/cross_scenario.csv (one row per network and policy, with 95 % CIs) and
OUT/cross_scenario.md. The same evaluation one network at a time is
``symco evaluate --checkpoint RUN --scenario NAME`` (or ``--net FILE``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from symco_sumo.commands.evaluate import TEST_SEED, checkpoint_env
from symco_sumo.environment import MergeParallelEnv
from symco_sumo.files import write_csv, write_text
from symco_sumo.policies import make_policy
from symco_sumo.rollout import mean_ci, run_episodes, scripted, wilson_pct
from symco_sumo.scenarios import shipped_scenarios
from symco_sumo.training import greedy_policy, policy_file


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", required=True, help="a run directory or weights file")
    p.add_argument("--episodes", type=int, default=200)
    p.add_argument("--seed", type=int, default=TEST_SEED)
    p.add_argument("--randomness", default="low")
    p.add_argument("--out", required=True)
    args = p.parse_args()

    ckpt = policy_file(args.checkpoint)
    trained = checkpoint_env(ckpt)
    learned, _ = greedy_policy(ckpt, device="cpu")
    rows = []
    for name in shipped_scenarios():
        for label, policy, obs in (("idle", scripted(make_policy("idle")), "kinematics"),
                                   ("cooperative (scripted)", scripted(make_policy("cooperative")), "kinematics"),
                                   (f"learned ({ckpt.name})", learned, trained["observation"])):
            env = MergeParallelEnv(scenario=name, observation=obs, reward=trained["reward"],
                                   randomness=args.randomness)
            try:
                df = run_episodes(env, policy, args.episodes, args.seed, progress=False)
            finally:
                env.close()
            crashed, c_lo, c_hi = wilson_pct(df["crashed"].astype(float))
            failed, f_lo, f_hi = wilson_pct(df["merge_failed"].astype(float))
            dist, _, _ = mean_ci(df["distance_travelled_m"])
            rows.append({"network": name, "policy": label, "episodes": len(df), "crashed_pct": crashed,
                         "crashed_ci_low": c_lo, "crashed_ci_high": c_hi, "merge_failed_pct": failed,
                         "merge_failed_ci_low": f_lo, "merge_failed_ci_high": f_hi,
                         "distance_travelled_m": dist})
            print(f"{name:22s} {label:28s} crashed {crashed:5.1f} %  merge failed {failed:5.1f} %", flush=True)
    table = pd.DataFrame(rows)
    out = Path(args.out)
    write_csv(out / "cross_scenario.csv", table)
    lines = [f"Policy `{ckpt}` on every shipped network, {args.episodes} episodes each (seeds "
             f"{args.seed}–{args.seed + args.episodes - 1}), {args.randomness} randomness, HV mission.", "",
             "| network | policy | crashed % [95 % CI] | merge failed % [95 % CI] | distance m |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['network']} | {r['policy']} | {r['crashed_pct']:.1f} [{r['crashed_ci_low']:.1f}, "
                     f"{r['crashed_ci_high']:.1f}] | {r['merge_failed_pct']:.1f} [{r['merge_failed_ci_low']:.1f}, "
                     f"{r['merge_failed_ci_high']:.1f}] | {r['distance_travelled_m']:.0f} |")
    write_text(out / "cross_scenario.md", "\n".join(lines) + "\n")
    print(f"wrote {out / 'cross_scenario.csv'} and cross_scenario.md")


if __name__ == "__main__":
    main()
