"""Faults with real processes: a worker killed, the whole sweep killed, a result file
damaged, two sweeps on one folder.

Each sweep runs as its own ``peelcont sweep`` process; the points are branches of about
a quarter of a second (150 elements, to the snap-off point), several times the pause
between a worker's points, so that a worker is reliably in the middle of a point when
it is killed. The reference numbers are the same sweep run in this process, one point
after another.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import time

import pytest

from peelcont.sweep.options import SweepOptions
from peelcont.sweep.run import run_sweep
from peelcont.sweep.spec import SweepSpec
from tests.sweep.common import cli, last_json, numbers, popen

psutil = pytest.importorskip("psutil")

VALUES = "material.E=1.5,2,2.5,3,3.5,4,4.5,5"
FIXED = ("mesh.elements=150", 'continuation.stop="snap-off"', "continuation.eigenvalues=0")
ARGS = ("sweep", "gecko", "--param", VALUES, *[a for f in FIXED for a in ("--set", f)],
        "--no-plot", "--json")


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("reference") / "s"
    spec = SweepSpec.from_strings("gecko", [VALUES], "grid", FIXED)
    result = run_sweep(spec, folder, SweepOptions(workers=1, figures=(), progress=False))
    assert result.failed == 0
    return result


def _wait_for(predicate, timeout=180.0, what="condition"):
    t0 = time.monotonic()
    while not predicate():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


def _results(folder):
    return sorted((folder / "points").glob("*.json")) if (folder / "points").exists() else []


def _workers(pid):
    """The worker processes under ``pid`` (spawned by multiprocessing)."""
    return [p for p in psutil.Process(pid).children(recursive=True)
            if any("spawn_main" in part for part in p.cmdline())]


def _same_numbers(result, reference):
    assert [numbers(p) for p in result["points"]] == [numbers(r) for r in reference.rows]


@pytest.mark.parametrize("scheduler", [None, "local"])
def test_a_worker_killed_mid_sweep_has_its_point_retried(tmp_path, reference, scheduler):
    if scheduler:
        pytest.importorskip("distributed")
    out = tmp_path / "s"
    extra = ("--scheduler", scheduler) if scheduler else ()
    proc = popen(*ARGS, "--workers", "2", "--out", str(out), *extra)
    try:
        _wait_for(lambda: len(_results(out)) >= 1, what="the first result")
        workers = _workers(proc.pid)
        assert len(workers) == 2
        workers[0].kill()
        stdout, stderr = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 0, stderr
    result = last_json(stdout)
    assert result["failed"] == 0
    _same_numbers(result, reference)
    if scheduler is None:  # the pool counts the attempts itself
        assert sorted(p["attempts"] for p in result["points"]) == [1] * 7 + [2]
        assert "died" in stderr and "retrying" in stderr


def test_a_killed_sweep_rerun_reuses_its_finished_points(tmp_path, reference):
    out = tmp_path / "s"
    proc = popen(*ARGS, "--workers", "2", "--out", str(out))
    try:
        _wait_for(lambda: len(_results(out)) >= 2, what="two results")
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the driver and its workers, at once
        proc.wait()
    kept = {p.stem: p.read_bytes() for p in _results(out)}
    assert 2 <= len(kept) < 8
    done = cli(*ARGS, "--workers", "2", "--out", str(out))
    assert done.returncode == 0, done.stderr
    result = last_json(done.stdout)
    assert {p["key"] for p in result["points"] if p["skipped"]} == set(kept)
    for key, data in kept.items():  # not recomputed: the files are untouched
        assert (out / "points" / f"{key}.json").read_bytes() == data
    _same_numbers(result, reference)


def test_a_damaged_result_file_is_detected_and_its_point_recomputed(tmp_path, reference):
    out = tmp_path / "s"
    shutil.copytree(reference.folder, out)
    truncated, altered = (out / "points" / f"{reference.rows[i]['key']}.json" for i in (1, 4))
    truncated.write_bytes(truncated.read_bytes()[:200])
    record = json.loads(altered.read_text())
    record["result"]["peak_force"] *= 1.001  # a plausible number, but not what was computed
    altered.write_text(json.dumps(record))
    done = cli(*ARGS, "--workers", "2", "--out", str(out))
    assert done.returncode == 0, done.stderr
    result = last_json(done.stdout)
    assert [p["skipped"] for p in result["points"]] == [True, False, True, True, False,
                                                         True, True, True]
    assert done.stderr.count("corrupt result file") == 2
    _same_numbers(result, reference)


def test_a_second_sweep_on_the_same_folder_refuses(tmp_path, reference):
    out = tmp_path / "s"
    first = popen(*ARGS, "--workers", "1", "--out", str(out))
    try:
        _wait_for(lambda: (out / "manifest.json").exists(), what="the first sweep's lock")
        manifest = (out / "manifest.json").read_bytes()
        second = cli(*ARGS, "--workers", "1", "--out", str(out))
        assert second.returncode == 2
        assert second.stderr.count("\n") == 1
        assert "is in use by another sweep (pid" in second.stderr
        assert str(first.pid) in second.stderr
        assert (out / "manifest.json").read_bytes() == manifest
        stdout, stderr = first.communicate(timeout=300)
    finally:
        if first.poll() is None:
            os.killpg(first.pid, signal.SIGKILL)
    assert first.returncode == 0, stderr
    _same_numbers(last_json(stdout), reference)


#: A sweep too long to finish between its first result and the interrupt, even on a
#: loaded machine where the test's polling sleeps longer than it asks for.
LONG_ARGS = ("sweep", "gecko", "--param", "material.E=1.5:5:24",
             *[a for f in FIXED for a in ("--set", f)], "--no-plot", "--json")


@pytest.mark.parametrize("workers", ["2", "1"])
def test_ctrl_c_stops_the_sweep_and_keeps_what_is_finished(tmp_path, workers):
    out = tmp_path / "s"
    # (SIGINT as a terminal's foreground job has it: see tests/sweep/common.py)
    proc = popen(*LONG_ARGS, "--workers", workers, "--out", str(out), interruptible=True)
    try:
        _wait_for(lambda: len(_results(out)) >= 1, what="the first result")
        # (a sweep that has already ended would make the interrupt a test of nothing)
        assert proc.poll() is None, "the sweep ended before the interrupt was sent"
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole process group
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130
    assert "interrupted; the finished points are in" in stderr and "Traceback" not in stderr
    kept = _results(out)
    assert 1 <= len(kept) < 24
    # only finished points were written: the one cut short is no result
    assert {json.loads(p.read_text())["result"]["status"] for p in kept} == {"finished"}
