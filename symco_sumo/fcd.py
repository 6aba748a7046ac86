"""SUMO's own FCD trajectory output, read back with pandas.

SUMO writes ``--fcd-output`` itself (C++), one file per episode (``episode_00000.xml`` …)
in the FCD directory, in the format ``EnvConfig.fcd_format`` names: XML, gzipped XML
(SUMO's XML, compressed by :func:`gzip_file` once the episode has ended), or SUMO's
tabular output, CSV or Parquet (SUMO 1.24+ ``--output.format``, the columns named as the
XML attributes: ``--output.column-header plain``). No pyarrow is
needed to write Parquet; reading it back is pandas' and needs it. The vType id in the
``type`` column is the role (``HV``, ``AV``, ``mission_HV``, ``mission_AV``).

Columns and units (SUMO's FCD output docs): ``time`` [s], ``id``, ``x``, ``y`` [m,
network coordinates of the front bumper's middle], ``angle`` [deg, 0 = north,
clockwise], ``type`` (the role), ``speed`` [m/s], ``pos`` [m along the lane], ``lane``,
``slope`` [deg], ``acceleration`` [m/s^2]; the tabular formats also have ``edge``
(empty: it is for mesoscopic runs). XML and CSV carry SUMO's 2 decimals, Parquet the
values unrounded (float64 x, y; float32 the others).

The XML reader streams the file (``xml.etree.ElementTree.iterparse``, each element cleared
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

from symco_sumo.config import FCD_FORMATS as FORMATS  # noqa: F401 (the formats SUMO writes)
from symco_sumo.files import atomic_write

#: Columns every frame from :func:`read_fcd` has (after ``time``): SUMO's default vehicle
#: attributes plus ``acceleration``, which this tool always asks for. One that the file
#: lacks is added as all missing; every other attribute in the file is kept as well.
FCD_COLUMNS = ("id", "x", "y", "angle", "type", "speed", "pos", "lane", "acceleration")
#: Textual vehicle attributes of SUMO's ``fcd_file.xsd``, kept as strings; every other
#: column is converted to float when all its values parse as numbers.
STRING_COLUMNS = ("id", "type", "lane", "edge", "leaderID")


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
    order SUMO wrote them (at least :data:`FCD_COLUMNS`), from any file this tool writes:
    ``.xml``, ``.xml.gz``, ``.csv`` or ``.parquet``.

    :data:`STRING_COLUMNS` stay strings; any other column is converted to float when all
    its values are numbers (a textual attribute such as ``leaderID`` stays a string).
    Persons and containers (``<person>``/``<container>``) are not read.

    Raises:
        ValueError: ``path`` is not a readable FCD file of its format, naming it (a
            Parquet file without pyarrow says how to install it).
    """
    path = Path(path)
    name = path.name
    if name.endswith(".csv"):
        try:
            df = pd.read_csv(
                path, dtype={c: str for c in STRING_COLUMNS}, keep_default_na=False, na_values=[""]
            )
        except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
            raise ValueError(f"{path}: not a readable FCD CSV file ({exc})") from None
        # this tool's CSV has every FCD_COLUMNS column, each row whole
        missing = sorted({"time", *FCD_COLUMNS} - set(df.columns))
        if missing or df[["time", "id", "x", "y", "speed"]].isna().any().any():
            raise ValueError(
                f"{path}: not a readable FCD CSV file (cut short, or without the columns "
                f"{missing or 'time, id, x, y, speed'} filled)"
            )
    elif name.endswith(".parquet"):
        try:
            df = pd.read_parquet(path)
        except ImportError:
            raise ValueError(
                f"{path}: reading Parquet needs pyarrow (pip install 'symco-sumo[parquet]')"
            ) from None
        except Exception as exc:  # pyarrow's own errors: a cut or foreign file
            raise ValueError(
                f"{path}: not a readable FCD Parquet file ({type(exc).__name__})"
            ) from None
    else:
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
            df[col] = df[col].astype(object).where(df[col].notna(), None)
            continue
        try:
            df[col] = pd.to_numeric(df[col], errors="raise").astype(float)
        except (ValueError, TypeError):
            pass  # a textual attribute: keep it as SUMO wrote it
    return df


def gzip_file(src, dst) -> Path:
    """``src`` gzipped into ``dst`` (atomically; no timestamp in the header, so one episode
    gives the same bytes every time), then ``src`` removed. Returns ``dst``."""
    src, dst = Path(src), Path(dst)

    def compress(f):
        with open(src, "rb") as s, gzip.GzipFile(filename="", fileobj=f, mode="wb", mtime=0) as gz:
            shutil.copyfileobj(s, gz)

    atomic_write(dst, compress, binary=True)
    os.unlink(src)
    return dst
