"""Where the shipped data lies: the scenario networks and the route/vType files.

In the repository they are the top-level folders ``networks/`` and ``routes/``. A wheel
carries the same folders inside the package, as ``symco_sumo/data/networks`` and
``symco_sumo/data/routes`` (copied there at build time by ``setup.py``), because a
regular install has no checkout to point at. :func:`data_dirs` picks the installed copy
when it is there, else the checkout's folders (a checkout or an editable install).

Example:
    >>> from symco_sumo.resources import data_dirs
    >>> dirs = data_dirs()
    >>> (dirs.networks / "merge_paper" / "merge_paper.net.xml").is_file()
    True
    >>> (dirs.routes / "vtypes.add.xml").is_file()
    True
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import NamedTuple

_PACKAGE = Path(__file__).resolve().parent
#: Inside an installed wheel (see ``setup.py``).
PACKAGE_DATA_DIR = _PACKAGE / "data"
#: The repository checkout this module was imported from, if it is one.
CHECKOUT_DIR = _PACKAGE.parent


class DataDirs(NamedTuple):
    networks: Path  # one folder per shipped scenario: <name>/<name>.net.xml [+ scenario.toml]
    routes: Path  # vtypes.add.xml and background demand


@functools.cache
def data_dirs() -> DataDirs:
    """The networks and routes folders: the installed package data when present, else
    the checkout's top-level ``networks/`` and ``routes/``."""
    if (PACKAGE_DATA_DIR / "networks").is_dir() and (PACKAGE_DATA_DIR / "routes").is_dir():
        return DataDirs(PACKAGE_DATA_DIR / "networks", PACKAGE_DATA_DIR / "routes")
    return DataDirs(CHECKOUT_DIR / "networks", CHECKOUT_DIR / "routes")
