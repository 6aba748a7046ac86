"""VelocityMap rasterizer: exact pixels for hand-placed vehicles, and properties."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import make_ramp_road, make_straight_road, ramp_centre_d, ramp_centre_slope
from hypothesis import given, settings
from hypothesis import strategies as st

from symco_sumo.observe import VelocityMapConfig, VelocityMapRasterizer, velocity_value
from symco_sumo.observe.velocity_map import (
    ATTENTION_CHANNEL,
    AV_CHANNEL,
    HV_CHANNEL,
    LAYOUT_CHANNEL,
    MISSION_CHANNEL,
)
from symco_sumo.snapshot import AV, HV, MISSION, RoadGeometry, Snapshot

PAPER = VelocityMapConfig.paper()
BETA = 1.0 / math.log(20.0)

# Paper frame of an ego at s = 100 m, d = 0 (2 px/m, 512 x 64 px, 154 rows behind):
# row r covers s in [23 + r/2, 23.5 + r/2), column c covers d in [-16 + c/2, -15.5 + c/2).
S0, D0 = 23.0, -16.0


def z_log(v: float) -> float:
    """The paper's map with the default constants, written out independently."""
    v = abs(v)
    return 1.0 if v <= 1.0 else min(1.0, max(0.0, 1.0 - BETA * math.log(v)))


def snap(**cols) -> Snapshot:
    cols.setdefault("width", [2.0] * len(cols["ids"]))
    return Snapshot.from_rows(**cols)


def nonzero_box(channel: np.ndarray) -> tuple[int, int, int, int]:
    """(row start, row stop, col start, col stop) of the nonzero pixels."""
    rows = np.nonzero(channel.any(axis=1))[0]
    cols = np.nonzero(channel.any(axis=0))[0]
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


@pytest.fixture(scope="module")
def paper_raster() -> VelocityMapRasterizer:
    return VelocityMapRasterizer(PAPER, make_straight_road())


# --------------------------------------------------------------------- value map
def test_default_constants_make_a_continuous_map_reaching_zero_at_20_mps():
    cfg = VelocityMapConfig()
    assert cfg.v0_mps == 1.0 and cfg.alpha == 1.0
    assert cfg.beta == pytest.approx(BETA)
    speeds = np.array([0.0, 0.5, 1.0, 1.0 + 1e-9, 2.0, 5.0, 10.0, 19.0, 20.0, 35.0, -5.0])
    expected = [z_log(v) for v in speeds]
    np.testing.assert_allclose(velocity_value(speeds, cfg), expected, atol=1e-12)
    assert velocity_value(20.0, cfg) == pytest.approx(0.0, abs=1e-12)
    assert velocity_value(5.0, cfg) == pytest.approx(1.0 - math.log(5.0) / math.log(20.0))


def test_log_map_with_other_constants_follows_the_formula_and_clips():
    cfg = VelocityMapConfig(alpha=2.0, beta=0.5, v0_mps=3.0)
    v = np.array([0.0, 2.9, 3.1, 6.0, 100.0])
    raw = np.where(np.abs(v) > 3.0, 1.0 - 0.5 * np.log(2.0 * np.maximum(np.abs(v), 1e-9)), 1.0)
    np.testing.assert_allclose(velocity_value(v, cfg), np.clip(raw, 0.0, 1.0))
    assert velocity_value(100.0, cfg) == 0.0


def test_linear_map():
    cfg = VelocityMapConfig(value_map="linear", linear_range_mps=10.0)
    np.testing.assert_allclose(
        velocity_value([0.0, 2.5, -5.0, 10.0, 30.0], cfg), [1.0, 0.75, 0.5, 0.0, 0.0]
    )


# --------------------------------------------------------------------- geometry
def test_ego_footprint_position_and_size(paper_raster):
    s = snap(ids=["ego"], s=[100.0], d=[0.0], role=[AV], speed=[25.0], length=[5.0], width=[2.0])
    frame = paper_raster.render(s, 0)
    assert frame.shape == (4, 512, 64) and frame.dtype == np.float32
    assert paper_raster.frame_origin_m(100.0, 0.0) == (S0, D0)
    # s in [97.5, 102.5) -> rows 149..158 (10 px = 5 m); d in [-1, 1) -> cols 30..33.
    expected = np.zeros((512, 64), np.float32)
    expected[149:159, 30:34] = 1.0
    np.testing.assert_array_equal(frame[AV_CHANNEL], expected)
    assert not frame[HV_CHANNEL].any() and not frame[MISSION_CHANNEL].any()


