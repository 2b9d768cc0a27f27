"""How long numba spends compiling, and a notice when it does.

The kernels are compiled on a cold numba cache (the first run after an install or a
change of the code) and loaded from the cache afterwards. A compilation takes tens of
seconds during which nothing else is printed, so :func:`watch` calls ``notice`` once when
one has lasted ``after`` seconds, and adds up the time of the outermost compilations
(numba's ``numba:compile`` events; loading from the cache is not one). The run reports
that as ``compile_time``, apart from the continuation's ``wall_time``.
"""

from __future__ import annotations

import contextlib
import threading
import time


class CompileClock:
    """Seconds of numba compilation seen so far (:attr:`seconds`)."""

    def __init__(self, notice=None, after: float = 1.0):
        self.seconds = 0.0
        self._depth = 0
        self._t0 = 0.0
        self._notice = notice
        self._after = after
        self._timer = None
        self._lock = threading.Lock()

    def _start(self):
        with self._lock:
            self._depth += 1
            if self._depth == 1:
                self._t0 = time.perf_counter()
                if self._notice is not None and self._timer is None:
                    self._timer = threading.Timer(self._after, self._fire)
                    self._timer.daemon = True
                    self._timer.start()

    def _end(self):
        with self._lock:
            self._depth -= 1
            if self._depth == 0:
                self.seconds += time.perf_counter() - self._t0

    def _fire(self):
        with self._lock:
            busy, notice = self._depth > 0, self._notice
            self._notice = None  # once per run
        if busy and notice is not None:
            notice()
        elif notice is not None:
            with self._lock:
                self._notice, self._timer = notice, None  # not yet: wait for the next one

    def close(self):
        if self._timer is not None:
            self._timer.cancel()


@contextlib.contextmanager
def watch(notice=None, after: float = 1.0):
    """Within: count numba's compile time; call ``notice()`` (once) when a compilation
    has lasted ``after`` seconds. Yields the :class:`CompileClock`."""
    clock = CompileClock(notice, after)
    try:
        from numba.core import event
    except ImportError:  # numba without its event API: nothing to time
        yield clock
        return

    class _Listener(event.Listener):
        def on_start(self, ev):
            clock._start()

        def on_end(self, ev):
            clock._end()

    listener = _Listener()
    event.register("numba:compile", listener)
    try:
        yield clock
    finally:
        event.unregister("numba:compile", listener)
        clock.close()


__all__ = ["CompileClock", "watch"]
