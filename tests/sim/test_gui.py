"""``gui=True`` without a display fails at once with a message saying why.

Before, sumo-gui died on "unable to open display" and TraCI gave up only after its
connection retries (60 s here), with "SUMO could not load ... Could not connect".
"""

from __future__ import annotations

import time

import pytest

from symco_sumo.errors import SimulationError
from symco_sumo.sim import backend


@pytest.fixture
def no_display(monkeypatch):
    monkeypatch.setattr("sys.platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)


def test_gui_without_display_fails_fast(no_display, monkeypatch):
    import symco_sumo

    started = []
    monkeypatch.setattr("traci.start", lambda *a, **k: started.append(a))  # must not be reached
    env = symco_sumo.parallel_env(observation="kinematics", backend="traci", gui=True)
    t0 = time.perf_counter()
    try:
        with pytest.raises(SimulationError) as err:
            env.reset(seed=0)
    finally:
        env.close()
    assert time.perf_counter() - t0 < 1.0  # well under 5 s: nothing was started
    assert str(err.value) == (
        "sumo-gui needs a display: DISPLAY is not set "
        "(run headless without --gui, or under xvfb-run)"
    )
    assert started == []


@pytest.mark.parametrize("var", ["DISPLAY", "WAYLAND_DISPLAY"])
def test_either_display_variable_is_enough(no_display, monkeypatch, var):
    monkeypatch.setenv(var, ":99")
    backend._require_display()  # no error


def test_empty_display_counts_as_unset(no_display, monkeypatch):
    monkeypatch.setenv("DISPLAY", "")
    with pytest.raises(SimulationError, match="DISPLAY is not set"):
        backend._require_display()


@pytest.mark.parametrize("platform", ["darwin", "win32"])
def test_other_platforms_need_no_display_variable(no_display, monkeypatch, platform):
    monkeypatch.setattr("sys.platform", platform)
    backend._require_display()


@pytest.mark.parametrize("platform", ["linux", "freebsd14"])
def test_linux_and_bsd_need_one(no_display, monkeypatch, platform):
    monkeypatch.setattr("sys.platform", platform)
    with pytest.raises(SimulationError, match="xvfb-run"):
        backend._require_display()