def test_other_vehicles_values_from_relative_longitudinal_speed(paper_raster):
    s = snap(
        ids=["ego", "hv_fast", "av_slow", "mission"],
        s=[100.0, 120.0, 60.0, 140.0],
        d=[0.0, 0.0, 4.0, -4.0],
        role=[AV, HV, AV, MISSION],
        v_s=[25.0, 30.0, 15.0, 25.5],
        speed=[25.0, 30.0, 15.0, 25.5],
    )
    frame = paper_raster.render(s, 0)
    # hv_fast: s in [117.5, 122.5) -> rows 189..198, v = +5 m/s.
    assert nonzero_box(frame[HV_CHANNEL]) == (189, 199, 30, 34)
    np.testing.assert_allclose(frame[HV_CHANNEL, 189:199, 30:34], z_log(5.0), rtol=1e-6)
    # av_slow: s in [57.5, 62.5) -> rows 69..78; d in [3, 5) -> cols 38..41; v = -10 m/s.
    av = frame[AV_CHANNEL].copy()
    np.testing.assert_allclose(av[69:79, 38:42], z_log(-10.0), rtol=1e-6)
    av[69:79, 38:42] = 0.0
    av[149:159, 30:34] = 0.0  # the ego
    assert not av.any()
    # Mission vehicle: its own channel only, v = 0.5 m/s <= v0 -> 1.
    assert nonzero_box(frame[MISSION_CHANNEL]) == (229, 239, 22, 26)
    np.testing.assert_array_equal(frame[MISSION_CHANNEL, 229:239, 22:26], 1.0)


def test_very_fast_vehicle_keeps_the_presence_floor(paper_raster):
    s = snap(ids=["ego", "hv"], s=[100.0, 130.0], role=[AV, HV], v_s=[20.0, 50.0])
    frame = paper_raster.render(s, 0)
    assert z_log(30.0) == 0.0
    np.testing.assert_allclose(frame[HV_CHANNEL, 209:219, 30:34], 1.0 / 255.0)
    assert np.count_nonzero(frame[HV_CHANNEL]) == 40
    assert round(float(frame[HV_CHANNEL].max()) * 255) == 1  # survives uint8


def test_overlapping_vehicles_take_the_max(paper_raster):
    s = snap(
        ids=["ego", "a", "b"],
        s=[100.0, 120.0, 122.0],
        role=[AV, HV, HV],
        v_s=[25.0, 35.0, 27.0],  # a: |v| = 10, b: |v| = 2 (brighter)
    )
    frame = paper_raster.render(s, 0)
    hv = frame[HV_CHANNEL]
    # a covers rows 189..198, b rows 193..202.
    np.testing.assert_allclose(hv[189:193, 30:34], z_log(10.0), rtol=1e-6)
    np.testing.assert_allclose(hv[193:203, 30:34], z_log(2.0), rtol=1e-6)
    assert np.count_nonzero(hv) == 14 * 4


@pytest.mark.parametrize(
    ("s_m", "d_m", "rows"),
    [
        (100.0 + 185.0, 0.0, None),  # [282.5, 287.5) beyond the front edge at 279 m: dropped
        (100.0 - 80.0, 0.0, None),  # [17.5, 22.5) behind s0 = 23: dropped
        (100.0, 20.0, None),  # 20 m to the left, frame reaches 16 m: dropped
        (24.0, 0.0, (0, 7)),  # [21.5, 26.5): clipped to rows 0..6
        (278.0, 0.0, (505, 512)),  # [275.5, 280.5): rows 505..514 clipped to 505..511
    ],
)
def test_vehicles_outside_dropped_and_partly_outside_clipped(paper_raster, s_m, d_m, rows):
    s = snap(ids=["ego", "hv"], s=[100.0, s_m], d=[0.0, d_m], role=[AV, HV], v_s=[25.0, 25.0])
    hv = paper_raster.render(s, 0)[HV_CHANNEL]
    if rows is None:
        assert not hv.any()
    else:
        assert nonzero_box(hv) == (rows[0], rows[1], 30, 34)
        np.testing.assert_array_equal(hv[rows[0] : rows[1], 30:34], 1.0)


