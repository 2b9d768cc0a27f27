"""How long numba spends compiling, and a notice when it does.

The kernels are compiled on a cold numba cache (the first run after an install or a
change of the code) and loaded from the cache afterwards. A compilation takes tens of
seconds during which nothing else is printed, so :func:`watch` calls ``notice`` once when
one has lasted ``after`` seconds, and adds up the time of the outermost compilations
(numba's ``numba:compile`` events; loading from the cache is not one). The run reports
that as ``compile_time``, apart from the continuation's ``wall_time``.

On a cold cache :func:`compile_ahead` shortens that wait on a machine with two cores or
more: the eigensolver's kernels, most of the compilation, compile in this process on
small matrices while a second process traces the scene on a coarse mesh without
eigenvalues, which compiles (and caches) the scene's assembly, factorization and
continuation kernels. The run itself then loads them all from the cache.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path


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
    def timing(self):
        """Within: count the wall time as compilation, whatever numba reports (the
        compilation in a second process and the wait for it)."""
        before, t0 = self.seconds, time.perf_counter()
        try:
            yield
        finally:
            self.seconds = before + (time.perf_counter() - t0)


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


#: The coarse mesh the second process of :func:`compile_ahead` traces on (the kernels'
#: types do not depend on the mesh; a coarse one steps through the branch quickly).
AHEAD_ELEMENTS = 100
#: Seconds :func:`compile_ahead` waits for its second process at most.
AHEAD_TIMEOUT = 600.0
#: The size of the matrices :func:`exercise_eigensolver` solves (a multiple of 3, as
#: the strip's systems are; any size above the iterative methods' minimum would do).
EXERCISE_SIZE = 180


def cached(dispatcher) -> bool | None:
    """Whether numba's cache holds compiled code of ``dispatcher`` for its current
    source: True or False, None where that cannot be told (no cache, or a numba whose
    cache does not answer it)."""
    try:
        return bool(dispatcher._cache._cache_file._load_index())
    except Exception:  # (private API of numba's cache: any failure is "cannot tell")
        return None


def _cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def compile_ahead(scene) -> bool:
    """Compile the kernels of ``scene``'s run in two processes at once where that pays:
    a scene with eigenvalues, at least two cores, and a cold cache (the eigensolver's
    compiled code not cached). Returns whether it did.

    A second process traces the scene on :data:`AHEAD_ELEMENTS` elements without
    eigenvalues, which compiles and caches everything the run needs but the
    eigensolver; this one meanwhile compiles the eigensolver by
    :func:`exercise_eigensolver`, then waits for the other. Nothing it does changes a
    result: a kernel it misses is compiled by the run as it would be without it, and a
    second process that fails only leaves its part to the run."""
    from numba import config

    from peelcont.linalg.subspace import _block_iteration

    if (scene.continuation.eigenvalues <= 0 or _cpus() < 2 or config.DISABLE_JIT
            or cached(_block_iteration) is not False):
        return False
    from peelcont.scene import scene_to_toml

    with tempfile.TemporaryDirectory(prefix="peelcont-compile-") as folder:
        path = Path(folder) / "scene.toml"
        path.write_text(scene_to_toml(scene), encoding="utf-8")
        env = dict(os.environ)
        if config.CACHE_DIR:
            env["NUMBA_CACHE_DIR"] = str(config.CACHE_DIR)
        try:
            child = subprocess.Popen(_child_command(path), stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                     env=env)
        except OSError:  # (no interpreter to start, no processes left): the run compiles
            return False
        try:
            exercise_eigensolver(scene.continuation.eigenvalues)
            child.wait(timeout=AHEAD_TIMEOUT)
        except subprocess.TimeoutExpired:
            pass
        finally:
            if child.poll() is None:
                child.kill()
                child.wait()
    return True


def exercise_eigensolver(k: int = 3) -> None:
    """Call the eigensolver as a continuation does, on small banded matrices (half-
    bandwidth 5): a cold start, warm starts at definite matrices, one at an indefinite
    one, the general call with a second guess and the extrapolation of eigenvectors
    between points. This compiles (or loads) its kernels for the types a run uses."""
    from types import SimpleNamespace

    import numpy as np

    from peelcont.continuation.pseudo_arclength import extrapolated_eigenvectors
    from peelcont.linalg import factor_symmetric_banded
    from peelcont.linalg.eigen import factored_lowest_eigenpairs, lowest_eigenpairs
    from peelcont.linalg.eigensolver import EigenCounts

    n = EXERCISE_SIZE
    k = max(1, min(int(k), n // 4))
    ab = np.zeros((6, n))
    ab[0] = 4.0 + np.linspace(0.0, 1.0, n)
    for d in range(1, 6):
        ab[d, :n - d] = -0.3 / d
    counts = EigenCounts()
    vectors, recent = None, []
    values = factored_lowest_eigenpairs(factor_symmetric_banded(ab), k, counts=counts)[0]
    # definite, then past the lowest eigenvalue: indefinite
    for shift in (0.0, 1e-3, 2e-3, -0.5 * (values[0] + values[min(1, k - 1)])):
        K = ab.copy()
        K[0] += shift
        fact = factor_symmetric_banded(K)
        guess = extrapolated_eigenvectors(recent, 1.0) if recent else vectors
        values, vectors = factored_lowest_eigenpairs(fact, k, guess=guess,
                                                     second_guess=vectors, counts=counts,
                                                     with_guards=True)
        recent.append(SimpleNamespace(eigenvectors=np.asarray(vectors, dtype=float),
                                      step=1.0))
        lowest_eigenpairs(K, k, lt=fact.lt, negative=fact.negative_count, guess=guess,
                          second_guess=vectors, counts=counts, with_guards=True)


def _child_command(path) -> list:
    """The command of :func:`compile_ahead`'s second process for the scene file ``path``."""
    return [sys.executable, "-m", "peelcont.compilation", str(path)]


def _ahead_child(path: str) -> None:
    """The second process of :func:`compile_ahead`: the scene in ``path`` on a coarse
    mesh without eigenvalues."""
    from peelcont.api import trace_scene
    from peelcont.scene import load_scene

    scene = load_scene(path)
    elements = scene.mesh.elements
    if elements == "auto" or elements > AHEAD_ELEMENTS:
        elements = AHEAD_ELEMENTS
    trace_scene(scene, {"continuation.eigenvalues": 0, "mesh.elements": elements})


__all__ = ["AHEAD_ELEMENTS", "CompileClock", "cached", "compile_ahead",
           "exercise_eigensolver", "watch"]


if __name__ == "__main__":
    _ahead_child(sys.argv[1])
