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

With an output folder a run is one run: the folder is locked while it runs, its
checkpoint and result files record the run's identity (the hash of the full resolved
scene and the code version, :mod:`peelcont.provenance`), a resume is refused if that
identity differs, a write that fails (full disk, read-only file system) stops stepping
with what was computed kept in memory and the last good checkpoint kept on disk, and a
folder the run made and left empty is removed.
:func:`trace_scene` is the same call returning the problem and the scene with the branch
(what a study needs to re-solve or draw states of it).
"""

from __future__ import annotations

import contextlib
import errno
import logging
import os
import time
from dataclasses import dataclass, field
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
        solved), without any numba compilation that happened during it.
    compile_time : float
        Seconds numba spent compiling kernels during the call (0 on a warm cache).
    stop_signal : str or None
        "SIGINT", "SIGTERM" or "SIGHUP" if a stop signal ended the stepping.
    write_error : str or None
        What could not be written (one line), if a checkpoint or result file failed.
    changed : tuple of (str, object)
        The scene keys whose value differs from the named scene's (the overrides that
        changed something), in scene order.
    identity : dict or None
        The record written into the checkpoint and result files
        (:func:`peelcont.provenance.run_identity`).
    """

    scene: object
    problem: object
    branch: object
    ended_by: str
    wall_time: float
    compile_time: float = 0.0
    stop_signal: str | None = None
    write_error: str | None = None
    changed: tuple = ()
    identity: dict | None = field(default=None, repr=False)


class OutputError(PeelcontError):
    """The output folder cannot be used."""


