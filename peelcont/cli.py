"""The ``peelcont`` command line: parses, calls the library, prints.

Every user error (a bad scene key, a missing file, an out-of-range value, a checkpoint
that is damaged or belongs to another run) is a :class:`peelcont.errors.PeelcontError`;
it is printed as one line on stderr and the process exits with status 2, before any
output folder is created. Every command that reads a scene validates it the same way
(:func:`peelcont.scene.load_scene`) and prints the same warnings about legal but
questionable input (:func:`peelcont.scene.advice.scene_warnings`) before it starts. A
reader that closes the pipe (``peelcont analytic | head -1``) ends the command quietly.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import sys

from peelcont.errors import PeelcontError
from peelcont.codim2 import command as _folds
from peelcont.sweep import cli as _sweep
from peelcont.verify import command as _verify

EXIT_USAGE = 2
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE, what a shell reports for a reader that went away


def _warn(scene) -> None:
    """Print the warnings about ``scene`` (legal input that is probably a mistake)."""
    from peelcont.scene.advice import scene_warnings
    for warning in scene_warnings(scene):
        print(f"peelcont: warning: {warning}", file=sys.stderr)


def _add_scene_args(p: argparse.ArgumentParser, *, optional: bool = True) -> None:
    if optional:
        p.add_argument("scene", nargs="?", default=None,
                       help="built-in scene name or path to a TOML file (default: gecko)")
    else:
        p.add_argument("scene", help="built-in scene name or path to a TOML file")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="SECTION.KEY=VALUE",
                   help="override one scene key, e.g. --set material.E=20 (repeatable)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="peelcont",
        description="Arc-length continuation and stability of thin films peeled off a "
                    "substrate by van der Waals adhesion.")
    from peelcont import __version__
    parser.add_argument("--version", action="version", version=f"peelcont {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("run", help="trace the equilibrium branch of a scene")
    _add_scene_args(p)
    p.add_argument("--out", default=None, help="output folder (default: named after the scene)")
    p.add_argument("--json", action="store_true", help="print a JSON summary as the last line")
    p.add_argument("--no-plot", action="store_true", help="do not write the PNG")
    p.add_argument("--resume", action="store_true",
                   help="resume from the checkpoint in the output folder (refused if it was "
                        "written for another scene, options or code version)")
    p.add_argument("--force", action="store_true",
                   help="with --resume: continue a checkpoint of another scene or code "
                        "version anyway (recorded in the result files)")
    p.add_argument("--strict", action="store_true",
                   help="exit 1 if the energy identity is off by more than 1e-8")

    sub.add_parser("scenes", help="list the built-in scenes")

    p = sub.add_parser("show-scene", help="print a scene as TOML")
    _add_scene_args(p, optional=False)

    p = sub.add_parser("check", help="validate a scene without running it")
    _add_scene_args(p)

    p = sub.add_parser("analytic", help="analytic reference values of docs/theory.md §6")
    _add_scene_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")

    p = sub.add_parser("study", help="run one study (figure or table of the paper)")
    p.add_argument("name", nargs="?", default=None, help="study name")
    p.add_argument("--list", action="store_true", help="list the studies")
    p.add_argument("--quick", action="store_true", help="coarse settings, seconds")
    p.add_argument("--out", default=None, help="output folder (default: the current folder)")
    _verify.add_parser(sub)
    _sweep.add_parser(sub)
    _folds.add_parser(sub)
    return parser


def _cmd_scenes(args) -> int:
    from peelcont.scene import builtin_names, load_scene
    for name in builtin_names():
        print(f"{name:16s} {load_scene(name).description}")
    return 0


def _cmd_show_scene(args) -> int:
    from peelcont.scene import load_scene, scene_to_toml
    print(scene_to_toml(load_scene(args.scene, args.overrides)), end="")
    return 0


def _cmd_check(args) -> int:
    from peelcont.scene import load_scene
    scene = load_scene(args.scene, args.overrides)
    _warn(scene)
    print(f"{scene.name}: ok")
    return 0


def _cmd_analytic(args) -> int:
    from peelcont.analytic import format_reference_table, reference_values
    from peelcont.scene import load_scene
    scene = load_scene(args.scene, args.overrides)
    _warn(scene)
    values = reference_values(scene)
    if args.json:
        # a limit that does not exist for this scene is null, never a bare NaN
        print(json.dumps({k: (v if not isinstance(v, float) or math.isfinite(v) else None)
                          for k, v in values.items()}, allow_nan=False))
    else:
        print(format_reference_table(values))
    return 0


def _cmd_run(args) -> int:
    from peelcont.runner import run_command
    return run_command(args)


def _cmd_study(args) -> int:
    from peelcont.studies_cli import study_command
    return study_command(args)


_COMMANDS = {
    "run": _cmd_run,
    "scenes": _cmd_scenes,
    "show-scene": _cmd_show_scene,
    "check": _cmd_check,
    "analytic": _cmd_analytic,
    "study": _cmd_study,
    "verify": _verify.run,
    "sweep": lambda args: args.run(args),  # set by peelcont.sweep.cli.add_parser
    "folds": _folds.run,
}


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command == "run" and args.force and not args.resume:
        parser.error("run: --force goes with --resume only")
    logging.basicConfig(level=logging.WARNING, format="peelcont: %(levelname)s: %(message)s")
    if args.command is None:
        parser.print_help()
        return 0
    try:
        status = _COMMANDS[args.command](args)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's last flush
        return status
    except PeelcontError as exc:
        print(f"peelcont: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("peelcont: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        _silence_stdout()
        return EXIT_BROKEN_PIPE


def _silence_stdout() -> None:
    """The reader of stdout has gone: send what is still buffered nowhere, so that the
    interpreter's final flush does not print a second BrokenPipeError."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # stdout is not a file (a test's capture)
        pass


if __name__ == "__main__":
    sys.exit(main())
