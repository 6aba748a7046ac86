"""FCD output: every attribute SUMO wrote survives read_fcd and the csv/parquet conversion."""

from __future__ import annotations

import gzip
import math
import re
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from symco_sumo.fcd import FCD_COLUMNS, STRING_COLUMNS, convert, read_fcd


@pytest.fixture(scope="module")
def fcd_xml(tmp_path_factory):
    """SUMO's FCD XML of one whole episode (4 AVs at 25 m/s, seed 0)."""
    import symco_sumo

    out = tmp_path_factory.mktemp("fcd")
    env = symco_sumo.parallel_env(observation="kinematics", fcd_dir=str(out))
    try:
        env.reset(seed=0)
        while env.agents:
            env.step({a: 1 for a in env.agents})
    finally:
        env.close()  # SUMO writes the closing tags when the run ends
    (path,) = env.fcd_paths
    return path


def _independent(path) -> tuple[list[str], list[dict[str, str]]]:
    """(attribute names in first-seen order, one {time, attrs} per vehicle) by ElementTree."""
    names: dict[str, None] = {"time": None}
    rows = []
    for step in ET.parse(path).getroot().iter("timestep"):
        for veh in step.iter("vehicle"):
            names.update(dict.fromkeys(veh.attrib))
            rows.append({"time": step.get("time"), **veh.attrib})
    return list(names), rows


def _assert_matches_xml(df: pd.DataFrame, path) -> None:
    names, rows = _independent(path)
    assert list(df.columns) == names  # every attribute, time first, SUMO's order
    assert len(df) == len(rows)
    for col in names:
        expected = [r.get(col) for r in rows]
        got = df[col].tolist()
        if col in STRING_COLUMNS:
            assert [None if pd.isna(v) else v for v in got] == expected, col
        else:
            want = np.array([math.nan if v is None else float(v) for v in expected])
            np.testing.assert_array_equal(np.asarray(got, float), want, err_msg=col)


def test_read_fcd_keeps_every_column_of_a_sumo_episode(fcd_xml):
    df = read_fcd(fcd_xml)
    _assert_matches_xml(df, fcd_xml)
    assert set(FCD_COLUMNS) <= set(df.columns)
    assert {"slope", "acceleration"} <= set(df.columns)  # SUMO's default + the one we ask for
    assert df.notna().all().all()  # acceleration above all: it was 100 % NaN before
    assert df["acceleration"].abs().max() > 0.5  # real values, not zeros
    assert {"HV", "AV", "mission_HV"} <= set(df["type"])
    assert df["time"].is_monotonic_increasing and df["time"].iloc[0] == 0.0
    for col in df.columns:
        assert (df[col].dtype == float) != (col in STRING_COLUMNS), (col, df[col].dtype)


@pytest.mark.parametrize("fmt", ["xml.gz", "csv", "parquet"])
def test_conversion_round_trips(fcd_xml, tmp_path, fmt):
    xml = shutil.copy(fcd_xml, tmp_path / "episode_00000.xml")
    expected = read_fcd(xml)
    size = xml.stat().st_size
    out = convert(xml, fmt)
    assert out == tmp_path / f"episode_00000.{fmt}"
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]  # XML gone, no temp file
    if fmt == "xml.gz":
        assert gzip.decompress(out.read_bytes()).startswith(b"<?xml") and out.stat().st_size < size / 4
    back = {"csv": pd.read_csv, "parquet": pd.read_parquet, "xml.gz": read_fcd}[fmt](out)
    pd.testing.assert_frame_equal(back, expected, check_dtype=fmt == "parquet")


def test_convert_rejects_an_unknown_format_and_keeps_the_xml(fcd_xml, tmp_path):
    xml = shutil.copy(fcd_xml, tmp_path / "episode_00000.xml")
    with pytest.raises(ValueError, match="'feather'"):
        convert(xml, "feather")
    assert convert(xml, "xml") == xml and xml.exists()


def test_a_truncated_gzip_names_the_file(fcd_xml, tmp_path):
    gz = convert(shutil.copy(fcd_xml, tmp_path / "episode_00000.xml"), "xml.gz")
    gz.write_bytes(gz.read_bytes()[:200])
    with pytest.raises(ValueError, match="episode_00000.xml.gz: not a readable FCD"):
        read_fcd(gz)


def test_any_attribute_set_is_read_by_name(fcd_xml, tmp_path):
    """Without ``slope`` (which used to shift ``acceleration`` out), with attributes
    SUMO adds on request, one of them textual, and with a vehicle lacking one."""
    text = fcd_xml.read_text()
    text = re.sub(r' slope="[^"]*"', "", text)
    text = text.replace(' acceleration="', ' odometer="12.5" leaderID="hv_3" acceleration="', 1)
    path = tmp_path / "custom.xml"
    path.write_text(text)
    df = read_fcd(path)
    _assert_matches_xml(df, path)
    assert "slope" not in df.columns
    assert df["acceleration"].notna().all()
    assert df["odometer"].dtype == float and df["odometer"].notna().sum() == 1
    assert df["leaderID"].dropna().tolist() == ["hv_3"]


def test_columns_always_present_and_errors(tmp_path):
    empty = tmp_path / "empty.xml"
    empty.write_text('<fcd-export><timestep time="0.00"/></fcd-export>')
    df = read_fcd(empty)
    assert list(df.columns) == ["time", *FCD_COLUMNS] and df.empty
    minimal = tmp_path / "minimal.xml"
    minimal.write_text('<fcd-export><timestep time="1.00"><vehicle id="7" x="1" y="2"/></timestep></fcd-export>')
    df = read_fcd(minimal)
    assert df["id"].tolist() == ["7"]  # ids stay strings even when numeric
    assert df["acceleration"].isna().all() and set(FCD_COLUMNS) <= set(df.columns)
    cut = tmp_path / "cut.xml"
    cut.write_text('<fcd-export><timestep time="0.00"><vehicle id="a"')
    with pytest.raises(ValueError, match="cut.xml"):
        read_fcd(cut)
