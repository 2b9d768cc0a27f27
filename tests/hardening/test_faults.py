"""Faults lose nothing (issue 17, part 2), replayed in-process.

SIGTERM and SIGHUP used to end a run with no message and no partial branch; a full disk
gave an OSError traceback from the checkpoint write and lost everything; an --out of
300 characters an ENAMETOOLONG traceback; two runs into one folder overwrote each other;
a rejected or interrupted run left an empty folder; outputs had mode 0600.
"""

from __future__ import annotations

import errno
import json
import os

import pytest

from peelcont import runner
from peelcont.cli import main
from tests.hardening.helpers import (DISP, SIGHUP, SIGTERM, files_bytes, interrupt_at,
                                     one_error_line, send)


@pytest.fixture
def cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.fixture
def whole(cwd, capsys):
    """The uninterrupted run of DISP, in cwd/whole."""
    assert main(["run", *DISP, "--out", "whole"]) == 0
    capsys.readouterr()
    return cwd / "whole"


@pytest.mark.parametrize("sig, status", [(SIGTERM, 143), (SIGHUP, 129)])
def test_sigterm_and_sighup_stop_like_ctrl_c_and_resume_byte_identical(
        whole, cwd, capsys, monkeypatch, sig, status):
    original = interrupt_at(monkeypatch, 37, send(sig))
    assert main(["run", *DISP, "--out", "split", "--json"]) == status
    out, err = capsys.readouterr()
    summary = json.loads(out.strip().splitlines()[-1])
    assert summary["status"] == "interrupted" and summary["points"] >= 37
    name = sig.name
    line = [ln for ln in err.splitlines() if name in ln]
    assert len(line) == 1 and "resume with: peelcont run gecko" in line[0]
    assert line[0].endswith("--resume")
    saved = json.loads((cwd / "split" / "gecko.json").read_text())
    assert saved["status"] == "interrupted" and saved["points"] == summary["points"]
    assert saved["run"]["stop_signal"] == name
    assert (cwd / "split" / "gecko.checkpoint").exists()
    monkeypatch.setattr(runner._ProgressBar, "__call__", original)
    assert main(["run", *DISP, "--out", "split", "--resume"]) == 0
    assert files_bytes(cwd / "split") == files_bytes(whole)
    assert not (cwd / "split" / "gecko.checkpoint").exists()


def _failing_writes(monkeypatch, after, code):
    """From the ``after``-th checkpoint write on, every write fails with ``code``."""
    import peelcont.io as pio

    original = pio.atomic_write_bytes
    seen = {"checkpoints": 0, "full": False}

    def write(path, data):
        if str(path).endswith(".checkpoint"):
            seen["checkpoints"] += 1
            if seen["checkpoints"] >= after:
                seen["full"] = True
        if seen["full"]:
            raise OSError(code, os.strerror(code), str(path))
        return original(path, data)

    monkeypatch.setattr(pio, "atomic_write_bytes", write)
    return original


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EROFS, errno.ENAMETOOLONG])
def test_a_failing_write_stops_with_one_line_the_summary_and_the_last_checkpoint(
        whole, cwd, capsys, monkeypatch, code):
    import peelcont.io as pio
    from peelcont.continuation.checkpoint import load_checkpoint

    original = _failing_writes(monkeypatch, 4, code)
    assert main(["run", *DISP, "--out", "full", "--json"]) == 1
    out, err = capsys.readouterr()
    line = one_error_line(err)
    assert os.strerror(code) in line and "last good checkpoint" in line
    assert "resume with: peelcont run" in line
    summary = json.loads(out.strip().splitlines()[-1])  # the summary of what was computed
    assert summary["status"] == "interrupted" and summary["points"] > 30
    assert "status: interrupted" in out
    state, _ = load_checkpoint(cwd / "full" / "gecko.checkpoint")
    assert state.counters.steps == 30  # checkpoints at 10, 20, 30; the one at 40 failed
    assert not any(p.name.endswith(".tmp") for p in (cwd / "full").iterdir())
    monkeypatch.setattr(pio, "atomic_write_bytes", original)
    assert main(["run", *DISP, "--out", "full", "--resume"]) == 0
    assert files_bytes(cwd / "full") == files_bytes(whole)


def test_an_out_of_300_characters_is_one_line(cwd, capsys):
    out = "x" * 300
    assert main(["run", *DISP, "--out", out]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert "File name too long" in line and "300 characters" in line
    assert list(cwd.iterdir()) == []


def test_a_scene_name_too_long_for_its_file_names_is_one_line(cwd, capsys):
    assert main(["run", *DISP, "--set", f'name="{"n" * 240}"', "--out", "o"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert "too long" in line
    assert list(cwd.iterdir()) == []


def test_a_second_run_into_a_locked_folder_is_refused(cwd, capsys):
    from peelcont.api import output_folder

    with output_folder(cwd / "busy", "gecko"):
        assert main(["run", *DISP, "--out", "busy"]) == 2
        line = one_error_line(capsys.readouterr().err)
        assert f"pid {os.getpid()}" in line and "another peelcont run" in line
        assert sorted(p.name for p in (cwd / "busy").iterdir()) == [".peelcont.lock"]
    assert not (cwd / "busy").exists()  # made by the holder, left empty: removed


def test_two_processes_into_one_folder(cwd, capsys):
    """The lock is an flock: a run in another process is kept out as well."""
    import subprocess
    import sys
    import time

    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time\n"
         "from peelcont.api import output_folder\n"
         "with output_folder('busy', 'gecko'):\n"
         "    print('locked', flush=True); time.sleep(60)\n"],
        stdout=subprocess.PIPE, text=True, cwd=cwd,
        env={**os.environ, "PYTHONPATH": os.environ.get("PYTHONPATH", "")})
    try:
        assert holder.stdout.readline().strip() == "locked"
        assert main(["run", *DISP, "--out", "busy"]) == 2
        assert f"pid {holder.pid}" in one_error_line(capsys.readouterr().err)
    finally:
        holder.kill()
        holder.wait()
    time.sleep(0.05)
    assert main(["run", *DISP, "--out", "busy", "--set", "continuation.max_steps=5"]) == 0


def test_outputs_follow_the_umask(cwd, capsys, monkeypatch):
    old = os.umask(0o027)
    try:
        interrupt_at(monkeypatch, 25, send(SIGTERM))
        assert main(["run", *DISP, "--out", "m"]) == 143
    finally:
        os.umask(old)
    for p in (cwd / "m").iterdir():
        assert p.stat().st_mode & 0o777 == 0o640, p.name
    assert (cwd / "m" / "gecko.checkpoint").exists()


def test_a_run_rejected_by_the_model_leaves_no_folder(cwd, capsys):
    # E = 1e-6 GPa: the flat strip is not a stable equilibrium (the tangent at λ = 0 is
    # not positive definite); the folder was made before, and left empty
    assert main(["run", *DISP, "--set", "material.E=1e-6", "--out", "soft"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert "positive definite" in line
    assert list(cwd.iterdir()) == []


def test_interrupted_during_compilation_leaves_no_folder(cwd, capsys, monkeypatch):
    from peelcont.model import PeelingProblem

    def interrupted(self, *a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(PeelingProblem, "initial_state", interrupted)
    assert main(["run", *DISP, "--out", "early"]) == 130
    assert "before the continuation started" in capsys.readouterr().err
    assert list(cwd.iterdir()) == []
