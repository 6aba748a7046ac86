"""FCD output: every attribute SUMO wrote survives read_fcd, in each format SUMO writes."""

from __future__ import annotations

import gzip
import math
import re
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from symco_sumo.fcd import FCD_COLUMNS, STRING_COLUMNS, read_fcd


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


@pytest.fixture(scope="module")
def episode_files(tmp_path_factory):
    """The same episode (seed 0, 4 AVs at 25 m/s), its FCD written by SUMO in each format."""
    import symco_sumo

    files = {}
    for fmt in ("xml", "xml.gz", "csv", "parquet"):
        out = tmp_path_factory.mktemp(fmt.replace(".", "_"))
        env = symco_sumo.parallel_env(observation="kinematics", fcd_dir=str(out), fcd_format=fmt)
        try:
            env.reset(seed=0)
            while env.agents:
                env.step({a: 1 for a in env.agents})
        finally:
            env.close()
        (files[fmt],) = env.fcd_paths
        assert sorted(p.name for p in out.iterdir()) == [files[fmt].name]  # no .part, no temp file
    return files


@pytest.mark.parametrize("fmt", ["xml.gz", "csv", "parquet"])
def test_every_format_reads_back_as_the_xml(episode_files, fmt):
    """SUMO writes CSV and Parquet itself with the XML's attribute names (plus its empty
    ``edge``); gzipped XML is SUMO's XML compressed. read_fcd reads each back as the XML."""
    path = episode_files[fmt]
    assert path.name == f"episode_00000.{fmt}"
    xml = read_fcd(episode_files["xml"])
    back = read_fcd(path)
    if fmt == "xml.gz":
        assert gzip.decompress(path.read_bytes()).startswith(b"<?xml")
        assert path.stat().st_size < episode_files["xml"].stat().st_size / 4
    else:
        assert back["edge"].isna().all()  # mesoscopic runs only
        back = back.drop(columns="edge")
    assert list(back.columns) == list(xml.columns)
    # XML and CSV have SUMO's 2 decimals; Parquet keeps more (float64 x, y; float32 others)
    tol = {"atol": 0.0051, "rtol": 1e-6} if fmt == "parquet" else {"atol": 0, "rtol": 0}
    pd.testing.assert_frame_equal(back, xml, check_dtype=False, **tol)
    assert {"HV", "AV", "mission_HV"} <= set(back["type"])


def test_a_truncated_csv_or_parquet_names_the_file(episode_files, tmp_path):
    for fmt in ("csv", "parquet"):
        cut = tmp_path / f"episode_00000.{fmt}"
        for n in (60, 200):  # inside the header, inside a row
            cut.write_bytes(episode_files[fmt].read_bytes()[:n])
            with pytest.raises(ValueError, match=f"episode_00000.{fmt}: not a readable FCD"):
                read_fcd(cut)


def test_a_truncated_gzip_names_the_file(episode_files, tmp_path):
    gz = shutil.copy(episode_files["xml.gz"], tmp_path / "episode_00000.xml.gz")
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
    minimal.write_text(
        '<fcd-export><timestep time="1.00"><vehicle id="7" x="1" y="2"/></timestep></fcd-export>'
    )
    df = read_fcd(minimal)
    assert df["id"].tolist() == ["7"]  # ids stay strings even when numeric
    assert df["acceleration"].isna().all() and set(FCD_COLUMNS) <= set(df.columns)
    cut = tmp_path / "cut.xml"
    cut.write_text('<fcd-export><timestep time="0.00"><vehicle id="a"')
    with pytest.raises(ValueError, match="cut.xml"):
        read_fcd(cut)
