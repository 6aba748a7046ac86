"""The safety metrics against SUMO's own output on hand-checked episodes: the SSM
device's conflict file (TTC, DRAC), tripinfo's timeLoss, the FCD's accelerations (hard
braking) and positions (throughput)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from symco_sumo.config import SafetyConfig
from symco_sumo.fcd import read_fcd
from symco_sumo.metrics import METRIC_COLUMNS
from symco_sumo.policies import make_policy
from symco_sumo.rollout import scripted
from symco_sumo.sim.backend import SumoBackend

# merge_paper, the scripted cooperative formation, seed 14: the AVs brake to open the gap,
# the humans behind brake hard, one of the equipped humans comes within SUMO's 3 s TTC
CONFLICT_SEED = 14


def play(env, seed: int, policy: str = "cooperative") -> dict:
    act = scripted(make_policy(policy))
    obs, _ = env.reset(seed=seed)
    while env.agents:
        obs, *_ = env.step(act(env, obs))
    return dict(env.last_metrics)


def test_ssm_extremes_are_the_ones_sumo_writes_as_conflicts(make_env, tmp_path):
    env = make_env(observation="kinematics")
    env.backend.ssm_file = tmp_path / "ssm.xml"
    m = play(env, CONFLICT_SEED)
    equipped = env.backend._ssm_ids
    env.close()  # SUMO writes the conflicts still open when the simulation ends
    conflicts = ET.parse(tmp_path / "ssm.xml").getroot().findall("conflict")
    assert conflicts, "the hand-checked episode has a conflict"
    assert {c.get("ego") for c in conflicts} <= set(equipped)
    assert len(equipped) == 1 + SafetyConfig().ssm_humans and equipped[0] == "mission"

    def written(egos, tag, pick):
        values = [
            float(e.get("value"))
            for c in conflicts
            if c.get("ego") in egos
            for e in c.findall(tag)
            if e.get("value") not in (None, "NA")
        ]
        return pick(values) if values else None

    humans = [v for v in equipped if v != "mission"]
    ttc = written(humans, "minTTC", min)
    assert ttc is not None and ttc < 3.0
    assert m["hv_min_ttc_s"] == pytest.approx(ttc, abs=0.005)
    assert m["ttc_conflicts"] == sum(
        1 for v in equipped if (written([v], "minTTC", min) or math.inf) < 3.0
    )
    drac = written(humans, "maxDRAC", max)
    if drac is not None:  # above SUMO's 3 m/s² only: then it is the episode's extreme
        assert m["hv_max_drac_mps2"] == pytest.approx(drac, abs=0.005)
    else:
        assert m["hv_max_drac_mps2"] is None or m["hv_max_drac_mps2"] <= 3.0


def test_time_loss_is_tripinfos(make_env, tmp_path, monkeypatch):
    trips = tmp_path / "trips.xml"
    args = SumoBackend._args
    monkeypatch.setattr(
        SumoBackend,
        "_args",
        lambda self, *a: (
            args(self, *a)
            + ["--tripinfo-output", str(trips), "--tripinfo-output.write-unfinished", "true"]
        ),
    )
    env = make_env(observation="kinematics")
    m = play(env, CONFLICT_SEED)
    counted = set(env.metrics._human)
    env.close()  # the unfinished trips are written at the end
    loss = {t.get("id"): float(t.get("timeLoss")) for t in ET.parse(trips).getroot()}
    assert counted and counted <= set(loss)
    assert m["hv_time_loss_s"] == pytest.approx(np.mean([loss[v] for v in counted]), abs=0.02)
    assert m["hv_time_loss_s"] > 1.0  # the formation slows the humans behind it


def test_hard_braking_and_throughput_are_the_fcds(make_env, tmp_path):
    env = make_env(observation="kinematics", fcd_dir=str(tmp_path))
    m = play(env, CONFLICT_SEED)
    fcd = read_fcd(env.flush_fcd())
    info = env.network
    humans = set(env.metrics._human)
    env.close()
    threshold = -SafetyConfig().hard_braking_mps2
    onsets = 0
    for _, rows in fcd[fcd["id"].isin(humans)].groupby("id"):
        braking = (rows.sort_values("time")["acceleration"].to_numpy() < threshold).astype(int)
        onsets += int(braking[0]) + int((np.diff(braking) == 1).sum())
    assert m["hv_hard_brakes"] == onsets > 0
    # throughput: vehicles whose centre crossed the end of the acceleration lane (FCD: front
    # bumper, 5 m bodies), by the last policy step
    fcd = fcd[fcd["time"] <= env.metrics.last_time_s + 1e-9]
    heading = np.radians(90.0 - fcd["angle"].to_numpy())
    cx = fcd["x"].to_numpy() - 2.5 * np.cos(heading)
    cy = fcd["y"].to_numpy() - 2.5 * np.sin(heading)
    s = info.frame.project(cx, cy)[0]
    first = fcd.assign(s=s).groupby("id")["s"].agg(["first", "last"])
    crossed = ((first["first"] < info.merge_end_s) & (first["last"] >= info.merge_end_s)).sum()
    assert m["throughput_veh"] == crossed > 0
    assert m["throughput_vph"] == pytest.approx(crossed * 3600.0 / m["episode_length_s"])


def test_the_ssm_device_changes_no_trajectory(make_env):
    on = make_env(observation="kinematics")
    a = play(on, CONFLICT_SEED)
    snap_on = on.snapshot
    on.close()
    off = make_env(observation="kinematics", safety=SafetyConfig(ssm=False))
    b = play(off, CONFLICT_SEED)
    snap_off = off.snapshot
    off.close()
    assert snap_on.ids == snap_off.ids
    np.testing.assert_array_equal(snap_on.x, snap_off.x)
    np.testing.assert_array_equal(snap_on.speed, snap_off.speed)
    ssm = {c for c in METRIC_COLUMNS if "ttc" in c or "drac" in c or "pet" in c}
    assert {k: v for k, v in a.items() if k not in ssm} == {
        k: v for k, v in b.items() if k not in ssm
    }
    assert b["hv_min_ttc_s"] is None and b["ttc_conflicts"] == 0


def test_the_equipped_humans_are_those_nearest_the_meeting_point(make_env):
    env = make_env(observation="kinematics", safety=SafetyConfig(ssm_humans=2))
    env.reset(seed=0)
    # merge_paper's platoon HAHHHAHAH…: the mission meets hv_3 (slot 4); then hv_2 ahead
    assert env.backend._ssm_ids == ("mission", "hv_3", "hv_2")


def test_metrics_on_a_traci_backend_equal_libsumos(make_env):
    a = play(make_env(observation="kinematics"), CONFLICT_SEED)
    b = play(make_env(observation="kinematics", backend="traci"), CONFLICT_SEED)
    assert a == b
