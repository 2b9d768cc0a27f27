"""One point of a sweep: one scene traced as ``peelcont run`` traces it, as a dict.

:func:`run_point` is the only place in :mod:`peelcont.sweep` that knows how a scene is
traced; everything else sees the dict it returns (:data:`RESULT_FIELDS`). :func:`execute`
is what a worker runs: it rebuilds the scene from its plain-dict form (which crosses
process and machine boundaries unchanged), times the point, measures what numba
compiled (:mod:`peelcont.sweep.jit`) and turns any exception into a failed result with
its message, so one bad point never stops the others.
"""

from __future__ import annotations

import math
import os
import socket
import time
import traceback

#: Keys of a point's result (None where a quantity does not exist, never NaN).
RESULT_FIELDS = (
    "status", "stop_reason", "message", "peak_force", "peak_u", "snap_off_u",
    "snap_off_force", "peeling_work", "peeling_work_energy", "work_agreement", "folds",
    "points", "newton_iterations", "rejected_steps", "wall_time", "setup_time",
    "total_time", "jit_compiles", "jit_compile_time", "jit_cache_loads", "worker",
    "code_version",
)

#: Point statuses. "finished" and "failed" are the continuation's own; "error" is an
#: exception raised while tracing; "lost" a point whose worker died on every attempt.
#: (The continuation's "interrupted", Ctrl-C in an in-process point, stops the sweep and
#: is never recorded.)
STATUSES = ("finished", "failed", "error", "lost")


def run_point(scene) -> dict:
    """Trace ``scene`` like ``peelcont run`` (same options, same terminal events).

    Parameters
    ----------
    scene : peelcont.scene.Scene

    Returns
    -------
    dict
        status, stop_reason, message, peak_force, peak_u, snap_off_u, snap_off_force,
        peeling_work (∫P du), peeling_work_energy (Π(snap-off) − Π(0), the energy
        identity of docs/theory.md §8), work_agreement, folds (count), points,
        newton_iterations, rejected_steps, wall_time (the continuation alone) and
        setup_time (problem construction and the initial equilibrium, where the
        kernels are loaded or compiled).
    """
    from peelcont.api import trace_scene
    from peelcont.runner import summarize

    t0 = time.perf_counter()
    traced = trace_scene(scene)
    # the problem's set-up and initial equilibrium (where kernels load or compile)
    setup = time.perf_counter() - t0 - traced.wall_time
    branch, problem = traced.branch, traced.problem
    s = summarize(branch, problem)
    out = {k: s.get(k) for k in ("status", "stop_reason", "message", "peak_force", "peak_u",
                                 "snap_off_u", "snap_off_force", "peeling_work",
                                 "peeling_work_energy", "work_agreement", "points",
                                 "newton_iterations", "rejected_steps", "wall_time")}
    out["folds"] = len(branch.special("fold"))
    out["setup_time"] = setup
    return out


def _clean(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        return _clean(value.item())  # numpy scalar
    return value


def _interrupted(exc: BaseException) -> bool:
    """True if ``exc`` is Ctrl-C in disguise: a KeyboardInterrupt raised while a numba
    function ran comes out of it as a SystemError ("returned a result with an exception
    set") with the KeyboardInterrupt as its context."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def empty_result(status: str, message: str) -> dict:
    """A result with every quantity absent: a point that raised or was lost."""
    out = dict.fromkeys(RESULT_FIELDS)
    out.update(status=status, message=message, stop_reason=status)
    return out


def resolve(point: str):
    """The function named ``"module:function"`` (imported here, in the worker)."""
    import importlib
    module, _, name = point.partition(":")
    return getattr(importlib.import_module(module), name)


def execute(scene_dict: dict, point: str | None = None) -> dict:
    """Run one point in a worker: ``scene_dict`` is :func:`peelcont.scene.scene_to_dict`'s.

    ``point`` names another point function, ``"module:function"``, called with the
    scene instead of :func:`run_point`; it returns a dict of JSON numbers and strings
    (``status`` "finished" unless it says otherwise; the :data:`RESULT_FIELDS` it does
    not give are None, other keys become columns of their own). A study's row per
    strip, say, computed the study's own way.

    Returns the :data:`RESULT_FIELDS` dict. An exception becomes status "error" with
    its type and message and the file and line it came from; KeyboardInterrupt is not
    caught.
    """
    from peelcont.scene import scene_from_dict
    from peelcont.sweep.jit import JitMeter
    from peelcont.sweep.version import code_version

    t0 = time.perf_counter()
    meter = JitMeter().start()
    try:
        fn = run_point if point is None else resolve(point)
        result = fn(scene_from_dict(scene_dict))
        if not isinstance(result, dict):
            raise TypeError(f"the point function {point} returned a "
                            f"{type(result).__name__}, not a dict")
        result = {"status": "finished", **result}
    except Exception as exc:  # noqa: BLE001 - every failure of a point is recorded
        if _interrupted(exc):
            raise KeyboardInterrupt from exc
        where = traceback.extract_tb(exc.__traceback__)[-1]
        result = empty_result("error", f"{type(exc).__name__}: {exc} "
                                       f"({os.path.basename(where.filename)}:{where.lineno})")
    out = dict.fromkeys(RESULT_FIELDS)
    out.update({k: _clean(v) for k, v in result.items()})
    out.update(meter.stop())
    out["total_time"] = time.perf_counter() - t0
    out["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    out["code_version"] = code_version()
    return out
