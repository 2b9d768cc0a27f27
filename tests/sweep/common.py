"""What the sweep tests share: quick E sweeps, the reference single runs, the CLI."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: A Table-1-like E sweep (E/E0 = 0.1, 1, 10, 1e4 of docs/theory.md §10's Table 1) on a
#: coarse mesh, each branch to its snap-off point: about a second in all.
QUICK_E = (0.2, 2.0, 20.0, 20000.0)
QUICK_FIXED = ("mesh.elements=100", 'continuation.stop="snap-off"',
               "continuation.eigenvalues=0")

#: Fields of a point that are numbers computed by the continuation (not timings).
NUMBERS = ("status", "peak_force", "peak_u", "snap_off_u", "snap_off_force", "peeling_work",
           "peeling_work_energy", "work_agreement", "folds", "points", "newton_iterations",
           "rejected_steps")


def single_run(overrides) -> dict:
    """What ``peelcont run`` computes for the gecko scene with ``overrides``."""
    from peelcont.runner import run_scene
    from peelcont.scene import load_scene
    branch, problem, summary = run_scene(load_scene("gecko", list(overrides)))
    return dict(summary, folds=len(branch.special("fold")))


def numbers(row: dict) -> dict:
    return {k: row[k] for k in NUMBERS}


def cli(*args, timeout=600, **kw) -> subprocess.CompletedProcess:
    """``peelcont ARGS`` in a new process (this worktree's package)."""
    return subprocess.run([sys.executable, "-m", "peelcont.cli", *args], capture_output=True,
                          text=True, env=env(), timeout=timeout, **kw)


#: ``peelcont`` with SIGINT handled as in a terminal's foreground job. A process started
#: in the background by a non-interactive shell (``nohup pytest … &``) ignores SIGINT,
#: its children inherit that, and Python then installs no handler for it.
_INTERRUPTIBLE = ("import runpy, signal; "
                  "signal.signal(signal.SIGINT, signal.default_int_handler); "
                  "runpy.run_module('peelcont.cli', run_name='__main__')")


def popen(*args, interruptible=False, **kw) -> subprocess.Popen:
    """``peelcont ARGS`` started in its own session (so its whole tree can be killed);
    ``interruptible``: with SIGINT raising KeyboardInterrupt whatever this process
    ignores (a test that sends Ctrl-C)."""
    command = ["-c", _INTERRUPTIBLE] if interruptible else ["-m", "peelcont.cli"]
    return subprocess.Popen([sys.executable, *command, *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env(), start_new_session=True, **kw)


def env() -> dict:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    return e


def last_json(stdout: str) -> dict:
    return json.loads(stdout.strip().splitlines()[-1])