def test_lateral_clipping(paper_raster):
    s = snap(ids=["ego", "hv"], s=[100.0, 120.0], d=[0.0, 15.5], role=[AV, HV], width=[2.0, 2.0])
    hv = paper_raster.render(s, 0)[HV_CHANNEL]
    # d in [14.5, 16.5) -> cols 61..64, clipped to 61..63.
    assert nonzero_box(hv) == (189, 199, 61, 64)


def test_visibility_mask_hides_others_but_never_the_ego(paper_raster):
    s = snap(ids=["ego", "hv", "av"], s=[100.0, 120.0, 80.0], role=[AV, HV, AV])
    frame = paper_raster.render(s, 0, np.array([False, False, True]))
    assert not frame[HV_CHANNEL].any()
    assert frame[AV_CHANNEL, 149:159, 30:34].min() == 1.0  # the ego
    assert frame[AV_CHANNEL, 109:119, 30:34].min() == 1.0  # the visible AV
    assert np.count_nonzero(frame[AV_CHANNEL]) == 80


def test_attention_channel_holds_the_ego_only():
    cfg = VelocityMapConfig.paper(attention_channel=True)
    raster = VelocityMapRasterizer(cfg, make_straight_road())
    s = snap(ids=["ego", "av"], s=[100.0, 120.0], role=[AV, AV], v_s=[25.0, 25.0])
    frame = raster.render(s, 0)
    assert frame.shape == (5, 512, 64)
    expected = np.zeros((512, 64), np.float32)
    expected[149:159, 30:34] = 1.0
    np.testing.assert_array_equal(frame[ATTENTION_CHANNEL], expected)
    assert nonzero_box(frame[AV_CHANNEL]) == (189, 199, 30, 34)  # the other AV, not the ego
    # Without attention the ego is in the AV channel.
    plain = VelocityMapRasterizer(PAPER, make_straight_road()).render(s, 0)
    assert plain.shape == (4, 512, 64)
    np.testing.assert_array_equal(plain[AV_CHANNEL, 149:159, 30:34], 1.0)


@pytest.mark.parametrize("attention", [False, True])
def test_speed_channel_draws_every_vehicles_own_speed_last(attention):
    """The speed channel comes last (after attention), draws the ego and every visible
    vehicle with v_s / speed_range_mps (a stopped one at the floor, a fast one at 1), and
    leaves the other channels as they are without it."""
    cfg = VelocityMapConfig.paper(attention_channel=attention, speed_channel=True)
    from symco_sumo.observe import channel_names

    names = channel_names(cfg)
    assert names[-1] == "speed" and len(names) == cfg.n_channels == 5 + int(attention)
    raster = VelocityMapRasterizer(cfg, make_straight_road())
    s = snap(
        ids=["ego", "hv", "m", "hidden", "fast"],
        s=[100.0, 120.0, 80.0, 60.0, 140.0],
        role=[AV, HV, MISSION, HV, HV],
        v_s=[30.0, 0.0, 10.0, 20.0, 50.0],
    )
    frame = raster.render(s, 0, np.array([True, True, True, False, True]))
    speed = frame[-1]
    expected = np.zeros((512, 64), np.float32)
    expected[149:159, 30:34] = 30.0 / 40.0  # the ego
    expected[189:199, 30:34] = 1.0 / 255.0  # stopped: the floor
    expected[109:119, 30:34] = 10.0 / 40.0  # the mission vehicle
    expected[229:239, 30:34] = 1.0  # faster than the range
    np.testing.assert_allclose(speed, expected, rtol=1e-6)
    plain = VelocityMapRasterizer(
        VelocityMapConfig.paper(attention_channel=attention), make_straight_road()
    )
    np.testing.assert_array_equal(
        frame[:-1], plain.render(s, 0, np.array([True, True, True, False, True]))
    )
    assert channel_names(VelocityMapConfig()) == ("layout", "av", "hv", "mission")


def test_mission_ego_marks_itself_in_the_mission_channel(paper_raster):
    s = snap(ids=["m", "hv"], s=[100.0, 120.0], role=[MISSION, HV])
    frame = paper_raster.render(s, 0)
    expected = np.zeros((512, 64), np.float32)
    expected[149:159, 30:34] = 1.0
    np.testing.assert_array_equal(frame[MISSION_CHANNEL], expected)
    np.testing.assert_array_equal(frame[AV_CHANNEL], expected)


