"""The tight formation: the AVs ahead of the mission close up to 0.2 s to open its gap."""

from symco_sumo.policies import (
    ACCELERATE,
    DECELERATE,
    CooperativePolicy,
    TightCooperativePolicy,
    make_policy,
)
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot


def _scene(gap_ahead_m: float) -> Snapshot:
    """An AV 30 m ahead of the mission's position with a leader ``gap_ahead_m`` ahead of
    it (bumpers), the guide AV behind the mission, everyone at 25 m/s."""
    return Snapshot.from_rows(
        ids=["lead", "av_ahead", "mission", "av_guide"],
        role=[HV, AV, MISSION, AV],
        s=[130.0 + gap_ahead_m + 5.0, 130.0, 100.0, 80.0],
        d=[0.0, 0.0, -3.5, 0.0],
        speed=[25.0] * 4,
    )


def test_the_avs_ahead_close_up_to_the_tight_headway():
    rows = [1, 3]
    # 8 m at 25 m/s: under the formation's 0.5 s (14.5 m) but over 0.2 s (7 m)
    snap = _scene(8.0)
    assert CooperativePolicy()(snap, rows, [1, 1]) == [DECELERATE, DECELERATE]
    assert TightCooperativePolicy()(snap, rows, [1, 1]) == [ACCELERATE, DECELERATE]
    # closer than 0.2 s: the tight formation brakes too
    assert TightCooperativePolicy()(_scene(5.0), rows, [1, 1])[0] == DECELERATE
    # with room for either, both accelerate the AV ahead and brake the guide
    wide = _scene(40.0)
    assert CooperativePolicy()(wide, rows, [1, 1]) == TightCooperativePolicy()(wide, rows, [1, 1])


def test_the_tight_formation_is_a_named_policy():
    p = make_policy("cooperative_tight")
    assert p.name == "cooperative_tight" and p.open_headway_s == 0.2 and p.headway_s == 0.5
    assert make_policy("cooperative").open_headway_s == 0.5
