"""How much numba compiled in this process: to show that workers reuse the disk cache.

Every kernel of peelcont is ``@njit(cache=True)``: the first process to call one compiles
it and writes it to numba's on-disk cache (``__pycache__`` next to the source, or
``NUMBA_CACHE_DIR``); every later process loads it from there. A sweep worker should
therefore compile nothing, and load each kernel once, on its first point. A
:class:`JitMeter` counts numba's ``numba:compile`` events (emitted only when a function
is compiled from scratch, not when it is loaded from the cache) and their time, and the
cache loads of the dispatchers of the loaded peelcont modules, so each point's result
can say what its worker compiled while it ran.
"""

from __future__ import annotations

import sys
import time


class _CompileCount:
    """Outermost ``numba:compile`` events and their time (fed by a numba listener)."""

    def __init__(self):
        self.depth = 0
        self.count = 0
        self.seconds = 0.0
        self._t0 = 0.0

    def on_start(self, event):
        if self.depth == 0:
            self._t0 = time.perf_counter()
            self.count += 1
        self.depth += 1

    def on_end(self, event):
        self.depth -= 1
        if self.depth == 0:
            self.seconds += time.perf_counter() - self._t0


_listener = None


def _install():
    global _listener
    if _listener is None:
        from numba.core import event

        class Listener(_CompileCount, event.Listener):
            pass

        _listener = Listener()
        event.register("numba:compile", _listener)
    return _listener


def _cache_loads() -> int:
    """Functions of the loaded peelcont modules that numba loaded from its disk cache."""
    from numba.core.registry import CPUDispatcher
    total = 0
    for name, module in list(sys.modules.items()):
        if not name.startswith("peelcont") or module is None:
            continue
        for obj in list(vars(module).values()):
            if isinstance(obj, CPUDispatcher):
                total += sum(obj.stats.cache_hits.values())
    return total


class JitMeter:
    """Counts numba compilations and cache loads between :meth:`start` and :meth:`stop`."""

    def start(self) -> "JitMeter":
        self._l = _install()
        self._count, self._seconds, self._loads = (self._l.count, self._l.seconds,
                                                   _cache_loads())
        return self

    def stop(self) -> dict:
        """``jit_compiles`` (functions compiled from scratch), ``jit_compile_time`` [s],
        ``jit_cache_loads`` (functions loaded from the disk cache)."""
        return {"jit_compiles": self._l.count - self._count,
                "jit_compile_time": self._l.seconds - self._seconds,
                "jit_cache_loads": _cache_loads() - self._loads}