@pytest.mark.parametrize(("fraction", "behind_rows"), [(0.0, 0), (0.3, 30), (0.5, 50), (1.0, 100)])
def test_behind_fraction_places_the_ego(fraction, behind_rows):
    cfg = VelocityMapConfig(
        length_m=100.0, width_m=20.0, resolution_px_per_m=1.0, behind_fraction=fraction
    )
    raster = VelocityMapRasterizer(cfg, make_straight_road())
    assert cfg.behind_px == behind_rows
    s = snap(ids=["ego"], s=[500.0], role=[AV], length=[4.0])
    av = raster.render(s, 0)[AV_CHANNEL]
    # The frame starts behind_rows metres behind the ego; its 4 m footprint straddles that row.
    assert raster.frame_origin_m(500.0, 0.0) == (500.0 - behind_rows, -10.0)
    start, stop = behind_rows - 2, behind_rows + 2
    assert nonzero_box(av)[:2] == (max(start, 0), min(stop, 100))


def test_small_vehicle_at_low_resolution_keeps_one_pixel():
    cfg = VelocityMapConfig.cpu()  # 0.5 px/m: a 1.8 m wide car is 0.9 px
    raster = VelocityMapRasterizer(cfg, make_straight_road())
    s = Snapshot.from_rows(ids=["ego", "hv"], s=[100.0, 130.0], d=[0.0, 2.0], role=[AV, HV])
    frame = raster.render(s, 0)
    assert frame.shape == (4, 64, 16)
    hv = frame[HV_CHANNEL]
    # Frame: origin row floor(50 - 19 + 0.5) = 31, col -8. s in [127.5, 132.5) -> global
    # rows 64..65 -> frame rows 33..34. d in [1.1, 2.9) m = [0.55, 1.45) px covers no pixel
    # centre, so the pixel under its centre is drawn: global 1 -> frame col 9.
    assert nonzero_box(hv) == (33, 35, 9, 10)


# --------------------------------------------------------------------- layout
def test_straight_layout_is_the_lane_and_stops_at_the_road_end(paper_raster):
    s = snap(ids=["ego"], s=[50.0], role=[AV])
    layout = paper_raster.render(s, 0)[LAYOUT_CHANNEL]
    # Frame s0 = 50 - 77 = -27 m: rows below 54 lie before the road starts (s < 0).
    expected = np.zeros((512, 64), np.float32)
    expected[54:, 28:36] = 1.0  # d in [-2, 2): 8 px
    np.testing.assert_array_equal(layout, expected)


def test_curved_ramp_vehicle_lateral_offset_and_layout():
    road = make_ramp_road()
    raster = VelocityMapRasterizer(PAPER, road)
    ramp_s = 130.0
    ramp_d = float(ramp_centre_d(ramp_s))  # -8 - 4 cos(pi/4) = -10.83 m
    s = snap(
        ids=["ego", "mission"],
        s=[150.0, ramp_s],
        d=[0.0, ramp_d],
        role=[AV, MISSION],
        length=[5.0, 5.0],
        width=[2.0, 2.0],
    )
    frame = raster.render(s, 0)
    s0, d0 = raster.frame_origin_m(150.0, 0.0)
    assert (s0, d0) == (150.0 - 77.0, -16.0)
    # Pixel under the vehicle centre, from the frame origin.
    row = math.floor((ramp_s - s0) * 2.0)
    col = math.floor((ramp_d - d0) * 2.0)
    assert (row, col) == (114, 10)
    r0, r1, c0, c1 = nonzero_box(frame[MISSION_CHANNEL])
    assert (r0, r1) == (row - 5, row + 5)
    # d in [-11.83, -9.83) -> pixel centres at -11.75 .. -10.25 -> cols 8..11.
    assert (c0, c1) == (8, 12) and c0 <= col < c1
    assert frame[LAYOUT_CHANNEL, r0:r1, c0:c1].min() == 1.0  # it drives on the ramp

    # The whole layout against the analytic road: pixel centres well inside a lane are
    # 1, well outside every lane are 0 (a 5 cm band around each edge is not judged).
    layout = frame[LAYOUT_CHANNEL]
    s_c = s0 + (np.arange(512) + 0.5) / 2.0
    d_c = d0 + (np.arange(64) + 0.5) / 2.0
    half_ramp = 2.0 * np.sqrt(1.0 + ramp_centre_slope(s_c) ** 2)
    off_ramp = np.abs(d_c[None, :] - ramp_centre_d(s_c)[:, None]) - half_ramp[:, None]
    off_main = np.abs(d_c)[None, :] - 2.0
    on_ramp_road = (s_c >= 0.0) & (s_c <= 330.0)
    margin = np.minimum(np.where(on_ramp_road[:, None], off_ramp, np.inf), off_main)
    assert np.all(layout[margin < -0.05] == 1.0)
    assert np.all(layout[margin > 0.05] == 0.0)
    # Between the ramp and the main lane at s = 130 m there is no road.
    gap_col = math.floor((-5.0 - d0) * 2.0)
    assert layout[row, gap_col] == 0.0
    assert set(np.unique(layout).tolist()) <= {0.0, 1.0}


