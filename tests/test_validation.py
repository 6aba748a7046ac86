"""The configs' checks go through the one set of helpers in symco_sumo.errors, and their
messages read as they always did: ``Owner.field: expected RULE, got VALUE`` or ``field
must be RULE, actual value: VALUE``."""

from __future__ import annotations

import re

import numpy as np
import pytest

from symco_sumo.agents.config import DQNConfig
from symco_sumo.config import RewardConfig, TrafficConfig
from symco_sumo.errors import (
    ConfigError,
    check_number,
    field_checker,
    is_int,
    is_number,
    must,
    need,
)
from symco_sumo.observe.config import VelocityMapConfig


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: TrafficConfig(spacing_m=-1), "TrafficConfig.spacing_m: expected > 0, got -1"),
        (
            lambda: TrafficConfig(mission_slot=1.5),
            "TrafficConfig.mission_slot: expected an integer, got 1.5",
        ),
        (lambda: RewardConfig(eta="x"), "RewardConfig.eta: expected a number, got 'x'"),
        (
            lambda: RewardConfig(psi=float("nan")),
            "RewardConfig.psi: expected a finite number, got nan",
        ),
        (lambda: DQNConfig(lr=0), "DQNConfig.lr: expected > 0, got 0"),
        (lambda: DQNConfig(batch_size=True), "DQNConfig.batch_size: expected an int > 0, got True"),
        (lambda: VelocityMapConfig(history=0), "history must be an integer >= 1, actual value: 0"),
        (
            lambda: VelocityMapConfig(length_m=0.0),
            "length_m must be a finite number > 0, actual value: 0.0",
        ),
    ],
)
def test_config_messages(make, message):
    with pytest.raises(ConfigError, match=f"^{re.escape(message)}$"):
        make()


def test_the_helpers():
    need(True, "X.a", "> 0", -1)
    with pytest.raises(ConfigError, match=r"^X\.a: expected > 0, got 'v'$"):
        need(False, "X.a", "> 0", "v")
    with pytest.raises(ConfigError, match=r"^X\.a: expected > 0, got v$"):
        need(False, "X.a", "> 0", "v", show=str)
    with pytest.raises(ConfigError, match=r"^a must be > 0, actual value: -1$"):
        must(False, "a", "> 0", -1)

    class Obj:
        lr = -2.0

    check = field_checker(Obj(), "Cfg")
    check(True, "missing_field", "anything")  # the value is read only on failure
    with pytest.raises(ConfigError, match=r"^Cfg\.lr: expected > 0, got -2\.0$"):
        check(False, "lr", "> 0")
    check_number("C.n", 3, positive=True, integer=True)
    with pytest.raises(ConfigError, match=r"^C\.n: expected >= 0, got -3$"):
        check_number("C.n", -3, nonneg=True)
    assert is_int(np.int64(2)) and not is_int(np.int64(2), numpy=False) and not is_int(True)
    assert is_number(np.float32(1.5)) and not is_number(float("inf")) and not is_number(False)
