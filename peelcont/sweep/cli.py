"""``peelcont sweep``: the command line of :func:`peelcont.sweep.run_sweep`.

``peelcont sweep [SCENE] --param KEY=VALUES ... [--grid | --zip] [--workers N]
[--scheduler ADDRESS] [--out DIR] [--json]``. SCENE is a built-in scene, a scene file
or a sweep file (a TOML file with a ``[sweep]`` table, :func:`load_sweep_file`); a
``--param`` given with a sweep file adds a parameter or replaces the file's values of
that key. The table of points goes to stdout, the progress bar to stderr, and with
``--json`` one JSON object is the last line.
"""

from __future__ import annotations

import json
import logging
import math
from pathlib import Path

from peelcont.sweep.figures import DEFAULT_FIELDS


def add_parser(subparsers) -> None:
    """Register the ``sweep`` subcommand on the ``peelcont`` parser's subparsers."""
    p = subparsers.add_parser(
        "sweep", help="trace a scene for many values of its keys (grid or zip), in parallel",
        description="Trace one branch per point of a parameter grid, in a local process "
                    "pool (default) or on a Dask cluster. Results go to one file per "
                    "point in the sweep folder; running the same command again reuses "
                    "the finished points.")
    p.add_argument("scene", nargs="?", default=None,
                   help="built-in scene, scene file, or sweep file with a [sweep] table "
                        "(default: gecko)")
    p.add_argument("--param", dest="params", action="append", default=[],
                   metavar="KEY=VALUES",
                   help="a swept key and its values: a list 0.2,2,20, a range 0.2:2000:9 "
                        "or a log range 0.2:2000:9:log (repeatable)")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="SECTION.KEY=VALUE",
                   help="override one key of the base scene, e.g. --set mesh.elements=150")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--grid", dest="mode", action="store_const", const="grid",
                      help="every combination of the values (default)")
    mode.add_argument("--zip", dest="mode", action="store_const", const="zip",
                      help="the i-th values of every parameter together")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes (default: one per core; 1: in this process)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run on Dask: tcp://HOST:PORT of a running scheduler, or 'local' "
                        "for a LocalCluster (needs pip install -e \".[dask]\")")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="sweep folder (default: SCENE-sweep)")
    p.add_argument("--point", default=None, metavar="MODULE:FUNCTION",
                   help="compute each point with this function of the scene instead of "
                        "tracing it like peelcont run (it returns a dict)")
    p.add_argument("--force", action="store_true",
                   help="sweep a folder made from another base scene or code version")
    p.add_argument("--retry-failed", action="store_true",
                   help="compute again the points that failed in an earlier run")
    p.add_argument("--figure", dest="figures", action="append", default=None,
                   metavar="FIELD",
                   help=f"summary field to draw against each swept key (repeatable; "
                        f"default: {', '.join(DEFAULT_FIELDS)})")
    p.add_argument("--no-plot", action="store_true", help="write no figures")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true",
                   help="print one JSON object with every point as the last line")
    p.set_defaults(run=run)


def _spec(args):
    from peelcont.sweep.spec import SweepSpec, is_sweep_file, load_sweep_file

    if is_sweep_file(args.scene):
        spec, out = load_sweep_file(args.scene)
        if args.params:
            spec = spec.replace_parameters(args.params)
        spec = SweepSpec(spec.scene, spec.parameters, args.mode or spec.mode,
                         spec.fixed + tuple(args.overrides), args.point or spec.point)
        default_out = out or Path(args.scene).with_suffix("")
        return spec, default_out
    spec = SweepSpec.from_strings(args.scene, args.params, args.mode or "grid",
                                  args.overrides, args.point)
    return spec, None


def _fmt(v, spec):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return format(v, spec)
    return str(v)


def format_table(result) -> str:
    """The points as an aligned text table (the numbers as ``peelcont run`` prints them)."""
    cols = [(k, "g") for k in result.keys] + [
        ("status", ""), ("peak_force", ".6g"), ("peak_u", ".6g"), ("snap_off_u", ".6g"),
        ("peeling_work", ".7g"), ("peeling_work_energy", ".7g"), ("folds", "d"),
        ("wall_time", ".3f"), ("skipped", "")]
    names = {"peeling_work": "W (int P du)", "peeling_work_energy": "W (energy)",
             "wall_time": "time [s]", "skipped": "reused"}
    header = [names.get(c, c) for c, _ in cols]
    body = [[_fmt(r[c], f) for c, f in cols] for r in result.rows]
    widths = [max(len(h), *(len(b[i]) for b in body)) if body else len(h)
              for i, h in enumerate(header)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(header, widths))]
    lines += ["  ".join(x.rjust(w) for x, w in zip(b, widths)) for b in body]
    for r in result.rows:
        if r["status"] != "finished":
            lines.append(f"{', '.join(f'{k}={r[k]!r}' for k in result.keys)}: "
                         f"{r['status']}: {r['message']}")
    return "\n".join(lines)


def _quiet_dask() -> None:
    """Dask logs every worker's start and stop at INFO; a person wants the bar and errors."""
    try:
        import distributed  # noqa: F401 - its import sets its loggers' levels
    except ImportError:
        return  # the executor says how to install it
    for name in list(logging.root.manager.loggerDict):
        if name == "distributed" or name.startswith("distributed."):
            logging.getLogger(name).setLevel(logging.WARNING)


def run(args) -> int:
    """Run ``peelcont sweep`` with the parsed ``args``; returns the exit status."""
    from peelcont.io import jsonable
    from peelcont.sweep.options import SweepOptions
    from peelcont.sweep.run import run_sweep

    if args.scheduler:
        _quiet_dask()
    spec, default_out = _spec(args)
    if args.no_plot:
        figures = ()
    else:
        figures = tuple(args.figures) if args.figures else DEFAULT_FIELDS
    options = SweepOptions(workers=args.workers, scheduler=args.scheduler,
                           force=args.force, retry_failed=args.retry_failed,
                           progress=False if args.no_progress else None, figures=figures)
    if args.out:
        out = Path(args.out)
    elif default_out is not None:
        out = Path(default_out)
    else:
        out = Path(f"{spec.base_scene().name}-sweep")
    try:
        result = run_sweep(spec, out, options)
    except KeyboardInterrupt:
        print(f"peelcont: interrupted; the finished points are in {out}; run the same "
              "command again to continue", file=__import__("sys").stderr)
        return 130
    print(format_table(result))
    print(f"{len(result.rows)} points ({result.skipped} reused, {result.failed} failed) "
          f"on {result.workers} {result.executor} worker(s) in {result.wall_time:.2f} s; "
          f"wrote {out}/summary.{{csv,json}}"
          + (f" and {len(figures) * len(spec.keys)} figure(s)" if figures else ""))
    if args.json:
        print(json.dumps(jsonable(result.to_json()), allow_nan=False))
    return 0 if result.failed == 0 else 1