def test_layout_is_rasterized_once_and_cropped(paper_raster):
    canvas_before = paper_raster.layout_canvas.copy()
    for s_ego in (100.0, 400.0, 900.0):
        paper_raster.render(snap(ids=["ego"], s=[s_ego], role=[AV]), 0)
    np.testing.assert_array_equal(paper_raster.layout_canvas, canvas_before)
    with pytest.raises(ValueError):
        paper_raster.layout_canvas[0, 0] = 2.0


def test_ego_off_the_canvas_gets_an_empty_layout(paper_raster):
    s = snap(ids=["ego"], s=[5000.0], d=[300.0], role=[AV])
    frame = paper_raster.render(s, 0)
    assert not frame[LAYOUT_CHANNEL].any()
    assert np.count_nonzero(frame[AV_CHANNEL]) == 40


# --------------------------------------------------------------------- sizes
@pytest.mark.parametrize(
    ("length_px", "width_px"), [(300, 64), (600, 300), (512, 256), (1024, 600)]
)
def test_sizes_beyond_uint8_are_exact(length_px, width_px):
    """Regression: highway-env once cast grid sizes to uint8 (300 px -> 44 px)."""
    cfg = VelocityMapConfig.from_pixels(length_px, width_px, 1.0)
    assert (cfg.length_px, cfg.width_px) == (length_px, width_px)
    assert type(cfg.length_px) is int and type(cfg.width_px) is int
    raster = VelocityMapRasterizer(cfg, make_straight_road(3000.0))
    behind = cfg.behind_px
    ahead_m = length_px - behind - 10.0  # a vehicle 10 rows before the front edge
    s = snap(ids=["ego", "hv"], s=[1000.0, 1000.0 + ahead_m], role=[AV, HV], length=[4.0, 4.0])
    frame = raster.render(s, 0)
    assert frame.shape == (4, length_px, width_px)
    r0, r1, _, _ = nonzero_box(frame[HV_CHANNEL])
    assert (r0, r1) == (length_px - 12, length_px - 8)


def test_paper_with_300_m_length_is_600_px():
    cfg = VelocityMapConfig.paper(length_m=300.0)
    assert cfg.frame_shape == (4, 600, 64)


def test_presets():
    assert VelocityMapConfig.paper().frame_shape == (4, 512, 64)
    assert VelocityMapConfig.paper().stack_shape == (4, 10, 512, 64)
    assert VelocityMapConfig.cpu().frame_shape == (4, 64, 16)
    assert VelocityMapConfig.paper(attention_channel=True).frame_shape == (5, 512, 64)
    assert VelocityMapConfig.cpu(attention_channel=True, speed_channel=True).stack_shape == (
        6,
        10,
        64,
        16,
    )


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"length_m": -1.0}, "-1.0"),
        ({"length_m": 10.3, "resolution_px_per_m": 1.0}, "10.3"),
        ({"behind_fraction": 1.5}, "1.5"),
        ({"dtype": "int8"}, "int8"),
        ({"value_map": "cubic"}, "cubic"),
        ({"history": 0}, "0"),
        ({"alpha": 0.0}, "0.0"),
        ({"vehicle_floor": 0.0}, "0.0"),
        ({"speed_channel": 1}, "speed_channel"),
        ({"speed_range_mps": 0.0}, "speed_range_mps"),
        ({"background_avs": "mission"}, "background_avs"),
    ],
)
def test_config_errors_state_the_value(kwargs, fragment):
    with pytest.raises(ValueError, match=fragment):
        VelocityMapConfig(**kwargs)


def test_config_is_frozen():
    with pytest.raises(AttributeError):
        PAPER.length_m = 10.0  # type: ignore[misc]


