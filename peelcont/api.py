"""The front door: trace a scene's equilibrium branch in one call.

>>> import peelcont
>>> branch = peelcont.trace("gecko", {"material.E": 20})     # doctest: +SKIP
>>> branch.snap_off.lam, branch.peeling_work                 # doctest: +SKIP
>>> branch.to_dataframe()                                    # doctest: +SKIP

:func:`trace` is the one pipeline from a scene to its branch: ``peelcont run``
(:func:`peelcont.runner.run_scene`), every study and a user in a notebook call it, so a
scene ends at the same point everywhere. It builds the peeling problem from the scene,
the engine's options from the scene's ``[continuation]`` and ``[output]`` sections, adds
the problem's own terminal events (the strip standing on its free end, docs/theory.md
§9) to any the caller gives, steps the continuation and, if asked, writes the run's files.
:func:`trace_scene` is the same call returning the problem and the scene with the branch
(what a study needs to re-solve or draw states of it).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path

from peelcont.errors import PeelcontError

log = logging.getLogger(__name__)


@dataclass(eq=False)
class TracedScene:
    """A scene, its problem and the branch traced on it.

    Attributes
    ----------
    scene : Scene
    problem : PeelingProblem
    branch : Branch
    ended_by : str
        Why stepping ended: the ``until`` reason, else the engine's stop reason, else
        the branch's status ("failed", "interrupted").
    wall_time : float
        Seconds of stepping (after the kernels are compiled and the initial state is
        solved).
    """

    scene: object
    problem: object
    branch: object
    ended_by: str
    wall_time: float


class OutputError(PeelcontError):
    """The output folder cannot be used."""


def trace(scene=None, overrides=None, *, out=None, progress=None, **kw):
    """Trace the equilibrium branch of a scene; return the branch.

    Parameters
    ----------
    scene : Scene, str, path or None
        A :class:`~peelcont.scene.Scene`, a built-in scene's name ("gecko",
        ``peelcont scenes`` lists them), a TOML file, or None for "gecko".
    overrides : mapping or iterable of str, optional
        Scene keys to change, ``{"material.E": 20}`` or ``["material.E=20"]``.
    out : str or Path, optional
        Folder to write ``NAME.npz``, ``.csv``, ``.json``, ``.scene.toml`` and ``.png``
        into (created if missing); nothing is written without it.
    progress : callable, optional
        Called with each accepted point's :class:`~peelcont.continuation.Progress`.
    **kw
        The keyword arguments of :func:`trace_scene` (``options``, ``events``,
        ``until``, ``resume``, ``plot``).

    Returns
    -------
    Branch
        Always (a failed or interrupted run too: see ``branch.status``).

    Raises
    ------
    SceneError
        The scene or an override is invalid (nothing is computed or written).
    """
    return trace_scene(scene, overrides, out=out, progress=progress, **kw).branch


def trace_scene(scene=None, overrides=None, *, out=None, progress=None, options=None,
                events=(), until=None, resume=False, plot=True) -> TracedScene:
    """:func:`trace`, returning the scene, its problem and the branch.

    Parameters
    ----------
    scene, overrides, out, progress
        As for :func:`trace`. A ``progress`` with an ``attach`` method is first attached
        to the problem (the terminal progress bar takes its units from it).
    options : mapping or ContinuationOptions, optional
        Changes to the options the scene gives (``{"n_eigenvalues": 1}``), or the
        options themselves.
    events : sequence, optional
        Events located along the branch besides the problem's terminal events.
    until : callable, optional
        ``until(stepper, point) -> str or None``, asked at every accepted point, the
        initial one first (not again on resume): a string ends the stepping there, with
        that reason as ``ended_by`` (the branch's status is then "running": it was
        stopped, not finished). A study also collects what it needs of each point here.
    resume : bool
        Continue from the checkpoint ``NAME.checkpoint`` in ``out``.
    plot : bool
        Also write ``NAME.png`` (with ``out``).
    """
    from peelcont.model.device import problem_for
    from peelcont.scene import load_scene

    scene = load_scene(scene, overrides or ())
    checkpoint = None if out is None else Path(out) / f"{scene.name}.checkpoint"
    if resume:
        require_checkpoint(checkpoint)
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)  # checkpoints go there while stepping
    problem = problem_for(scene)
    problem.initial_state()  # compiles the kernels outside the continuation's clock
    if progress is not None and hasattr(progress, "attach"):
        progress.attach(problem)
    opts = _options(scene, checkpoint, options)
    all_events = [*problem.terminal_events(), *events]
    start = time.perf_counter()
    branch, ended_by = _step(problem, opts, all_events, progress, until,
                             checkpoint if resume else None)
    traced = TracedScene(scene, problem, _peeling_result(branch, problem), ended_by,
                         time.perf_counter() - start)
    if out is not None:
        _write(traced, Path(out), plot, checkpoint)
    return traced


def require_checkpoint(checkpoint) -> None:
    """Raise :class:`OutputError` unless the checkpoint file to resume from exists."""
    if checkpoint is None or not Path(checkpoint).exists():
        raise OutputError(f"--resume: no checkpoint {checkpoint} to resume from (a finished "
                          "run removes its checkpoint)")


def _options(scene, checkpoint, changes):
    from peelcont.continuation import ContinuationOptions
    from peelcont.runner import options_from_scene

    if isinstance(changes, ContinuationOptions):
        return changes
    return options_from_scene(scene, checkpoint).with_changes(**dict(changes or {}))


def _step(problem, options, events, progress, until, resume):
    """Step the continuation to its end (or ``until``); Ctrl-C keeps what was accepted."""
    from peelcont.continuation import Stepper

    stepper, reason = None, None
    try:
        stepper = (Stepper.resume(problem, resume, options, events=events) if resume
                   else Stepper(problem, options, events=events))
        if until is not None and stepper.point is not None and not resume:
            reason = until(stepper, stepper.point)
        while stepper.status == "running" and reason is None:
            point = stepper.step()
            if progress is not None:
                progress(stepper.progress())
            reason = until(stepper, point) if until is not None else None
    except KeyboardInterrupt:
        if stepper is None:
            raise
        stepper.interrupt()
        log.info("continuation interrupted after %d points", stepper.n_points)
    return stepper.result(), reason or stepper.stop_reason or stepper.status


def _peeling_result(branch, problem):
    """The peeling model's post-processing of a generic branch: the snap-off point and
    the peeling work both ways (docs/theory.md §8), as a :class:`PeelingBranch`."""
    return problem.result(branch)


def _write(traced: TracedScene, out: Path, plot: bool, checkpoint: Path) -> None:
    """The run's files in ``out``, each written atomically."""
    from peelcont.io import atomic_write_text
    from peelcont.runner import write_plot
    from peelcont.scene import scene_to_toml

    branch, name = traced.branch, traced.scene.name
    branch.save(out, name)
    atomic_write_text(out / f"{name}.scene.toml", scene_to_toml(traced.scene))
    if plot and len(branch) > 1:
        write_plot(branch, traced.problem, out / f"{name}.png")
    if branch.status == "finished" and checkpoint.exists():
        checkpoint.unlink()  # the branch files hold everything; keep checkpoints to resume only


__all__ = ["OutputError", "TracedScene", "trace", "trace_scene"]
