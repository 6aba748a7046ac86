"""`symco render` in a subprocess: a short episode's pictures, and bad input."""

import imageio.v3 as iio
import pytest

from tests.conftest import run_symco


def symco(*args):
    return run_symco(*args)


def test_render_writes_channel_pngs_animation_and_preview(tmp_path):
    out = tmp_path / "render"
    r = symco(
        "render",
        "--seed",
        0,
        "--out",
        out,
        "--steps",
        "0,2",
        "--preset",
        "cpu",
        "--episode-seconds",
        6,
        "--dpi",
        50,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert "animation shows av_1" in r.stdout  # the guide AV: nearest behind the mission vehicle
    for agent in ("av_0", "av_1", "av_2", "av_3"):
        for step in (0, 2):
            png = out / f"velocity_map_{agent}_step{step}.png"
            assert png.stat().st_size > 0
            img = iio.imread(png)
            assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    gif = iio.imread(out / "episode.gif")
    assert gif.ndim == 4 and gif.shape[0] == 7  # t = 0 and 6 policy steps
    preview = iio.imread(out / "preview.png")
    assert preview.shape[:2] == gif.shape[1:3]
    assert sorted(p.name for p in out.iterdir() if not p.name.startswith("velocity_map_")) == [
        "episode.gif",
        "preview.png",
    ]  # no temporary files left


@pytest.mark.parametrize(
    "args, needles",
    [
        (("--agent", "av_9"), ("av_9", "av_0")),
        (("--steps", "0,40"), ("40", "--steps")),
    ],
)
def test_render_bad_input_is_one_line_error(tmp_path, args, needles):
    r = symco("render", "--out", tmp_path / "x", "--preset", "cpu", "--quiet", *args)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    for needle in needles:
        assert needle in r.stderr
    assert not (tmp_path / "x" / "episode.gif").exists()


def test_render_a_shipped_model(tmp_path):
    """--checkpoint models/NAME.pt: the trained network drives every AV, on the
    VelocityMap size it was trained on; a --preset that does not fit is refused."""
    from pathlib import Path

    model = sorted((Path(__file__).parents[1] / "models").glob("*.pt"))[0]
    out = tmp_path / "render"
    r = symco(
        "render",
        "--checkpoint",
        model,
        "--out",
        out,
        "--steps",
        "0",
        "--episode-seconds",
        4,
        "--dpi",
        40,
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert f"policy=checkpoint {model.name}" in r.stdout
    assert iio.imread(out / "episode.gif").shape[0] == 5
    r = symco(
        "render", "--checkpoint", model, "--preset", "paper", "--out", tmp_path / "x", "--quiet"
    )
    assert r.returncode == 2 and "Traceback" not in r.stderr and "leave --preset out" in r.stderr
    r = symco("render", "--checkpoint", tmp_path / "none.pt", "--out", tmp_path / "y", "--quiet")
    assert r.returncode != 0 and "Traceback" not in r.stderr and "none.pt" in r.stderr


def test_speed_channel_pictures(tmp_path):
    """With the speed channel, the channel PNG has one more panel, titled, and the
    composite map leaves the speed channel out (it repeats the vehicles)."""
    from types import SimpleNamespace

    import numpy as np

    from symco_sumo.observe import VelocityMapConfig, VelocityMapRasterizer
    from symco_sumo.render import EpisodeRenderer, composite
    from symco_sumo.snapshot import AV, LaneStrip, RoadGeometry, Snapshot

    frame = np.random.default_rng(0).random((5, 64, 16)).astype(np.float32)
    np.testing.assert_array_equal(composite(frame, speed_channel=True), composite(frame[:4]))
    assert not np.array_equal(composite(frame), composite(frame[:4]))
    six = np.random.default_rng(1).random((6, 64, 16)).astype(np.float32)  # + the beacon
    np.testing.assert_array_equal(composite(six, speed_channel=True, beacons=1), composite(six[:4]))
    lane = LaneStrip("main_0", np.array([0.0, 1000.0]), np.zeros(2), 4.0, True)
    road = RoadGeometry((lane,), 0.0, 1000.0, 300.0, 400.0, 4.0)
    raster = VelocityMapRasterizer(VelocityMapConfig.cpu(speed_channel=True), road)
    snap = Snapshot.from_rows(ids=["a"], s=[100.0], role=[AV], speed=[25.0])
    widths = []
    for cfg in (VelocityMapConfig.cpu(), raster.config):
        r = VelocityMapRasterizer(cfg, road)
        png = EpisodeRenderer(SimpleNamespace(road=road), r, dpi=30).channels_png(
            r.render(snap, 0), snap, 0, "speed", tmp_path / f"{cfg.n_channels}.png"
        )
        widths.append(iio.imread(png).shape[1])
    assert widths[1] > widths[0]  # one panel more


def test_the_mark_channels_stay_out_of_the_composite():
    """The beacons and the mission role mark places and roles: the quick frame of a map
    with them equals that of the map without them."""
    from types import SimpleNamespace

    import numpy as np

    from symco_sumo.observe import VelocityMapConfig, VelocityMapRasterizer
    from symco_sumo.render import EpisodeRenderer
    from symco_sumo.snapshot import AV, MISSION, LaneStrip, RoadGeometry, Snapshot

    lane = LaneStrip("main_0", np.array([0.0, 1000.0]), np.zeros(2), 4.0, True)
    road = RoadGeometry((lane,), 0.0, 1000.0, 300.0, 400.0, 4.0)
    snap = Snapshot.from_rows(
        ids=["a", "b", "m"], s=[100.0, 60.0, 300.0], role=[AV, AV, MISSION], speed=[25.0] * 3
    )
    plain = VelocityMapConfig.cpu(speed_channel=True)
    marked = VelocityMapConfig.cpu(
        speed_channel=True, mission_beacon_m=512.0, av_beacon=True, mission_role=True
    )
    images = []
    for cfg in (plain, marked):
        r = VelocityMapRasterizer(cfg, road)
        frame = r.render(snap, 0)
        images.append(
            EpisodeRenderer(SimpleNamespace(road=road, merge_s=350.0), r).quick_frame(
                snap, "a", frame
            )
        )
    assert frame[-1].max() == 1.0  # "a" is the guide: the role channel is lit
    np.testing.assert_array_equal(images[0], images[1])