# --------------------------------------------------------------------- properties
SMALL = VelocityMapConfig(length_m=40.0, width_m=16.0, resolution_px_per_m=1.0)
SMALL_RASTER = VelocityMapRasterizer(SMALL, make_ramp_road())


@st.composite
def states(draw) -> tuple[Snapshot, list[int], np.ndarray]:
    n = draw(st.integers(1, 12))
    f = st.floats(-50.0, 1100.0, allow_nan=False)
    s = draw(st.lists(f, min_size=n, max_size=n))
    d = draw(st.lists(st.floats(-20.0, 20.0, allow_nan=False), min_size=n, max_size=n))
    v = draw(st.lists(st.floats(-40.0, 60.0, allow_nan=False), min_size=n, max_size=n))
    length = draw(st.lists(st.floats(0.1, 20.0), min_size=n, max_size=n))
    width = draw(st.lists(st.floats(0.1, 4.0), min_size=n, max_size=n))
    role = draw(st.lists(st.sampled_from([HV, AV, MISSION]), min_size=n, max_size=n))
    snapshot = Snapshot.from_rows(
        ids=[f"v{i}" for i in range(n)], s=s, d=d, v_s=v, length=length, width=width, role=role
    )
    egos = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=4))
    masks = np.array(
        draw(
            st.lists(
                st.lists(st.booleans(), min_size=n, max_size=n),
                min_size=len(egos),
                max_size=len(egos),
            )
        )
    )
    return snapshot, egos, masks


@settings(max_examples=60, deadline=None)
@given(states())
def test_frames_have_exact_shape_dtype_and_range(state):
    snapshot, egos, masks = state
    batch = SMALL_RASTER.render_batch(snapshot, egos, masks)
    assert batch.shape == (len(egos), 4, 40, 16) and batch.dtype == np.float32
    assert batch.min() >= 0.0 and batch.max() <= 1.0
    assert set(np.unique(batch[:, LAYOUT_CHANNEL]).tolist()) <= {0.0, 1.0}
    vehicles = batch[:, 1:]
    assert np.all((vehicles == 0.0) | (vehicles >= np.float32(SMALL.vehicle_floor)))
    for k, ego in enumerate(egos):
        single = SMALL_RASTER.render(snapshot, ego, masks[k])
        np.testing.assert_array_equal(single, batch[k])
        # The ego is always drawn, with value 1 (its relative speed is 0).
        assert np.count_nonzero(single[AV_CHANNEL] == 1.0) >= 1


@settings(max_examples=40, deadline=None)
@given(states())
def test_hidden_vehicles_change_nothing(state):
    snapshot, egos, masks = state
    ego = egos[0]
    only_ego = np.zeros(len(snapshot), dtype=bool)
    alone = SMALL_RASTER.render(snapshot, ego, only_ego)
    solo = Snapshot.from_rows(
        ids=["ego"],
        s=[snapshot.s[ego]],
        d=[snapshot.d[ego]],
        v_s=[snapshot.v_s[ego]],
        length=[snapshot.length[ego]],
        width=[snapshot.width[ego]],
        role=[snapshot.role[ego]],
    )
    np.testing.assert_array_equal(alone, SMALL_RASTER.render(solo, 0))


def test_ramp_layout_value_dims_the_lanes_off_the_main_road():
    """ramp_layout_value 0.5: the ramp's pixels are 0.5, the main lane's stay 1 (also
    where the two touch); the default draws every lane at 1, as the paper."""
    road = make_ramp_road()
    dim = VelocityMapRasterizer(VelocityMapConfig.paper(ramp_layout_value=0.5), road).layout_canvas
    plain = VelocityMapRasterizer(PAPER, road).layout_canvas
    main_only = RoadGeometry(
        tuple(lane for lane in road.lanes if lane.is_main),
        road.s_min,
        road.s_max,
        road.merge_s,
        road.merge_end_s,
        road.main_lane_width_m,
    )
    main = VelocityMapRasterizer(PAPER, main_only).layout_canvas
    assert set(np.unique(plain)) == {0.0, 1.0} and set(np.unique(dim)) == {0.0, 0.5, 1.0}
    # every main-lane pixel stays 1, where the ramp touches it too; the rest of the ramp is 0.5
    assert np.count_nonzero(dim == 1.0) == np.count_nonzero(main) > 0
    assert np.count_nonzero(dim == 0.5) == np.count_nonzero(plain) - np.count_nonzero(main) > 0
    np.testing.assert_array_equal(dim > 0, plain > 0)  # the same road, dimmer off the main lanes
    with pytest.raises(ValueError, match="ramp_layout_value"):
        VelocityMapConfig(ramp_layout_value=0.0)