class CheckpointRefused(PeelcontError):
    """The checkpoint to resume from is damaged or belongs to another run."""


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
        ``until``, ``resume``, ``force``, ``plot``).

    Returns
    -------
    Branch
        Always (a failed or interrupted run too: see ``branch.status``).

    Raises
    ------
    SceneError
        The scene or an override is invalid (nothing is computed or written).
    OutputError, CheckpointRefused
        The output folder cannot be used, or the checkpoint to resume from cannot.
    """
    return trace_scene(scene, overrides, out=out, progress=progress, **kw).branch


def trace_scene(scene=None, overrides=None, *, out=None, progress=None, options=None,
                events=(), until=None, resume=False, force=False,
                plot=True, compile_ahead=False) -> TracedScene:
    """:func:`trace`, returning the scene, its problem and the branch.

    Parameters
    ----------
    scene, overrides, out, progress
        As for :func:`trace`. A ``progress`` with an ``attach`` method is first attached
        to the problem (the terminal progress bar takes its units from it); one with a
        ``compiling`` method has it called once when a numba compilation has lasted a
        second (a cold cache: the run is silent for tens of seconds otherwise).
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
        Continue from the checkpoint ``NAME.checkpoint`` in ``out``. Refused
        (:class:`CheckpointRefused`) if the checkpoint is damaged or was written for
        another scene, other options or another code version.
    force : bool
        With ``resume``: continue a checkpoint of another scene or code version anyway
        (the result files record that it was forced, and from what).
    plot : bool
        Also write ``NAME.png`` (with ``out``).
    compile_ahead : bool
        On a cold numba cache, compile the kernels in two processes first
        (:func:`peelcont.compilation.compile_ahead`, as ``peelcont run`` does); the
        time counts as ``compile_time``.
    """
    from peelcont.continuation.checkpoint import attach_metadata
    from peelcont.model.device import problem_for
    from peelcont.provenance import run_identity
    from peelcont.scene import load_scene

    loaded = load_scene(scene, overrides or ())
    changed = changed_keys(scene, overrides, loaded)
    checkpoint = None if out is None else Path(out) / f"{loaded.name}.checkpoint"
    opts = _options(loaded, checkpoint, options)
    identity = run_identity(loaded, opts.to_dict())
    if resume:
        forced_from = verify_checkpoint(checkpoint, identity, force=force)
        if forced_from is not None:
            identity = run_identity(loaded, opts.to_dict(), forced_from=forced_from)
    from peelcont import compilation

    notice = getattr(progress, "compiling", None)
    with output_folder(out, loaded.name), compilation.watch(notice) as clock:
        if checkpoint is not None:
            attach_metadata(checkpoint, identity)
        try:
            if compile_ahead:
                with clock.timing():
                    compilation.compile_ahead(loaded)
            from peelcont.model.adequacy import run_report, warn_if_inadequate
            warn_if_inadequate(loaded)  # before the run: a mesh that cannot resolve the front
            problem = problem_for(loaded)
            problem.initial_state()  # compiles the kernels outside the continuation's clock
            if progress is not None and hasattr(progress, "attach"):
                progress.attach(problem)
            compiled_before = clock.seconds
            start = time.perf_counter()
            branch, ended_by, stop_signal, write_error = _step(
                problem, opts, list(events), progress, until, checkpoint if resume else None)
            stepping = time.perf_counter() - start - (clock.seconds - compiled_before)
            traced = TracedScene(loaded, problem, _peeling_result(branch, problem), ended_by,
                                 stepping, clock.seconds, stop_signal, write_error,
                                 changed, identity)
            run_report(traced.branch, loaded)  # after it: a reaction rippling by elements
            from peelcont.model.identity import check_identity
            check_identity(traced.branch, problem=problem)  # the two peeling works beyond 1e-8: a warning
            if out is not None:
                from peelcont import interrupts
                with interrupts.deferring():  # a signal now must not cut a file in half
                    traced.write_error = traced.write_error or _write(
                        traced, Path(out), plot, checkpoint)
        finally:
            if checkpoint is not None:
                attach_metadata(checkpoint, None)
    return traced


def changed_keys(source, overrides, scene) -> tuple:
    """The ``(key, value)`` pairs of ``scene`` that differ from the scene ``source``
    names (before ``overrides``), in scene order: what a figure's title and the default
    output folder name carry. Empty without overrides."""
    from peelcont.provenance import flat_scene
    from peelcont.scene import load_scene

    if not overrides:
        return ()
    base = flat_scene(load_scene(source))
    return tuple((k, v) for k, v in flat_scene(scene).items()
                 if k not in ("name", "description") and base.get(k) != v)


def require_checkpoint(checkpoint) -> None:
    """Raise :class:`OutputError` unless the checkpoint file to resume from exists."""
    if checkpoint is None or not _exists(Path(checkpoint)):
        raise OutputError(f"--resume: no checkpoint {checkpoint} to resume from (a finished "
                          "run removes its checkpoint)")


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except OSError:  # a name too long, a folder that cannot be searched
        return False


def _reason(exc: BaseException) -> str:
    """What is wrong with a checkpoint file, in the user's terms (not numpy's advice)."""
    import zipfile

    text = str(exc)
    if isinstance(exc, zipfile.BadZipFile) and "CRC" in text:
        return "a checksum does not match: the file was changed after it was written"
    if isinstance(exc, (zipfile.BadZipFile, EOFError)):
        return "not a complete archive: truncated, empty or not a checkpoint"
    if "pickle" in text:
        return "it holds pickled objects, which a checkpoint never does"
    if isinstance(exc, KeyError):
        return f"the entry {text} is missing"
    return f"unreadable ({type(exc).__name__})"


def verify_checkpoint(checkpoint, identity: dict, *, force: bool = False):
    """Check that the checkpoint is whole and belongs to the run ``identity`` describes.

    Returns None if it does, or the checkpoint's own record if ``force`` let a
    difference through (to be recorded as such).

    Raises
    ------
    OutputError
        No checkpoint.
    CheckpointRefused
        The file cannot be read as a checkpoint (truncated, bit-flipped, replaced by
        another file), or it was written for another scene, options or code version
        (the message names the first differing key) and ``force`` is false.
    """
    from peelcont.continuation.checkpoint import load_checkpoint, read_metadata
    from peelcont.provenance import first_difference

    require_checkpoint(checkpoint)
    try:
        saved = read_metadata(checkpoint)
        load_checkpoint(checkpoint)  # every array readable, the format ours
    except Exception as exc:  # noqa: BLE001 - any failure to read means a damaged file
        raise CheckpointRefused(
            f"--resume: the checkpoint {checkpoint} is damaged or not a peelcont "
            f"checkpoint ({_reason(exc)}); delete it and run again without --resume") from None
    if saved is None:
        if force:
            log.warning("resuming %s, which records no scene (--force)", checkpoint)
            return {}
        raise CheckpointRefused(
            f"--resume: the checkpoint {checkpoint} records no scene (an older peelcont "
            f"wrote it), so it cannot be checked; add --force to continue it anyway, or run "
            f"again without --resume")
    diff = first_difference(saved, identity)
    if diff is None:
        return None
    if force:
        log.warning("resuming %s although %s (--force; recorded in the results)",
                    checkpoint, diff)
        return saved
    raise CheckpointRefused(
        f"--resume: the checkpoint {checkpoint} was written by another run: {diff}; resume "
        f"with the same scene and --set, run without --resume to start afresh, or add "
        f"--force to continue it anyway")


LOCK_NAME = ".peelcont.lock"


@contextlib.contextmanager
def output_folder(out, stem: str = "scene"):
    """Within: ``out`` exists, is writable and is locked against another run (None:
    nothing). Folders made here and left empty are removed on the way out, so a run
    rejected or interrupted before it wrote anything leaves nothing behind.

    Raises
    ------
    OutputError
        ``out`` is a file, cannot be made or written (read-only file system, a name too
        long), or another run holds its lock.
    """
    if out is None:
        yield None
        return
    path = Path(out)
    made = []
    try:
        if path.exists() and not path.is_dir():
            raise OutputError(f"--out {path}: exists and is not a folder")
        missing = path
        while not missing.exists():
            made.append(missing)
            missing = missing.parent
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"--out {_short(path)}: cannot create the folder "
                          f"({exc.strerror or exc})") from None
    lock = None
    try:
        _probe(path, stem)
        lock = _lock(path)
        yield path
    finally:
        if lock is not None:
            _unlock(path, lock)
        for folder in made:  # innermost first
            with contextlib.suppress(OSError):
                folder.rmdir()  # only if empty


def _short(path) -> str:
    text = str(path)
    return text if len(text) <= 80 else f"{text[:40]}…{text[-30:]} ({len(text)} characters)"


def _probe(path: Path, stem: str) -> None:
    """Fail now, not at the first checkpoint, if the longest file name the run will
    write cannot be created there."""
    probe = path / f".{stem}.checkpoint.{os.getpid()}.{'0' * 12}.tmp"
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    except OSError as exc:
        if exc.errno == errno.ENAMETOOLONG:
            raise OutputError(f"--out {_short(path)}: the file names of scene {stem!r} are "
                              f"too long there ({exc.strerror}); use a shorter --out or "
                              f"scene name") from None
        raise OutputError(f"--out {_short(path)}: cannot write into the folder "
                          f"({exc.strerror or exc})") from None
    os.close(fd)
    os.unlink(probe)


def _lock(path: Path):
    try:
        import fcntl
    except ImportError:  # no advisory locks here (Windows): run unlocked
        return None
    lock_path = path / LOCK_NAME
    try:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o666)
    except OSError as exc:
        raise OutputError(f"--out {_short(path)}: cannot create its lock file "
                          f"({exc.strerror or exc})") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        try:
            holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "?"
        finally:
            os.close(fd)
        raise OutputError(f"--out {_short(path)}: another peelcont run (pid {holder}) is "
                          f"writing into this folder; wait for it to end or choose another "
                          f"--out") from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
    return fd


def _unlock(path: Path, fd) -> None:
    with contextlib.suppress(OSError):
        os.unlink(path / LOCK_NAME)
    os.close(fd)  # releases the lock


def _options(scene, checkpoint, changes):
    from peelcont.continuation import ContinuationOptions
    from peelcont.runner import options_from_scene

    if isinstance(changes, ContinuationOptions):
        return changes
    return options_from_scene(scene, checkpoint).with_changes(**dict(changes or {}))


def _write_failure(exc: OSError, what) -> str:
    name = getattr(exc, "filename", None) or what
    return f"cannot write {name}: {exc.strerror or exc}"


def _step(problem, options, events, progress, until, resume):
    """Step the continuation to its end (or ``until``). A stop signal (see
    :mod:`peelcont.interrupts`), Ctrl-C or a failing checkpoint write keeps what was
    accepted. Returns ``(branch, ended_by, stop_signal, write_error)``."""
    from peelcont import interrupts
    from peelcont.continuation import Stepper
    from peelcont.continuation.checkpoint import CheckpointError

    stepper, reason, stop_signal, write_error = None, None, None, None
    try:
        try:
            stepper = (Stepper.resume(problem, resume, options, events=events) if resume
                       else Stepper(problem, options, events=events))
        except CheckpointError as exc:
            raise CheckpointRefused(f"--resume: cannot continue the checkpoint {resume}: "
                                    f"{' '.join(str(exc).split())}") from None
        if until is not None and stepper.point is not None and not resume:
            reason = until(stepper, stepper.point)
        with interrupts.deferring():
            while stepper.status == "running" and reason is None:
                point = stepper.step()
                if progress is not None:
                    progress(stepper.progress())
                reason = until(stepper, point) if until is not None else None
                stop_signal = interrupts.requested()
                if stop_signal is not None:
                    break
        if stop_signal is not None and stepper.status == "running":
            stepper.interrupt(f"interrupted by {stop_signal}")
    except KeyboardInterrupt as exc:
        if stepper is None:
            raise
        stop_signal = getattr(exc, "signal_name", "SIGINT")
        try:
            stepper.interrupt(f"interrupted by {stop_signal}")
        except OSError as exc2:
            write_error = _write_failure(exc2, options.checkpoint_path)
        log.info("continuation interrupted after %d points", stepper.n_points)
    except OSError as exc:
        if stepper is None:
            raise
        write_error = _write_failure(exc, options.checkpoint_path)
        try:
            stepper.interrupt(f"stopped: {write_error}")
        except OSError:
            pass  # the same write again: the last good checkpoint stays as it is
        # the caller reports it (the CLI in one line): only a debug trace here
        log.info("continuation stopped after %d points: %s", stepper.n_points, write_error)
    return (stepper.result(), reason or stepper.stop_reason or stepper.status,
            stop_signal, write_error)


def _peeling_result(branch, problem):
    """The peeling model's post-processing of a generic branch: the snap-off point and
    the peeling work both ways (docs/theory.md §8), as a :class:`PeelingBranch`."""
    return problem.result(branch)


def _provenance_lines(identity: dict) -> list[str]:
    lines = [f"# scene sha256 {identity['scene_sha256']}, {identity['code_version']}"]
    forced = identity.get("resumed_with_force_from")
    if forced:
        lines.append(f"# resumed with --force from a checkpoint of scene sha256 "
                     f"{forced.get('scene_sha256')}, {forced.get('code_version')}")
    return lines


def _write(traced: TracedScene, out: Path, plot: bool, checkpoint: Path) -> str | None:
    """The run's files in ``out``, each written atomically and each recording the run's
    identity. Returns None, or what could not be written (the checkpoint is then kept)."""
    from peelcont.io import atomic_write_text
    from peelcont.runner import write_plot
    from peelcont.scene import scene_to_toml

    branch, name, identity = traced.branch, traced.scene.name, traced.identity or {}
    # the identity goes into each file: the npz as two text arrays (no pickle), the json
    # as a "run" record with the compile and stepping times apart, the csv and the scene
    # as '#' lines above their contents (numpy's loadtxt skips them; pandas.read_csv
    # with comment="#")
    header = "\n".join(_provenance_lines(identity)) + "\n" if identity else ""
    run = {**{k: v for k, v in identity.items() if k != "options"},
           "wall_time": traced.wall_time, "compile_time": traced.compile_time,
           "stop_signal": traced.stop_signal, "changed": [[k, v] for k, v in traced.changed]}
    try:
        branch.save(out, name, csv_header=header, summary={"run": run},
                    arrays={"run_scene_sha256": _text_array(identity.get("scene_sha256", "")),
                            "run_code_version": _text_array(identity.get("code_version", ""))})
        atomic_write_text(out / f"{name}.scene.toml", header + scene_to_toml(traced.scene))
        if plot and len(branch) > 1:
            write_plot(branch, traced.problem, out / f"{name}.png", changed=traced.changed,
                       identity=identity)
    except OSError as exc:
        return _write_failure(exc, out)
    if (branch.status == "finished" and traced.write_error is None
            and checkpoint is not None and checkpoint.exists()):
        checkpoint.unlink()  # the branch files hold everything; keep checkpoints to resume only
    return None


def _text_array(text: str):
    import numpy as np
    return np.array(str(text))


__all__ = ["CheckpointRefused", "OutputError", "TracedScene", "changed_keys",
           "output_folder", "trace", "trace_scene", "verify_checkpoint"]
