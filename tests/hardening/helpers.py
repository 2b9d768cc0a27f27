"""Small runs and interruptions for the fault tests."""

from __future__ import annotations

import os
import signal

from peelcont import runner

#: A displacement-controlled run of a few hundred points, checkpointed every 10 steps.
DISP = ["gecko", "--set", "mesh.elements=20", "--set", "continuation.max_lambda_step=2.0",
        "--set", "continuation.eigenvalues=1", "--set", "output.checkpoint_every=10",
        "--set", 'continuation.stop="snap-off"', "--no-plot"]

#: DISP traced on to full detachment (about 1900 points, a second or two of stepping):
#: long enough for a signal sent at a random moment to land inside the stepping.
DISP_LONG = [a for a in DISP if a not in ("--set", 'continuation.stop="snap-off"')]
DISP_LONG = [x for pair in (("--set", a) if "=" in a else (a,) for a in DISP_LONG) for x in pair]

#: A force-controlled run (λ is the force, the reaction the displacement).
FORCE = ["gecko", "--set", "mesh.elements=20", "--set", 'loading.control="force"',
         "--set", "continuation.eigenvalues=1", "--set", "output.checkpoint_every=10",
         "--no-plot"]


def interrupt_at(monkeypatch, n, action):
    """Have the progress callback do ``action()`` at the ``n``-th accepted point."""
    calls = {"n": 0}
    original = runner._ProgressBar.__call__

    def hooked(self, p):
        calls["n"] += 1
        if calls["n"] == n:
            action()
        return original(self, p)

    monkeypatch.setattr(runner._ProgressBar, "__call__", hooked)
    return original


def send(sig):
    return lambda: os.kill(os.getpid(), sig)


def raise_ctrl_c():
    raise KeyboardInterrupt


def one_error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("peelcont: error: "), err
    assert "Traceback" not in err
    return lines[0]


def files_bytes(folder, stem="gecko", suffixes=("csv", "npz")):
    return {s: (folder / f"{stem}.{s}").read_bytes() for s in suffixes}


SIGTERM, SIGHUP = signal.SIGTERM, signal.SIGHUP
