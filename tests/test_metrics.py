"""Episode metrics on hand-made snapshot sequences."""

import pytest

from symco_sumo.metrics import EpisodeMetrics
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot


def snap(t, merged=False, crash=False, speeds=(20.0, 30.0, 10.0), odometer=(0.0, 0.0, 0.0)):
    return Snapshot.from_rows(
        time_s=t,
        ids=["av", "hv", "mission"],
        role=[AV, HV, MISSION],
        speed=list(speeds),
        collided=[crash, crash, False],
        mission_merged=merged,
        odometer_m=list(odometer),
    )


def test_merge_without_crash():
    m = EpisodeMetrics()
    for t in range(6):  # the odometer read at the last snapshot counts
        m.update(
            snap(float(t), merged=t >= 4, odometer=(100.0 * t / 5, 200.0 * t / 5, 60.0 * t / 5))
        )
    r = m.result()
    assert r["merged"] and not r["merge_failed"] and not r["crashed"]
    assert r["time_to_merge_s"] == 4.0
    assert r["distance_travelled_m"] == pytest.approx(120.0)
    assert (
        r["mean_speed_av_mps"] == 20.0
        and r["mean_speed_hv_mps"] == 30.0
        and r["mean_speed_mission_mps"] == 10.0
    )


def test_crash_within_three_seconds_of_merging_is_a_failed_merge():
    m = EpisodeMetrics()
    for t in range(4):
        m.update(snap(float(t), merged=t >= 1))
    m.update(snap(4.0, merged=True, crash=True))  # 3 s after merging
    r = m.result()
    assert r["crashed"] and r["merged"] and r["merge_failed"]


def test_crash_long_after_merging_keeps_the_merge():
    m = EpisodeMetrics()
    for t in range(8):
        m.update(snap(float(t), merged=t >= 1, crash=t == 7))
    r = m.result()
    assert r["crashed"] and r["merged"] and not r["merge_failed"]


def test_never_merged():
    m = EpisodeMetrics()
    for t in range(3):
        m.update(snap(float(t)))
    r = m.result()
    assert not r["merged"] and r["merge_failed"] and r["time_to_merge_s"] is None


def test_distance_counts_vehicles_that_left():
    m = EpisodeMetrics()
    m.update(Snapshot.from_rows(ids=["a", "b"], odometer_m=[10.0, 50.0]))
    m.update(Snapshot.from_rows(time_s=1.0, ids=["a"], odometer_m=[30.0]))  # b left the road
    assert m.result()["distance_travelled_m"] == pytest.approx(40.0)
