"""Real signals and a real size limit on a real ``peelcont run`` process (issue 17).

SIGINT, SIGTERM and SIGKILL are sent at a random moment after the run's first checkpoint
(seeded, the seed is in the test id); the run is then resumed and its csv and npz must
be byte-identical to an uninterrupted run's, for a displacement- and a force-controlled
scene (SIGINT with ``-m slow``). A full disk is a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored) that makes the
kernel refuse the write (EFBIG) as a full tmpfs would with ENOSPC.
"""

from __future__ import annotations

import os
import random
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.hardening.helpers import DISP_LONG, FORCE

ROOT = Path(__file__).resolve().parents[2]
SCENES = {"displacement": DISP_LONG, "force": FORCE}


def _env():
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _cli(args, cwd, **kw):
    return subprocess.run([sys.executable, "-m", "peelcont.cli", *args], cwd=cwd,
                          env=_env(), capture_output=True, text=True, timeout=300, **kw)


class _References(dict):
    """Uninterrupted runs of the scenes, each made when first asked for (they also warm
    numba's cache): the default run needs only some of them."""

    def __init__(self, where):
        super().__init__()
        self.where = where

    def __missing__(self, name):
        r = _cli(["run", *SCENES[name], "--out", name], self.where)
        assert r.returncode == 0, r.stderr
        self[name] = {s: (self.where / name / f"gecko.{s}").read_bytes()
                      for s in ("csv", "npz")}
        return self[name]


@pytest.fixture(scope="module")
def references(tmp_path_factory):
    return _References(tmp_path_factory.mktemp("reference"))


# SIGINT goes through the same handler as SIGTERM (peelcont.interrupts) and differs only
# in its exit status, and Ctrl-C is replayed in-process in tests/test_cli_run.py: its
# subprocess cases run with -m slow, to keep the default suite's time bounded. So do
# the others: by default one real signal, SIGTERM (the handler's path) to the
# displacement-controlled run; SIGKILL (no handler) and the force control with -m slow,
# where every pair runs.
DEFAULT = {("displacement", "SIGTERM")}
CASES = [pytest.param(scene, sig, seed, id=f"{scene}-{sig}-seed{seed}",
                      marks=[] if (scene, sig) in DEFAULT else [pytest.mark.slow])
         for scene in SCENES for seed, sig in enumerate(("SIGINT", "SIGTERM", "SIGKILL"))]


@pytest.mark.parametrize("scene, sig, seed", CASES)
def test_resume_after_a_real_signal_is_byte_identical(references, tmp_path, scene, sig, seed):
    rng = random.Random(seed)
    args = [*SCENES[scene], "--out", "run"]
    checkpoint = tmp_path / "run" / "gecko.checkpoint"
    proc = subprocess.Popen([sys.executable, "-m", "peelcont.cli", "run", *args],
                            cwd=tmp_path, env=_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not checkpoint.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(rng.uniform(0.0, 0.4))
    assert proc.poll() is None, "the run ended before the signal: make it longer"
    proc.send_signal(getattr(signal, sig))
    out, err = proc.communicate(timeout=120)
    assert "Traceback" not in err, err
    expected = {"SIGINT": 130, "SIGTERM": 143, "SIGKILL": -signal.SIGKILL}[sig]
    assert proc.returncode == expected, (proc.returncode, err)
    if sig != "SIGKILL":
        assert "interrupted by" in err and err.strip().splitlines()[-1].endswith("--resume")
    assert checkpoint.exists()
    r = _cli(["run", *args, "--resume"], tmp_path)
    assert r.returncode == 0, r.stderr
    got = {s: (tmp_path / "run" / f"gecko.{s}").read_bytes() for s in ("csv", "npz")}
    assert got["csv"] == references[scene]["csv"]
    assert got["npz"] == references[scene]["npz"]
    assert not checkpoint.exists()


def _limit_file_size(limit):
    def preexec():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return preexec


@pytest.mark.slow  # the same failure in-process: tests/hardening/test_faults.py (ENOSPC)
def test_a_full_disk_stops_with_one_line_and_keeps_the_last_checkpoint(references, tmp_path):
    # checkpoints grow with the branch (every state is kept): the 20-element run's pass
    # 100 kB after a hundred or so points, long before the end
    r = subprocess.run([sys.executable, "-m", "peelcont.cli", "run", *DISP_LONG, "--out", "full",
                        "--set", "output.checkpoint_every=5"],
                       cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=300,
                       preexec_fn=_limit_file_size(100_000))
    assert r.returncode == 1, r.stderr
    # the error is one line; the warnings about the scene (a coarse mesh) stand apart
    lines = [ln for ln in r.stderr.strip().splitlines() if "WARNING" not in ln]
    assert len(lines) == 1 and lines[0].startswith("peelcont: error: cannot write "), r.stderr
    assert "File too large" in lines[0] and "last good checkpoint" in lines[0]
    assert "status: interrupted" in r.stdout  # the summary of what was computed
    checkpoint = tmp_path / "full" / "gecko.checkpoint"
    assert 0 < checkpoint.stat().st_size <= 100_000
    resumed = _cli(["run", *DISP_LONG, "--out", "full", "--set", "output.checkpoint_every=5",
                    "--resume"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr

    def data(csv: bytes) -> bytes:
        """The csv without its '#' provenance lines: this run's scene differs from the
        reference's in output.checkpoint_every, so the hash it records does too."""
        return b"".join(ln for ln in csv.splitlines(keepends=True) if not ln.startswith(b"#"))
    assert data((tmp_path / "full" / "gecko.csv").read_bytes()) == data(
        references["displacement"]["csv"])


@pytest.mark.parametrize("command", [["analytic"], ["scenes"], ["show-scene", "gecko"]])
def test_a_closed_pipe_ends_quietly(tmp_path, command):
    r = subprocess.run(f"{sys.executable} -m peelcont.cli {' '.join(command)} | head -c 1",
                       shell=True, cwd=tmp_path, env=_env(), capture_output=True, text=True,
                       timeout=120)
    assert r.stderr == "", r.stderr
    assert len(r.stdout) == 1