@pytest.mark.parametrize("background", ["av", "hv"])
def test_background_avs_join_the_humans_only_when_asked(background):
    """An agent AV (speed_level >= 0) stays in the AV channel; a traffic AV (-1) moves to
    the HV channel with background_avs="hv"; the ego and the humans never move."""
    raster = VelocityMapRasterizer(
        dataclasses.replace(VelocityMapConfig.paper(), background_avs=background),
        make_straight_road(),
    )
    s = snap(
        ids=["ego", "av_1", "bg_av_0", "hv"],
        s=[100.0, 120.0, 140.0, 60.0],
        d=[0.0, 0.0, 0.0, 0.0],
        role=[AV, AV, AV, HV],
        v_s=[25.0] * 4,
        speed=[25.0] * 4,
        speed_level=[1, 1, -1, -1],
    )
    frame = raster.render(s, 0)
    # rows: ego 149..158, av_1 189..198, bg_av_0 229..238, hv 69..78 (2 px/m from s = 23)
    assert frame[AV_CHANNEL, 149:159].any() and frame[AV_CHANNEL, 189:199].any()
    assert frame[HV_CHANNEL, 69:79].any()
    bg_in_av = frame[AV_CHANNEL, 229:239].any()
    bg_in_hv = frame[HV_CHANNEL, 229:239].any()
    assert (bg_in_av, bg_in_hv) == ((True, False) if background == "av" else (False, True))
    assert not frame[HV_CHANNEL, 149:199].any()


def test_mission_beacon_marks_the_mission_beyond_the_frame():
    """The beacon channel (last) has one pixel per known mission vehicle within its reach,
    clipped into the frame, valued 1 - |Δs| / reach; the other channels are unchanged."""
    cpu = VelocityMapConfig.cpu(speed_channel=True)
    beacon = dataclasses.replace(cpu, mission_beacon_m=512.0)
    assert beacon.n_channels == cpu.n_channels + 1 and not cpu.beacon_channel
    road = make_ramp_road()
    plain, marked = VelocityMapRasterizer(cpu, road), VelocityMapRasterizer(beacon, road)
    # cpu frame of an ego at s = 100, d = 0: global rows 31..94 (s 62..190), columns -8..7
    # (d -16..16), at 0.5 px/m
    cases = {
        "inside": (150.0, 0.0, (44, 8)),
        "ahead, far to the side": (400.0, -40.0, (63, 0)),
        "behind, to the left": (20.0, 30.0, (0, 15)),
        "beyond the reach": (700.0, 0.0, None),
    }
    for name, (s_m, d_m, pixel) in cases.items():
        scene = snap(
            ids=["ego", "m"],
            s=[100.0, s_m],
            d=[0.0, d_m],
            role=[AV, MISSION],
            v_s=[25.0, 20.0],
            speed=[25.0, 20.0],
        )
        frame = marked.render(scene, 0)
        np.testing.assert_array_equal(frame[:-1], plain.render(scene, 0), err_msg=name)
        lit = np.argwhere(frame[-1] > 0)
        if pixel is None:
            assert lit.size == 0, name
            continue
        assert [tuple(p) for p in lit] == [pixel], name
        assert frame[-1][pixel] == pytest.approx(1.0 - abs(s_m - 100.0) / 512.0), name
        # not known to the ego (V2V): no beacon; the mission vehicle as ego: none either
        assert not marked.render(scene, 0, visible_mask=np.array([True, False]))[-1].any()
        assert not marked.render(scene, 1)[-1].any()
    with pytest.raises(ValueError, match="mission_beacon_m"):
        VelocityMapConfig(mission_beacon_m=-1.0)


