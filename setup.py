"""Build hook: the wheel carries the top-level ``networks/`` and ``routes/`` folders.

Everything else is in ``pyproject.toml``. The folders stay at the top of the repository
(where ``scripts/build_networks.py`` writes and people look); at build time they are
added to ``build_py``'s package data as ``symco_sumo/data/networks`` and
``symco_sumo/data/routes``, so ``get_outputs()``, the wheel's RECORD and editable
installs see them like any other package data. ``symco_sumo.resources.data_dirs`` finds
the installed copy, or the checkout's folders when there is none. ``MANIFEST.in`` puts
the folders into the sdist, so a wheel built from the sdist has them too.
"""

from __future__ import annotations

import os
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

DATA_FOLDERS = ("networks", "routes")  # top-level folders -> symco_sumo/data/<folder>
_SKIP_DIRS = {"__pycache__"}


def _data_files(root: str = os.curdir) -> list[str]:
    """Every file under the data folders, relative to ``root``, sorted."""
    files = []
    for folder in DATA_FOLDERS:
        base = Path(root, folder)
        if not base.is_dir():
            raise FileNotFoundError(f"{base.resolve()}: data folder missing; the wheel would not run")
        for dirpath, dirnames, filenames in os.walk(base):
            dirnames[:] = sorted(d for d in dirnames if d not in _SKIP_DIRS and not d.startswith("."))
            files += [os.path.relpath(os.path.join(dirpath, f), root) for f in filenames
                      if not f.startswith(".") and not f.endswith((".pyc", ".pyo"))]
    return sorted(files)


class build_py_with_data(build_py):
    """``build_py`` whose package data also holds the top-level data folders."""

    def _extra(self) -> tuple[str, str, str, list[str]]:
        # (package, src_dir, build_dir, filenames), as build_py's own data_files entries
        build_dir = os.path.join(self.build_lib, "symco_sumo", "data")
        return ("symco_sumo.data", os.curdir, build_dir, _data_files())

    def _get_data_files(self):
        return [*super()._get_data_files(), self._extra()]

    def get_data_files_without_manifest(self):
        return [*super().get_data_files_without_manifest(), self._extra()]


setup(cmdclass={"build_py": build_py_with_data})
