"""Where the points run: in this process, a local process pool, or a Dask cluster.

Every executor has one method, ``run(tasks, on_result)``: it computes each task's point
with :func:`peelcont.sweep.point.execute` and calls ``on_result(key, result, attempts)``
in the calling process as each point finishes, in completion order. The caller writes
results; workers never touch the sweep folder, so a cluster's workers need no shared
file system.

:class:`InProcess`
    ``--workers 1``: one point after another in this process, for debugging (a
    breakpoint or a traceback lands where it happens).
:class:`ProcessPool`
    the default: ``N`` worker processes (one per core), each fed one point at a time
    over a pipe, so the driver always knows which point a worker holds. A worker that
    dies (killed, out of memory, a crash in native code) is replaced and its point
    handed out again, at most ``max_attempts`` times in all; then the point is recorded
    as "lost" and the sweep goes on. Workers are started with ``spawn`` (no state
    inherited from the driver, the same on every OS) and ignore Ctrl-C, which the
    driver handles by stopping them.
:class:`Dask`
    ``--scheduler tcp://HOST:PORT`` (an existing ``dask.distributed`` scheduler) or
    ``--scheduler local`` (a :class:`distributed.LocalCluster` of worker processes, one
    thread each). Dask retries a task whose worker died by itself, up to its
    ``distributed.scheduler.allowed-failures`` setting (``max_attempts - 1`` for the
    local cluster); a task past it is recorded as "lost".

Each worker process runs one point at a time with one thread: ``OMP_NUM_THREADS`` and
its BLAS siblings are set to 1 in the workers (unless already set), since the cores are
already shared out between the workers.
"""

from __future__ import annotations

import contextlib
import logging
import os
import uuid
from collections import Counter, deque
from typing import Callable, NamedTuple

from peelcont.sweep.errors import SweepError

log = logging.getLogger(__name__)

#: Environment of the worker processes: one BLAS/OpenMP thread each.
THREAD_ENV = {v: "1" for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                               "NUMEXPR_NUM_THREADS")}

#: How many times a point is handed to a worker before it is recorded as lost.
MAX_ATTEMPTS = 3

#: Dask settings of the workers of a ``--scheduler local`` cluster. A Dask worker runs
#: its point in a thread while its event loop wakes up for the statistical profiler
#: (every 10 ms by default), the event-loop tick (20 ms), the memory monitor (100 ms)
#: and the system monitor (0.5 s); each wake-up takes the interpreter lock from the
#: point. The memory monitor still pauses or restarts a worker that runs out of
#: memory, only its polling is slower. With these the
#: points compute as fast as in the process pool (``studies/benchmark_sweep.py``).
#: docs/sweep.md gives the same settings for the workers of an existing cluster.
QUIET_WORKER = {"distributed.worker.profile.enabled": False,
                "distributed.admin.tick.interval": "1s",
                "distributed.admin.system-monitor.interval": "5s",
                "distributed.worker.memory.monitor-interval": "1s"}

DASK_MISSING = ('--scheduler needs dask.distributed, which is not installed: '
                'pip install -e ".[dask]" (or pip install "dask[distributed]")')


class Task(NamedTuple):
    """One point to compute: its key, its scene as a plain dict, its point function."""

    key: str
    scene: dict
    point: str | None = None


OnResult = Callable[[str, dict, "int | None"], None]


def cores() -> int:
    """Cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


@contextlib.contextmanager
def _worker_environment():
    """``THREAD_ENV`` (where not already set) while worker processes are started."""
    added = {k: v for k, v in THREAD_ENV.items() if k not in os.environ}
    os.environ.update(added)
    try:
        yield
    finally:
        for k in added:
            os.environ.pop(k, None)


class InProcess:
    """Points one after another in this process (``--workers 1``)."""

    name = "in-process"
    workers = 1

    def fit(self, n_tasks: int) -> None:
        """Nothing to size: one point at a time."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def run(self, tasks, on_result: OnResult) -> None:
        from peelcont.sweep.point import execute
        for t in tasks:
            on_result(t.key, execute(t.scene, t.point), 1)


