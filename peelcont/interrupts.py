"""SIGINT, SIGTERM and SIGHUP as one request to stop, honoured between two steps.

A batch scheduler ends a job with SIGTERM (or SIGHUP when its terminal goes), a user
with Ctrl-C: all three mean "stop and keep what was computed". Inside
:func:`deferred` the first of them is only recorded (:func:`requested`), and the
stepping loop stops after the step under way, so the checkpoint it writes is that of
an accepted point and a resumed run continues exactly where this one stopped. Outside
the stepping loop (compiling the kernels, solving the initial state) or at a second
signal, :class:`Interrupted` (a ``KeyboardInterrupt``) is raised at once.
"""

from __future__ import annotations

import contextlib
import signal
import threading

SIGNALS = tuple(s for s in (getattr(signal, n, None) for n in ("SIGINT", "SIGTERM", "SIGHUP"))
                if s is not None)


class Interrupted(KeyboardInterrupt):
    """A stop signal arrived; ``signal_name`` says which."""

    def __init__(self, signal_name: str = "SIGINT"):
        super().__init__(signal_name)
        self.signal_name = signal_name


_state = {"installed": False, "defer": 0, "requested": None}


def _handler(signum, frame):
    name = signal.Signals(signum).name
    if _state["defer"] and _state["requested"] is None:
        _state["requested"] = name
        return
    raise Interrupted(name)


def requested() -> str | None:
    """The name of the stop signal received inside :func:`deferring` (None if none)."""
    return _state["requested"]


@contextlib.contextmanager
def handled():
    """Install the handler for SIGINT, SIGTERM and SIGHUP (main thread only; elsewhere,
    and in a library call without it, Ctrl-C stays Python's KeyboardInterrupt)."""
    if threading.current_thread() is not threading.main_thread() or _state["installed"]:
        yield
        return
    previous = {s: signal.getsignal(s) for s in SIGNALS}
    _state.update(installed=True, requested=None, defer=0)
    try:
        for s in SIGNALS:
            signal.signal(s, _handler)
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
        _state.update(installed=False, defer=0)


@contextlib.contextmanager
def deferring():
    """Within: the first stop signal is recorded, not raised (see the module)."""
    _state["defer"] += 1
    try:
        yield
    finally:
        _state["defer"] -= 1


__all__ = ["Interrupted", "deferring", "handled", "requested"]
