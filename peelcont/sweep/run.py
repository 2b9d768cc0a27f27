"""Run a sweep: validate, lock the folder, reuse finished points, compute the rest.

:func:`run_sweep` is the library's sweep (``peelcont sweep`` calls it):

1. every point's scene is built and validated, and the executor checked (Dask
   installed, a sensible address), before anything is written;
2. the folder is created and locked, its manifest checked against this sweep's base
   scene and code version (:meth:`~peelcont.sweep.store.SweepFolder.check_manifest`)
   and rewritten with this sweep's parameter table;
3. each point whose result file is intact and from this code is reused ("skipped");
   the others go to the executor, and each result is written, atomically, the moment
   it arrives, so an interrupted sweep loses only the points in flight;
4. the summary table and figures are written.

A point that fails (the continuation fails, or tracing it raises) is a result like any
other: recorded with its message, counted in ``failed``; the others go on.
"""

from __future__ import annotations

import contextlib
import logging
import time
from dataclasses import dataclass
from pathlib import Path

from peelcont.scene import scene_to_dict
from peelcont.sweep.errors import SweepBusyError, SweepError
from peelcont.sweep.executors import Task, make_executor
from peelcont.sweep.figures import write_figures
from peelcont.sweep.options import SweepOptions
from peelcont.sweep.progress import SweepProgress
from peelcont.sweep.store import (FORMAT, LOCK, MANIFEST, SweepFolder, point_key,
                                  scene_key)
from peelcont.sweep.table import as_table, make_row, write_summary
from peelcont.sweep.version import code_version

log = logging.getLogger(__name__)

#: Statuses of a reusable result. A "lost" point (its workers died) is tried again.
REUSABLE = ("finished", "failed", "error")


@dataclass(eq=False)
class SweepResult:
    """A finished (or partly failed) sweep: its folder and one row per point.

    Attributes
    ----------
    folder : Path
    keys : tuple of str
        The swept scene keys.
    rows : list of dict
        One per point in sweep order: the swept values under their keys, then
        :data:`peelcont.sweep.table.COLUMNS`.
    executor : str
    workers : int
    wall_time : float
        Seconds from the first point handed out to the last result written.
    startup_time : float
        Seconds to start the executor: the pool's or the cluster's worker processes, up
        to each having imported the model (:func:`~peelcont.sweep.executors.preload`).
    """

    folder: Path
    keys: tuple
    rows: list
    executor: str
    workers: int
    wall_time: float
    startup_time: float = 0.0

    @property
    def failed(self) -> int:
        """Points that did not finish (failed, error or lost)."""
        return sum(r["status"] != "finished" for r in self.rows)

    @property
    def skipped(self) -> int:
        """Points reused from an earlier run."""
        return sum(bool(r["skipped"]) for r in self.rows)

    def table(self):
        """The rows as a pandas DataFrame (a numpy record array without pandas)."""
        return as_table(self.rows, self.keys)

    def to_json(self) -> dict:
        """What ``peelcont sweep --json`` prints."""
        return {"folder": str(self.folder), "parameters": list(self.keys),
                "points": self.rows, "failed": self.failed, "skipped": self.skipped,
                "finished": len(self.rows) - self.failed, "executor": self.executor,
                "workers": self.workers, "wall_time": self.wall_time,
                "startup_time": self.startup_time}


def _check_folder(folder: SweepFolder) -> None:
    p = folder.path
    if p.is_dir() and not (p / MANIFEST).exists() and any(p.iterdir()):
        raise SweepError(f"--out {p}: the folder holds other files and no sweep "
                         f"({MANIFEST}); choose a new or empty folder")


def run_sweep(spec, out, options: SweepOptions | None = None, *,
              executor=None) -> SweepResult:
    """Run the sweep ``spec`` in folder ``out`` (module docstring).

    Parameters
    ----------
    spec : SweepSpec
    out : str or Path
        The sweep folder; created if missing.
    options : SweepOptions, optional
    executor : optional
        An executor of :mod:`peelcont.sweep.executors` to use instead of the one
        ``options`` names (e.g. a one-worker :class:`ProcessPool`, which
        ``workers=1`` does not give: that runs in this process).

    Returns
    -------
    SweepResult

    Raises
    ------
    SweepError, SceneError
        Bad input, a busy folder, a folder swept from another base scene or code
        (without ``force``), Dask missing; raised before any point runs.
    KeyboardInterrupt
        The results written so far stay; running the sweep again continues it.
    """
    options = options or SweepOptions()
    base = spec.base_scene()
    points = [(values, scene_to_dict(scene)) for values, scene in spec.scenes()]
    keys = [point_key(d, spec.point) for _, d in points]
    if executor is None:
        executor = make_executor(options.workers, options.scheduler, options.max_attempts)
    version = code_version()
    base_dict = scene_to_dict(base)
    now = time.strftime("%Y-%m-%dT%H:%M:%S")
    manifest = {
        "format": FORMAT, "code_version": version,
        "scene": None if spec.scene is None else str(spec.scene),
        "fixed": list(spec.fixed), "point": spec.point, "base_scene": base_dict,
        "base_scene_key": scene_key(base_dict), "mode": spec.mode,
        "parameters": {p.key: list(p.values) for p in spec.parameters},
        "points": [{"key": k, "values": v} for k, (v, _) in zip(keys, points)],
        "updated": now,
    }
    folder = SweepFolder(out)
    _check_folder(folder)
    created = not folder.path.exists()
    folder.create()
    try:
        with folder.locked():
            return _run_locked(spec, folder, options, executor, manifest, keys, points,
                               version, now)
    except SweepBusyError:
        raise  # the folder is another sweep's now, however new it is
    except SweepError:
        if created:  # e.g. an unreachable scheduler: leave no empty sweep folder behind
            _remove_empty(folder)
        raise


