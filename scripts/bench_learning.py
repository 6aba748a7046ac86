"""Time to competence: train recipes with a seed and report how long until the first
validation check with crashed <= 5 % and merge failed <= 5 % at low randomness (50
validation episodes), plus gradient steps/s, env steps/s and where the wall time went.

    python scripts/bench_learning.py --recipe fast --recipe today --seed 0 --seed 1 --seed 2 \
        --time-limit 25 --limit today=40 --out runs/bench_learning

A recipe is a name from RECIPES (changes to the cpu preset). Recipes run one after another
in this invocation (``--jobs N``: N at once, each in its own process with one torch
thread), so their figures come from the same machine state; each run directory
is resumable (rerun the same command to continue an interrupted one, a finished one is
read, not rerun). Minutes to competence count training and validation wall time up to that
check. The last table gives each recipe's median over seeds and its speed-up over the
baseline recipe (``--baseline``, default today); a recipe that never reached competence
within its limit counts as "> limit", and a speed-up against it as "> ratio".
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import signal
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

from symco_sumo.files import read_json
from symco_sumo.parallel import interrupt_children
from symco_sumo.training import TrainConfig, Trainer, run_status
from symco_sumo.training.selection import COMPETENT_CRASHED, COMPETENT_MERGE_FAILED

MODELS = Path(__file__).resolve().parents[1] / "models"
# the t5 model fine-tuned over the three levels with the MSE recipe's loss and replay
# (the robust_ft_t5_mse* recipes below vary its learning rate and training levels)
_ROBUST_FT_MSE = {"schedule": "simultaneous", "init_from": str(MODELS / "sc_hv_sim_w05_polyak_t5_v2.pt"),
                  "observation": {"history": 5},
                  "dqn": {"network_width": 0.5, "target_tau": 0.005, "eps_start": 0.1, "eps_end": 0.02,
                          "lr": 1e-4, "loss": "mse", "replay_capacity": 50_000},
                  "train_randomness": (1.0, 2.0, 4.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)}
# recipe name -> changes to TrainConfig.preset("cpu")
RECIPES = {
    # the cpu preset of 2026-12-15: semi-sequential, full-width conv3d, double DQN + Huber,
    # merge-aware replay, every episode at low randomness (spelled out: the preset moves on)
    "today": {"schedule": "semi-sequential", "updates_per_step": 1, "dqn": {"network_width": 1.0},
              "train_randomness": (), "validate_randomness": ()},
    "simultaneous": {"schedule": "simultaneous", "updates_per_step": 1, "dqn": {"network_width": 1.0},
                     "train_randomness": (), "validate_randomness": ()},  # models/sc_hv_simultaneous_v2's
    # pilots of 2026-12-16 (docs/learning.md): fewer gradient steps per episode
    "sim_u025": {"schedule": "simultaneous", "updates_per_step": 0.25},
    "sim_w05_u05": {"schedule": "simultaneous", "updates_per_step": 0.5, "dqn": {"network_width": 0.5}},
    # simultaneous, the Conv3D at half width (0.43x the cost per gradient step; a quarter
    # width costs the same, scripts/bench_learner.py),
    # one gradient step per transition as in "simultaneous"; training episodes cycle
    # through the three randomness levels and every check validates at all three
    "robust": {"schedule": "simultaneous", "dqn": {"network_width": 0.5},
               "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
    # "robust" with demonstrations: every 4th training episode is driven by the scripted
    # cooperative formation and stored in the replay (TrainConfig.demo_every)
    "demo": {"schedule": "simultaneous", "dqn": {"network_width": 0.5}, "demo_every": 4,
             "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
    # "simultaneous" with the half-width Conv3D, at low randomness only
    "sim_w05": {"schedule": "simultaneous", "updates_per_step": 1, "dqn": {"network_width": 0.5},
                "train_randomness": (), "validate_randomness": ()},
    # "demo" at low randomness only (training and validation)
    "demo_low": {"schedule": "simultaneous", "dqn": {"network_width": 0.5}, "demo_every": 4,
                 "train_randomness": (), "validate_randomness": ()},
    # "sim_w05" exploring less: epsilon falls to 0.02 instead of 0.1 (an exploring episode
    # with a random Accelerate behind an HV crashes, docs/learning.md)
    "sim_w05_e02": {"schedule": "simultaneous", "updates_per_step": 1,
                    "dqn": {"network_width": 0.5, "eps_end": 0.02},
                    "train_randomness": (), "validate_randomness": ()},
    # "sim_w05" with 3-step returns: the merge's reward reaches the steps before it sooner
    "sim_w05_n3": {"schedule": "simultaneous", "updates_per_step": 1,
                   "dqn": {"network_width": 0.5, "n_step": 3},
                   "train_randomness": (), "validate_randomness": ()},
    # "sim_w05" with Polyak target updates (tau 0.005 per gradient step) instead of a hard
    # copy every 200 steps: a target that moves smoothly
    "sim_w05_polyak": {"schedule": "simultaneous", "updates_per_step": 1,
                       "dqn": {"network_width": 0.5, "target_tau": 0.005},
                       "train_randomness": (), "validate_randomness": ()},
    # "sim_w05" with a dueling head (value + advantages)
    "sim_w05_dueling": {"schedule": "simultaneous", "updates_per_step": 1,
                        "dqn": {"network_width": 0.5, "dueling": True},
                        "train_randomness": (), "validate_randomness": ()},
    # session 6 (docs/learning.md): the TD target's horizon propagates one step per target
    # sync, ~60 syncs (12,000 gradient steps) to reach gamma 0.95's ~20-step horizon, and a
    # greedy network of a short horizon under-prices a crash. Two ways to propagate faster:
    # Polyak targets with 3-step returns, and a shorter discount horizon (gamma 0.9)
    "sim_w05_polyak_n3": {"schedule": "simultaneous", "updates_per_step": 1,
                          "dqn": {"network_width": 0.5, "target_tau": 0.005, "n_step": 3},
                          "train_randomness": (), "validate_randomness": ()},
    "sim_w05_polyak_g09": {"schedule": "simultaneous", "updates_per_step": 1,
                           "dqn": {"network_width": 0.5, "target_tau": 0.005, "gamma": 0.9},
                           "train_randomness": (), "validate_randomness": ()},
    # Q-values that start at the warm-up data's value scale (DQNConfig.value_init): a crash's
    # lost future counts from the first gradient step
    "sim_w05_polyak_vinit": {"schedule": "simultaneous", "updates_per_step": 1,
                             "dqn": {"network_width": 0.5, "target_tau": 0.005, "value_init": True},
                             "train_randomness": (), "validate_randomness": ()},
    # one explorer per episode (TrainConfig.explorers): the other three AVs act greedily, so
    # an episode's crashes are mostly the explorer's own
    "sim_w05_polyak_x1": {"schedule": "simultaneous", "updates_per_step": 1, "explorers": 1,
                          "dqn": {"network_width": 0.5, "target_tau": 0.005},
                          "train_randomness": (), "validate_randomness": ()},
    # the two that trained best in the evening's pilots, together: Polyak + 3-step returns
    # with one explorer per episode
    "sim_w05_polyak_n3_x1": {"schedule": "simultaneous", "updates_per_step": 1, "explorers": 1,
                             "dqn": {"network_width": 0.5, "target_tau": 0.005, "n_step": 3},
                             "train_randomness": (), "validate_randomness": ()},
    # safe exploration (TrainConfig.safe_exploration): an exploring AV's random action is
    # drawn among the actions safe in its situation, so exploration alone rarely crashes
    "sim_w05_polyak_safe": {"schedule": "simultaneous", "updates_per_step": 1, "safe_exploration": True,
                            "dqn": {"network_width": 0.5, "target_tau": 0.005},
                            "train_randomness": (), "validate_randomness": ()},
    "sim_w05_polyak_n3_safe": {"schedule": "simultaneous", "updates_per_step": 1, "safe_exploration": True,
                               "dqn": {"network_width": 0.5, "target_tau": 0.005, "n_step": 3},
                               "train_randomness": (), "validate_randomness": ()},
    # a lower bound from observed returns (DQNConfig.return_bound): Q(s, a) is pulled up to the
    # discounted return that followed (s, a) in the replay, with and without safe exploration;
    # weight 2: with the Huber loss a weight of 1 only balances the TD pull (DQNConfig docs)
    "sim_w05_polyak_rb": {"schedule": "simultaneous", "updates_per_step": 1,
                          "dqn": {"network_width": 0.5, "target_tau": 0.005, "return_bound": 2.0},
                          "train_randomness": (), "validate_randomness": ()},
    "sim_w05_polyak_rb_safe": {"schedule": "simultaneous", "updates_per_step": 1, "safe_exploration": True,
                               "dqn": {"network_width": 0.5, "target_tau": 0.005, "return_bound": 2.0},
                               "train_randomness": (), "validate_randomness": ()},
    # the kinematics table (15 nearest vehicles + ego, 8 columns) and an MLP instead of
    # VelocityMaps and the Conv3D: a gradient step costs ~1 ms, not ~80
    "kin_mlp_polyak": {"schedule": "simultaneous", "updates_per_step": 1, "env": {"observation": "kinematics"},
                       "dqn": {"network": "mlp", "target_tau": 0.005},
                       "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak" on a 5-frame VelocityMap history instead of 10: the Conv3D's gradient
    # step costs ~1/3 (the first layer runs over every frame)
    "sim_w05_polyak_t5": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                          "dqn": {"network_width": 0.5, "target_tau": 0.005},
                          "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5" with a replay of 50,000 transitions instead of 5,000: with four AVs
    # storing 72 transitions an episode, 5,000 hold the last ~70 episodes only, so the replay
    # follows the greedy policy's latest mode (crashing, or never letting the mission in);
    # the replay stores each frame once, so ten times the capacity costs ~0.2 GB (4 KB a frame), not 2
    "sim_w05_polyak_t5_r50k": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                               "dqn": {"network_width": 0.5, "target_tau": 0.005, "replay_capacity": 50_000},
                               "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5" with uniform sampling instead of the merge-aware priorities: the
    # priority grows with |reward|, so the rare merged steps (+10 to every AV) are drawn far
    # more often than they occur, which may lift every action's Q-value alike
    "sim_w05_polyak_t5_uni": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                              "dqn": {"network_width": 0.5, "target_tau": 0.005, "replay": "uniform"},
                              "train_randomness": (), "validate_randomness": ()},
    # the same with uniform sampling instead of the merge-aware priorities
    "sim_w05_polyak_t5_r50k_uni": {"schedule": "simultaneous", "updates_per_step": 1,
                                   "observation": {"history": 5},
                                   "dqn": {"network_width": 0.5, "target_tau": 0.005, "replay_capacity": 50_000,
                                           "replay": "uniform"},
                                   "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5_r50k" with demonstrations: every 4th training episode is driven by
    # the scripted formation, and the large replay keeps them for ~700 episodes instead of
    # ~70. Off-policy Q-learning still learns the reward's values; the demonstrations only
    # show it the joint manoeuvre that epsilon-greedy AVs rarely stumble on
    "sim_w05_polyak_t5_r50k_demo": {"schedule": "simultaneous", "updates_per_step": 1, "demo_every": 4,
                                    "observation": {"history": 5},
                                    "dqn": {"network_width": 0.5, "target_tau": 0.005, "replay_capacity": 50_000},
                                    "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5" where a crash is terminal only for the AVs in it
    # (TrainConfig.crash_terminal "involved"): an ally's crash no longer zeroes the value of
    # the AVs that were not in it
    "sim_w05_polyak_t5_inv": {"schedule": "simultaneous", "updates_per_step": 1, "crash_terminal": "involved",
                              "observation": {"history": 5},
                              "dqn": {"network_width": 0.5, "target_tau": 0.005},
                              "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5" with the MSE loss (the authors' code) instead of Huber: with
    # rewards of ~5 a step and Q-values of ~80, nearly every TD error is far beyond Huber's
    # delta of 1, where the Huber loss is an L1 loss, and an L1 fit converges to the *median*
    # of the targets: an action that crashes in a third of its outcomes has the median
    # target of one that never does. The squared loss fits the mean, crashes included
    "sim_w05_polyak_t5_mse": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                              "dqn": {"network_width": 0.5, "target_tau": 0.005, "loss": "mse"},
                              "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5_mse" with a replay of 50,000 transitions: once the greedy AVs stop
    # crashing, a 5,000-transition replay (~70 episodes) soon holds no crash left to fit,
    # and the network forgets what an Accelerate behind an HV leads to (the competent
    # seed-2 network of "_mse" crashed in every training episode 100 episodes later)
    "sim_w05_polyak_t5_mse_r50k": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                                   "dqn": {"network_width": 0.5, "target_tau": 0.005, "loss": "mse",
                                           "replay_capacity": 50_000},
                                   "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5_mse" checked every 10 episodes instead of 50, each check screened
    # on its first 10 episodes (TrainConfig.validate_screen: a check whose first 10 crash or
    # fail the merge in more than 20 % stops there); the greedy network swings within tens
    # of episodes, and a check every 50 can step over a competent phase
    "sim_w05_polyak_t5_mse_v10": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                                  "validate_every": 10, "checkpoint_every": 50, "validate_screen": 10,
                                  "dqn": {"network_width": 0.5, "target_tau": 0.005, "loss": "mse"},
                                  "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5_mse_r50k" with the screened checks every 10 episodes
    "sim_w05_polyak_t5_mse_r50k_v10": {"schedule": "simultaneous", "updates_per_step": 1,
                                       "observation": {"history": 5},
                                       "validate_every": 10, "checkpoint_every": 50, "validate_screen": 10,
                                       "dqn": {"network_width": 0.5, "target_tau": 0.005, "loss": "mse",
                                               "replay_capacity": 50_000},
                                       "train_randomness": (), "validate_randomness": ()},
    # "sim_w05_polyak_t5_mse_r50k" for robustness: training episodes cycle low / medium /
    # high, each check plays 50 episodes at every level after a 10-episode screen at low
    "sim_w05_polyak_t5_mse_r50k_mix": {"schedule": "simultaneous", "updates_per_step": 1,
                                       "observation": {"history": 5}, "validate_screen": 10,
                                       "dqn": {"network_width": 0.5, "target_tau": 0.005, "loss": "mse",
                                               "replay_capacity": 50_000},
                                       "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
    # "sim_w05_polyak_t5_mse" for robustness: training episodes cycle low / medium / high
    # randomness and every check plays 50 episodes at each level
    "sim_w05_polyak_t5_mse_mix": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                                  "dqn": {"network_width": 0.5, "target_tau": 0.005, "loss": "mse"},
                                  "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
    # the same aim with Huber kept: rewards scaled by 0.02 in the targets (Q-values ~1.6),
    # so TD errors fall mostly inside Huber's quadratic zone
    "sim_w05_polyak_t5_rs": {"schedule": "simultaneous", "updates_per_step": 1, "observation": {"history": 5},
                             "dqn": {"network_width": 0.5, "target_tau": 0.005, "reward_scale": 0.02},
                             "train_randomness": (), "validate_randomness": ()},
    # a curriculum on the 5-frame history: the shipped low-randomness model of
    # "sim_w05_polyak_t5" goes on learning over low / medium / high at a fifth of the rate
    "robust_ft_t5": {"schedule": "simultaneous", "init_from": str(MODELS / "sc_hv_sim_w05_polyak_t5_v2.pt"),
                     "observation": {"history": 5},
                     "dqn": {"network_width": 0.5, "target_tau": 0.005, "eps_start": 0.1, "eps_end": 0.02,
                             "lr": 1e-4},
                     "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
    # "robust_ft_t5" with the squared loss and the 50,000-transition replay of the MSE
    # recipe, half of the training episodes at high randomness: the Huber fine-tune kept
    # crashing in 8-24 % of its high-randomness checks, as a loss that fits medians would
    "robust_ft_t5_mse": _ROBUST_FT_MSE,
    # "robust_ft_t5_mse" at 3e-5: at 1e-4 both seeds were at their best after 200-250
    # episodes (high: 2 / 22 % and 8 / 32 %) and then crashed more at every level
    "robust_ft_t5_mse_lr3": _ROBUST_FT_MSE | {"dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5}},
    # "robust_ft_t5_mse_lr3" with a quarter of its training starts wider than any test level
    # (6x): at high, most of its misses were starts spread beyond what it had trained on often
    "robust_ft_t5_mse_lr3_w6": _ROBUST_FT_MSE | {"dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5},
                                                 "train_randomness": (1.0, 2.0, 4.0, 6.0)},
    # "robust_ft_t5_mse_lr3" with demonstrations found by the merge search (symco_sumo.search):
    # every 4th training episode is at high randomness and driven by the first of the
    # formation and its noisy copies that merges that very episode (the formation fails
    # 13.5 % of high episodes, the search 9 %: docs/results/learning/feasibility_high.md);
    # the same levels as lr3, reordered so that the demonstrations fall on high
    "robust_ft_t5_mse_lr3_search": _ROBUST_FT_MSE | {"dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5},
                                                     "train_randomness": (4.0, 1.0, 2.0, 4.0),
                                                     "demo_every": 4, "demo_policy": "search"},
    # the same with the demonstrations searched around the network's own greedy policy
    # (TrainConfig.demo_policy "greedy_search"): "search"'s formation demonstrations made
    # seed 1 crash in 78-94 % of its checks from episode 50 on
    "robust_ft_t5_mse_lr3_gsearch": _ROBUST_FT_MSE | {"dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5},
                                                      "train_randomness": (4.0, 1.0, 2.0, 4.0),
                                                      "demo_every": 4, "demo_policy": "greedy_search"},
    # "robust_ft_t5_mse_lr3_search" with DQfD's large-margin loss on the demonstrations
    # (DQNConfig.demo_margin_weight): stored as ordinary transitions they taught values
    # only, and the learner did not take the demonstrated actions
    "robust_ft_t5_mse_lr3_dqfd": _ROBUST_FT_MSE | {"dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5, "demo_margin_weight": 1.0,
                                                                                 "demo_margin": 5.0},
                                                   "train_randomness": (4.0, 1.0, 2.0, 4.0),
                                                   "demo_every": 4, "demo_policy": "search"},
    # "robust_ft_t5_mse_lr3_dqfd" with the formation's own (noise-free) demonstrations: the
    # search's finds are mostly noisy formations, whose random speed actions the margin
    # loss would teach too ("dqfd" crashed in 46-70 % of its low-randomness checks)
    "robust_ft_t5_mse_lr3_dqfd_formation": _ROBUST_FT_MSE | {
        "dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5, "demo_margin_weight": 1.0, "demo_margin": 5.0},
        "train_randomness": (4.0, 1.0, 2.0, 4.0), "demo_every": 4, "demo_policy": "formation"},
    # "robust_ft_t5_mse_lr3_dqfd_formation" at a tenth of the margin weight: at 1 both
    # seeds crashed in 70-72 % of their first low-randomness check
    "robust_ft_t5_mse_lr3_dqfd01_formation": _ROBUST_FT_MSE | {
        "dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5, "demo_margin_weight": 0.1, "demo_margin": 5.0},
        "train_randomness": (4.0, 1.0, 2.0, 4.0), "demo_every": 4, "demo_policy": "formation"},
    # the shipped robust model (robust_ft_t5_mse_lr3 seed 1, episode 450) goes on with the
    # same recipe, its training episodes now two thirds at high: more training at high
    "robust_ft_v2_more": _ROBUST_FT_MSE | {"init_from": str(MODELS / "sc_hv_robust_ft_v2.pt"),
                                           "dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5},
                                           "train_randomness": (1.0, 2.0, 4.0, 4.0, 4.0, 4.0)},
    # "robust_ft_t5_mse_lr3" with the VelocityMap's speed channel (every vehicle's own
    # speed, the ego's included): the paper's map shows speeds relative to the ego only, so
    # the network cannot tell a stopped merger or its own lowest level; the warm start has
    # zero weight on the new channel (DQNAgent.warm_start)
    "robust_ft_t5_mse_lr3_speed": _ROBUST_FT_MSE | {"dqn": _ROBUST_FT_MSE["dqn"] | {"lr": 3e-5},
                                                    "observation": {"history": 5, "speed_channel": True}},
    # a curriculum in two runs: the low-randomness model of "sim_w05" (shipped) goes on
    # learning over the three levels, exploring at 0.1 -> 0.02
    "robust_ft": {"schedule": "simultaneous", "init_from": str(MODELS / "sc_hv_sim_w05_v2.pt"),
                  "dqn": {"network_width": 0.5, "eps_start": 0.1, "eps_end": 0.02},
                  "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
    # "robust_ft" at a fifth of the learning rate (1e-4): robust_ft s0 was at its best after
    # 50 episodes and then forgot the low-randomness merge
    "robust_ft_lr": {"schedule": "simultaneous", "init_from": str(MODELS / "sc_hv_sim_w05_v2.pt"),
                     "dqn": {"network_width": 0.5, "eps_start": 0.1, "eps_end": 0.02, "lr": 1e-4},
                     "train_randomness": (1.0, 2.0, 4.0), "validate_randomness": (1.0, 2.0, 4.0)},
}
LEVEL = "low"  # the competence check's randomness
CRASHED_MAX = COMPETENT_CRASHED
MERGE_FAILED_MAX = COMPETENT_MERGE_FAILED
# robust: a check at every level with the paper's Conv3D row as the bar (issue 13 §3)
ROBUST_LEVELS = ("low", "medium", "high")
ROBUST_MERGE_FAILED_MAX = 0.02
INTERRUPTED = "interrupted: every run stopped with a checkpoint; rerun the same command to resume"


def config(recipe: str, seed: int, validate_every: int) -> TrainConfig:
    base = TrainConfig.preset("cpu", episodes=1_000_000, seed=seed, validate_every=validate_every,
                              validate_episodes=50, checkpoint_every=validate_every)
    return base.with_changes(RECIPES[recipe])


def train(recipe: str, seed: int, validate_every: int, run: str, limit_min: float, one_thread: bool) -> bool:
    """Train (or resume) one run up to its time limit; a complete run is left as it is.
    True when a signal (SIGINT, SIGTERM) stopped it, with a checkpoint."""
    if one_thread:
        import torch

        torch.set_num_threads(1)
    run = Path(run)
    state = run_status(run) if (run / "checkpoint.pt").exists() else None
    if state is None or state.get("status") != "complete":
        result = Trainer(config(recipe, seed, validate_every), run, resume=state is not None,
                         progress=not one_thread, time_limit_s=60.0 * limit_min).run()
        return bool(result["signalled"])
    return False


def summarize(run: Path, recipe: str, seed: int) -> dict:
    log = pd.read_csv(run / "train_log.csv")
    vlog = pd.read_csv(run / "validation_log.csv") if (run / "validation_log.csv").exists() else pd.DataFrame()
    timing = read_json(run / "timing.json", "timing") if (run / "timing.json").exists() else {}
    row = {"recipe": recipe, "seed": seed, "episodes": len(log)}
    # a check over several levels logs each level's rates; a low-only check, the plain columns
    crashed, failed = ((f"crashed_{LEVEL}", f"merge_failed_{LEVEL}") if f"crashed_{LEVEL}" in vlog
                       else ("crashed", "merge_failed"))
    good = vlog[(vlog[crashed] <= CRASHED_MAX) & (vlog[failed] <= MERGE_FAILED_MAX)] if len(vlog) else vlog
    if len(good):
        first = int(good["episode"].iloc[0])
        # train_log's wall_s is the wall time of this invocation, validation included
        row |= {"competent_at_episode": first,
                "minutes_to_competence": float(log.loc[log["episode"] == first - 1, "wall_s"].iloc[0]) / 60}
    else:
        row |= {"competent_at_episode": None, "minutes_to_competence": None}
    if all(f"crashed_{lv}" in vlog for lv in ROBUST_LEVELS):
        ok = np.logical_and.reduce([(vlog[f"crashed_{lv}"] <= CRASHED_MAX)
                                    & (vlog[f"merge_failed_{lv}"] <= ROBUST_MERGE_FAILED_MAX)
                                    for lv in ROBUST_LEVELS])
        first = int(vlog.loc[ok, "episode"].iloc[0]) if ok.any() else None
        row["robust_at_episode"] = first
        row["minutes_to_robust"] = (None if first is None else
                                    float(log.loc[log["episode"] == first - 1, "wall_s"].iloc[0]) / 60)
    wall = sum(timing.get(k, 0.0) for k in ("collect_s", "learn_s", "validate_s", "checkpoint_s"))
    if wall:
        row |= {"grad_steps_per_s": timing["grad_steps"] / max(timing.get("learn_s", 0.0), 1e-9),
                "env_steps_per_s": timing["env_steps"] / max(timing.get("env_s", 0.0), 1e-9),
                **{f"{k[:-2]}_pct": 100 * timing.get(k, 0.0) / wall
                   for k in ("learn_s", "act_s", "env_s", "demo_search_s", "validate_s", "checkpoint_s")}}
    return row


def main() -> None:
    signal.signal(signal.SIGTERM, signal.default_int_handler)  # a kill stops as Ctrl-C does
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--recipe", action="append", choices=sorted(RECIPES), required=True,
                   help="a recipe to run (repeat to compare in one invocation)")
    p.add_argument("--seed", type=int, action="append", default=None, help="run seed(s) (default 0)")
    p.add_argument("--time-limit", type=float, default=30.0, help="minutes per run (default 30)")
    p.add_argument("--limit", action="append", default=[], metavar="RECIPE=MIN",
                   help="another time limit for one recipe, e.g. today=40")
    p.add_argument("--baseline", default="today", help="recipe the speed-ups are measured against")
    p.add_argument("--summarize-only", action="store_true",
                   help="train nothing: read the run directories in --out (finished or stopped at their limit)")
    p.add_argument("--validate-every", type=int, default=100, help="episodes between checks (default 100)")
    p.add_argument("--jobs", type=int, default=1,
                   help="runs trained at once, each in its own process with one torch thread (default 1: "
                        "one after another, every core for each); on a 2-core machine --jobs 2 halves the "
                        "wall time, and every run shares the machine the same way")
    p.add_argument("--out", required=True, help="folder of the run directories and bench.csv")
    args = p.parse_args()
    out = Path(args.out)
    limits = {r: args.time_limit for r in args.recipe}
    for item in args.limit:
        name, _, minutes = item.partition("=")
        if name not in limits:
            p.error(f"--limit {item}: {name!r} is not one of the --recipe names")
        limits[name] = float(minutes)
    if args.jobs < 1:
        p.error(f"--jobs: expected >= 1, got {args.jobs}")
    if args.validate_every < 1:
        p.error(f"--validate-every: expected >= 1 (competence is read from the checks), got {args.validate_every}")
    runs = [(recipe, seed, out / f"{recipe}_s{seed}") for seed in args.seed or [0] for recipe in args.recipe]
    for recipe, seed, _ in runs:  # a bad config is one error here, not one per process
        config(recipe, seed, args.validate_every)
    if not args.summarize_only:
        jobs = [(recipe, seed, args.validate_every, str(run), limits[recipe], args.jobs > 1)
                for recipe, seed, run in runs]
        if args.jobs == 1:
            for job in jobs:
                if train(*job):
                    print(INTERRUPTED, file=sys.stderr, flush=True)
                    sys.exit(130)
        else:  # one fresh process per run (libsumo: one simulation a process), one torch thread each
            ctx = mp.get_context("spawn")
            try:
                with ProcessPoolExecutor(args.jobs, mp_context=ctx, max_tasks_per_child=1) as pool:
                    futures = [pool.submit(train, *job) for job in jobs]
                    try:
                        for f in as_completed(futures):
                            f.result()
                    except KeyboardInterrupt:
                        for f in futures:
                            f.cancel()
                        interrupt_children()  # each run checkpoints and stops after its episode
                        raise
            except KeyboardInterrupt:
                print(INTERRUPTED, file=sys.stderr, flush=True)
                sys.exit(130)
    rows = []
    for recipe, seed, run in runs:
        if not (run / "train_log.csv").exists():
            print(f"{run}: no run, skipped", flush=True)
            continue
        rows.append(summarize(run, recipe, seed) | {"limit_min": limits[recipe]})
        print(rows[-1], flush=True)
    if not rows:
        sys.exit(f"error: no run in {out} has a train log yet (nothing to table; a longer --time-limit trains more)")
    table = pd.DataFrame(rows)
    table.to_csv(out / "bench.csv", index=False)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    medians = median_table(table, args.baseline)
    medians.to_csv(out / "bench_median.csv", index=False)
    print(medians.to_string(index=False))


def median_table(table: pd.DataFrame, baseline: str) -> pd.DataFrame:
    """Per recipe: the median minutes to competence over its seeds (a run that never got
    there counts as its time limit and makes the median a lower bound, "> x"), and the
    speed-up over ``baseline``."""
    out = []
    for recipe, part in table.groupby("recipe", sort=False):
        minutes = part["minutes_to_competence"].astype(float)
        reached = minutes.notna()
        values = minutes.where(reached, part["limit_min"])
        med = float(values.median())
        # a run that never got there sorts last (its limit is above any time reached), so
        # the median is a reached time exactly when more than half the seeds got there
        exact = bool(reached.sum() * 2 > len(part))
        out.append({"recipe": recipe, "seeds": len(part), "reached": int(reached.sum()),
                    "median_minutes": med, "exact": exact})
    res = pd.DataFrame(out)
    base = res[res["recipe"] == baseline]
    if len(base):
        b, b_exact = float(base["median_minutes"].iloc[0]), bool(base["exact"].iloc[0])
        res["speedup"] = [
            (f"{b / m:.2f}" if b_exact and e else f"> {b / m:.2f}" if not b_exact and e else "n/a")
            if not math.isnan(m) and m > 0 else "n/a"
            for m, e in zip(res["median_minutes"], res["exact"], strict=True)]
    res["median_minutes"] = [f"{m:.1f}" if e else f"> {m:.1f}" for m, e in
                             zip(res["median_minutes"], res["exact"], strict=True)]
    return res


if __name__ == "__main__":
    main()
