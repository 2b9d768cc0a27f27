"""Errors of a sweep that are the user's input, shown as one line (exit status 2)."""

from peelcont.errors import PeelcontError


class SweepError(PeelcontError):
    """A sweep cannot be set up: a bad parameter, sweep file, folder or executor."""


class SweepBusyError(SweepError):
    """Another sweep holds the folder's lock."""


class SweepMismatchError(SweepError):
    """The folder was swept from another base scene or another code version."""
