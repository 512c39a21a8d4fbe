"""Typed errors whose messages a user can act on.

The CLI prints ``str(error)`` as one line and exits non-zero; no traceback.
"""


class TwinError(Exception):
    """Base class: an error with a message that names what is wrong and what to do."""


class SceneError(TwinError):
    """A scene file or scene value is malformed."""


class ConfigError(TwinError):
    """A configuration file or command-line option is malformed."""


class LLMError(TwinError):
    """A language-model backend failed (connection, protocol, or unusable reply)."""


class PlanningError(TwinError):
    """Motion planning could not produce a verified plan."""


class ExecutionError(TwinError):
    """An executor (simulated or real) stopped on a fault."""


class CameraError(TwinError):
    """The camera could not deliver images (not attached, busy, frames dropped)."""


class CalibrationError(TwinError):
    """A calibration could not be solved from its views (too few, too alike, a poor fit)."""
