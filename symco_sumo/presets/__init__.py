"""Training presets: package data, one TOML file each, loaded by ``symco train --preset``.

A preset is a set of changes to the base :class:`~symco_sumo.training.config.TrainConfig`
(the form of :meth:`TrainConfig.with_changes`): top-level keys are TrainConfig fields, the
tables ``[dqn]``, ``[env]`` and ``[observation]`` change the nested configs. Two keys are
the presets' own: ``description`` (one line for ``--help``) and, in ``[observation]`` and
``[dqn]``, ``size = "paper"`` to start from the paper's sizes (``VelocityMapConfig.paper``,
``DQNConfig.paper``) instead of the cpu ones. A file of your own (``symco train --config
FILE.toml``) may also say ``extends = "default"`` to start from a shipped preset.

``default`` is the best-known recipe, what ``symco train`` trains with no options;
``paper`` the paper's sizes and budget with its stated deviations.

Example:
    >>> from symco_sumo.presets import PRESETS, preset_changes
    >>> PRESETS
    ('default', 'paper')
    >>> preset_changes("default")["schedule"]
    'simultaneous'
"""

from __future__ import annotations

import tomllib
from importlib import resources
from pathlib import Path
from typing import Any

from symco_sumo.errors import ConfigError

DEFAULT_PRESET = "default"
_OWN_KEYS = ("description", "extends")


def _names() -> tuple[str, ...]:
    files = resources.files(__name__).iterdir()
    names = sorted(Path(f.name).stem for f in files if f.name.endswith(".toml"))
    return (DEFAULT_PRESET, *(n for n in names if n != DEFAULT_PRESET))


PRESETS: tuple[str, ...] = _names()


def _read(text: str, where: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{where}: not a valid TOML preset ({exc})") from None


def preset_text(name: str) -> str:
    """The TOML source of the shipped preset ``name``."""
    if name not in PRESETS:
        raise ConfigError(f"preset: expected one of {PRESETS}, got {name!r}")
    return (resources.files(__name__) / f"{name}.toml").read_text(encoding="utf-8")


def description(name: str) -> str:
    """The one-line description of the shipped preset ``name``."""
    return str(_read(preset_text(name), f"preset {name}").get("description", ""))


def preset_changes(name: str) -> dict[str, Any]:
    """The changes the shipped preset ``name`` makes to the base TrainConfig."""
    return resolve_changes(_read(preset_text(name), f"preset {name}"), f"preset {name}")


def resolve_changes(data: dict[str, Any], where: str) -> dict[str, Any]:
    """A preset's data without its own keys, an ``extends`` folded in (the named shipped
    preset's changes first, this file's on top, table by table)."""
    if not isinstance(data, dict):
        raise ConfigError(f"{where}: expected a table of TrainConfig fields")
    data = dict(data)
    data.pop("description", None)
    parent = data.pop("extends", None)
    if parent is None:
        return data
    if not isinstance(parent, str) or parent not in PRESETS:
        raise ConfigError(f"{where}: extends: expected one of {PRESETS}, got {parent!r}")
    merged = preset_changes(parent)
    for key, value in data.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = {**merged[key], **value}
        else:
            merged[key] = value
    return merged
