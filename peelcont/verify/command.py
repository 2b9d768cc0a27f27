"""``peelcont verify``: its arguments and its run (the CLI registers both).

Prints one line per state as it is checked, then the verdict; ``--json`` adds one JSON
object as the last line. Exit status 0 if every check passes, 1 if one fails, 2 for bad
input (one line on stderr).
"""

from __future__ import annotations

import argparse


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``verify`` on the ``peelcont`` parser's subparsers."""
    p = subparsers.add_parser(
        "verify", help="check residual, tangent and dR/dλ against finite differences")
    p.add_argument("scene", nargs="?", default=None,
                   help="built-in scene name or path to a TOML file (default: gecko, or "
                        "the scene saved with --branch)")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="SECTION.KEY=VALUE",
                   help="override one scene key, e.g. --set mesh.elements=40 (repeatable)")
    p.add_argument("--branch", default=None, metavar="DIR",
                   help="check states of the branch saved in DIR by `peelcont run` instead "
                        "of tracing one")
    p.add_argument("--points", default="4", metavar="N",
                   help="branch states to check (default 4; 0: none)")
    p.add_argument("--no-stress", action="store_true",
                   help="skip the stress states (vertical sections, compressed gaps, large "
                        "rotations)")
    p.add_argument("--json", action="store_true", help="print a JSON summary as the last line")
    return p


def _scene(args):
    from pathlib import Path

    from peelcont.scene import load_scene
    from peelcont.verify.adapter import BranchInputError

    if args.scene is not None or args.branch is None:
        return load_scene(args.scene, args.overrides)
    d = Path(args.branch)
    if not d.is_dir():
        raise BranchInputError(f"--branch {args.branch}: not a folder (expected the output "
                               "folder of `peelcont run`)")
    found = sorted(d.glob("*.scene.toml"))
    if len(found) != 1:
        what = "no" if not found else "several"
        raise BranchInputError(f"--branch {args.branch}: {what} *.scene.toml file; name the "
                               "scene the branch was run with")
    return load_scene(found[0], args.overrides)


def run(args) -> int:
    import json

    from peelcont.verify.check import verify_scene
    from peelcont.verify.options import VerifyOptionError, VerifyOptions

    try:
        points = int(args.points)
    except ValueError:
        raise VerifyOptionError(f"--points {args.points}: must be an integer >= 0") from None
    if points < 0:
        raise VerifyOptionError(f"--points {args.points}: must be an integer >= 0")
    options = VerifyOptions(points=points, stress=not args.no_stress)
    scene = _scene(args)
    report = verify_scene(scene, branch=args.branch, options=options,
                          on_start=lambda text: print(text, flush=True),
                          on_state=lambda s: print(s.line(), flush=True))
    print(report.verdict())
    if args.json:
        print(json.dumps(report.summary(), allow_nan=False, ensure_ascii=False))
    return 0 if report.passed else 1