def preload() -> None:
    """Import what a point needs (numpy, scipy, numba, the model) before the first point,
    so that a worker's start-up is not counted in its first point's time."""
    import peelcont.model  # noqa: F401
    import peelcont.runner  # noqa: F401


def _worker_main(conn) -> None:
    """A pool worker: compute the points sent over ``conn`` until told to stop."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the driver stops the workers
    from peelcont.sweep.point import empty_result, execute
    preload()
    conn.send("ready")
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return  # the driver is gone
        if task is None:
            return
        key, scene, point = task
        try:
            result = execute(scene, point)
        except BaseException as exc:  # noqa: BLE001 - reported, never hidden
            result = empty_result("error", f"{type(exc).__name__}: {exc}")
        try:
            conn.send((key, result))
        except (BrokenPipeError, OSError):
            return


class _Worker:
    def __init__(self, ctx):
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker_main, args=(child,), daemon=True,
                                   name="peelcont-sweep-worker")
        with _worker_environment():
            self.process.start()
        child.close()
        self.task = None

    def stop(self, timeout=5.0):
        with contextlib.suppress(OSError):
            self.conn.send(None)
        self.process.join(timeout)
        if self.process.is_alive():
            self.process.kill()
            self.process.join()
        self.conn.close()

    def kill(self):
        if self.process.is_alive():
            self.process.kill()
        self.process.join()
        self.conn.close()


class ProcessPool:
    """A pool of ``workers`` processes, one point each at a time (module docstring)."""

    name = "process pool"

    def __init__(self, workers: int | None = None, max_attempts: int = MAX_ATTEMPTS):
        import multiprocessing
        self.workers = workers or cores()
        self.max_attempts = max_attempts
        self._ctx = multiprocessing.get_context("spawn")
        self._pool: list[_Worker] = []

    def fit(self, n_tasks: int) -> None:
        """Start no more workers than there are points."""
        self.workers = max(1, min(self.workers, n_tasks))

    def __enter__(self):
        """Start the workers and wait until each has imported the model."""
        from multiprocessing.connection import wait
        try:
            self._pool = [_Worker(self._ctx) for _ in range(self.workers)]
            waiting = {w.conn: w for w in self._pool}
            while waiting:
                for conn in wait(list(waiting)):
                    try:
                        conn.recv()
                    except (EOFError, OSError):
                        raise SweepError(
                            f"a sweep worker died while starting (exit code "
                            f"{waiting[conn].process.exitcode}); run with --workers 1 to "
                            "see why") from None
                    del waiting[conn]
        except BaseException:
            self.__exit__(RuntimeError)
            raise
        return self

    def __exit__(self, exc_type, *exc):
        for w in self._pool:
            if exc_type is None:
                w.stop()
            else:
                w.kill()  # Ctrl-C or an error: do not wait for a point to finish
        self._pool = []
        return False

    def run(self, tasks, on_result: OnResult) -> None:
        from multiprocessing.connection import wait

        from peelcont.sweep.point import empty_result

        pending = deque(tasks)
        attempts: Counter = Counter()

        def died(w: _Worker) -> None:
            t, w.task = w.task, None
            w.process.join()
            code = w.process.exitcode
            w.conn.close()
            self._pool[self._pool.index(w)] = _Worker(self._ctx)
            n = attempts[t.key]
            if n < self.max_attempts:
                log.warning("worker %s died (exit code %s) on point %s; retrying it "
                            "(attempt %d of %d)", w.process.pid, code, t.key, n + 1,
                            self.max_attempts)
                pending.appendleft(t)
            else:
                log.warning("worker %s died (exit code %s) on point %s, attempt %d of %d: "
                            "point lost", w.process.pid, code, t.key, n, self.max_attempts)
                on_result(t.key, empty_result(
                    "lost", f"its worker died on each of {n} attempts (last exit code "
                            f"{code})"), n)

        while True:
            for w in list(self._pool):
                if w.task is None and pending:
                    t = pending.popleft()
                    attempts[t.key] += 1
                    w.task = t
                    try:
                        w.conn.send((t.key, t.scene, t.point))
                    except OSError:
                        died(w)
            busy = [w for w in self._pool if w.task is not None]
            if not busy:
                return
            ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy]))
            for w in busy:
                if w.conn in ready:
                    try:
                        message = w.conn.recv()
                    except (EOFError, OSError):
                        died(w)
                        continue
                    if message == "ready":  # a replacement worker has started
                        continue
                    key, result = message
                    t, w.task = w.task, None
                    on_result(key, result, attempts[key])
                elif w.process.sentinel in ready:
                    died(w)


class Dask:
    """Points as tasks of a ``dask.distributed`` scheduler (module docstring)."""

    name = "dask"

    def __init__(self, address: str, workers: int | None = None,
                 max_attempts: int = MAX_ATTEMPTS):
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise SweepError(DASK_MISSING) from None
        self.address = address
        self.workers = (workers or cores()) if address == "local" else workers
        self.max_attempts = max_attempts
        self.client = None
        self.cluster = None

    def fit(self, n_tasks: int) -> None:
        """A local cluster gets no more workers than there are points."""
        if self.address == "local" and self.workers:
            self.workers = max(1, min(self.workers, n_tasks))

    def __enter__(self):
        import dask
        import distributed

        if self.address == "local":
            n = self.workers
            with dask.config.set({"distributed.scheduler.allowed-failures":
                                  self.max_attempts - 1, **QUIET_WORKER}):
                self.cluster = distributed.LocalCluster(
                    n_workers=n, threads_per_worker=1, processes=True,
                    dashboard_address=":0", env=dict(THREAD_ENV), silence_logs=logging.ERROR)
                self.client = distributed.Client(self.cluster)
        else:
            try:
                self.client = distributed.Client(self.address, timeout="10s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise SweepError(f"--scheduler {self.address}: cannot connect "
                                 f"({' '.join(str(exc).split())})") from None
        self.workers = len(self.client.scheduler_info().get("workers", {})) or self.workers
        self.client.run(preload)  # as the pool's workers do, before the first point
        return self

    def __exit__(self, *exc):
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        self.client = self.cluster = None
        return False

    def run(self, tasks, on_result: OnResult) -> None:
        from distributed import KilledWorker, as_completed

        from peelcont.sweep.point import empty_result, execute

        run_id = uuid.uuid4().hex[:8]
        futures = {self.client.submit(execute, t.scene, t.point, key=f"peelcont-{t.key}-{run_id}",
                                      pure=False): t for t in tasks}
        try:
            for fut in as_completed(futures):
                t = futures.pop(fut)
                try:
                    result, n = fut.result(), None
                except KilledWorker as exc:
                    result, n = empty_result("lost", f"its workers died: {exc}"), None
                except Exception as exc:  # noqa: BLE001 - recorded with its message
                    result, n = empty_result("error", f"{type(exc).__name__}: {exc}"), None
                on_result(t.key, result, n)
        finally:
            for fut in futures:
                fut.cancel()


def make_executor(workers: int | None = None, scheduler: str | None = None,
                  max_attempts: int = MAX_ATTEMPTS):
    """The executor for ``--workers`` / ``--scheduler`` (module docstring)."""
    if workers is not None and workers < 1:
        raise SweepError(f"--workers {workers}: must be at least 1")
    if scheduler is not None:
        if scheduler != "local" and "://" not in scheduler:
            raise SweepError(f"--scheduler {scheduler}: expected 'local' or an address "
                             "such as tcp://HOST:PORT")
        return Dask(scheduler, workers, max_attempts)
    if workers == 1:
        return InProcess()
    return ProcessPool(workers, max_attempts)
