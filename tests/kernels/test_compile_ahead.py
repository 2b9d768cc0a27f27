"""Compiling ahead in two processes on a cold numba cache (peelcont.compilation): when it
runs, that it never fails a run, and that it compiles everything a first branch with
eigenvalues needs."""

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from peelcont import compilation
from peelcont.scene import load_scene

REPO = Path(__file__).resolve().parents[2]

_CACHED = """
import json, sys
from peelcont.compilation import cached
from peelcont.model.assembly import same_values
import numpy as np
before = cached(same_values)
same_values(np.zeros(2), np.zeros(2))
print(json.dumps([before, cached(same_values)]))
"""


def test_cached_tells_a_cold_cache_from_a_warm_one(tmp_path):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    proc = subprocess.run([sys.executable, "-c", _CACHED], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout.strip().splitlines()[-1]) == [False, True]


def test_cached_cannot_tell_for_a_function_without_a_cache():
    assert compilation.cached(len) is None


@pytest.fixture
def cold(monkeypatch):
    """compile_ahead sees a cold cache and two cores; the eigensolver's part is timed
    out of it (the tests below are about the second process)."""
    monkeypatch.setattr(compilation, "cached", lambda dispatcher: False)
    monkeypatch.setattr(compilation, "_cpus", lambda: 2)
    calls = []
    monkeypatch.setattr(compilation, "exercise_eigensolver", lambda k: calls.append(k))
    return calls


def test_compile_ahead_runs_only_where_it_pays(cold, monkeypatch):
    started = []
    monkeypatch.setattr(compilation, "_child_command",
                        lambda path: started.append(path) or [sys.executable, "-c", "0"])
    gecko = load_scene("gecko")
    assert compilation.compile_ahead(load_scene(gecko, {"continuation.eigenvalues": 0})) \
        is False
    monkeypatch.setattr(compilation, "_cpus", lambda: 1)
    assert compilation.compile_ahead(gecko) is False
    monkeypatch.setattr(compilation, "_cpus", lambda: 2)
    monkeypatch.setattr(compilation, "cached", lambda dispatcher: True)
    assert compilation.compile_ahead(gecko) is False
    monkeypatch.setattr(compilation, "cached", lambda dispatcher: None)  # cannot tell
    assert compilation.compile_ahead(gecko) is False
    assert started == [] and cold == []
    monkeypatch.setattr(compilation, "cached", lambda dispatcher: False)
    assert compilation.compile_ahead(gecko) is True
    assert len(started) == 1 and cold == [3]


def test_a_second_process_that_fails_fails_nothing(cold, monkeypatch):
    monkeypatch.setattr(compilation, "_child_command",
                        lambda path: [sys.executable, "-c", "raise SystemExit(3)"])
    assert compilation.compile_ahead(load_scene("gecko")) is True


def test_a_second_process_that_cannot_start_fails_nothing(cold, monkeypatch, tmp_path):
    monkeypatch.setattr(compilation, "_child_command",
                        lambda path: [str(tmp_path / "no-such-interpreter")])
    assert compilation.compile_ahead(load_scene("gecko")) is False
    assert cold == []


def test_an_interrupt_stops_the_second_process(cold, monkeypatch):
    children = []
    real_popen = subprocess.Popen

    def popen(*args, **kwargs):
        children.append(real_popen(*args, **kwargs))
        return children[-1]

    monkeypatch.setattr(compilation.subprocess, "Popen", popen)
    monkeypatch.setattr(compilation, "_child_command",
                        lambda path: [sys.executable, "-c", "import time; time.sleep(600)"])

    def interrupted(k):
        raise KeyboardInterrupt

    monkeypatch.setattr(compilation, "exercise_eigensolver", interrupted)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        compilation.compile_ahead(load_scene("gecko"))
    assert time.monotonic() - t0 < 60
    assert len(children) == 1 and children[0].poll() is not None


def test_the_second_process_traces_the_scene_it_is_given(tmp_path, monkeypatch):
    from peelcont import api

    seen = []
    monkeypatch.setattr(api, "trace_scene", lambda scene, overrides: seen.append(
        (scene.name, scene.material.E, dict(overrides))))
    path = tmp_path / "stiff.toml"
    from peelcont.scene import scene_to_toml
    path.write_text(scene_to_toml(load_scene("gecko", {"material.E": 20.0})),
                    encoding="utf-8")
    compilation._ahead_child(str(path))
    assert seen == [("gecko", 20.0, {"continuation.eigenvalues": 0,
                                     "mesh.elements": compilation.AHEAD_ELEMENTS})]


def test_trace_scene_counts_the_time_ahead_as_compiling(monkeypatch):
    from peelcont.api import trace_scene

    def slow(scene):
        time.sleep(0.3)
        return True

    monkeypatch.setattr(compilation, "compile_ahead", slow)
    overrides = ["mesh.elements=40", "continuation.lambda_max=5.0",
                 'continuation.stop="lambda_max"']
    traced = trace_scene("gecko", overrides, compile_ahead=True)
    assert traced.compile_time >= 0.3
    assert traced.branch.success


_AHEAD = """
import json, sys
from numba.core import event
from peelcont.api import trace_scene
from peelcont.compilation import compile_ahead
from peelcont.scene import load_scene
scene = load_scene("gecko", ['continuation.stop="snap-off"'])
ahead = compile_ahead(scene)
compiled = []

class Listener(event.Listener):
    def on_start(self, ev):
        f = ev.data["dispatcher"].py_func
        compiled.append(f.__module__ + "." + f.__qualname__)

    def on_end(self, ev):
        pass

event.register("numba:compile", Listener())
branch = trace_scene(scene).branch
assert branch.success, branch.message
print(json.dumps({"ahead": ahead, "compiled": compiled,
                  "eigenvalues": branch.lowest_eigenvalues.shape[1]}))
"""


@pytest.mark.slow
def test_compiling_ahead_leaves_a_first_branch_nothing_to_compile(tmp_path):
    # an empty numba cache on a machine with two cores: the run after it compiles nothing
    if compilation._cpus() < 2:
        pytest.skip("compiling ahead needs two cores")
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    proc = subprocess.run([sys.executable, "-c", _AHEAD], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["ahead"] is True and out["eigenvalues"] == 3
    assert out["compiled"] == []
