"""A regular (non-editable) install runs: the wheel carries networks/ and routes/.

The wheel is built offline (``--no-build-isolation --no-index``) from an sdist of a
copy of the sources (so the checkout gets no ``build/`` folder, and ``MANIFEST.in`` is
tested too), installed with ``--target`` into a temporary folder, and imported from
there by a subprocess whose working directory lies outside the checkout.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tarfile
import textwrap
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# what a wheel is built from (the sdist's content, see MANIFEST.in)
SOURCES = (
    "pyproject.toml",
    "setup.py",
    "MANIFEST.in",
    "README.md",
    "symco_sumo",
    "networks",
    "routes",
)

EPISODE = textwrap.dedent(
    """
    import json, sys
    import symco_sumo
    from symco_sumo.sim.traffic import VTYPES_PATH

    env = symco_sumo.parallel_env(observation="kinematics")
    env.reset(seed=0)
    steps = 0
    while env.agents:
        env.step({a: 1 for a in env.agents})
        steps += 1
    env.close()
    from symco_sumo.training.config import TrainConfig

    recipe = TrainConfig.preset("default")  # the presets are package data
    print(json.dumps({"package": symco_sumo.__file__, "net": str(env.source.net_path),
                      "vtypes": str(VTYPES_PATH), "steps": steps, "schedule": recipe.schedule,
                      "metrics": sorted(env.last_metrics)}))
    """
)


def _pip(*args: str, cwd: Path) -> None:
    r = subprocess.run(
        [sys.executable, "-m", "pip", *args], cwd=cwd, capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, (
        f"pip {' '.join(args)} failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    )


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """checkout -> sdist -> wheel, as pip does with a published sdist."""
    # no build isolation (offline): this environment's setuptools builds; SPDX `license` needs 77
    pytest.importorskip("setuptools", minversion="77")
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    for name in SOURCES:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=ignore)
        else:
            shutil.copy2(ROOT / name, src / name)
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            f"from setuptools import build_meta as b; print(b.build_sdist({str(tmp / 'sdist')!r}))",
        ],
        cwd=src,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    with tarfile.open(tmp / "sdist" / r.stdout.split()[-1]) as tar:
        tar.extractall(tmp / "unpacked", filter="data")
    (unpacked,) = (tmp / "unpacked").iterdir()
    _pip(
        "wheel",
        "--no-deps",
        "--no-build-isolation",
        "--no-index",
        "-q",
        "-w",
        str(tmp / "dist"),
        str(unpacked),
        cwd=tmp,
    )
    (whl,) = (tmp / "dist").glob("symco_sumo-*.whl")
    return whl


def test_wheel_holds_the_data_folders(wheel):
    zf = zipfile.ZipFile(wheel)
    names = set(zf.namelist())
    for folder in ("networks", "routes"):
        shipped = {
            p.relative_to(ROOT).as_posix() for p in (ROOT / folder).rglob("*") if p.is_file()
        }
        assert shipped, folder
        assert {f"symco_sumo/data/{p}" for p in shipped} <= names
    presets = {
        f"symco_sumo/presets/{p.name}" for p in (ROOT / "symco_sumo" / "presets").glob("*.toml")
    }
    assert "symco_sumo/presets/default.toml" in presets and presets <= names
    (meta,) = (n for n in names if n.endswith(".dist-info/METADATA"))
    meta = zf.read(meta).decode()
    assert "Requires-Python: >=3.11" in meta
    assert "License-Expression: MIT" in meta


def test_installed_wheel_runs_an_episode_outside_the_checkout(wheel, tmp_path):
    site = tmp_path / "site"
    _pip(
        "install", "--no-deps", "--no-index", "-q", "--target", str(site), str(wheel), cwd=tmp_path
    )
    run_dir = tmp_path / "elsewhere"
    run_dir.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}
    r = subprocess.run(
        [sys.executable, "-c", EPISODE],
        cwd=run_dir,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    site = site.resolve()
    # imported from the install, and its data too: nothing from the checkout
    for key in ("package", "net", "vtypes"):
        assert Path(out[key]).resolve().is_relative_to(site), (key, out[key])
    assert Path(out["net"]).name == "merge_paper.net.xml"
    assert out["schedule"] == "simultaneous"
    assert 1 <= out["steps"] <= 18  # 18 s episode at 1 Hz
    assert "crashed" in out["metrics"] and "merged" in out["metrics"]


def test_checkout_falls_back_to_top_level_folders():
    from symco_sumo.resources import PACKAGE_DATA_DIR, data_dirs

    if PACKAGE_DATA_DIR.is_dir():
        pytest.skip("this symco_sumo is an installed wheel")
    dirs = data_dirs()
    assert dirs.networks == ROOT / "networks"
    assert dirs.routes == ROOT / "routes"
