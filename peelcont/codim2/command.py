"""``peelcont folds``: follow the scene's snap-off fold in a second parameter.

``peelcont folds [SCENE] [--set ...] --param KEY=LO:HI [--log] [--out DIR] [--json]``
starts from the first snap-off fold of the scene's branch (traced to it), follows it
over [LO, HI] in KEY (the scene's own value must lie inside), writes ``NAME-folds.csv``,
``.json`` and ``.png`` into DIR (default ``NAME-folds``) and prints one line per cusp;
``--json`` prints one JSON object as the last line with ``points``, ``cusps`` and
``status``. Exit 0 when the curve covered the range, 1 if it failed on the way, 2 for bad
input (one line on stderr, nothing written).
"""

from __future__ import annotations

import argparse
import math

from peelcont.errors import PeelcontError


class FoldInputError(PeelcontError, ValueError):
    """A ``peelcont folds`` argument is invalid."""


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``folds`` on the ``peelcont`` parser's subparsers."""
    p = subparsers.add_parser(
        "folds", help="follow the snap-off fold in a second scene parameter (fold curve, cusp)")
    p.add_argument("scene", nargs="?", default=None,
                   help="built-in scene name or path to a TOML file (default: gecko)")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="SECTION.KEY=VALUE", help="override one scene key (repeatable)")
    p.add_argument("--param", required=True, metavar="KEY=LO:HI",
                   help="the scene key to follow the fold in and its range, e.g. "
                        "material.E=0.2:20000")
    p.add_argument("--log", action="store_true", help="step in ln of the parameter")
    p.add_argument("--out", default=None, help="output folder (default: NAME-folds)")
    p.add_argument("--json", action="store_true", help="print a JSON summary as the last line")
    return p


def parse_param(text: str, scene, log: bool):
    """(key, lo, hi) from ``KEY=LO:HI``, checked against the scene."""
    key, eq, rng = text.partition("=")
    lo_s, colon, hi_s = rng.partition(":")
    if not (eq and colon and key):
        raise FoldInputError(f"--param {text!r}: expected KEY=LO:HI, e.g. material.E=0.2:2e4")
    try:
        lo, hi = float(lo_s), float(hi_s)
    except ValueError:
        raise FoldInputError(f"--param {text!r}: LO and HI must be numbers") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise FoldInputError(f"--param {text!r}: needs finite LO < HI")
    if log and lo <= 0:
        raise FoldInputError(f"--param {text!r}: --log needs LO > 0")
    section, _, name = key.partition(".")
    value = getattr(getattr(scene, section, None), name, None)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise FoldInputError(f"--param {key!r}: not a numeric scene key (e.g. material.E, "
                             "adhesion.hamaker, geometry.height, adhesion.r0)")
    if not lo <= value <= hi:
        raise FoldInputError(f"--param {text!r}: the scene's {key} = {value:g} must lie in "
                             "[LO, HI] (the curve starts from its snap-off fold)")
    if scene.adhesion.cutoff is not None:
        raise FoldInputError("folds: the scene must have no adhesion.cutoff (the fold "
                             "system's third-derivative kernel does not represent one)")
    if scene.loading.control != "displacement":
        raise FoldInputError("folds: the scene must be under loading.control = "
                             f"'displacement' (it is {scene.loading.control!r})")
    # both ends must be valid scenes
    from peelcont.scene import load_scene
    for v in (lo, hi):
        load_scene(scene, {key: v})
    return key, lo, hi


def run(args) -> int:
    import json

    from peelcont.codim2 import continue_fold
    from peelcont.codim2.output import write
    from peelcont.io import jsonable
    from peelcont.scene import load_scene

    scene = load_scene(args.scene, args.overrides)
    key, lo, hi = parse_param(args.param, scene, args.log)
    name = f"{scene.name}-folds"
    out = args.out or name
    curve = continue_fold(scene, key, lo, hi, log_scale=args.log)
    paths = write(curve, out, name) if curve.points else []
    print(f"fold curve in {key} over [{lo:g}, {hi:g}]: {len(curve.points)} folds, "
          f"{curve.status} ({curve.message}), {curve.wall_time:.1f} s")
    for c in curve.cusps:
        print(f"cusp: {key} = {c.parameter:.10g}, u = {c.u:.10g} nm "
              f"(± {c.tolerance:.1e} nm), force {c.point.force:.6g} N/m")
    if paths:
        print("wrote " + ", ".join(str(p) for p in paths))
    if args.json:
        obj = {"points": [{key: p.parameter, "u": p.u, "force": p.force,
                           "peeling_work": p.peeling_work, "sheet": p.sheet,
                           "located_at": p.located_at} for p in curve.points],
               "cusps": [{key: c.parameter, "u": c.u, "tolerance": c.tolerance,
                          "parameter_tolerance": c.parameter_tolerance,
                          "force": c.point.force, "peeling_work": c.point.peeling_work}
                         for c in curve.cusps],
               "status": curve.status, "message": curve.message,
               "linearizations": curve.linearizations, "wall_time": curve.wall_time}
        print(json.dumps(jsonable(obj), allow_nan=False))
    return 0 if curve.success else 1
