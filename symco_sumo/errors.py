"""Errors a user can act on: the CLI prints them as one line, without a traceback.

Below the error classes, how every config checks a value: one set of rules and
messages. A failed check raises :class:`ConfigError` naming the field, the rule and the
value, in one of two phrasings (each kept as the configs always wrote it):

- ``Owner.field: expected RULE, got VALUE`` (:func:`need`, :func:`field_checker`,
  :func:`check_number`): the episode config (:mod:`symco_sumo.config`), the DQN and the
  training configs;
- ``field must be RULE, actual value: VALUE`` (:func:`must`): the observation configs and
  the replay buffers.

Example:
    >>> need(2 > 3, "DQNConfig.lr", "> 0", -1.0)
    Traceback (most recent call last):
    ...
    symco_sumo.errors.ConfigError: DQNConfig.lr: expected > 0, got -1.0
    >>> must(False, "history", "an integer >= 1", 0)
    Traceback (most recent call last):
    ...
    symco_sumo.errors.ConfigError: history must be an integer >= 1, actual value: 0
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable
from typing import Any

import numpy as np


class SymcoError(Exception):
    """Base class: a message that names the file or field and what was expected."""


class ScenarioError(SymcoError):
    """A network, route or scenario file is missing, unreadable or has no merge."""


class ConfigError(SymcoError, ValueError):
    """A configuration value is out of range or of the wrong type."""


class SimulationError(SymcoError):
    """SUMO could not be started or stepped (e.g. a second libsumo simulation)."""


class CheckpointError(SymcoError, ValueError):
    """A checkpoint or run directory is missing, truncated, corrupt or made for another
    network / observation."""


# ---------------------------------------------------------------------- validation
def is_int(value: Any, *, numpy: bool = True) -> bool:
    """An integer, not a bool; a numpy integer too unless ``numpy`` is False."""
    kinds = (int, np.integer) if numpy else (int,)
    return isinstance(value, kinds) and not isinstance(value, bool)


def is_number(value: Any) -> bool:
    """A finite int or float (numpy scalars included), not a bool."""
    return (
        isinstance(value, (int, float, np.integer, np.floating))
        and not isinstance(value, bool)
        and math.isfinite(float(value))
    )


def is_real(value: Any) -> bool:
    """A finite :class:`numbers.Real` (a bool counts, as an int does)."""
    return isinstance(value, numbers.Real) and math.isfinite(value)


def need(ok: bool, where: str, rule: str, value: Any, *, show: Callable[[Any], str] = repr) -> None:
    """``where: expected RULE, got VALUE`` unless ``ok``; ``show`` writes the value."""
    if not ok:
        raise ConfigError(f"{where}: expected {rule}, got {show(value)}")


def field_checker(obj: Any, owner: str) -> Callable[[bool, str, str], None]:
    """``need(ok, name, rule)`` for the fields of ``obj``: ``Owner.name: expected RULE,
    got repr(obj.name)`` unless ``ok``."""

    def need_field(ok: bool, name: str, rule: str) -> None:
        if not ok:
            need(False, f"{owner}.{name}", rule, getattr(obj, name))

    return need_field


def check_number(
    where: str,
    value: Any,
    *,
    positive: bool = False,
    nonneg: bool = False,
    integer: bool = False,
    share: bool = False,
) -> None:
    """A finite int or float (not a bool); optionally whole, > 0, >= 0 or a share in [0, 1]."""
    need(not isinstance(value, bool) and isinstance(value, (int, float)), where, "a number", value)
    need(math.isfinite(value), where, "a finite number", value, show=str)
    need(not integer or int(value) == value, where, "an integer", value, show=str)
    need(not positive or value > 0, where, "> 0", value, show=str)
    need(not nonneg or value >= 0, where, ">= 0", value, show=str)
    need(not share or 0 <= value <= 1, where, "a share in [0, 1]", value, show=str)


def must(ok: bool, name: str, rule: str, value: Any, *, show: Callable[[Any], str] = repr) -> None:
    """``name must be RULE, actual value: VALUE`` unless ``ok``; ``show`` writes the value."""
    if not ok:
        raise ConfigError(f"{name} must be {rule}, actual value: {show(value)}")


# The commit before features that did not pay were removed (docs/journal/README.md,
# "Removed features"): a config that uses one is refused with this name.
REMOVED_IN = "bf3fda1"


def drop_removed(values: dict[str, Any], removed: dict[str, Any], owner: str) -> dict[str, Any]:
    """``values`` without the removed fields it holds at their old defaults (configs saved
    before the removal, the shipped models' among them, read as they were trained); a
    removed field set to anything else is a ConfigError naming it and the last commit that
    had it."""
    out = dict(values)
    for name, default in removed.items():
        if name in out:
            value = out.pop(name)
            if value != default and not (isinstance(default, tuple) and list(default) == value):
                raise ConfigError(
                    f"{owner}.{name}: removed after commit {REMOVED_IN} "
                    f'(docs/journal/README.md, "Removed features"); this config sets it to '
                    f"{value!r}: train it with that commit"
                )
    return out
