"""SUMO's own FCD trajectory output, read back and converted with pandas.

SUMO writes ``--fcd-output`` itself (C++), one XML file per episode
(``episode_00000.xml`` …) in the FCD directory; the vType id in the ``type`` column is
the role (``HV``, ``AV``, ``mission_HV``, ``mission_AV``). CSV and Parquet are made from
that XML after the run.

The reader streams the file (``xml.etree.ElementTree.iterparse``, each element cleared
once read) and keeps **every attribute SUMO wrote**, whatever the set: the defaults, the
``--fcd-output.acceleration`` / ``--fcd-output.distance`` / ``--fcd-output.signals``
additions, or a subset chosen with ``--fcd-output.attributes``. Attributes are matched by
name, never by position (sumolib's ``parse_fast_nested`` matches a fixed attribute list
by order, so one missing attribute, e.g. ``slope``, shifts the ones after it: that made
``acceleration`` all NaN here before).

Example:
    >>> import pathlib, tempfile
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "fcd.xml"
    >>> _ = p.write_text('<fcd-export><timestep time="0.10">'
    ...                  '<vehicle id="av_0" x="1.5" y="0.00" angle="90.00" type="AV" speed="25.00"'
    ...                  ' pos="1.50" lane="main_in_0" acceleration="0.20"/>'
    ...                  '</timestep></fcd-export>')
    >>> read_fcd(p)[["time", "id", "lane", "acceleration"]]
       time    id       lane  acceleration
    0   0.1  av_0  main_in_0           0.2
"""

from __future__ import annotations

import gzip
import os
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd

from symco_sumo.files import atomic_write, write_csv

#: Columns every frame from :func:`read_fcd` has (after ``time``): SUMO's default vehicle
#: attributes plus ``acceleration``, which this tool always asks for. One that the file
#: lacks is added as all missing; every other attribute in the file is kept as well.
FCD_COLUMNS = ("id", "x", "y", "angle", "type", "speed", "pos", "lane", "acceleration")
#: Textual vehicle attributes of SUMO's ``fcd_file.xsd``, kept as strings; every other
#: column is converted to float when all its values parse as numbers.
STRING_COLUMNS = ("id", "type", "lane", "edge", "leaderID")
FORMATS = ("xml", "xml.gz", "csv", "parquet")


def _vehicle_rows(path: Path) -> list[dict[str, str | None]]:
    """One ``{"time": ..., attribute: value, ...}`` per ``<vehicle>`` of a ``<timestep>``
    (a ``.gz`` file is decompressed as it is read)."""
    opener = gzip.open if path.name.endswith(".gz") else open
    with opener(path, "rb") as f:
        return _parse_rows(f)


def _parse_rows(f) -> list[dict[str, str | None]]:
    rows: list[dict[str, str | None]] = []  # time None: a vehicle outside any <timestep>
    root = time = None
    for event, elem in ET.iterparse(f, events=("start", "end")):
        if root is None:
            root = elem  # <fcd-export>
        if event == "start":
            if elem.tag == "timestep":
                time = elem.get("time")
        elif elem.tag == "vehicle":
            rows.append({"time": time, **elem.attrib})
        elif elem.tag == "timestep":
            root.clear()  # drop the finished timestep: memory stays one timestep deep
    return rows


def read_fcd(path) -> pd.DataFrame:
    """One row per vehicle and time step: ``time``, then every vehicle attribute in the
    order SUMO wrote them (at least :data:`FCD_COLUMNS`).

    :data:`STRING_COLUMNS` stay strings; any other column is converted to float when all
    its values are numbers (a textual attribute such as ``leaderID`` stays a string).
    Persons and containers (``<person>``/``<container>``) are not read.

    Raises:
        ValueError: ``path`` is not well-formed XML, naming the file and position.
    """
    path = Path(path)
    try:
        rows = _vehicle_rows(path)
    except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
        raise ValueError(f"{path}: not a readable FCD XML file ({exc})") from None
    df = pd.DataFrame.from_records(rows) if rows else pd.DataFrame(columns=["time"])
    for col in FCD_COLUMNS:
        if col not in df.columns:
            df[col] = None
    for col in df.columns:
        if col in STRING_COLUMNS:
            continue
        try:
            df[col] = pd.to_numeric(df[col], errors="raise").astype(float)
        except (ValueError, TypeError):
            pass  # a textual attribute: keep it as SUMO wrote it
    return df


def convert(path, fmt: str) -> Path:
    """Convert one FCD XML file to ``xml.gz`` (the same XML, gzip-compressed: ~1/10 of
    the size, read back by :func:`read_fcd`), ``csv`` or ``parquet`` beside it
    (atomically) and remove the XML. ``xml`` leaves it as SUMO wrote it."""
    path = Path(path)
    if fmt not in FORMATS:
        raise ValueError(f"fcd format: expected one of {', '.join(FORMATS)}, got {fmt!r}")
    if fmt == "xml":
        return path
    if fmt == "xml.gz":
        out = path.with_name(path.name + ".gz")

        def compress(f):
            with open(path, "rb") as src, gzip.GzipFile(filename="", fileobj=f, mode="wb", mtime=0) as gz:
                shutil.copyfileobj(src, gz)

        atomic_write(out, compress, binary=True)
        os.unlink(path)
        return out
    df = read_fcd(path)
    out = path.with_suffix(f".{fmt}")
    if fmt == "csv":
        write_csv(out, df)
    else:
        atomic_write(out, lambda f: df.to_parquet(f, index=False), binary=True)
    os.unlink(path)
    return out