def test_av_beacon_marks_the_agents_the_av_channel_draws():
    """The AV beacon (after the mission beacon) marks every other vehicle of the AV channel
    within the reach at its clipped centre, the nearest one's value on a shared pixel;
    humans, the mission vehicle and (with background_avs="hv") the traffic's AVs are not
    marked; it needs the mission beacon's reach."""
    cfg = VelocityMapConfig.cpu(
        speed_channel=True, mission_beacon_m=512.0, av_beacon=True, background_avs="hv"
    )
    from symco_sumo.observe.velocity_map import channel_names

    assert channel_names(cfg)[-2:] == ("mission_beacon", "av_beacon")
    raster = VelocityMapRasterizer(cfg, make_ramp_road())
    scene = snap(
        ids=["ego", "av_near", "av_far", "av_farther", "av_behind_it", "bg_av", "hv", "m"],
        s=[100.0, 150.0, 300.0, 400.0, 450.0, 350.0, 330.0, 500.0],
        d=[0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, -40.0],
        role=[AV, AV, AV, AV, AV, AV, HV, MISSION],
        v_s=[25.0] * 8,
        speed=[25.0] * 8,
        speed_level=[1, 1, 1, 1, 1, -1, -1, -1],
    )
    frame = raster.render(scene, 0)
    lit = {tuple(p): frame[-1][tuple(p)] for p in np.argwhere(frame[-1] > 0)}
    # av_near inside the frame at row 44; av_far, av_farther and av_behind_it clipped to
    # row 63, columns 8, 9 and 8 (d 0, 3 and 0 m): av_far is nearer than av_behind_it
    assert set(lit) == {(44, 8), (63, 8), (63, 9)}
    assert lit[(44, 8)] == pytest.approx(1 - 50 / 512)
    assert lit[(63, 8)] == pytest.approx(1 - 200 / 512)
    assert lit[(63, 9)] == pytest.approx(1 - 300 / 512)
    assert [tuple(p) for p in np.argwhere(frame[-2] > 0)] == [(63, 0)]  # the mission
    with pytest.raises(ValueError, match="av_beacon"):
        VelocityMapConfig(av_beacon=True)


def test_mission_role_says_guide_opener_follower_over_the_whole_frame():
    """The mission-role channel (last) is one value per frame: 1 for the agent nearest
    behind the mission vehicle it knows of (no other agent between), 0.25 behind such a
    one, 0.5 ahead of it; humans and the traffic's AVs in between do not count; 0 beyond
    the reach, when the ego does not know of it, as the mission vehicle and after the merge."""
    from dataclasses import replace

    from symco_sumo.observe.velocity_map import ROLE_VALUES, channel_names

    cfg = VelocityMapConfig.cpu(
        mission_beacon_m=512.0, av_beacon=True, mission_role=True, background_avs="hv"
    )
    assert channel_names(cfg)[-3:] == ("mission_beacon", "av_beacon", "mission_role")
    raster = VelocityMapRasterizer(cfg, make_ramp_road())
    ids = ["guide", "follower", "opener", "bg_av", "hv", "m", "far"]
    scene = snap(
        ids=ids,
        s=[300.0, 250.0, 450.0, 350.0, 320.0, 400.0, -200.0],
        d=[0.0, 0.0, 0.0, 0.0, 0.0, -40.0, 0.0],
        role=[AV, AV, AV, AV, HV, MISSION, AV],
        v_s=[25.0] * 7,
        speed=[25.0] * 7,
        speed_level=[1, 1, 1, -1, -1, -1, 1],
    )
    expected = {"guide": "guide", "follower": "follower", "opener": "opener", "m": "none"}
    expected["far"] = "none"  # 600 m behind the mission: beyond the 512 m reach
    for name, role in expected.items():
        frame = raster.render(scene, ids.index(name))
        assert np.all(frame[-1] == ROLE_VALUES[role]), name
    # the follower does not know of the guide (V2V): it is the guide; not of the mission: none
    sees = np.ones(len(ids), dtype=bool)
    sees[0] = False
    assert np.all(raster.render(scene, 1, visible_mask=sees)[-1] == ROLE_VALUES["guide"])
    sees = np.ones(len(ids), dtype=bool)
    sees[5] = False
    assert not raster.render(scene, 1, visible_mask=sees)[-1].any()
    assert not raster.render(replace(scene, mission_merged=True), 0)[-1].any()
    # the other channels are those of the map without it
    plain = VelocityMapRasterizer(replace(cfg, mission_role=False), make_ramp_road())
    np.testing.assert_array_equal(raster.render(scene, 0)[:-1], plain.render(scene, 0))
    with pytest.raises(ValueError, match="mission_role"):
        VelocityMapConfig(mission_role=True)