def _remove_empty(folder: SweepFolder) -> None:
    with contextlib.suppress(OSError):
        folder.points_dir.rmdir()  # only if empty
        (folder.path / LOCK).unlink()
        folder.path.rmdir()


def _run_locked(spec, folder, options, executor, manifest, keys, points, version, now):
    old = folder.check_manifest(manifest, force=options.force)
    manifest["created"] = (old or {}).get("created", now)

    results: dict[str, dict] = {}
    tasks, seen = [], set()
    for k, (values, scene) in zip(keys, points):
        if k in seen:
            continue  # the same scene twice (zip mode): computed once
        seen.add(k)
        record = folder.load_result(k, version)
        status = record["result"].get("status") if record else None
        if status in REUSABLE and not (options.retry_failed and status != "finished"):
            results[k] = dict(record, skipped=True)
        else:
            tasks.append(Task(k, scene, spec.point))
    by_key = {k: (v, s) for k, (v, s) in zip(keys, points)}
    log.info("sweep of %d points in %s: %d reused, %d to compute (%s)", len(seen),
             folder.path, len(seen) - len(tasks), len(tasks), executor.name)

    def on_result(key: str, result: dict, attempts) -> None:
        if result.get("status") == "interrupted":
            # Ctrl-C inside an in-process point: the continuation stopped early and
            # returned its branch so far, which is no result of the point
            raise KeyboardInterrupt
        if result.get("code_version") not in (None, version):
            result = dict(result, status="error", message=(
                f"computed by peelcont {result['code_version']} on {result['worker']}; "
                f"this sweep runs {version}: install the same code on every worker"))
        values, scene = by_key[key]
        record = {"code_version": version, "values": values, "scene": scene,
                  "point": spec.point, "result": result, "attempts": attempts}
        folder.save_result(key, record)
        results[key] = dict(record, skipped=False)
        if result["status"] != "finished":
            log.warning("point %s (%s) %s: %s", key, _describe(values),
                        result["status"], result.get("message"))
        bar.update(result["status"] == "finished")

    startup = wall = 0.0
    with contextlib.ExitStack() as stack:
        if tasks:
            executor.fit(len(tasks))
            t_start = time.perf_counter()
            stack.enter_context(executor)  # a scheduler that cannot be reached fails here
            startup = time.perf_counter() - t_start
        folder.write_manifest(manifest)
        bar = SweepProgress(len(seen), len(seen) - len(tasks), enabled=options.progress)
        stack.callback(bar.close)
        if tasks:
            t0 = time.perf_counter()
            executor.run(tasks, on_result)
            wall = time.perf_counter() - t0

    rows = [make_row(values, results[k]["result"], key=k,
                     skipped=results[k]["skipped"], attempts=results[k].get("attempts"))
            for k, (values, _) in zip(keys, points)]
    result = SweepResult(folder.path, spec.keys, rows, executor.name,
                         getattr(executor, "workers", 1) or 1, wall, startup)
    write_summary(folder.path, rows, spec.keys, {
        k: v for k, v in result.to_json().items() if k != "points"} | {
        "code_version": version, "mode": spec.mode})
    if options.figures:
        write_figures(folder.path, rows, spec.keys, options.figures)
    return result


def _describe(values: dict) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in values.items())


def sweep(scene=None, parameters=None, *, mode: str = "grid", fixed=(), out="sweep",
          **options):
    """Sweep ``parameters`` of ``scene`` and return the result table.

    Parameters
    ----------
    scene : str, path or None
        Base scene (built-in name or TOML file; None: ``gecko``).
    parameters : mapping
        Swept keys and their values: a list, or a list/range string such as
        ``"0.2:2000:9:log"`` (:mod:`peelcont.sweep.values`).
    mode : {"grid", "zip"}
    fixed : mapping or sequence of str
        Overrides of the base scene, ``{"mesh.elements": 150}`` or ``["mesh.elements=150"]``.
    out : str or Path
        The sweep folder (resumable: finished points are reused).
    **options
        Fields of :class:`SweepOptions` (``workers``, ``scheduler``, ...).

    Returns
    -------
    pandas.DataFrame or numpy.recarray
        One row per point: the swept keys, status, peak_force, peak_u, snap_off_u,
        peeling_work, peeling_work_energy, folds, wall_time, ...

    Examples
    --------
    >>> from peelcont.sweep import sweep                            # doctest: +SKIP
    >>> t = sweep("gecko", {"material.E": "0.2:20000:5:log"},
    ...           fixed={"continuation.stop": "snap-off"}, out="E-sweep")
    """
    from peelcont.sweep.spec import SweepSpec
    if not parameters:
        raise SweepError("no parameter to sweep")
    spec = SweepSpec.from_mapping(scene, parameters, mode, fixed)
    return run_sweep(spec, out, SweepOptions(**options)).table()


def load_table(folder):
    """The summary table of an existing sweep folder (from its ``summary.json``)."""
    import json
    path = Path(folder) / "summary.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise SweepError(f"{path}: cannot read the sweep summary ({exc})") from None
    return as_table(data["points"], tuple(data["parameters"]))
