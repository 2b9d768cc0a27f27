"""Parameter sweeps: many independent branches, in parallel, resumable.

One point of a sweep is one scene traced as ``peelcont run`` traces it
(:func:`~peelcont.sweep.point.run_point`); a sweep is a base scene and the values of one
or more of its keys, combined as a grid or zipped (:class:`SweepSpec`). The points run
in a local process pool (default), in this process, or on a Dask cluster
(:mod:`peelcont.sweep.executors`); each result is written to its own file named after
the hash of the point's scene, so a sweep that is interrupted, killed or extended
continues where it stopped (:mod:`peelcont.sweep.store`).

>>> from peelcont.sweep import sweep                                  # doctest: +SKIP
>>> table = sweep("gecko", {"material.E": "0.2:20000:5:log"},
...               fixed={"continuation.stop": "snap-off"}, out="E-sweep")
>>> table[["material.E", "peak_force", "peeling_work"]]

See docs/sweep.md for the command line, the folder layout and clusters.
"""

from peelcont.sweep.errors import SweepBusyError, SweepError, SweepMismatchError

#: Public names and the modules that define them, imported on first use so that the
#: command line's start-up (which registers ``peelcont sweep``) stays light.
_EXPORTS = {
    "Parameter": "spec", "SweepSpec": "spec", "load_sweep_file": "spec",
    "SweepOptions": "options", "RESULT_FIELDS": "point", "run_point": "point",
    "SweepResult": "run", "load_table": "run", "run_sweep": "run", "sweep": "run",
}

__all__ = ["SweepBusyError", "SweepError", "SweepMismatchError", *_EXPORTS]


def __getattr__(name):
    if name in _EXPORTS:
        import importlib
        return getattr(importlib.import_module(f"peelcont.sweep.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'peelcont.sweep' has no attribute {name!r}")
