"""Observers: exact spaces, histories keyed by vehicle id, kinematics table, factory."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make_ramp_road
from gymnasium import spaces

from symco_sumo.errors import ConfigError
from symco_sumo.observe import (
    KinematicsConfig,
    KinematicsObserver,
    OccupancyGridConfig,
    OccupancyGridObserver,
    VelocityMapConfig,
    VelocityMapObserver,
    make_observer,
)
from symco_sumo.observe.velocity_map import HV_CHANNEL
from symco_sumo.snapshot import AV, HV, MISSION, Snapshot

ROAD = make_ramp_road()
CPU4 = VelocityMapConfig.cpu(history=4)


def world(hv_s: float, order: tuple[str, ...] = ("av0", "av1", "hv")) -> Snapshot:
    """Two AVs and one HV at ``hv_s``, rows in ``order``."""
    rows = {
        "av0": dict(s=100.0, d=0.0, role=AV, v_s=25.0),
        "av1": dict(s=140.0, d=0.0, role=AV, v_s=25.0),
        "hv": dict(s=hv_s, d=0.0, role=HV, v_s=25.0),
    }
    cols = {k: [rows[i][k] for i in order] for k in ("s", "d", "role", "v_s")}
    return Snapshot.from_rows(ids=list(order), **cols)


def hv_row(obs: np.ndarray, t: int) -> int:
    """First row of the HV footprint in time slice t."""
    return int(np.nonzero(obs[HV_CHANNEL, t].any(axis=1))[0][0])


@pytest.mark.parametrize(
    ("name", "kwargs", "shape", "dtype", "low", "high"),
    [
        ("velocity_map", {}, (4, 10, 512, 64), np.float32, 0.0, 1.0),
        ("velocity_map", {"preset": "cpu"}, (4, 10, 64, 16), np.float32, 0.0, 1.0),
        ("velocity_map", {"preset": "cpu", "dtype": "uint8"}, (4, 10, 64, 16), np.uint8, 0, 255),
        (
            "velocity_map",
            {"preset": "cpu", "attention_channel": True},
            (5, 10, 64, 16),
            np.float32,
            0.0,
            1.0,
        ),
        ("occupancy_grid", {}, (7, 1, 20, 8), np.float32, -1.0, 1.0),
        ("kinematics", {}, (16, 8), np.float32, -1.0, 1.0),
        ("kinematics", {"vehicles_count": 4, "include_ego": False}, (4, 8), np.float32, -1.0, 1.0),
    ],
)
def test_spaces_are_exact_and_contain_the_observations(name, kwargs, shape, dtype, low, high):
    obs = make_observer(name, ROAD, **kwargs)
    space = obs.space()
    assert isinstance(space, spaces.Box)
    assert space.shape == shape and space.dtype == dtype
    assert np.all(space.low == low) and np.all(space.high == high)
    batched = obs.space(3)
    assert batched.shape == (3, *shape) and batched.dtype == dtype
    snap = world(120.0)
    masks = [np.ones(3, bool), np.ones(3, bool)]
    for result in (obs.reset(snap, [0, 1], masks), obs.observe(world(121.0), [0, 1], masks)):
        assert list(result) == [0, 1]
        for value in result.values():
            assert value.shape == shape and value.dtype == dtype
            assert space.contains(value)


def test_velocity_map_history_is_in_time_order():
    obs = VelocityMapObserver(ROAD, CPU4)
    first = obs.reset(world(120.0), [0], None)[0]
    # reset repeats the first frame T times
    assert all(hv_row(first, t) == hv_row(first, 0) for t in range(4))
    for s in (124.0, 128.0, 132.0):
        out = obs.observe(world(s), [0], None)[0]
    # 0.5 px/m, frame from global row 31: the HV (global rows 59-60 at s = 120 m) moves 2
    # rows per 4 m, oldest first.
    assert [hv_row(out, t) for t in range(4)] == [28, 30, 32, 34]


def test_histories_follow_vehicle_ids_when_rows_move():
    obs = VelocityMapObserver(ROAD, CPU4)
    obs.reset(world(120.0), [0, 1], None)  # rows 0, 1 = av0, av1
    swapped = world(124.0, order=("hv", "av1", "av0"))  # av0 now row 2, av1 row 1
    out = obs.observe(swapped, [2, 1], None)
    assert list(out) == [2, 1]
    reference = VelocityMapObserver(ROAD, CPU4)
    reference.reset(world(120.0), [0, 1], None)
    expected = reference.observe(world(124.0), [0, 1], None)
    np.testing.assert_array_equal(out[2], expected[0])  # av0's own history
    np.testing.assert_array_equal(out[1], expected[1])


def test_new_agent_starts_a_fresh_history_and_reset_forgets():
    obs = VelocityMapObserver(ROAD, CPU4)
    obs.reset(world(120.0), [0], None)
    obs.observe(world(124.0), [0], None)
    out = obs.observe(world(128.0), [0, 1], None)  # av1 is new
    assert len({hv_row(out[1], t) for t in range(4)}) == 1
    assert len({hv_row(out[0], t) for t in range(4)}) == 3
    fresh = obs.reset(world(140.0), [0], None)[0]
    assert len({hv_row(fresh, t) for t in range(4)}) == 1
    obs.forget("av0")
    again = obs.observe(world(144.0), [0], None)[0]
    assert len({hv_row(again, t) for t in range(4)}) == 1


def test_uint8_observation_is_the_rounded_float_one():
    fl = make_observer("velocity_map", ROAD, preset="cpu")
    u8 = make_observer("velocity_map", ROAD, preset="cpu", dtype="uint8")
    snap = Snapshot.from_rows(ids=["a", "b"], s=[100.0, 120.0], role=[AV, HV], v_s=[20.0, 27.0])
    masks = [np.ones(2, bool)]
    a = fl.reset(snap, [0], masks)[0]
    b = u8.reset(snap, [0], masks)[0]
    np.testing.assert_array_equal(b, np.rint(a * np.float32(255.0)).astype(np.uint8))
    assert b.max() == 255 and 0 < b[HV_CHANNEL].max() < 255


def test_visibility_masks_are_per_agent():
    obs = VelocityMapObserver(ROAD, CPU4)
    masks = [np.array([True, True, False]), np.array([True, True, True])]
    out = obs.reset(world(120.0), [0, 1], masks)
    assert not out[0][HV_CHANNEL].any()
    assert out[1][HV_CHANNEL].any()
    with pytest.raises(ValueError, match=r"\(2, 3\)"):
        obs.observe(world(120.0), [0, 1], [np.ones(2, bool), np.ones(2, bool)])


def test_occupancy_observer_stacks_grids():
    obs = OccupancyGridObserver(ROAD, OccupancyGridConfig(history=3))
    assert obs.space().shape == (7, 3, 20, 8)
    obs.reset(world(120.0), [0], None)
    out = obs.observe(world(126.0), [0], None)[0]
    # Column 4: the ego in row 6, av1 (ds = 40) in row 14, the HV at ds = 20 (row 10)
    # in the two oldest grids and at ds = 26 (row 11) in the newest.
    assert [np.nonzero(out[0, t, :, 4])[0].tolist() for t in range(3)] == [
        [6, 10, 14],
        [6, 10, 14],
        [6, 11, 14],
    ]


def test_kinematics_table_values():
    snap = Snapshot.from_rows(
        ids=["ego", "far", "near", "hidden", "mission"],
        s=[100.0, 180.0, 110.0, 101.0, 90.0],
        d=[0.0, 0.0, 0.0, 0.0, -8.0],
        role=[AV, HV, AV, HV, MISSION],
        v_s=[30.0, 20.0, 34.0, 30.0, 20.0],
        v_d=[0.0, 0.0, 0.0, 0.0, 1.0],
    )
    obs = KinematicsObserver(ROAD, KinematicsConfig(vehicles_count=4))
    table = obs.reset(snap, [0], [np.array([True, True, True, False, True])])[0]
    assert table.shape == (5, 8) and table.dtype == np.float32
    expected = np.array(
        [
            [1, 0, 0.0, 30 / 40, 0, 1, 0, 0],  # ego: absolute d, v_s, v_d
            [1, 10 / 100, 0, 4 / 20, 0, 1, 0, 0],  # near (10 m)
            [1, -10 / 100, -8 / 10, -10 / 20, 1 / 5, 0, 0, 1],  # mission (12.8 m)
            [1, 80 / 100, 0, -10 / 20, 0, 0, 1, 0],  # far (80 m)
            [0, 0, 0, 0, 0, 0, 0, 0],  # nobody else visible
        ],
        dtype=np.float32,
    )
    np.testing.assert_allclose(table, expected, rtol=1e-6, atol=1e-7)
    # Beyond the scale: clipped to +-1.
    snap2 = Snapshot.from_rows(ids=["ego", "x"], s=[0.0, 500.0], v_s=[50.0, 0.0])
    t2 = KinematicsObserver(ROAD, KinematicsConfig(vehicles_count=2)).observe(snap2, [0], None)[0]
    np.testing.assert_allclose(t2[:, :5], [[1, 0, 0, 1, 0], [1, 1, 0, -1, 0], [0, 0, 0, 0, 0]])


def test_factory_errors():
    with pytest.raises(ValueError, match="lidar"):
        make_observer("lidar", ROAD)
    with pytest.raises(ValueError, match="preset"):
        make_observer("occupancy_grid", ROAD, preset="cpu")
    with pytest.raises(ValueError, match="OccupancyGridConfig"):
        make_observer("occupancy_grid", ROAD, config=VelocityMapConfig())
    with pytest.raises(
        ConfigError, match="unknown fields.*histroy"
    ):  # no TypeError: one vocabulary
        make_observer("velocity_map", ROAD, preset="cpu", histroy=3)
    obs = make_observer("velocity_map", ROAD, config=CPU4, dtype="uint8")
    assert obs.space().shape == (4, 4, 64, 16) and obs.space().dtype == np.uint8
    assert make_observer("velocity_map", ROAD).space().shape == (4, 10, 512, 64)
