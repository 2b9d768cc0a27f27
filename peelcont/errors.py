"""Error types shown to users as one line (the CLI exits with status 2)."""


class PeelcontError(Exception):
    """Base of every error that is the user's input, not a bug."""


class SceneError(PeelcontError, ValueError):
    """A scene is unreadable or invalid; the message names the key path and what is allowed."""
