"""Errors a user can act on: the CLI prints them as one line, without a traceback."""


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
